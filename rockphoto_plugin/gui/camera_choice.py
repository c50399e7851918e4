"""The camera for photos whose EXIF gives none (issue 17.4): pick one of the
site's cameras, or create one (the dock's camera table), then the photos are
added with it."""
import os

from qgis.PyQt.QtWidgets import (QComboBox, QDialog, QDialogButtonBox, QHBoxLayout, QLabel,
                                 QPushButton, QVBoxLayout)


class CameraChoiceDialog(QDialog):
    """``cameras()`` gives the names to choose from (re-read after
    ``create()``, which edits the site's cameras and returns their names or
    None); ``camera()`` is the one chosen."""

    def __init__(self, paths, cameras, create=None, parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Camera of the photos"))
        self.setMinimumWidth(420)
        self._create = create
        lay = QVBoxLayout(self)
        names = [os.path.basename(p) for p in paths]
        shown = ", ".join(names[:5]) + (" " + self.tr("… and {n} more").format(
            n=len(names) - 5) if len(names) > 5 else "")
        text = QLabel(self.tr("{n} photo(s) have no camera in their EXIF (no focal length or "
                              "pixel size): {names}.\nChoose the camera they were taken with, "
                              "or create it.").format(n=len(names), names=shown))
        text.setWordWrap(True)
        text.setToolTip("\n".join(paths))
        lay.addWidget(text)
        row = QHBoxLayout()
        self.combo = QComboBox()
        self.combo.addItems(cameras)
        self.new_button = QPushButton(self.tr("New camera…"))
        self.new_button.clicked.connect(self.create)
        self.new_button.setEnabled(create is not None)
        row.addWidget(QLabel(self.tr("Camera:")))
        row.addWidget(self.combo, 1)
        row.addWidget(self.new_button)
        lay.addLayout(row)
        self.buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        self.buttons.button(QDialogButtonBox.Ok).setText(self.tr("Add the photos"))
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        lay.addWidget(self.buttons)
        self._check()

    def _check(self):
        self.buttons.button(QDialogButtonBox.Ok).setEnabled(self.combo.count() > 0)

    def create(self):
        """Edit the site's cameras; the newest one is chosen."""
        if self._create is None:
            return None
        before = {self.combo.itemText(k) for k in range(self.combo.count())}
        names = self._create()
        if names is None:
            return None
        self.combo.clear()
        self.combo.addItems(names)
        new = [n for n in names if n not in before]
        if new:
            self.combo.setCurrentText(new[-1])
        self._check()
        return names

    def camera(self):
        return self.combo.currentText() or None
