"""Detection speed and accuracy, side by side with a peer:

* a rendered 24-megapixel photo (6000×4000 px, a textured slope with ~600
  retro-reflective targets 6–25 px across, flash hot-spot, vignetting,
  noise): rockphoto's detector against cv2.SimpleBlobDetector;
* 2.7-megapixel photos of the coded panel of ``bench_pipeline.py``
  (2000×1333 px, 192 targets, half of them ring14-coded): detection with
  ring14 decoding (``detect_photo``, as the pipeline) against the same with
  the reference ring reader (one target at a time, the implementation
  before issue 11) -- the same detections and codes, checked -- and
  detection without codes.

    python bench/bench_detection.py

Times are the minimum of several runs (the machine may be shared); the
photos are rendered once (the panel into bench/out/panel39).
"""
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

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


def coded_case(quick=False):
    """Detection with ring14 decoding per 2.7-MP panel photo: ours, the
    reference reader, without codes; rows (also printed)."""
    import bench_pipeline
    from rockphoto_plugin.core.photos import read_photo
    from rockphoto_plugin.core.targets import ringcodes
    from rockphoto_plugin.core.targets.photo_targets import detect_photo
    paths = bench_pipeline.panel_project()
    names = ("P01", "P14", "P27") if not quick else ("P01",)
    photos = [read_photo(os.path.join(paths["folder"], "photos", n + ".png"), "green").gray
              for n in names]
    rep = 2 if quick else 3

    def per_photo(codes, batched=True):
        orig = ringcodes.decode
        ringcodes.decode = lambda *a, **k: orig(*a, **dict(k, batched=batched))
        try:
            best, out = float("inf"), None
            for _ in range(rep):
                t0 = time.perf_counter()
                out = [detect_photo(g, n, "bright", codes) for g, n in zip(photos, names)]
                best = min(best, time.perf_counter() - t0)
        finally:
            ringcodes.decode = orig
        return best / len(photos), out
    per_photo(("ring14",))                                                  # warm-up
    t_fast, fast = per_photo(("ring14",))
    t_ref, ref = per_photo(("ring14",), batched=False)
    t_none, none = per_photo(())
    same = all(a[0] == b[0] for a, b in zip(fast, ref))
    n_det = sum(len(r[0]) for r in fast) / len(photos)
    n_code = sum(sum(x[6] == "ring14" for x in r[0]) for r in fast) / len(photos)
    print("\n2.7-MP coded panel photos %s (2000x1333), %.0f targets of which %.0f ring14 "
          "decoded per photo; best of %d runs" % (",".join(names), n_det, n_code, rep))
    print("%-58s %10s %8s" % ("detect_photo per photo", "time s", "x ours"))
    rows = [dict(method="rockphoto, ring14 decoding (batched reader)", seconds=t_fast),
            dict(method="peer: reference scalar reader (before issue 11)", seconds=t_ref),
            dict(method="rockphoto, no codes (%.0f dots incl. ring sectors)"
                        % (sum(len(r[0]) for r in none) / len(photos)), seconds=t_none)]
    for r in rows:
        r["ratio_to_ours"] = r["seconds"] / t_fast
        print("%-58s %10.3f %8.2f" % (r["method"], r["seconds"], r["ratio_to_ours"]))
    print("same detections, codes and centres as the reference: %s" % same)
    rows.append(dict(method="identical", same=same))
    return rows


def run(quick=False):
    """Rows of the comparison (also printed as a table)."""
    rows = blob_case(quick)
    return rows + coded_case(quick)


def blob_case(quick=False):
    """The 24-MP photo: ours against SimpleBlobDetector."""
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
    run(quick="--quick" in sys.argv)
