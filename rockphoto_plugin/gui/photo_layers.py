"""The photo view's layers in pixel space: the targets of a photo (memory
points, labelled with their ids, coloured by status) and the residual
vectors of the latest run (memory lines, exaggerated).  Styling only; what
goes into them comes from :mod:`rockphoto_plugin.app.photo_edits`."""
from qgis.core import (QgsCategorizedSymbolRenderer, QgsFeature,
                       QgsGeometry, QgsLineSymbol, QgsMarkerSymbol, QgsPalLayerSettings,
                       QgsPointXY, QgsProperty, QgsRendererCategory, QgsSimpleMarkerSymbolLayer,
                       QgsSimpleMarkerSymbolLayerBase, QgsSimpleLineSymbolLayer,
                       QgsTextBufferSettings, QgsTextFormat, QgsUnitTypes, QgsVectorLayer,
                       QgsVectorLayerSimpleLabeling)
from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtGui import QColor, QFont

from rockphoto_plugin.app.photo_edits import pixel_to_map, residual_segment

# status -> colour: bright, well apart, readable on grey rock and on white targets
STATUS_COLOURS = {
    "coded": QColor(0, 200, 255),        # cyan
    "uncoded": QColor(80, 255, 80),      # green
    "manual": QColor(255, 150, 0),       # orange: clicked or edited by hand
    "rejected": QColor(255, 40, 40),     # red, drawn as a cross
}
RESIDUAL_COLOUR = QColor(255, 230, 0)


def marks_layer(name):
    layer = QgsVectorLayer("Point?field=target:string&field=status:string&field=source:string"
                           "&field=kind:string", name, "memory")
    _style_marks(layer)
    return layer


def residuals_layer(name):
    layer = QgsVectorLayer("LineString?field=target:string&field=rejected:integer", name,
                           "memory")
    _style_residuals(layer)
    return layer


def fill_marks(layer, marks):
    pr = layer.dataProvider()
    pr.truncate()
    feats = []
    for m in marks:
        f = QgsFeature(layer.fields())
        f.setAttributes([m.target, m.status, m.source, m.kind])
        f.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(*pixel_to_map(m.col, m.row))))
        feats.append(f)
    pr.addFeatures(feats)
    layer.updateExtents()
    layer.triggerRepaint()


def fill_residuals(layer, marks, factor):
    pr = layer.dataProvider()
    pr.truncate()
    feats = []
    for m in marks:
        seg = residual_segment(m, factor)
        if seg is None:
            continue
        f = QgsFeature(layer.fields())
        f.setAttributes([m.target, int(m.rejected)])
        f.setGeometry(QgsGeometry.fromPolylineXY([QgsPointXY(*pixel_to_map(*p)) for p in seg]))
        feats.append(f)
    pr.addFeatures(feats)
    layer.updateExtents()
    layer.triggerRepaint()


def _marker(colour, shapes):
    """A hollow marker, each (shape, size mm) drawn in the status colour over a
    dark halo, so it reads on bright targets and on dark rock alike."""
    sym = QgsMarkerSymbol()
    sym.deleteSymbolLayer(0)
    for stroke, width in ((QColor(0, 0, 0, 200), 0.9), (colour, 0.4)):
        for shape, size in shapes:
            sl = QgsSimpleMarkerSymbolLayer(shape, size)
            sl.setColor(QColor(0, 0, 0, 0))
            sl.setStrokeColor(stroke)
            sl.setStrokeWidth(width)
            sym.appendSymbolLayer(sl)
    return sym


def _style_marks(layer):
    circle = (QgsSimpleMarkerSymbolLayerBase.Circle, 3.5)
    cross = (QgsSimpleMarkerSymbolLayerBase.Cross2, 5.5)
    cats = [QgsRendererCategory(status, _marker(colour, [circle, cross] if
                                                status == "rejected" else [circle]), status)
            for status, colour in STATUS_COLOURS.items()]
    layer.setRenderer(QgsCategorizedSymbolRenderer("status", cats))

    fmt = QgsTextFormat()
    font = QFont()
    font.setBold(True)
    fmt.setFont(font)
    fmt.setSize(9)
    fmt.setSizeUnit(QgsUnitTypes.RenderPoints)
    fmt.setColor(QColor(255, 255, 255))
    buf = QgsTextBufferSettings()
    buf.setEnabled(True)
    buf.setSize(1.0)
    buf.setSizeUnit(QgsUnitTypes.RenderMillimeters)
    buf.setColor(QColor(0, 0, 0, 220))
    fmt.setBuffer(buf)
    pal = QgsPalLayerSettings()
    pal.fieldName = "target"
    pal.setFormat(fmt)
    pal.placement = QgsPalLayerSettings.OverPoint
    pal.quadOffset = QgsPalLayerSettings.QuadrantAboveRight
    pal.xOffset, pal.yOffset = 2.0, -2.0
    pal.offsetUnits = QgsUnitTypes.RenderMillimeters
    # crowded ids are left out rather than drawn over each other (zoom in to read
    # them); rejected and hand-measured targets keep theirs first
    pal.displayAll = False
    pal.dataDefinedProperties().setProperty(QgsPalLayerSettings.Priority,
                                            QgsProperty.fromExpression(
        "CASE WHEN status = 'rejected' THEN 10 WHEN status = 'manual' THEN 8 ELSE 5 END"))
    layer.setLabeling(QgsVectorLayerSimpleLabeling(pal))
    layer.setLabelsEnabled(True)


def _line(colour, dashed=False):
    """A residual: a plain line from the target's centre (an arrow head would be
    bigger than a short vector and point the eye the wrong way)."""
    sym = QgsLineSymbol()
    halo = QgsSimpleLineSymbolLayer(QColor(0, 0, 0, 170), 1.0)
    line = QgsSimpleLineSymbolLayer(colour, 0.5)
    if dashed:
        line.setPenStyle(Qt.DashLine)
    sym.changeSymbolLayer(0, halo)
    sym.appendSymbolLayer(line)
    return sym


def _style_residuals(layer):
    cats = [QgsRendererCategory(0, _line(RESIDUAL_COLOUR), "residual"),
            QgsRendererCategory(1, _line(STATUS_COLOURS["rejected"]), "rejected")]
    layer.setRenderer(QgsCategorizedSymbolRenderer("rejected", cats))
