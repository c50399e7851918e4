"""The total-station check of a comparison in a dialog (issue 17.9): a table
like the seed's Table 5.2.2 (per point ΔE ΔN ΔH and 3D in mm, RMS, outliers
in red), shaped by :mod:`rockphoto_plugin.app.ts_check_table`."""
from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtGui import QBrush, QColor, QFont
from qgis.PyQt.QtWidgets import (QAbstractItemView, QDialog, QDialogButtonBox, QHeaderView,
                                 QLabel, QTableWidget, QTableWidgetItem, QVBoxLayout)

BAD = QColor(192, 32, 32)


class TsCheckDialog(QDialog):
    """The check points of one comparison."""

    def __init__(self, table, title="", parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Total-station check") + (" — " + title if title else ""))
        self.resize(560, 420)
        lay = QVBoxLayout(self)
        n_out = len(table.outliers)
        self.summary = QLabel(self.tr(
            "{n} check point(s); RMS of the 3D difference {rms} mm; {k} outlier(s){names}")
            .format(n=len(table.rows), rms=table.rms_cells()[3], k=n_out,
                    names=(": " + ", ".join(table.outliers)) if n_out else ""))
        self.summary.setWordWrap(True)
        lay.addWidget(self.summary)
        heads = [self.tr("Point"), self.tr("ΔE (mm)"), self.tr("ΔN (mm)"), self.tr("ΔH (mm)"),
                 self.tr("3D (mm)"), self.tr("σ (mm)"), self.tr("Outlier")]
        self.table = QTableWidget(len(table.rows) + 1, len(heads))
        self.table.setHorizontalHeaderLabels(heads)
        self.table.verticalHeader().setVisible(False)
        self.table.setEditTriggers(QAbstractItemView.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectRows)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        for r, row in enumerate(table.rows):
            cells = table.cells(row) + [self.tr("yes") if row.outlier else ""]
            for k, text in enumerate(cells):
                item = QTableWidgetItem(text)
                if 0 < k < 6:
                    item.setTextAlignment(int(Qt.AlignRight | Qt.AlignVCenter))
                if row.outlier:
                    item.setForeground(QBrush(BAD))
                self.table.setItem(r, k, item)
        last = len(table.rows)
        bold = QFont(self.font())
        bold.setBold(True)
        for k, text in enumerate([self.tr("RMS")] + table.rms_cells()):
            item = QTableWidgetItem(text)
            item.setFont(bold)
            if k:
                item.setTextAlignment(int(Qt.AlignRight | Qt.AlignVCenter))
            self.table.setItem(last, k, item)
        lay.addWidget(self.table, 1)
        note = QLabel(self.tr("Differences total station − photogrammetry after the "
                              "georeferencing (east, north, height); an outlier differs by "
                              "more than 3 σ."))
        note.setWordWrap(True)
        lay.addWidget(note)
        buttons = QDialogButtonBox(QDialogButtonBox.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
