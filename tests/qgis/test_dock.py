"""The RockPhoto dock in a real, headless QGIS (issue 9): a site with a
non-ASCII path created through the dock, an epoch through its dialog, photos
added through the file dialog and by drag-and-drop (a truncated JPEG named,
the rest added), targets detected and the epoch adjusted in QGIS tasks, a
cancelled job that writes nothing, and the site found again on reopening."""
import os

import cv2
import pytest

from rockphoto_plugin.app.site_store import create_site, import_project_files, open_site
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera

from rockphoto_qgis_helpers import REPO_ROOT, process_deferred_deletes

CAMERA = Camera("sim", 400, 300, 0.02, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
EPOCH = "第1回"
EXAMPLE = os.path.join(REPO_ROOT, "examples", "slope")
EYES = [(0.1, 0.05, 1.0), (-0.12, 0.0, 1.05), (0.0, -0.1, 1.0), (0.08, 0.1, 0.95)]


def _render(path, eye, seed):
    scene = R.flat_panel_scene(4, 3, 0.1, 0.012)
    img, _ = R.render_photo(scene, CAMERA, R.look_at(eye, (0, 0, 0)), noise=0.005,
                            blur_px=0.8, seed=seed)
    cv2.imwrite(str(path), img)
    return str(path)


@pytest.fixture
def photos(tmp_path):
    folder = tmp_path / "写真"
    folder.mkdir()
    paths = [_render(folder / ("p%d.%s" % (k, "jpg" if k % 2 else "png")), eye, k)
             for k, eye in enumerate(EYES)]
    data = open(paths[1], "rb").read()
    bad = folder / "途中まで.jpg"
    bad.write_bytes(data[:len(data) // 2])
    return paths, str(bad)


@pytest.fixture
def settings():
    from qgis.core import QgsSettings

    from rockphoto_plugin.gui.settings import PREFIX, Settings, load_settings, save_settings
    old = load_settings()
    save_settings(Settings(0.1, "none", 5.0, "bright"))
    yield load_settings
    save_settings(old)
    assert QgsSettings().value(PREFIX + "codes") == old.codes


@pytest.fixture
def dock(qgis_app, qgis_iface, qtbot, settings):
    from rockphoto_plugin.gui.dock import RockPhotoDock

    d = RockPhotoDock(qgis_iface)
    qtbot.addWidget(d)
    d.resize(420, 860)
    d.show()
    qtbot.waitExposed(d)
    yield d
    d.cancel_job()
    qtbot.waitUntil(lambda: d.task is None, timeout=20000)
    d.close_site()
    process_deferred_deletes()


def _wait_job(qtbot, dock, timeout=60000):
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=timeout)


def _accept_with(monkeypatch, cls, fill):
    """Make ``cls.exec_`` fill the dialog's fields and accept it."""
    from qgis.PyQt.QtWidgets import QDialog

    def exec_(self):
        fill(self)
        return QDialog.Accepted
    monkeypatch.setattr(cls, "exec_", exec_)


def _drop(widget, paths):
    from qgis.PyQt.QtCore import QMimeData, QPoint, Qt, QUrl
    from qgis.PyQt.QtGui import QDragEnterEvent, QDropEvent
    from qgis.PyQt.QtWidgets import QApplication

    mime = QMimeData()
    mime.setUrls([QUrl.fromLocalFile(p) for p in paths])
    pos = QPoint(20, 20)
    enter = QDragEnterEvent(pos, Qt.CopyAction, mime, Qt.LeftButton, Qt.NoModifier)
    QApplication.sendEvent(widget, enter)
    drop = QDropEvent(pos, Qt.CopyAction, mime, Qt.LeftButton, Qt.NoModifier)
    QApplication.sendEvent(widget, drop)
    return enter.isAccepted(), drop.isAccepted()


def _japanese_screenshot(dock, path):
    """The same site in a dock made with the Japanese translation installed."""
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.gui.dock import RockPhotoDock
    from rockphoto_plugin.translation import translation_file

    translator = QTranslator()
    assert translator.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(translator)
    try:
        ja = RockPhotoDock(dock.iface)
        ja.resize(dock.size())
        ja.open_site(dock.site_path)
        ja.result_label.setText(ja.tr(
            "Run {run}: σ0 = {s0:.2f} ({it} iterations{conv})\n"
            "σX = {sx:.2f} mm, σY = {sy:.2f} mm, σZ = {sz:.2f} mm").format(
            run=1, s0=1.02, it=5, conv="", sx=0.31, sy=0.29, sz=0.84))
        assert ja.detect_button.text() == "ターゲット検出"
        assert ja.tabs.tabText(0) == "写真"
        ja.show()
        assert ja.grab().save(path)
        ja.close_site()
        ja.close()
        ja.deleteLater()
    finally:
        QCoreApplication.removeTranslator(translator)


def test_site_workflow_through_the_dock(dock, qtbot, monkeypatch, tmp_path, photos, repo_root):
    from qgis.PyQt.QtCore import QDateTime, Qt
    from qgis.PyQt.QtWidgets import QFileDialog

    from rockphoto_plugin.gui import dock as dock_module
    from rockphoto_plugin.gui.dock import COL_CAMERA, COL_STATUS, COL_TARGETS
    from rockphoto_plugin.gui import photo_view

    site_path = str(tmp_path / "計測_結果.gpkg")
    monkeypatch.setattr(QFileDialog, "getSaveFileName",
                        staticmethod(lambda *a, **k: (site_path[:-5], "")))
    dock.new_button.click()
    assert dock.site_path == site_path and os.path.isfile(site_path)
    assert "計測_結果" in dock.site_label.text()
    assert not dock.add_photos_button.isEnabled()          # no epoch yet

    def epoch(d):
        d.name.setText(EPOCH)
        d.date.setDateTime(QDateTime.fromString("2026-10-01T09:30:00", Qt.ISODate))
        d.operator.setText("山田")
        d.weather.setText("曇り")
        d.notes.setPlainText("北側斜面")
    _accept_with(monkeypatch, dock_module.EpochDialog, epoch)
    dock.add_epoch_button.click()
    assert dock.current_epoch() == EPOCH and dock.add_photos_button.isEnabled()

    def camera(d):
        d._add_row(CAMERA)
    _accept_with(monkeypatch, dock_module.CameraDialog, camera)
    dock.cameras_button.click()
    assert dock.camera_names() == ["sim"]

    paths, bad = photos
    monkeypatch.setattr(QFileDialog, "getOpenFileNames",
                        staticmethod(lambda *a, **k: ([paths[0], bad, paths[1]], "")))
    dock.add_photos_button.click()
    _wait_job(qtbot, dock)
    assert dock.photo_names() == ["p0", "p1"]
    assert "途中まで.jpg" in dock.message.text() and "truncated" in dock.message.text()

    # drag and drop onto the table: photo files taken, other files ignored
    txt = tmp_path / "notes.txt"
    txt.write_text("x")
    assert _drop(dock.photo_table.viewport(), [str(txt)]) == (False, False)
    assert dock.task is None
    assert _drop(dock.photo_table.viewport(), paths[2:]) == (True, True)
    _wait_job(qtbot, dock)
    assert dock.photo_names() == ["p0", "p1", "p2", "p3"]
    row = [dock.photo_table.item(0, k).text() for k in range(1, 7)]
    assert row == ["p0", "0", dock.tr("not measured"), "sim", "400×300", "–"]
    # thumbnails are read in a background task, then shown
    qtbot.waitUntil(lambda: dock._thumb_task is None and all(
        dock.photo_table.item(r, 0).data(Qt.DecorationRole) is not None for r in range(4)),
        timeout=20000)
    pix = dock.photo_table.item(0, 0).data(Qt.DecorationRole)
    assert (pix.width(), pix.height()) == (56, 42)          # 400×300 scaled into 56×42

    # detection in a task; the UI is not blocked meanwhile
    dock.detect_button.click()
    assert dock.cancel_button.isEnabled() and not dock.detect_button.isEnabled()
    _wait_job(qtbot, dock)
    assert "48" in dock.message.text()
    with open_site(site_path) as site:
        obs = site.observations(EPOCH)
    assert len(obs) == 48 and {o.source for o in obs} == {"detected"}
    assert min(o.sigma_px for o in obs) >= 0.01
    assert [dock.photo_table.item(r, COL_TARGETS).text() for r in range(4)] == ["12"] * 4
    assert dock.photo_table.item(0, COL_STATUS).text() == dock.tr("measured")

    shots = os.path.join(repo_root, "build", "screenshots")
    os.makedirs(shots, exist_ok=True)
    assert dock.grab().save(os.path.join(shots, "dock.png"))
    assert dock.minimumSizeHint().width() <= 420            # fits a QGIS side dock
    _japanese_screenshot(dock, os.path.join(shots, "dock_ja.png"))

    # the camera column is edited through the site's cameras
    assert dock.photo_table.itemDelegateForColumn(COL_CAMERA) is not None
    dock.photo_table.item(0, COL_CAMERA).setText("nope")             # not a camera: refused
    assert "nope" in dock.message.text()
    assert dock.photo_table.item(0, COL_CAMERA).text() == "sim"

    # the photo view opens on the selected photo
    calls = []
    monkeypatch.setattr(photo_view, "open_photo_view", lambda *a: calls.append(a) or "view")
    dock.photo_table.selectRow(1)
    dock.view_button.click()
    assert calls == [(dock.iface, site_path, EPOCH, "p1")]

    # reopened: everything is there
    dock.close_site()
    assert dock.store is None
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: (site_path, "")))
    dock.open_button.click()
    assert dock.current_epoch() == EPOCH and dock.photo_names() == ["p0", "p1", "p2", "p3"]
    e = dock.store.epochs()[0]
    assert (e.date, e.operator, e.weather, e.notes) == ("2026-10-01T09:30:00", "山田", "曇り",
                                                         "北側斜面")
    assert len(dock.store.observations(EPOCH)) == 48


def test_adjust_in_a_task_and_a_cancelled_one_writes_nothing(dock, qtbot, tmp_path):
    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                         "scalebars")]
    folder = tmp_path / "現場"
    folder.mkdir()
    with create_site(folder / "斜面.gpkg", "斜面") as site:
        import_project_files(site, "2026-10", *files[:3], scalebars=files[3])
        path = site.path
    dock.open_site(path)
    assert dock.current_epoch() == "2026-10" and len(dock.photo_names()) == 15
    dock.adjust_button.click()
    _wait_job(qtbot, dock)
    text = dock.result_label.text()
    assert "σ0 = " in text and "σX = " in text and " mm" in text, dock.message.text()
    with open_site(path) as site:
        assert len(site.runs("2026-10")) == 1

    task = dock.adjust()
    assert task is not None
    dock.cancel_button.click()            # a queued task may end at once
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    assert dock.tr("nothing was written") in dock.message.text()
    with open_site(path) as site:
        assert len(site.runs("2026-10")) == 1


def test_control_and_scale_bar_tables(dock, monkeypatch, tmp_path):
    from qgis.PyQt.QtWidgets import QFileDialog, QTableWidgetItem

    with create_site(tmp_path / "s.gpkg", "s") as site:
        path = site.path
    dock.open_site(path)
    ctrl = tmp_path / "基準点.csv"
    ctrl.write_text("target,X,Y,Z,sX,sY,sZ\nT1,0,0,0,0,0,0\nT2,1.5,0,0.2,0.001,0.001,0.002\n",
                    encoding="utf-8")
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: (str(ctrl), "")))
    dock.import_control_button.click()
    assert dock.control_table.rowCount() == 2
    assert [c.target for c in dock.store.control()] == ["T1", "T2"]
    dock.control_table.item(1, 1).setText("1.25")
    assert dock.store.control()[1].xyz[0] == 1.25
    dock.control_table.item(1, 2).setText("abc")
    assert "abc" in dock.message.text()
    assert dock.store.control()[1].xyz[1] == 0.0             # the bad edit is not kept

    bars = tmp_path / "bars.csv"
    bars.write_text("from,to,length_m,sigma_m\nT1,T2,1.0,0.0001\n", encoding="utf-8")
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: (str(bars), "")))
    dock.import_bars_button.click()
    assert dock.bar_table.rowCount() == 1
    assert dock.bar_table.item(0, 4).text() == "0.100"       # σ in mm
    t = dock.bar_table
    t.insertRow(1)
    for k, v in enumerate(["B2", "T1", "T3", "2.0", "0.2"]):
        t.setItem(1, k, QTableWidgetItem(v))
    assert [(b.name, b.end, b.sigma_m) for b in dock.store.scalebars()] == [
        ("", "T2", 0.0001), ("B2", "T3", 0.0002)]


def test_settings_dialog_round_trip(qgis_app, settings):
    from rockphoto_plugin.gui.settings import SettingsDialog, save_settings

    d = SettingsDialog(settings())
    d.sigma.setValue(0.25)
    d.codes.setCurrentIndex(d.codes.findData("ring14"))
    d.polarity.setCurrentIndex(d.polarity.findData("dark"))
    d.calib.setCurrentIndex(d.calib.findData("c,xp,yp"))
    save_settings(d.values())
    got = settings()
    assert (got.sigma_px, got.codes, got.polarity, got.code_families(), got.calib) == \
        (0.25, "ring14", "dark", ("ring14",), "c,xp,yp")
    d.deleteLater()


def test_compare_epochs_in_a_task(dock, qtbot, monkeypatch, tmp_path):
    """Two adjusted epochs of the same photos: Compare… opens the comparison
    dialog, runs as a task and reports the management level; without a
    total-station file the face-view layers come on the map."""
    from qgis.core import QgsProject

    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import Epoch
    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                         "scalebars")]
    with create_site(tmp_path / "two.gpkg", "two") as site:
        site.add_epoch(Epoch("2026-09", "2026-09-01T10:00:00+09:00"))
        import_project_files(site, "2026-09", *files[:3], scalebars=files[3])
        import_project_files(site, "2026-10", *files[:3])
        path = site.path
    for e in ("2026-09", "2026-10"):
        adjust_epoch(AdjustEpochRequest(path, e))
    dock.open_site(path)
    dock.epoch_list.setCurrentRow(1)
    assert dock.current_epoch() == "2026-10" and dock.compare_button.isEnabled()
    seen = {}

    def fill(d):
        seen["reference"] = d.reference.currentData()
        seen["epochs"] = d.choices().epochs
        d.stable_chosen.click()                       # fewer than 3 chosen: refused
        assert not d.buttons.button(d.buttons.Ok).isEnabled() and d.problem.text()
        d.stable_auto.click()
        assert d.buttons.button(d.buttons.Ok).isEnabled()
    _accept_with(monkeypatch, CompareDialog, fill)
    QgsProject.instance().clear()
    dock.compare_button.click()
    _wait_job(qtbot, dock)
    assert seen == {"reference": "2026-09", "epochs": ["2026-10"]}
    # the same observations: nothing moved
    assert "I" in dock.message.text() and "0 target" in dock.message.text(), \
        dock.message.text()
    assert {"face_targets", "face_displacements", "face_strain"} <= set(dock.map_layers)
    assert all(lay.isValid() and lay.featureCount() for lay in dock.map_layers.values())
    group = QgsProject.instance().layerTreeRoot().findGroup("RockPhoto — two")
    assert group is not None and group.findGroup("Face view").isVisible()
    assert QgsProject.instance().crs() == dock.map_layers["face_targets"].crs()
    QgsProject.instance().clear()


def test_photos_without_focal_length_ask_for_it_once(dock, qtbot, monkeypatch, tmp_path):
    """Photos whose EXIF has only UniqueCameraModel (issue 16.10): the dock
    asks for the lens's focal length once, then adds them with one camera
    per folder (no serial numbers) and says so."""
    import sys

    from qgis.PyQt.QtWidgets import QInputDialog

    sys.path.insert(0, os.path.join(REPO_ROOT, "tests", "core"))
    from exif_jpeg import exif_jpeg

    from rockphoto_plugin.app.site_store import Epoch
    paths = []
    for folder, names in (("body1", ["DSC_0001", "DSC_0002"]), ("body2", ["DSC_0101"])):
        (tmp_path / folder).mkdir()
        paths += [exif_jpeg(tmp_path / folder / (n + ".jpg"), 60, 40,
                            UniqueCameraModel="Nikon D5600") for n in names]
    with create_site(tmp_path / "d5600.gpkg", "d5600") as site:
        site.add_epoch(Epoch("e1", "2026-10-01"))
        path = site.path
    dock.open_site(path)
    asked = []

    def get_double(parent, title, label, *args):
        asked.append(label)
        return 18.0, True
    monkeypatch.setattr(QInputDialog, "getDouble", staticmethod(get_double))
    dock.add_photos(paths)
    qtbot.waitUntil(lambda: dock.task is None and len(dock.photo_names()) == 3, timeout=60000)
    assert len(asked) == 1 and "3 photo(s)" in asked[0]
    assert "one camera is proposed per photo series" in dock.message.text()
    with open_site(path) as site:
        cams = {c.name: c for c in site.cameras()}
        assert set(cams) == {"Nikon D5600 (body1) 18mm", "Nikon D5600 (body2) 18mm"}
        assert {p.camera for p in site.photos("e1") if p.name == "DSC_0101"} == \
            {"Nikon D5600 (body2) 18mm"}


def test_html_in_a_message_is_shown_as_text(dock):
    """A target name holding HTML (``<img src=...>``, ``<a href=...>``) was
    rendered by the dock's message label; it is shown as the text it is."""
    from qgis.core import Qgis
    from qgis.PyQt.QtCore import Qt

    name = "<b>T1</b><img src='http://x.invalid/a.png'>"
    dock.show_message("target '%s' has one ray" % name, Qgis.MessageLevel.Warning)
    assert dock.message.textFormat() == Qt.PlainText
    assert dock.message.text() == "target '%s' has one ray" % name
    for label in (dock.result_label, dock.site_label):
        assert label.textFormat() == Qt.PlainText


def test_a_scale_bar_imported_through_the_dock_gives_the_run_a_scale(
        dock, qtbot, monkeypatch, tmp_path_factory):
    """``make screenshots`` imported the demo's bar library with *Import CSV…*
    (the scale-bar file's button), which refused it, and adjusted without
    scale: either button now takes a library, and the run is scaled."""
    import csv

    from qgis.PyQt.QtWidgets import QFileDialog

    from rockphoto_plugin import demo
    from rockphoto_plugin.app.site_store import Epoch, Photo
    from rockphoto_plugin.core.project_files import read_cameras
    from rockphoto_plugin.gui.settings import Settings, save_settings

    save_settings(Settings())                       # ring12 codes, as QGIS starts (the
    folder = tmp_path_factory.mktemp("slope")       # fixture restores the user's)
    s = demo.render_slope_set(str(folder))
    path = str(folder / "site.gpkg")
    with create_site(path, "slope") as site:
        cam = read_cameras(s["cameras"])[0]
        site.put_camera(cam)
        site.add_epoch(Epoch("2026-11"))
        with open(s["images"], newline="") as fh:
            for r in csv.DictReader(fh):
                site.add_photo(Photo("2026-11", r["image"], cam.name,
                                     os.path.join(s["folder"], r["path"])))
    dock.open_site(path)
    monkeypatch.setattr(QFileDialog, "getOpenFileName",
                        staticmethod(lambda *a, **k: (s["bars"], "")))
    dock.import_bars_button.click()                 # the library through "Import CSV…"
    a, b, length = s["bar"]
    assert [(x.name, x.start, x.end) for x in dock.store.scalebars()] == [("BAR1", a, b)]
    assert dock.bar_table.rowCount() == 1
    dock.import_library_button.click()              # the same bar again: not added twice
    assert len(dock.store.scalebars()) == 1
    dock.detect_button.click()
    _wait_job(qtbot, dock, 120000)
    dock.adjust_button.click()
    _wait_job(qtbot, dock, 120000)
    with open_site(path) as site:
        runs = site.runs("2026-11")
    assert runs, dock.message.text()
    summary = runs[-1]["summary"]
    assert summary["scale_defined"] is True
    bar = summary["scalebars"][0]
    assert abs(bar["adjusted_m"] - length) < 1e-3
    line = dock.result_label.text()
    assert "scale arbitrary" not in line and ("mm" in line or "µm" in line), line


def test_compare_with_a_reference_without_scale_is_refused_in_one_line(
        dock, qtbot, monkeypatch, tmp_path):
    """Issue 17.3: a reference epoch adjusted without scale bar or control
    cannot give displacements or management levels in mm; Compare… says so
    in one line and puts no layer on the map."""
    from qgis.core import QgsProject

    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import Epoch
    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                         "scalebars")]
    with create_site(tmp_path / "free.gpkg", "free") as site:
        site.add_epoch(Epoch("2026-09", "2026-09-01T10:00:00+09:00"))
        import_project_files(site, "2026-09", *files[:3])
        path = site.path
    adjust_epoch(AdjustEpochRequest(path, "2026-09"))                  # the site had no bar yet
    with open_site(path) as site:
        import_project_files(site, "2026-10", *files[:3], scalebars=files[3])
    adjust_epoch(AdjustEpochRequest(path, "2026-10"))
    dock.open_site(path)
    dock.epoch_list.setCurrentRow(1)
    _accept_with(monkeypatch, CompareDialog, lambda d: None)
    QgsProject.instance().clear()
    dock.compare_button.click()
    _wait_job(qtbot, dock)
    text = dock.message.text()
    assert "2026-09 has no scale" in text and "\n" not in text, text
    assert not dock.map_layers
    QgsProject.instance().clear()
