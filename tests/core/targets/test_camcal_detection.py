"""Real photos: our dot centres against PhotoModeler's marked points on all
21 camcal photos (black dots on white; skipped when ../shared/datasets is
absent).

PhotoModeler's origin is the corner of the top-left pixel (subtract 0.5).
The photos are measured in their green band (``read_photo``'s default):
lateral chromatic aberration of this lens scales the red image by ~6e-4
and the blue by ~3e-4 about the centre against the green one, so the grey
(luma) mix puts the centres 0.2-0.3 px off PhotoModeler's marks at the edge
of the frame.  In the green band the two sets of centres agree to a few
hundredths of a pixel after one affine for the whole set, and to well under
0.1 px (median) without it.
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
    """Data lines of a DBAT text file."""
    return [line for line in path.open() if not line.startswith("#") and line.strip()]


def _marks():
    imgs = [line.split(",")[1].strip() for line in _rows(SCRIPT / "images" / "images.txt")]
    mp = np.array([[float(x) for x in line.split(",")]
                   for line in _rows(SCRIPT / "measurements" / "markpts.txt")])
    return imgs, mp


def _match(channel, photos=None):
    imgs, mp = _marks()
    ours, theirs, centroid, found, total = [], [], [], 0, 0
    for k, rel in enumerate(imgs, 1):
        if photos is not None and k not in photos:
            continue
        ts = detect_targets(read_photo(str(ROOT / rel), channel).gray, "dark",
                            max_diameter_px=80)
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


@pytest.fixture(scope="module")
def matched():
    return _match("green")


def _affine_residuals(ours, theirs):
    a = np.column_stack([np.ones(len(theirs)), theirs])
    x = np.linalg.lstsq(a, ours, rcond=None)[0]
    return np.hypot(*(ours - a @ x).T), x


def test_camcal_found_and_raw_distance(matched):
    ours, theirs, _, found, total, n_img = matched
    assert n_img == 21
    assert found / total >= 0.98, found / total            # aim ≥ 95 %
    dist = np.hypot(*(ours - theirs).T)
    assert np.median(dist) <= 0.1, np.median(dist)          # aim ≤ 0.1 px (0.068 measured)
    assert np.percentile(dist, 95) < 0.2, np.percentile(dist, 95)


def test_camcal_agrees_after_one_affine(matched):
    ours, theirs, centroid, _, _, _ = matched
    res, x = _affine_residuals(ours, theirs)
    # green band and PhotoModeler's frame: scale within 1.5e-4, no rotation/shear
    assert abs(x[1, 0] - 1) < 1.5e-4 and abs(x[2, 1] - 1) < 1.5e-4
    assert abs(x[2, 0]) < 5e-5 and abs(x[1, 1]) < 5e-5
    assert np.median(res) <= 0.05, np.median(res)
    assert np.percentile(res, 95) <= 0.13, np.percentile(res, 95)
    # on these large (30–45 px), sharp JPEG dots the edge-ellipse centre is
    # the better one; the centroid of eq. 4.1.1 is kept as the alternative
    res_c, _ = _affine_residuals(centroid, theirs)
    assert np.median(res) < np.median(res_c)


def test_camcal_lateral_chromatic_aberration_between_bands():
    """Our red and blue centres against our own green ones (no PhotoModeler):
    the lens scales the red image by 4-8e-4, the blue by 2-5e-4 about the
    centre -- the reason one band is measured and luma is not the default."""
    photos = {1, 6, 11, 16, 21}
    green = _match("green", photos)
    for band, lo, hi in (("red", 4e-4, 8e-4), ("blue", 2e-4, 5e-4)):
        other = _match(band, photos)
        a, b = green[1], other[1]                     # PhotoModeler's marks pair them up
        common = {tuple(p): i for i, p in enumerate(np.round(b, 4))}
        pairs = [(i, common[tuple(p)]) for i, p in enumerate(np.round(a, 4))
                 if tuple(p) in common]
        gi, oi = np.array(pairs).T
        centre = np.array([2272, 1704]) / 2.0 - 0.5
        g, o = green[0][gi] - centre, other[0][oi] - centre
        scale = np.sum(g * o) / np.sum(g * g)
        assert lo < scale - 1 < hi, (band, scale)
