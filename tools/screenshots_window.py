"""``make screenshots`` (part two): the whole QGIS main window at 1366×768
after each step of the workflow, driven by clicks on the plugin's own
buttons in the real QGIS application (issue 17).

Run by QGIS itself under Xvfb (``qgis --code tools/screenshots_window.py``,
see ``tools/screenshots.py --window``), with the environment variables
``RP_ROOT`` (the repository), ``RP_OUT`` (the output folder) and ``RP_LANG``
(``en`` or ``ja``).  Each shot is the whole X screen (the main window and
the windows over it): ``window_<lang>_<nn>_<step>.png``.  The file dialogs
are answered with the demo sites (a person would pick the same files); the
comparison dialog is filled as in the tests.
"""
import os
import sys
import time
import traceback

ROOT = os.environ.get("RP_ROOT") or os.getcwd()
OUT = os.environ.get("RP_OUT") or os.path.join(ROOT, "build", "screenshots")
LANG = os.environ.get("RP_LANG", "en")
SIZE = (1366, 768)
sys.path.insert(0, ROOT)
sys.path.insert(0, os.path.join(ROOT, "tools"))


def _pump(seconds):
    from qgis.core import QgsApplication
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        QgsApplication.processEvents()
        time.sleep(0.02)


def _wait(predicate, timeout=120.0):
    from qgis.core import QgsApplication
    end = time.monotonic() + timeout
    while not predicate() and time.monotonic() < end:
        QgsApplication.processEvents()
        time.sleep(0.02)
    _pump(0.3)


class Shooter:
    def __init__(self):
        self.n = 0

    def __call__(self, step):
        from qgis.PyQt.QtGui import QGuiApplication
        _pump(0.8)
        self.n += 1
        path = os.path.join(OUT, "window_%s_%02d_%s.png" % (LANG, self.n, step))
        QGuiApplication.primaryScreen().grabWindow(0).save(path)
        print("screenshots:", os.path.relpath(path, ROOT), flush=True)


def _answer_file_dialogs(open_path="", save_path=""):
    from qgis.PyQt.QtWidgets import QFileDialog
    QFileDialog.getOpenFileName = staticmethod(lambda *a, **k: (open_path, ""))
    QFileDialog.getSaveFileName = staticmethod(lambda *a, **k: (save_path, ""))


def run():
    from qgis.core import QgsProject, QgsSettings
    from qgis.utils import iface

    os.makedirs(OUT, exist_ok=True)
    shoot = Shooter()
    win = iface.mainWindow()
    win.showNormal()
    win.setGeometry(0, 0, *SIZE)
    win.resize(*SIZE)
    _pump(1.0)
    QgsSettings().remove("rockphoto/photo_view/geometry")
    QgsSettings().remove("rockphoto/face_view/geometry")

    # the plugin, as QGIS loads an installed one (its translation follows QGIS's locale)
    import rockphoto_plugin
    plugin = rockphoto_plugin.classFactory(iface)
    plugin.initGui()
    work = os.path.join(OUT, "window_" + LANG)
    os.makedirs(work, exist_ok=True)
    from rockphoto_plugin.core.project_files import read_cameras
    from rockphoto_plugin.demo import render_slope_set
    render = render_slope_set(os.path.join(work, "rendered"))
    photos = sorted(os.path.join(render["folder"], "photos", n)
                    for n in os.listdir(os.path.join(render["folder"], "photos")))
    site_path = os.path.join(work, "slope_%s.gpkg" % LANG)
    if os.path.exists(site_path):
        os.remove(site_path)

    # 1. the site dock from the toolbar
    plugin.dock_action.trigger()
    dock = plugin.dock
    _pump(0.5)
    shoot("dock_opened")

    # 2. New site…, Add epoch…, the camera (Cameras…), Add photos…, the scale bar
    from qgis.PyQt.QtWidgets import QDialog, QFileDialog
    from rockphoto_plugin.gui import dock as dock_module
    _answer_file_dialogs(save_path=site_path)
    dock.new_button.click()

    def epoch_dialog(self):
        self.name.setText("2026-11")
        return QDialog.Accepted
    dock_module.EpochDialog.exec_ = epoch_dialog
    dock.add_epoch_button.click()
    camera = read_cameras(render["cameras"])[0]

    def camera_dialog(self):
        self._add_row(camera)
        return QDialog.Accepted
    dock_module.CameraDialog.exec_ = camera_dialog
    dock.cameras_button.click()
    QFileDialog.getOpenFileNames = staticmethod(lambda *a, **k: (photos, ""))
    dock.add_photos_button.click()
    _wait(lambda: dock.task is None, 120)
    # the render's bars.csv is a bar library (bars between coded targets): its own button
    _answer_file_dialogs(open_path=render["bars"])
    dock.tabs.setCurrentIndex(2)
    dock.import_library_button.click()
    dock.tabs.setCurrentIndex(0)
    dock.photo_table.selectRow(0)
    shoot("photos_added")

    # 3. Detect targets
    dock.detect_button.click()
    _wait(lambda: dock.task is None, 300)
    shoot("detected")

    # 4. Adjust: the results panel opens on the new run
    dock.adjust_button.click()
    _wait(lambda: dock.task is None, 300)
    shoot("adjusted_results_panel")
    if dock.results_panel is not None:
        panel = dock.results_panel
        panel.tabs.setCurrentIndex(1)
        shoot("results_panel_photos")
        panel.tabs.setCurrentIndex(0)

    # 5. the photo view on the selected photo
    dock.photo_table.selectRow(2)
    dock.view_button.click()
    _pump(1.5)
    shoot("photo_view")
    for view in list(dock.photo_views):
        if view.parent() is not None:
            view.parent().close()
    if dock.results_panel is not None and dock.results_panel.dock is not None:
        dock.results_panel.dock.close()

    # 6. a long warning: photos that cannot be read
    bad = []
    for k in range(6):
        p = os.path.join(work, "truncated_copy_from_the_field_laptop_%02d_%s.jpg"
                         % (k, "x" * 40))
        with open(p, "wb") as fh:
            fh.write(b"\xff\xd8\xff\xe0" + b"0" * 64)
        bad.append(p)
    dock.add_photos(bad)
    _wait(lambda: dock.task is None, 60)
    shoot("long_warning")

    # 7. two epochs of a sliding block, compared with a total-station file
    from rockphoto_plugin.core.deformation import simulate
    from rockphoto_plugin.gui.compare_dialog import CompareDialog
    from tests.site_fixtures import site_with_runs
    sim = os.path.join(work, "monitoring")
    sc = simulate.site_scenario(sim)
    mpath = os.path.join(sim, "north_slope.gpkg")
    if os.path.exists(mpath):
        os.remove(mpath)
    names = site_with_runs(mpath, sc)
    _answer_file_dialogs(open_path=mpath)
    dock.open_button.click()
    dock.select_epoch(names[-1])
    shoot("monitoring_site_opened")

    def fill(dlg):
        dlg.crs.setCurrentIndex(dlg.crs.findData("EPSG:6677"))
        dlg.georef.setFilePath(sc["ts_georef"])
        dlg.check.setFilePath(sc["ts_check"])
        dlg.exaggeration.setValue(200)
        dlg.show()
        _pump(0.5)
        shoot("compare_dialog")
        dlg.buttons.button(dlg.buttons.Ok).click()
        return dlg.result()
    CompareDialog.exec_ = fill
    dock.compare_button.click()
    _wait(lambda: dock.task is None, 300)
    shoot("compared_map")

    # 8. the total-station check, the face view, a target's time series
    dlg = dock.show_ts_check()
    if dlg is not None:
        dlg.move(win.geometry().center() - dlg.rect().center())
        shoot("ts_check")
        dlg.close()
    view = dock.open_face_view()
    if view is not None:
        shoot("face_view")
        view.parent().close()
    series = dock.show_target_series(mpath, "T01")
    if series is not None:
        series.move(win.geometry().center() - series.rect().center())
        shoot("time_series")
        series.close()
    # 9. the temporal controller (QGIS's clock button), stepping by epoch on the map
    try:
        temporal_shots(win, iface, shoot)
    except Exception:  # noqa: BLE001 - a shot less, not a failure
        traceback.print_exc()
    QgsProject.instance().setDirty(False)


def temporal_shots(win, iface, shoot):
    """Open QGIS's temporal controller as a user does (its button on the map
    navigation toolbar), animate, and shoot the map at each epoch's frame."""
    from qgis.core import QgsTemporalNavigationObject
    from qgis.PyQt.QtWidgets import QAction, QDockWidget
    action = next((a for a in win.findChildren(QAction)
                   if a.objectName() == "mActionTemporalController"), None)
    if action is None:
        print("screenshots: Error: no temporal controller action in QGIS's window", flush=True)
        return
    if not action.isChecked():
        action.trigger()
    _pump(0.5)
    dock = next((d for d in win.findChildren(QDockWidget)
                 if d.isVisible() and "emporal" in d.objectName()), None)
    if dock is None:
        print("screenshots: Error: the temporal controller did not open: %s"
              % sorted(d.objectName() for d in win.findChildren(QDockWidget)), flush=True)
        return
    nav = iface.mapCanvas().temporalController()
    nav.setNavigationMode(QgsTemporalNavigationObject.Animated)
    _pump(0.5)
    frames = nav.totalFrameCount()
    for k in range(frames):
        nav.setCurrentFrameNumber(k)
        iface.mapCanvas().refresh()
        _wait(lambda: not iface.mapCanvas().isDrawing(), 30)
        shoot("temporal_controller_frame%d_of_%d" % (k + 1, frames))


def main():
    try:
        run()
        code = 0
    except Exception:  # noqa: BLE001 - report and leave QGIS
        traceback.print_exc()
        code = 1
    sys.stdout.flush()
    os._exit(code)


if os.environ.get("RP_OUT"):
    from qgis.PyQt.QtCore import QTimer
    QTimer.singleShot(3000, main)
