"""Write the report's print-layout templates ``resources/report_a4.qpt``
(A4 portrait) and ``resources/report_a3.qpt`` (A3 landscape): three pages of
items found by their id (see ``rockphoto_plugin/report/layout.py``).  Run
under /usr/bin/python3 with QGIS; the .qpt files are kept in git, and a user
may save their own from the layout designer."""
import os
import sys

from qgis.core import (QgsApplication, QgsLayoutFrame, QgsLayoutItemLabel,
                       QgsLayoutItemLegend, QgsLayoutItemManualTable, QgsLayoutItemMap,
                       QgsLayoutItemPage, QgsLayoutItemPicture, QgsLayoutItemScaleBar,
                       QgsLayoutPoint, QgsLayoutSize, QgsPrintLayout, QgsProject,
                       QgsReadWriteContext, QgsRectangle)
from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtGui import QFont

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

#: page -> [(id, kind, x, y, width, height)] in mm
A4 = [
    [("title", "label20", 15, 15, 180, 14), ("title_block", "table", 15, 34, 180, 66),
     ("signatures", "table", 125, 104, 70, 27), ("summary", "label", 15, 136, 180, 138),
     ("footer", "footer", 15, 284, 180, 6)],
    [("heading_maps", "label12", 15, 15, 180, 8), ("map_face", "map", 15, 25, 180, 190),
     ("legend_face", "legend", 15, 219, 180, 60)],
    [("heading_plan", "label12", 15, 15, 180, 8), ("map_plan", "map", 15, 25, 180, 190),
     ("legend_plan", "legend", 15, 219, 180, 60), ("north_arrow", "picture", 180, 28, 12, 15),
     ("scalebar_plan", "scalebar", 18, 202, 60, 10)],
    [("heading_plots", "label12", 15, 15, 180, 8), ("plot_series", "picture", 15, 25, 180, 82),
     ("plot_inverse_velocity", "picture", 15, 110, 180, 66),
     ("plot_vectors", "picture", 15, 179, 180, 98)],
]
A3 = [
    [("title", "label20", 15, 15, 390, 16), ("title_block", "table", 15, 38, 190, 66),
     ("signatures", "table", 15, 112, 80, 27), ("summary", "label", 215, 38, 190, 236),
     ("footer", "footer", 15, 284, 390, 6)],
    [("heading_maps", "label12", 15, 15, 390, 8), ("map_face", "map", 15, 25, 132, 252),
     ("legend_face", "legend", 150, 25, 56, 252), ("map_plan", "map", 212, 25, 132, 252),
     ("legend_plan", "legend", 347, 25, 58, 252), ("north_arrow", "picture", 329, 28, 12, 15),
     ("scalebar_plan", "scalebar", 215, 264, 70, 10)],
    [("heading_plots", "label12", 15, 15, 390, 8), ("plot_series", "picture", 15, 25, 195, 126),
     ("plot_inverse_velocity", "picture", 15, 155, 195, 122),
     ("plot_vectors", "picture", 215, 25, 190, 252)],
]


def _font(size, bold=False):
    f = QFont("DejaVu Sans")       # Japanese by fallback: see report/layout.py FONT
    f.setPointSizeF(size)
    f.setBold(bold)
    return f


def _item(layout, kind, item_id):
    if kind.startswith("label") or kind == "footer":
        it = QgsLayoutItemLabel(layout)
        size = {"label20": 20, "label12": 12, "footer": 7}.get(kind, 9.5)
        it.setFont(_font(size, kind in ("label20", "label12")))
        it.setText(item_id)
        if kind == "footer":
            it.setHAlign(Qt.AlignHCenter)
        return it
    if kind == "map":
        return QgsLayoutItemMap(layout)
    if kind == "legend":
        return QgsLayoutItemLegend(layout)
    if kind == "picture":
        return QgsLayoutItemPicture(layout)
    if kind == "scalebar":
        return QgsLayoutItemScaleBar(layout)
    raise ValueError(kind)


def make(pages, paper, orientation, path):
    layout = QgsPrintLayout(QgsProject.instance())
    layout.initializeDefaults()
    pc = layout.pageCollection()
    pc.page(0).setPageSize(paper, orientation)
    for _ in pages[1:]:
        p = QgsLayoutItemPage(layout)
        p.setPageSize(paper, orientation)
        pc.addPage(p)
    for k, items in enumerate(pages):
        for item_id, kind, x, y, w, h in items:
            if kind == "table":
                table = QgsLayoutItemManualTable.create(layout)
                layout.addMultiFrame(table)
                it = QgsLayoutFrame(layout, table)
                table.addFrame(it)
            else:
                it = _item(layout, kind, item_id)
                layout.addLayoutItem(it)
            it.setId(item_id)
            it.attemptResize(QgsLayoutSize(w, h))
            if kind == "map":
                it.zoomToExtent(QgsRectangle(0, 0, w, h))   # a map without an extent is NaN high
                it.setFrameEnabled(True)
            it.attemptMove(QgsLayoutPoint(x, y), page=k)
    layout.saveAsTemplate(path, QgsReadWriteContext())
    print("wrote", path)


def main():
    app = QgsApplication([], False)
    app.initQgis()
    make(A4, "A4", QgsLayoutItemPage.Portrait, os.path.join(ROOT, "resources", "report_a4.qpt"))
    make(A3, "A3", QgsLayoutItemPage.Landscape,
         os.path.join(ROOT, "resources", "report_a3.qpt"))
    app.exitQgis()
    return 0


if __name__ == "__main__":
    sys.exit(main())
