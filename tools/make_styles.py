"""Write the default layer styles ``resources/styles/*.qml`` with PyQGIS.

Run once after a change (``QT_QPA_PLATFORM=offscreen .venv/bin/python
tools/make_styles.py``); the QML files are committed and written into each
exported GeoPackage's ``layer_styles`` table by ``app.map_layers``, which
replaces ``@EXAGGERATION@`` with the factor of the export.  Temporal
properties (epoch_date, instant from field) are part of the QML in QGIS 3.22.
"""
import os
import sys

from qgis.core import (
    QgsApplication,
    QgsArrowSymbolLayer,
    QgsCategorizedSymbolRenderer,
    QgsExpressionContextUtils,
    QgsFillSymbol,
    QgsGraduatedSymbolRenderer,
    QgsLineSymbol,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsProperty,
    QgsRendererCategory,
    QgsRendererRange,
    QgsRuleBasedRenderer,
    QgsSymbolLayer,
    QgsTextFormat,
    QgsTextBufferSettings,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
    QgsVectorLayerTemporalProperties,
)
from qgis.PyQt.QtGui import QColor, QFont

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                   "resources", "styles")
LEVEL_COLOURS = {"I": "#1a9641", "II": "#e6b800", "III": "#f07c00", "IV": "#d7191c"}
LEVEL_NAMES = {"I": "I stable", "II": "II caution", "III": "III abnormal", "IV": "IV limit"}


def _layer(geom, fields):
    uri = "%s?crs=EPSG:6677&%s" % (geom, "&".join("field=%s" % f for f in fields))
    return QgsVectorLayer(uri, "style", "memory")


def _temporal(layer):
    tp = layer.temporalProperties()
    tp.setIsActive(True)
    tp.setMode(QgsVectorLayerTemporalProperties.ModeFeatureDateTimeInstantFromField)
    tp.setStartField("epoch_date")


def _labels(layer, expression, size=7.0, colour="#202020", placement=None, dist=1.2):
    s = QgsPalLayerSettings()
    s.fieldName = expression
    s.isExpression = True
    fmt = QgsTextFormat()
    fmt.setFont(QFont("Noto Sans"))
    fmt.setSize(size)
    fmt.setColor(QColor(colour))
    buf = QgsTextBufferSettings()
    buf.setEnabled(True)
    buf.setSize(0.7)
    buf.setColor(QColor("white"))
    fmt.setBuffer(buf)
    s.setFormat(fmt)
    if placement is not None:
        s.placement = placement
    s.dist = dist
    layer.setLabeling(QgsVectorLayerSimpleLabeling(s))
    layer.setLabelsEnabled(True)


def _save(layer, name):
    path = os.path.join(OUT, name + ".qml")
    msg, ok = layer.saveNamedStyle(path)
    if not ok:
        sys.exit("cannot write %s: %s" % (path, msg))
    print("wrote", path)


def targets():
    lyr = _layer("PointZ", ["target:string", "epoch:string", "epoch_date:datetime",
                            "level:string", "sX:double", "reference:boolean"])
    cats = []
    for lvl, col in LEVEL_COLOURS.items():
        sym = QgsMarkerSymbol.createSimple({"name": "circle", "color": col, "size": "2.6",
                                           "outline_color": "#202020",
                                           "outline_width": "0.3"})
        cats.append(QgsRendererCategory(lvl, sym, "level " + LEVEL_NAMES[lvl]))
    sym = QgsMarkerSymbol.createSimple({"name": "circle", "color": "#ffffff", "size": "2.4",
                                       "outline_color": "#202020", "outline_width": "0.4"})
    cats.append(QgsRendererCategory("", sym, "reference epoch / no level"))
    lyr.setRenderer(QgsCategorizedSymbolRenderer("level", cats))
    _labels(lyr, 'if("reference", "target", \'\')', 7.0, dist=1.0)
    _temporal(lyr)
    _save(lyr, "targets")


def stations():
    lyr = _layer("PointZ", ["image:string", "epoch:string", "epoch_date:datetime"])
    sym = QgsMarkerSymbol.createSimple({"name": "triangle", "color": "#2f5597", "size": "3.0",
                                       "outline_color": "#ffffff", "outline_width": "0.3"})
    from qgis.core import QgsSingleSymbolRenderer
    lyr.setRenderer(QgsSingleSymbolRenderer(sym))
    lyr.renderer().symbol().setColor(QColor("#2f5597"))
    _temporal(lyr)
    _save(lyr, "stations")


def _arrow(colour, width, head):
    sym = QgsLineSymbol()
    arrow = QgsArrowSymbolLayer()
    arrow.setIsCurved(False)
    arrow.setIsRepeated(False)
    arrow.setArrowWidth(width)
    arrow.setArrowStartWidth(width)
    arrow.setHeadLength(head)
    arrow.setHeadThickness(head * 0.55)
    fill = QgsFillSymbol.createSimple({"color": colour, "outline_color": "#303030",
                                       "outline_width": "0.1"})
    arrow.setSubSymbol(fill)
    sym.changeSymbolLayer(0, arrow)
    return sym


def displacements():
    lyr = _layer("LineStringZ", ["target:string", "epoch_from:string", "epoch_to:string",
                                 "epoch_date:datetime", "d_mm:double", "significant:boolean",
                                 "level:string"])
    root = QgsRuleBasedRenderer.Rule(None)
    rule = QgsRuleBasedRenderer.Rule(_arrow("#a0a0a0", 0.25, 1.4), 0, 0,
                                     'NOT "significant"',
                                     "not significant (arrows ×@EXAGGERATION@)")
    root.appendChild(rule)
    for lvl, col in LEVEL_COLOURS.items():
        rule = QgsRuleBasedRenderer.Rule(
            _arrow(col, 0.9, 2.6), 0, 0,
            "\"significant\" AND coalesce(\"level\", 'I') = '%s'" % lvl,
            "significant, level %s (arrows ×@EXAGGERATION@)" % LEVEL_NAMES[lvl])
        root.appendChild(rule)
    lyr.setRenderer(QgsRuleBasedRenderer(root))
    _labels(lyr, "if(\"significant\", format_number(\"d_mm\", 1) || ' mm', '')", 7.5,
            "#101010", QgsPalLayerSettings.Horizontal if hasattr(QgsPalLayerSettings,
                                                                   "Horizontal") else None)
    QgsExpressionContextUtils.setLayerVariable(lyr, "rockphoto_exaggeration",
                                               "@EXAGGERATION@")
    _temporal(lyr)
    _save(lyr, "displacements")


STRAIN_BREAKS = [-1e9, -1000, -300, -100, 100, 300, 1000, 1e9]      # microstrain
STRAIN_COLOURS = ["#2166ac", "#67a9cf", "#d1e5f0", "#f7f7f7", "#fddbc7", "#ef8a62", "#b2182b"]


def strain():
    lyr = _layer("PolygonZ", ["area_strain:double", "significant:boolean",
                              "epoch_date:datetime"])
    ranges = []
    for k, col in enumerate(STRAIN_COLOURS):
        lo, hi = STRAIN_BREAKS[k], STRAIN_BREAKS[k + 1]
        if lo < -1e8:
            label = "area strain < −%d µε (shortening)" % abs(hi)
        elif hi > 1e8:
            label = "area strain > +%d µε (extension)" % lo
        elif lo < 0 < hi:
            label = "−%d … +%d µε" % (abs(lo), hi)
        else:
            label = "%+d … %+d µε" % (lo, hi)
        sym = QgsFillSymbol.createSimple({"color": col, "outline_color": "#606060",
                                          "outline_width": "0.2"})
        sym.symbolLayer(0).setDataDefinedProperty(
            QgsSymbolLayer.PropertyFillColor,
            QgsProperty.fromExpression(
                "if(\"significant\", @symbol_color, set_color_part(@symbol_color, "
                "'alpha', 25))"))
        ranges.append(QgsRendererRange(lo * 1e-6, hi * 1e-6, sym, label))
    r = QgsGraduatedSymbolRenderer("area_strain", ranges)
    lyr.setRenderer(r)
    _temporal(lyr)
    _save(lyr, "strain")


def ts_points():
    lyr = _layer("PointZ", ["target:string", "role:string", "used:boolean", "r_mm:double",
                            "d_mm:double"])
    root = QgsRuleBasedRenderer.Rule(None)
    spec = [("\"role\" = 'georef' AND \"used\"", "#c00000", "cross2",
             "total station: georeferencing target"),
            ("\"role\" = 'georef' AND NOT \"used\"", "#c00000", "circle",
             "total station: target left out (does not fit)"),
            ("\"role\" = 'check'", "#0060c0", "cross2", "total station: check point")]
    for expr, col, shape, label in spec:
        sym = QgsMarkerSymbol.createSimple({"name": shape, "color": col, "size": "3.2",
                                           "outline_color": col, "outline_width": "0.5"})
        if shape == "circle":
            sym.symbolLayer(0).setFillColor(QColor(0, 0, 0, 0))
        root.appendChild(QgsRuleBasedRenderer.Rule(sym, 0, 0, expr, label))
    lyr.setRenderer(QgsRuleBasedRenderer(root))
    _labels(lyr, "\"target\" || if(\"role\" = 'georef', ' r ' || format_number(\"r_mm\", 1), "
                 "' Δ ' || format_number(\"d_mm\", 1)) || ' mm'", 6.5, "#600000", dist=1.6)
    _save(lyr, "ts_points")


def ts_distances():
    lyr = _layer("LineStringZ", ["outlier:boolean", "diff_mm:double"])
    ok = QgsLineSymbol.createSimple({"color": "#7f7f7f", "width": "0.2",
                                     "line_style": "dash"})
    bad = QgsLineSymbol.createSimple({"color": "#d7191c", "width": "0.6"})
    cats = [QgsRendererCategory(False, ok, "photogrammetry − total station within 3σ"),
            QgsRendererCategory(True, bad, "outlier (> 3σ)")]
    lyr.setRenderer(QgsCategorizedSymbolRenderer("outlier", cats))
    _save(lyr, "ts_distances")


def ellipses():
    lyr = _layer("PolygonZ", ["target:string", "epoch_date:datetime"])
    sym = QgsFillSymbol.createSimple({"color": "0,0,0,0", "outline_color": "#2f5597",
                                      "outline_width": "0.25"})
    from qgis.core import QgsSingleSymbolRenderer
    lyr.setRenderer(QgsSingleSymbolRenderer(sym))
    _temporal(lyr)
    _save(lyr, "ellipses")


def main():
    app = QgsApplication([], False)
    app.initQgis()
    os.makedirs(OUT, exist_ok=True)
    for fn in (targets, stations, displacements, strain, ts_points, ts_distances, ellipses):
        fn()
    app.exitQgis()


if __name__ == "__main__":
    main()
