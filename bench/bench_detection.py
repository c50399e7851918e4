"""Detection speed and accuracy on a rendered 24-megapixel photo: rockphoto's
detector against cv2.SimpleBlobDetector on the same photo, side by side.

    python bench/bench_detection.py

Times are the minimum of several runs (the machine may be shared); the
photo (6000×4000 px, a textured slope with ~600 retro-reflective targets
6–25 px across, flash hot-spot, vignetting, noise) is rendered once.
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


def _best_time(fn, repeat=5):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
    return best, out


def run(quick=False):
    """Rows of the comparison (also printed as a table)."""
    img, tr = make_photo()
    tc = np.array([t["col_area_px"] for t in tr])
    trr = np.array([t["row_area_px"] for t in tr])
    rep = 3 if quick else 5
    detect_targets(img, "bright", min_diameter_px=5, max_diameter_px=40)     # warm-up
    t_ours, ts = _best_time(lambda: detect_targets(img, "bright", min_diameter_px=5,
                                                   max_diameter_px=40), rep)
    t_retro, tr2 = _best_time(lambda: detect_targets(img, "bright", min_diameter_px=5,
                                                     max_diameter_px=40, min_contrast=0.15),
                              rep)
    t_blob, (bc, br) = _best_time(lambda: simple_blob_detect(img, "bright", 5, 40),
                                  max(2, rep - 2))
    rows = []
    def ellipse(t):             # as the detect command: the centroid where no ellipse fits
        fit = np.isfinite(t.col_ellipse) & np.isfinite(t.row_ellipse)
        return np.where(fit, t.col_ellipse, t.col), np.where(fit, t.row_ellipse, t.row)
    for name, sec, (c, r) in (
            ("rockphoto ellipse fit (default, min_contrast=0.03)", t_ours, ellipse(ts)),
            ("rockphoto centroid eq. 4.1.1 (same run)", t_ours, (ts.col, ts.row)),
            ("rockphoto ellipse, min_contrast=0.15 (retro targets)", t_retro, ellipse(tr2)),
            ("cv2.SimpleBlobDetector", t_blob, (bc, br))):
        s = score(c, r, tc, trr)
        rows.append(dict(method=name, seconds=sec, ratio_to_blob=sec / t_blob,
                         n_true=s["n_true"], recall=s["recall"], false=s["false"],
                         rms_px=s["rms_px"], p95_px=float(np.percentile(s["errors"], 95))
                         if len(s["errors"]) else float("nan")))
    print("24-MP photo %dx%d, %d targets; best of %d runs" % (img.shape[1], img.shape[0],
                                                               len(tr), rep))
    print("%-54s %8s %8s %7s %6s %8s %8s" % ("method", "time s", "x blob", "recall", "false",
                                            "rms px", "p95 px"))
    for r in rows:
        print("%-54s %8.3f %8.2f %7.3f %6d %8.4f %8.4f" % (
            r["method"], r["seconds"], r["ratio_to_blob"], r["recall"], r["false"],
            r["rms_px"], r["p95_px"]))
    return rows


if __name__ == "__main__":
    run()
