"""The face view in a map window of its own (issue 17.5).

The face layers are in the face frame, a local engineering frame that no map
CRS can be transformed to.  Any QGIS canvas whose CRS is that frame still
asks PROJ for transforms from it (to WGS 84 for the extent, from the
project's CRS for the project's annotation layer), and QGIS reports each
failure as a red "No transform available" in the message bar.  So this
window draws copies of the face layers without a CRS on a canvas without a
CRS, as QGIS's Georeferencer shows a photo: no transform is ever asked for,
the coordinates are the face frame's metres (X along the face, Y up the dip).
Beside the canvas: a legend of the face layers; on it: the targets labelled,
the displacement arrows (their exaggeration in the legend and under the
canvas) and a scale bar.  A click on a target or a triangle opens its time
series, as on the map.
"""
from qgis.core import (QgsCoordinateReferenceSystem, QgsLayerTree, QgsLayerTreeModel,
                       QgsRectangle, QgsSettings)
from qgis.gui import QgsDockWidget, QgsLayerTreeView, QgsMapCanvas, QgsMapToolPan
from qgis.PyQt.QtCore import QCoreApplication, QPointF, Qt, pyqtSignal
from qgis.PyQt.QtGui import QColor, QFont, QPen
from qgis.PyQt.QtWidgets import (QAction, QLabel, QSplitter, QToolBar, QVBoxLayout,
                                 QWidget)

from .monitoring_map import FACE_LAYERS

GEOMETRY_KEY = "rockphoto/face_view/geometry"
#: the face view's draw order, top first: targets and arrows over the triangles
DRAW_ORDER = ("face_targets", "face_displacements", "face_ellipses", "face_strain")


def face_frame_name():
    """The face frame's name in the user's language."""
    return QCoreApplication.translate("FaceView",
                                      "Face frame (local: X along the face, Y up the dip, m)")


def nice_length(metres):
    """The largest 1, 2 or 5 × 10^k not above ``metres`` (> 0): a scale bar's length."""
    import math
    k = math.floor(math.log10(metres))
    for m in (5, 2, 1):
        if m * 10 ** k <= metres:
            return m * 10 ** k
    return 10 ** k


def length_text(metres):
    """A scale bar's length as text: mm, cm or m."""
    if metres < 0.01:
        return "%g mm" % round(metres * 1000, 6)
    if metres < 1:
        return "%g cm" % round(metres * 100, 6)
    return "%g m" % round(metres, 6)


class FaceScaleBar:
    """A scale bar drawn on the face view's map image after each render (the
    canvas's metres: the face frame is in metres); ``last`` is the length
    drawn (m) and its width (px)."""

    def __init__(self, canvas):
        self.canvas = canvas
        self.last = None
        canvas.renderComplete.connect(self.draw)

    def draw(self, painter):
        mupp = self.canvas.mapUnitsPerPixel()
        if not mupp or mupp <= 0:
            return
        width = painter.device().width() / max(painter.device().devicePixelRatioF(), 1.0)
        height = painter.device().height() / max(painter.device().devicePixelRatioF(), 1.0)
        length = nice_length(mupp * max(width / 5.0, 20.0))
        px = length / mupp
        x0, y0 = 16.0, height - 16.0
        painter.save()
        painter.setRenderHint(painter.Antialiasing, True)
        pen = QPen(QColor(30, 30, 30))
        pen.setWidthF(2.0)
        painter.setPen(pen)
        painter.drawLine(QPointF(x0, y0), QPointF(x0 + px, y0))
        for x in (x0, x0 + px / 2.0, x0 + px):
            painter.drawLine(QPointF(x, y0), QPointF(x, y0 - (6 if x != x0 + px / 2.0 else 4)))
        font = QFont(painter.font())
        font.setPointSizeF(8.5)
        painter.setFont(font)
        painter.drawText(QPointF(x0 + px + 6, y0 + 1), length_text(length))
        painter.restore()
        self.last = (length, px)


class FaceView(QWidget):
    """The face layers of a site on their own canvas, in the face frame."""
    targetClicked = pyqtSignal(str, str, bool)
    triangleClicked = pyqtSignal(str, str, bool)

    def __init__(self, layers, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("RockPhoto face view"))
        #: the site's face layers (maybe in the project) and the view's copies without CRS
        self.sources = [layers[n] for n in DRAW_ORDER if n in layers]
        self.layers = []
        for src in self.sources:
            self.layers.append(_copy_without_crs(src))
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        bar = QToolBar()
        self.full_action = QAction(self.tr("Zoom to the face"), self)
        self.full_action.triggered.connect(self.zoom_full)
        self.series_action = QAction(self.tr("Time series"), self)
        self.series_action.setCheckable(True)
        self.series_action.setToolTip(self.tr("Click a target or a strain triangle to see it "
                                              "over the epochs"))
        self.series_action.toggled.connect(self._series_tool)
        bar.addAction(self.full_action)
        bar.addAction(self.series_action)
        lay.addWidget(bar)
        split = QSplitter(Qt.Horizontal)
        # the legend: a layer tree of the view's own (not the project's)
        self.legend_root = QgsLayerTree()
        for layer in self.layers:
            self.legend_root.addLayer(layer)
        self.legend_model = QgsLayerTreeModel(self.legend_root, self)
        self.legend = QgsLayerTreeView()
        self.legend.setModel(self.legend_model)
        self.legend.expandAll()
        self.legend.setHeaderHidden(True)
        split.addWidget(self.legend)
        self.canvas = QgsMapCanvas()
        self.canvas.setCanvasColor(QColor(255, 255, 255))
        # no CRS on either side: nothing is transformed, nothing can fail
        self.canvas.setDestinationCrs(QgsCoordinateReferenceSystem())
        self.canvas.setLayers(self.layers)
        split.addWidget(self.canvas)
        split.setStretchFactor(0, 0)
        split.setStretchFactor(1, 1)
        self.legend.resizeColumnToContents(0)
        split.setSizes([min(self.legend.sizeHintForColumn(0) + 24, 360), 700])
        lay.addWidget(split, 1)
        self.scale_bar = FaceScaleBar(self.canvas)
        self.frame_label = QLabel(self.caption())
        self.frame_label.setWordWrap(True)
        self.frame_label.setContentsMargins(6, 2, 6, 2)
        lay.addWidget(self.frame_label)
        self.pan = QgsMapToolPan(self.canvas)
        self.canvas.setMapTool(self.pan)
        self.info_tool = None
        self.zoom_full()

    def exaggeration(self):
        """The arrows' exaggeration (arrow length / displacement), None without arrows."""
        for layer in self.layers:
            if layer.customProperty("rockphoto/layer") == "face_displacements" and \
                    "exaggeration" in layer.fields().names():
                for f in layer.getFeatures():
                    if f["exaggeration"]:
                        return float(f["exaggeration"])
        return None

    def caption(self):
        text = self.tr("Coordinates: {}").format(face_frame_name())
        exag = self.exaggeration()
        if exag:
            text += "  ·  " + self.tr("displacement arrows exaggerated ×{}").format(
                "%g" % exag)
        return text

    def extent(self):
        ext = QgsRectangle()
        for layer in self.layers:
            if layer.featureCount():
                ext.combineExtentWith(layer.extent())
        return ext

    def zoom_full(self):
        ext = self.extent()
        if not ext.isEmpty():
            ext.scale(1.15)
            self.canvas.setExtent(ext)
        self.canvas.refresh()

    def _series_tool_left(self):
        if _alive(self) and _alive(self.series_action):
            self.series_action.setChecked(False)

    def _series_tool(self, on):
        if not on:
            self.canvas.setMapTool(self.pan)
            return
        from .monitoring_map import MonitoringInfoTool
        if self.info_tool is None:
            self.info_tool = MonitoringInfoTool(self.canvas)
            self.info_tool.targetClicked.connect(self.targetClicked)
            self.info_tool.triangleClicked.connect(self.triangleClicked)
            self.info_tool.deactivated.connect(self._series_tool_left)
        self.canvas.setMapTool(self.info_tool)


def _copy_without_crs(src):
    """The layer ``src`` opened again (its style, name and RockPhoto
    properties copied) with no CRS.  Not ``clone()``: a clone computes its
    WGS 84 extent, which has no transform from the face frame either."""
    from qgis.core import QgsVectorLayer
    from qgis.PyQt.QtXml import QDomDocument
    copy = QgsVectorLayer(src.source(), src.name(), src.providerType())
    doc = QDomDocument()
    src.exportNamedStyle(doc)
    copy.importNamedStyle(doc)
    for key in src.customPropertyKeys():
        if key.startswith("rockphoto/"):
            copy.setCustomProperty(key, src.customProperty(key))
    copy.setCrs(QgsCoordinateReferenceSystem())
    return copy


def _alive(obj):
    from qgis.PyQt import sip
    return obj is not None and not sip.isdeleted(obj)


def open_face_view(iface, layers, site_name=""):
    """The face view of a site's monitoring layers ({name: layer}) in a
    floating window over QGIS's main window; returns the view (its dock is
    ``view.parent()``), None when there is no face layer."""
    if not any(n in layers for n in FACE_LAYERS):
        return None
    view = FaceView(layers)
    title = QCoreApplication.translate("FaceView", "Face view — {}").format(site_name) \
        if site_name else view.windowTitle()
    main = iface.mainWindow()
    dock = QgsDockWidget(title, main)
    dock.setObjectName("RockPhotoFaceView")
    dock.setWidget(view)
    settings = QgsSettings()

    def closed():
        settings.setValue(GEOMETRY_KEY, dock.saveGeometry())
        iface.removeDockWidget(dock)
        dock.deleteLater()

    dock.closed.connect(closed)
    iface.addDockWidget(Qt.RightDockWidgetArea, dock)
    dock.setFloating(True)
    geometry = settings.value(GEOMETRY_KEY)
    if not (geometry and dock.restoreGeometry(geometry)):
        frame = main.geometry()
        w, h = max(700, int(0.7 * frame.width())), max(500, int(0.7 * frame.height()))
        dock.resize(w, h)
        dock.move(frame.center().x() - w // 2, frame.center().y() - h // 2)
    dock.show()
    dock.raise_()
    view.zoom_full()
    return view
