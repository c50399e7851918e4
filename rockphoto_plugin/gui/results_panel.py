"""The results panel (issue 9): one adjustment run of an epoch, as a
surveyor checks it — σ0, the point precision, redundancy and convergence,
the datum; the rejected observations and the largest residuals (a double
click opens the photo on that target); per-photo RMS with a residual-vector
plot of the photo; the interior orientation with sigmas and the high
correlations; scale bars and control checks; the engine's warnings.

The numbers are shaped by :mod:`rockphoto_plugin.app.run_report`; this
module only shows them.

Public API (for the dock)::

    panel = ResultsPanel(store_path, epoch, run_id=None, opener=None)
    panel.show_run(run_id)       # None: the latest
    panel.refresh()              # re-read the site (after a new run)
    panel.photoRequested(str, str)   # (photo, target) double-clicked
    open_results_panel(iface, store_path, epoch, run_id=None)   # docked in QGIS

``opener(store_path, epoch, photo)`` opens the photo view and returns it
(default: :func:`rockphoto_plugin.gui.photo_view.open_photo_view` in QGIS's
window); the panel then calls ``view.select_target(target, centre=True)``.
"""
from qgis.PyQt.QtCore import Qt, pyqtSignal
from qgis.PyQt.QtGui import QBrush, QColor, QFont
from qgis.PyQt.QtWidgets import (QAbstractItemView, QComboBox, QFormLayout, QHBoxLayout,
                                 QHeaderView, QLabel, QListWidget, QListWidgetItem,
                                 QPushButton, QScrollArea, QSizePolicy, QSplitter, QTableWidget,
                                 QTableWidgetItem, QTabWidget, QVBoxLayout, QWidget)

from rockphoto_plugin.app.run_report import (format_created, format_length, format_number,
                                             format_px, format_value_sigma, load_report,
                                             residual_plot)
from rockphoto_plugin.app.site_store import open_site
from rockphoto_plugin.core.errors import InputError

from .engine_messages import localize
from .run_list import datum_label

BAD = QColor(192, 32, 32)
#: the plot's fonts: Latin first, then a CJK font for translated labels (matplotlib
#: >= 3.6 falls back glyph by glyph); set per text, not in the global rcParams
PLOT_FONTS = ["DejaVu Sans", "Noto Sans CJK JP", "IPAexGothic", "sans-serif"]
KEY_ROLE = Qt.UserRole + 1           # (photo, target) of a residual row


class _Item(QTableWidgetItem):
    """A read-only cell that sorts by a number when it has one."""

    def __init__(self, text, key=None):
        super().__init__(text)
        self.key = key
        self.setFlags(Qt.ItemIsSelectable | Qt.ItemIsEnabled)
        if key is not None:
            self.setTextAlignment(int(Qt.AlignRight | Qt.AlignVCenter))

    def __lt__(self, other):
        a, b = self.key, getattr(other, "key", None)
        if isinstance(a, (int, float)) or isinstance(b, (int, float)):
            # cells without a number sort after the numbers
            a = float("inf") if a is None else a
            b = float("inf") if b is None else b
            return a < b
        return self.text() < other.text()


def _px(x, digits=3):
    return format_number(x, digits)


def _fit_rows(table, max_rows):
    """A table no taller than its rows (at most ``max_rows``), so the space
    below goes to the next one."""
    rows = min(max(table.rowCount(), 1), max_rows)
    h = table.horizontalHeader().sizeHint().height() + 2 * table.frameWidth()
    h += sum(table.rowHeight(i) for i in range(min(rows, table.rowCount()))) or \
        table.verticalHeader().defaultSectionSize()
    if table.horizontalScrollBar().isVisible() or table.rowCount() > max_rows:
        h += table.horizontalScrollBar().sizeHint().height()
    table.setMaximumHeight(h + 2)
    box = table.parentWidget()
    if box is not None and hasattr(box, "title_label"):
        lay = box.layout()
        m = lay.contentsMargins()
        extra = m.top() + m.bottom()
        for w in [box.title_label] + [getattr(box, "note", None)]:
            if w is not None:
                extra += w.sizeHint().height() + lay.spacing()
        box.setMaximumHeight((h + 2 if not table.isHidden() else 0) + extra + 4)


class ResidualPlotCanvas(QWidget):
    """The residual vectors of one photo at the observations' positions
    (matplotlib), with a scale arrow; rejected observations as red crosses."""

    def __init__(self, parent=None):
        super().__init__(parent)
        from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg
        from matplotlib.figure import Figure
        self.figure = Figure(figsize=(4.5, 3.2), dpi=100, tight_layout=True)
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Expanding)
        self.canvas.setMinimumHeight(220)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.canvas)
        self.plot = None

    def show_plot(self, plot, title=""):
        import numpy as np
        self.plot = plot
        fig = self.figure
        fig.clear()
        ax = fig.add_subplot(111)
        ax.tick_params(labelsize=7)
        if plot is None or not len(plot.col):
            ax.set_axis_off()
            ax.text(0.5, 0.5, self.tr("No residuals"), ha="center", va="center",
                    transform=ax.transAxes, fontfamily=PLOT_FONTS)
            self.canvas.draw_idle()
            return
        w, h = plot.width, plot.height
        ax.add_patch(_rectangle(w, h))
        kept = ~plot.rejected & np.isfinite(plot.v_col)
        q = ax.quiver(plot.col[kept], plot.row[kept], plot.v_col[kept] * plot.scale,
                      plot.v_row[kept] * plot.scale, angles="xy", scale_units="xy", scale=1,
                      color="#1f4e9a", width=0.004, headwidth=3.5, headlength=4)
        ax.plot(plot.col[kept], plot.row[kept], ".", ms=2.5, color="#1f4e9a")
        if plot.rejected.any():
            ax.plot(plot.col[plot.rejected], plot.row[plot.rejected], "x", ms=7, mew=1.6,
                    color="#c02020", label=self.tr("rejected"))
            ax.legend(loc="lower right", framealpha=0.8,
                      prop={"family": PLOT_FONTS, "size": 7})
        ax.quiverkey(q, 0.08, 1.04, plot.arrow_px * plot.scale,
                     self.tr("{} px").format(format_number(plot.arrow_px)),
                     labelpos="E", coordinates="axes",
                     fontproperties={"size": 8, "family": PLOT_FONTS})
        margin = 0.03 * max(w, h)
        ax.set_xlim(-margin, w + margin)
        ax.set_ylim(h + margin, -margin)          # rows grow downwards, as in the photo
        ax.set_aspect("equal")
        ax.set_xlabel(self.tr("column (px)"), fontsize=7, fontfamily=PLOT_FONTS)
        ax.set_ylabel(self.tr("row (px)"), fontsize=7, fontfamily=PLOT_FONTS)
        if title:
            ax.set_title(title, fontsize=8, loc="right", fontfamily=PLOT_FONTS)
        self.canvas.draw_idle()


class PatternPlotCanvas(QWidget):
    """The residual-pattern test of one camera (issue 20): the mean residual
    vector of each image cell (matplotlib), cells with a significant mean
    shaded, with a scale arrow."""

    def __init__(self, parent=None):
        super().__init__(parent)
        from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg
        from matplotlib.figure import Figure
        self.figure = Figure(figsize=(4.5, 3.2), dpi=100, tight_layout=True)
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.canvas.setSizePolicy(QSizePolicy.Expanding, QSizePolicy.Expanding)
        self.canvas.setMinimumHeight(200)
        lay = QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.canvas)
        self.pattern = None

    def show_pattern(self, pattern):
        """``pattern``: one entry of summary.json's ``residual_pattern``."""
        import numpy as np
        from matplotlib.patches import Rectangle
        self.pattern = pattern
        fig = self.figure
        fig.clear()
        ax = fig.add_subplot(111)
        ax.tick_params(labelsize=7)
        if not pattern:
            ax.set_axis_off()
            ax.text(0.5, 0.5, self.tr("No residual pattern computed for this run"),
                    ha="center", va="center", transform=ax.transAxes, fontfamily=PLOT_FONTS)
            self.canvas.draw_idle()
            return
        g = int(pattern["grid"])
        mean = np.asarray(pattern["mean_px"], float).reshape(g, g, 2)
        t = np.asarray(pattern["t"], float).reshape(g, g, 2)
        crit = float(pattern["critical_t"])
        size = float(np.nanmax(np.hypot(mean[..., 0], mean[..., 1]))) or 1.0
        scale = 0.4 / size                       # the largest arrow: 0.4 of a cell
        for i in range(g):
            for j in range(g):
                if np.any(np.abs(t[i, j]) > crit):
                    ax.add_patch(Rectangle((j, i), 1, 1, color="#f4c7c3", zorder=0))
        cols, rows = np.meshgrid(np.arange(g) + 0.5, np.arange(g) + 0.5)
        q = ax.quiver(cols, rows, mean[..., 0] * scale, mean[..., 1] * scale, angles="xy",
                      scale_units="xy", scale=1, color="#1f4e9a", width=0.006)
        ax.quiverkey(q, 0.1, 1.04, 0.4, self.tr("{} px").format(format_number(size)),
                     labelpos="E", coordinates="axes",
                     fontproperties={"size": 8, "family": PLOT_FONTS})
        ax.set_xlim(0, g)
        ax.set_ylim(g, 0)                        # rows grow downwards, as in the photo
        ax.set_aspect("equal")
        ax.set_xticks(range(g + 1))
        ax.set_yticks(range(g + 1))
        ax.grid(True, lw=0.5, color="#bbbbbb")
        ax.set_xticklabels([])
        ax.set_yticklabels([])
        ax.set_title(self.tr("camera {0}: mean residual per image cell (shaded: significant)")
                     .format(pattern["camera"]), fontsize=8, fontfamily=PLOT_FONTS)
        self.canvas.draw_idle()


def _rectangle(w, h):
    from matplotlib.patches import Rectangle
    return Rectangle((0, 0), w, h, fill=False, lw=0.8, ec="0.5")


class ResultsPanel(QWidget):
    """One run of an epoch from the site store."""
    photoRequested = pyqtSignal(str, str)

    def __init__(self, store_path, epoch, run_id=None, opener=None, parent=None):
        super().__init__(parent)
        self.store_path = store_path
        self.epoch = epoch
        self.opener = opener
        self.report = None
        self.view = None                  # the photo view last opened from here
        self.error = ""
        self._build()
        self.show_run(run_id)

    # --- construction -------------------------------------------------------------------
    def _build(self):
        self.setWindowTitle(self.tr("RockPhoto results"))
        lay = QVBoxLayout(self)
        # the title on a row of its own, the run and Refresh below it: the panel fits the
        # ~300 px of QGIS's default docks at 1366×768 (issue 17)
        self.title = QLabel()
        f = self.title.font()
        f.setBold(True)
        self.title.setFont(f)
        self.title.setWordWrap(True)
        lay.addWidget(self.title)
        top = QHBoxLayout()
        self.run_box = QComboBox()
        self.run_box.setToolTip(self.tr("Adjustment run of this epoch"))
        self.run_box.setSizeAdjustPolicy(QComboBox.AdjustToMinimumContentsLengthWithIcon)
        self.run_box.setMinimumContentsLength(10)
        self.run_box.activated.connect(self._run_chosen)
        top.addWidget(self.run_box, 1)
        self.refresh_button = QPushButton(self.tr("Refresh"))
        self.refresh_button.clicked.connect(self.refresh)
        top.addWidget(self.refresh_button)
        lay.addLayout(top)

        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setVisible(False)
        lay.addWidget(self.message)

        self.form = QFormLayout()
        self.form.setLabelAlignment(Qt.AlignRight)
        # a value too long beside its label goes below it
        self.form.setRowWrapPolicy(QFormLayout.WrapLongRows)
        self.form.setFieldGrowthPolicy(QFormLayout.AllNonFixedFieldsGrow)
        self.values = {}
        for key, label in (("sigma0", self.tr("σ0")),
                           ("sigma", self.tr("σX σY σZ")),
                           ("sigma_xyz", self.tr("σXYZ")),
                           ("rms", self.tr("RMS of residuals")),
                           ("redundancy", self.tr("Redundancy")),
                           ("iterations", self.tr("Iterations")),
                           ("datum", self.tr("Datum")),
                           ("rejected", self.tr("Rejected"))):
            value = QLabel()
            value.setTextInteractionFlags(Qt.TextSelectableByMouse)
            value.setWordWrap(True)
            self.values[key] = value
            self.form.addRow(label, value)
        self.summary_box = QWidget()
        self.summary_box.setLayout(self.form)
        lay.addWidget(self.summary_box)

        self.tabs = QTabWidget()
        self.tabs.setUsesScrollButtons(True)     # a narrow panel scrolls its tab row
        self.tabs.setElideMode(Qt.ElideNone)
        lay.addWidget(self.tabs, 1)

        # residuals: rejected, then the largest kept
        res = QSplitter(Qt.Vertical)
        self.rejected_table = self._table(self._residual_headers())
        self.worst_table = self._table(self._residual_headers())
        self.rejected_box = self._titled(self.tr("Rejected observations"),
                                         self.rejected_table)
        self.rejected_box.note = QLabel(self.tr(
            "w: normalised residual (data snooping); a rejected observation is left out of "
            "the adjustment."))
        self.rejected_box.note.setWordWrap(True)
        self.rejected_box.layout().addWidget(self.rejected_box.note)
        res.addWidget(self.rejected_box)
        res.addWidget(self._titled(self.tr("Largest residuals (kept observations)"),
                                   self.worst_table))
        for t in (self.rejected_table, self.worst_table):
            t.cellDoubleClicked.connect(lambda r, c, t=t: self._residual_clicked(t, r))
            t.setToolTip(self.tr("Double-click: show the target in its photo"))
        self.tabs.addTab(res, self.tr("Residuals"))

        # photos: RMS table and the residual plot
        ph = QSplitter(Qt.Vertical)
        self.photo_table = self._table([self.tr("Photo"), self.tr("Obs."),
                                        self.tr("Rejected"), self.tr("RMS (px)"),
                                        self.tr("max |v| (px)")])
        self.photo_table.itemSelectionChanged.connect(self._photo_selected)
        self.photo_table.cellDoubleClicked.connect(self._photo_clicked)
        self.photo_table.setToolTip(self.tr("Double-click: open the photo"))
        ph.addWidget(self.photo_table)
        self.plot = ResidualPlotCanvas()
        ph.addWidget(self._titled(self.tr("Residual vectors in the photo"), self.plot))
        ph.setStretchFactor(1, 2)
        self.tabs.addTab(ph, self.tr("Photos"))

        # camera: interior orientation and correlations
        cam = QSplitter(Qt.Vertical)
        self.interior_table = self._table([self.tr("Camera"), self.tr("Parameter"),
                                           self.tr("Value"), self.tr("σ"),
                                           self.tr("|value|/σ"), self.tr("Unit")])
        self.correlation_table = self._table([self.tr("Camera"), self.tr("Parameters"),
                                              self.tr("Correlation")])
        self.correlation_box = self._titled(self.tr("High correlations"),
                                            self.correlation_table)
        cam.addWidget(self._titled(self.tr("Interior orientation"), self.interior_table))
        cam.addWidget(self.correlation_box)
        self.tabs.addTab(cam, self.tr("Camera"))

        # checks: scale bars and control points
        chk = QSplitter(Qt.Vertical)
        self.scalebar_table = self._table([self.tr("From"), self.tr("To"),
                                           self.tr("Length (m)"), self.tr("Adjusted (m)"),
                                           self.tr("v"), self.tr("w")])
        self.control_table = self._table([self.tr("Control point"), self.tr("dX"),
                                          self.tr("dY"), self.tr("dZ"), self.tr("Test"),
                                          self.tr("Limit"), self.tr("Rejected")])
        self.scalebar_box = self._titled(self.tr("Scale bars"), self.scalebar_table)
        self.control_box = self._titled(self.tr("Control points"), self.control_table)
        chk.addWidget(self.scalebar_box)
        chk.addWidget(self.control_box)
        self.tabs.addTab(chk, self.tr("Checks"))

        # lens: the model chosen, the residual-pattern test, the split check (issue 20)
        lens = QSplitter(Qt.Vertical)
        self.lens_label = QLabel()
        self.lens_label.setWordWrap(True)
        self.lens_label.setTextFormat(Qt.PlainText)
        self.lens_label.setTextInteractionFlags(Qt.TextSelectableByMouse)
        lens_scroll = QScrollArea()             # the lines scroll, none is cut off
        lens_scroll.setWidgetResizable(True)
        lens_scroll.setFrameShape(QScrollArea.NoFrame)
        lens_scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        lens_scroll.setWidget(self.lens_label)
        self.lens_label.setAlignment(Qt.AlignLeft | Qt.AlignTop)
        lens.addWidget(self._titled(self.tr("Lens model and precision checks"), lens_scroll))
        pat = QWidget()
        pat_lay = QVBoxLayout(pat)
        pat_lay.setContentsMargins(0, 0, 0, 0)
        self.pattern_camera = QComboBox()
        self.pattern_camera.activated.connect(self._pattern_chosen)
        pat_lay.addWidget(self.pattern_camera)
        self.pattern_plot = PatternPlotCanvas()
        pat_lay.addWidget(self.pattern_plot, 1)
        lens.addWidget(self._titled(self.tr("Residual pattern per camera"), pat))
        lens.setStretchFactor(1, 2)
        self.tabs.addTab(lens, self.tr("Lens"))

        self.warning_list = QListWidget()
        self.warning_list.setWordWrap(True)
        self.warning_list.setAlternatingRowColors(True)
        self.tabs.addTab(self.warning_list, self.tr("Warnings"))

    def _residual_headers(self):
        return [self.tr("Photo"), self.tr("Target"), self.tr("v col (px)"),
                self.tr("v row (px)"), self.tr("|v| (px)"), self.tr("w")]

    @staticmethod
    def _table(headers):
        t = QTableWidget(0, len(headers))
        t.setHorizontalHeaderLabels(headers)
        t.setEditTriggers(QAbstractItemView.NoEditTriggers)
        t.setSelectionBehavior(QAbstractItemView.SelectRows)
        t.setSelectionMode(QAbstractItemView.SingleSelection)
        t.setAlternatingRowColors(True)
        t.verticalHeader().setVisible(False)
        t.verticalHeader().setDefaultSectionSize(t.fontMetrics().height() + 6)
        t.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeToContents)
        t.horizontalHeader().setStretchLastSection(True)
        t.setSortingEnabled(True)
        return t

    @staticmethod
    def _titled(title, widget):
        box = QWidget()
        lay = QVBoxLayout(box)
        lay.setContentsMargins(0, 4, 0, 0)
        lab = QLabel(title)
        lab.setWordWrap(True)
        f = lab.font()
        f.setBold(True)
        lab.setFont(f)
        lay.addWidget(lab)
        lay.addWidget(widget)
        box.title_label = lab
        return box

    # --- loading ------------------------------------------------------------------------
    def refresh(self):
        """Re-read the site: the run shown stays, or the latest when it was
        the latest."""
        latest = self.report is None or (self.report.runs and
                                         self.report.run_id == self.report.runs[-1][0])
        self.show_run(None if latest else self.report.run_id)

    def show_run(self, run_id=None):
        """Show a run of the epoch (None: the latest)."""
        try:
            with open_site(self.store_path) as site:
                self.report = load_report(site, self.epoch, run_id)
            self.error = ""
        except InputError as exc:
            self.report = None
            self.error = str(exc)
        self._fill()

    def _run_chosen(self, index):
        run = self.run_box.itemData(index)
        if run is not None and (self.report is None or run != self.report.run_id):
            self.show_run(run)

    def _fill(self):
        rep = self.report
        self.summary_box.setVisible(rep is not None)
        self.tabs.setVisible(rep is not None)
        self.run_box.clear()
        if rep is None:
            self.title.setText(self.tr("Epoch {}").format(self.epoch))
            self.message.setText(self.tr("No result to show: {}").format(self.error))
            self.message.setVisible(True)
            return
        self.message.setVisible(False)
        self.title.setText(self.tr("Epoch {0} — run {1}").format(rep.epoch, rep.run_id))
        for run, created in rep.runs:
            self.run_box.addItem(self.tr("Run {0} · {1}").format(run, format_created(created)),
                                 run)
        self.run_box.setCurrentIndex(self.run_box.findData(rep.run_id))
        self._fill_summary(rep)
        self._fill_residuals(rep)
        self._fill_photos(rep)
        self._fill_camera(rep)
        self._fill_checks(rep)
        self._fill_lens(rep)
        self._fill_warnings(rep)

    def _set(self, key, text, bad=False, tip=""):
        lab = self.values[key]
        lab.setText(text)
        lab.setStyleSheet("color: %s; font-weight: bold;" % BAD.name() if bad else "")
        lab.setToolTip(tip)

    def _fill_summary(self, rep):
        s0, s0px = rep.sigma0, rep.sigma0_px
        self._set("sigma0", self.tr("{0}  ({1} px)").format(_px(s0), _px(s0px)),
                  bad=s0 is not None and not 0.5 <= s0 <= 2.0,
                  tip=self.tr("A posteriori standard deviation of unit weight; about 1 "
                              "when the a-priori image sigma was right"))
        arbitrary = "" if rep.scale_defined else "  " + self.tr("(scale arbitrary)")
        no_scale = "" if rep.scale_defined else "\n" + self.tr(
            "No scale bar or control point: the network has no metric scale, its lengths "
            "are in an arbitrary unit.")
        # each value with its unit on one line; a narrow panel wraps between the values
        self._set("sigma", "   ".join(rep.sigma_text(a).replace(" ", "\u00a0")
                                      for a in ("X", "Y", "Z")) + arbitrary,
                  bad=not rep.scale_defined,
                  tip=self.tr("Mean standard deviations of the target coordinates") + no_scale)
        self._set("sigma_xyz", rep.sigma_text("XYZ") + arbitrary, bad=not rep.scale_defined,
                  tip=no_scale.strip())
        self._set("rms", self.tr("{} px").format(_px(rep.get("rms_px"))))
        self._set("redundancy", str(rep.get("redundancy", "—")))
        conv = rep.get("converged")
        self._set("iterations", (self.tr("{}, converged") if conv else
                                 self.tr("{}, NOT converged")).format(
                                     rep.get("iterations", "—")), bad=not conv)
        n = rep.datum_count
        datum = datum_label(rep.datum)
        if n is not None:
            datum = self.tr("{0}, defined by {1} targets").format(datum, n)
        self._set("datum", datum,
                  tip=localize(rep.get("datum_rule_i18n") or rep.get("datum_rule") or ""))
        nrej = len(rep.rejected)
        self._set("rejected", self.tr("{} observation(s)").format(nrej), bad=nrej > 0)
        self.tabs.setTabText(self.tabs.indexOf(self.warning_list),
                             self.tr("Warnings ({})").format(len(rep.warnings)))

    def _fill_table(self, table, rows, sortable=True):
        table.setSortingEnabled(False)
        table.clearContents()
        table.setRowCount(len(rows))
        for i, cells in enumerate(rows):
            for j, cell in enumerate(cells):
                table.setItem(i, j, cell)
        table.setSortingEnabled(sortable)
        table.resizeColumnsToContents()

    def _residual_rows(self, rows, bad=False):
        out = []
        for r in rows:
            cells = [_Item(r.photo), _Item(r.target), _Item(format_px(r.v_col), r.v_col),
                     _Item(format_px(r.v_row), r.v_row), _Item(format_px(r.norm), r.norm),
                     _Item(format_px(r.w, 1), r.w)]
            cells[0].setData(KEY_ROLE, (r.photo, r.target))
            if bad:
                for c in cells:
                    c.setForeground(QBrush(BAD))
            out.append(cells)
        return out

    def _fill_residuals(self, rep):
        self._fill_table(self.rejected_table, self._residual_rows(rep.rejected, bad=True))
        self._fill_table(self.worst_table, self._residual_rows(rep.worst()))
        self.rejected_table.sortItems(5, Qt.DescendingOrder)
        self.worst_table.sortItems(4, Qt.DescendingOrder)
        # the run keeps no residual of a rejected observation: hide empty columns
        for j, attr in ((2, "v_col"), (3, "v_row"), (4, "norm")):
            self.rejected_table.setColumnHidden(
                j, all(getattr(r, attr) is None for r in rep.rejected))
        self.rejected_box.title_label.setText(
            self.tr("Rejected observations ({})").format(len(rep.rejected)) if rep.rejected
            else self.tr("Rejected observations: none"))
        self.rejected_table.setVisible(bool(rep.rejected))
        _fit_rows(self.rejected_table, 8)

    def _fill_photos(self, rep):
        rows = []
        for p in rep.photos:
            cells = [_Item(p.photo), _Item(str(p.observations), p.observations),
                     _Item(str(p.rejected), p.rejected),
                     _Item(format_px(p.rms_px), p.rms_px), _Item(format_px(p.max_px), p.max_px)]
            if p.rejected:
                cells[2].setForeground(QBrush(BAD))
            cells[0].setData(KEY_ROLE, (p.photo, ""))
            rows.append(cells)
        self._fill_table(self.photo_table, rows)
        self.photo_table.sortItems(3, Qt.DescendingOrder)
        if rep.photos:
            self.photo_table.selectRow(0)
        else:
            self.plot.show_plot(None)

    def _fill_camera(self, rep):
        rows = []
        for r in rep.interior:
            sig = r.significance
            value, sigma = format_value_sigma(r.value, r.sigma)
            cells = [_Item(r.camera), _Item(r.param), _Item(value, r.value),
                     _Item(sigma if r.free else self.tr("fixed"), r.sigma),
                     _Item(_px(sig, 3) if sig is not None else "—", sig), _Item(r.unit)]
            if sig is not None and sig < 3:
                cells[4].setForeground(QBrush(BAD))
                cells[4].setToolTip(self.tr("Not significant: |value| < 3 σ"))
            if not r.free:
                for c in cells:
                    c.setForeground(QBrush(QColor(128, 128, 128)))
            rows.append(cells)
        self._fill_table(self.interior_table, rows, sortable=False)
        self._fill_table(self.correlation_table, [
            [_Item(c), _Item("%s – %s" % (p, q)), _Item("%.3f" % rho, abs(rho))]
            for c, p, q, rho in rep.correlations])
        self.correlation_table.sortItems(2, Qt.DescendingOrder)
        self.correlation_box.title_label.setText(
            self.tr("High correlations") if rep.correlations
            else self.tr("High correlations: none"))
        self.correlation_table.setVisible(bool(rep.correlations))
        _fit_rows(self.interior_table, 12)
        _fit_rows(self.correlation_table, 8)

    def _fill_checks(self, rep):
        bars = []
        for b in rep.scalebars:
            w = b.get("w")
            cells = [_Item(str(b.get("from", ""))), _Item(str(b.get("to", ""))),
                     _Item("%.4f" % b["length_m"], b["length_m"]),
                     _Item("%.4f" % b["adjusted_m"] if b.get("adjusted_m") is not None
                           else "—", b.get("adjusted_m")),
                     _Item(format_length(b.get("v_m")), b.get("v_m")),
                     _Item(_px(w) if w is not None else "—", w)]
            if w is not None and abs(w) > 4:
                for c in cells:
                    c.setForeground(QBrush(BAD))
            bars.append(cells)
        self._fill_table(self.scalebar_table, bars)
        ctrl = []
        for c in rep.control_check:
            cells = [_Item(str(c.get("target", ""))),
                     *(_Item(format_length(c.get(k)), c.get(k)) for k in ("dX", "dY", "dZ")),
                     _Item(_px(c.get("test")), c.get("test")),
                     _Item(_px(c.get("limit")), c.get("limit")),
                     _Item(self.tr("yes") if c.get("rejected") else self.tr("no"))]
            if c.get("rejected"):
                for cell in cells:
                    cell.setForeground(QBrush(BAD))
            ctrl.append(cells)
        self._fill_table(self.control_table, ctrl)
        for table, box, title, none in (
                (self.scalebar_table, self.scalebar_box, self.tr("Scale bars"),
                 self.tr("Scale bars: none in this run")),
                (self.control_table, self.control_box, self.tr("Control points"),
                 self.tr("Control points: none in this run"))):
            box.title_label.setText(title if table.rowCount() else none)
            table.setVisible(table.rowCount() > 0)
            _fit_rows(table, 10)

    def _lens_lines(self, rep):
        """The lens tab's text: which parameters were estimated and why, the
        pattern test per camera, the split check and what it means."""
        lines = []
        lm = rep.get("lens_model")
        if lm:
            kept = ", ".join(lm.get("kept") or []) or self.tr("none")
            lines.append(self.tr("Lens model '{0}': added parameter groups kept: {1}.")
                         .format(lm.get("model", ""), kept))
            for g in lm.get("groups") or []:
                reason = {"significant": self.tr("significant"),
                          "not significant": self.tr("not significant"),
                          "too correlated": self.tr("too correlated")}.get(g.get("reason"),
                                                                          g.get("reason"))
                lines.append(self.tr("  {0}: {1} (F = {2}, p = {3}, largest correlation {4})")
                             .format(g.get("group"), reason, _px(g.get("F"), 1),
                                     "%.2g" % g["p"] if g.get("p") is not None else "—",
                                     _px(g.get("max_correlation"), 3)))
        free = rep.get("lens_model", {}).get("estimated") if lm else None
        if free is None:
            free = sorted({r.param for r in rep.interior if r.free})
        lines.append(self.tr("Estimated: {0}").format(", ".join(free) or self.tr("none")))
        for p in rep.get("residual_pattern") or []:
            if p.get("flagged_cells"):
                lines.append(self.tr("Camera {0}: a systematic pattern of {1} px remains in "
                                     "{2} image cell(s).").format(
                    p["camera"], _px(p.get("largest_px"), 3), p["flagged_cells"]))
            else:
                lines.append(self.tr("Camera {0}: no systematic residual pattern.")
                             .format(p["camera"]))
            rho = p.get("neighbour_rho")
            if rho is not None:
                lines.append(self.tr("  residuals of neighbouring targets: correlation {0}")
                             .format("%.2f" % rho))
        sc = rep.get("split_check")
        if sc:
            lines.append(self.tr(
                "External precision check (split by {0}): the two independent parts agree on "
                "{1} targets to {2} times their stated σ (X {3}, Y {4}, Z {5}). About 1: the "
                "stated precision holds; above it, the stated σ is optimistic by about that "
                "factor.").format(sc["key"], sc["common_targets"], "%.2f" % sc["ratio"],
                                   "%.2f" % sc["ratio_X"], "%.2f" % sc["ratio_Y"],
                                   "%.2f" % sc["ratio_Z"]))
        else:
            lines.append(self.tr("No split check in this run (adjust with --split-check "
                                 "camera, series or station to measure the external "
                                 "precision)."))
        return lines

    def _fill_lens(self, rep):
        self.lens_label.setText("\n".join(self._lens_lines(rep)))
        self.patterns = list(rep.get("residual_pattern") or [])
        self.pattern_camera.clear()
        for p in self.patterns:
            self.pattern_camera.addItem(str(p["camera"]))
        self.pattern_camera.setVisible(len(self.patterns) > 1)
        self.pattern_plot.show_pattern(self.patterns[0] if self.patterns else None)

    def _pattern_chosen(self, index):
        if 0 <= index < len(self.patterns):
            self.pattern_plot.show_pattern(self.patterns[index])

    def _fill_warnings(self, rep):
        self.warning_list.clear()
        for w in rep.warnings:
            item = QListWidgetItem(localize(w))
            item.setToolTip(str(w))             # the engine's own wording
            self.warning_list.addItem(item)
        if not rep.warnings:
            item = QListWidgetItem(self.tr("No warnings."))
            f = QFont(item.font())
            f.setItalic(True)
            item.setFont(f)
            self.warning_list.addItem(item)

    # --- interaction --------------------------------------------------------------------
    def _photo_selected(self):
        rows = self.photo_table.selectionModel().selectedRows()
        if not rows or self.report is None:
            return
        photo = self.photo_table.item(rows[0].row(), 0).text()
        self.show_plot(photo)

    def show_plot(self, photo):
        rep = self.report
        plot = residual_plot(rep, photo)
        row = next((p for p in rep.photos if p.photo == photo), None)
        title = photo
        if row is not None:
            title = self.tr("{0}: RMS {1} px").format(photo, _px(row.rms_px))
        self.plot.show_plot(plot, title)

    def _photo_clicked(self, row, _col):
        item = self.photo_table.item(row, 0)
        if item is not None:
            self.open_photo(item.text(), None)

    def _residual_clicked(self, table, row):
        item = table.item(row, 0)
        if item is not None:
            photo, target = item.data(KEY_ROLE)
            self.open_photo(photo, target)

    def open_photo(self, photo, target=None):
        """Open (or reuse) the photo view on ``photo``, centred on ``target``."""
        self.photoRequested.emit(photo, target or "")
        view = self.view
        if view is not None and getattr(view, "store", None) is not None and \
                hasattr(view, "show_photo"):
            if getattr(view, "photo", None) != photo:
                view.show_photo(photo)
        else:
            view = self.view = self._opener()(self.store_path, self.epoch, photo)
        if view is not None and target:
            view.select_target(target, centre=True)
        return view

    def _opener(self):
        if self.opener is not None:
            return self.opener
        from qgis.utils import iface

        from .photo_view import open_photo_view
        return lambda path, epoch, photo: open_photo_view(iface, path, epoch, photo)


def open_results_panel(iface, store_path, epoch, run_id=None, opener=None, beside=None):
    """The results panel docked in QGIS's main window (as a tab beside the
    dock ``beside`` when given, so both keep the window's height; raised);
    returns the panel (its dock is ``panel.dock``).  The panel scrolls in its
    dock, so that it never makes the main window taller than the screen."""
    from qgis.gui import QgsDockWidget
    panel = ResultsPanel(store_path, epoch, run_id, opener)
    dock = QgsDockWidget(panel.windowTitle(), iface.mainWindow())
    dock.setObjectName("RockPhotoResults")
    from qgis.PyQt.QtWidgets import QScrollArea
    scroll = QScrollArea()
    scroll.setWidgetResizable(True)
    scroll.setFrameShape(QScrollArea.NoFrame)
    scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)   # it fits the dock's width
    scroll.setWidget(panel)
    dock.setWidget(scroll)
    panel.dock = dock

    def closed():
        iface.removeDockWidget(dock)
        dock.deleteLater()

    dock.closed.connect(closed)
    iface.addDockWidget(Qt.RightDockWidgetArea, dock)
    main = iface.mainWindow()
    if beside is not None and hasattr(main, "tabifyDockWidget") and \
            main.dockWidgetArea(beside) != Qt.NoDockWidgetArea and not beside.isFloating():
        main.tabifyDockWidget(beside, dock)
    dock.show()
    dock.raise_()
    return panel
