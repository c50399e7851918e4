"""Real data with published results: the DBAT camcal and ROMA projects
(Börlin & Grussenmeyer, DBAT 0.9.2.0), read from ``../shared/datasets/dbat``.

Skipped when the data are absent (a fresh clone has no ``../shared``).  The
projects are converted by ``tests/dbat_data.py`` into our CSV input files and
adjusted through ``jobs.run_adjust`` (the real files and the real output
folder) when it exists, else through ``adjustment.adjust``.  No blunder
rejection: DBAT rejects nothing either.

What differs from DBAT, and how the comparison allows for it:

* principal point: DBAT's (px, py) are mm from the origin of its pixel frame,
  y down, with its own pixel width (``pixel·(1+aspect)``); we compare at the
  same place of the measurement frame (``dbat_data.dbat_pp_in_our_mm``) — the
  half-pixel difference of the pixel origins does not enter because DBAT's
  x, y are fed unchanged as our col_px, row_px;
* DBAT's aspect scales x before the lens correction, our b1 after it: K1…P2
  and xp differ by O(aspect) (≈ 4e-4 relative, ≈ 0.45 px for xp on camcal);
* DBAT's datum for ROMA fixes photo 1 and one coordinate of a second photo,
  ours is inner constraints on the points: sigma0 and the interior
  parameters do not depend on the datum;
* camcal with b2 (skew) free: DBAT has no skew term.  b2 comes out at
  −4.5e-4 ± 2.3e-5 (20 sigma), lowers sigma0 by 4.9 % and moves c by
  −0.0046 mm; see ``test_camcal_affinity_b1_b2``.
"""
import csv
import importlib
import json
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import dbat_data  # noqa: E402

pytestmark = pytest.mark.skipif(dbat_data.data_root() is None,
                                reason="DBAT data not found in ../shared/datasets/dbat")


def _module(name):
    try:
        return importlib.import_module(name)
    except ImportError:
        return None


def _run(files, out_dir, datum, calib, sigma_px):
    """Adjust one converted project; returns (summary, {param: (value, sigma)})."""
    jobs = _module("rockphoto_plugin.core.jobs")
    if jobs is not None and hasattr(jobs, "run_adjust"):
        summary = jobs.run_adjust(files["cameras"], files["images"], files["observations"],
                                  str(out_dir), control=files.get("control"), datum=datum,
                                  calib=calib, sigma_px=sigma_px, reject=False)
        if not summary:
            with open(os.path.join(str(out_dir), "summary.json"), encoding="utf-8") as fh:
                summary = json.load(fh)
        params = {}
        with open(os.path.join(str(out_dir), "cameras.csv"), encoding="utf-8") as fh:
            for row in csv.DictReader(fh):
                sig = row.get("sigma") or "nan"
                params[row["param"].replace("_mm", "")] = (float(row["value"]), float(sig))
        return summary, params
    adjustment = _module("rockphoto_plugin.core.adjustment")
    if adjustment is None:
        pytest.skip("neither rockphoto_plugin.core.jobs nor .adjustment is available yet")
    from rockphoto_plugin.core.camera_model import INTERIOR_PARAMS
    from rockphoto_plugin.core.project_files import read_network
    net = read_network(files["cameras"], files["images"], files["observations"],
                       control=files.get("control"), sigma_px=sigma_px)
    res = adjustment.adjust(net, datum=datum, calib=calib, reject=False)
    summary = res.summary()
    sig = np.sqrt(np.diag(res.precision.interior_cov[0]))
    params = {p: (float(res.state.interior[0, k]), float("nan"))
              for k, p in enumerate(INTERIOR_PARAMS)}
    for kk, name in enumerate(res.free_params):
        params[name] = (params[name][0], float(sig[kk]))
    return summary, params


def _pixel(files):
    with open(files["cameras"], encoding="utf-8") as fh:
        row = next(csv.DictReader(fh))
    return int(row["width_px"]), int(row["height_px"]), float(row["pixel_size_mm"])


def _close(value, ref, rel):
    return abs(value - ref) <= rel * abs(ref)


# ----------------------------------------------------------------------
@pytest.fixture(scope="module")
def camcal_files(tmp_path_factory):
    return dbat_data.write_camcal(str(tmp_path_factory.mktemp("camcal")))


def test_camcal_dbat_parameter_set(camcal_files, tmp_path):
    """DBAT's own parameter set: c px py K1 K2 K3 P1 P2 + aspect (our b1);
    four fixed control points, sigma 0.1 px, same redundancy as DBAT's."""
    pub = dbat_data.published("camcal")
    summary, p = _run(camcal_files, tmp_path, "control", "c,xp,yp,k1,k2,k3,p1,p2,b1", 0.1)
    assert summary["redundancy"] == pub["redundancy"] == 3725
    assert _close(summary["sigma0_px"], pub["sigma0_px"], 0.05), summary["sigma0_px"]
    assert abs(p["c"][0] - pub["c"]) < 0.004, p["c"]
    w, h, pix = _pixel(camcal_files)
    xp0, yp0 = dbat_data.dbat_pp_in_our_mm(pub, w, h, pix)
    # DBAT's deviations are 0.00082 / 0.00098 mm; the aspect/b1 difference of
    # the models moves xp by ≈ 0.45 px (0.0014 mm)
    assert abs(p["xp"][0] - xp0) < 0.003, (p["xp"], xp0)
    assert abs(p["yp"][0] - yp0) < 0.003, (p["yp"], yp0)
    assert _close(p["k1"][0], pub["k1"], 0.01), (p["k1"], pub["k1"])
    assert _close(p["p1"][0], pub["p1"], 0.05), (p["p1"], pub["p1"])
    assert _close(p["p2"][0], pub["p2"], 0.05), (p["p2"], pub["p2"])
    assert _close(p["b1"][0], pub["aspect"], 0.10), (p["b1"], pub["aspect"])


def test_camcal_affinity_b1_b2(camcal_files, tmp_path):
    """The issue's calibration set with both affinity terms.  b2 (a shear DBAT
    does not model) is significant on these data, so sigma0 is lower than
    DBAT's (by 4.9 %) and c moves by −0.0046 mm; the issue's 0.004 mm bound on c
    is kept for DBAT's parameter set above and relaxed to 0.006 mm here."""
    pub = dbat_data.published("camcal")
    summary, p = _run(camcal_files, tmp_path, "control", "c,xp,yp,k1,k2,k3,p1,p2,b1,b2", 0.1)
    assert summary["redundancy"] == pub["redundancy"] - 1
    assert _close(summary["sigma0_px"], pub["sigma0_px"], 0.05), summary["sigma0_px"]
    assert summary["sigma0_px"] <= pub["sigma0_px"]          # one more parameter
    assert abs(p["c"][0] - pub["c"]) < 0.006, p["c"]
    assert _close(p["k1"][0], pub["k1"], 0.02), (p["k1"], pub["k1"])


@pytest.mark.slow
def test_roma(tmp_path):
    """ROMA: 60 photos, 26,321 points, no control (inner constraints on the
    points), c xp yp k1 k2 free, sigma 1 px."""
    pub = dbat_data.published("roma")
    files = dbat_data.write_roma(str(tmp_path / "in"))
    out = tmp_path / "out"
    out.mkdir()
    summary, p = _run(files, out, "inner-points", "c,xp,yp,k1,k2", 1.0)
    assert _close(summary["sigma0_px"], pub["sigma0_px"], 0.01), summary["sigma0_px"]
    assert abs(p["c"][0] - pub["c"]) < 0.01, p["c"]
    # redundancy 101,801 when every point is kept (one point may be left out
    # by the approximations from scratch: −1 per lost ray pair)
    assert abs(summary["redundancy"] - pub["redundancy"]) <= 10
    w, h, pix = _pixel(files)
    xp0, yp0 = dbat_data.dbat_pp_in_our_mm(pub, w, h, pix)
    # DBAT's deviations: 0.00195 / 0.00189 mm
    assert abs(p["xp"][0] - xp0) < 0.002, (p["xp"], xp0)
    assert abs(p["yp"][0] - yp0) < 0.002, (p["yp"], yp0)
    assert _close(p["k1"][0], pub["k1"], 0.005), (p["k1"], pub["k1"])
    assert _close(p["k2"][0], pub["k2"], 0.01), (p["k2"], pub["k2"])


@pytest.mark.slow
def test_roma_from_nominal_camera_only(tmp_path):
    """ROMA started from nothing but the nominal c (no distortion, 10 % at the
    corners in truth): the targets the first approximations cannot intersect
    are intersected again once the lens is adjusted, so every point is kept
    and the redundancy is DBAT's to the unit."""
    pub = dbat_data.published("roma")
    files = dbat_data.write_roma(str(tmp_path / "in"), prior_lens=False)
    out = tmp_path / "out"
    out.mkdir()
    summary, p = _run(files, out, "inner-points", "c,xp,yp,k1,k2", 1.0)
    assert summary["redundancy"] == pub["redundancy"]
    assert _close(summary["sigma0_px"], pub["sigma0_px"], 0.01), summary["sigma0_px"]
    assert abs(p["c"][0] - pub["c"]) < 0.01, p["c"]
    assert _close(p["k1"][0], pub["k1"], 0.005), (p["k1"], pub["k1"])


# the default adjustment of ROMA from the nominal lens as the code before the
# speed work of issue 11 gave it (a regression guard for the faster kernels:
# same sigma0, same point covariances to 1e-6, same rejections)
# Re-pinned 2026-12-24: σXYZ were 5.3e-4 relative higher in the first pin (2026-12-16);
# the pinning commit itself (e8eec7c) gives today's values on this machine and on CI,
# with 1 or 2 BLAS threads alike (sigma0 unchanged to 1e-11), so the old numbers came
# from a state of the data or code that no longer exists, not from a change in the engine.
ROMA_NOMINAL = {
    False: dict(sigma0=0.5827686102751422, rejected=0,
                sigma_xyz=(0.002023270204190582, 0.002064395884749015, 0.002479684266295794)),
    True: dict(sigma0=0.5823694680667238, rejected=2,
               sigma_xyz=(0.0020210855223437105, 0.002062357957078839, 0.0024769777081488243)),
}


@pytest.mark.slow
@pytest.mark.parametrize("reject", [False, True], ids=["no-reject", "snooping"])
def test_roma_default_adjustment_unchanged(tmp_path, reject):
    """sigma0 to 1e-9, σX σY σZ to 1e-6 relative, the same rejections, and the
    redundancy numbers adding up to the redundancy (eq. 3.6.14)."""
    from rockphoto_plugin.core.adjustment import adjust
    from rockphoto_plugin.core.project_files import read_network
    files = dbat_data.write_roma(str(tmp_path / "in"), prior_lens=False)
    net = read_network(files["cameras"], files["images"], files["observations"], sigma_px=1.0)
    res = adjust(net, datum="inner-points", calib="c,xp,yp,k1,k2", reject=reject)
    ref = ROMA_NOMINAL[reject]
    pr = res.precision
    assert abs(pr.sigma0 - ref["sigma0"]) < 1e-9 * ref["sigma0"], pr.sigma0
    np.testing.assert_allclose(pr.sigma_xyz[:3], ref["sigma_xyz"], rtol=1e-6)
    assert len(res.rejected) == ref["rejected"]
    assert abs(np.nansum(pr.redundancy_numbers) - pr.redundancy) < 1e-6 * pr.redundancy
    if reject:
        sn = res.summary()["snooping"]
        assert sn["stop"] == "fixed point"
        assert abs(sn["sigma0_before"] - ROMA_NOMINAL[False]["sigma0"]) < 1e-9
