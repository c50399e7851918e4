"""The monitoring chain with the full self-calibration on the simulated
slope of site_with_renumbered_targets (4 stations, one 14 m scale bar):
exactly the 4 moved targets are significant (an alignment that kept each
epoch's scale flagged 4 stable ones too: their scale errors, ~1e-4 or ~3 mm
at the edge of the face, are common to all targets and not in the per-target
covariance blocks)."""
from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs
from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.target_names import NameTargetsRequest, name_targets_after
from rockphoto_plugin.core.camera_model import DEFAULT_CALIB
from tests.site_fixtures import site_with_renumbered_targets


def test_self_calibrated_epochs_flag_only_the_moved_targets(tmp_path):
    p = str(tmp_path / "s.gpkg")
    _truth, moved, _gone = site_with_renumbered_targets(p)
    for e in ("2026-09", "2026-10"):
        r = adjust_epoch(AdjustEpochRequest(p, e, calib=DEFAULT_CALIB, sigma_px=0.1))
        assert 0.9 < r.summary["sigma0"] < 1.1
    name_targets_after(NameTargetsRequest(p, "2026-10"))
    c = compare_epochs(CompareEpochsRequest(p, "2026-09", ["2026-10"]))
    assert sorted(c.significant) == sorted(moved)
    assert c.report["alignment"]["epochs"][0]["transformation_kind"] == "similarity"
