"""Issue 16.7: the site imports observations and stores results in bulk
(one statement each).  What goes in and what the engine gets back must be
what the one-by-one paths gave: the same network, every stored value of
the run, all or nothing on a bad observation."""
import os
import sqlite3

import numpy as np
import pytest

from rockphoto_plugin.app.site_store import (Epoch, Observation, Photo, SiteError, create_site,
                                             import_project_files)
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.project_files import read_cameras, read_network

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]


@pytest.fixture
def site(tmp_path):
    store = create_site(tmp_path / "site.gpkg", "bulk")
    yield store
    store.close()


def empty_epoch(site):
    site.put_camera(read_cameras(FILES[0])[0])
    site.add_epoch(Epoch("e1"))
    for p in ("P1", "P2"):
        site.add_photo(Photo("e1", p, "D7500_18mm"))


def test_a_bad_observation_stores_none_of_them(site):
    empty_epoch(site)
    good = [Observation("e1", "P1", "T%d" % k, 10.0 + k, 20.0, 0.1) for k in range(5)]
    for bad, field in ((Observation("e1", "P2", "X", 1.0, 2.0, -0.1), "sigma_px"),
                       (Observation("e1", "P2", "X", float("inf"), 2.0), "col_px"),
                       (Observation("e1", "P2", "X", 1.0, 2.0, source="guessed"), "source"),
                       (Observation("e1", "P9", "X", 1.0, 2.0), "photo")):
        with pytest.raises(SiteError) as exc:
            site.set_observations(good[:3] + [bad] + good[3:])
        assert exc.value.field == field
        assert site.observations("e1") == []


def test_observations_replace_those_of_their_target_and_photo(site):
    empty_epoch(site)
    site.set_observations([Observation("e1", "P1", "T1", 1.0, 2.0, None, "detected", "ring12",
                                       {"diameter_px": 9.5}),
                           Observation("e1", "P2", "T1", 3.0, 4.0, 0.2, "clicked")])
    site.set_observations([Observation("e1", "P1", "T1", 1.5, 2.5, 0.3, "edited")])
    got = {(o.photo, o.target): o for o in site.observations("e1")}
    assert len(got) == 2
    p1 = got["P1", "T1"]
    assert (p1.col_px, p1.row_px, p1.sigma_px, p1.source, p1.extra) == (1.5, 2.5, 0.3, "edited",
                                                                        {})
    p2 = got["P2", "T1"]
    assert (p2.col_px, p2.row_px, p2.sigma_px, p2.source) == (3.0, 4.0, 0.2, "clicked")


def test_imported_network_equals_the_files_network_exactly(site, tmp_path):
    # a sigma column with gaps: the rows without one take the run's a-priori sigma
    lines = open(FILES[2], encoding="utf-8").read().splitlines()
    obs = tmp_path / "observations.csv"
    obs.write_text("\n".join([lines[0] + ",sigma_px,kind"] + [
        r + (",0.25,ring12" if k % 3 == 0 else ",,") for k, r in enumerate(lines[1:])]) + "\n",
        encoding="utf-8")
    import_project_files(site, "e", FILES[0], FILES[1], str(obs))
    net = site.network("e", default_sigma_px=0.1)
    ref = read_network(FILES[0], FILES[1], str(obs), sigma_px=0.1)
    order = sorted(range(ref.n_obs), key=lambda o: (ref.image_names[ref.obs_image[o]],
                                                    ref.target_names[ref.obs_target[o]]))
    assert net.image_names == ref.image_names
    assert [net.target_names[t] for t in net.obs_target] == \
        [ref.target_names[ref.obs_target[o]] for o in order]
    assert [net.image_names[i] for i in net.obs_image] == \
        [ref.image_names[ref.obs_image[o]] for o in order]
    assert np.array_equal(net.obs_px, ref.obs_px[order])
    assert np.array_equal(net.obs_sigma_px, ref.obs_sigma_px[order])
    assert net.obs_image.dtype == ref.obs_image.dtype == net.obs_target.dtype
    kinds = {(o.photo, o.target): o.kind for o in site.observations("e")}
    assert sorted(set(kinds.values())) == ["", "ring12"]
    assert kinds[ref.image_names[ref.obs_image[0]], ref.target_names[ref.obs_target[0]]] == \
        "ring12"


def test_stored_run_holds_every_value_of_the_result(site):
    import_project_files(site, "e", *FILES)
    res = adjust(site.network("e"))
    run = site.save_adjustment("e", res)
    db = sqlite3.connect(site.path)
    net = res.network
    pts = {r[0]: r[1:] for r in db.execute(
        "SELECT target, x, y, z, cxx, cxy, cxz, cyy, cyz, czz, datum FROM "
        "rockphoto_result_points WHERE run_id = ?", (run,))}
    used = np.flatnonzero(res.point_used)
    assert set(pts) == {net.target_names[t] for t in used}
    datum = res.datum_points if res.datum_points is not None else np.zeros(net.n_targets, bool)
    for t in used:
        c = res.precision.point_cov[t]
        want = (*res.state.points[t], c[0, 0], c[0, 1], c[0, 2], c[1, 1], c[1, 2], c[2, 2],
                int(datum[t]))
        assert pts[net.target_names[t]] == tuple(float(v) for v in want[:-1]) + (want[-1],)
    res_rows = db.execute("SELECT photo, target, v_col_px, v_row_px, rejected FROM "
                          "rockphoto_result_residuals WHERE run_id = ? ORDER BY rowid",
                          (run,)).fetchall()
    assert len(res_rows) == net.n_obs
    for o, (photo, target, vc, vr, rejected) in enumerate(res_rows):
        assert (photo, target) == (net.image_names[net.obs_image[o]],
                                   net.target_names[net.obs_target[o]])
        v = res.residual_px[o]
        assert (vc, vr) == tuple(float(x) if np.isfinite(x) else None for x in v)
        assert rejected == (0 if res.active[o] else 1)
    assert sum(r[4] for r in res_rows) == int((~res.active).sum()) > 0
    db.close()
