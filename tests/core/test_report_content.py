"""The client report's content gathered without Qt (issue 18): the
simulated two-epoch slope with a sliding block (its truth known), from its
result folders and from a site."""
import os
import shutil

import pytest

from rockphoto_plugin.app.report_content import content_from_folders, content_from_site
from rockphoto_plugin.core.deformation import simulate
from rockphoto_plugin.core.deformation.epochs import read_epoch
from rockphoto_plugin.core.errors import InputError


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    return simulate.site_scenario(str(tmp_path_factory.mktemp("content") / "north"))


def test_folders_content_matches_the_truth(scenario):
    c = content_from_folders(scenario["epochs"], scenario["compare"], scenario["ts_georef"],
                             scenario["ts_check"], scenario["crs"])
    assert c.site == "north"
    assert {r.target for r in c.moved} == set(scenario["block"])
    assert [r.target for r in c.displacements[:4]] == [r.target for r in c.moved]
    assert len(c.displacements) == 40 and c.level == "II"
    assert c.level_row()["action_ja"].startswith("変状・崩壊等の異常原因の調査")
    # the largest displacement is one of the block's, near its true 18 mm
    assert c.largest.target in scenario["block"]
    assert abs(c.largest.d_mm - 18.0) < 3 * c.largest.sigma_mm
    assert all(r.mdd_mm > r.sigma_mm for r in c.displacements)
    assert [e.sigma0 for e in c.epochs] == [read_epoch(p).sigma0 for p in scenario["epochs"]]
    assert {r.target for r in c.ts_check} == {"T12", "T28", "T33"}
    assert 0 < c.ts_rms_mm < 15 and 0 < c.georef_rms_mm < 10
    assert c.crs == "EPSG:6677" and "Plane Rectangular CS IX" in c.crs_name
    assert {a.target for a in c.alerts} == set(scenario["block"])
    assert set(c.series) == set(scenario["block"])
    assert not c.forecast["accelerating"]              # two epochs: no forecast
    names = {lyr.name for lyr in c.layers.layers}
    assert {"face_displacements", "displacements", "ts_points"} <= names


def test_one_epoch_is_a_report_without_displacements(scenario):
    c = content_from_folders(scenario["epochs"][:1])
    assert not c.compared and c.level is None and c.layers is not None


def test_bad_folders(scenario, tmp_path):
    other = str(tmp_path / "elsewhere")
    shutil.copytree(scenario["epochs"][1], other)
    with pytest.raises(InputError, match="not one of the comparison's epochs"):
        content_from_folders([scenario["epochs"][0], other], scenario["compare"])
    with pytest.raises(InputError, match="reference epoch"):
        content_from_folders(scenario["epochs"][::-1], scenario["compare"])
    with pytest.raises(InputError, match="give the compare output folder"):
        content_from_folders(scenario["epochs"])
    with pytest.raises(InputError, match="CRS"):
        content_from_folders(scenario["epochs"], scenario["compare"], scenario["ts_georef"])


def test_site_content(scenario, tmp_path):
    from tests.site_fixtures import site_with_runs
    path = str(tmp_path / "site.gpkg")
    names = site_with_runs(path, scenario)
    c = content_from_site(path, client="client", surveyor="surveyor")
    assert [e.name for e in c.epochs] == names
    assert {r.target for r in c.moved} == set(scenario["block"]) and c.level == "II"
    assert c.site == "north slope" and c.client == "client"
    assert c.epochs[0].date.isoformat().startswith("2024-04-01")
    with pytest.raises(InputError, match="no epoch 'x'"):
        content_from_site(path, ["x"])
    assert os.path.isfile(path)


def test_a_run_keeps_its_lens_model_and_split_check():
    """Issue 20: the report's method section states the lens model chosen and
    the external precision check of a run (from its summary)."""
    from rockphoto_plugin.app.report_content import _run_from_summary
    summary = {"sigma0": 1.01, "lens_model": {"model": "default", "kept": ["b"]},
               "split_check": {"key": "camera", "ratio": 1.07, "common_targets": 120}}
    run = _run_from_summary("e1", summary, 120)
    assert run.lens_model["kept"] == ["b"]
    assert run.split_check["ratio"] == 1.07
    assert _run_from_summary("e1", {"sigma0": 1.0}, 3).split_check is None
