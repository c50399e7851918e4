"""The desktop as a surveyor meets it (issue 17), driven through the real
dock in a QGIS main window of 1366×768: the results panel opened after
*Adjust* and from the epoch's run list; a long warning that leaves every
action button on the screen; a run without scale that shows no mm; nothing
of the last site left beside a new one; the face view in a window of its
own with no transform between the face frame and the map; the total-station
check as a table; the temporal controller stepping by epoch; a click on a
measured or known target that keeps its name."""
import os

import numpy as np
import pytest

from rockphoto_plugin.app.site_store import create_site, import_project_files, open_site

from rockphoto_qgis_helpers import REPO_ROOT, process_deferred_deletes
from test_monitoring_map import _compare_with_ts, slope_site  # noqa: F401 - a fixture

SCREEN = (1366, 768)
EXAMPLE = os.path.join(REPO_ROOT, "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                     "scalebars")]


@pytest.fixture
def window(qgis_app, qgis_iface, qtbot, monkeypatch):
    """pytest-qgis' main window at 1366×768, its canvas the central widget,
    dock widgets really docked into it."""
    from qgis.core import QgsProject

    win = qgis_iface.mainWindow()
    canvas = qgis_iface.mapCanvas()
    if win.centralWidget() is not canvas:
        win.setCentralWidget(canvas)
    monkeypatch.setattr(qgis_iface, "addDockWidget",
                        lambda area, dock: win.addDockWidget(area, dock), raising=False)
    monkeypatch.setattr(qgis_iface, "removeDockWidget", win.removeDockWidget, raising=False)
    # QGIS's three rows of toolbars and its status bar take ~140 px of the 768
    from qgis.PyQt.QtWidgets import QLabel, QToolBar
    bars = QToolBar("QGIS toolbars")
    room = QLabel("toolbars")
    room.setFixedHeight(110)
    bars.addWidget(room)
    win.addToolBar(bars)
    win.statusBar().showMessage("status bar")
    win.resize(*SCREEN)
    win.show()
    qtbot.waitExposed(win)
    QgsProject.instance().clear()
    yield win
    win.removeToolBar(bars)
    bars.deleteLater()
    from qgis.PyQt.QtWidgets import QDockWidget
    for d in win.findChildren(QDockWidget):
        win.removeDockWidget(d)
        d.close()
        d.deleteLater()
    QgsProject.instance().clear()
    process_deferred_deletes()


@pytest.fixture
def dock(window, qgis_iface, qtbot):
    from qgis.PyQt.QtCore import Qt

    from rockphoto_plugin.gui.dock import RockPhotoDock

    d = RockPhotoDock(qgis_iface, window)
    qgis_iface.addDockWidget(Qt.RightDockWidgetArea, d)
    window.resizeDocks([d], [430], Qt.Horizontal)
    d.show()
    qtbot.waitExposed(d)
    yield d
    d.cancel_job()
    qtbot.waitUntil(lambda: d.task is None, timeout=20000)
    for w in d.plot_windows:
        w.close()
    d.close_site()


def _site(tmp_path, name="slope", scalebars=True):
    with create_site(tmp_path / (name + ".gpkg"), name) as site:
        import_project_files(site, "2026-10", *FILES[:3],
                             scalebars=FILES[3] if scalebars else None)
        return site.path


def _wait(qtbot, dock, timeout=60000):
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=timeout)


def _inside(widget, window):
    """The widget is shown and wholly inside the window (window coordinates)."""
    from qgis.PyQt.QtCore import QPoint, QRect
    if not widget.isVisible():
        return False
    top_left = widget.mapTo(window, QPoint(0, 0))
    return window.rect().contains(QRect(top_left, widget.size()))


def test_results_panel_after_adjust_and_from_the_run_list(dock, window, qtbot, tmp_path):
    from qgis.PyQt.QtCore import Qt

    path = _site(tmp_path)
    dock.open_site(path)
    assert dock.run_list.rowCount() == 0 and not dock.results_button.isEnabled()
    dock.adjust_button.click()
    _wait(qtbot, dock)
    panel = dock.results_panel
    assert panel is not None and panel.report.run_id == 1
    assert panel.dock.isVisible() and _inside(panel.dock, window)
    qtbot.wait(50)
    assert (window.width(), window.height()) == SCREEN, window.size()     # it scrolls
    assert window.dockWidgetArea(panel.dock) == Qt.RightDockWidgetArea
    # a tab beside the site dock: both keep the window's height
    assert panel.dock in window.tabifiedDockWidgets(dock)

    dock.adjust_button.click()                        # a second run: the panel follows
    _wait(qtbot, dock)
    assert dock.results_panel is panel and panel.report.run_id == 2
    assert dock.run_list.rowCount() == 2
    cells = [dock.run_list.item(1, k).text() for k in range(6)]   # newest first
    with open_site(path) as site:
        s = site.runs("2026-10")[0]["summary"]
    assert cells[0] == "1" and cells[2] == "%.3g" % s["sigma0"]
    assert cells[3].startswith("inner") and cells[4] == "defined"
    assert cells[5] == str(len(s["rejected"]))

    # the run list: a double click opens that run, the Results… button the selected one
    dock.tabs.setCurrentWidget(dock.run_list.parentWidget())
    assert dock.tabs.tabText(dock.tabs.currentIndex()) == "Runs (2)"
    rect = dock.run_list.visualItemRect(dock.run_list.item(1, 0))
    qtbot.mouseClick(dock.run_list.viewport(), Qt.LeftButton, pos=rect.center())
    qtbot.mouseDClick(dock.run_list.viewport(), Qt.LeftButton, pos=rect.center())
    assert panel.report.run_id == 1
    dock.run_list.selectRow(0)
    panel.dock.close()
    dock.results_button.click()
    assert dock.results_panel.report.run_id == 2 and dock.results_panel.dock.isVisible()


def test_a_long_warning_keeps_every_button_on_the_screen(dock, window, qtbot, tmp_path):
    path = _site(tmp_path)
    dock.open_site(path)
    folder = tmp_path / ("写真フォルダー_" + "とても長い名前の現場写真" * 6)
    folder.mkdir()
    bad = [folder / ("途中まで切れた写真_%02d_" % k + "x" * 60 + ".jpg") for k in range(12)]
    for p in bad:
        p.write_bytes(b"\xff\xd8\xff\xe0" + b"0" * 100)          # a truncated JPEG
    dock.add_photos([str(p) for p in bad])
    _wait(qtbot, dock)
    text = dock.message.text()
    assert all(p.name in text for p in bad) and len(text) > 2000
    qtbot.wait(50)
    assert (window.width(), window.height()) == SCREEN, window.size()
    buttons = [dock.detect_button, dock.adjust_button, dock.compare_button,
               dock.names_button, dock.inspect_button, dock.message.details_button,
               dock.add_photos_button, dock.view_button]
    outside = [b.text() for b in buttons if not _inside(b, window)]
    assert not outside
    dock.tabs.setCurrentWidget(dock.run_list.parentWidget())
    assert _inside(dock.results_button, window) and _inside(dock.run_list, window)
    assert dock.message.height() < 3 * dock.fontMetrics().height()
    # the whole text is one click away
    dlg = dock.message.details_button.click() or dock.message.dialog
    assert dlg.text_view.toPlainText() == text
    dlg.close()
    # the dock itself fits too
    assert dock.geometry().bottom() <= window.height()


def test_run_without_scale_shows_no_millimetres_and_a_new_site_nothing_old(
        dock, qtbot, tmp_path):
    path = _site(tmp_path, "free", scalebars=False)
    dock.open_site(path)
    dock.adjust_button.click()
    _wait(qtbot, dock)
    line = dock.result_label.text()
    assert "σX = " in line and "scale arbitrary" in line, line
    assert " mm" not in line and "µm" not in line
    panel = dock.results_panel
    assert "scale arbitrary" in panel.values["sigma"].text()
    assert "mm" not in panel.values["sigma"].text() and "µm" not in panel.values["sigma"].text()
    assert dock.run_list.item(0, 4).text() == "arbitrary"

    # a new empty site: no run, no summary, no panel of the other site
    with create_site(tmp_path / "empty.gpkg", "empty"):
        pass
    dock.open_site(str(tmp_path / "empty.gpkg"))
    assert dock.result_label.text() == "" and dock.run_list.rowCount() == 0
    assert dock.results_panel is None


def test_face_view_in_its_own_window_and_the_ts_check_table(dock, window, slope_site,  # noqa: F811
                                                           monkeypatch, qtbot, qgis_iface):
    from qgis.core import QgsProject

    from qgis.core import QgsApplication
    # what QGIS's message bar would show: without QGIS's own window, a failed transform
    # goes to the message log ("Cannot create transform between …")
    logged = []

    def record(text, tag, level):
        logged.append(text)
    QgsApplication.messageLog().messageReceived.connect(record)
    sc, path, names = slope_site
    dock.open_site(path)
    _compare_with_ts(dock, monkeypatch, qtbot, sc["ts_georef"], check=sc["ts_check"])
    project = QgsProject.instance()
    assert project.crs().authid() == "EPSG:6677"
    face_layers = {dock.map_layers[n] for n in dock.map_layers if n.startswith("face_")}
    # the face frame never meets the map: its layers are not in the project, so QGIS never
    # looks for a transform between it and EPSG:6677 (which it reports as an error even for
    # unchecked layers)
    assert face_layers and not any(project.mapLayer(lay.id()) for lay in face_layers)
    # the face frame's name in the site file reads in English and Japanese (the WKT's
    # name, which QGIS shows, stays ASCII: PROJ turns other characters into "?")
    import sqlite3
    with sqlite3.connect(path) as db:
        srs_name, wkt = db.execute("SELECT s.srs_name, s.definition FROM gpkg_spatial_ref_sys s"
                                   " JOIN gpkg_geometry_columns g ON g.srs_id = s.srs_id"
                                   " WHERE g.table_name = 'face_targets'").fetchone()
    assert srs_name == "RockPhoto face frame / 法面座標系" and wkt.isascii()
    assert "face frame" in dock.map_layers["face_targets"].crs().description()
    assert not set(qgis_iface.mapCanvas().layers()) & face_layers
    assert not [m for m in qgis_iface.messageBar().messages.get(2, []) if "transform" in m]

    # one click: the face view, in the face frame, with the targets drawn
    assert dock.face_button.isEnabled()
    dock.face_button.click()
    view = dock.face_view
    assert view is not None and view.parent().isVisible() and dock.comparison_views_shown()
    # the face frame's metres without a CRS on either side (as QGIS's Georeferencer shows
    # a photo): copies of the face layers, nothing for QGIS to transform
    assert not view.canvas.mapSettings().destinationCrs().isValid()
    assert set(view.sources) == face_layers
    assert len(view.canvas.layers()) == len(face_layers)
    assert not [lay for lay in view.canvas.layers() if lay.crs().isValid()]
    assert not view.extent().isEmpty()
    view.canvas.refresh()
    view.canvas.waitWhileRendering()
    qtbot.wait(100)
    img = view.canvas.grab().toImage()
    assert img.width() > 500
    # like the map: targets labelled, displacement arrows with their exaggeration, a
    # legend of each layer's classes and a scale bar
    kinds = [lay.customProperty("rockphoto/layer") for lay in view.canvas.layers()]
    assert kinds[:2] == ["face_targets", "face_displacements"] and "face_strain" in kinds
    targets = view.canvas.layers()[0]
    assert targets.labelsEnabled()
    legend = {n.name(): len(view.legend_model.layerLegendNodes(n))
              for n in view.legend_root.findLayers()}
    assert len(legend) == len(face_layers)
    assert legend["Targets"] >= 4 and legend["Area strain"] >= 5, legend
    exag = view.exaggeration()
    assert exag and legend["Displacements (×%g)" % exag] >= 2, legend
    assert "×%g" % exag in view.frame_label.text()
    length, px = view.scale_bar.last
    assert 40 <= px <= view.canvas.width() / 2.0
    assert abs(px * view.canvas.mapUnitsPerPixel() - length) < 1e-9
    assert project.layerTreeRoot().findGroup("RockPhoto — north slope").findGroup(
        "Face view") is None
    # a click on a target in the face view opens its time series, as on the map
    view.series_action.trigger()
    t01 = next(f for f in dock.map_layers["face_targets"].getFeatures()
               if f["target"] == "T01").geometry().constGet()
    p = view.canvas.getCoordinateTransform().transform(t01.x(), t01.y())
    assert view.info_tool.identify_at(int(round(p.x())), int(round(p.y()))) == ("target", "T01")
    assert dock.plot_windows and dock.plot_windows[-1].target == "T01"
    qtbot.wait(200)
    view.parent().close()                             # and the face view closed again
    qtbot.wait(100)
    assert dock.show_target_series(path, "T02").target == "T02"
    qtbot.wait(200)
    QgsApplication.messageLog().messageReceived.disconnect(record)
    assert not [m for m in logged if "transform" in m.lower()], logged

    # the total-station check as a table (seed Table 5.2.2)
    t = dock.ts_check
    assert t is not None and len(t.rows) >= 3
    assert "Total-station check" in dock.message.text()
    dlg = dock.show_ts_check()
    n = len(t.rows)
    assert dlg.table.rowCount() == n + 1 and dlg.table.item(n, 0).text() == "RMS"
    for r, row in enumerate(t.rows):
        de = dlg.table.item(r, 1).text()
        assert de == "%.1f" % row.d_e or de == "0.0"
        assert abs(np.linalg.norm([row.d_e, row.d_n, row.d_h]) - row.d_3d) < 1e-6
    rms3d = float(dlg.table.item(n, 4).text())
    assert abs(rms3d - np.sqrt(np.mean([r.d_3d ** 2 for r in t.rows]))) < 0.051
    texts = [dlg.table.item(r, k).text() for r in range(n + 1) for k in range(7)
             if dlg.table.item(r, k) is not None]
    assert not [t for t in texts if "NULL" in t or len(t.split(".")[-1]) > 1 and
                t[-1].isdigit() and "." in t]          # one decimal of a mm, no NULL

    # the temporal controller steps from epoch to epoch, not by the hour
    ts = project.timeSettings()
    span = ts.temporalRange()
    frames = span.begin().secsTo(span.end()) / 86400.0 / ts.timeStep()
    assert ts.timeStep() > 1 and round(frames) == len(names), (ts.timeStep(), frames)


def test_a_click_on_a_measured_or_known_target_keeps_its_name(qgis_app, qtbot, tmp_path):
    """Photo a of the panel: T008 measured 4 px off is measured again by a
    click on it; T007, known from photo b and the run, gets its own name."""
    import test_photo_view as PV
    from qgis.core import QgsSettings

    from rockphoto_plugin.app import photo_edits as E
    from rockphoto_plugin.gui.photo_view import GEOMETRY_KEY, PhotoView

    QgsSettings().remove(GEOMETRY_KEY)
    path, truths, _ = PV.make_site(tmp_path)
    # the run orients photo a exactly (what an adjustment leaves): T007 is predicted
    _write_orientation(path, truths)
    v = PhotoView(path, PV.EPOCH, cache_dir=str(tmp_path / "cache"))
    qtbot.addWidget(v)
    v.resize(1000, 760)
    v.show()
    qtbot.waitExposed(v)
    v.zoom_full()
    v.canvas.waitWhileRendering()
    try:
        with open_site(path) as site:
            known = E.predicted_targets(site, PV.EPOCH, "a")
        t7 = truths["a"]["T007"]
        assert np.hypot(known["T007"][0] - t7["col_px"],
                        known["T007"][1] - t7["row_px"]) < 0.01
        v.set_tool("add")
        t8 = truths["a"]["T008"]
        PV._click(qtbot, v, t8["col_area_px"] + 1.5, t8["row_area_px"] + 1.0)
        obs = PV._obs(path, "a")
        assert "P001" not in obs and len(obs) == 19
        assert np.hypot(obs["T008"].col_px - t8["col_area_px"],
                        obs["T008"].row_px - t8["row_area_px"]) < 0.05
        assert "T008" in v.status.text()
        PV._click(qtbot, v, t7["col_area_px"] - 1.0, t7["row_area_px"] + 2.0)
        obs = PV._obs(path, "a")
        assert "T007" in obs and obs["T007"].source == "clicked" and "P001" not in obs
    finally:
        v.close_store()
        process_deferred_deletes()


def _write_orientation(path, truths):
    """Give the fake run of test_photo_view's site photo a's true orientation
    and the true target coordinates (as an adjustment would)."""
    import test_photo_view as PV

    from rockphoto_plugin.core import render as R

    eo = R.look_at((0.1, 0.05, 1.2), (0, 0, 0))        # make_site's photo a
    with open_site(path) as site:
        run = site.runs(PV.EPOCH)[-1]["id"]
        with site.transaction():
            site._db.execute("INSERT INTO rockphoto_result_photos VALUES "
                             "(?, ?, ?, ?, ?, ?, ?, ?, ?)", (run, "a", *map(float, eo), 0.0))
            for t in truths["a"].values():
                site._db.execute("INSERT INTO rockphoto_result_points (run_id, target, x, y, z) "
                                 "VALUES (?, ?, ?, ?, ?)", (run, t["name"], t["X"], t["Y"],
                                                            t["Z"]))


def _jpeg_with_time(path, img, when):
    """A JPEG whose EXIF holds only DateTimeOriginal (no camera: no Make,
    FocalLength or focal-plane resolution)."""
    import struct

    import cv2
    ok, data = cv2.imencode(".jpg", img)
    assert ok
    tiff = (b"II*\x00" + struct.pack("<I", 8)
            + struct.pack("<H", 1) + struct.pack("<HHII", 0x8769, 4, 1, 26) + struct.pack("<I", 0)
            + struct.pack("<H", 1) + struct.pack("<HHII", 0x9003, 2, 20, 44)
            + struct.pack("<I", 0) + when.encode() + b"\x00")
    app1 = b"Exif\x00\x00" + tiff
    data = bytes(data)
    path.write_bytes(data[:2] + b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1
                     + data[2:])
    return str(path)


def test_photos_without_exif_camera_get_one_chosen_and_the_epoch_its_date(
        dock, qtbot, tmp_path, monkeypatch):
    from qgis.PyQt.QtWidgets import QDialog

    from rockphoto_plugin.app.site_store import Epoch
    from rockphoto_plugin.core import render as R
    from rockphoto_plugin.core.camera_model import Camera
    from rockphoto_plugin.core.photos import read_photo

    cam = Camera("sim", 400, 300, 0.02, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    scene = R.flat_panel_scene(4, 3, 0.1, 0.012)
    paths = []
    for k, eye in enumerate([(0.1, 0.05, 1.0), (-0.12, 0.0, 1.05)]):
        img, _ = R.render_photo(scene, cam, R.look_at(eye, (0, 0, 0)), seed=k)
        paths.append(_jpeg_with_time(tmp_path / ("p%d.jpg" % k), img,
                                     "2026:10:0%d 09:30:00" % (k + 1)))
    assert read_photo(paths[0]).exif["DateTimeOriginal"].startswith("2026:10:01 09:30")
    with create_site(tmp_path / "noexif.gpkg", "noexif") as site:
        site.add_epoch(Epoch("第1回", "2026-12-01T08:00:00"))
        path = site.path
    dock.open_site(path)
    asked = {}

    class Choice:
        def __init__(self, paths):
            asked["paths"] = list(paths)

        def exec_(self):
            # "New camera…": the camera table gets the body the photos were taken with
            dock.store.put_camera(cam)
            return QDialog.Accepted

        def camera(self):
            return "sim"
    monkeypatch.setattr(dock, "camera_choice_dialog", Choice)
    monkeypatch.setattr(dock, "epoch_date_question",
                        lambda epoch, taken: asked.setdefault("date", (epoch, taken)) and True)
    dock.add_photos(paths)
    qtbot.waitUntil(lambda: dock.task is None and "paths" in asked, timeout=30000)
    qtbot.waitUntil(lambda: dock.task is None and dock.photo_names() == ["p0", "p1"],
                    timeout=30000)
    assert asked["paths"] == paths
    with open_site(path) as site:
        assert {p.camera for p in site.photos("第1回")} == {"sim"}
        assert site.epochs()[0].date == "2026-10-01T09:30:00"      # the earliest photo
    assert asked["date"] == ("第1回", "2026-10-01T09:30:00")
    assert "camera_table" not in dock.message.text()


def test_one_line_per_photo_without_a_camera(tmp_path):
    from rockphoto_plugin.app.site_store import Epoch
    from rockphoto_plugin.app.site_workflow import add_photos
    from rockphoto_plugin.core import render as R
    from rockphoto_plugin.core.camera_model import Camera

    cam = Camera("sim", 400, 300, 0.02, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    img, _ = R.render_photo(R.flat_panel_scene(4, 3, 0.1, 0.012), cam,
                            R.look_at((0.1, 0.05, 1.0), (0, 0, 0)))
    p = _jpeg_with_time(tmp_path / "IMG_1.jpg", img, "2026:10:01 09:30:00")
    with create_site(tmp_path / "s.gpkg", "s") as site:
        site.add_epoch(Epoch("e"))
        out = add_photos(site, "e", [p])
    assert out.no_camera == [p] and not out.added and len(out.warnings) == 1
    w = out.warnings[0]
    assert "\n" not in w and "IMG_1.jpg" in w and "camera_table" not in w and \
        "choose or create" in w
