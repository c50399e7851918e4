"""The site project (issue 9), in a GeoPackage and in PostGIS (issue 19: the
same tests on both stores): what goes in comes out, the engine sees the same
network as from the CSV files, results keep their covariances, and a failed
change leaves the previous state."""
import os
import sqlite3
from urllib.parse import quote

import numpy as np
import pytest

from rockphoto_plugin.app.site_store import (Bar, ControlPoint, Epoch, Observation, Photo,
                                             SiteError, create_site, import_project_files,
                                             open_site)
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.project_files import read_network

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
BARS = os.path.join(EXAMPLE, "scalebars.csv")


@pytest.fixture(params=["gpkg", "postgis"])
def site(request, tmp_path):
    """The same site in a GeoPackage and in PostGIS (photo root: tmp_path)."""
    if request.param == "gpkg":
        store = create_site(tmp_path / "計測_結果.gpkg", "法面 A")
    else:
        cluster = request.getfixturevalue("pg_cluster")
        url = cluster.url(request.getfixturevalue("pg_database"), "slope_a")
        store = create_site(url + "&photo_root=" + quote(str(tmp_path), safe=""), "法面 A")
    yield store
    store.close()


@pytest.fixture
def gpkg_site(tmp_path):
    store = create_site(tmp_path / "計測_結果.gpkg", "法面 A")
    yield store
    store.close()


def test_new_site_is_a_geopackage(gpkg_site):
    site = gpkg_site
    db = sqlite3.connect(site.path)
    assert db.execute("PRAGMA application_id").fetchone()[0] == 0x47504B47
    tables = {r[0] for r in db.execute("SELECT table_name FROM gpkg_contents")}
    assert {"rockphoto_photos", "rockphoto_observations", "rockphoto_result_points"} <= tables
    assert site.info()["name"] == "法面 A"
    assert os.path.basename(site.path) == "計測_結果.gpkg"


def test_csv_project_round_trip_gives_the_same_network(site):
    import_project_files(site, "2026-10", *FILES, scalebars=BARS)
    net = site.network("2026-10")
    ref = read_network(*FILES, scalebars=BARS)
    assert net.image_names == ref.image_names
    key = {(ref.image_names[i], ref.target_names[t]): tuple(p)
           for i, t, p in zip(ref.obs_image, ref.obs_target, ref.obs_px)}
    got = {(net.image_names[i], net.target_names[t]): tuple(p)
           for i, t, p in zip(net.obs_image, net.obs_target, net.obs_px)}
    assert got == key
    assert sorted((net.target_names[b.start], net.target_names[b.end], b.length_m)
                  for b in net.scalebars) == sorted(
        (ref.target_names[b.start], ref.target_names[b.end], b.length_m) for b in ref.scalebars)
    assert net.image_epoch[0] == "2026-10-01T10:00:00+09:00"


def test_adjustment_result_kept_with_covariances_and_reopened(site, tmp_path):
    import_project_files(site, "2026-10", *FILES, scalebars=BARS)
    res = adjust(site.network("2026-10"))
    run = site.save_adjustment("2026-10", res)
    path = site.path
    site.close()
    again = open_site(path)
    try:
        runs = again.runs("2026-10")
        assert [r["id"] for r in runs] == [run]
        assert runs[0]["summary"]["sigma0"] == pytest.approx(res.precision.sigma0)
        pts = again.result_points(run)
        names = res.network.target_names
        t = names.index("T0001")
        xyz, cov = pts["T0001"]
        np.testing.assert_allclose(xyz, res.state.points[t])
        np.testing.assert_allclose(cov, res.precision.point_cov[t], rtol=1e-12)
        rejected = [r for r in again.residuals(run) if r["rejected"]]
        assert {(r["photo"], r["target"]) for r in rejected} >= {("IMG_014", "T0060")}
    finally:
        again.close()


def test_failed_change_leaves_the_previous_state(site):
    site.put_camera(read_network(*FILES).cameras[0])
    site.add_epoch(Epoch("e1", "2026-11-01"))
    site.add_photo(Photo("e1", "P1", "D7500_18mm"))
    with pytest.raises(SiteError, match="finite"):
        with site.transaction():
            site.add_photo(Photo("e1", "P2", "D7500_18mm"))
            site.set_observation(Observation("e1", "P2", "T1", 10.0, 20.0, source="clicked"))
            site.set_observation(Observation("e1", "P2", "T2", float("nan"), 20.0))
    assert [p.name for p in site.photos("e1")] == ["P1"]
    assert site.observations("e1") == []


def test_observation_edits(site):
    site.put_camera(read_network(*FILES).cameras[0])
    site.add_epoch(Epoch("e1"))
    site.add_photo(Photo("e1", "P1", "D7500_18mm"))
    site.set_observation(Observation("e1", "P1", "T1", 10.0, 20.0, 0.05, "detected", "ring12"))
    site.set_observation(Observation("e1", "P1", "T1", 10.5, 20.5, 0.05, "edited", "ring12"))
    site.rename_target("e1", "P1", "T1", "T7")
    (o,) = site.observations("e1")
    assert (o.target, o.col_px, o.row_px, o.source) == ("T7", 10.5, 20.5, "edited")
    site.delete_observation("e1", "P1", "T7")
    assert site.observations("e1") == []
    with pytest.raises(SiteError, match="unknown source"):
        site.set_observation(Observation("e1", "P1", "T1", 1.0, 2.0, source="guessed"))


def test_bad_requests_are_named(site):
    with pytest.raises(SiteError, match="no epoch 'nope'"):
        site.photos("nope")
    site.add_epoch(Epoch("e1"))
    with pytest.raises(SiteError, match="camera 'X' is not in this site"):
        site.add_photo(Photo("e1", "P1", "X"))
    with pytest.raises(SiteError, match="(?i)unique"):
        site.add_epoch(Epoch("e1"))
    with pytest.raises(SiteError, match="ISO 8601"):
        site.add_epoch(Epoch("e2", "last Tuesday"))
    with pytest.raises(SiteError, match="two different targets"):
        site.add_scalebar(Bar("A", "A", 1.0, 0.001))
    with pytest.raises(SiteError, match="finite"):
        site.put_control(ControlPoint("C1", (0.0, float("inf"), 0.0)))


def test_photos_inside_the_site_folder_are_kept_relative(site, tmp_path):
    site.put_camera(read_network(*FILES).cameras[0])
    site.add_epoch(Epoch("e1"))
    inside = tmp_path / "photos" / "P1.jpg"
    site.add_photo(Photo("e1", "P1", "D7500_18mm", str(inside)))
    (p,) = site.photos("e1")
    assert p.path == os.path.join("photos", "P1.jpg")
    assert site.photo_path(p) == str(inside)


def test_unseen_control_and_bars_are_named(site):
    import_project_files(site, "e1", *FILES)
    site.put_control(ControlPoint("T0001", (1.0, 2.0, 3.0), (0.001,) * 3))
    site.put_control(ControlPoint("GONE", (1.0, 2.0, 3.0)))
    site.add_scalebar(Bar("T0001", "GONE", 5.0, 0.001))
    net = site.network("e1")
    assert [net.target_names[t] for t in net.control_target] == ["T0001"]
    assert any("'GONE'" in w for w in net.read_warnings)
    assert any("T0001-GONE" in w for w in net.read_warnings)


def test_what_is_not_a_site_is_refused(tmp_path):
    text = tmp_path / "notes.gpkg"
    text.write_text("hello", encoding="utf-8")
    with pytest.raises(SiteError, match="not a GeoPackage"):
        open_site(text)
    foreign = tmp_path / "other.gpkg"
    db = sqlite3.connect(foreign)
    db.execute("PRAGMA application_id = %d" % 0x47504B47)
    db.execute("CREATE TABLE x (a)")
    db.close()
    with pytest.raises(SiteError, match="not a rockphoto site"):
        open_site(foreign)
    with pytest.raises(SiteError, match="exists already"):
        create_site(foreign, "x")


def test_relative_photo_paths_are_relative_to_images_csv(tmp_path, monkeypatch):
    data = tmp_path / "survey"
    data.mkdir()
    (data / "cameras.csv").write_text("camera,width_px,height_px,pixel_size_mm,c_mm\n"
                                      "cam,600,400,0.01,8\n")
    (data / "images.csv").write_text("image,camera,path\nA,cam,photos/A.png\nB,cam,\n")
    (data / "observations.csv").write_text("image,target,col_px,row_px\nA,T1,10,20\n")
    monkeypatch.chdir(tmp_path)                    # not the folder of images.csv
    with create_site(tmp_path/ "s.gpkg",
                     "s") as site:
        import_project_files(site, "e", str(data / "cameras.csv"), "survey/images.csv",
                             str(data / "observations.csv"))
        paths = {p.name: site.photo_path(p) for p in site.photos("e")}
    assert paths == {"A": str(data / "photos" / "A.png"), "B": ""}


# --- issue 16.8: a site locked by another program, read-only, or damaged -----------------

HOLD_LOCK = """
import sqlite3, sys, time
db = sqlite3.connect(sys.argv[1], isolation_level=None)
db.execute("BEGIN EXCLUSIVE")
print("locked", flush=True)
sys.stdin.readline()
db.execute("ROLLBACK")
"""


def test_site_locked_by_another_process_is_waited_for_then_named(tmp_path, monkeypatch):
    """Another process's write lock: opening and writing wait for the busy
    timeout, then say so in one line; once the lock is gone all works and
    nothing half-written is left."""
    import subprocess
    import sys
    import time

    from rockphoto_plugin.app import site_store

    path = tmp_path / "site.gpkg"
    create_site(path, "A").close()
    monkeypatch.setattr(site_store, "BUSY_TIMEOUT_S", 0.3)
    site = open_site(path)
    site.add_epoch(Epoch("e1"))
    holder = subprocess.Popen([sys.executable, "-c", HOLD_LOCK, str(path)],
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        t = time.perf_counter()
        with pytest.raises(SiteError) as opened:
            open_site(path)
        assert time.perf_counter() - t >= 0.25          # it waited
        assert str(opened.value) == "%s: the site is being written by another program; " \
            "try again" % path
        with pytest.raises(SiteError) as written:
            site.add_epoch(Epoch("e2"))
        assert "being written by another program; try again" in str(written.value)
    finally:
        holder.communicate("\n", timeout=30)
    assert [e.name for e in site.epochs()] == ["e1"]
    site.add_epoch(Epoch("e2"))
    assert [e.name for e in site.epochs()] == ["e1", "e2"]
    site.close()


def test_read_only_site_is_opened_read_only(tmp_path):
    """A site file without write permission opens (root too respects it) and
    shows its contents; a change is refused in one line and the file stays
    as it was."""
    path = tmp_path / "site.gpkg"
    with create_site(path, "A") as site:
        site.add_epoch(Epoch("e1"))
        assert not site.read_only
    before = path.read_bytes()
    path.chmod(0o444)
    try:
        with open_site(path) as site:
            assert site.read_only
            assert [e.name for e in site.epochs()] == ["e1"]
            with pytest.raises(SiteError) as err:
                site.add_epoch(Epoch("e2"))
            assert str(err.value) == "%s: the site file is read-only: it can be looked at, " \
                "not changed" % path
    finally:
        path.chmod(0o644)
    assert path.read_bytes() == before


def test_site_schema_version_not_a_number(tmp_path):
    path = tmp_path / "site.gpkg"
    create_site(path, "A").close()
    db = sqlite3.connect(path)
    db.execute("UPDATE rockphoto_site SET value = 'one' WHERE key = 'schema_version'")
    db.commit()
    db.close()
    with pytest.raises(SiteError) as err:
        open_site(path)
    assert str(err.value) == ("%s: field 'schema_version': 'one' is not a whole number (the "
                              "site's table rockphoto_site is damaged)" % path)
