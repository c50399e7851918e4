"""Real photos: our dot centres against PhotoModeler's marked points on all
21 camcal photos (black dots on white; skipped when ../shared/datasets is
absent).

PhotoModeler's origin is the corner of the top-left pixel (subtract 0.5).
Its marks are also in a pixel frame scaled by about 1.00022 (columns) and
1.00031 (rows) about the image centre -- a property of PhotoModeler's frame
(the same on every photo), not of the detector: one 6-parameter affine for
the whole set, fitted to all matched points, takes it out, after which the
two sets of centres agree to a few hundredths of a pixel.
"""
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial import cKDTree

from rockphoto_plugin.core.photos import read_photo
from rockphoto_plugin.core.targets.detection import detect_targets

ROOT = Path(__file__).resolve().parents[3] / ".." / "shared" / "datasets" / "dbat"
SCRIPT = ROOT / "data" / "script" / "camcaldemo"
pytestmark = pytest.mark.skipif(not (SCRIPT / "measurements" / "markpts.txt").exists(),
                                reason="shared datasets absent")


def _rows(path):
    return [line for line in path.open() if not line.startswith("#") and line.strip()]


@pytest.fixture(scope="module")
def matched():
    imgs = [line.split(",")[1].strip() for line in _rows(SCRIPT / "images" / "images.txt")]
    mp = np.array([[float(x) for x in line.split(",")]
                   for line in _rows(SCRIPT / "measurements" / "markpts.txt")])
    ours, theirs, centroid, found, total = [], [], [], 0, 0
    for k, rel in enumerate(imgs, 1):
        ts = detect_targets(read_photo(str(ROOT / rel)).gray, "dark", max_diameter_px=80)
        fit = np.isfinite(ts.col_ellipse) & np.isfinite(ts.row_ellipse)
        c = np.where(fit, ts.col_ellipse, ts.col)          # as the detect command
        r = np.where(fit, ts.row_ellipse, ts.row)
        m = mp[mp[:, 0] == k]
        d, j = cKDTree(np.stack([c, r], 1)).query(m[:, 2:4] - 0.5, distance_upper_bound=2.0)
        ok = np.isfinite(d)
        found += int(ok.sum())
        total += len(m)
        ours.append(np.stack([c[j[ok]], r[j[ok]]], 1))
        centroid.append(np.stack([ts.col[j[ok]], ts.row[j[ok]]], 1))
        theirs.append(m[ok, 2:4] - 0.5)
    return (np.concatenate(ours), np.concatenate(theirs), np.concatenate(centroid), found,
            total, len(imgs))


def _affine_residuals(ours, theirs):
    a = np.column_stack([np.ones(len(theirs)), theirs])
    x = np.linalg.lstsq(a, ours, rcond=None)[0]
    return np.hypot(*(ours - a @ x).T), x


def test_camcal_found_and_raw_distance(matched):
    ours, theirs, _, found, total, n_img = matched
    assert n_img == 21
    assert found / total >= 0.98, found / total
    dist = np.hypot(*(ours - theirs).T)
    assert np.median(dist) < 0.2
    assert np.percentile(dist, 95) < 0.35


def test_camcal_agrees_after_photomodelers_frame_scale(matched):
    ours, theirs, centroid, _, _, _ = matched
    res, x = _affine_residuals(ours, theirs)
    # the frame: a scale of 2–4e-4 per axis, no rotation or shear to speak of
    assert 1.0001 < x[1, 0] < 1.0005 and 1.0001 < x[2, 1] < 1.0005
    assert abs(x[2, 0]) < 5e-5 and abs(x[1, 1]) < 5e-5
    assert np.median(res) <= 0.05, np.median(res)
    assert np.percentile(res, 95) <= 0.13, np.percentile(res, 95)
    # on these large (30–45 px), sharp JPEG dots the edge-ellipse centre is
    # the better one; the centroid of eq. 4.1.1 is kept as the alternative
    res_c, _ = _affine_residuals(centroid, theirs)
    assert np.median(res) < np.median(res_c)
