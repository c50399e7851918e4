"""A layout that puts its widgets in a row and wraps them onto the next row
when the row is too narrow (Qt's "Flow Layout" example, which Qt itself does
not ship): the dock's and the results panel's button rows fit the ~300 px of
QGIS's default docks at 1366×768 in any language, without a horizontal
scroll bar (issue 17)."""
from qgis.PyQt.QtCore import QPoint, QRect, QSize, Qt
from qgis.PyQt.QtWidgets import QLayout, QSizePolicy


class FlowLayout(QLayout):
    """Widgets left to right, wrapped; ``right_aligned`` widgets are pushed to
    the row's right end (as after a stretch in a QHBoxLayout)."""

    def __init__(self, parent=None, spacing=6):
        super().__init__(parent)
        self._items = []
        self._right = set()
        self.setContentsMargins(0, 0, 0, 0)
        self._spacing = spacing

    def addWidget(self, widget, right_aligned=False):  # noqa: N802 - Qt API
        super().addWidget(widget)
        if right_aligned:
            self._right.add(id(widget))

    def addItem(self, item):  # noqa: N802 - Qt API
        self._items.append(item)

    def count(self):
        return len(self._items)

    def itemAt(self, index):  # noqa: N802 - Qt API
        return self._items[index] if 0 <= index < len(self._items) else None

    def takeAt(self, index):  # noqa: N802 - Qt API
        return self._items.pop(index) if 0 <= index < len(self._items) else None

    def expandingDirections(self):  # noqa: N802 - Qt API
        return Qt.Orientations(Qt.Orientation(0))

    def hasHeightForWidth(self):  # noqa: N802 - Qt API
        return True

    def heightForWidth(self, width):  # noqa: N802 - Qt API
        return self._do_layout(QRect(0, 0, width, 0), apply=False)

    def setGeometry(self, rect):  # noqa: N802 - Qt API
        super().setGeometry(rect)
        self._do_layout(rect, apply=True)

    def sizeHint(self):  # noqa: N802 - Qt API
        """One row of everything (what the layout would like)."""
        w = h = 0
        for item in self._visible():
            hint = item.sizeHint()
            w += hint.width() + (self._spacing if w else 0)
            h = max(h, hint.height())
        m = self.contentsMargins()
        return QSize(w + m.left() + m.right(), h + m.top() + m.bottom())

    def minimumSize(self):  # noqa: N802 - Qt API
        """The widest single widget: everything else wraps."""
        size = QSize()
        for item in self._visible():
            size = size.expandedTo(item.minimumSize()).expandedTo(
                QSize(item.sizeHint().width(), item.minimumSize().height()))
        m = self.contentsMargins()
        return size + QSize(m.left() + m.right(), m.top() + m.bottom())

    def _visible(self):
        return [i for i in self._items if i.widget() is None or not i.widget().isHidden()]

    def _gap(self, item, horizontal):
        if self._spacing >= 0:
            return self._spacing
        w = item.widget()
        style = w.style() if w is not None else None
        if style is None:
            return 6
        orient = Qt.Horizontal if horizontal else Qt.Vertical
        return style.layoutSpacing(QSizePolicy.PushButton, QSizePolicy.PushButton, orient)

    def _rows(self, width):
        rows, row, used = [], [], 0
        for item in self._visible():
            w = item.sizeHint().width()
            gap = self._gap(item, True) if row else 0
            if row and used + gap + w > width:
                rows.append(row)
                row, used, gap = [], 0, 0
            row.append(item)
            used += gap + w
        if row:
            rows.append(row)
        return rows

    def _do_layout(self, rect, apply):
        m = self.contentsMargins()
        area = rect.adjusted(m.left(), m.top(), -m.right(), -m.bottom())
        y = area.y()
        rows = self._rows(area.width())
        for k, row in enumerate(rows):
            height = max(i.sizeHint().height() for i in row)
            if apply:
                left = [i for i in row if id(i.widget()) not in self._right]
                right = [i for i in row if id(i.widget()) in self._right]
                x = area.x()
                for item in left:
                    w = min(item.sizeHint().width(), area.width())
                    item.setGeometry(QRect(QPoint(x, y), QSize(w, height)))
                    x += w + self._gap(item, True)
                x = area.right() + 1
                for item in reversed(right):
                    w = min(item.sizeHint().width(), area.width())
                    x -= w
                    item.setGeometry(QRect(QPoint(x, y), QSize(w, height)))
                    x -= self._gap(item, True)
            y += height + (self._gap(row[0], False) if k < len(rows) - 1 else 0)
        return y - rect.y() + m.bottom()

