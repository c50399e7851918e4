"""Scoring detections against rendered ground truth, and OpenCV's
SimpleBlobDetector as the peer method."""
import cv2
import numpy as np
from scipy.spatial import cKDTree


def match_to_truth(det_col, det_row, true_col, true_row, radius_px=1.5):
    """One-to-one nearest matches within ``radius_px``.  Returns
    (det_index, truth_index) arrays."""
    if len(det_col) == 0 or len(true_col) == 0:
        return np.zeros(0, int), np.zeros(0, int)
    tree = cKDTree(np.stack([true_col, true_row], 1))
    d, j = tree.query(np.stack([det_col, det_row], 1), distance_upper_bound=radius_px)
    ok = np.isfinite(d)
    di, tj, dd = np.nonzero(ok)[0], j[ok], d[ok]
    order = np.argsort(dd)
    used_t, used_d, out = set(), set(), []
    for k in order:
        if tj[k] in used_t or di[k] in used_d:
            continue
        used_t.add(tj[k])
        used_d.add(di[k])
        out.append((di[k], tj[k]))
    out = np.array(out, int).reshape(-1, 2)
    return out[:, 0], out[:, 1]


def score(det_col, det_row, true_col, true_row, radius_px=1.5):
    """dict: n_true, n_det, found, recall, false, false_rate, rms_px, errors."""
    di, tj = match_to_truth(det_col, det_row, true_col, true_row, radius_px)
    err = np.hypot(np.asarray(det_col)[di] - np.asarray(true_col)[tj],
                   np.asarray(det_row)[di] - np.asarray(true_row)[tj])
    nd, nt = len(det_col), len(true_col)
    return dict(n_true=nt, n_det=nd, found=len(di), recall=len(di) / max(nt, 1),
                false=nd - len(di), false_rate=(nd - len(di)) / max(nd, 1),
                rms_px=float(np.sqrt(np.mean(err ** 2))) if len(err) else float("nan"),
                errors=err, det_index=di, truth_index=tj)


def simple_blob_detect(gray, polarity="bright", min_diameter_px=5.0, max_diameter_px=60.0):
    """Centres from cv2.SimpleBlobDetector (8-bit image, tuned to the same
    size range and a moderate circularity), as (col, row) arrays."""
    img = gray
    if img.dtype != np.uint8:
        img = cv2.normalize(img.astype(np.float32), None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    p = cv2.SimpleBlobDetector_Params()
    p.filterByColor = True
    p.blobColor = 255 if polarity == "bright" else 0
    p.filterByArea = True
    p.minArea = 0.25 * np.pi * (0.5 * min_diameter_px) ** 2
    p.maxArea = np.pi * (0.5 * max_diameter_px) ** 2
    p.filterByCircularity = False
    p.filterByInertia = True
    p.minInertiaRatio = 0.09
    p.filterByConvexity = True
    p.minConvexity = 0.85
    p.minThreshold, p.maxThreshold, p.thresholdStep = 20, 240, 10
    p.minDistBetweenBlobs = max(2.0, 0.5 * min_diameter_px)
    kps = cv2.SimpleBlobDetector_create(p).detect(img)
    pts = np.array([k.pt for k in kps], float).reshape(-1, 2)
    return pts[:, 0], pts[:, 1]
