"""The PostGIS site store (issue 19) against a private PostgreSQL 15 +
PostGIS 3 cluster: many sites in one database, a GeoPackage → PostGIS →
GeoPackage round trip without loss, forward-only migrations, two writers of
one epoch from two processes, different epochs in parallel, a connection
killed in the middle of a change, a read-only role, passwords masked."""
import os
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

from rockphoto_plugin.app import postgis_store
from rockphoto_plugin.app.postgis_store import list_sites, masked
from rockphoto_plugin.app.site_copy import copy_site_to
from rockphoto_plugin.app.site_store import (Bar, ControlPoint, Epoch, Observation, Photo,
                                             SiteError, create_site, import_project_files,
                                             open_site)
from rockphoto_plugin.core.adjustment import adjust

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLE = os.path.join(ROOT, "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
BARS = os.path.join(EXAMPLE, "scalebars.csv")


@pytest.fixture
def db(pg_cluster, pg_database):
    return pg_cluster, pg_database


def _dump(store):
    """Everything a site holds, photos' paths absolute."""
    info = {k: v for k, v in store.info().items() if k != "schema_version"}
    out = {"info": info, "cameras": [(c.name, c.width_px, c.height_px, c.pixel_size_mm,
                                      tuple(c.params)) for c in store.cameras()],
           "details": store.camera_details(), "bars": store.scalebars(),
           "control": store.control(),
           "epochs": [(e.name, e.date, e.operator, e.weather, e.notes, e.id)
                      for e in store.epochs()]}
    for e in store.epochs():
        out["photos", e.name] = [(p.name, p.camera, store.photo_path(p), p.exif, p.id)
                                 for p in store.photos(e.name)]
        out["obs", e.name] = store.observations(e.name)
        out["runs", e.name] = store.runs(e.name)
        for r in store.runs(e.name):
            out["points", r["id"]] = {t: (tuple(x), tuple(c.ravel()))
                                      for t, (x, c) in store.result_points(r["id"]).items()}
            out["res", r["id"]] = store.residuals(r["id"])
            out["stations", r["id"]] = [(p, tuple(x)) for p, x in store.result_stations(r["id"])]
            out["interior", r["id"]] = sorted(store.result_cameras(r["id"]),
                                              key=lambda x: (x["camera"], x["param"]))
    return out


def _adjusted_site(path):
    site = create_site(path, "法面 A", crs="EPSG:6677")
    import_project_files(site, "2026-10", *FILES, scalebars=BARS)
    site.update_epoch("2026-10", Epoch("2026-10", "2026-10-01T10:00:00+09:00", "山田",
                                       "晴れ", "notes"))
    site.add_epoch(Epoch("2026-11", None, "", "", ""))
    site.save_adjustment("2026-10", adjust(site.network("2026-10")))
    site.put_control(ControlPoint("T0001", (1.5, 2.25, 3.125), (0.001, 0.002, 0.003)))
    return site


def test_round_trip_geopackage_postgis_geopackage(db, tmp_path):
    cluster, name = db
    src_path = tmp_path / "a.gpkg"
    with _adjusted_site(src_path) as src:
        before = _dump(src)
    url = cluster.url(name, "slope_a")
    counts = copy_site_to(str(src_path), url)
    assert counts["rockphoto_observations"] > 100 and counts["rockphoto_runs"] == 1
    with open_site(url) as pg:
        middle = _dump(pg)
        assert pg.info()["schema_version"] == str(postgis_store.PG_SCHEMA_VERSION)
        # identity columns go on after the copied ids
        assert pg.add_epoch(Epoch("2026-12")) > max(e[5] for e in middle["epochs"])
        pg.delete_epoch("2026-12")
    back = tmp_path / "b.gpkg"
    copy_site_to(url, str(back))
    with open_site(back) as again:
        after = _dump(again)
    assert middle == before
    assert after == before
    run = before["runs", "2026-10"][0]["id"]
    assert len(before["points", run]) > 50 and before["info"]["crs"] == "EPSG:6677"


def test_many_sites_in_one_database(db, tmp_path):
    cluster, name = db
    for key, title in (("north", "北法面"), ("south", "南法面")):
        with create_site(cluster.url(name, key), title) as s:
            s.add_epoch(Epoch("e-" + key))
    assert list_sites(cluster.url(name)) == [("north", "北法面"), ("south", "南法面")]
    with open_site(cluster.url(name, "north")) as s:
        assert [e.name for e in s.epochs()] == ["e-north"]
    with pytest.raises(SiteError, match=r"no site 'west' in this database \(it holds: north, "
                                        r"south\)"):
        open_site(cluster.url(name, "west"))
    with pytest.raises(SiteError, match="holds a site 'north' already"):
        create_site(cluster.url(name, "north"), "again")
    with pytest.raises(SiteError, match="needs site=KEY"):
        open_site(cluster.url(name))


def test_previous_schema_is_upgraded_and_a_newer_one_refused(db):
    cluster, name = db
    url = cluster.url(name, "old")
    postgis_store.create_schema(url, "old site", upto=1)
    conn = cluster.connect(name)
    cur = conn.cursor()
    cur.execute("SELECT count(*) FROM information_schema.columns WHERE table_schema = "
                "'site_old' AND table_name = 'rockphoto_epochs' AND column_name = 'version'")
    assert cur.fetchone()[0] == 0
    with open_site(url) as s:                   # upgraded when opened
        assert s.info()["schema_version"] == str(postgis_store.PG_SCHEMA_VERSION)
        s.add_epoch(Epoch("e1"))
        assert s.epoch_version("e1")[0] == 0
    cur.execute("UPDATE site_old.rockphoto_site SET value = '99' WHERE key = 'schema_version'")
    with pytest.raises(SiteError) as err:
        open_site(url)
    assert "newer rockphoto (site schema 99" in str(err.value)
    assert "\n" not in str(err.value)
    conn.close()


def _epoch_site(url):
    with create_site(url, "s") as s:
        s.put_camera(__import__("rockphoto_plugin.core.project_files", fromlist=["x"])
                     .read_cameras(FILES[0])[0])
        for e in ("e1", "e2"):
            s.add_epoch(Epoch(e))
            s.add_photo(Photo(e, "P1", "D7500_18mm"))
            s.set_observation(Observation(e, "P1", "T1", 1.0, 2.0))


_WRITER = textwrap.dedent("""
    import sys, time
    sys.path.insert(0, %(root)r)
    from rockphoto_plugin.app.site_store import Observation, SiteError, open_site
    s = open_site(%(url)r)
    s.observations(%(epoch)r)                  # read (the version it works on)
    print("read", flush=True)
    sys.stdin.readline()                       # wait for the go
    t0 = time.time()
    try:
        s.set_observation(Observation(%(epoch)r, "P1", "T9", 5.0, 6.0, source="clicked"))
        print("ok %%.2f" %% (time.time() - t0), flush=True)
    except SiteError as exc:
        print("error", exc, flush=True)
""")


def _writer(url, epoch):
    p = subprocess.Popen([sys.executable, "-c", _WRITER % dict(root=ROOT, url=url,
                                                               epoch=epoch)],
                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ, PGOPTIONS="-c lock_timeout=20000"))
    assert p.stdout.readline().strip() == "read"
    return p


def _go(p):
    p.stdin.write("go\n")
    p.stdin.flush()
    out = p.stdout.readline().strip()
    p.wait(timeout=60)
    return out


def test_two_writers_of_one_epoch_from_two_processes(db):
    cluster, name = db
    url = cluster.url(name, "s")
    _epoch_site(url)
    first, second = _writer(url, "e1"), _writer(url, "e1")
    assert _go(first).startswith("ok")
    out = _go(second)
    assert out.startswith("error") and "epoch 'e1' was changed by" in out and "reload" in out
    assert "(%s@" % __import__("getpass").getuser() in out
    with open_site(url) as s:                   # the first writer's change is all there
        assert [(o.target, o.source) for o in s.observations("e1")] == [
            ("T1", "imported"), ("T9", "clicked")]
        assert s.epoch_version("e1")[0] == 3    # the setup's two changes, then the first


def test_same_epoch_waits_then_conflicts_and_other_epochs_never_wait(db):
    cluster, name = db
    url = cluster.url(name, "s")
    _epoch_site(url)
    same, other = _writer(url, "e1"), _writer(url, "e2")
    with open_site(url) as s:
        s.observations("e1")
        with s.transaction():                   # an open change of e1
            s.set_observation(Observation("e1", "P1", "T5", 1.0, 1.0, source="clicked"))
            out_other = _go(other)              # e2: does not wait for e1's change
            assert out_other.startswith("ok") and float(out_other.split()[1]) < 5
            result = {}
            t = threading.Thread(target=lambda: result.setdefault("out", _go(same)))
            t.start()
            time.sleep(1.5)
            assert t.is_alive()                 # e1: waits for the open change
        t.join(60)
    assert result["out"].startswith("error") and "epoch 'e1' was changed" in result["out"]
    with open_site(url) as s:
        assert {o.target for o in s.observations("e1")} == {"T1", "T5"}
        assert {o.target for o in s.observations("e2")} == {"T1", "T9"}


def test_connection_killed_mid_write_leaves_nothing(db):
    cluster, name = db
    url = cluster.url(name, "s")
    _epoch_site(url)
    admin = cluster.connect(name)
    with open_site(url) as s:
        pid = s._db.conn.get_backend_pid()
        with pytest.raises(SiteError) as err:
            with s.transaction():
                s.add_epoch(Epoch("e3"))
                s.add_photo(Photo("e3", "P1", "D7500_18mm"))
                admin.cursor().execute("SELECT pg_terminate_backend(%s)", (pid,))
                time.sleep(0.2)
                s.set_observation(Observation("e3", "P1", "T1", 1.0, 2.0))
    assert "connection to the database was lost" in str(err.value)
    assert "nothing of the unfinished change was saved" in str(err.value)
    with open_site(url) as s:
        assert [e.name for e in s.epochs()] == ["e1", "e2"]
    admin.close()


def test_read_only_role_reads_and_refuses_writes_in_one_line(db):
    cluster, name = db
    url = cluster.url(name, "s")
    _epoch_site(url)
    admin = cluster.connect(name)
    cur = admin.cursor()
    cur.execute("CREATE ROLE client LOGIN")
    cur.execute("GRANT USAGE ON SCHEMA site_s TO client")
    cur.execute("GRANT SELECT ON ALL TABLES IN SCHEMA site_s TO client")
    cur.execute("GRANT SELECT ON public.rockphoto_sites TO client")
    admin.close()
    with open_site(cluster.url(name, "s", user="client")) as s:
        assert s.read_only
        assert [o.target for o in s.observations("e1")] == ["T1"]
        assert s.network("e1").n_obs == 1
        for write in (lambda: s.add_epoch(Epoch("e9")),
                      lambda: s.set_observation(Observation("e1", "P1", "T2", 1.0, 2.0)),
                      lambda: s.put_control(ControlPoint("C", (0.0, 0.0, 0.0)))):
            with pytest.raises(SiteError) as err:
                write()
            assert str(err.value).count("read-only") == 1 and "\n" not in str(err.value)
        s._db.read_only = s.read_only = False   # the database refuses it too
        with pytest.raises(SiteError, match="read-only"):
            s.add_scalebar(Bar("A", "B", 1.0, 0.001))


def test_passwords_are_masked_in_messages(db):
    cluster, name = db
    secret = "postgresql://surveyor:s3cret@/%s?host=%s&port=%d&site=s&password=s3cret" % (
        name, cluster.socket, cluster.port)
    assert "s3cret" not in masked(secret)
    with pytest.raises(SiteError) as err:
        open_site(secret)                       # no such role: cannot connect
    assert "s3cret" not in str(err.value) and "cannot connect" in str(err.value)
    assert "surveyor:***@" in str(err.value)


def test_service_names_a_site(db, tmp_path, monkeypatch):
    cluster, name = db
    service = tmp_path / "pg_service.conf"
    service.write_text("[rockfall]\nhost=%s\nport=%d\ndbname=%s\nuser=%s\n" % (
        cluster.socket, cluster.port, name, cluster.superuser))
    monkeypatch.setenv("PGSERVICEFILE", str(service))
    with create_site("postgresql:///?service=rockfall&site=east", "東") as s:
        s.add_epoch(Epoch("e1"))
    with open_site("service=rockfall site=east") as s:
        assert [e.name for e in s.epochs()] == ["e1"]
        assert s.info()["name"] == "東"
    assert np.isfinite(1.0)


def test_cli_copy_site_and_its_bad_input(db, tmp_path, capsys):
    from rockphoto_plugin.cli import main
    cluster, name = db
    src = tmp_path / "a.gpkg"
    with create_site(src, "a") as s:
        import_project_files(s, "e1", *FILES, scalebars=BARS)
    url = cluster.url(name, "copy").replace("@/", ":hunter2@/")
    assert main(["copy-site", str(src), url]) == 0
    out = capsys.readouterr().out
    assert "rows into postgresql://" in out and "observations" in out and "hunter2" not in out
    assert main(["copy-site", str(src), url]) == 2          # the key is taken
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "holds a site 'copy' already" in err
    assert "hunter2" not in err
    with open_site(url) as s, open_site(src) as g:
        assert s.observations("e1") == g.observations("e1")


def test_geopackage_schema_change_needs_a_postgis_migration():
    """The PostGIS site's migration 1 is the GeoPackage site's DDL translated
    (app.postgis_store._pg_ddl): when that DDL changes, freeze the old text
    for migration 1 and add the change as a new migration (then update this
    digest), or sites already in a database would miss it.  (Migration 1 is
    the GeoPackage schema 2, with its integer keys: no PostGIS site was made
    before it.)"""
    import hashlib

    from rockphoto_plugin.app.site_store import _SCHEMA
    assert hashlib.sha256(_SCHEMA.encode()).hexdigest() == \
        "1e73e87888d934d9ab4d71cdf2354fc668d25618edc4fd3eff69646db3936253"
    assert postgis_store.PG_SCHEMA_VERSION == 2


class _CancelAfter:
    """A job feedback that cancels once ``n`` tables were announced."""

    def __init__(self, n):
        self.n, self.seen = n, []

    def progress(self, fraction, text=None):
        self.seen.append((fraction, text))

    def is_canceled(self):
        return len(self.seen) >= self.n


def test_copy_cancelled_or_failed_midway_leaves_no_destination(db, tmp_path):
    from rockphoto_plugin.app.jobs import Cancelled
    from rockphoto_plugin.app.site_copy import TABLES, CopySiteRequest, copy_site_job
    cluster, name = db
    src = tmp_path / "a.gpkg"
    with _adjusted_site(src):
        pass
    for cut in (1, 5, len(TABLES)):       # before anything, mid-way, after the last table
        feedback = _CancelAfter(cut)
        with pytest.raises(Cancelled):
            copy_site_to(str(src), cluster.url(name, "cut"), feedback=feedback)
        assert [t for _, t in feedback.seen] == list(TABLES[:cut])
        assert list_sites(cluster.url(name)) == []
    admin = cluster.connect(name)
    cur = admin.cursor()
    cur.execute("SELECT count(*) FROM pg_namespace WHERE nspname = 'site_cut'")
    assert cur.fetchone()[0] == 0
    admin.close()
    # the job: progress up to 1, the photo root kept as the destination's
    seen = _CancelAfter(10 ** 6)
    result = copy_site_job(CopySiteRequest(str(src), cluster.url(name, "ok"),
                                           photo_root=str(tmp_path)), seen)
    assert result.counts["rockphoto_observations"] > 100
    fractions = [f for f, _ in seen.seen]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0
    with open_site(cluster.url(name, "ok")) as s:
        assert s.info()["photo_root"] == str(tmp_path) and s.photo_root == str(tmp_path)
    # back into a GeoPackage: cancelled, no file (nor its temporary) is left
    back = tmp_path / "back.gpkg"
    with pytest.raises(Cancelled):
        copy_site_to(cluster.url(name, "ok"), str(back), feedback=_CancelAfter(4))
    assert sorted(os.listdir(tmp_path)) == ["a.gpkg"]


def test_qgis_connection_names_need_the_plugins_resolver(db, tmp_path):
    from rockphoto_plugin.app.site_names import qgis_connection_site
    cluster, name = db
    site = qgis_connection_site("Office 'A' server", "north")
    assert site == r"qgis-connection='Office \'A\' server' site=north"
    with pytest.raises(SiteError) as err:          # the command line: no QGIS
        open_site(site)
    assert "known only inside QGIS" in str(err.value) and "\n" not in str(err.value)
    asked = []
    postgis_store.set_connection_resolver(
        lambda conn: asked.append(conn) or cluster.dsn(name) + " password=hunter2")
    postgis_store.set_photo_root_resolver(lambda site: str(tmp_path) if "north" in site else "")
    try:
        with create_site(site, "北") as s:
            s.add_epoch(Epoch("e1"))
            assert s.path == site                  # the name the jobs reopen it by
            assert s.photo_root == str(tmp_path)
        assert list_sites(qgis_connection_site("Office 'A' server")) == [("north", "北")]
        with open_site(site) as s:
            assert [e.name for e in s.epochs()] == ["e1"]
        assert set(asked) == {"Office 'A' server"}
        with pytest.raises(SiteError) as err:
            open_site(qgis_connection_site("Office 'A' server", "west"))
        assert "hunter2" not in str(err.value) and "no site 'west'" in str(err.value)
    finally:
        postgis_store.set_connection_resolver(None)
        postgis_store.set_photo_root_resolver(None)


def test_every_epoch_writing_method_checks_the_epochs_version():
    """A store method that looks an epoch (or a photo of one) up and writes
    must be in EPOCH_WRITES, which runs it in one transaction that claims
    the epoch's version: a new such method cannot skip the conflict check."""
    import inspect
    import re

    from rockphoto_plugin.app.site_store import GeoPackageSiteStore, SqlSiteStore
    exempt = {"_write"}                  # the helper every write goes through
    writing = set()
    for cls in (SqlSiteStore, GeoPackageSiteStore, postgis_store.PostgisSiteStore):
        for n, f in vars(cls).items():
            if not inspect.isfunction(f) or n in exempt or hasattr(f, "__wrapped__"):
                continue
            src = inspect.getsource(f)
            looks_up = re.search(r"_epoch_id\(|_photo_id\(", src) and n not in (
                "_epoch_id", "_photo_id")
            writes = re.search(r"_write\(|\b(INSERT|UPDATE|DELETE)\b|executemany|"
                               r"self\.(%s)\(" % "|".join(postgis_store.EPOCH_WRITES), src)
            if looks_up and writes:
                writing.add(n)
    assert writing >= {"update_epoch", "add_photo", "save_adjustment", "rename_targets"}
    assert writing - set(postgis_store.EPOCH_WRITES) == set()
    for n in postgis_store.EPOCH_WRITES:
        method = getattr(postgis_store.PostgisSiteStore, n)
        assert method.__wrapped__ is getattr(SqlSiteStore, n), n


def test_nested_transaction_is_a_savepoint(db):
    """A failed inner change is undone alone (its epoch claim too); the outer
    transaction goes on and commits the rest."""
    cluster, name = db
    url = cluster.url(name, "s")
    _epoch_site(url)
    with open_site(url) as s:
        v1, v2 = s.epoch_version("e1")[0], s.epoch_version("e2")[0]
        with s.transaction():
            s.add_epoch(Epoch("e3"))
            with pytest.raises(SiteError):
                s.add_epoch(Epoch("e1"))                    # taken: the database refuses
            with pytest.raises(RuntimeError):
                with s.transaction():                       # claims e2, then fails
                    s.set_observation(Observation("e2", "P1", "T7", 1.0, 1.0))
                    raise RuntimeError("stop")
            s.set_observation(Observation("e1", "P1", "T8", 3.0, 4.0))
        assert [e.name for e in s.epochs()] == ["e1", "e2", "e3"]
        assert [o.target for o in s.observations("e1")] == ["T1", "T8"]
        assert [o.target for o in s.observations("e2")] == ["T1"]
        assert s.epoch_version("e1")[0] == v1 + 1 and s.epoch_version("e2")[0] == v2
    with open_site(url) as other:                           # and it was committed
        assert [o.target for o in other.observations("e1")] == ["T1", "T8"]
        other.set_observation(Observation("e2", "P1", "T9", 1.0, 1.0))   # no conflict
