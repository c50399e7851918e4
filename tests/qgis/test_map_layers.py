"""The exported deformation layers in a real, headless QGIS: the simulated
slope (two epochs, a sliding block, total-station points in JGD2011 / Japan
Plane Rectangular CS IX written X = north) written by the export job and by
rockphoto:export, read back through OGR with their default styles."""
import os

import numpy as np
import pytest
from rockphoto_qgis_helpers import run_algorithm


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    from tests.site_fixtures import exported_scenario

    return exported_scenario(tmp_path_factory.mktemp("maplayers"))


def _layer(path, name):
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer("%s|layername=%s" % (path, name), name, "ogr")
    assert layer.isValid(), name
    return layer


def test_layers_crs_geometry_and_styles(exported):
    from qgis.core import QgsWkbTypes

    _sc, out, _res = exported
    expect = {"targets": ("PointZ", "categorizedSymbol"),
              "displacements": ("LineStringZ", "RuleRenderer"),
              "strain": ("PolygonZ", "graduatedSymbol"),
              "ts_points": ("PointZ", "RuleRenderer"),
              "ts_distances": ("LineStringZ", "categorizedSymbol"),
              "face_targets": ("PointZ", "categorizedSymbol"),
              "face_displacements": ("LineStringZ", "RuleRenderer"),
              "face_strain": ("PolygonZ", "graduatedSymbol")}
    for name, (wkb, renderer) in expect.items():
        layer = _layer(out, name)
        assert QgsWkbTypes.displayString(layer.wkbType()) == wkb, name
        # the default style comes from the GeoPackage's layer_styles table
        assert layer.renderer().type() == renderer, name
        assert "default" in layer.styleManager().styles()
        if not name.startswith("face_"):
            assert layer.crs().authid() == "EPSG:6677", name
        else:
            assert "face frame" in layer.crs().description()


def test_temporal_and_fields(exported):
    from qgis.PyQt.QtCore import QVariant

    _sc, out, _res = exported
    for name in ("targets", "displacements", "strain", "face_targets"):
        layer = _layer(out, name)
        assert layer.fields().field("epoch_date").type() == QVariant.DateTime
        layer.loadDefaultStyle()                 # the full style, temporal part included
        tp = layer.temporalProperties()
        assert tp.isActive() and tp.startField() == "epoch_date", name
    layer = _layer(out, "displacements")
    assert layer.fields().field("significant").type() == QVariant.Bool
    f = next(layer.getFeatures())
    assert f["epoch_date"].date().toString("yyyy-MM-dd") == "2024-05-01"


def test_arrows_and_legend(exported):
    from qgis.core import QgsArrowSymbolLayer

    sc, out, res = exported
    layer = _layer(out, "displacements")
    rules = layer.renderer().rootRule().children()
    labels = [r.label() for r in rules]
    assert all("×%g" % res.exaggeration in lab for lab in labels)
    assert any(lab.startswith("not significant") for lab in labels)
    assert isinstance(rules[0].symbol().symbolLayer(0), QgsArrowSymbolLayer)
    grey = rules[0].symbol().symbolLayer(0).subSymbol().color().name()
    assert grey == "#a0a0a0"
    ex = res.exaggeration
    idx = {t: i for i, t in enumerate(sc["targets"])}
    n_sig = 0
    for f in layer.getFeatures():
        line = f.geometry().constGet()
        p0, p1 = line.pointN(0), line.pointN(1)
        d = np.array([p1.x() - p0.x(), p1.y() - p0.y(), p1.z() - p0.z()]) / ex
        assert np.allclose(d, [f["dx_m"], f["dy_m"], f["dz_m"]], atol=1e-6)
        i = idx[f["target"]]
        assert np.linalg.norm(d - sc["disp_map"][i]) < 4.5 * f["sigma_mm"] / 1e3 + 1e-3
        # the arrow starts at the target's true map position (mm)
        assert np.linalg.norm(np.array([p0.x(), p0.y(), p0.z()]) - sc["xyz_map"][i]) < 0.012
        assert f["significant"] == (f["target"] in sc["block"])
        n_sig += bool(f["significant"])
    assert n_sig == 4
    from qgis.core import QgsExpressionContextUtils
    layer.loadDefaultStyle()
    assert QgsExpressionContextUtils.layerScope(layer).variable(
        "rockphoto_exaggeration") == "%g" % ex


def test_render_map_views(exported, tmp_path):
    import importlib.util

    from qgis.PyQt.QtGui import QImage

    _sc, out, _res = exported
    spec = importlib.util.spec_from_file_location(
        "render_map", os.path.join(os.path.dirname(__file__), "..", "..", "tools",
                                   "render_map.py"))
    rm = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(rm)
    for names, png in ((rm.PLAN, "plan.png"), (rm.FACE, "face.png")):
        path = str(tmp_path / png)
        rm.render([rm.load(out, n) for n in names], path, "t", "", size=(400, 300), dpi=72)
        img = QImage(path)
        assert img.width() > 400
        colours = {img.pixel(x, y) for x in range(0, 400, 7) for y in range(40, 340, 7)}
        assert len(colours) > 10                  # drawn, not blank


def test_processing_export(rockphoto_provider, exported, tmp_path):
    from qgis.core import QgsProcessingException

    sc, _out, _res = exported
    out = str(tmp_path / "alg.gpkg")
    params = {"EPOCHS": ";".join(sc["epochs"]), "COMPARE": sc["compare"],
              "GEOREF": sc["ts_georef"], "TS": sc["ts_check"], "CRS": "EPSG:6677",
              "LOAD": False, "OUTPUT": out}
    res = run_algorithm("rockphoto:export", params)
    assert res["GEOREF_RMS_MM"] < 6
    assert "displacements" in res["LAYERS"].split(",")
    assert os.path.isfile(res["REPORT"])
    bad = tmp_path / "few.csv"
    bad.write_text("target,X,Y,H\nT01,0,0,0\nT08,1,1,1\n", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="few.csv"):
        run_algorithm("rockphoto:export", dict(params, GEOREF=str(bad)))


def test_processing_export_takes_sima_and_writes_sima(rockphoto_provider, exported, tmp_path):
    """A SIMA georeferencing file in, the last epoch's targets out as SIMA."""
    from rockphoto_plugin.core import sima
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points

    sc, _out, _res = exported
    ts = read_ts_points(sc["ts_georef"])
    georef = tmp_path / "georef.sim"
    georef.write_bytes(sima.sima_bytes(ts.targets, ts.enh, "北斜面"))
    out, sim_out = str(tmp_path / "alg.gpkg"), str(tmp_path / "targets.sim")
    res = run_algorithm("rockphoto:export", {
        "EPOCHS": ";".join(sc["epochs"]), "COMPARE": sc["compare"], "GEOREF": str(georef),
        "CRS": "EPSG:6677", "LOAD": False, "OUTPUT": out, "SIMA": sim_out})
    assert res["GEOREF_RMS_MM"] < 6 and res["SIMA"] == sim_out
    back = sima.read_sima(sim_out)
    from rockphoto_plugin.app.gpkg_layers import read_features
    rows = read_features(out, "targets")
    last = rows[-1][1]["epoch"]                                   # the last epoch given
    feats = {a["target"]: g[0] for g, a in rows if a["epoch"] == last}
    assert sorted(p.name for p in back.points) == sorted(feats)
    for p in back.points:
        assert np.allclose([p.east, p.north, p.height], feats[p.name], atol=6e-4)


def test_layers_without_scale_say_so_in_plain_qgis(tmp_path):
    """A free network's layers (issue 17.3), opened as a user opens the
    GeoPackage: the layer notes, the aliases without a unit, the
    displacement labels without "mm", the provider's description."""
    import dataclasses

    from qgis.core import QgsLayerNotesUtils

    from rockphoto_plugin.app.gpkg_layers import write_layers
    from rockphoto_plugin.app.map_layers import LayerInputs, build_layers, \
        compare_data_from_result
    from rockphoto_plugin.core.deformation import analysis, simulate

    eps, _ = simulate.scenario(seed=2, days=(0, 30), block=["T01", "T02"],
                               block_velocity=(0, -4e-4, 4e-4), frame0_random=True)
    assert not eps[0].scale_defined
    # (compare refuses such a reference; its rows as an older compare folder holds them)
    res = analysis.compare(dataclasses.replace(eps[0], scale_defined=True), eps[1:])
    build = build_layers(LayerInputs(eps, compare_data_from_result(res)), None)
    assert not build.scale_defined
    out = str(tmp_path / "free.gpkg")
    write_layers(out, build.layers)
    for name, field, alias in (("face_targets", "sX", "sX (scale arbitrary)"),
                               ("face_displacements", "d_mm", "d (scale arbitrary, ×1000)")):
        layer = _layer(out, name)
        assert "Scale arbitrary (network units)" in QgsLayerNotesUtils.layerNotes(layer)
        idx = layer.fields().indexOf(field)
        assert layer.attributeAlias(idx) == alias
        assert "mm" not in layer.attributeDisplayName(idx)
    arrows = _layer(out, "face_displacements")
    label = arrows.labeling().settings().fieldName
    assert "d_mm" in label and "mm'" not in label, label
    assert _description(out, "face_displacements").startswith("scale arbitrary (network units)")


def _description(path, name):
    import sqlite3
    db = sqlite3.connect(path)
    try:
        return db.execute("SELECT description FROM gpkg_contents WHERE table_name = ?",
                          (name,)).fetchone()[0]
    finally:
        db.close()


def test_processing_export_of_a_free_epoch_warns_scale_arbitrary(rockphoto_provider, exported,
                                                                 tmp_path):
    """rockphoto:export of an epoch without scale (issue 17.3): the log says
    its layers' lengths are not mm, and the layers say it themselves."""
    import processing
    from qgis.core import QgsLayerNotesUtils, QgsProcessingContext, QgsProcessingFeedback, \
        QgsProject

    class Recorder(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.warnings = []

        def pushWarning(self, text):
            self.warnings.append(text)
            super().pushWarning(text)

    sc, _out, _res = exported
    out = str(tmp_path / "free.gpkg")
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    feedback = Recorder()
    processing.run("rockphoto:export", {"EPOCHS": sc["epochs"][1], "LOAD": False,
                                        "OUTPUT": out}, context=context, feedback=feedback)
    assert any("has no scale" in w and "not in mm" in w for w in feedback.warnings), \
        feedback.warnings
    assert "Scale arbitrary" in QgsLayerNotesUtils.layerNotes(_layer(out, "face_targets"))
