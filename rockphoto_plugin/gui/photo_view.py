"""The photo view (issue 9): one photo of a site epoch shown like QGIS's
Georeferencer shows an image — a map canvas in pixel space — with the
photo's targets, the residuals of the latest run, and map tools to add,
move, delete and rename targets and to define scale bars.  Every edit goes
through an undo stack; the edits themselves are
:mod:`rockphoto_plugin.app.photo_edits` (no logic here).

Public API (for the dock)::

    view = PhotoView(store_path, epoch, parent=None)
    view.show_photo(name)
    view.photoChanged(str), view.observationsEdited()
    open_photo_view(iface, store_path, epoch, photo)   # docked in QGIS
"""
import math
import os
import sqlite3
import time

from qgis.core import (QgsCoordinateReferenceSystem, QgsGeometry, QgsPointXY, QgsRasterLayer,
                       QgsRectangle, QgsWkbTypes)
from qgis.gui import (QgsDockWidget, QgsMapCanvas, QgsMapTool, QgsMapToolPan, QgsRubberBand,
                      QgsVertexMarker)
from qgis.PyQt.QtCore import QEvent, Qt, pyqtSignal
from qgis.PyQt.QtGui import QColor, QKeySequence
from qgis.PyQt.QtWidgets import (QAction, QActionGroup, QCheckBox, QComboBox, QDialog,
                                 QDialogButtonBox, QDoubleSpinBox, QFormLayout, QHBoxLayout,
                                 QLabel, QLineEdit, QSpinBox, QToolBar, QUndoCommand,
                                 QUndoStack, QVBoxLayout, QWidget)

from rockphoto_plugin.app import photo_edits as E
from rockphoto_plugin.app.jobs import refine_click
from rockphoto_plugin.app.site_store import Bar, SiteError, open_site
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.photos import read_photo

from .engine_messages import localize
from .photo_layers import STATUS_COLOURS, fill_marks, fill_residuals, marks_layer, \
    residuals_layer
from .photo_raster import LARGE_PHOTO_PIXELS, OverviewRequest, cached_source, overview_job
from .tasks import run_job

PICK_SCREEN_PX = 12          # how near (screen pixels) a click must be to pick a target
SNAP_SEARCH_PX = 6.0         # a dragged target snaps to a target centre this near (pixels)


def _theme_icon(name):
    from qgis.core import QgsApplication
    return QgsApplication.getThemeIcon(name)


class _PointTool(QgsMapTool):
    """Reports presses, moves and releases in pixel coordinates."""
    pressed = pyqtSignal(float, float)
    moved = pyqtSignal(float, float)
    released = pyqtSignal(float, float)

    def __init__(self, canvas):
        super().__init__(canvas)
        self.setCursor(Qt.CrossCursor)

    @staticmethod
    def _px(event):
        p = event.mapPoint()
        return E.map_to_pixel(p.x(), p.y())

    def canvasPressEvent(self, event):
        if event.button() == Qt.LeftButton:
            self.pressed.emit(*self._px(event))

    def canvasMoveEvent(self, event):
        self.moved.emit(*self._px(event))

    def canvasReleaseEvent(self, event):
        if event.button() == Qt.LeftButton:
            self.released.emit(*self._px(event))


class _EditCommand(QUndoCommand):
    """An edit of the site on the undo stack (done already when pushed)."""

    def __init__(self, view, edit, text, photo):
        super().__init__(text)
        self.view, self.edit, self.photo = view, edit, photo
        self._pushed = True

    def redo(self):
        if self._pushed:
            self._pushed = False
            return
        self.view._replay(self.edit.redo, self.photo)

    def undo(self):
        self.view._replay(self.edit.undo, self.photo)


class RenameDialog(QDialog):
    """Asks a new id for a target."""

    def __init__(self, target, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Rename target"))
        self.edit = QLineEdit(target)
        self.edit.selectAll()
        form = QFormLayout(self)
        form.addRow(self.tr("Target id of {}:").format(target), self.edit)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def value(self):
        return self.edit.text().strip()


class ScaleBarDialog(QDialog):
    """Asks the length and sigma of a scale bar between two targets."""

    def __init__(self, start, end, parent=None):
        super().__init__(parent)
        self.start, self.end = start, end
        self.setWindowTitle(self.tr("New scale bar"))
        self.length = QDoubleSpinBox()
        self.length.setDecimals(5)
        self.length.setRange(0.00001, 10000.0)
        self.length.setValue(1.0)
        self.length.setSuffix(" m")
        self.sigma = QDoubleSpinBox()
        self.sigma.setDecimals(3)
        self.sigma.setRange(0.001, 1000.0)
        self.sigma.setValue(0.1)
        self.sigma.setSuffix(" mm")
        form = QFormLayout(self)
        form.addRow(QLabel(self.tr("Scale bar from {} to {}").format(start, end)))
        form.addRow(self.tr("Length:"), self.length)
        form.addRow(self.tr("Sigma of the length:"), self.sigma)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def bar(self):
        return Bar(self.start, self.end, self.length.value(), self.sigma.value() / 1000.0)


class PhotoView(QWidget):
    """One photo of a site epoch with its targets, residuals and edit tools."""
    photoChanged = pyqtSignal(str)
    observationsEdited = pyqtSignal()
    overviewsSwapped = pyqtSignal(str)     # a large photo now shows through its overviews

    MODES = ("pan", "add", "move", "delete", "rename", "scalebar")

    def __init__(self, store_path, epoch, parent=None, cache_dir=None):
        super().__init__(parent)
        self.store = open_site(store_path)
        self.epoch = epoch
        self.cache_dir = cache_dir
        self.photo = None
        self.marks = []
        self.selected = None                 # target id of the highlighted mark
        self.mode = "pan"
        self.dialog = None                   # the rename / scale bar dialog while open
        self.raster = None
        self.path = ""
        self.photo_extent = QgsRectangle()
        self.open_seconds = None             # time to open the last photo's raster
        self._overview_tasks = {}            # photo path -> its overview task while it runs
        self.overview_min_pixels = LARGE_PHOTO_PIXELS   # photos this large get overviews
        self._gray, self._gray_error = None, None
        self._drag = None
        self._bar_start = None
        self.undo_stack = QUndoStack(self)
        self.undo_stack.indexChanged.connect(self._undo_changed)
        self._build()
        self.setFocusProxy(self.canvas)
        names = self.photo_names()
        if names:
            self.show_photo(names[0])
        else:
            self._banner(self.tr("Epoch {} has no photo.").format(epoch))

    # --- construction -------------------------------------------------------------------
    def _build(self):
        self.canvas = QgsMapCanvas(self)
        self.canvas.setDestinationCrs(QgsCoordinateReferenceSystem())
        self.canvas.setCanvasColor(QColor(48, 48, 48))
        self.canvas.setFocusPolicy(Qt.StrongFocus)
        self.canvas.setPreviewJobsEnabled(True)
        self.canvas.setParallelRenderingEnabled(True)
        self.canvas.installEventFilter(self)
        self.installEventFilter(self)
        self.canvas.xyCoordinates.connect(self._show_coords)

        self.targets_layer = marks_layer(self.tr("Targets"))
        self.residuals_layer = residuals_layer(self.tr("Residuals"))

        self.pan_tool = QgsMapToolPan(self.canvas)
        self.point_tool = _PointTool(self.canvas)
        self.point_tool.pressed.connect(self._pressed)
        self.point_tool.moved.connect(self._moved)
        self.point_tool.released.connect(self._released)

        self.highlight = self._marker(QgsVertexMarker.ICON_BOX, QColor(255, 255, 0), 44, 2)
        self.bar_marker = self._marker(QgsVertexMarker.ICON_CIRCLE, QColor(255, 0, 255), 30)
        self.drag_marker = self._marker(QgsVertexMarker.ICON_CROSS, QColor(255, 150, 0), 30)
        self.frame = QgsRubberBand(self.canvas, QgsWkbTypes.PolygonGeometry)
        self.frame.setStrokeColor(QColor(200, 200, 200))
        self.frame.setFillColor(QColor(0, 0, 0, 0))
        self.frame.setLineStyle(Qt.DashLine)
        self.frame.setWidth(1)

        bar = QToolBar(self)
        bar.setIconSize(bar.iconSize() * 0.8)
        group = QActionGroup(self)
        self.tool_actions = {}
        specs = [("pan", "/mActionPan.svg", self.tr("Pan and zoom"),
                  self.tr("Pan with the mouse, zoom with the wheel or +/-")),
                 ("add", "/mActionCapturePoint.svg", self.tr("Add target"),
                  self.tr("Click near a target: its sub-pixel centre is measured")),
                 ("move", "/mActionVertexTool.svg", self.tr("Move target"),
                  self.tr("Drag a target to where it belongs")),
                 ("delete", "/mActionDeleteSelected.svg", self.tr("Delete target"),
                  self.tr("Click a target to delete its observation (or select it and press "
                          "Delete)")),
                 ("rename", "/mActionLabel.svg", self.tr("Rename target"),
                  self.tr("Click a target to give it another id")),
                 ("scalebar", "/mActionMeasure.svg", self.tr("Scale bar"),
                  self.tr("Click the two end targets of a scale bar"))]
        for mode, icon, text, tip in specs:
            a = QAction(_theme_icon(icon), text, self)
            a.setToolTip("%s — %s" % (text, tip))
            a.setCheckable(True)
            a.triggered.connect(lambda _=False, m=mode: self.set_tool(m))
            group.addAction(a)
            bar.addAction(a)
            self.tool_actions[mode] = a
        bar.addSeparator()
        self.undo_action = self.undo_stack.createUndoAction(self, self.tr("Undo"))
        self.undo_action.setIcon(_theme_icon("/mActionUndo.svg"))
        self.undo_action.setToolTip(self.tr("Undo (Ctrl+Z)"))
        self.redo_action = self.undo_stack.createRedoAction(self, self.tr("Redo"))
        self.redo_action.setIcon(_theme_icon("/mActionRedo.svg"))
        self.redo_action.setToolTip(self.tr("Redo (Ctrl+Shift+Z)"))
        bar.addAction(self.undo_action)
        bar.addAction(self.redo_action)
        bar.addSeparator()
        for icon, text, slot in (("/mActionZoomIn.svg", self.tr("Zoom in (+)"), self.zoom_in),
                                 ("/mActionZoomOut.svg", self.tr("Zoom out (-)"),
                                  self.zoom_out),
                                 ("/mActionZoomFullExtent.svg", self.tr("Whole photo"),
                                  self.zoom_full),
                                 ("/mActionZoomActual.svg", self.tr("One photo pixel per "
                                                                    "screen pixel"),
                                  self.zoom_native)):
            a = QAction(_theme_icon(icon), text, self)
            a.triggered.connect(slot)
            bar.addAction(a)
        self.toolbar = bar

        self.photo_combo = QComboBox()
        self.photo_combo.setToolTip(self.tr("Photo of the epoch (PageUp / PageDown)"))
        self.photo_combo.activated.connect(
            lambda i: self.show_photo(self.photo_combo.itemText(i)))
        self.exaggeration = QSpinBox()
        self.exaggeration.setRange(1, 100000)
        self.exaggeration.setSingleStep(100)
        self.exaggeration.setValue(500)
        self.exaggeration.setSuffix(" ×")
        self.exaggeration.setToolTip(self.tr("Residual vectors are drawn this many times "
                                             "longer"))
        self.exaggeration.valueChanged.connect(self._draw_residuals)
        self.snap = QCheckBox(self.tr("Snap"))
        self.snap.setChecked(True)
        self.snap.setToolTip(self.tr("A dragged target snaps to the centre of the target "
                                     "under it"))
        row = QHBoxLayout()
        row.addWidget(QLabel(self.tr("Photo:")))
        row.addWidget(self.photo_combo, 1)
        row.addWidget(QLabel(self.tr("Residuals:")))
        row.addWidget(self.exaggeration)
        row.addWidget(self.snap)

        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setStyleSheet("QLabel { background: #fde3e1; color: #6b0010; "
                                   "border: 1px solid #c33; padding: 6px; }")
        self.message.hide()

        self.legend = QLabel(self._legend_html())
        self.summary = QLabel()
        self.status = QLabel()
        self.status.setWordWrap(True)
        self.coords = QLabel()
        self.coords.setMinimumWidth(170)
        self.coords.setAlignment(Qt.AlignRight | Qt.AlignVCenter)
        bottom = QHBoxLayout()
        bottom.addWidget(self.legend)
        bottom.addStretch(1)
        bottom.addWidget(self.coords)
        last = QHBoxLayout()
        last.addWidget(self.status, 1)
        last.addWidget(self.summary)

        lay = QVBoxLayout(self)
        lay.setContentsMargins(2, 2, 2, 2)
        lay.addWidget(bar)
        lay.addLayout(row)
        lay.addWidget(self.message)
        lay.addWidget(self.canvas, 1)
        lay.addLayout(bottom)
        lay.addLayout(last)
        self.set_tool("pan")

    def _marker(self, icon, colour, size, pen=3):
        m = QgsVertexMarker(self.canvas)
        m.setIconType(icon)
        m.setColor(colour)
        m.setIconSize(size)
        m.setPenWidth(pen)
        m.hide()
        return m

    def _legend_html(self):
        names = {"coded": self.tr("coded"), "uncoded": self.tr("uncoded"),
                 "manual": self.tr("clicked/edited"), "rejected": self.tr("rejected")}
        parts = ['<span style="color:%s; font-size:large">%s</span>&nbsp;%s'
                 % (c.name(), "✕" if s == "rejected" else "○", names[s])
                 for s, c in STATUS_COLOURS.items()]
        return "&nbsp;&nbsp;".join(parts)

    # --- photos -------------------------------------------------------------------------
    def photo_names(self):
        return [p.name for p in self.store.photos(self.epoch)]

    def show_photo(self, name):
        """Show one photo of the epoch; False (and a message) when it is not there."""
        photos = {p.name: p for p in self.store.photos(self.epoch)}
        if name not in photos:
            self._say(self.tr("No photo {} in epoch {}.").format(name, self.epoch))
            return False
        p = photos[name]
        self.photo, self.selected, self._bar_start, self._drag = name, None, None, None
        self._gray, self._gray_error = None, None
        self.highlight.hide()
        self.bar_marker.hide()
        self.drag_marker.hide()
        self.path = self.store.photo_path(p)
        self._drop_raster()
        self.raster, problem = self._open_raster(self.path)
        if problem:
            self._gray_error = problem
            self._banner(problem)
        else:
            self.message.hide()
        self._reload_marks()
        layers = [self.residuals_layer, self.targets_layer]
        if self.raster is not None:
            layers.append(self.raster)
        self.canvas.setLayers(layers)
        cam = {c.name: c for c in self.store.cameras()}.get(p.camera)
        if self.raster is not None:
            self.photo_extent = self.raster.extent()
        elif cam is not None:
            self.photo_extent = QgsRectangle(*E.photo_map_extent(cam.width_px, cam.height_px))
        else:
            self.photo_extent = self.targets_layer.extent()
        # without the photo, its frame shows where the targets sit in it
        self.frame.setToGeometry(QgsGeometry.fromRect(self.photo_extent), None)
        self.frame.setVisible(self.raster is None)
        self.zoom_full()
        self.photo_combo.blockSignals(True)
        self.photo_combo.clear()
        self.photo_combo.addItems(sorted(photos))
        self.photo_combo.setCurrentText(name)
        self.photo_combo.blockSignals(False)
        self.setWindowTitle(self.tr("Photo {} — epoch {}").format(name, self.epoch))
        self.photoChanged.emit(name)
        return True

    def _open_raster(self, path):
        """(layer, None) or (None, a message for the surveyor)."""
        if not path:
            return None, self.tr("This photo has no file in the site.")
        if not os.path.isfile(path):
            return None, self.tr("Photo file not found: {}").format(path)
        t0 = time.perf_counter()
        source = cached_source(path, self.cache_dir, self.overview_min_pixels)
        if source is None:
            # first look at a large photo: shown as it is now, its overviews are
            # built in the background and swapped in when ready
            source = path
            self._start_overviews(path)
        layer = QgsRasterLayer(source, self.photo, "gdal")
        self.open_seconds = time.perf_counter() - t0
        if not layer.isValid() or layer.width() <= 0:
            return None, self.tr("Cannot read the photo (not a JPEG/TIFF/PNG image, or "
                                 "corrupt): {}").format(path)
        # nearest neighbour both ways: zoomed in a surveyor sees the true pixels, zoomed
        # out the overviews are averaged already (bilinear here doubled the redraw time)
        return layer, None

    def _start_overviews(self, path):
        if path in self._overview_tasks:
            return
        task = run_job(overview_job, OverviewRequest(path, self.cache_dir,
                                                     self.overview_min_pixels),
                       on_done=self._overviews_ready,
                       on_error=lambda message: self._overview_tasks.pop(path, None),
                       on_cancelled=lambda: self._overview_tasks.pop(path, None),
                       description=self.tr("Overviews of {}").format(os.path.basename(path)))
        self._overview_tasks[path] = task

    def _overviews_ready(self, result):
        """The background overviews of ``path`` are built: show the photo
        through them if it is still the one on screen (same extent)."""
        path, source = result
        self._overview_tasks.pop(path, None)
        if self.store is None or path != self.path or self.raster is None \
                or source == path:
            return
        layer = QgsRasterLayer(source, self.photo, "gdal")
        if not layer.isValid():
            return
        extent = self.canvas.extent()
        old = self.raster
        self.canvas.stopRendering()
        self.raster = layer
        self.canvas.setLayers([lay if lay is not old else layer
                               for lay in self.canvas.layers()])
        self.canvas.setExtent(extent)
        self.canvas.refresh()
        self.overviewsSwapped.emit(path)

    def next_photo(self, step=1):
        names = self.photo_names()
        if self.photo not in names:
            return False
        k = names.index(self.photo) + step
        if not 0 <= k < len(names):
            self._say(self.tr("This is the last photo of the epoch.") if step > 0 else
                      self.tr("This is the first photo of the epoch."))
            return False
        return self.show_photo(names[k])

    def previous_photo(self):
        return self.next_photo(-1)

    # --- marks --------------------------------------------------------------------------
    def refresh(self):
        """Read the photo's observations and residuals from the site again."""
        self._reload_marks()

    def _reload_marks(self):
        self.marks = E.photo_marks(self.store, self.epoch, self.photo) if self.photo else []
        fill_marks(self.targets_layer, self.marks)
        self._draw_residuals()
        run = E.latest_run(self.store, self.epoch)
        n_rej = sum(m.rejected for m in self.marks)
        text = self.tr("{} targets").format(len(self.marks))
        if run is None:
            text += " · " + self.tr("no adjustment run")
        else:
            text += " · " + self.tr("run {}: {} rejected").format(run, n_rej)
        self.summary.setText(text)
        self.exaggeration.setEnabled(run is not None)
        if self.selected and self.mark(self.selected) is None:
            self.selected = None
            self.highlight.hide()

    def _draw_residuals(self, *_):
        fill_residuals(self.residuals_layer, self.marks, self.exaggeration.value())

    def mark(self, target):
        return next((m for m in self.marks if m.target == target), None)

    def select_target(self, target, centre=False):
        m = self.mark(target)
        if m is None:
            return False
        self.selected = target
        self.highlight.setCenter(QgsPointXY(*E.pixel_to_map(m.col, m.row)))
        self.highlight.show()
        if centre:
            self.canvas.setCenter(QgsPointXY(*E.pixel_to_map(m.col, m.row)))
            self.canvas.refresh()
        return True

    def next_rejected(self):
        """Centre and highlight the next rejected observation of the latest run
        (going on to the next photo that has one)."""
        nxt = E.next_rejected(self.store, self.epoch, self.photo, self.selected)
        if nxt is None:
            self._say(self.tr("No rejected observation in this epoch's latest run."))
            return False
        if nxt[0] != self.photo:
            self.show_photo(nxt[0])
        self.select_target(nxt[1], centre=True)
        m = self.mark(nxt[1])
        v = math.hypot(m.v_col or 0, m.v_row or 0)
        self._say(self.tr("Rejected: {} in photo {} (residual {:.2f} px)").format(
            m.target, self.photo, v))
        return True

    # --- tools --------------------------------------------------------------------------
    def set_tool(self, mode):
        if mode not in self.MODES:
            raise ValueError(mode)
        self.mode = mode
        self._bar_start = None
        self._drag = None
        self.bar_marker.hide()
        self.drag_marker.hide()
        self.tool_actions[mode].setChecked(True)
        self.canvas.setMapTool(self.pan_tool if mode == "pan" else self.point_tool)
        hints = {"pan": self.tr("Pan and zoom."),
                 "add": self.tr("Click near a target to measure it."),
                 "move": self.tr("Drag a target to move it."),
                 "delete": self.tr("Click a target to delete it."),
                 "rename": self.tr("Click a target to rename it."),
                 "scalebar": self.tr("Click the first target of the scale bar.")}
        self._say(hints[mode])

    def cancel_tool(self):
        """Esc: drop what the tool was doing and go back to panning."""
        self.set_tool("pan")

    def _pick(self, col, row):
        tol = max(1.5, PICK_SCREEN_PX * self.canvas.mapUnitsPerPixel())
        return E.nearest_mark(self.marks, col, row, tol)

    def _pressed(self, col, row):
        if self.mode == "add":
            self.add_target_at(col, row)
            return
        m = self._pick(col, row)
        if m is None:
            self._say(self.tr("No target here."))
            return
        self.select_target(m.target)
        if self.mode == "move":
            self._drag = m
            self.drag_marker.setCenter(QgsPointXY(*E.pixel_to_map(col, row)))
            self.drag_marker.show()
        elif self.mode == "delete":
            self.delete_target(m.target)
        elif self.mode == "rename":
            self._ask_rename(m.target)
        elif self.mode == "scalebar":
            if self._bar_start is None:
                self._bar_start = m.target
                self.bar_marker.setCenter(QgsPointXY(*E.pixel_to_map(m.col, m.row)))
                self.bar_marker.show()
                self._say(self.tr("Scale bar from {}: click its other end.").format(m.target))
            elif m.target == self._bar_start:
                self._say(self.tr("Click another target for the other end."))
            else:
                self._ask_scalebar(self._bar_start, m.target)

    def _moved(self, col, row):
        if self._drag is not None:
            self.drag_marker.setCenter(QgsPointXY(*E.pixel_to_map(col, row)))

    def _released(self, col, row):
        if self._drag is None:
            return
        m, self._drag = self._drag, None
        self.drag_marker.hide()
        if math.hypot(col - m.col, row - m.row) < 1e-3:
            return
        self.move_target(m.target, col, row, snap=self.snap.isChecked())

    # --- edits --------------------------------------------------------------------------
    def _photo_gray(self):
        if self._gray is None and self._gray_error is None:
            try:
                self._gray = read_photo(self.path).gray
            except InputError as exc:
                self._gray_error = localize(exc)
        return self._gray

    def add_target_at(self, col, row):
        """Measure the target nearest a click and add it (source ``clicked``)."""
        gray = self._photo_gray()
        if gray is None:
            self._say(self.tr("Cannot measure in this photo: {}").format(self._gray_error))
            return False
        search = min(100.0, max(8.0, PICK_SCREEN_PX * self.canvas.mapUnitsPerPixel()))
        found = refine_click(gray, col, row, search_px=search)
        if found is None:
            self._say(self.tr("No target found near column {:.1f}, row {:.1f}: nothing "
                              "added.").format(col, row))
            return False
        # a click on an existing target's image re-measures that target (issue 17.7): the
        # same target is any mark within the found image's radius of its centre
        twin = E.nearest_mark(self.marks, found.col_px, found.row_px,
                              max(1.0, 0.5 * found.diameter_px))
        if twin is not None:
            return self.remeasure_target(twin, found)
        # a target of the epoch not measured in this photo yet keeps its name: the one
        # the latest run puts within the found image's size of the click
        known = E.predicted_targets(self.store, self.epoch, self.photo)
        near = min(known.items(), key=lambda kv: math.hypot(kv[1][0] - found.col_px,
                                                            kv[1][1] - found.row_px),
                   default=None)
        if near is not None and math.hypot(near[1][0] - found.col_px, near[1][1] - found.row_px
                                           ) <= max(3.0, found.diameter_px):
            target = near[0]
        else:
            target = E.next_free_id(self.store, self.epoch)
        obs = E.clicked_observation(self.epoch, self.photo, target, found)
        if self._apply(E.AddObservation(obs), self.tr("Add target {}").format(target)):
            self.select_target(target)
            self._say(self.tr("Added {} at column {:.2f}, row {:.2f} (σ {:.3f} px).").format(
                target, found.col_px, found.row_px, found.sigma_px))
            return True
        return False

    def remeasure_target(self, mark, found):
        """Put target ``mark`` at the sub-pixel centre ``found`` (a
        :class:`ClickedTarget`) measured again; its name stays."""
        self.select_target(mark.target)
        if math.hypot(found.col_px - mark.col, found.row_px - mark.row) < 0.01:
            self._say(self.tr("{} is measured already here (column {:.2f}, row {:.2f}).")
                      .format(mark.target, mark.col, mark.row))
            return False
        edit = E.MoveObservation(self.store, self.epoch, self.photo, mark.target,
                                 found.col_px, found.row_px, found.sigma_px)
        if self._apply(edit, self.tr("Re-measure {}").format(mark.target)):
            self.select_target(mark.target)
            self._say(self.tr("{} measured again at column {:.2f}, row {:.2f} (σ {:.3f} px)."
                              ).format(mark.target, found.col_px, found.row_px,
                                       found.sigma_px))
            return True
        return False

    def move_target(self, target, col, row, snap=False):
        sigma = None
        if snap and self._photo_gray() is not None:
            found = refine_click(self._gray, col, row, search_px=SNAP_SEARCH_PX)
            if found is not None:
                col, row, sigma = found.col_px, found.row_px, found.sigma_px
        try:
            edit = E.MoveObservation(self.store, self.epoch, self.photo, target, col, row,
                                     sigma if sigma and sigma > 0 else None)
        except SiteError as exc:
            return self._refused(exc)
        if self._apply(edit, self.tr("Move target {}").format(target)):
            self.select_target(target)
            self._say(self.tr("Moved {} to column {:.2f}, row {:.2f}.").format(target, col, row))
            return True
        return False

    def delete_target(self, target=None):
        target = target or self.selected
        if target is None:
            self._say(self.tr("Select a target first."))
            return False
        try:
            edit = E.DeleteObservation(self.store, self.epoch, self.photo, target)
        except SiteError as exc:
            return self._refused(exc)
        ok = self._apply(edit, self.tr("Delete target {}").format(target))
        if ok:
            self._say(self.tr("Deleted {}.").format(target))
        return ok

    def rename_target(self, target, new_target):
        try:
            edit = E.RenameObservation(self.store, self.epoch, self.photo, target, new_target)
        except SiteError as exc:
            return self._refused(exc)
        if self._apply(edit, self.tr("Rename {} to {}").format(target, new_target.strip())):
            self.select_target(new_target.strip())
            return True
        return False

    def add_scalebar(self, bar):
        try:
            edit = E.AddScaleBar(bar)
        except SiteError as exc:
            return self._refused(exc)
        ok = self._apply(edit, self.tr("Scale bar {}–{}").format(bar.start, bar.end))
        if ok:
            self._say(self.tr("Scale bar {}–{}: {:.5f} m ± {:.3f} mm.").format(
                bar.start, bar.end, bar.length_m, bar.sigma_m * 1000))
        return ok

    def _ask_rename(self, target):
        self.dialog = RenameDialog(target, self)
        self.dialog.accepted.connect(lambda d=self.dialog: self.rename_target(target, d.value()))
        self.dialog.finished.connect(self._dialog_done)
        self.dialog.open()

    def _ask_scalebar(self, start, end):
        self.dialog = ScaleBarDialog(start, end, self)
        self.dialog.accepted.connect(lambda d=self.dialog: self.add_scalebar(d.bar()))
        self.dialog.finished.connect(self._dialog_done)
        self.dialog.open()

    def _dialog_done(self, *_):
        self.dialog = None
        if self.mode == "scalebar":
            self._bar_start = None
            self.bar_marker.hide()
        self.canvas.setFocus()

    def _apply(self, edit, text):
        try:
            edit.redo(self.store)
        except (SiteError, sqlite3.Error) as exc:
            return self._refused(exc)
        self.undo_stack.push(_EditCommand(self, edit, text, self.photo))
        self._edited()
        return True

    def _replay(self, fn, photo):
        if photo != self.photo:
            self.show_photo(photo)
        try:
            fn(self.store)
        except (SiteError, sqlite3.Error) as exc:
            self._refused(exc)
        self._edited()

    def _refused(self, exc):
        self._say(self.tr("Not done: {}").format(localize(getattr(exc, "problem", None) or exc)))
        return False

    def _edited(self):
        self._reload_marks()
        self.observationsEdited.emit()

    def _undo_changed(self, *_):
        cmd = self.undo_stack.command(self.undo_stack.index() - 1)
        if cmd is not None:
            self.summary.setToolTip(self.tr("Last edit: {}").format(cmd.text()))

    def undo(self):
        self.undo_stack.undo()

    def redo(self):
        self.undo_stack.redo()

    # --- view ---------------------------------------------------------------------------
    def zoom_in(self):
        self.canvas.zoomByFactor(0.5)

    def zoom_out(self):
        self.canvas.zoomByFactor(2.0)

    def zoom_full(self):
        r = QgsRectangle(self.photo_extent) if not self.photo_extent.isEmpty() else \
            QgsRectangle(0, -1, 1, 0)
        r.scale(1.02)
        self.canvas.setExtent(r)
        self.canvas.refresh()

    def zoom_native(self):
        self.canvas.zoomByFactor(1.0 / self.canvas.mapUnitsPerPixel())

    def _show_coords(self, p):
        col, row = E.map_to_pixel(p.x(), p.y())
        self.coords.setText(self.tr("col {:.1f}  row {:.1f}").format(col, row))

    def _say(self, text):
        self.status.setText(text)

    def _banner(self, text):
        self.message.setText(text)
        self.message.show()
        self._say(text)

    # --- keys ---------------------------------------------------------------------------
    def _key_action(self, event):
        key, mods = event.key(), event.modifiers() & ~Qt.KeypadModifier
        ctrl_shift = Qt.ControlModifier | Qt.ShiftModifier
        if event.matches(QKeySequence.Redo) or (key == Qt.Key_Z and mods == ctrl_shift):
            return self.redo
        if event.matches(QKeySequence.Undo):
            return self.undo
        if mods not in (Qt.NoModifier, Qt.ShiftModifier):
            return None
        return {Qt.Key_PageDown: self.next_photo, Qt.Key_PageUp: self.previous_photo,
                Qt.Key_N: self.next_rejected, Qt.Key_Plus: self.zoom_in,
                Qt.Key_Equal: self.zoom_in, Qt.Key_Minus: self.zoom_out,
                Qt.Key_Escape: self.cancel_tool, Qt.Key_Delete: self.delete_target,
                Qt.Key_Backspace: self.delete_target}.get(key)

    def eventFilter(self, obj, event):
        if event.type() in (QEvent.ShortcutOverride, QEvent.KeyPress):
            action = self._key_action(event)
            if action is not None:
                if event.type() == QEvent.KeyPress:
                    action()
                event.accept()
                return True
        return super().eventFilter(obj, event)

    # --- end ----------------------------------------------------------------------------
    def _drop_raster(self):
        """Let go of the photo's layer once the canvas no longer draws it."""
        self.canvas.stopRendering()
        self.canvas.setLayers([lay for lay in self.canvas.layers() if lay is not self.raster])
        self.raster = None

    def close_store(self):
        """Release the site and the photo (the view shows nothing afterwards)."""
        if self.store is not None:
            self._drop_raster()
            self.canvas.setLayers([])
            self.store.close()
            self.store = None

    def closeEvent(self, event):
        self.close_store()
        super().closeEvent(event)


#: where the photo view was last (QgsSettings keys)
GEOMETRY_KEY = "rockphoto/photo_view/geometry"
FLOATING_KEY = "rockphoto/photo_view/floating"
#: the smallest size a photo view opens at, and its share of the main window
MIN_OPEN_SIZE = (800, 560)
OPEN_SHARE = 0.8


def open_photo_view(iface, store_path, epoch, photo=None):
    """Open the photo view in a window of its own over QGIS's main window
    (large enough to work in: 80 % of the main window, at least 800×560), or
    where the user last put it (floating or docked, remembered in the
    settings); returns the view (its dock is ``view.parent()``).  Closing the
    dock closes the view."""
    from qgis.core import QgsSettings

    view = PhotoView(store_path, epoch)
    if photo is not None:
        view.show_photo(photo)
    main = iface.mainWindow()
    dock = QgsDockWidget(view.windowTitle(), main)
    dock.setObjectName("RockPhotoPhotoView")
    dock.setWidget(view)
    view.windowTitleChanged.connect(dock.setWindowTitle)
    settings = QgsSettings()

    def remember():
        settings.setValue(FLOATING_KEY, bool(dock.isFloating()))
        settings.setValue(GEOMETRY_KEY, dock.saveGeometry())

    def closed():
        remember()
        view.close_store()
        iface.removeDockWidget(dock)
        dock.deleteLater()

    dock.closed.connect(closed)
    iface.addDockWidget(Qt.RightDockWidgetArea, dock)
    floating = str(settings.value(FLOATING_KEY, True)).lower() not in ("false", "0")
    geometry = settings.value(GEOMETRY_KEY)
    dock.setFloating(floating)
    if not (geometry and dock.restoreGeometry(geometry)) and floating:
        frame = main.geometry() if main is not None else None
        w = max(MIN_OPEN_SIZE[0], int(OPEN_SHARE * frame.width())) if frame else 1000
        h = max(MIN_OPEN_SIZE[1], int(OPEN_SHARE * frame.height())) if frame else 700
        dock.resize(w, h)
        if frame is not None:
            dock.move(frame.center().x() - w // 2, frame.center().y() - h // 2)
    dock.topLevelChanged.connect(lambda *_: remember())
    dock.show()
    dock.raise_()
    view.canvas.setFocus()
    return view
