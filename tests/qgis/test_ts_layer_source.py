"""Total-station points from a point layer of the project (issue 17), in a
real headless QGIS: the comparison dialog takes a layer (name field, the
geometry's Z or a height field, the layer's CRS) instead of a file, and the
georeferencing comes out as with the file."""
import numpy as np
import pytest

from tests.site_fixtures import site_with_runs

from rockphoto_qgis_helpers import process_deferred_deletes


@pytest.fixture
def slope_site(tmp_path):
    from rockphoto_plugin.core.deformation import simulate

    sc = simulate.site_scenario(str(tmp_path / "sim"))
    path = str(tmp_path / "slope.gpkg")
    site_with_runs(path, sc)
    return sc, path


@pytest.fixture
def dock(qgis_app, qgis_iface, qtbot):
    from qgis.core import QgsProject

    from rockphoto_plugin.gui.dock import RockPhotoDock

    QgsProject.instance().clear()
    d = RockPhotoDock(qgis_iface)
    qtbot.addWidget(d)
    d.show()
    yield d
    d.close_site()
    QgsProject.instance().clear()
    process_deferred_deletes()


def _layer(ts, crs="EPSG:6677", with_z=True, height_field=False, drop_name=None):
    """A memory point layer of the total-station points ``ts`` (TsPoints)."""
    from qgis.core import (QgsCoordinateReferenceSystem, QgsCoordinateTransform, QgsFeature,
                           QgsField, QgsGeometry, QgsPoint, QgsProject, QgsVectorLayer)
    from qgis.PyQt.QtCore import QVariant

    kind = "PointZ" if with_z else "Point"
    layer = QgsVectorLayer("%s?crs=%s" % (kind, crs), "TS 測点", "memory")
    fields = [QgsField("点名", QVariant.String), QgsField("note", QVariant.String)]
    if height_field:
        fields.append(QgsField("標高", QVariant.Double))
    layer.dataProvider().addAttributes(fields)
    layer.updateFields()
    tr = QgsCoordinateTransform(QgsCoordinateReferenceSystem("EPSG:6677"),
                                QgsCoordinateReferenceSystem(crs), QgsProject.instance())
    feats = []
    for t, (e, n, h) in zip(ts.targets, ts.enh):
        p = tr.transform(e, n)
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry(QgsPoint(p.x(), p.y(), h) if with_z else QgsPoint(p.x(),
                                                                                    p.y())))
        attrs = [None if t == drop_name else t, "TS 2024-04"]
        if height_field:
            attrs.append(float(h))
        f.setAttributes(attrs)
        feats.append(f)
    layer.dataProvider().addFeatures(feats)
    QgsProject.instance().addMapLayer(layer)
    return layer


def _compare(dock, monkeypatch, qtbot, choose):
    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    seen = {}

    def exec_(d):
        d.crs.setCurrentIndex(d.crs.findData("EPSG:6677"))
        choose(d)
        assert d.buttons.button(d.buttons.Ok).isEnabled(), d.problem.text()
        d.buttons.button(d.buttons.Ok).click()
        seen["dialog"] = d
        return d.result()
    monkeypatch.setattr(CompareDialog, "exec_", exec_)
    dock.compare_button.click()
    if dock.task is not None:
        qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    return seen["dialog"]


def _rms(text):
    import re
    return float(re.search(r"Georeferenced: residual RMS ([0-9.]+) mm", text).group(1))


def test_georeferencing_from_a_point_layer_as_from_the_file(dock, slope_site, monkeypatch,
                                                             qtbot):
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points

    sc, path = slope_site
    dock.open_site(path)
    _compare(dock, monkeypatch, qtbot, lambda d: d.georef.setFilePath(sc["ts_georef"]))
    rms_file = _rms(dock.message.text())

    ts = read_ts_points(sc["ts_georef"])
    layer = _layer(ts)

    def choose(d):
        d.georef_layer.setLayer(layer)
        assert not d.georef.isVisible() or not d.isVisible()
        assert d.georef_name.currentField() == "点名"       # the name field found by itself
        assert d.georef_height.currentField() == ""          # heights: the geometry's Z
    d = _compare(dock, monkeypatch, qtbot, choose)
    points = d.choices().georef
    assert points.targets == ts.targets and np.allclose(points.enh, ts.enh)
    assert _rms(dock.message.text()) == pytest.approx(rms_file, abs=0.05)
    roles = {f["role"] for f in dock.map_layers["ts_points"].getFeatures()}
    assert roles == {"georef"}
    assert {f["source"] for f in dock.map_layers["ts_points"].getFeatures()} == {"TS 測点"}


def test_a_layer_in_another_crs_with_a_height_field(dock, slope_site, monkeypatch, qtbot):
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points

    sc, path = slope_site
    dock.open_site(path)
    ts = read_ts_points(sc["ts_georef"])
    layer = _layer(ts, crs="EPSG:6668", with_z=False, height_field=True)   # JGD2011 lon/lat

    def choose(d):
        d.georef_layer.setLayer(layer)
        assert d.georef_height.currentField() == "標高"
    d = _compare(dock, monkeypatch, qtbot, choose)
    points = d.choices().georef
    assert np.abs(points.enh - ts.enh).max() < 1e-3          # back in EPSG:6677, metres
    assert "transformed from EPSG:6668" in points.columns
    assert _rms(dock.message.text()) < 6


def test_a_feature_without_a_name_is_named_and_the_dialog_stays(dock, slope_site, qtbot):
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points
    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    sc, path = slope_site
    dock.open_site(path)
    ts = read_ts_points(sc["ts_georef"])
    layer = _layer(ts, drop_name=ts.targets[2])
    d = CompareDialog(dock.adjusted_epochs(), crs="EPSG:6677")
    qtbot.addWidget(d)
    d.show()
    d.georef_layer.setLayer(layer)
    assert d.georef_name.isVisible() and not d.georef.isVisible()
    d.buttons.button(d.buttons.Ok).click()
    assert d.isVisible() and d.result() == 0
    assert "TS 測点" in d.problem.text() and "feature 3 has no name" in d.problem.text()
    d.georef_layer.setLayer(None)                            # back to a file
    assert d.georef.isVisible() and not d.georef_name.isVisible()
