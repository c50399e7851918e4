"""The monitoring map from the dock in a real, headless QGIS (issue 10): a
site with two adjusted epochs of a slope with a sliding block, compared
through the comparison dialog with a total-station file in JGD2011 / Japan
Plane Rectangular CS IX written X = north; the layers land on the map in
that CRS, grouped per site, time-enabled; clicking a target opens its time
series, clicking a triangle its strain; the map is rendered to PNG."""
import dataclasses
import os

import numpy as np
import pytest

from tests.site_fixtures import site_with_runs

from rockphoto_qgis_helpers import process_deferred_deletes


@pytest.fixture
def slope_site(tmp_path):
    from rockphoto_plugin.core.deformation import simulate

    sc = simulate.site_scenario(str(tmp_path / "sim"))
    path = str(tmp_path / "北斜面.gpkg")
    names = site_with_runs(path, sc)
    return sc, path, names


@pytest.fixture
def dock(qgis_app, qgis_iface, qtbot):
    from qgis.core import QgsProject

    from rockphoto_plugin.gui.dock import RockPhotoDock

    QgsProject.instance().clear()
    canvas = qgis_iface.mapCanvas()
    canvas.window().resize(940, 740)
    canvas.window().show()
    canvas.resize(900, 700)
    canvas.show()
    qtbot.waitUntil(lambda: canvas.mapSettings().outputSize().width() > 800, timeout=5000)
    d = RockPhotoDock(qgis_iface)
    qtbot.addWidget(d)
    d.show()
    yield d
    d.inspect_map(False)
    for w in d.plot_windows:
        w.close()
    d.close_site()
    QgsProject.instance().clear()
    process_deferred_deletes()


def _compare_with_ts(dock, monkeypatch, qtbot, ts_file, crs="EPSG:6677", check=None):
    from qgis.PyQt.QtWidgets import QDialog

    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    def exec_(d):
        d.crs.setCurrentIndex(d.crs.findData(crs))
        d.georef.setFilePath(ts_file)
        if check:
            d.check.setFilePath(check)
        d.ellipses.setChecked(True)
        d.exaggeration.setValue(200)
        assert d.buttons.button(d.buttons.Ok).isEnabled(), d.problem.text()
        d.buttons.button(d.buttons.Ok).click()
        return d.result()
    monkeypatch.setattr(CompareDialog, "exec_", exec_)
    dock.compare_button.click()
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    return QDialog.Accepted


def _screen(canvas, x, y):
    from qgis.core import QgsPointXY
    p = canvas.getCoordinateTransform().transform(QgsPointXY(x, y))
    return p.x(), p.y()


def test_monitoring_layers_on_the_map_and_time_series(dock, slope_site, monkeypatch, qtbot,
                                                      qgis_iface, repo_root):
    from qgis.core import QgsProject

    sc, path, names = slope_site
    dock.open_site(path)
    assert dock.adjusted_epochs()[0][0] == "2024-04"
    _compare_with_ts(dock, monkeypatch, qtbot, sc["ts_georef"], check=sc["ts_check"])
    text = dock.message.text()
    assert "Management level II" in text and "4 target" in text, text
    assert "Georeferenced: residual RMS" in text

    layers = dock.map_layers
    assert {"targets", "displacements", "strain", "stations", "ts_points", "ts_distances",
            "ellipses", "face_targets"} <= set(layers)
    roles = {f["role"] for f in layers["ts_points"].getFeatures()}
    assert roles == {"georef", "check"}
    project = QgsProject.instance()
    assert project.crs().authid() == "EPSG:6677"
    for name in ("targets", "displacements", "strain"):
        lay = layers[name]
        assert lay.crs().authid() == "EPSG:6677"
        assert lay.temporalProperties().isActive(), name     # steps through the epochs
    assert "×200" in layers["displacements"].name()
    root = project.layerTreeRoot()
    site_group = root.findGroup("RockPhoto — north slope")
    assert site_group.findGroup("Map").isVisible()
    # the face layers (face frame) stay out of a georeferenced project: QGIS would try to
    # transform them to EPSG:6677 (issue 17.5); the face view draws them on its own canvas
    assert site_group.findGroup("Face view") is None
    assert all(project.mapLayer(layers[n].id()) is None for n in layers if n.startswith("face"))

    # the targets where the truth says (map: x east, y north)
    truth = dict(zip(sc["targets"], sc["xyz_map"]))
    errors = []
    for f in layers["targets"].getFeatures():
        if f["epoch"] != names[0]:
            continue
        p = f.geometry().constGet()
        e, n, h = truth[f["target"]]           # xyz_map: east, north, height
        errors.append([p.x() - e, p.y() - n, p.z() - h])
    assert len(errors) == len(truth) and np.abs(errors).max() < 0.012      # m

    # click a target of the block: its time series
    canvas = qgis_iface.mapCanvas()
    canvas.setLayers([layers[n] for n in ("targets", "displacements", "strain")])
    canvas.setDestinationCrs(layers["targets"].crs())
    canvas.setExtent(layers["targets"].extent().buffered(3.0))
    canvas.refresh()
    canvas.waitWhileRendering()
    dock.inspect_button.click()
    assert canvas.mapTool() is dock.info_tool
    t01 = next(f for f in layers["targets"].getFeatures() if f["target"] == "T01")
    x, y = _screen(canvas, t01.geometry().constGet().x(), t01.geometry().constGet().y())
    assert dock.info_tool.identify_at(int(round(x)), int(round(y))) == ("target", "T01")
    win = dock.plot_windows[-1]
    assert win.target == "T01" and [r["epoch"] for r in win.rows] == [names[1]]
    row = win.rows[0]
    assert row["significant"] and row["level"] == "II"
    d_true = 1000 * np.linalg.norm(sc["disp_map"][sc["targets"].index("T01")])
    assert abs(row["d_mm"] - d_true) < 4.0
    assert abs(np.hypot(np.hypot(row["de_mm"], row["dn_mm"]), row["du_mm"]) - row["d_mm"]) < 0.01

    # with the arrows hidden, click inside a triangle: its strain
    canvas.setLayers([layers["targets"], layers["strain"]])
    canvas.refresh()
    canvas.waitWhileRendering()
    tri = next(layers["strain"].getFeatures())
    c = tri.geometry().centroid().asPoint()
    x, y = _screen(canvas, c.x(), c.y())
    kind, name = dock.info_tool.identify_at(int(round(x)), int(round(y)))
    assert kind == "triangle" and name == tri["triangle"]
    assert "strain" in dock.plot_windows[-1].windowTitle()
    # a click on empty map says what to click
    assert dock.info_tool.identify_at(2, 2) is None
    assert "Click a target" in dock.message.text()
    dock.inspect_button.click()
    assert canvas.mapTool() is not dock.info_tool

    # render the map and the series as a surveyor sees them
    shots = os.path.join(repo_root, "build", "screenshots")
    os.makedirs(shots, exist_ok=True)
    canvas.setLayers([layers[n] for n in ("ts_points", "targets", "displacements", "strain",
                                          "stations")])
    canvas.setExtent(layers["targets"].extent().buffered(4.0))
    canvas.refresh()
    canvas.waitWhileRendering()
    assert canvas.grab().save(os.path.join(shots, "map_monitoring.png"))
    series = dock.show_target_series(path, "T01")
    assert series.grab().save(os.path.join(shots, "time_series.png"))

    # a second comparison replaces the site's layers instead of piling them up
    n_before = len(project.mapLayers())
    _compare_with_ts(dock, monkeypatch, qtbot, sc["ts_georef"])
    assert len(project.mapLayers()) == n_before
    # the site after the dock's monitoring passes GDAL's validator (issue 16.4)
    from tests.gpkg_validation import assert_valid_gpkg
    assert_valid_gpkg(path)


def test_bad_total_station_file_is_named_and_nothing_written(dock, slope_site, monkeypatch,
                                                              qtbot, tmp_path):
    from rockphoto_plugin.app.gpkg_layers import layer_names

    sc, path, _names = slope_site
    bad = tmp_path / "ts_two.csv"
    lines = open(sc["ts_georef"], encoding="utf-8").read().splitlines()
    bad.write_text("\n".join(lines[:3]) + "\n", encoding="utf-8")     # two targets only
    dock.open_site(path)
    before = layer_names(path)
    _compare_with_ts(dock, monkeypatch, qtbot, str(bad))
    assert "failed" in dock.message.text() and "at least 3 targets" in dock.message.text()
    assert layer_names(path) == before and not dock.map_layers


def test_legend_in_japanese(qgis_app, slope_site):
    """The default styles' legend (English in the QML) shown in the user's language."""
    from qgis.core import QgsProject
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.app.monitoring_job import MonitoringRequest, monitor_epochs
    from rockphoto_plugin.gui.monitoring_map import add_monitoring_layers
    from rockphoto_plugin.translation import translation_file

    sc, path, names = slope_site
    res = monitor_epochs(MonitoringRequest(path, names[0], names[1:], crs="EPSG:6677",
                                           georef=sc["ts_georef"], exaggeration=50))
    tr = QTranslator()
    assert tr.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(tr)
    try:
        project = QgsProject()
        layers = add_monitoring_layers(path, "北斜面", res.layers.exaggeration, project)
        labels = [r.label() for r in layers["displacements"].renderer().rootRule().children()]
        assert labels[0] == "有意でない（矢印 ×50）"
        assert "有意、管理レベル II 注意（矢印 ×50）" in labels
        cats = [c.label() for c in layers["targets"].renderer().categories()]
        assert "管理レベル I 安定" in cats
        assert layers["displacements"].name() == "変位 (×50)"
        assert project.layerTreeRoot().findGroup("RockPhoto — 北斜面").findGroup("地図")
    finally:
        QCoreApplication.removeTranslator(tr)


def test_later_epoch_adjusted_in_the_dock_carries_the_names_over(dock, qtbot, monkeypatch,
                                                                   tmp_path, request):
    """The second epoch's detection numbered the uncoded targets anew: adjusting
    it in the dock names them after the reference at once, and the comparison
    then finds exactly the moved block."""
    from rockphoto_plugin.app.site_store import open_site
    from rockphoto_plugin.gui.compare_dialog import CompareDialog
    from tests.site_fixtures import site_with_renumbered_targets

    from rockphoto_plugin.gui.settings import load_settings, save_settings
    path = str(tmp_path / "renumbered.gpkg")
    truth, moved, _gone = site_with_renumbered_targets(path)
    old = load_settings()
    save_settings(dataclasses.replace(old, calib="none", sigma_px=0.1))   # a calibrated camera
    request.addfinalizer(lambda: save_settings(old))
    dock.open_site(path)
    dock.epoch_list.setCurrentRow(0)              # both epochs adjusted the same way
    dock.adjust_button.click()
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    dock.epoch_list.setCurrentRow(1)
    assert dock.current_epoch() == "2026-10"
    dock.adjust_button.click()
    qtbot.waitUntil(lambda: dock.task is None and "named after" in dock.message.text(),
                    timeout=60000)
    assert "29 carried over, 1 new" in dock.message.text(), dock.message.text()
    with open_site(path) as site:
        names = set(site.result_points(site.runs("2026-10")[-1]["id"]))
    carried = {t for t in truth.values() if t is not None}
    assert carried <= names and len(names - carried) == 1

    def fill(d):
        d.buttons.button(d.buttons.Ok).click()
        return d.result()
    monkeypatch.setattr(CompareDialog, "exec_", fill)
    dock.compare_button.click()
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    text = dock.message.text()
    assert "4 target(s) moved significantly" in text and all(t in text for t in moved), text
