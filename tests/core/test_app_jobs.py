"""The application layer's typed jobs on a site (issue 9): adjust an epoch
and keep the run; cancel and keep nothing; a click refined to the target's
sub-pixel centre."""
import os

import numpy as np
import pytest

from rockphoto_plugin.app.jobs import (AdjustEpochRequest, Cancelled, adjust_epoch,
                                       refine_click)
from rockphoto_plugin.app.site_store import SiteError, create_site, import_project_files, \
    open_site
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera

from job_feedback import Feedback

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                     "scalebars")]


@pytest.fixture
def site_path(tmp_path):
    with create_site(tmp_path / "site.gpkg", "slope") as site:
        import_project_files(site, "2026-10", *FILES[:3], scalebars=FILES[3])
        return site.path


def test_adjust_epoch_keeps_a_run(site_path):
    fb = Feedback()
    out = adjust_epoch(AdjustEpochRequest(site_path, "2026-10"), fb)
    assert out.summary["converged"] and 0.9 < out.summary["sigma0"] < 1.1
    assert fb.steps[-1] == (1.0, "done")
    with open_site(site_path) as site:
        runs = site.runs("2026-10")
    assert [r["id"] for r in runs] == [out.run_id]
    assert runs[0]["summary"]["sigma_XYZ"] == pytest.approx(out.summary["sigma_XYZ"])


def test_cancelled_adjustment_writes_nothing(site_path):
    with pytest.raises(Cancelled):
        adjust_epoch(AdjustEpochRequest(site_path, "2026-10"), Feedback(cancel_after=2))
    with open_site(site_path) as site:
        assert site.runs("2026-10") == []


def test_bad_requests(site_path):
    with pytest.raises(SiteError, match="no epoch 'x'"):
        adjust_epoch(AdjustEpochRequest(site_path, "x"))
    with pytest.raises(ValueError, match="calib"):
        adjust_epoch(AdjustEpochRequest(site_path, "2026-10", calib="c,zz"))


def test_click_is_refined_to_the_sub_pixel_centre():
    camera = Camera("sim", 800, 600, 0.01, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    scene = R.flat_panel_scene(5, 4, 0.1, 0.012)
    img, truth = R.render_photo(scene, camera, R.look_at((0.1, 0.05, 1.2), (0, 0, 0)),
                                noise=0.005, blur_px=0.8, seed=3)
    t = truth[7]
    got = refine_click(img, t["col_area_px"] + 3.2, t["row_area_px"] - 2.1)
    assert got is not None and got.polarity == "bright"
    assert np.hypot(got.col_px - t["col_area_px"], got.row_px - t["row_area_px"]) < 0.05
    assert 0 < got.sigma_px < 0.1 and got.diameter_px > 5
    # a click between the targets finds nothing near enough
    assert refine_click(img, t["col_area_px"] + 33, t["row_area_px"] + 1, search_px=10) is None
