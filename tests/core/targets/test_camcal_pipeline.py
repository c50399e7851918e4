"""Real photos (DBAT camcal, 21 photos of a PhotoModeler calibration sheet):
our detection plus the bundle adjustment with the four fixed control points
1001–1004 against DBAT's sigma0 0.16148 px.  Skipped when
``../shared/datasets`` is absent; nothing is copied into the repository.

Correspondence here is BY NEAREST PHOTOMODELER MARK (within 2 px), not by
our matching: PhotoModeler's coded targets are not our ring codes and its
square sheet has a four-fold symmetry, so this test checks only the
centring of our detector (our centres replace PhotoModeler's in DBAT's
own network), not the identification."""
import csv
import os
import sys
from collections import Counter

import numpy as np
import pytest
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
import dbat_data  # noqa: E402

from rockphoto_plugin.core.jobs import run_adjust  # noqa: E402
from rockphoto_plugin.core.photos import read_photo  # noqa: E402
from rockphoto_plugin.core.targets.detection import detect_targets  # noqa: E402

pytestmark = pytest.mark.skipif(dbat_data.data_root() is None,
                                reason="DBAT data not found in ../shared/datasets/dbat")
DBAT_SIGMA0_PX = 0.16148


def _camcal_project(tmp_path):
    """Our input files of camcal, the photo path of each image and
    PhotoModeler's marks (as observation rows)."""
    files = dbat_data.write_camcal(str(tmp_path))
    root = dbat_data.data_root()
    paths = {os.path.splitext(os.path.basename(r[1]))[0]: os.path.join(os.path.dirname(root), r[1])
             for r in dbat_data._table(os.path.join(root, "script", "camcaldemo", "images",
                                                    "images.txt"))}
    with open(files["observations"], newline="") as fh:
        marks = list(csv.DictReader(fh))
    return files, paths, marks


def _adjust_camcal(files, rows, out):
    """Adjust our observation rows (image, target, col, row) of camcal with the
    four fixed control points and DBAT's parameter set, no rejection."""
    with open(files["observations"], "w", newline="") as fh:
        fh.write("image,target,col_px,row_px,sigma_px\n")
        for r in rows:
            fh.write("%s,%s,%.4f,%.4f,0.1\n" % r)
    return run_adjust(files["cameras"], files["images"], files["observations"], str(out),
                      control=files["control"], datum="control",
                      calib="c,xp,yp,k1,k2,k3,p1,p2,b1", sigma_px=0.1, reject=False)


def test_camcal_detection_nearest_mark_reproduces_dbat_sigma0(tmp_path):
    files, paths, marks = _camcal_project(tmp_path)
    rows, found = [], 0
    for img in sorted({m["image"] for m in marks}):
        ts = detect_targets(read_photo(paths[img]).gray, "dark", max_diameter_px=80)
        col = np.where(np.isfinite(ts.col_ellipse), ts.col_ellipse, ts.col)
        row = np.where(np.isfinite(ts.row_ellipse), ts.row_ellipse, ts.row)
        tree = cKDTree(np.stack([col, row], 1))
        for m in (m for m in marks if m["image"] == img):
            # PhotoModeler's origin is the top-left pixel's corner: −0.5 px in ours
            d, j = tree.query((float(m["col_px"]) - 0.5, float(m["row_px"]) - 0.5),
                              distance_upper_bound=2.0)
            if np.isfinite(d):
                found += 1
                rows.append((img, m["target"], col[j] + 0.5, row[j] + 0.5))
    s = _adjust_camcal(files, rows, tmp_path / "o")
    print("camcal: %d of %d PhotoModeler marks found; sigma0 %.5f px (DBAT %.5f), "
          "redundancy %d" % (found, len(marks), s["sigma0_px"], DBAT_SIGMA0_PX,
                             s["redundancy"]))
    assert found >= 0.95 * len(marks)
    assert abs(s["sigma0_px"] / DBAT_SIGMA0_PX - 1) < 0.10, s["sigma0_px"]


def test_camcal_own_identification_reproduces_dbat_sigma0(tmp_path):
    """Our own identification (ring-segment codes of the four control
    targets, planar resection, projected sheet grid: module
    ``sheet_identification``); PhotoModeler's marks only SCORE the labels
    afterwards (nearest mark within 2 px, our grid label → majority mark id).
    Photos whose controls cannot be identified would be dropped, not guessed;
    all 21 must be identified (in three of them a centre dot crowded by its
    ring is rejected by the detector and found as a dark blob)."""
    from rockphoto_plugin.core.targets import sheet_identification as si
    files, paths, marks = _camcal_project(tmp_path)
    sheet = si.photomodeler_sheet()
    rows, scored, dropped = [], [], []
    for img in sorted(paths):
        gray = read_photo(paths[img]).gray
        ts = detect_targets(gray, "dark", max_diameter_px=80)
        try:
            idx, ids, _ = si.label_photo(gray, ts, sheet, dbat_data.CAMCAL_C0,
                                         dbat_data.CAMCAL_SENSOR_H / dbat_data.CAMCAL_SIZE[1],
                                         dbat_data.CAMCAL_SIZE)
        except si.SheetIdentificationError as exc:
            dropped.append((img, str(exc)))
            continue
        col = np.where(np.isfinite(ts.col_ellipse), ts.col_ellipse, ts.col)
        row = np.where(np.isfinite(ts.row_ellipse), ts.row_ellipse, ts.row)
        mine = [m for m in marks if m["image"] == img]
        tree = cKDTree([(float(m["col_px"]) - 0.5, float(m["row_px"]) - 0.5) for m in mine])
        for k, lab in zip(idx, ids):
            rows.append((img, lab, col[k] + 0.5, row[k] + 0.5))
            d, j = tree.query((col[k], row[k]))
            scored.append((lab, mine[j]["target"] if d < 2.0 else None))
    labels = {lab for lab, _ in scored}
    major = {lab: Counter(pm for la, pm in scored if la == lab).most_common(1)[0][0]
             for lab in labels}
    agree = sum(pm is not None and pm == major[lab] for lab, pm in scored) / len(scored)
    s = _adjust_camcal(files, rows, tmp_path / "o")
    with open(str(tmp_path / "o" / "cameras.csv"), newline="") as fh:
        c = [float(r["value"]) for r in csv.DictReader(fh) if r["param"] == "c_mm"][0]
    print("camcal own ids: %d photos (dropped %s), %d observations, label agreement with "
          "PhotoModeler %.4f; sigma0 %.5f px (DBAT %.5f), c %.4f mm (DBAT %.4f), redundancy %d"
          % (len(paths) - len(dropped), dropped, len(rows), agree, s["sigma0_px"],
             DBAT_SIGMA0_PX, c, dbat_data.CAMCAL_PUBLISHED["c"], s["redundancy"]))
    assert abs(c - dbat_data.CAMCAL_PUBLISHED["c"]) < 0.01, c
    assert not dropped, dropped
    assert all(major[c] == c for c in sheet.codes.values())        # controls by their codes
    assert len(set(major.values())) == len(major)                  # one PM id per label
    assert agree >= 0.999
    assert abs(s["sigma0_px"] / DBAT_SIGMA0_PX - 1) < 0.10, s["sigma0_px"]
