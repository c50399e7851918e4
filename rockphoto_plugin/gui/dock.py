"""The RockPhoto dock (issue 9): a site's epochs, photos, cameras, control
points and scale bars, and the buttons that run its jobs (detect, adjust) in
QGIS tasks.

The widgets hold no logic: they collect a request for ``rockphoto_plugin.app``
and show its result.  Jobs run through :func:`run_job` in a ``QgsTask``; only
the finished callback (in the UI thread) and queued signals touch widgets.
"""
import html
import os

from qgis.core import Qgis, QgsApplication
from qgis.gui import QgsDockWidget
from qgis.PyQt import sip
from qgis.PyQt.QtCore import QDateTime, QSize, Qt, pyqtSignal
from qgis.PyQt.QtGui import QIcon, QPixmap
from qgis.PyQt.QtWidgets import (QAbstractItemView, QComboBox, QDateTimeEdit, QDialog,
                                 QDialogButtonBox, QFileDialog, QFormLayout, QHBoxLayout,
                                 QHeaderView, QInputDialog, QLabel, QLineEdit, QListWidget,
                                 QListWidgetItem, QMenu, QMessageBox,
                                 QPlainTextEdit, QProgressBar, QPushButton, QScrollArea,
                                 QSplitter, QStyledItemDelegate, QTableWidget, QTableWidgetItem,
                                 QTabWidget, QToolButton, QVBoxLayout, QWidget)

from rockphoto_plugin.app.jobs import AdjustEpochRequest, Cancelled, adjust_epoch
from rockphoto_plugin.app.site_store import (Bar, ControlPoint, Epoch, SiteError, create_site,
                                             open_site)
from rockphoto_plugin.app.site_workflow import (AddPhotosRequest, DetectEpochRequest,
                                                add_photos_job, detect_epoch,
                                                import_bar_library, import_control,
                                                import_scalebars, replace_control,
                                                replace_scalebars)
from rockphoto_plugin.core.camera_model import BASE_PARAMS, Camera
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.photos import IMAGE_EXTENSIONS

from rockphoto_plugin.app.run_report import format_model_length, format_px, run_sigmas

from rockphoto_plugin.app.site_names import is_postgres_name, site_key

from . import pg_connections, tasks
from .engine_messages import localize
from .flow_layout import FlowLayout
from .message_line import MessageLine
from .run_list import RunList
from rockphoto_plugin.paths import resource

from .settings import SettingsDialog, load_settings, save_settings
from .thumbnails import ThumbnailRequest, thumbnail_job

THUMB = QSize(56, 42)
#: columns of the photos table
COL_THUMB, COL_NAME, COL_TARGETS, COL_STATUS, COL_CAMERA, COL_SIZE, COL_FOCAL = range(7)


def _icon(name):
    path = resource(name)
    return QIcon(path) if os.path.exists(path) else QgsApplication.getThemeIcon(name)


# --- dialogs -------------------------------------------------------------------------------

class EpochDialog(QDialog):
    """Name, date, operator, weather and notes of an epoch."""

    def __init__(self, epoch=None, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("New epoch") if epoch is None else self.tr("Edit epoch"))
        self.setMinimumWidth(380)
        form = QFormLayout(self)
        self.name = QLineEdit(epoch.name if epoch else "")
        self.name.setPlaceholderText(self.tr("e.g. 2026-10 or 1st survey"))
        self.date = QDateTimeEdit()
        self.date.setCalendarPopup(True)
        self.date.setDisplayFormat("yyyy-MM-dd HH:mm")
        when = QDateTime.fromString(epoch.date, Qt.ISODate) if epoch and epoch.date else None
        self.date.setDateTime(when if when is not None and when.isValid()
                              else QDateTime.currentDateTime())
        self.operator = QLineEdit(epoch.operator if epoch else "")
        self.weather = QLineEdit(epoch.weather if epoch else "")
        self.weather.setPlaceholderText(self.tr("e.g. overcast, 12 °C"))
        self.notes = QPlainTextEdit(epoch.notes if epoch else "")
        self.notes.setMinimumHeight(60)
        form.addRow(self.tr("Name:"), self.name)
        form.addRow(self.tr("Date and time:"), self.date)
        form.addRow(self.tr("Operator:"), self.operator)
        form.addRow(self.tr("Weather:"), self.weather)
        form.addRow(self.tr("Notes:"), self.notes)
        self.buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        self.name.textChanged.connect(self._check)
        self._check()

    def _check(self):
        self.buttons.button(QDialogButtonBox.Ok).setEnabled(bool(self.name.text().strip()))

    def epoch(self):
        return Epoch(self.name.text().strip(), self.date.dateTime().toString(Qt.ISODate),
                     self.operator.text().strip(), self.weather.text().strip(),
                     self.notes.toPlainText().strip())


class CameraDialog(QDialog):
    """The site's cameras: name, size, pixel size, c and the distortion
    starting values; ``cameras()`` gives the table's cameras (InputError
    naming the row and column of a bad value)."""

    def __init__(self, cameras, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Cameras of the site"))
        self.resize(900, 300)
        layout = QVBoxLayout(self)
        self.columns = ["name", "width_px", "height_px", "pixel_size_mm"] + list(BASE_PARAMS)
        heads = [self.tr("Name"), self.tr("Width (px)"), self.tr("Height (px)"),
                 self.tr("Pixel size (mm)"), self.tr("c (mm)"), self.tr("xp (mm)"),
                 self.tr("yp (mm)")] + list(BASE_PARAMS[3:])
        self.table = QTableWidget(0, len(self.columns))
        self.table.setHorizontalHeaderLabels(heads)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        for cam in cameras:
            self._add_row(cam)
        layout.addWidget(self.table)
        row = QHBoxLayout()
        add = QPushButton(self.tr("Add camera"))
        add.clicked.connect(lambda: self._add_row(None))
        remove = QPushButton(self.tr("Remove camera"))
        remove.clicked.connect(self._remove_row)
        row.addWidget(add)
        row.addWidget(remove)
        row.addStretch(1)
        layout.addLayout(row)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout.addWidget(buttons)

    def _add_row(self, cam):
        r = self.table.rowCount()
        self.table.insertRow(r)
        values = ([cam.name, cam.width_px, cam.height_px, cam.pixel_size_mm]
                  + [float(v) for v in cam.params]) if cam else [""] * len(self.columns)
        for k, v in enumerate(values):
            self.table.setItem(r, k, QTableWidgetItem("%.10g" % v if isinstance(v, float)
                                                      else str(v)))

    def _remove_row(self):
        rows = sorted({i.row() for i in self.table.selectedItems()}, reverse=True)
        for r in rows:
            self.table.removeRow(r)

    def cameras(self):
        out = []
        for r in range(self.table.rowCount()):
            cells = [(self.table.item(r, k).text().strip() if self.table.item(r, k) else "")
                     for k in range(len(self.columns))]
            if not any(cells):
                continue
            values = {"name": cells[0]}
            for k, col in enumerate(self.columns[1:], start=1):
                try:
                    values[col] = float(cells[k] or ("0" if k > 4 else "nan"))
                except ValueError:
                    values[col] = float("nan")
            bad = [c for c in self.columns[1:5] if not values[c] > 0] + \
                [c for c in self.columns[5:] if values[c] != values[c]]
            if not cells[0] or bad:
                raise InputError(self.tr("row {}: a name and positive width, height, pixel "
                                         "size and c are needed").format(r + 1),
                                 field=(bad or ["name"])[0])
            out.append(Camera(cells[0], int(values["width_px"]), int(values["height_px"]),
                              values["pixel_size_mm"],
                              [values[p] for p in BASE_PARAMS]))
        return out


class _CameraDelegate(QStyledItemDelegate):
    """The photos table's camera column: a combo of the site's cameras."""

    def __init__(self, dock):
        super().__init__(dock)
        self.dock = dock

    def createEditor(self, parent, option, index):  # noqa: N802 - Qt API
        combo = QComboBox(parent)
        combo.addItems(self.dock.camera_names())
        return combo

    def setEditorData(self, editor, index):  # noqa: N802 - Qt API
        editor.setCurrentText(index.data() or "")

    def setModelData(self, editor, model, index):  # noqa: N802 - Qt API
        model.setData(index, editor.currentText())


class PhotoTable(QTableWidget):
    """The photos of an epoch; photo files dropped on it are offered to the
    dock (``files_dropped``)."""
    files_dropped = pyqtSignal(list)

    def __init__(self, parent=None):
        super().__init__(parent)
        self.setAcceptDrops(True)
        self.viewport().setAcceptDrops(True)
        self.setDragDropMode(QAbstractItemView.DropOnly)

    @staticmethod
    def _photo_files(event):
        md = event.mimeData()
        if not md.hasUrls():
            return []
        return [u.toLocalFile() for u in md.urls() if u.isLocalFile()
                and u.toLocalFile().lower().endswith(IMAGE_EXTENSIONS)]

    def dragEnterEvent(self, event):  # noqa: N802 - Qt API
        if self._photo_files(event):
            event.acceptProposedAction()
        else:
            event.ignore()

    def dragMoveEvent(self, event):  # noqa: N802 - Qt API
        if self._photo_files(event):
            event.acceptProposedAction()
        else:
            event.ignore()

    def dropEvent(self, event):  # noqa: N802 - Qt API
        files = self._photo_files(event)
        if files:
            event.acceptProposedAction()
            self.files_dropped.emit(files)
        else:
            event.ignore()


# --- the dock ------------------------------------------------------------------------------

class RockPhotoDock(QgsDockWidget):
    """The site dock.  ``store`` is the open site (None before one is opened)."""

    def __init__(self, iface=None, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("RockPhoto site"))
        self.setObjectName("RockPhotoSiteDock")
        self.iface = iface
        self.store = None
        self.task = None                 # the running job's task
        self._job_name = ""
        self._filling = False
        self._thumbs = {}                # photo path -> QPixmap (None: unreadable)
        self._thumb_task = None          # the background thumbnail task while it runs
        self.photo_views = []
        self.map_layers = {}                 # the monitoring layers on the map
        self.info_tool = None                # the map tool that opens time series
        self.plot_windows = []
        self.compare_dialog = None
        self.face_view = None                # the face view window of the last comparison
        self.ts_check = None                 # the last comparison's total-station check
        self.results_panel = None            # the results panel opened from here
        self._open_results_after = None      # (epoch, run) to show once a run is kept
        self._no_camera = []                 # photo files to add once a camera is chosen
        self._offer_copy = None              # the site just copied: offer to open it
        self._not_found_said = None          # (site, missing photos) said last
        self._not_found_text = ""
        self.report_dialog = None
        self.copy_task = None                # the running copy of the site
        self.site_dialog = None              # the last Open/New/Copy site dialog
        pg_connections.install()             # sites in QGIS's PostgreSQL connections
        self._build()
        self._set_site_label()
        self._update_buttons()

    # -- building -------------------------------------------------------------------------
    def _build(self):
        # the lists and tables scroll; the job buttons, the runs and the messages below
        # them keep a fixed height, so the dock fits a 1366×768 screen whatever it shows
        content = QWidget()
        outer = QVBoxLayout(content)
        outer.setContentsMargins(6, 6, 6, 0)

        top = FlowLayout()
        self.new_button = QPushButton(_icon("mActionNewGeoPackageLayer.svg"),
                                      self.tr("New site…"))
        self.new_button.clicked.connect(self.new_site)
        self.open_button = QPushButton(_icon("mActionFileOpen.svg"), self.tr("Open site…"))
        self.open_button.clicked.connect(self.open_site_dialog)
        self.settings_button = QToolButton()
        self.settings_button.setIcon(_icon("settings.svg"))
        self.settings_button.setToolTip(self.tr("RockPhoto settings…"))
        self.settings_button.clicked.connect(self.edit_settings)
        self.site_button = QToolButton()
        self.site_button.setText(self.tr("Site"))
        self.site_button.setToolTip(self.tr("Copy the site, see where it is kept and set "
                                            "its photo folder"))
        self.site_button.setPopupMode(QToolButton.InstantPopup)
        self.site_button.setToolButtonStyle(Qt.ToolButtonTextOnly)
        menu = QMenu(self.site_button)
        self.copy_action = menu.addAction(self.tr("Copy site to…"))
        self.copy_action.triggered.connect(lambda: self.copy_site_dialog())
        self.properties_action = menu.addAction(self.tr("Site properties…"))
        self.properties_action.triggered.connect(lambda: self.edit_site_properties())
        self.site_button.setMenu(menu)
        top.addWidget(self.new_button)
        top.addWidget(self.open_button)
        top.addWidget(self.settings_button, right_aligned=True)
        outer.addLayout(top)
        self.site_label = QLabel()
        self.site_label.setTextFormat(Qt.PlainText)
        self.site_label.setWordWrap(True)
        self.site_label.setTextInteractionFlags(Qt.TextSelectableByMouse)
        site_row = QHBoxLayout()                 # the site's menu beside its name
        site_row.addWidget(self.site_label, 1)
        site_row.addWidget(self.site_button, 0, Qt.AlignTop)
        outer.addLayout(site_row)

        self.view_button = QPushButton(_icon("photo.svg"), self.tr("Photo view…"))
        self.view_button.setToolTip(self.tr("Measure and edit the targets of the selected "
                                            "photo"))
        self.view_button.clicked.connect(self.open_photo_view)

        split = QSplitter(Qt.Vertical)
        # epochs
        epochs = QWidget()
        el = QVBoxLayout(epochs)
        el.setContentsMargins(0, 0, 0, 0)
        eh = FlowLayout()
        eh.addWidget(QLabel(self.tr("Epochs")))
        self.add_epoch_button = QPushButton(self.tr("Add epoch…"))
        self.add_epoch_button.clicked.connect(self.add_epoch)
        self.edit_epoch_button = QPushButton(self.tr("Edit epoch…"))
        self.edit_epoch_button.clicked.connect(self.edit_epoch)
        eh.addWidget(self.add_epoch_button, right_aligned=True)
        eh.addWidget(self.edit_epoch_button, right_aligned=True)
        el.addLayout(eh)
        self.epoch_list = QListWidget()
        self.epoch_list.currentItemChanged.connect(lambda *_: self._epoch_changed())
        self.epoch_list.itemDoubleClicked.connect(lambda *_: self.edit_epoch())
        el.addWidget(self.epoch_list)
        split.addWidget(epochs)

        self.tabs = QTabWidget()
        self.tabs.setUsesScrollButtons(True)     # a narrow dock scrolls its tab row
        self.tabs.setElideMode(Qt.ElideNone)
        self.tabs.addTab(self._photos_tab(), self.tr("Photos"))
        self.tabs.addTab(self._control_tab(), self.tr("Control points"))
        self.tabs.addTab(self._bars_tab(), self.tr("Scale bars"))
        self.tabs.addTab(self._runs_tab(), self.tr("Runs"))
        split.addWidget(self.tabs)
        split.setStretchFactor(0, 1)
        split.setStretchFactor(1, 4)
        split.setSizes([110, 500])
        outer.addWidget(split, 1)
        self.scroll = QScrollArea()
        self.scroll.setWidgetResizable(True)
        # the rows wrap and the tables scroll themselves: never sideways (issue 17)
        self.scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.scroll.setFrameShape(QScrollArea.NoFrame)
        self.scroll.setWidget(content)
        content.setMinimumHeight(360)

        body = QWidget()
        outer = QVBoxLayout(body)
        outer.setContentsMargins(0, 0, 0, 6)
        outer.addWidget(self.scroll, 1)
        bottom = QVBoxLayout()
        bottom.setContentsMargins(6, 0, 6, 0)
        outer.addLayout(bottom)
        outer = bottom

        run = FlowLayout()
        self.detect_button = QPushButton(_icon("detect.svg"), self.tr("Detect targets"))
        self.detect_button.setToolTip(self.tr("Find the targets in the epoch's photos "
                                              "(clicked and edited targets are kept)"))
        self.detect_button.clicked.connect(self.detect)
        self.adjust_button = QPushButton(_icon("adjust.svg"), self.tr("Adjust"))
        self.adjust_button.setToolTip(self.tr("Bundle adjustment of the epoch (kept as a new run)"))
        self.adjust_button.clicked.connect(self.adjust)
        self.compare_button = QPushButton(self.tr("Compare…"))
        self.compare_button.setToolTip(self.tr("Displacements, strain and management levels "
                                               "between epochs (latest runs), as map layers"))
        self.compare_button.clicked.connect(lambda: self.compare())
        self.report_button = QPushButton(self.tr("Report…"))
        self.report_button.setToolTip(self.tr("The client report of the site (PDF, or a print "
                                              "layout to edit)"))
        self.report_button.clicked.connect(lambda: self.report())
        self.inspect_button = QPushButton(self.tr("Time series on the map"))
        self.inspect_button.setCheckable(True)
        self.inspect_button.setEnabled(False)
        self.inspect_button.setToolTip(self.tr("Click a target or a strain triangle of the "
                                               "monitoring layers to see it over the epochs"))
        self.inspect_button.toggled.connect(self.inspect_map)
        self.names_button = QPushButton(self.tr("Name targets"))
        self.names_button.setToolTip(self.tr("Give the epoch's uncoded targets the names they "
                                             "have in the reference epoch (done after each "
                                             "adjustment of a later epoch)"))
        self.names_button.clicked.connect(lambda: self.name_targets())
        self.face_button = QPushButton(self.tr("Face view"))
        self.face_button.setEnabled(False)
        self.face_button.setToolTip(self.tr("The compared epochs on the face (X along the "
                                            "face, Y up the dip) in a window of their own"))
        self.face_button.clicked.connect(lambda: self.open_face_view())
        self.ts_check_button = QPushButton(self.tr("TS check…"))
        self.ts_check_button.setEnabled(False)
        self.ts_check_button.setToolTip(self.tr("The total-station check points of the last "
                                                "comparison (ΔE ΔN ΔH, RMS, outliers)"))
        self.ts_check_button.clicked.connect(lambda: self.show_ts_check())
        # one flow of job buttons: as many on a row as its width holds (two rows in English,
        # three in Japanese in QGIS's ~300 px dock); the face view and the TS check are shown
        # once a comparison has given face layers or a total-station check
        for w in (self.detect_button, self.adjust_button, self.compare_button,
                  self.names_button, self.inspect_button, self.face_button,
                  self.ts_check_button):
            run.addWidget(w)
        run.addWidget(self.report_button, right_aligned=True)
        self.face_button.setVisible(False)
        self.ts_check_button.setVisible(False)
        outer.addLayout(run)
        prog = QHBoxLayout()
        self.progress = QProgressBar()
        self.progress.setRange(0, 100)
        self.progress.setTextVisible(True)
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.clicked.connect(self.cancel_job)
        prog.addWidget(self.progress, 1)
        prog.addWidget(self.cancel_button)
        outer.addLayout(prog)
        self.result_label = MessageLine()
        outer.addWidget(self.result_label)
        self.message = MessageLine()
        outer.addWidget(self.message)
        self.setWidget(body)

    def _photos_tab(self):
        w = QWidget()
        lay = QVBoxLayout(w)
        lay.setContentsMargins(2, 4, 2, 2)
        row = FlowLayout()
        self.add_photos_button = QPushButton(self.tr("Add photos…"))
        self.add_photos_button.clicked.connect(self.add_photos_dialog)
        self.cameras_button = QPushButton(self.tr("Cameras…"))
        self.cameras_button.clicked.connect(self.edit_cameras)
        row.addWidget(self.add_photos_button)
        row.addWidget(self.cameras_button)
        row.addWidget(self.view_button, right_aligned=True)
        lay.addLayout(row)
        self.photo_table = PhotoTable()
        heads = [self.tr("Photo"), self.tr("Name"), self.tr("Targets"), self.tr("Status"),
                 self.tr("Camera"), self.tr("Size (px)"), self.tr("Focal length")]
        self.photo_table.setColumnCount(len(heads))
        self.photo_table.setHorizontalHeaderLabels(heads)
        self.photo_table.setIconSize(THUMB)
        self.photo_table.verticalHeader().setVisible(False)
        self.photo_table.verticalHeader().setDefaultSectionSize(THUMB.height() + 6)
        self.photo_table.setSelectionBehavior(QAbstractItemView.SelectRows)
        self.photo_table.setEditTriggers(QAbstractItemView.DoubleClicked
                                         | QAbstractItemView.SelectedClicked)
        hh = self.photo_table.horizontalHeader()
        hh.setSectionResizeMode(QHeaderView.ResizeToContents)
        hh.setSectionResizeMode(len(heads) - 1, QHeaderView.Stretch)
        hh.setMinimumSectionSize(40)
        self.photo_table.setItemDelegateForColumn(COL_CAMERA, _CameraDelegate(self))
        self.photo_table.itemChanged.connect(self._photo_item_changed)
        self.photo_table.itemDoubleClicked.connect(self._photo_double_clicked)
        self.photo_table.files_dropped.connect(self.add_photos)
        self.photo_table.setToolTip(self.tr("Drop photo files here to add them to the epoch"))
        lay.addWidget(self.photo_table)
        return w

    def _runs_tab(self):
        """The epoch's adjustment runs; a double click or Results… opens one
        in the results panel."""
        w = QWidget()
        lay = QVBoxLayout(w)
        lay.setContentsMargins(2, 4, 2, 2)
        row = FlowLayout()
        self.results_button = QPushButton(_icon("mActionOpenTable.svg"), self.tr("Results…"))
        self.results_button.setToolTip(self.tr("Open the selected run in the results panel"))
        self.results_button.clicked.connect(lambda: self.open_results())
        row.addWidget(self.results_button, right_aligned=True)
        lay.addLayout(row)
        self.run_list = RunList()
        self.run_list.setMinimumHeight(self.run_list.height())
        self.run_list.setMaximumHeight(16777215)
        self.run_list.runOpened.connect(self.open_results)
        self.run_list.itemSelectionChanged.connect(self._update_buttons)
        lay.addWidget(self.run_list, 1)
        return w

    def _table_tab(self, heads, import_buttons):
        w = QWidget()
        lay = QVBoxLayout(w)
        lay.setContentsMargins(2, 4, 2, 2)
        row = FlowLayout()
        table = QTableWidget(0, len(heads))
        table.setHorizontalHeaderLabels(heads)
        table.verticalHeader().setVisible(False)
        table.horizontalHeader().setSectionResizeMode(QHeaderView.Stretch)
        add = QPushButton(self.tr("Add row"))
        add.clicked.connect(lambda: table.insertRow(table.rowCount()))
        remove = QPushButton(self.tr("Delete rows"))
        row.addWidget(add)
        row.addWidget(remove)
        for b in import_buttons:             # wrapped onto a second row when narrow
            row.addWidget(b, right_aligned=True)
        lay.addLayout(row)
        lay.addWidget(table)
        return w, table, remove

    def _control_tab(self):
        self.import_control_button = QPushButton(self.tr("Import CSV…"))
        self.import_control_button.clicked.connect(self.import_control_dialog)
        w, self.control_table, remove = self._table_tab(
            [self.tr("Target"), "X (m)", "Y (m)", "Z (m)", "σX (m)", "σY (m)", "σZ (m)"],
            [self.import_control_button])
        self.control_table.setToolTip(self.tr("A sigma of 0 holds that coordinate fixed"))
        remove.clicked.connect(lambda: self._delete_rows(self.control_table, self.save_control))
        self.control_table.itemChanged.connect(lambda *_: self.save_control())
        return w

    def _bars_tab(self):
        self.import_bars_button = QPushButton(self.tr("Import CSV…"))
        self.import_bars_button.clicked.connect(self.import_scalebars_dialog)
        self.import_library_button = QPushButton(self.tr("Import bar library…"))
        self.import_library_button.clicked.connect(self.import_bar_library_dialog)
        w, self.bar_table, remove = self._table_tab(
            [self.tr("Bar"), self.tr("From"), self.tr("To"), self.tr("Length (m)"),
             self.tr("σ (mm)")], [self.import_bars_button, self.import_library_button])
        remove.clicked.connect(lambda: self._delete_rows(self.bar_table, self.save_scalebars))
        self.bar_table.itemChanged.connect(lambda *_: self.save_scalebars())
        return w

    # -- messages -------------------------------------------------------------------------
    def show_message(self, text, level=Qgis.MessageLevel.Info):
        colour = {Qgis.MessageLevel.Warning: "#8a5300",
                  Qgis.MessageLevel.Critical: "#b00020"}.get(level)
        self.message.setStyleSheet("color: %s" % colour if colour else "")
        self.message.setText(text)
        if self.iface is not None and level != Qgis.MessageLevel.Info:
            try:
                self.iface.messageBar().pushMessage("RockPhoto", html.escape(text.split("\n")[0]),
                                                    level, 8)
            except Exception:  # noqa: BLE001 - a stub interface
                pass

    def _error(self, exc):
        self.show_message(localize(exc), Qgis.MessageLevel.Critical)

    # -- site -----------------------------------------------------------------------------
    def _set_site_label(self):
        if self.store is None:
            self.site_label.setText(self.tr("No site open: create one or open a site file "
                                            "(.gpkg) or a site in a PostgreSQL database."))
            return
        info = self.store.info()
        crs = info.get("crs") or self.tr("local (face view)")
        if self.is_shared_site():
            text = self.tr("Site: {name}   CRS: {crs}\nDatabase: {where}").format(
                name=info.get("name", ""), crs=crs, where=self.site_place())
        else:
            text = self.tr("Site: {name}   CRS: {crs}\nFile: {file}").format(
                name=info.get("name", ""), crs=crs, file=self.site_place())
        if self.store.read_only:
            text += "\n" + (self.tr("Read-only: this database role may read the site but "
                                     "not change it.") if self.is_shared_site() else
                             self.tr("Read-only: the site file cannot be written."))
        self.site_label.setText(text)
        self.site_label.setToolTip(self.store.path)

    def is_shared_site(self):
        """True when the open site lives in a PostgreSQL database."""
        return self.store is not None and is_postgres_name(self.store.path)

    def site_place(self, name=None):
        """Where a site is kept, short: its file's name, or 'connection ›
        key' (the masked URL) of a site in a database."""
        from .site_dialogs import where_stored
        name = name if name is not None else self.store.path
        return where_stored(self.tr, name)

    def saved_connections(self):
        """The names of the PostgreSQL connections saved in QGIS."""
        return list(pg_connections.saved_connections())

    def site_dialog_for(self, mode, title="", files=True):
        """The Open/New/Copy site dialog (a hook for tests)."""
        from .site_dialogs import SiteDialog
        self.site_dialog = SiteDialog(mode, self.saved_connections(), title, files, self)
        return self.site_dialog

    def new_site(self):
        """A new site: a GeoPackage file (the file dialog when QGIS has no
        PostgreSQL connection saved), or a site in a connection's database."""
        photo_root = ""
        if self.saved_connections():
            dlg = self.site_dialog_for("new")
            if dlg.exec_() != QDialog.Accepted or not dlg.site_name():
                return None
            path, name, photo_root = dlg.site_name(), dlg.site_title(), dlg.photo_folder()
        else:
            path, _ = QFileDialog.getSaveFileName(self, self.tr("New site"), "",
                                                  self.tr("Site GeoPackage (*.gpkg)"))
            if not path:
                return None
            if not path.lower().endswith(".gpkg"):
                path += ".gpkg"
            name = ""
        name = name or (site_key(path) if is_postgres_name(path)
                        else os.path.splitext(os.path.basename(path))[0])
        try:
            store = create_site(path, name)
            if photo_root:
                store.set_info("photo_root", photo_root)
                store.photo_root = photo_root
        except (SiteError, OSError) as exc:
            self._error(exc)
            return None
        self._set_store(store)
        self.show_message(self.tr("Site created: {}").format(self.site_place()))
        return store.path

    def open_site_dialog(self):
        """Open a site: a GeoPackage file (the file dialog when QGIS has no
        PostgreSQL connection saved), or one of the sites in the database of
        a saved connection."""
        if self.saved_connections():
            dlg = self.site_dialog_for("open")
            if dlg.exec_() != QDialog.Accepted or not dlg.site_name():
                return None
            return self.open_site(dlg.site_name())
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open site"), "",
                                              self.tr("Site GeoPackage (*.gpkg)"))
        return self.open_site(path) if path else None

    def open_site(self, path):
        try:
            store = open_site(path)
        except (SiteError, OSError) as exc:
            self._error(exc)
            return None
        self._not_found_text = ""
        self._set_store(store)
        text = self.tr("Site opened: {}").format(self.site_place())
        if store.read_only:
            text += " " + self.tr("(read-only)")
        if self._not_found_text:          # said while filling the photos: say it again
            self.show_message(text + "\n" + self._not_found_text, Qgis.MessageLevel.Warning)
        else:
            self.show_message(text)
        return store.path

    # -- copying the site, its properties ---------------------------------------------------
    def copy_site_dialog(self):
        """Copy the open site: a GeoPackage site into a site of a saved
        PostgreSQL connection, a site in a database into a GeoPackage file."""
        if self.store is None:
            return None
        info = self.store.info()
        if self.is_shared_site():
            dlg = self.site_dialog_for("copy", info.get("name", ""), files=True)
            dlg.place.setEnabled(False)          # a database site goes to a file
        else:
            if not self.saved_connections():
                self.show_message(self.tr("Copying a site into a database needs a PostgreSQL "
                                          "connection saved in QGIS (Browser › PostgreSQL › "
                                          "New Connection…)."), Qgis.MessageLevel.Warning)
                return None
            dlg = self.site_dialog_for("copy", info.get("name") or os.path.splitext(
                os.path.basename(self.store.path))[0], files=False)
            dlg.photo_root.setFilePath(os.path.dirname(self.store.path))
        if dlg.exec_() != QDialog.Accepted or not dlg.site_name():
            return None
        return self.copy_site(dlg.site_name(), dlg.site_title() or None,
                              dlg.photo_folder() or None)

    def copy_site(self, destination, name=None, photo_root=None):
        """Copy the open site into the new site ``destination`` in a task
        (progress, cancel; nothing of a failed or cancelled copy is kept),
        then offer to open the copy."""
        from rockphoto_plugin.app.site_copy import CopySiteRequest, copy_site_job
        if self.store is None:
            return None
        req = CopySiteRequest(self.store.path, destination, name, photo_root)
        return self._start(copy_site_job, req, self._copied, self.tr("Copying the site"))

    def _copied(self, result):
        n = sum(result.counts.values())
        self.show_message(self.tr("Site copied to {where}: {n} rows ({epochs} epoch(s), "
                                  "{photos} photo(s), {runs} run(s)).").format(
            where=self.site_place(result.destination), n=n,
            epochs=result.counts.get("rockphoto_epochs", 0),
            photos=result.counts.get("rockphoto_photos", 0),
            runs=result.counts.get("rockphoto_runs", 0)), Qgis.MessageLevel.Success)
        self._offer_copy = result.destination

    def open_copy_question(self, destination):
        """Whether to open the copy just made (a hook for tests)."""
        answer = QMessageBox.question(
            self, self.tr("Copy site to"),
            self.tr("The site was copied to {}. Open the copy now?").format(
                self.site_place(destination)))
        return answer == QMessageBox.Yes

    def edit_site_properties(self):
        """The site's properties: where it is kept, read-only or not, and for
        a site in a database this computer's folder of its photos."""
        from . import photo_roots
        from .site_dialogs import SitePropertiesDialog
        if self.store is None:
            return None
        dlg = self.properties_dialog = SitePropertiesDialog(self.store, self)
        if dlg.exec_() != QDialog.Accepted:
            return None
        if self.is_shared_site():
            folder = dlg.local_folder()
            photo_roots.set_local_photo_root(self.store.path, folder)
            self.store.photo_root = folder or self.store.info().get("photo_root", "")
            self._thumbs.clear()
            self.fill_photos()
            for view in self._live_photo_views():
                view.store.photo_root = self.store.photo_root
                view.refresh()
            return folder
        return None

    def _set_store(self, store):
        self.close_site()
        self.store = store
        self._set_site_label()
        self.refresh()

    def close_site(self):
        """Close the site, and the results panel and photo views showing it
        (nothing of it stays on screen beside another site)."""
        if self.store is not None:
            self.store.close()
            self.store = None
        panel = self.results_panel
        if panel is not None and not sip.isdeleted(panel) and getattr(panel, "dock", None):
            panel.dock.close()
        for widget in self._live_photo_views():
            if not sip.isdeleted(widget) and widget.parent() is not None:
                widget.parent().close()
        self.results_panel = None
        self.photo_views = []
        self._close_face_view()
        self.map_layers = {}
        self.ts_check = None
        self.face_button.setEnabled(False)
        self.ts_check_button.setEnabled(False)
        self._thumbs.clear()
        self._cancel_thumbnails()

    @property
    def site_path(self):
        return self.store.path if self.store is not None else None

    def refresh(self):
        """Fill every list and table from the site."""
        current = self.current_epoch()
        self.epoch_list.blockSignals(True)
        self.epoch_list.clear()
        if self.store is not None:
            for e in self.store.epochs():
                text = "   ".join(t for t in (e.name, (e.date or "")[:16].replace("T", " "),
                                                   e.operator, e.weather) if t)
                item = QListWidgetItem(text)
                item.setData(Qt.UserRole, e.name)
                tip = [t for t in (e.operator, e.weather, e.notes) if t]
                item.setToolTip("\n".join(tip))
                self.epoch_list.addItem(item)
                if e.name == current:
                    self.epoch_list.setCurrentItem(item)
            if self.epoch_list.currentItem() is None and self.epoch_list.count():
                self.epoch_list.setCurrentRow(self.epoch_list.count() - 1)
        self.epoch_list.blockSignals(False)
        self.fill_photos()
        self.fill_control()
        self.fill_scalebars()
        self.fill_runs()
        self._update_buttons()

    def _update_buttons(self):
        site, busy = self.store is not None, self.task is not None
        epoch = self.current_epoch() is not None
        self.add_epoch_button.setEnabled(site)
        self.edit_epoch_button.setEnabled(epoch)
        for b in (self.add_photos_button, self.detect_button, self.view_button,
                  self.adjust_button):
            b.setEnabled(epoch and not busy)
        self.compare_button.setEnabled(epoch and not busy and self.epoch_list.count() > 1)
        self.names_button.setEnabled(epoch and not busy and self.epoch_list.count() > 1)
        self.report_button.setEnabled(epoch and not busy)
        self.cameras_button.setEnabled(site)
        self.results_button.setEnabled(self.run_list.selected_run() is not None)
        self.face_button.setEnabled(self._has_face_layers())
        self.ts_check_button.setEnabled(self.ts_check is not None)
        self.show_comparison_views(self.face_button.isEnabled() or
                                   self.ts_check_button.isEnabled())
        for b in (self.import_control_button, self.import_bars_button,
                  self.import_library_button):
            b.setEnabled(site)
        self.new_button.setEnabled(not busy)
        self.open_button.setEnabled(not busy)
        self.copy_action.setEnabled(site and not busy)
        self.properties_action.setEnabled(site)
        self.cancel_button.setEnabled(busy)
        self.progress.setVisible(busy)
        self.cancel_button.setVisible(busy)

    # -- epochs ---------------------------------------------------------------------------
    def current_epoch(self):
        item = self.epoch_list.currentItem()
        return item.data(Qt.UserRole) if item is not None else None

    def select_epoch(self, name):
        for i in range(self.epoch_list.count()):
            if self.epoch_list.item(i).data(Qt.UserRole) == name:
                self.epoch_list.setCurrentRow(i)
                return True
        return False

    def _epoch_changed(self):
        self.fill_photos()
        self.fill_runs()
        self._update_buttons()

    # -- runs -----------------------------------------------------------------------------
    def fill_runs(self):
        """The current epoch's runs and the latest one's summary line (empty
        for an epoch, or a site, without runs: nothing of another site stays)."""
        epoch = self.current_epoch()
        runs = self.store.runs(epoch) if self.store is not None and epoch else []
        self.run_list.fill(runs)
        self.tabs.setTabText(self.tabs.indexOf(self.run_list.parentWidget()),
                             self.tr("Runs ({})").format(len(runs)) if runs else self.tr("Runs"))
        self.result_label.setText(self.run_summary(runs[-1]) if runs else "")

    def run_summary(self, run):
        """One line on a run: σ0, iterations, the mean point sigmas (a bare
        number and "scale arbitrary" without scale)."""
        s = run["summary"] or {}
        scaled = bool(s.get("scale_defined", True))
        sigmas = run_sigmas(s)
        if any(v is None for v in sigmas) and self.store is not None:
            sigmas = run_sigmas(s, self.store.result_points(run["id"]))
        sig = [format_model_length(v, scaled) for v in sigmas]
        conv = "" if s.get("converged", True) else self.tr(", not converged")
        if s.get("iterations") is not None:
            steps = self.tr("{it} iterations{conv}").format(it=s["iterations"], conv=conv)
        else:               # a run imported from an adjust folder that does not say
            steps = self.tr("imported run: iterations not recorded")
        text = self.tr("Run {run}: σ0 = {s0} ({steps}); σX = {sx}, σY = {sy}, σZ = {sz}").format(
            run=run["id"], s0=format_px(s.get("sigma0"), 2), steps=steps,
            sx=sig[0], sy=sig[1], sz=sig[2])
        if "—" in sig:
            text += " " + self.tr("(the run does not give its targets' σ)")
        if not scaled:
            text += " " + self.tr("(scale arbitrary: no scale bar or control point)")
        return text

    def open_results(self, run_id=None):
        """Open (or bring up) the results panel on a run of the current epoch
        (``run_id`` None: the run selected in the list, else the latest)."""
        epoch = self.current_epoch()
        if self.store is None or epoch is None:
            return None
        run_id = run_id if run_id is not None else self.run_list.selected_run()
        panel = self.results_panel
        if panel is not None and (sip.isdeleted(panel) or panel.store_path != self.store.path):
            panel = None
        if panel is None:
            from .results_panel import open_results_panel
            if self.iface is None:
                return None
            panel = open_results_panel(self.iface, self.store.path, epoch, run_id,
                                       beside=self)
        else:
            panel.epoch = epoch
            panel.show_run(run_id)
            dock = getattr(panel, "dock", None)
            if dock is not None:
                dock.show()
                dock.raise_()
        self.results_panel = panel
        return panel

    def epoch_dialog(self, epoch=None):
        """The epoch dialog (a hook for tests)."""
        return EpochDialog(epoch, self)

    def add_epoch(self):
        if self.store is None:
            return None
        return self._epoch_from_dialog(None, self.store.add_epoch)

    def edit_epoch(self):
        name = self.current_epoch()
        if self.store is None or name is None:
            return None
        old = next(e for e in self.store.epochs() if e.name == name)
        return self._epoch_from_dialog(old, lambda e: self.store.update_epoch(name, e))

    def _epoch_from_dialog(self, old, write):
        dlg = self.epoch_dialog(old)
        if dlg.exec_() != QDialog.Accepted:
            return None
        epoch = dlg.epoch()
        try:
            write(epoch)
        except SiteError as exc:
            self._error(exc)
            return None
        self.refresh()
        self.select_epoch(epoch.name)
        return epoch.name

    # -- photos ---------------------------------------------------------------------------
    def camera_names(self):
        return [c.name for c in self.store.cameras()] if self.store is not None else []

    def _thumbnail(self, path):
        """The cached thumbnail; None (and queued for the background) when
        not read yet."""
        return self._thumbs.get(path)

    def _start_thumbnails(self, paths):
        """Read the thumbnails not cached yet in one background task."""
        paths = [p for p in dict.fromkeys(paths) if p not in self._thumbs]
        if not paths or self._thumb_task is not None:
            return
        self._thumb_task = tasks.run_job(
            thumbnail_job, ThumbnailRequest(paths, THUMB), on_done=self._thumbnails_ready,
            on_error=lambda message: self._thumbnails_ended(),
            on_cancelled=self._thumbnails_ended,
            description=self.tr("Photo thumbnails"))

    def _thumbnails_ended(self):
        self._thumb_task = None

    def _cancel_thumbnails(self):
        task = self._thumb_task
        self._thumb_task = None
        if task is not None and task.outcome is None:
            try:
                task.cancel()
            except RuntimeError:          # the task manager deleted it already
                pass

    def _thumbnails_ready(self, images):
        self._thumb_task = None
        if self.store is None:
            return
        for path, image in images.items():
            self._thumbs[path] = QPixmap.fromImage(image) if not image.isNull() else None
        t = self.photo_table
        for r in range(t.rowCount()):
            item = t.item(r, COL_THUMB)
            pix = self._thumbs.get(item.toolTip()) if item is not None else None
            if pix is not None:
                item.setData(Qt.DecorationRole, pix)
        # photos added while the task ran
        self._start_thumbnails(self._photo_paths_shown())

    def _photo_paths_shown(self):
        t = self.photo_table
        return [t.item(r, COL_THUMB).toolTip() for r in range(t.rowCount())
                if t.item(r, COL_THUMB) is not None and t.item(r, COL_THUMB).data(Qt.UserRole)]

    def fill_photos(self):
        epoch = self.current_epoch()
        self._filling = True
        self.photo_table.setRowCount(0)
        if self.store is not None and epoch is not None:
            cams = {c.name: c for c in self.store.cameras()}
            counts = self.store.observation_counts(epoch)
            missing, not_found = [], []
            for p in self.store.photos(epoch):
                r = self.photo_table.rowCount()
                self.photo_table.insertRow(r)
                path = self.store.photo_path(p)
                exists = bool(path) and os.path.isfile(path)
                thumb = QTableWidgetItem()
                pix = self._thumbnail(path) if exists else None
                if pix is not None:
                    thumb.setData(Qt.DecorationRole, pix)
                thumb.setToolTip(path)
                thumb.setData(Qt.UserRole, exists)
                if exists and path not in self._thumbs:
                    missing.append(path)
                cam = cams.get(p.camera)
                w = p.exif.get("width_px", cam.width_px if cam else None)
                h = p.exif.get("height_px", cam.height_px if cam else None)
                focal = p.exif.get("FocalLength")
                n = counts.get(p.name, 0)
                if not exists:
                    status = self.tr("file missing")
                elif n == 0:
                    status = self.tr("not measured")
                elif n < 6:
                    status = self.tr("too few targets")
                else:
                    status = self.tr("measured")
                cells = [thumb, QTableWidgetItem(p.name), QTableWidgetItem(str(n)),
                         QTableWidgetItem(status), QTableWidgetItem(p.camera),
                         QTableWidgetItem("%s×%s" % (w, h) if w and h else ""),
                         QTableWidgetItem("%g mm" % focal if focal else "–")]
                for k, item in enumerate(cells):
                    if k != COL_CAMERA:
                        item.setFlags(item.flags() & ~Qt.ItemIsEditable)
                    self.photo_table.setItem(r, k, item)
                cells[COL_CAMERA].setToolTip(self.tr("Double-click to choose another camera"))
                for k in (COL_TARGETS, COL_SIZE, COL_FOCAL):
                    cells[k].setTextAlignment(Qt.AlignRight | Qt.AlignVCenter)
                if not exists:
                    cells[COL_STATUS].setForeground(Qt.red)
                    not_found.append((p.name, path))
            self._start_thumbnails(missing)
            self._say_photos_not_found(not_found)
        self._filling = False

    def _say_photos_not_found(self, not_found):
        """For a site in a database: which photo was looked for where, and
        the setting that says where (once per set of missing photos)."""
        if not not_found or not self.is_shared_site():
            return
        said = (self.store.path, tuple(p for _, p in not_found))
        if said == self._not_found_said:
            return
        self._not_found_said = said
        from . import photo_roots
        local = photo_roots.local_photo_root(self.store.path)
        root = self.store.photo_root or self.tr("(none)")
        origin = self.tr("this computer's photo folder for the site") if local else \
            self.tr("the site's photo root")
        name, path = not_found[0]
        self._not_found_text = self.tr("Photo {photo} not found at {path} ({n} photo(s) of the "
                                  "epoch missing); photos are looked for under {root} "
                                  "({origin}): set the folder in Site › Site "
                                  "properties….").format(photo=name, path=path or "-",
                                                         n=len(not_found), root=root,
                                                         origin=origin)
        self.show_message(self._not_found_text, Qgis.MessageLevel.Warning)

    def photo_names(self):
        t = self.photo_table
        return [t.item(r, COL_NAME).text() for r in range(t.rowCount())]

    def selected_photo(self):
        rows = sorted({i.row() for i in self.photo_table.selectedItems()})
        return self.photo_table.item(rows[0], COL_NAME).text() if rows else None

    def _photo_item_changed(self, item):
        if self._filling or item.column() != COL_CAMERA or self.store is None:
            return
        name = self.photo_table.item(item.row(), COL_NAME).text()
        try:
            self.store.set_photo_camera(self.current_epoch(), name, item.text())
        except SiteError as exc:
            self._error(exc)
        self.fill_photos()

    def _photo_double_clicked(self, item):
        if item.column() != COL_CAMERA:
            self.open_photo_view()

    def add_photos_dialog(self):
        filt = self.tr("Photos ({})").format(" ".join("*" + e for e in IMAGE_EXTENSIONS))
        paths, _ = QFileDialog.getOpenFileNames(self, self.tr("Add photos to the epoch"), "",
                                                filt)
        return self.add_photos(paths) if paths else None

    def add_photos(self, paths, camera=None, focal_mm=None):
        """Add photo files to the current epoch (in a task); ``camera`` for
        all of them (None: each photo's camera from its EXIF); ``focal_mm``
        for photos whose EXIF has no focal length."""
        epoch = self.current_epoch()
        if self.store is None or epoch is None or not paths:
            return None
        req = AddPhotosRequest(self.store.path, epoch, list(paths), camera, focal_mm=focal_mm)
        return self._start(add_photos_job, req, lambda r: self._photos_added(r, epoch),
                           self.tr("Adding photos"))

    def camera_choice_dialog(self, paths):
        """The dialog that asks for the camera of photos without one (a hook
        for tests)."""
        from .camera_choice import CameraChoiceDialog
        return CameraChoiceDialog(paths, self.camera_names(), self.edit_cameras, self)

    def epoch_date_question(self, epoch, taken):
        """Whether to take the photos' time ``taken`` as the epoch's date (a
        hook for tests)."""
        from qgis.PyQt.QtWidgets import QMessageBox
        answer = QMessageBox.question(
            self, self.tr("Date of the epoch"),
            self.tr("The photos were taken on {taken} (EXIF). Use this as the date of epoch "
                    "'{epoch}'?").format(taken=taken.replace("T", " ")[:16], epoch=epoch))
        return answer == QMessageBox.Yes

    def _propose_epoch_date(self, epoch, taken):
        """The epoch's date from the photos' DateTimeOriginal, when the user
        agrees and it is not that day already."""
        if not taken or self.store is None:
            return False
        old = next((e for e in self.store.epochs() if e.name == epoch), None)
        if old is None or (old.date or "")[:10] == taken[:10]:
            return False
        if not self.epoch_date_question(epoch, taken):
            return False
        from dataclasses import replace
        try:
            self.store.update_epoch(epoch, replace(old, date=taken))
        except SiteError as exc:
            self._error(exc)
            return False
        return True

    def _photos_added(self, result, epoch=None):
        if result.added and epoch:
            self._propose_epoch_date(epoch, result.taken)
        if result.no_camera:
            # after this job's end: pick or create the camera, then add those photos
            self._no_camera = list(result.no_camera)
        text = self.tr("{n} photo(s) added.").format(n=len(result.added))
        if result.warnings:
            text = self.tr("{n} photo(s) added, {k} left out.").format(
                n=len(result.added), k=len(result.warnings))
        if result.new_cameras:
            text += " " + self.tr("New camera(s) from EXIF: {}. Check them in Cameras….").format(
                ", ".join(result.new_cameras))
        for note in result.notes:
            text += "\n" + localize(note)
        if result.warnings:
            text += "\n" + self.tr("Left out:") + "\n" + "\n".join(
                localize(w) for w in result.warnings)
        self.show_message(text, Qgis.MessageLevel.Warning if result.warnings
                          else Qgis.MessageLevel.Success)
        if result.need_focal:
            focal = self.ask_focal_length(len(result.need_focal))
            if focal:
                self.add_photos(result.need_focal, focal_mm=focal)

    def ask_focal_length(self, n):
        """The lens's focal length (mm) for ``n`` photos whose EXIF has none,
        or None when the user cancels."""
        value, ok = QInputDialog.getDouble(
            self, self.tr("Focal length"),
            self.tr("Focal length of the lens for the {n} photo(s) without one in their EXIF "
                    "(mm):").format(n=n), 18.0, 1.0, 2000.0, 2)
        return value if ok else None

    def ask_camera_for(self, paths):
        """Ask for the camera of photos whose EXIF gives none, then add them
        with it (in a task); None when the user cancels."""
        dlg = self.camera_choice_dialog(paths)
        if dlg.exec_() != QDialog.Accepted or not dlg.camera():
            return None
        return self.add_photos(paths, dlg.camera())

    def edit_cameras(self):
        if self.store is None:
            return None
        dlg = CameraDialog(self.store.cameras(), self)
        if dlg.exec_() != QDialog.Accepted:
            return None
        return self.save_cameras(dlg)

    def save_cameras(self, dlg):
        try:
            cams = dlg.cameras()
            details = self.store.camera_details()
            with self.store.transaction():
                keep = {c.name for c in cams}
                for name in details:
                    if name not in keep:
                        self.store.delete_camera(name)
                for c in cams:
                    d = details.get(c.name, {})
                    self.store.put_camera(c, d.get("make", ""), d.get("model", ""),
                                          d.get("lens", ""))
        except (InputError, SiteError) as exc:
            self._error(exc)
            return None
        self.fill_photos()
        return [c.name for c in cams]

    # -- control and scale bars -----------------------------------------------------------
    @staticmethod
    def _cell(table, r, k):
        item = table.item(r, k)
        return item.text().strip() if item is not None else ""

    def _rows(self, table):
        return [[self._cell(table, r, k) for k in range(table.columnCount())]
                for r in range(table.rowCount())]

    def _fill(self, table, rows):
        self._filling = True
        table.setRowCount(0)
        for values in rows:
            r = table.rowCount()
            table.insertRow(r)
            for k, v in enumerate(values):
                table.setItem(r, k, QTableWidgetItem(v))
        self._filling = False

    def _delete_rows(self, table, save):
        for r in sorted({i.row() for i in table.selectedItems()}, reverse=True):
            table.removeRow(r)
        save()

    def fill_control(self):
        rows = [] if self.store is None else [
            [c.target] + ["%.4f" % v for v in c.xyz] + ["%.4f" % v for v in c.sigma]
            for c in self.store.control()]
        self._fill(self.control_table, rows)

    def fill_scalebars(self):
        rows = [] if self.store is None else [
            [b.name, b.start, b.end, "%.5f" % b.length_m, "%.3f" % (1000 * b.sigma_m)]
            for b in self.store.scalebars()]
        self._fill(self.bar_table, rows)

    def _numbers(self, values, k0, r, heads):
        out = []
        for k, text in enumerate(values[k0:], start=k0):
            try:
                out.append(float(text or ("0" if k >= 4 else "x")))
            except ValueError:
                raise InputError(self.tr("row {}, {}: '{}' is not a number").format(
                    r + 1, heads[k], text)) from None
        return out

    def save_control(self):
        """Write the control table to the site (complete rows; a row being
        typed is kept in the table until it is complete)."""
        if self._filling or self.store is None:
            return False
        heads = [self.control_table.horizontalHeaderItem(k).text() for k in range(7)]
        points = []
        try:
            for r, values in enumerate(self._rows(self.control_table)):
                if not values[0] or not all(values[1:4]):
                    continue
                nums = self._numbers(values, 1, r, heads)
                points.append(ControlPoint(values[0], tuple(nums[:3]), tuple(nums[3:])))
            replace_control(self.store, points)
        except (InputError, SiteError) as exc:
            self._error(exc)
            return False
        self.message.clear()
        return True

    def save_scalebars(self):
        if self._filling or self.store is None:
            return False
        heads = [self.bar_table.horizontalHeaderItem(k).text() for k in range(5)]
        bars = []
        try:
            for r, values in enumerate(self._rows(self.bar_table)):
                if not all(values[1:5]):
                    continue
                length, sigma_mm = self._numbers(values, 3, r, heads)
                bars.append(Bar(values[1], values[2], length, sigma_mm / 1000.0, values[0]))
            replace_scalebars(self.store, bars)
        except (InputError, SiteError) as exc:
            self._error(exc)
            return False
        self.message.clear()
        return True

    def _csv_dialog(self, title):
        path, _ = QFileDialog.getOpenFileName(self, title, "", self.tr("CSV files (*.csv)"))
        return path

    def _import(self, func, path, done_text, fill):
        if self.store is None or not path:
            return None
        try:
            n = func(self.store, path)
        except (InputError, SiteError) as exc:
            self._error(exc)
            return None
        fill()
        self.show_message(done_text.format(n=n))
        return n

    def import_control_dialog(self):
        return self._import(import_control, self._csv_dialog(self.tr("Import control points")),
                            self.tr("{n} control point(s) imported."), self.fill_control)

    def import_scalebars_dialog(self):
        return self._import(import_scalebars, self._csv_dialog(self.tr("Import scale bars")),
                            self.tr("{n} scale bar(s) added."), self.fill_scalebars)

    def import_bar_library_dialog(self):
        return self._import(import_bar_library,
                            self._csv_dialog(self.tr("Import a scale-bar library")),
                            self.tr("{n} scale bar(s) added from the library."),
                            self.fill_scalebars)

    # -- jobs -----------------------------------------------------------------------------
    def _start(self, job, request, on_result, text):
        if self.task is not None:
            self.show_message(self.tr("Another job is running; wait for it or cancel it."),
                              Qgis.MessageLevel.Warning)
            return None
        self._job_name = text
        self.progress.setValue(0)
        self.progress.setFormat(text + " %p%")

        def done(result, error):
            if sip.isdeleted(self):         # the dock went away (plugin unloaded)
                return
            self.task = None
            self._update_buttons()
            if isinstance(error, Cancelled):
                self.show_message(self.tr("{} cancelled: nothing was written.").format(text),
                                  Qgis.MessageLevel.Warning)
            elif error is not None:
                self.show_message(self.tr("{} failed: {}").format(text, localize(error)),
                                  Qgis.MessageLevel.Critical)
            else:
                on_result(result)
            self.refresh()
            after, self._open_results_after = self._open_results_after, None
            if after is not None:
                self.select_epoch(after[0])
                self.open_results(after[1])
            elif self._no_camera:
                paths, self._no_camera = self._no_camera, []
                self.ask_camera_for(paths)
            elif self._offer_copy:
                copy, self._offer_copy = self._offer_copy, None
                if self.open_copy_question(copy):
                    self.open_site(copy)
                    return
            elif self.results_panel is not None and not sip.isdeleted(self.results_panel):
                self.results_panel.refresh()
            for view in self._live_photo_views():     # their run and residuals
                view.refresh()

        self.task = tasks.run_job(
            job, request, on_done=lambda result: done(result, None),
            on_error=lambda message: done(None, message),
            on_cancelled=lambda: done(None, Cancelled("cancelled by the user")),
            description="RockPhoto: " + text)
        self.task.progressChanged.connect(lambda value: self._on_progress(value / 100.0, None))
        self.task.progressText.connect(lambda line: self._on_progress(None, line))
        self._update_buttons()
        return self.task

    def _on_progress(self, fraction, text):
        if fraction is not None:
            self.progress.setValue(int(round(100 * fraction)))
        if text in ("writing", "done"):
            text = {"writing": self.tr("writing to the site"), "done": ""}[text]
        elif text:
            text = localize(text)
        if text:
            self.progress.setFormat("%s: %s %%p%%" % (self._job_name, text))

    def cancel_job(self):
        if self.task is not None:
            self.task.cancel()

    def detect(self):
        epoch = self.current_epoch()
        if self.store is None or epoch is None:
            return None
        s = load_settings()
        req = DetectEpochRequest(self.store.path, epoch, polarity=s.polarity,
                                 codes=s.code_families(), min_diameter_px=s.min_diameter_px)
        return self._start(detect_epoch, req, self._detected, self.tr("Detecting targets"))

    def _detected(self, result):
        total = sum(result.counts.values())
        text = self.tr("{total} target(s) detected in {n} photo(s).").format(
            total=total, n=len(result.counts))
        kept = sum(result.kept.values())
        if kept:
            text += " " + self.tr("{} clicked or edited target(s) kept.").format(kept)
        if result.warnings:
            text += "\n" + "\n".join(localize(w) for w in result.warnings)
        self.show_message(text, Qgis.MessageLevel.Warning if result.warnings
                          else Qgis.MessageLevel.Success)

    def adjust(self):
        epoch = self.current_epoch()
        if self.store is None or epoch is None:
            return None
        s = load_settings()
        req = AdjustEpochRequest(self.store.path, epoch, sigma_px=s.sigma_px, calib=s.calib)
        return self._start(adjust_epoch, req, lambda result: self._adjusted(result, epoch),
                           self.tr("Adjusting"))

    def _adjusted(self, result, epoch=None):
        self.result_label.setText(self.run_summary({"id": result.run_id,
                                                    "summary": result.summary}))
        self._open_results_after = (epoch, result.run_id)
        if result.warnings:
            self.show_message("\n".join(localize(w) for w in result.warnings),
                              Qgis.MessageLevel.Warning)
        else:
            self.show_message(self.tr("Adjustment kept as run {}.").format(result.run_id),
                              Qgis.MessageLevel.Success)
        # a later epoch: its detection numbered the uncoded targets anew; carry the
        # reference epoch's names over at once, so that the comparison pairs them right
        if self._needs_names(epoch):
            self.name_targets(epoch)

    def _needs_names(self, epoch):
        from rockphoto_plugin.app.target_names import is_auto_name
        if self.store is None or not epoch:
            return False
        adjusted = [n for n, _ in self.adjusted_epochs()]
        # the first adjusted epoch is the reference: its names are the ones carried over
        if epoch not in adjusted or adjusted.index(epoch) == 0:
            return False
        runs = self.store.runs(epoch)
        return bool(runs and any(
            is_auto_name(t) for t in self.store.result_points(runs[-1]["id"])))

    def name_targets(self, epoch=None):
        """Rename the epoch's uncoded targets after the reference epoch's (the
        first adjusted one), in a task."""
        from rockphoto_plugin.app.target_names import NameTargetsRequest, name_targets_after
        epoch = epoch or self.current_epoch()
        if self.store is None or epoch is None:
            return None
        return self._start(name_targets_after, NameTargetsRequest(self.store.path, epoch),
                           self._named, self.tr("Naming targets"))

    def _named(self, result):
        text = self.tr("Targets of {e} named after {r}: {m} carried over, {n} new ({new}); "
                       "alignment RMS {rms:.1f} mm.").format(
            e=result.epoch, r=result.reference, m=result.matched, n=len(result.new_names),
            new=self.name_list(result.new_names, 6) or "–", rms=result.alignment_rms_mm)
        for w in result.warnings:
            text += "\n" + localize(w)
        self.show_message(text, Qgis.MessageLevel.Warning if result.warnings or
                          result.ambiguous else Qgis.MessageLevel.Success)

    def name_list(self, names, limit=8):
        """Names joined by commas, the first ``limit`` of them, then "… and N
        more"."""
        names = list(names)
        text = ", ".join(names[:limit])
        if len(names) > limit:
            text += " " + self.tr("… and {n} more").format(n=len(names) - limit)
        return text

    def adjusted_epochs(self):
        """(name, date) of the site's epochs that have an adjustment run, in
        the site's order."""
        if self.store is None:
            return []
        return [(e.name, e.date or "") for e in self.store.epochs() if self.store.runs(e.name)]

    def report(self, request=None, mode="pdf"):
        """The client report (``gui/report_dialog.py``)."""
        from .report_dialog import start_report
        return start_report(self, request, mode)

    def compare(self, choices=None):
        """Compare epochs and put the monitoring layers on the map, in a task:
        the comparison dialog asks what to compare (``choices``, a
        :class:`CompareChoices`, skips it)."""
        if self.store is None:
            return None
        epochs = self.adjusted_epochs()
        if len(epochs) < 2:
            self.show_message(self.tr("Comparing needs two adjusted epochs: adjust the "
                                      "epochs first."), Qgis.MessageLevel.Warning)
            return None
        if choices is None:
            from .compare_dialog import CompareDialog
            ref_run = self.store.runs(epochs[0][0])[-1]["id"]
            dlg = CompareDialog(epochs, sorted(self.store.result_points(ref_run)),
                                self.store.info().get("crs", ""), self)
            current = self.current_epoch()
            if current and current != epochs[0][0]:
                for k in range(dlg.epoch_list.count()):
                    item = dlg.epoch_list.item(k)
                    if item.data(Qt.UserRole) != current and len(epochs) > 2:
                        item.setCheckState(Qt.Unchecked)
            self.compare_dialog = dlg
            if dlg.exec_() != QDialog.Accepted:
                return None
            choices = dlg.choices()
        from rockphoto_plugin.app.monitoring_job import MonitoringRequest, monitor_epochs
        req = MonitoringRequest(
            self.store.path, choices.reference, list(choices.epochs), stable=choices.stable,
            alpha=choices.alpha, familywise=choices.familywise, rules=choices.rules,
            crs=choices.crs or None, georef=choices.georef, ts_xy=choices.axis_order,
            transform=choices.transform, exaggeration=choices.exaggeration,
            check=choices.check, ellipses=choices.ellipses,
            report=self._georef_report_path())
        return self._start(monitor_epochs, req, self._compared, self.tr("Comparing"))

    def _georef_report_path(self):
        """georef.json beside the site file; for a site in a database in the
        home folder under the site's key (as the report's PDF)."""
        if not self.is_shared_site():
            return None
        return os.path.join(os.path.expanduser("~"), (site_key(self.store.path) or "site")
                            + "_georef.json")

    def _compared(self, result):
        cmp = result.compare
        text = self.tr("Management level {0}: {1} target(s) moved significantly{2}").format(
            cmp.overall_level, len(cmp.significant),
            (" (" + self.name_list(cmp.significant) + ")") if cmp.significant else "")
        if len(cmp.significant) > 8:
            text += "\n" + self.tr("Moved significantly: {}").format(", ".join(cmp.significant))
        if result.layers.georef_rms_mm is not None:
            text += "\n" + self.tr("Georeferenced: residual RMS {:.1f} mm.").format(
                result.layers.georef_rms_mm)
        from rockphoto_plugin.app.ts_check_table import ts_check_table
        self.ts_check = ts_check_table(result.layers.report)
        self.ts_check_button.setEnabled(self.ts_check is not None)
        if self.ts_check is not None:
            t = self.ts_check
            text += "\n" + self.tr("Total-station check: {n} point(s), RMS {rms} mm (3D), "
                                   "{k} outlier(s) — see TS check….").format(
                n=len(t.rows), rms=t.rms_cells()[3], k=len(t.outliers))
        for w in result.warnings:
            text += "\n" + localize(w)
        self.show_message(text, Qgis.MessageLevel.Warning if cmp.overall_level != "I"
                          or result.warnings else Qgis.MessageLevel.Success)
        from .monitoring_map import add_monitoring_layers
        self._close_face_view()                 # its layers are replaced
        canvas = self.iface.mapCanvas() if self.iface is not None else None
        self.map_layers = add_monitoring_layers(
            result.site, self.store.info().get("name") or os.path.basename(result.site),
            result.layers.exaggeration, canvas=canvas)
        self.inspect_button.setEnabled(bool(self.map_layers) and canvas is not None)
        self.face_button.setEnabled(self._has_face_layers())

    def show_comparison_views(self, shown=True):
        """Show (or hide) the buttons of a comparison's views (Face view, TS check…)."""
        self.face_button.setVisible(shown)
        self.ts_check_button.setVisible(shown)

    def comparison_views_shown(self):
        return self.face_button.isVisibleTo(self) and self.ts_check_button.isVisibleTo(self)

    def _has_face_layers(self):
        from .monitoring_map import FACE_LAYERS
        return self.iface is not None and any(n in self.map_layers for n in FACE_LAYERS)

    def show_ts_check(self):
        """The total-station check of the last comparison in a dialog (non-modal)."""
        if self.ts_check is None:
            return None
        from .ts_check_view import TsCheckDialog
        dlg = TsCheckDialog(self.ts_check, self.store.info().get("name", "") if self.store
                            else "", self)
        dlg.setAttribute(Qt.WA_DeleteOnClose)
        dlg.show()
        self.plot_windows.append(dlg)
        return dlg

    def _close_face_view(self):
        view, self.face_view = self.face_view, None
        if view is not None and not sip.isdeleted(view) and view.parent() is not None:
            view.parent().close()

    def open_face_view(self):
        """The face layers of the last comparison in a map window of their own
        (their face frame beside the map's CRS; issue 17.5)."""
        if not self._has_face_layers():
            return None
        view = self.face_view
        if view is not None and not sip.isdeleted(view) and \
                all(not sip.isdeleted(lay) and lay in self.map_layers.values()
                    for lay in view.sources):
            view.parent().show()
            view.parent().raise_()
            return view
        from .face_view import open_face_view
        view = open_face_view(self.iface, self.map_layers,
                              self.store.info().get("name", "") if self.store else "")
        view.targetClicked.connect(self.show_target_series)
        view.triangleClicked.connect(self.show_triangle_strain)
        self.face_view = view
        return view

    # -- the monitoring map: click a target or a triangle ---------------------------------
    def inspect_map(self, on=True):
        """Arm (or disarm) the map tool that opens a clicked target's time
        series or a triangle's strain."""
        canvas = self.iface.mapCanvas() if self.iface is not None else None
        if canvas is None:
            return None
        if not on:
            if self.info_tool is not None and canvas.mapTool() is self.info_tool:
                canvas.unsetMapTool(self.info_tool)
            return None
        from .monitoring_map import MonitoringInfoTool
        if self.info_tool is None:
            self.info_tool = MonitoringInfoTool(canvas)
            self.info_tool.targetClicked.connect(self.show_target_series)
            self.info_tool.triangleClicked.connect(self.show_triangle_strain)
            self.info_tool.missed.connect(lambda: self.show_message(
                self.tr("Click a target, an arrow or a strain triangle of the RockPhoto "
                        "layers."), Qgis.MessageLevel.Info))
            self.info_tool.deactivated.connect(lambda: self.inspect_button.setChecked(False))
        canvas.setMapTool(self.info_tool)
        return self.info_tool

    def show_target_series(self, site, target, face=False):
        from rockphoto_plugin.app.monitoring_job import target_series
        from .time_series import TimeSeriesDialog
        rows = target_series(site, target, face)
        if not rows:
            self.show_message(self.tr("Target {} has no displacement in the site's layers.")
                              .format(target), Qgis.MessageLevel.Warning)
            return None
        dlg = TimeSeriesDialog(target, rows, rows[0].get("reference", ""), self)
        dlg.setAttribute(Qt.WA_DeleteOnClose)
        dlg.show()
        self.plot_windows.append(dlg)
        return dlg

    def show_triangle_strain(self, site, triangle, face=False):
        from rockphoto_plugin.app.monitoring_job import triangle_series
        from .time_series import StrainDialog
        corners, rows = triangle_series(site, triangle, face)
        if not rows:
            return None
        dlg = StrainDialog(triangle, corners, rows, self)
        dlg.setAttribute(Qt.WA_DeleteOnClose)
        dlg.show()
        self.plot_windows.append(dlg)
        return dlg

    # -- photo view, settings -------------------------------------------------------------
    def open_photo_view(self):
        epoch = self.current_epoch()
        if self.store is None or epoch is None:
            return None
        self.photo_views = self._live_photo_views()
        photo = self.selected_photo()
        for view in self.photo_views:     # one view per epoch: bring it up
            if view.epoch == epoch and view.store is not None and \
                    self._same_site(view.store.path, self.store.path):
                if photo and photo != view.photo:
                    view.show_photo(photo)
                dock = view.parent()
                if dock is not None:
                    dock.show()
                    dock.raise_()
                return view
        from .photo_view import open_photo_view
        view = open_photo_view(self.iface, self.store.path, epoch, photo)
        self.photo_views.append(view)
        return view

    @staticmethod
    def _same_site(a, b):
        if is_postgres_name(a) or is_postgres_name(b):
            return a == b
        return os.path.samefile(a, b)

    def _live_photo_views(self):
        return [v for v in self.photo_views if isinstance(v, QWidget) and not sip.isdeleted(v)
                and getattr(v, "store", None) is not None]

    def edit_settings(self):
        dlg = SettingsDialog(load_settings(), self)
        if dlg.exec_() == QDialog.Accepted:
            save_settings(dlg.values())
            return dlg.values()
        return None

    def closeEvent(self, event):  # noqa: N802 - Qt API
        self.cancel_job()
        self._cancel_thumbnails()
        super().closeEvent(event)
