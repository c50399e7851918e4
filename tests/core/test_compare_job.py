"""Epochs of a site compared (issue 9: comparison as a job the desktop runs
in a task): two adjusted epochs of a simulated slope, four targets moved by
25 mm between them, the others still."""
import numpy as np
import pytest

from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs
from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.site_store import (Bar, Epoch, Observation, Photo, SiteError,
                                             create_site, open_site)
from rockphoto_plugin.core import simulate


def _store_network(site, epoch, date, net):
    site.add_epoch(Epoch(epoch, date))
    for j, name in enumerate(net.image_names):
        site.add_photo(Photo(epoch, name, net.cameras[net.image_camera[j]].name))
    for o in range(net.n_obs):
        site.set_observation(Observation(epoch, net.image_names[net.obs_image[o]],
                                         net.target_names[net.obs_target[o]],
                                         float(net.obs_px[o, 0]), float(net.obs_px[o, 1]),
                                         float(net.obs_sigma_px[o])))


@pytest.fixture(scope="module")
def site_path(tmp_path_factory):
    sim = simulate.slope(seed=5, n_targets=40, n_stations=4, n_scalebars=0)
    net0 = sim.network
    moved = sim.true_points.copy()
    moved[:4] += [0.0, -0.025, 0.010]
    cam = net0.cameras[0]
    net1, used = simulate.observe([cam], net0.image_camera, sim.true_eo, moved, 0.1,
                                  np.random.default_rng(9), image_names=net0.image_names,
                                  target_names=net0.target_names)
    path = str(tmp_path_factory.mktemp("site") / "site.gpkg")
    with create_site(path, "slope") as site:
        site.put_camera(cam)
        _store_network(site, "2026-09", "2026-09-01", net0)
        _store_network(site, "2026-10", "2026-10-01", net1)
        a, b = net0.target_names[10], net0.target_names[30]
        length = float(np.linalg.norm(sim.true_points[10] - sim.true_points[30]))
        site.add_scalebar(Bar(a, b, length, 0.0005))
    for e in ("2026-09", "2026-10"):
        adjust_epoch(AdjustEpochRequest(path, e, calib="none"))
    return path, [net0.target_names[i] for i in range(4)]


def test_moved_targets_are_found_and_the_others_are_not(site_path, tmp_path):
    path, moved = site_path
    res = compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-10"],
                                              out=str(tmp_path / "cmp")))
    assert set(moved) <= set(res.significant)
    assert len(set(res.significant) - set(moved)) <= 1
    d = {r["target"]: r for r in res.displacements}
    assert abs(d[moved[0]]["d_m"] - np.hypot(0.025, 0.010)) < 0.005
    assert res.overall_level in ("II", "III", "IV")
    assert (tmp_path / "cmp" / "displacements.csv").is_file()
    assert res.messages[0].startswith("compare: 2026-10 against 2026-09")


def test_bad_requests(site_path):
    path, _ = site_path
    with open_site(path) as site:
        site.add_epoch(Epoch("2026-11"))
    with pytest.raises(SiteError, match="no adjustment run"):
        compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-11"]))
    with pytest.raises(ValueError, match="also among"):
        compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-09"]))
