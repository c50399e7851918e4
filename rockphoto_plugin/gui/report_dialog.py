"""The dock's *Report…* (issue 18): a dialog for the epochs, language,
paper, template and output file; the report's content is gathered in a
QgsTask (progress, cancel), then the layout is assembled on the UI thread
and either exported to the PDF (which is then opened) or opened in the
layout designer (*Open as layout*)."""
import os

from qgis.core import Qgis, QgsProject, QgsSettings
from qgis.gui import QgsFileWidget
from qgis.PyQt.QtCore import Qt, QUrl
from qgis.PyQt.QtGui import QDesktopServices
from qgis.PyQt.QtWidgets import (QComboBox, QDialog, QDialogButtonBox, QFormLayout, QLabel,
                                 QLineEdit, QListWidget, QListWidgetItem)

from rockphoto_plugin.report.texts import LANGUAGES, default_language

PREFIX = "rockphoto/report_"


class ReportDialog(QDialog):
    """Collects a :class:`report.job.ReportRequest` of a site."""

    def __init__(self, site_path, epochs, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Client report"))
        self.site_path = site_path
        self.mode = "pdf"
        s = QgsSettings()
        form = QFormLayout(self)
        self.epoch_list = QListWidget()
        for k, (name, label) in enumerate(epochs):
            item = QListWidgetItem(label)
            item.setData(Qt.UserRole, name)
            item.setFlags(item.flags() | Qt.ItemIsUserCheckable)
            item.setCheckState(Qt.Checked if k in (0, len(epochs) - 1) else Qt.Unchecked)
            self.epoch_list.addItem(item)
        self.epoch_list.setMaximumHeight(120)
        self.epoch_list.itemChanged.connect(self._check)
        form.addRow(self.tr("Epochs (the first checked is the reference):"), self.epoch_list)
        self.language = QComboBox()
        self.language.addItem(self.tr("Japanese"), "ja")
        self.language.addItem(self.tr("English"), "en")
        self.language.setCurrentIndex(LANGUAGES.index(default_language()))
        form.addRow(self.tr("Language:"), self.language)
        self.paper = QComboBox()
        self.paper.addItem(self.tr("A4 portrait"), "a4")
        self.paper.addItem(self.tr("A3 landscape"), "a3")
        form.addRow(self.tr("Paper:"), self.paper)
        self.template = QgsFileWidget()
        self.template.setFilter(self.tr("Print layout templates (*.qpt)"))
        self.template.setFilePath(str(s.value(PREFIX + "template", "") or ""))
        self.template.fileChanged.connect(self._check)
        form.addRow(self.tr("Template of your own (optional):"), self.template)
        self.client = QLineEdit(str(s.value(PREFIX + "client", "") or ""))
        form.addRow(self.tr("Client:"), self.client)
        self.surveyor = QLineEdit(str(s.value(PREFIX + "surveyor", "") or ""))
        form.addRow(self.tr("Surveyor:"), self.surveyor)
        self.output = QgsFileWidget()
        self.output.setStorageMode(QgsFileWidget.SaveFile)
        self.output.setFilter("PDF (*.pdf)")
        self.output.setFilePath(default_report_path(site_path))
        self.output.fileChanged.connect(self._check)
        form.addRow(self.tr("PDF:"), self.output)
        self.problem = QLabel()
        self.problem.setStyleSheet("color: #b00020")
        self.problem.setWordWrap(True)
        form.addRow(self.problem)
        self.buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        self.buttons.button(QDialogButtonBox.Ok).setText(self.tr("Write PDF"))
        self.layout_button = self.buttons.addButton(self.tr("Open as layout"),
                                                    QDialogButtonBox.ActionRole)
        self.layout_button.clicked.connect(self._as_layout)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        self._check()

    def _as_layout(self):
        self.mode = "layout"
        self.accept()

    def epochs(self):
        return [self.epoch_list.item(k).data(Qt.UserRole) for k in range(self.epoch_list.count())
                if self.epoch_list.item(k).checkState() == Qt.Checked]

    def _check(self, *_):
        problem = ""
        if not self.epochs():
            problem = self.tr("Check at least one epoch.")
        elif not self.output.filePath().strip():
            problem = self.tr("Choose the PDF to write.")
        elif self.template.filePath() and not os.path.isfile(self.template.filePath()):
            problem = self.tr("The template file does not exist.")
        self.problem.setText(problem)
        ok = not problem
        self.buttons.button(QDialogButtonBox.Ok).setEnabled(ok)
        self.layout_button.setEnabled(ok)

    def request(self):
        from rockphoto_plugin.report.job import ReportRequest
        out = self.output.filePath().strip()
        if not out.lower().endswith(".pdf"):
            out += ".pdf"
        s = QgsSettings()
        s.setValue(PREFIX + "template", self.template.filePath())
        s.setValue(PREFIX + "client", self.client.text())
        s.setValue(PREFIX + "surveyor", self.surveyor.text())
        return ReportRequest(out, self.site_path, self.epochs(), lang=self.language.currentData(),
                             paper=self.paper.currentData(),
                             template=self.template.filePath() or None,
                             client=self.client.text().strip(),
                             surveyor=self.surveyor.text().strip())


def default_report_path(site_path):
    """Beside the site file; for a site in a database, in the home folder
    under the site's key."""
    from rockphoto_plugin.app.site_names import is_postgres_name, site_key
    if is_postgres_name(site_path):
        return os.path.join(os.path.expanduser("~"), (site_key(site_path) or "site")
                            + "_report.pdf")
    return os.path.splitext(site_path)[0] + "_report.pdf"


def open_pdf(path):
    """Open the written PDF in the desktop's viewer (tests replace this)."""
    QDesktopServices.openUrl(QUrl.fromLocalFile(path))


def start_report(dock, request=None, mode="pdf"):
    """Ask (unless ``request`` is given), then run the report of the dock's
    site: the content in a task, the layout and the PDF when it is done."""
    from rockphoto_plugin.report.job import check_request, gather
    if dock.store is None:
        return None
    epochs = dock.adjusted_epochs()
    if not epochs:
        dock.show_message(dock.tr("The report needs an adjusted epoch: adjust one first."),
                          Qgis.MessageLevel.Warning)
        return None
    if request is None:
        dlg = ReportDialog(dock.store.path, [(name, "   ".join(t for t in (
            name, date[:10]) if t)) for name, date in epochs], dock)
        dock.report_dialog = dlg
        if dlg.exec_() != QDialog.Accepted:
            return None
        request, mode = dlg.request(), dlg.mode
    try:
        check_request(request)
    except ValueError as exc:
        dock._error(exc)
        return None

    def done(content):
        _finish(dock, request, content, mode)
    return dock._start(gather, request, done, dock.tr("Writing the report"))


def _finish(dock, request, content, mode):
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.report.job import open_as_layout, write_pdf

    from .engine_messages import localize
    try:
        if mode == "layout":
            layout = open_as_layout(request, content, QgsProject.instance())
            if dock.iface is not None:
                dock.iface.openLayoutDesigner(layout)
            dock.show_message(dock.tr("Report opened as the layout '{0}'.").format(
                layout.name()), Qgis.MessageLevel.Success)
            return
        pages = write_pdf(request, content)
    except InputError as exc:
        dock.show_message(localize(exc), Qgis.MessageLevel.Critical)
        return
    dock.show_message(dock.tr("Report written: {0} ({1} pages).").format(request.out, pages),
                      Qgis.MessageLevel.Success)
    open_pdf(request.out)
