"""Real photos: our dot centres against PhotoModeler's marked points
(camcal, 21 photos; skipped when ../shared/datasets is absent)."""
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


def camcal_offsets(n_images=21):
    """(offsets (k,2) ours − PhotoModeler for matched points, found, total)."""
    imgs = [line.split(",")[1].strip() for line in (SCRIPT / "images" / "images.txt").open()
            if not line.startswith("#") and line.strip()]
    mp = np.array([[float(x) for x in line.split(",")]
                   for line in (SCRIPT / "measurements" / "markpts.txt").open()
                   if not line.startswith("#") and line.strip()])
    offs, found, total = [], 0, 0
    for k, rel in list(enumerate(imgs, 1))[:n_images]:
        ts = detect_targets(read_photo(str(ROOT / rel)).gray, "dark", max_diameter_px=80)
        m = mp[mp[:, 0] == k]
        d, j = cKDTree(np.stack([ts.col_ellipse, ts.row_ellipse], 1)).query(
            m[:, 2:4] - 0.5, distance_upper_bound=2.0)
        ok = np.isfinite(d)
        found += ok.sum()
        total += len(m)
        offs.append(np.stack([ts.col_ellipse[j[ok]] - m[ok, 2],
                              ts.row_ellipse[j[ok]] - m[ok, 3]], 1))
    return np.concatenate(offs), found, total


def test_camcal_against_photomodeler():
    off, found, total = camcal_offsets(4)
    # PhotoModeler's origin is the corner of the top-left pixel: median offset −0.5 px
    med = np.median(off, 0)
    assert np.all(np.abs(med + 0.5) < 0.1), med
    dist = np.hypot(*(off + 0.5).T)
    assert np.median(dist) < 0.2
    assert np.percentile(dist, 95) < 0.4
    assert found / total > 0.75
