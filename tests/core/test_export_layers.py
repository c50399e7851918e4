"""The export job (app.export_job, app.map_layers, app.gpkg_layers) on the
simulated slope: two epochs, a sliding block of four targets, total-station
points in JGD2011 / Japan Plane Rectangular CS IX written X = north."""
import json
import os
import sqlite3

import numpy as np
import pytest

from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
from rockphoto_plugin.app.gpkg_layers import layer_names, read_features
from rockphoto_plugin.core.errors import InputError
from tests.gpkg_validation import assert_valid_gpkg
from tests.site_fixtures import exported_scenario, site_with_runs


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    return exported_scenario(tmp_path_factory.mktemp("georef"), ellipses=True)


def _by_target(feats, **where):
    return {a["target"]: (g, a) for g, a in feats
            if all(a.get(k) == v for k, v in where.items())}


def test_layers_written_with_styles_and_crs(site):
    _sc, out, res = site
    names = set(layer_names(out))
    assert {"targets", "displacements", "strain", "ts_points", "ts_distances", "ellipses",
            "face_targets", "face_displacements", "face_strain"} <= names
    db = sqlite3.connect(out)
    srs = dict(db.execute("SELECT table_name, srs_id FROM gpkg_contents "
                          "WHERE data_type = 'features'"))
    styles = {r[0] for r in db.execute("SELECT f_table_name FROM layer_styles "
                                       "WHERE useAsDefault = 1")}
    types = dict(db.execute("SELECT table_name, geometry_type_name FROM gpkg_geometry_columns"))
    db.close()
    assert srs["targets"] == srs["displacements"] == 6677
    assert srs["face_targets"] == 990001
    assert styles == names
    assert types["strain"] == "POLYGON" and types["displacements"] == "LINESTRING"
    assert res.layers["displacements"] == 40
    assert os.path.isfile(res.report_path)
    rep = json.load(open(res.report_path, encoding="utf-8"))
    g = rep["georeferencing"]
    assert g["rms_mm"] == pytest.approx(res.georef_rms_mm)
    assert g["rms_mm"] < 6 and len(g["points"]) == 7
    assert "X = north" in g["columns"] and "geoid" in g["heights"]
    assert_valid_gpkg(out)


def test_targets_where_the_truth_says(site):
    sc, out, _res = site
    ref = _by_target(read_features(out, "targets"), reference=1)
    err = []
    for i, t in enumerate(sc["targets"]):
        g, a = ref[t]
        e = g[0] - sc["xyz_map"][i]
        err.append(e)
        # within 4.5 sigma of the propagated covariance (sX, sY, sZ: east, north, up)
        assert np.all(np.abs(e) < 4.5 * np.array([a["sX"], a["sY"], a["sZ"]])), (t, e)
    err = np.array(err) * 1e3
    rms = np.sqrt((err ** 2).mean(axis=0))
    assert np.all(rms < 4.0), rms                    # mm


def test_arrows_are_the_displacement_in_east_north_up(site):
    sc, out, res = site
    feats = _by_target(read_features(out, "displacements"))
    ex = res.exaggeration
    for i, t in enumerate(sc["targets"]):
        g, a = feats[t]
        d = np.array([a["dx_m"], a["dy_m"], a["dz_m"]])
        assert np.allclose(g[1] - g[0], ex * d, atol=1e-6)     # length × exaggeration
        true = sc["disp_map"][i]
        assert np.linalg.norm(d - true) < 4.5 * a["sigma_mm"] / 1e3 + 1e-3, t
        assert a["significant"] == (t in sc["block"]), t
        assert a["d_mm"] == pytest.approx(np.linalg.norm(d) * 1e3)
    # the block slides out of the face: horizontally toward the face's azimuth (135°)
    out_dir = np.array([np.sin(np.radians(135)), np.cos(np.radians(135))])
    assert all(np.array([feats[t][1]["dx_m"], feats[t][1]["dy_m"]]) @ out_dir > 0.01
               for t in sc["block"])
    assert res.exaggeration == feats["T01"][1]["exaggeration"]


def test_strain_block_significant(site):
    _sc, out, _res = site
    tri = read_features(out, "strain")
    sig = [a for _g, a in tri if a["significant"]]
    assert any({"T09", "T10"} <= {a["a"], a["b"], a["c"]} for a in sig)
    assert len(sig) <= 4                     # of 28 triangles
    assert all(np.allclose(g[0], g[-1]) for g, _a in tri)        # closed rings


def test_face_layers_in_face_frame(site):
    sc, out, _res = site
    face = _by_target(read_features(out, "face_targets"), reference=1)
    pts = np.array([face[t][0][0] for t in sc["targets"]])
    assert np.allclose(pts.mean(axis=0), 0, atol=1e-6)          # origin at the centroid
    assert np.abs(pts[:, 2]).max() < 1.5                         # Z out of the face: small
    assert np.ptp(pts[:, 0]) > 25 and np.ptp(pts[:, 1]) > 15     # 30 m along, 20 m up-dip
    # a block target's displacement: down the dip (y < 0) and out of the face (z > 0)
    fd = _by_target(read_features(out, "face_displacements"))
    a = fd["T01"][1]
    assert a["dy_m"] < -0.004 and a["dz_m"] > 0.008
    # T01 (bottom-left of the grid) is at the left and low in the face view
    assert face["T01"][0][0][0] < -10 and face["T01"][0][0][1] < -5


def test_stations(site):
    sc, out, _res = site
    st = read_features(out, "stations")
    assert [a["image"] for _g, a in st] == ["IMG_001", "IMG_002", "IMG_003"]
    for (g, a), true in zip(st, sc["stations_map"]):
        assert np.linalg.norm(g[0] - true) < 0.03            # 25 m in front of the face
        assert a["epoch_date"].startswith("2024-04-01T00:00:00.000")


def test_ts_points_and_check(site):
    _sc, out, res = site
    ts = read_features(out, "ts_points")
    roles = [a["role"] for _g, a in ts]
    assert roles.count("georef") == 7 and roles.count("check") == 3
    chk = [a for _g, a in ts if a["role"] == "check"]
    assert all(a["d_mm"] < 15 and not a["outlier"] for a in chk)
    assert any("total-station check" in m for m in res.messages)


def test_writes_into_a_site_keeping_its_tables(site, tmp_path):
    sc, _out, _res = site
    from rockphoto_plugin.app.site_store import create_site
    path = str(tmp_path / "site.gpkg")
    with create_site(path, "north slope"):
        pass
    before = sqlite3.connect(path).execute(
        "SELECT count(*) FROM gpkg_contents WHERE data_type = 'attributes'").fetchone()[0]
    req = ExportLayersRequest(sc["epochs"], path, sc["crs"], sc["compare"], sc["ts_georef"])
    export_layers(req)
    export_layers(req)                           # again: layers replaced, not doubled
    db = sqlite3.connect(path)
    assert db.execute("SELECT value FROM rockphoto_site WHERE key = 'name'").fetchone()[0] \
        == "north slope"
    assert db.execute("SELECT count(*) FROM gpkg_contents WHERE data_type = 'attributes'"
                      ).fetchone()[0] == before + 1            # + layer_styles
    assert db.execute("SELECT count(*) FROM layer_styles WHERE f_table_name = 'targets'"
                      ).fetchone()[0] == 1
    db.close()
    from rockphoto_plugin.app.site_store import open_site
    with open_site(path) as s:
        assert s.info()["name"] == "north slope"
    assert_valid_gpkg(path)


def _ts(tmp_path, sc, rows, name="bad.csv", header="target,X,Y,H"):
    p = tmp_path / name
    p.write_text(header + "\n" + "\n".join(rows) + "\n", encoding="utf-8")
    return str(p)


def _lines(sc, names, swap=False):
    out = []
    for t in names:
        e, n, h = sc["xyz_map"][sc["targets"].index(t)]
        out.append("%s,%.4f,%.4f,%.4f" % ((t, e, n, h) if swap else (t, n, e, h)))
    return out


def test_bad_ts_files(site, tmp_path):
    sc, _out, _res = site
    out = str(tmp_path / "x.gpkg")

    def run(path):
        return export_layers(ExportLayersRequest(sc["epochs"], out, sc["crs"], sc["compare"],
                                                 path))
    # too few common points, the unknown ones named with their lines
    p = _ts(tmp_path, sc, _lines(sc, ["T01", "T08"]) + ["P9,1,2,3", "BM1,4,5,6"])
    with pytest.raises(InputError, match="at least 3 targets") as e:
        run(p)
    assert e.value.path == p and "'P9' (line 4)" in str(e.value)
    # collinear
    a, b = (sc["xyz_map"][sc["targets"].index(t)] for t in ("T01", "T08"))
    rows = ["%s,%.4f,%.4f,%.4f" % (t, p[1], p[0], p[2]) for t, p in
            (("T01", a), ("T03", a + 0.3 * (b - a)), ("T05", a + 0.6 * (b - a)), ("T08", b))]
    p = _ts(tmp_path, sc, rows, "line.csv")
    with pytest.raises(InputError, match="one line") as e:
        run(p)
    assert "T01" in str(e.value) and e.value.path == p
    # E and N swapped (written X = east under a CRS whose X is north)
    p = _ts(tmp_path, sc, _lines(sc, ["T03", "T06", "T19", "T22", "T35", "T38"], swap=True),
            "swapped.csv")
    with pytest.raises(InputError, match="exchanged") as e:
        run(p)
    assert "--ts-xy en" in str(e.value) and e.value.path == p
    # three targets only: a mirror triangle fits, so only a warning can say it
    p3 = _ts(tmp_path, sc, _lines(sc, ["T03", "T22", "T38"], swap=True), "swapped3.csv")
    assert any("mirror image" in w and "X = north" in w for w in run(p3).warnings)
    # the same file read with --ts-xy en works
    res = export_layers(ExportLayersRequest(sc["epochs"], out, sc["crs"], sc["compare"], p,
                                            ts_xy="en"))
    assert res.georef_rms_mm < 6
    assert not os.path.exists(out + ".tmp")
    # unknown ids with enough common ones: a warning naming the line
    p = _ts(tmp_path, sc, _lines(sc, ["T03", "T06", "T19", "T22"]) + ["BM1,-35000,-5000,150"],
            "extra.csv")
    res = run(p)
    assert any("BM1" in w and ":6:" in w for w in res.warnings)
    # one target 80 mm off: named and left out
    rows = _lines(sc, ["T03", "T06", "T19", "T22", "T35", "T38"])
    t, n, e, h = rows[2].split(",")
    rows[2] = "%s,%.4f,%s,%s" % (t, float(n) + 0.08, e, h)
    res = run(_ts(tmp_path, sc, rows, "blunder.csv"))
    assert res.georef_excluded == ["T19"]
    assert any("T19" in w for w in res.warnings)
    # nearly on one line (a row of targets 0.5 m off a line): a warning
    res = run(_ts(tmp_path, sc, _lines(sc, ["T01", "T02", "T03", "T04"]), "row.csv"))
    assert any("weakly" in w for w in res.warnings)


def test_failed_export_leaves_the_file(site, tmp_path):
    sc, out, _res = site
    import shutil
    copy = str(tmp_path / "keep.gpkg")
    shutil.copy(out, copy)
    before = open(copy, "rb").read()
    p = _ts(tmp_path, sc, _lines(sc, ["T01", "T08"]))
    with pytest.raises(InputError):
        export_layers(ExportLayersRequest(sc["epochs"], copy, sc["crs"], sc["compare"], p))
    assert open(copy, "rb").read() == before


def test_no_georef_gives_face_layers_only(site, tmp_path):
    sc, _out, _res = site
    out = str(tmp_path / "face.gpkg")
    res = export_layers(ExportLayersRequest(sc["epochs"], out, compare=sc["compare"]))
    assert set(res.layers) == {"face_targets", "face_displacements", "face_strain"}
    db = sqlite3.connect(out)
    assert {r[0] for r in db.execute("SELECT srs_id FROM gpkg_contents "
                                     "WHERE data_type = 'features'")} == {990001}
    db.close()
    # the engine's face frame: the simulated face is the engine's X-Y plane
    ft = _by_target(read_features(out, "face_targets"), reference=1)
    assert abs(ft["T08"][0][0][0] - ft["T01"][0][0][0] - 30) < 2


def test_cli_export(site, tmp_path, capsys):
    from rockphoto_plugin.cli import main
    sc, _out, _res = site
    out = str(tmp_path / "cli.gpkg")
    rc = main(["export", "--epochs"] + sc["epochs"] + ["--compare", sc["compare"], "--georef",
              sc["ts_georef"], "--ts", sc["ts_check"], "--crs", "EPSG:6677", "--out", out])
    assert rc == 0
    o = capsys.readouterr().out
    assert "residual RMS" in o and "no geoid conversion" in o
    assert "targets" in layer_names(out)
    rc = main(["export", "--epochs", sc["epochs"][0], "--georef", sc["ts_georef"],
               "--crs", "EPSG:4326", "--out", out])
    assert rc == 2
    assert "not a projected CRS" in capsys.readouterr().err


def test_site_store_writes_built_layers(site, tmp_path):
    """What the desktop does: build the layers, write them through the site store."""
    from rockphoto_plugin.app.export_job import read_compare_folder, srs_of
    from rockphoto_plugin.app.map_layers import LayerInputs, build_layers
    from rockphoto_plugin.app.site_store import create_site
    from rockphoto_plugin.core.crs import crs_info
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points
    sc, _out, _res = site
    path = str(tmp_path / "s.gpkg")
    eps = [read_epoch(p) for p in sc["epochs"]]
    build = build_layers(LayerInputs(eps, read_compare_folder(sc["compare"]),
                                     georef=read_ts_points(sc["ts_georef"])),
                         srs_of(crs_info("EPSG:6677")))
    assert build.georef.rms_m < 0.006 and build.layer("targets") is not None
    with create_site(path, "s") as s:
        s.write_map_layers(build.layers)
        assert s.info()["name"] == "s"
    assert "displacements" in layer_names(path)
    assert_valid_gpkg(path)


def test_site_layers_job(site, tmp_path):
    """The desktop's path: compare the site's epochs, then write the layers into the site."""
    from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs
    from rockphoto_plugin.app.export_job import SiteLayersRequest, site_layers
    from rockphoto_plugin.app.site_store import open_site
    sc, _out, _res = site
    path = str(tmp_path / "site.gpkg")
    names = site_with_runs(path, sc)
    cmp = compare_epochs(CompareEpochsRequest(path, names[0], [names[1]]))
    res = site_layers(SiteLayersRequest(path, names, cmp.report, georef=sc["ts_georef"]))
    assert res.georef_rms_mm < 6 and res.layers["stations"] == 2
    feats = _by_target(read_features(path, "displacements"))
    assert {t for t, (_g, a) in feats.items() if a["significant"]} == set(sc["block"])
    assert feats["T01"][1]["epoch_from"] == "2024-04" and feats["T01"][1]["epoch_to"] == "2024-05"
    with open_site(path) as s:
        assert [e.name for e in s.epochs()] == names
        assert len(s.runs(names[1])) == 1
    assert_valid_gpkg(path)                 # runs, comparison and map layers in the site


def test_mdd_is_the_one_of_the_decision(site):
    """mdd_mm is the MDD of the test that decided ``significant`` (Holm over
    the targets: the MDD at alpha/m), mdd_single_mm the single target's at
    alpha; a target that moved less than mdd_mm may well be not significant."""
    import csv
    sc, out, res = site
    with open(os.path.join(sc["compare"], "displacements.csv"), newline="",
              encoding="utf-8-sig") as fh:
        rows = {r["target"]: r for r in csv.DictReader(fh)}
    for layer in ("displacements", "face_displacements"):
        feats = _by_target(read_features(out, layer))
        assert feats
        for t, (_g, a) in feats.items():
            r = rows[t]
            assert r["familywise"] == "holm"
            # in the map's scale (the georeferencing similarity's, 1 + 2e-4 here)
            assert a["mdd_mm"] == pytest.approx(float(r["mdd_familywise_m"]) * 1e3, rel=1e-3)
            assert a["mdd_single_mm"] == pytest.approx(float(r["mdd_m"]) * 1e3, rel=1e-3)
            assert a["mdd_mm"] / a["mdd_single_mm"] == pytest.approx(
                float(r["mdd_familywise_m"]) / float(r["mdd_m"]), rel=1e-5)
            assert a["mdd_mm"] > a["mdd_single_mm"]
            if a["d_mm"] > a["mdd_mm"] * 1.5:
                assert a["significant"], t


def test_decision_mdd_without_family():
    from rockphoto_plugin.app.map_layers import decision_mdd_m
    assert decision_mdd_m({"familywise": "none", "mdd_m": 0.004,
                           "mdd_familywise_m": 0.004}) == 0.004
    assert decision_mdd_m({"familywise": "holm", "mdd_m": 0.004,
                           "mdd_familywise_m": 0.0062}) == 0.0062
    # an older displacements.csv without the family-wise column
    assert decision_mdd_m({"familywise": "holm", "mdd_m": 0.004,
                           "mdd_familywise_m": ""}) == 0.004
