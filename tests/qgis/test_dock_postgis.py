"""The dock's PostgreSQL entry points (issue 19) in a real, headless QGIS
against the private test cluster: *Open site…* lists the connections saved
in QGIS and the sites in a database (a plain user; a user and password from
a QGIS authentication configuration, never written anywhere); *Copy site
to…* copies a GeoPackage site into PostGIS in a task and opens the copy
(cancelled: nothing kept); the photo root setting finds the photos where
this computer sees them; a read-only role says read-only; comparing a site
in the database puts its PostGIS layers on the map."""
import os
import shutil

import cv2
import numpy as np
import pytest

from rockphoto_plugin.app.postgis_store import list_sites
from rockphoto_plugin.app.site_names import qgis_connection_site
from rockphoto_plugin.app.site_store import Epoch, Photo, create_site, open_site
from rockphoto_plugin.core.camera_model import Camera

from rockphoto_qgis_helpers import process_deferred_deletes

CAMERA = Camera("sim", 64, 48, 0.02, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
SECRET = "Kq7-wz9!pass"


def _save_connection(name, cluster, db, user="", authcfg=""):
    from qgis.core import QgsDataSourceUri, QgsProviderRegistry

    uri = QgsDataSourceUri()
    uri.setConnection(cluster.socket, str(cluster.port), db, user, "",
                      QgsDataSourceUri.SslPrefer, authcfg)
    md = QgsProviderRegistry.instance().providerMetadata("postgres")
    md.saveConnection(md.createConnection(uri.uri(False), {"saveUsername": bool(user)}), name)
    _SAVED.append(name)


_SAVED = []       # the connections the tests saved


@pytest.fixture
def connections():
    """Saved PostgreSQL connections made by the test, removed afterwards
    (the other dock tests expect none: New site… would ask where)."""
    from qgis.core import QgsProviderRegistry

    md = QgsProviderRegistry.instance().providerMetadata("postgres")
    yield md
    while _SAVED:
        name = _SAVED.pop()
        if name in md.connections():
            md.deleteConnection(name)


@pytest.fixture
def dock(qgis_app, qgis_iface, qtbot, connections):
    from qgis.core import QgsProject

    from rockphoto_plugin.gui.dock import RockPhotoDock

    QgsProject.instance().clear()
    d = RockPhotoDock(qgis_iface)
    qtbot.addWidget(d)
    d.resize(420, 860)
    d.show()
    yield d
    d.cancel_job()
    qtbot.waitUntil(lambda: d.task is None, timeout=20000)
    d.inspect_map(False)
    for w in d.plot_windows:
        w.close()
    d.close_site()
    QgsProject.instance().clear()
    process_deferred_deletes()


def _run_dialog(monkeypatch, fill):
    """Make the dock's site dialog run ``fill(dialog)`` instead of waiting
    for the user, then press its OK button (which must be enabled)."""
    from rockphoto_plugin.gui.site_dialogs import SiteDialog

    seen = []

    def exec_(d):
        fill(d)
        ok = d.buttons.button(d.buttons.Ok)
        assert ok.isEnabled(), d.status.text()
        ok.click()
        seen.append(d)
        return d.result()
    monkeypatch.setattr(SiteDialog, "exec_", exec_)
    return seen


def _choose_site(key):
    from qgis.PyQt.QtCore import Qt

    def pick(d):
        for k in range(d.sites.count()):
            if d.sites.item(k).data(Qt.UserRole) == key:
                d.sites.setCurrentRow(k)
                return
        raise AssertionError([d.sites.item(k).text() for k in range(d.sites.count())])
    return pick


def _photo_site(path, folder):
    """A GeoPackage site with an epoch of three photo files in ``folder``."""
    os.makedirs(folder, exist_ok=True)
    with create_site(path, "北法面", crs="EPSG:6677") as s:
        s.put_camera(CAMERA)
        s.add_epoch(Epoch("2026-10", "2026-10-01T10:00:00"))
        for k in range(3):
            p = os.path.join(folder, "IMG_%d.png" % k)
            cv2.imwrite(p, np.full((48, 64), 40 * k, np.uint8))
            s.add_photo(Photo("2026-10", "IMG_%d" % k, "sim", p))


def _statuses(dock):
    from rockphoto_plugin.gui.dock import COL_STATUS
    return [dock.photo_table.item(r, COL_STATUS).text()
            for r in range(dock.photo_table.rowCount())]


@pytest.mark.qgis
def test_open_a_site_of_a_saved_connection(dock, pg_cluster, pg_database, monkeypatch):
    for key, title in (("north", "北法面"), ("south", "南法面")):
        with create_site(pg_cluster.url(pg_database, key), title, "EPSG:6677") as s:
            s.add_epoch(Epoch("e-" + key, "2026-10-01T10:00:00"))
    _save_connection("Office server", pg_cluster, pg_database, pg_cluster.superuser)
    assert "Office server" in dock.saved_connections()

    listed = []

    def fill(d):
        assert d.choose_connection("Office server")
        listed.extend(d.sites.item(k).text() for k in range(d.sites.count()))
        _choose_site("south")(d)
    _run_dialog(monkeypatch, fill)
    name = dock.open_site_dialog()
    assert listed == ["north — 北法面", "south — 南法面"]
    assert name == qgis_connection_site("Office server", "south")
    assert dock.store.path == name and dock.is_shared_site()
    assert dock.current_epoch() == "e-south"
    label = dock.site_label.text()
    assert "Database: Office server › south" in label and "read-only" not in label.lower()
    assert "Site opened: Office server › south" in dock.message.text()
    # the dock writes into the database like into a file
    from rockphoto_plugin.gui.dock import EpochDialog
    monkeypatch.setattr(EpochDialog, "exec_", lambda d: (d.name.setText("e-2"), 1)[1])
    assert dock.add_epoch() == "e-2"
    with open_site(pg_cluster.url(pg_database, "south")) as s:
        assert [e.name for e in s.epochs()] == ["e-south", "e-2"]


@pytest.mark.qgis
def test_authentication_configuration_gives_user_and_password(dock, pg_cluster, pg_database,
                                                              monkeypatch, qgis_app):
    from qgis.core import QgsApplication, QgsAuthMethodConfig, QgsProject, QgsSettings

    # a role that must give its password (the cluster trusts every other role)
    hba = os.path.join(pg_cluster.folder, "data", "pg_hba.conf")
    lines = open(hba).read()
    rule = "local all rp_surveyor scram-sha-256\n"
    if rule not in lines:
        with open(hba, "w") as f:
            f.write(rule + lines)
    admin = pg_cluster.connect(pg_database)
    cur = admin.cursor()
    cur.execute("SELECT pg_reload_conf()")
    cur.execute("DO $$BEGIN IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = "
                "'rp_surveyor') THEN CREATE ROLE rp_surveyor LOGIN; END IF; END$$")
    cur.execute("ALTER ROLE rp_surveyor PASSWORD %s", (SECRET,))
    cur.execute('GRANT CREATE ON DATABASE "%s" TO rp_surveyor' % pg_database)
    cur.execute("GRANT ALL ON SCHEMA public TO rp_surveyor")
    admin.close()

    manager = QgsApplication.authManager()
    assert manager.setMasterPassword("x", True)
    cfg = QgsAuthMethodConfig("Basic")
    cfg.setName("rockphoto test surveyor")
    cfg.setConfig("username", "rp_surveyor")
    cfg.setConfig("password", SECRET)
    assert manager.storeAuthenticationConfig(cfg)[0]
    try:
        _save_connection("Shared (auth)", pg_cluster, pg_database, authcfg=cfg.id())
        _save_connection("Shared (no password)", pg_cluster, pg_database, "rp_surveyor")
        # without the password the server refuses: the dialog says so in one line
        said = []

        def refused(d):
            assert d.choose_connection("Shared (no password)")
            said.append(d.status.text())
            d.reject()
        from rockphoto_plugin.gui.site_dialogs import SiteDialog
        monkeypatch.setattr(SiteDialog, "exec_", lambda d: (refused(d), d.result())[1])
        assert dock.new_site() is None
        assert "cannot connect" in said[0] and "password" in said[0].lower()

        # with the authentication configuration: a new site made by rp_surveyor
        _run_dialog(monkeypatch, lambda d: (d.choose_connection("Shared (auth)"),
                                            d.key.setText("east"), d.title.setText("東法面")))
        name = dock.new_site()
        assert name == qgis_connection_site("Shared (auth)", "east")
        assert dock.store.info()["name"] == "東法面"
        assert dock.store._db.execute("SELECT session_user").fetchone()[0] == "rp_surveyor"
        dock.close_site()
        monkeypatch.setattr(SiteDialog, "exec_", _open_with("Shared (auth)", "east"))
        assert dock.open_site_dialog() == name
        assert dock.store.info()["name"] == "東法面"

        # the password is nowhere: not in the name, the dock, the settings, the project
        project_file = str(pg_cluster.folder + "_project.qgz")
        QgsProject.instance().write(project_file)
        texts = [dock.store.path, dock.site_label.text(), dock.site_label.toolTip(),
                 dock.message.text()]
        settings = QgsSettings()
        texts += [str(settings.value(k)) for k in settings.allKeys()]
        assert not any(SECRET in t for t in texts)
        assert SECRET.encode() not in open(project_file, "rb").read()
        os.remove(project_file)
    finally:
        manager.removeAuthenticationConfig(cfg.id())


def _open_with(connection, key):
    def exec_(d):
        assert d.choose_connection(connection)
        _choose_site(key)(d)
        d.buttons.button(d.buttons.Ok).click()
        return d.result()
    return exec_


@pytest.mark.qgis
def test_copy_a_geopackage_site_into_postgis_and_open_it(dock, pg_cluster, pg_database,
                                                         monkeypatch, qtbot, tmp_path):
    gpkg = str(tmp_path / "北法面.gpkg")
    photos = str(tmp_path / "写真")
    _photo_site(gpkg, photos)
    _save_connection("Office server", pg_cluster, pg_database, pg_cluster.superuser)
    dock.open_site(gpkg)
    assert _statuses(dock) == ["not measured"] * 3

    # cancelled at once: nothing is kept in the database
    dock.copy_site(qgis_connection_site("Office server", "gone"))
    dock.cancel_job()
    qtbot.waitUntil(lambda: dock.task is None, timeout=30000)
    assert "cancelled: nothing was written" in dock.message.text()
    assert list_sites(pg_cluster.url(pg_database)) == []

    def fill(d):
        assert not d.place.isEnabled() or d.place.count() == 1
        assert d.choose_connection("Office server")
        assert d.key.text() == "" and d.title.text() == "北法面"     # no ASCII in the name
        assert not d.buttons.button(d.buttons.Ok).isEnabled()
        d.key.setText("north")
        assert d.photo_root.filePath() == str(tmp_path)
    _run_dialog(monkeypatch, fill)
    asked = []
    monkeypatch.setattr(type(dock), "open_copy_question",
                        lambda self, where: asked.append(where) or True)
    dock.copy_site_dialog()
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=30000)
    name = qgis_connection_site("Office server", "north")
    assert asked == [name]
    assert dock.store.path == name
    assert dock.current_epoch() == "2026-10"
    assert _statuses(dock) == ["not measured"] * 3       # the photos are found
    assert dock.store.info()["photo_root"] == str(tmp_path)
    with open_site(pg_cluster.url(pg_database, "north")) as s:
        assert [p.path for p in s.photos("2026-10")] == [
            os.path.join("写真", "IMG_%d.png" % k) for k in range(3)]
        assert s.info()["crs"] == "EPSG:6677"
    # the key is taken now: the dialog says so before anything is tried
    dock.open_site(gpkg)

    def taken(d):
        assert d.choose_connection("Office server")
        d.key.setText("north")
        said.append((d.buttons.button(d.buttons.Ok).isEnabled(), d.status.text()))
        d.reject()
    said = []
    from rockphoto_plugin.gui.site_dialogs import SiteDialog
    monkeypatch.setattr(SiteDialog, "exec_", lambda d: (taken(d), d.result())[1])
    assert dock.copy_site_dialog() is None
    assert said == [(False, "The database holds a site 'north' already; choose another key.")]


@pytest.mark.qgis
def test_photo_root_setting_finds_the_photos(dock, pg_cluster, pg_database, monkeypatch,
                                             tmp_path):
    from rockphoto_plugin.app.site_copy import copy_site_to
    from rockphoto_plugin.gui import photo_roots
    from rockphoto_plugin.gui.site_dialogs import SitePropertiesDialog

    gpkg = str(tmp_path / "site.gpkg")
    _photo_site(gpkg, str(tmp_path / "share" / "photos"))
    copy_site_to(gpkg, pg_cluster.url(pg_database, "north"),
                 photo_root=str(tmp_path / "share"))
    # this surveyor sees the shared folder elsewhere (another drive letter)
    shutil.move(str(tmp_path / "share"), str(tmp_path / "P"))
    _save_connection("Office server", pg_cluster, pg_database, pg_cluster.superuser)
    name = qgis_connection_site("Office server", "north")
    photo_roots.set_local_photo_root(name, "")
    try:
        dock.open_site(name)
        assert _statuses(dock) == ["file missing"] * 3
        text = dock.message.text()
        looked = os.path.join(str(tmp_path), "share", "photos", "IMG_0.png")
        assert "Photo IMG_0 not found at %s (3 photo(s)" % looked in text, text
        assert "the site's photo root" in text and "Site › Site properties…" in text

        def exec_(d):
            assert d.findChildren(type(d.local)) and d.local.filePath() == ""
            d.local.setFilePath(str(tmp_path / "P"))
            d.accept()
            return d.result()
        monkeypatch.setattr(SitePropertiesDialog, "exec_", exec_)
        assert dock.edit_site_properties() == str(tmp_path / "P")
        assert _statuses(dock) == ["not measured"] * 3
        # kept for this site: found again on reopening, and by the jobs, which open the
        # site by its name in their own thread
        dock.close_site()
        dock.open_site(name)
        assert _statuses(dock) == ["not measured"] * 3
        with open_site(name) as s:
            assert all(os.path.isfile(s.photo_path(p)) for p in s.photos("2026-10"))
        # another site's setting is its own
        assert photo_roots.local_photo_root(qgis_connection_site("Office server", "x")) == ""
    finally:
        photo_roots.set_local_photo_root(name, "")


@pytest.mark.qgis
def test_read_only_role_says_read_only(dock, pg_cluster, pg_database, monkeypatch):
    from rockphoto_plugin.gui.dock import EpochDialog
    from rockphoto_plugin.gui.site_dialogs import SitePropertiesDialog

    with create_site(pg_cluster.url(pg_database, "north"), "北法面") as s:
        s.add_epoch(Epoch("2026-10"))
    admin = pg_cluster.connect(pg_database)
    cur = admin.cursor()
    cur.execute("DO $$BEGIN IF NOT EXISTS (SELECT 1 FROM pg_roles WHERE rolname = "
                "'rp_client') THEN CREATE ROLE rp_client LOGIN; END IF; END$$")
    cur.execute("GRANT USAGE ON SCHEMA site_north TO rp_client")
    cur.execute("GRANT SELECT ON ALL TABLES IN SCHEMA site_north TO rp_client")
    cur.execute("GRANT SELECT ON public.rockphoto_sites TO rp_client")
    admin.close()
    _save_connection("Client", pg_cluster, pg_database, "rp_client")
    monkeypatch.setattr(SitePropertiesDialog, "exec_", lambda d: 0)
    dock.open_site(qgis_connection_site("Client", "north"))
    assert dock.store.read_only
    assert "Read-only: this database role may read the site but not change it." in \
        dock.site_label.text()
    assert "(read-only)" in dock.message.text()
    monkeypatch.setattr(EpochDialog, "exec_", lambda d: (d.name.setText("e-2"), 1)[1])
    assert dock.add_epoch() is None
    text = dock.message.text()
    assert text.count("read-only") == 1 and "\n" not in text, text
    assert [dock.epoch_list.item(k).text() for k in range(dock.epoch_list.count())] == \
        ["2026-10"]
    dlg = SitePropertiesDialog(dock.store, dock)
    from qgis.PyQt.QtWidgets import QLabel
    assert any("read-only" in w.text() for w in dlg.findChildren(QLabel))
    dlg.deleteLater()


@pytest.mark.qgis
def test_compare_a_site_in_the_database_puts_its_postgis_layers_on_the_map(
        dock, pg_cluster, pg_database, monkeypatch, qtbot, tmp_path):
    from qgis.core import QgsProject

    from rockphoto_plugin.app.site_copy import copy_site_to
    from rockphoto_plugin.core.deformation import simulate
    from tests.qgis.test_monitoring_map import _compare_with_ts
    from tests.site_fixtures import site_with_runs

    sc = simulate.site_scenario(str(tmp_path / "sim"))
    gpkg = str(tmp_path / "north.gpkg")
    site_with_runs(gpkg, sc)
    copy_site_to(gpkg, pg_cluster.url(pg_database, "north"))
    _save_connection("Office server", pg_cluster, pg_database, pg_cluster.superuser)
    name = qgis_connection_site("Office server", "north")
    dock.open_site(name)
    _compare_with_ts(dock, monkeypatch, qtbot, sc["ts_georef"], check=sc["ts_check"])
    text = dock.message.text()
    assert "Management level II" in text and "4 target" in text, text
    layers = dock.map_layers
    assert {"targets", "displacements", "strain", "ts_points"} <= set(layers)
    for lay in (layers[n] for n in ("targets", "displacements", "strain")):
        assert lay.providerType() == "postgres" and lay.isValid()
        assert lay.crs().authid() == "EPSG:6677"
        assert lay.featureCount() > 0
        assert lay.temporalProperties().isActive()
        assert "password" not in lay.source()
    assert layers["targets"].renderer().type() == "categorizedSymbol"   # its default style
    assert QgsProject.instance().layerTreeRoot().findGroup("RockPhoto — north slope")
    # the georeferencing record goes to the home folder, not QGIS's working folder
    assert os.path.isfile(os.path.join(os.path.expanduser("~"), "north_georef.json"))
    assert not os.path.exists("georef.json")
    # a target's time series, read from the database's layer
    dlg = dock.show_target_series(name, "T01")
    assert dlg is not None
    from rockphoto_plugin.app.monitoring_job import target_series
    rows = target_series(name, "T01")
    assert [r["epoch"] for r in rows] == ["2024-05"] and rows[0]["d_mm"] > 5
    assert isinstance(rows[0]["date"], str)
    # the results panel of a run of the site in the database
    dock.select_epoch("2024-04")
    panel = dock.open_results()
    assert panel is not None and panel.store_path == name
    panel.dock.close()

    # the client report of the site in the database, from the dock
    from qgis.PyQt.QtWidgets import QDialog

    from rockphoto_plugin.gui import report_dialog
    opened = []
    monkeypatch.setattr(report_dialog, "open_pdf", opened.append)
    out = str(tmp_path / "north.pdf")

    def exec_(dlg):
        assert dlg.output.filePath() == os.path.join(os.path.expanduser("~"),
                                                     "north_report.pdf")
        dlg.language.setCurrentIndex(dlg.language.findData("en"))
        dlg.output.setFilePath(out)
        assert dlg.buttons.button(dlg.buttons.Ok).isEnabled(), dlg.problem.text()
        return QDialog.Accepted
    monkeypatch.setattr(report_dialog.ReportDialog, "exec_", exec_)
    dock.report_button.click()
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=90000)
    assert opened == [out], dock.message.text()
    assert os.path.getsize(out) > 10000
