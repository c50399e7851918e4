"""The adjustment runs of an epoch, as the dock lists them (issue 17.1): run,
local time, σ0, datum, scale, rejected observations; a double click (or the
dock's *Results…*) opens the run in the results panel."""
from qgis.PyQt.QtCore import QCoreApplication, Qt, pyqtSignal
from qgis.PyQt.QtWidgets import QAbstractItemView, QHeaderView, QTableWidget, QTableWidgetItem

from rockphoto_plugin.app.run_report import format_created, format_number, run_rows

#: rows shown without scrolling (the table never grows the dock beyond them)
VISIBLE_ROWS = 3


def datum_label(datum):
    """The datum of a run in the user's language."""
    labels = {
        "inner-points": QCoreApplication.translate("RunList", "inner (datum targets)"),
        "inner-all": QCoreApplication.translate("RunList", "inner (all targets)"),
        "control": QCoreApplication.translate("RunList", "control points"),
    }
    return labels.get(datum, datum or "—")


class RunList(QTableWidget):
    """The runs of one epoch, newest first; ``runOpened(run_id)`` on a double
    click."""
    runOpened = pyqtSignal(int)

    def __init__(self, parent=None):
        super().__init__(0, 6, parent)
        self.setHorizontalHeaderLabels([self.tr("Run"), self.tr("Time"), self.tr("σ0"),
                                        self.tr("Datum"), self.tr("Scale"),
                                        self.tr("Rejected")])
        self.verticalHeader().setVisible(False)
        self.verticalHeader().setDefaultSectionSize(self.fontMetrics().height() + 6)
        self.setEditTriggers(QAbstractItemView.NoEditTriggers)
        self.setSelectionBehavior(QAbstractItemView.SelectRows)
        self.setSelectionMode(QAbstractItemView.SingleSelection)
        self.setHorizontalScrollMode(QAbstractItemView.ScrollPerPixel)
        hh = self.horizontalHeader()
        hh.setSectionResizeMode(QHeaderView.ResizeToContents)
        hh.setStretchLastSection(True)
        self.setToolTip(self.tr("Double-click a run to open it in the results panel"))
        self.cellDoubleClicked.connect(lambda r, _c: self._opened(r))
        h = (hh.sizeHint().height() + VISIBLE_ROWS * self.verticalHeader().defaultSectionSize()
             + 2 * self.frameWidth() + self.horizontalScrollBar().sizeHint().height())
        self.setFixedHeight(h)

    def fill(self, runs):
        """Show ``store.runs(epoch)`` (an empty list clears it); the newest run
        is selected."""
        self.setRowCount(0)
        for row in run_rows(runs):
            r = self.rowCount()
            self.insertRow(r)
            scale = self.tr("defined") if row.scale_defined else self.tr("arbitrary")
            cells = [str(row.run_id), format_created(row.created),
                     format_number(row.sigma0, 3), datum_label(row.datum), scale,
                     str(row.rejected)]
            for k, text in enumerate(cells):
                item = QTableWidgetItem(text)
                item.setData(Qt.UserRole, row.run_id)
                if k in (0, 2, 5):
                    item.setTextAlignment(int(Qt.AlignRight | Qt.AlignVCenter))
                if k == 4 and not row.scale_defined:
                    item.setToolTip(self.tr("No scale bar or control point: lengths are in "
                                            "an arbitrary unit"))
                self.setItem(r, k, item)
        if self.rowCount():
            self.selectRow(0)

    def selected_run(self):
        """The selected run's id (None when there is none)."""
        rows = self.selectionModel().selectedRows()
        item = self.item(rows[0].row(), 0) if rows else None
        return item.data(Qt.UserRole) if item is not None else None

    def _opened(self, row):
        item = self.item(row, 0)
        if item is not None:
            self.runOpened.emit(item.data(Qt.UserRole))
