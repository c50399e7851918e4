"""``make screenshots``: PNGs of the plugin's widgets on a demo site, for a
person to look at (run under Xvfb: ``xvfb-run -a python tools/screenshots.py``).

* a site from the bundled ``examples/slope`` CSVs, adjusted with
  ``adjust_epoch`` (through ``run_job``, as the desktop runs it): the results
  panel (one PNG per tab) and a map canvas of the run's targets;
* a simulated two-epoch slope with a sliding block and total-station points:
  the comparison dialog, the monitoring layers on a map beside the layer
  tree (plan and face view) and a target's time series (also in Japanese);
* a site of rendered photos (``rockphoto_plugin.demo.render_slope_set``, the
  render's target centres with 0.05 px noise and one blunder as the
  observations): the photo view on the rejected target.

* ``--window en|ja``: the whole QGIS main window at 1366×768 after each step
  of the workflow, driven by clicks on the plugin's buttons in the real QGIS
  application (``tools/screenshots_window.py``): ``window_<lang>_*.png``.

Output: ``build/screenshots/*.png`` (and the demo sites next to them).
"""
import argparse
import csv
import os
import shutil
import sys
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
sys.path.insert(0, ROOT)
EXAMPLE = os.path.join(ROOT, "examples", "slope")
EPOCH = "2026-10"


def _wait(predicate, timeout=30.0):
    from qgis.core import QgsApplication
    end = time.monotonic() + timeout
    while not predicate() and time.monotonic() < end:
        QgsApplication.processEvents()
        time.sleep(0.01)
    QgsApplication.processEvents()


def _settle(widget, ms=300):
    from qgis.core import QgsApplication
    end = time.monotonic() + ms / 1000.0
    while time.monotonic() < end:
        QgsApplication.processEvents()
        time.sleep(0.01)


def _wait_canvas(canvas):
    canvas.refresh()
    _settle(canvas, 200)
    _wait(lambda: not canvas.isDrawing())
    _settle(canvas, 200)


def _save(widget, path):
    widget.grab().save(path)
    print("screenshots:", os.path.relpath(path, ROOT))


def example_site(folder):
    """The examples/slope site, adjusted in a QgsTask; returns (path, run_id)."""
    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import create_site, import_project_files
    from rockphoto_plugin.gui.tasks import run_job
    path = os.path.join(folder, "slope_site.gpkg")
    if os.path.exists(path):
        os.remove(path)
    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images",
                                                         "observations", "scalebars")]
    with create_site(path, "slope (example)") as site:
        import_project_files(site, EPOCH, *files[:3], scalebars=files[3])
    out = {}
    task = run_job(adjust_epoch, AdjustEpochRequest(path, EPOCH),
                   on_done=lambda r: out.update(result=r), description="adjust")
    _wait(lambda: task.outcome is not None, 120)
    if task.outcome != "done":
        raise SystemExit("screenshots: the adjustment failed: %s" % task.message)
    return path, out["result"].run_id


def rendered_site(folder):
    """Rendered photos with their true centres (+0.05 px noise, one blunder)
    as observations, adjusted; returns (path, run_id, epoch)."""
    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import create_site, import_project_files
    from rockphoto_plugin.demo import render_slope_set
    render = os.path.join(folder, "rendered")
    s = render_slope_set(render)
    rng = np.random.default_rng(7)
    obs = os.path.join(render, "observations.csv")
    with open(s["truth"], newline="", encoding="utf-8") as fh, \
            open(obs, "w", newline="", encoding="utf-8") as out:
        w = csv.writer(out)
        w.writerow(["image", "target", "col_px", "row_px", "kind"])
        for k, r in enumerate(csv.DictReader(fh)):
            dc, dr = rng.normal(0, 0.05, 2)
            if r["image"] == "IMG_03" and k % 7 == 3 and not rendered_site.blunder:
                dc, dr = 2.5, -1.5                # one blunder, to be rejected
                rendered_site.blunder = r["target"]
            w.writerow([r["image"], r["target"], "%.4f" % (float(r["col_px"]) + dc),
                        "%.4f" % (float(r["row_px"]) + dr), r["kind"]])
    bars = os.path.join(render, "scalebars.csv")
    a, b, length = s["bar"]
    with open(bars, "w", encoding="utf-8") as fh:
        fh.write("from,to,length_m,sigma_m\n%s,%s,%.6f,0.0002\n" % (a, b, length))
    path = os.path.join(folder, "rendered_site.gpkg")
    if os.path.exists(path):
        os.remove(path)
    epoch = "2026-11"
    with create_site(path, "slope (rendered)") as site:
        import_project_files(site, epoch, s["cameras"], s["images"], obs, scalebars=bars)
    res = adjust_epoch(AdjustEpochRequest(path, epoch, calib="c,xp,yp,k1,p1"))
    return path, res.run_id, epoch


rendered_site.blunder = None


def shoot_results(path, run_id, out, suffix="", tabs=None):
    from rockphoto_plugin.gui.results_panel import ResultsPanel
    opened = []
    panel = ResultsPanel(path, EPOCH, run_id, opener=lambda *a: opened.append(a))
    panel.resize(560, 860)
    panel.show()
    _settle(panel, 500)
    names = ("residuals", "photos", "camera", "checks", "warnings")
    for k, name in enumerate(names):
        if tabs is not None and name not in tabs:
            continue
        panel.tabs.setCurrentIndex(k)
        _settle(panel, 400)
        _save(panel, os.path.join(out, "results_panel%s_%d_%s.png" % (suffix, k + 1, name)))
    panel.close()


def japanese():
    """Install the plugin's Japanese translation; returns the translator."""
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator
    tr = QTranslator()
    if tr.load(os.path.join(ROOT, "i18n", "rockphoto_ja.qm")):
        QCoreApplication.installTranslator(tr)
        return tr
    print("screenshots: no rockphoto_ja.qm (make translations); Japanese skipped")
    return None


def shoot_map(path, run_id, out):
    from qgis.core import QgsMarkerSymbol, QgsLineSymbol, QgsRuleBasedRenderer
    from qgis.gui import QgsMapCanvas
    from qgis.PyQt.QtGui import QColor
    from rockphoto_plugin.app.run_report import load_report
    from rockphoto_plugin.app.site_store import open_site
    from rockphoto_plugin.gui.result_layers import result_points_layer, scalebars_layer
    with open_site(path) as site:
        rep = load_report(site, EPOCH, run_id)
        pts = result_points_layer(site, run_id, datum_targets=rep.get("datum_points"))
        bars = scalebars_layer(site, run_id)
    sym = QgsMarkerSymbol.createSimple({"name": "circle", "color": "#d7301f",
                                        "outline_color": "white", "size": "2.6"})
    root = QgsRuleBasedRenderer.Rule(None)
    for label, expr, colour in (("datum target", '"datum" = 1', "#d7301f"),
                                ("other target", '"datum" = 0', "#3182bd")):
        s = sym.clone()
        s.setColor(QColor(colour))
        root.appendChild(QgsRuleBasedRenderer.Rule(s, 0, 0, expr, label))
    pts.setRenderer(QgsRuleBasedRenderer(root))
    bars.setRenderer(bars.renderer().__class__(QgsLineSymbol.createSimple(
        {"line_color": "#31a354", "line_width": "0.6", "line_style": "dash"})))
    from qgis.PyQt.QtWidgets import QLabel, QVBoxLayout, QWidget
    frame = QWidget()
    lay = QVBoxLayout(frame)
    canvas = QgsMapCanvas()
    canvas.setCanvasColor(QColor("white"))
    ext0 = pts.extent()
    caption = QLabel(
        "<b>%s</b> — %d targets, face view (X right, Y up, metres): X %.1f … %.1f m, "
        "Y %.1f … %.1f m.<br><span style='color:#d7301f'>●</span> datum target "
        "<span style='color:#3182bd'>●</span> other target "
        "<span style='color:#31a354'>- - -</span> scale bar" % (
            pts.name(), pts.featureCount(), ext0.xMinimum(), ext0.xMaximum(),
            ext0.yMinimum(), ext0.yMaximum()))
    lay.addWidget(caption)
    lay.addWidget(canvas, 1)
    frame.resize(1000, 760)
    canvas.setLayers([pts, bars])
    ext = pts.extent()
    ext.grow(0.08 * max(ext.width(), ext.height()))
    canvas.setExtent(ext)
    frame.show()
    _wait_canvas(canvas)
    _save(frame, os.path.join(out, "map_targets.png"))
    frame.close()
    return pts, bars


def shoot_photo(path, epoch, run_id, out):
    from rockphoto_plugin.app.run_report import load_report
    from rockphoto_plugin.app.site_store import open_site
    from rockphoto_plugin.gui.photo_view import PhotoView
    with open_site(path) as site:
        rep = load_report(site, epoch, run_id)
    rej = rep.rejected
    photo, target = (rej[0].photo, rej[0].target) if rej else (rep.photos[0].photo, None)
    view = PhotoView(path, epoch)
    view.resize(1100, 800)
    view.show()
    view.show_photo(photo)
    _settle(view, 300)
    _wait_canvas(view.canvas)
    _save(view, os.path.join(out, "photo_view_full.png"))
    if target:
        view.select_target(target, centre=True)
        view.zoom_native()
        view.select_target(target, centre=True)
        _wait_canvas(view.canvas)
        _save(view, os.path.join(out, "photo_view_rejected_target.png"))
    view.close()


def shoot_dock(path, out, suffix=""):
    """The site dock on a site, its latest epoch selected, at a dock's width."""
    from rockphoto_plugin.gui.dock import RockPhotoDock
    dock = RockPhotoDock(None)
    dock.resize(420, 860)
    dock.show()
    dock.open_site(path)
    dock.epoch_list.setCurrentRow(dock.epoch_list.count() - 1)
    _settle(dock, 500)
    _save(dock, os.path.join(out, "dock%s.png" % suffix))
    dock.close_site()
    dock.close()


def shoot_monitoring(out, suffix=""):
    """The comparison dialog, the monitoring layers on a map beside the
    layer tree (plan view in JGD2011 IX, then the face view) and a target's
    time series, on a simulated two-epoch slope with a sliding block."""
    from qgis.core import QgsProject
    from qgis.gui import QgsLayerTreeMapCanvasBridge, QgsLayerTreeView, QgsMapCanvas
    from qgis.core import QgsLayerTreeModel
    from qgis.PyQt.QtGui import QColor
    from qgis.PyQt.QtWidgets import QHBoxLayout, QWidget
    from rockphoto_plugin.app.monitoring_job import (MonitoringRequest, monitor_epochs,
                                                     target_series)
    from rockphoto_plugin.app.site_store import open_site
    from rockphoto_plugin.core.deformation import simulate
    from rockphoto_plugin.gui.compare_dialog import CompareDialog
    from rockphoto_plugin.gui.monitoring_map import add_monitoring_layers
    from rockphoto_plugin.gui.time_series import TimeSeriesDialog
    from tests.site_fixtures import site_with_runs

    folder = os.path.join(out, "monitoring")
    sc = simulate.site_scenario(folder)
    path = os.path.join(folder, "north_slope%s.gpkg" % suffix)
    names = site_with_runs(path, sc)
    with open_site(path) as site:
        run = site.runs(names[0])[-1]["id"]
        targets = sorted(site.result_points(run))
    dlg = CompareDialog([(n, n + "-01") for n in names], targets, "EPSG:6677")
    dlg.georef.setFilePath(sc["ts_georef"])
    dlg.show()
    _settle(dlg, 300)
    _save(dlg, os.path.join(out, "compare_dialog%s.png" % suffix))
    c = dlg.choices()
    dlg.close()
    res = monitor_epochs(MonitoringRequest(path, c.reference, c.epochs, crs=c.crs,
                                           georef=c.georef, exaggeration=c.exaggeration))
    project = QgsProject.instance()
    project.clear()
    frame = QWidget()
    row = QHBoxLayout(frame)
    tree = QgsLayerTreeView()
    model = QgsLayerTreeModel(project.layerTreeRoot())
    model.setFlag(QgsLayerTreeModel.AllowNodeChangeVisibility)
    tree.setModel(model)
    canvas = QgsMapCanvas()
    canvas.setCanvasColor(QColor("white"))
    bridge = QgsLayerTreeMapCanvasBridge(project.layerTreeRoot(), canvas)
    row.addWidget(tree, 2)
    row.addWidget(canvas, 5)
    frame.resize(1400, 820)
    frame.show()
    _settle(frame, 200)
    layers = add_monitoring_layers(path, "north slope", res.layers.exaggeration, project,
                                   canvas)
    tree.expandAll()
    _wait_canvas(canvas)
    _save(frame, os.path.join(out, "map_monitoring_plan%s.png" % suffix))
    # the face view: its own canvas in the face frame (the layers stay out of the
    # georeferenced project)
    from rockphoto_plugin.gui.face_view import FaceView
    face = FaceView(layers)
    face.resize(1000, 760)
    face.show()
    face.zoom_full()
    _wait_canvas(face.canvas)
    _save(face, os.path.join(out, "map_monitoring_face%s.png" % suffix))
    face.close()
    series = TimeSeriesDialog("T01", target_series(path, "T01"), names[0])
    series.show()
    _settle(series, 300)
    _save(series, os.path.join(out, "time_series%s.png" % suffix))
    series.close()
    frame.close()
    del bridge
    project.clear()


WINDOW_SIZE = (1366, 768)


def shoot_window(out, lang):
    """The whole QGIS main window at 1366×768 after each step of the
    workflow (tools/screenshots_window.py run by QGIS itself under its own
    Xvfb screen of that size), in ``lang`` (en or ja); returns QGIS's exit code."""
    import subprocess
    profiles = os.path.join(ROOT, "build", "qgis-profiles-" + lang)
    if os.path.isdir(profiles):
        shutil.rmtree(profiles)
    os.makedirs(os.path.join(profiles, "default", "QGIS"))
    locale = {"en": "en_US", "ja": "ja_JP"}[lang]
    with open(os.path.join(profiles, "default", "QGIS", "QGIS3.ini"), "w") as fh:
        fh.write("[locale]\noverrideFlag=true\nuserLocale=%s\nglobalLocale=%s\n\n"
                 "[qgis]\ncheckVersion=false\n" % (locale, locale))
    env = dict(os.environ, RP_ROOT=ROOT, RP_OUT=os.path.abspath(out), RP_LANG=lang,
               QT_QPA_PLATFORM="xcb")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 %dx%dx24" % WINDOW_SIZE, "qgis", "--nologo",
           "--noplugins", "--lang", locale, "--profiles-path", profiles, "--code",
           os.path.join(ROOT, "tools", "screenshots_window.py")]
    done = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True, timeout=900)
    for line in done.stdout.splitlines():
        if line.startswith("screenshots:") or "Error" in line or "Traceback" in line:
            print(line)
    return done.returncode


def shoot_report(out, suffix="", lang="en"):
    """The report dialog, and every page of the client report (A4) as a PNG
    (``pdftoppm -r 60``), on the simulated two-epoch slope with a sliding block."""
    import subprocess

    from rockphoto_plugin.core.deformation import simulate
    from rockphoto_plugin.gui.report_dialog import ReportDialog
    from rockphoto_plugin.report.job import ReportRequest, write_report

    folder = os.path.join(out, "report")
    sc = simulate.site_scenario(os.path.join(folder, "monitoring%s" % suffix))
    dlg = ReportDialog(os.path.join(folder, "north_slope.gpkg"),
                       [("2024-04", "2024-04   2024-04-01"), ("2024-05", "2024-05   2024-05-01")])
    dlg.language.setCurrentIndex(dlg.language.findData(lang))
    dlg.show()
    _settle(dlg, 300)
    _save(dlg, os.path.join(out, "report_dialog%s.png" % suffix))
    dlg.close()
    pdf = os.path.join(folder, "report%s.pdf" % suffix)
    write_report(ReportRequest(pdf, epochs=sc["epochs"], compare=sc["compare"],
                               georef=sc["ts_georef"], ts=sc["ts_check"], crs=sc["crs"],
                               lang=lang))
    if shutil.which("pdftoppm"):
        subprocess.run(["pdftoppm", "-png", "-r", "60", pdf,
                        os.path.join(out, "report_page%s" % suffix)], check=True)
        print("screenshots: %s" % os.path.relpath(os.path.join(
            out, "report_page%s-*.png" % suffix), ROOT))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "screenshots"))
    ap.add_argument("--no-render", action="store_true",
                    help="skip the rendered photos (no photo view screenshot)")
    ap.add_argument("--window", choices=("en", "ja"),
                    help="only the whole-window shots of the workflow, in this language "
                         "(runs QGIS itself under Xvfb)")
    args = ap.parse_args(argv)
    if args.window:
        os.makedirs(args.out, exist_ok=True)
        return shoot_window(args.out, args.window)
    from qgis.core import QgsApplication
    app = QgsApplication([], True)
    app.initQgis()
    out = os.path.abspath(args.out)
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    path, run_id = example_site(out)
    shoot_results(path, run_id, out)
    layers = shoot_map(path, run_id, out)
    tr = japanese()
    if tr is not None:
        shoot_results(path, run_id, out, "_ja", ("residuals", "photos", "camera", "warnings"))
        app.removeTranslator(tr)
    shoot_monitoring(out)
    tr = japanese()
    if tr is not None:
        shoot_monitoring(out, "_ja")
        app.removeTranslator(tr)
    shoot_report(out)
    tr = japanese()
    if tr is not None:
        shoot_report(out, "_ja", "ja")
        app.removeTranslator(tr)
    if not args.no_render:
        rpath, rrun, repoch = rendered_site(out)
        shoot_photo(rpath, repoch, rrun, out)
        shoot_dock(rpath, out)
        tr = japanese()
        if tr is not None:
            shoot_dock(rpath, out, "_ja")
            app.removeTranslator(tr)
    del layers
    app.exitQgis()
    return 0


if __name__ == "__main__":
    sys.exit(main())
