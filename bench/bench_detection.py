"""Detection speed and accuracy on a rendered 24-megapixel photo: rockphoto's
detector against cv2.SimpleBlobDetector on the same photo.

    python bench/bench_detection.py
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from rockphoto_plugin.core import render as R  # noqa: E402
from rockphoto_plugin.core.camera_model import Camera  # noqa: E402
from rockphoto_plugin.core.targets.detection import detect_targets  # noqa: E402
from rockphoto_plugin.core.targets.evaluation import score, simple_blob_detect  # noqa: E402


def make_photo(seed=0):
    """6000×4000 px photo of a 60 m × 40 m slope with ~600 targets 8–25 px."""
    cam = Camera("bench24", 6000, 4000, 0.0039, [24.0, 0.02, -0.01, 1e-4, 0, 0, 0, 0, 0, 0])
    sc = R.slope_scene(width=56.0, height=36.0, n_targets=600, radius=0.05, seed=seed)
    rng = np.random.default_rng(seed)
    for t in sc.targets:
        t.radius_m = rng.uniform(0.035, 0.11)
    eo = R.look_at((4.0, 3.0, 62.0), (0, 0, 0))
    img, tr = R.render_photo(sc, cam, eo, noise=0.01, blur_px=0.8, hotspot=0.6,
                             hotspot_sigma=0.3, seed=seed)
    return img, tr


def _best_time(fn, repeat=3):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run():
    img, tr = make_photo()
    tc = np.array([t["col_area_px"] for t in tr])
    trr = np.array([t["row_area_px"] for t in tr])
    rows = []
    t_ours, ts = _best_time(lambda: detect_targets(img, "bright", min_diameter_px=5,
                                                   max_diameter_px=40))
    t_retro, tr2 = _best_time(lambda: detect_targets(img, "bright", min_diameter_px=5,
                                                     max_diameter_px=40, min_contrast=0.15))
    t_blob, (bc, br) = _best_time(lambda: simple_blob_detect(img, "bright", 5, 40))
    for name, sec, c, r in (("rockphoto centroid (4.1.1)", t_ours, ts.col, ts.row),
                            ("rockphoto ellipse fit", t_ours, ts.col_ellipse, ts.row_ellipse),
                            ("rockphoto ellipse, min_contrast=0.15 (retro targets)", t_retro,
                             tr2.col_ellipse, tr2.row_ellipse),
                            ("cv2.SimpleBlobDetector", t_blob, bc, br)):
        s = score(c, r, tc, trr)
        rows.append(dict(method=name, seconds=sec, n_true=s["n_true"], recall=s["recall"],
                         false=s["false"], rms_px=s["rms_px"],
                         p95_px=float(np.percentile(s["errors"], 95))))
    rows.append(dict(method="ratio rockphoto / SimpleBlobDetector time (default, retro)",
                     seconds=t_ours / t_blob, seconds_retro=t_retro / t_blob))
    return rows


if __name__ == "__main__":
    for r in run():  # noqa: E501
        print("  ".join("%s=%s" % (k, ("%.4f" % v) if isinstance(v, float) else v)
                        for k, v in r.items()))
