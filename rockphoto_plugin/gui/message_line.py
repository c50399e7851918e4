"""A message that never grows its window (issue 17.2): the first line of a
message, elided to the width it has, the whole text in its tooltip and in a
*Details…* dialog when there is more than that line."""
import html

from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtWidgets import (QDialog, QDialogButtonBox, QHBoxLayout, QLabel,
                                 QPlainTextEdit, QSizePolicy, QToolButton, QVBoxLayout,
                                 QWidget)


class ElidedLabel(QLabel):
    """A one-line label showing as much of its text as fits ("…" at the end);
    ``text()`` is the whole text.  Its size hint does not depend on the text."""

    def __init__(self, parent=None):
        super().__init__(parent)
        self._full = ""
        self.setTextFormat(Qt.PlainText)
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)
        self.setMinimumWidth(20)

    def setText(self, text):  # noqa: N802 - Qt API
        self._full = str(text or "")
        self._elide()

    def text(self):
        return self._full

    def clear(self):
        self.setText("")

    def _elide(self):
        first = self._full.split("\n", 1)[0]
        if "\n" in self._full.strip():
            first += " …"
        shown = self.fontMetrics().elidedText(first, Qt.ElideRight, max(20, self.width() - 4))
        super().setText(shown)

    def resizeEvent(self, event):  # noqa: N802 - Qt API
        super().resizeEvent(event)
        self._elide()


class MessageLine(QWidget):
    """The dock's message: one elided line, the whole text as tooltip, and a
    *Details…* button (shown when the text is longer than the line) that
    opens the whole text in a dialog."""

    def __init__(self, parent=None):
        super().__init__(parent)
        lay = QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        self.label = ElidedLabel()
        self.label.setTextInteractionFlags(Qt.TextSelectableByMouse)
        self.details_button = QToolButton()
        self.details_button.setText(self.tr("Details…"))
        self.details_button.setToolTip(self.tr("The whole message"))
        self.details_button.clicked.connect(self.show_details)
        self.details_button.setVisible(False)
        lay.addWidget(self.label, 1)
        lay.addWidget(self.details_button)
        self.dialog = None
        self.setSizePolicy(QSizePolicy.Ignored, QSizePolicy.Fixed)

    def setText(self, text):  # noqa: N802 - Qt API
        text = str(text or "")
        self.label.setText(text)
        # a tooltip takes text that looks like HTML for HTML: names from files are not
        self.label.setToolTip("<qt>%s</qt>" % html.escape(text).replace("\n", "<br>")
                              if text else "")
        lines = text.strip().split("\n")
        fits = self.label.fontMetrics().horizontalAdvance(lines[0]) <= self.label.width()
        self.details_button.setVisible(len(lines) > 1 or not fits and bool(text))

    def text(self):
        return self.label.text()

    def textFormat(self):  # noqa: N802 - Qt API
        return self.label.textFormat()

    def clear(self):
        self.setText("")

    def setStyleSheet(self, sheet):  # noqa: N802 - Qt API
        self.label.setStyleSheet(sheet)

    def resizeEvent(self, event):  # noqa: N802 - Qt API
        super().resizeEvent(event)
        text = self.text()
        if text:
            fits = self.label.fontMetrics().horizontalAdvance(
                text.strip().split("\n")[0]) <= self.label.width()
            self.details_button.setVisible("\n" in text.strip() or not fits)

    def show_details(self):
        """The whole message in a dialog (non-modal; returns it)."""
        dlg = QDialog(self.window())
        dlg.setWindowTitle(self.tr("RockPhoto message"))
        dlg.setAttribute(Qt.WA_DeleteOnClose)
        dlg.resize(640, 320)
        lay = QVBoxLayout(dlg)
        view = QPlainTextEdit(self.text())
        view.setReadOnly(True)
        lay.addWidget(view)
        buttons = QDialogButtonBox(QDialogButtonBox.Close)
        buttons.rejected.connect(dlg.reject)
        lay.addWidget(buttons)
        dlg.text_view = view
        dlg.show()
        self.dialog = dlg
        return dlg
