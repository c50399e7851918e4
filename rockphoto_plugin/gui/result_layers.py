"""Map layers of a run (issue 9): the adjusted targets as a memory point
layer in the site's frame (face view: X right, Y up; metres), with their
sigmas in millimetres, labelled by target id; scale bars as lines."""
import math

from qgis.core import (QgsFeature, QgsField, QgsGeometry, QgsPalLayerSettings, QgsPointXY,
                       QgsTextFormat, QgsVectorLayer, QgsVectorLayerSimpleLabeling)
from qgis.PyQt.QtCore import QCoreApplication, QVariant
from qgis.PyQt.QtGui import QColor, QFont


def _sigma_mm(cov, i):
    v = cov[i, i]
    return None if v is None or not math.isfinite(v) or v < 0 else 1000.0 * math.sqrt(v)


def result_points_layer(store, run_id, name=None, crs="", datum_targets=()):
    """The run's targets: fields target, x, y, z (m), sx, sy, sz (mm), datum
    (1 for the targets in ``datum_targets``: the run summary's
    ``datum_points``)."""
    uri = "PointZ?crs=%s" % crs if crs else "PointZ"
    layer = QgsVectorLayer(uri, name or QCoreApplication.translate(
        "ResultLayers", "Targets of run {}").format(run_id), "memory")
    pr = layer.dataProvider()
    pr.addAttributes([QgsField("target", QVariant.String), QgsField("x", QVariant.Double),
                      QgsField("y", QVariant.Double), QgsField("z", QVariant.Double),
                      QgsField("sx_mm", QVariant.Double), QgsField("sy_mm", QVariant.Double),
                      QgsField("sz_mm", QVariant.Double), QgsField("datum", QVariant.Int)])
    layer.updateFields()
    datum = set(datum_targets or ())
    feats = []
    for target, (xyz, cov) in sorted(store.result_points(run_id).items()):
        f = QgsFeature(layer.fields())
        f.setGeometry(QgsGeometry.fromWkt("PointZ (%r %r %r)" % tuple(map(float, xyz))))
        f.setAttributes([target, float(xyz[0]), float(xyz[1]), float(xyz[2]),
                         _sigma_mm(cov, 0), _sigma_mm(cov, 1), _sigma_mm(cov, 2),
                         int(target in datum)])
        feats.append(f)
    pr.addFeatures(feats)
    layer.updateExtents()
    label_by(layer, "target")
    return layer


def scalebars_layer(store, run_id, name=None, crs=""):
    """The site's scale bars between the run's adjusted targets, as lines."""
    uri = "LineString?crs=%s" % crs if crs else "LineString"
    layer = QgsVectorLayer(uri, name or QCoreApplication.translate("ResultLayers",
                                                                   "Scale bars"), "memory")
    pr = layer.dataProvider()
    pr.addAttributes([QgsField("from", QVariant.String), QgsField("to", QVariant.String),
                      QgsField("length_m", QVariant.Double)])
    layer.updateFields()
    pts = store.result_points(run_id)
    feats = []
    for b in store.scalebars():
        if b.start in pts and b.end in pts:
            f = QgsFeature(layer.fields())
            a, c = pts[b.start][0], pts[b.end][0]
            f.setGeometry(QgsGeometry.fromPolylineXY([QgsPointXY(a[0], a[1]),
                                                      QgsPointXY(c[0], c[1])]))
            f.setAttributes([b.start, b.end, float(b.length_m)])
            feats.append(f)
    pr.addFeatures(feats)
    layer.updateExtents()
    return layer


def label_by(layer, field, size=8):
    s = QgsPalLayerSettings()
    s.fieldName = field
    s.placement = QgsPalLayerSettings.AroundPoint
    s.dist = 0.8
    fmt = QgsTextFormat()
    fmt.setFont(QFont("Sans", size))
    fmt.setSize(size)
    fmt.setColor(QColor(30, 30, 30))
    buf = fmt.buffer()
    buf.setEnabled(True)
    buf.setSize(0.8)
    buf.setColor(QColor(255, 255, 255))
    fmt.setBuffer(buf)
    s.setFormat(fmt)
    layer.setLabeling(QgsVectorLayerSimpleLabeling(s))
    layer.setLabelsEnabled(True)
