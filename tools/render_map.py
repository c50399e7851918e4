"""Render the exported layers of a GeoPackage to PNG: the plan view (map CRS)
and the face view, each with its legend, through QgsMapRendererParallelJob.

    QT_QPA_PLATFORM=offscreen .venv/bin/python tools/render_map.py [site.gpkg] [out_dir]

Without arguments it simulates the two-epoch slope of the tests
(``simulate.site_scenario``: a sliding block, total-station points in
JGD2011 / Japan Plane Rectangular CS IX written X = north), exports it and
renders ``build/map_plan.png`` and ``build/map_face.png``.
"""
import os
import sys
import tempfile

from qgis.core import (
    QgsApplication,
    QgsLayerTree,
    QgsLayerTreeModel,
    QgsLegendRenderer,
    QgsLegendSettings,
    QgsMapRendererParallelJob,
    QgsMapSettings,
    QgsRectangle,
    QgsRenderContext,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QRectF, QSize, Qt
from qgis.PyQt.QtGui import QColor, QFont, QImage, QPainter

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLAN = ["strain", "displacements", "ts_points", "targets", "stations"]
FACE = ["face_strain", "face_displacements", "face_targets"]


def load(gpkg, name):
    layer = QgsVectorLayer("%s|layername=%s" % (gpkg, name), name, "ogr")
    if not layer.isValid():
        return None
    layer.loadDefaultStyle()
    return layer


def legend_image(layers, width_px, dpi):
    root = QgsLayerTree()
    for layer in layers:
        root.addLayer(layer)
    model = QgsLayerTreeModel(root)
    settings = QgsLegendSettings()
    settings.setTitle("")
    for style in (settings.style(s) for s in (3, 4)):    # Group/Subgroup unused
        style.setFont(QFont("Noto Sans", 9))
    renderer = QgsLegendRenderer(model, settings)
    size = renderer.minimumSize()
    dpmm = dpi / 25.4
    img = QImage(max(width_px, int(size.width() * dpmm) + 10), int(size.height() * dpmm) + 10,
                 QImage.Format_ARGB32)
    img.fill(QColor("white"))
    img.setDotsPerMeterX(int(dpi / 0.0254))
    img.setDotsPerMeterY(int(dpi / 0.0254))
    painter = QPainter(img)
    painter.setRenderHint(QPainter.Antialiasing)
    ctx = QgsRenderContext.fromQPainter(painter)
    painter.scale(ctx.scaleFactor(), ctx.scaleFactor())     # draw in mm
    ctx.setScaleFactor(1.0)
    ctx.setRendererScale(1000)
    renderer.drawLegend(ctx)
    painter.end()
    return img


def render(layers, path, title, note, size=(1100, 850), dpi=110, north=False):
    layers = [lyr for lyr in layers if lyr is not None]
    ms = QgsMapSettings()
    ms.setLayers(layers)
    ms.setDestinationCrs(layers[0].crs())
    ext = QgsRectangle()
    ext.setMinimal()
    for lyr in layers:
        ext.combineExtentWith(lyr.extent())
    ext.scale(1.12)
    ms.setExtent(ext)
    ms.setOutputSize(QSize(*size))
    ms.setOutputDpi(dpi)
    ms.setBackgroundColor(QColor("white"))
    ms.setFlag(QgsMapSettings.Antialiasing, True)
    job = QgsMapRendererParallelJob(ms)
    job.start()
    job.waitForFinished()
    mapimg = job.renderedImage()
    leg = legend_image(layers, 430, dpi)
    out = QImage(size[0] + leg.width(), max(size[1], leg.height()) + 40, QImage.Format_ARGB32)
    out.fill(QColor("white"))
    p = QPainter(out)
    p.setRenderHint(QPainter.Antialiasing)
    p.setFont(QFont("Noto Sans", 12, QFont.Bold))
    p.drawText(QRectF(10, 5, size[0], 30), Qt.AlignLeft | Qt.AlignVCenter, title)
    p.setFont(QFont("Noto Sans", 9))
    p.drawText(QRectF(10, 5, size[0] + leg.width() - 20, 30), Qt.AlignRight | Qt.AlignVCenter,
               note)
    p.drawImage(0, 40, mapimg)
    p.drawImage(size[0], 40, leg)
    # scale bar: a round length about 1/5 of the width
    mupp = ms.mapUnitsPerPixel()
    import math
    raw = size[0] / 5 * mupp
    k = 10 ** math.floor(math.log10(raw))
    length = max(m * k for m in (1, 2, 5) if m * k <= raw)
    px = length / mupp
    y = 40 + size[1] - 25
    p.setPen(QColor("black"))
    p.fillRect(QRectF(20, y, px, 5), QColor("black"))
    p.drawText(QRectF(20, y - 20, px + 60, 18), Qt.AlignLeft, "%g m" % length)
    if north:
        p.setFont(QFont("Noto Sans", 11, QFont.Bold))
        p.drawText(QRectF(size[0] - 60, 50, 40, 20), Qt.AlignCenter, "N")
        p.drawLine(size[0] - 40, 72, size[0] - 40, 110)
        p.drawLine(size[0] - 40, 72, size[0] - 46, 84)
        p.drawLine(size[0] - 40, 72, size[0] - 34, 84)
    p.end()
    out.save(path)
    print("wrote", path)


def main(argv):
    app = QgsApplication([], False)
    app.initQgis()
    if REPO not in sys.path:
        sys.path.insert(0, REPO)
    out_dir = argv[2] if len(argv) > 2 else os.path.join(REPO, "build")
    os.makedirs(out_dir, exist_ok=True)
    if len(argv) > 1:
        gpkg = argv[1]
    else:
        from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
        from rockphoto_plugin.core.deformation import simulate
        work = tempfile.mkdtemp(prefix="rockphoto_map_")
        sc = simulate.site_scenario(work)
        gpkg = os.path.join(work, "site.gpkg")
        res = export_layers(ExportLayersRequest(sc["epochs"], gpkg, sc["crs"], sc["compare"],
                                                sc["ts_georef"], sc["ts_check"]))
        print("\n".join(res.messages))
    _render_all(gpkg, out_dir)
    import gc
    gc.collect()                  # every layer gone before QGIS exits (else it crashes)
    app.exitQgis()


def _render_all(gpkg, out_dir):
    from rockphoto_plugin.app.gpkg_layers import layer_names
    names = set(layer_names(gpkg))
    exag = None
    d = load(gpkg, "displacements") if "displacements" in names else None
    if d is not None:
        exag = next(d.getFeatures())["exaggeration"]
    note = "arrows ×%g" % exag if exag else ""
    if "targets" in names:
        crs = load(gpkg, "targets").crs()
        render([load(gpkg, n) for n in PLAN if n in names],
               os.path.join(out_dir, "map_plan.png"),
               "Plan view — %s" % crs.description(), note, north=True)
    render([load(gpkg, n) for n in FACE if n in names], os.path.join(out_dir, "map_face.png"),
           "Face view — X along the face, Y up the dip (m)", note)


if __name__ == "__main__":
    main(sys.argv)
