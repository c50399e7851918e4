"""The face view in a map window of its own (issue 17.5).

The face layers are in the face frame, a local engineering CRS that no map
CRS can be transformed to: drawn on QGIS's map beside georeferenced layers
they give "No transform available" errors and show nothing.  This window
draws them on a canvas of their own whose CRS is the face frame (X along the
face, Y up the dip), so the map keeps its projected CRS; a click on a target
or a triangle opens its time series, as on the map.
"""
from qgis.core import QgsRectangle, QgsSettings
from qgis.gui import QgsDockWidget, QgsMapCanvas, QgsMapToolPan
from qgis.PyQt.QtCore import Qt, pyqtSignal
from qgis.PyQt.QtGui import QColor
from qgis.PyQt.QtWidgets import QAction, QLabel, QToolBar, QVBoxLayout, QWidget

from .monitoring_map import FACE_LAYERS

GEOMETRY_KEY = "rockphoto/face_view/geometry"


def face_frame_name():
    """The face frame's name in the user's language."""
    return FaceView.tr_static("Face frame (local: X along the face, Y up the dip, m)")


class FaceView(QWidget):
    """The face layers of a site on their own canvas, in the face frame."""
    targetClicked = pyqtSignal(str, str, bool)
    triangleClicked = pyqtSignal(str, str, bool)

    def __init__(self, layers, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("RockPhoto face view"))
        self.layers = [layers[n] for n in FACE_LAYERS if n in layers]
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
        self.canvas = QgsMapCanvas(self)
        self.canvas.setCanvasColor(QColor(255, 255, 255))
        # the face layers' own CRS: nothing is transformed, nothing can fail
        crs = self.layers[-1].crs() if self.layers else None
        if crs is not None:
            self.canvas.setDestinationCrs(crs)
        # draw order: targets and arrows over the triangles (FACE_LAYERS lists the
        # arrows first; QGIS draws the first layer on top)
        order = {n: k for k, n in enumerate(("face_displacements", "face_targets",
                                             "face_ellipses", "face_strain"))}
        self.canvas.setLayers(sorted(self.layers, key=lambda layer: order.get(
            layer.customProperty("rockphoto/layer"), 9)))
        lay.addWidget(self.canvas, 1)
        self.frame_label = QLabel(self.tr("CRS: {}").format(face_frame_name()))
        self.frame_label.setContentsMargins(6, 2, 6, 2)
        lay.addWidget(self.frame_label)
        self.pan = QgsMapToolPan(self.canvas)
        self.canvas.setMapTool(self.pan)
        self.info_tool = None
        self.zoom_full()

    @staticmethod
    def tr_static(text):
        from qgis.PyQt.QtCore import QCoreApplication
        return QCoreApplication.translate("FaceView", text)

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
    title = view.tr("Face view — {}").format(site_name) if site_name else view.windowTitle()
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
