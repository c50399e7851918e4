"""The client report as a QGIS print layout (issue 18).

A ``.qpt`` template (``resources/report_a4.qpt``, ``report_a3.qpt`` or the
user's) gives three pages whose items are found by their id: the cover
(``title``, ``title_block``, ``signatures``, ``summary``), the maps
(``map_face``, ``legend_face``, ``map_plan``, ``legend_plan``,
``north_arrow``, ``scalebar_plan``) and the plots (``plot_series``,
``plot_inverse_velocity``, ``plot_vectors``); ``footer`` (on the cover) is
repeated on every page.  A user's template may move, resize or drop any of
them but ``title`` and ``footer``.  The tables (seed Tables 5.2.1, 5.2.2,
the displacements, the alerts), the method and quality notes and the
appendix flow over pages inserted between and after the template's, each
long table continued with its header repeated.  A section without data is
left out with its page.
"""
import os
import re

from qgis.core import (QgsLayoutExporter, QgsLayoutFrame, QgsLayoutItem, QgsLayoutItemLabel,
                       QgsLayoutItemManualTable, QgsLayoutItemPage, QgsLayoutItemPicture,
                       QgsLayoutMultiFrame, QgsLayoutPoint, QgsLayoutSize, QgsLayoutTable,
                       QgsLayoutTableColumn, QgsLayoutUtils, QgsLegendStyle, QgsPrintLayout,
                       QgsReadWriteContext, QgsRectangle, QgsRenderContext, QgsTableCell,
                       QgsTextFormat, QgsUnitTypes, QgsVectorLayer)
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP, Qt
from qgis.PyQt.QtGui import QColor, QFont
from qgis.PyQt.QtXml import QDomDocument

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message
from rockphoto_plugin.paths import resource

#: Latin text and digits in DejaVu Sans, Japanese by Qt's font fallback (Noto Sans CJK JP,
#: fonts-noto-cjk): labels set in Noto Sans CJK JP itself lose their digits in the PDF's
#: text layer (pdftotext reads "epoch_ /" for "epoch_01 1 / 7"), though they look right
FONT = "DejaVu Sans"
MARGIN_MM = 15.0
REQUIRED_ITEMS = ("title", "footer")
COVER_ITEMS = ("title", "title_block", "signatures", "summary")
MAP_ITEMS = ("map_face", "legend_face", "map_plan", "legend_plan", "north_arrow",
             "scalebar_plan", "heading_maps", "heading_plan")
PLOT_ITEMS = ("plot_series", "plot_inverse_velocity", "plot_vectors", "heading_plots")
TEMPLATES = {"a4": "report_a4.qpt", "a3": "report_a3.qpt"}


def template_path(paper="a4", user_template=None):
    if user_template:
        return user_template
    if paper not in TEMPLATES:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "a4 or a3, not '{value}'"),
                                 value=paper), field="--paper")
    return resource(TEMPLATES[paper])


def font(size, bold=False):
    f = QFont(FONT)
    f.setPointSizeF(size)
    f.setBold(bold)
    return f


def text_format(size, bold=False, colour="#000000"):
    tf = QgsTextFormat()
    tf.setFont(font(size, bold))
    tf.setSize(size)
    tf.setSizeUnit(QgsUnitTypes.RenderPoints)
    tf.setColor(QColor(colour))
    return tf


_TOKEN = re.compile(r"[A-Za-z0-9.,:;()\[\]%/+\-±×°µσ'=<>…_–—~]+ ?|\s|.", re.S)


def wrap_text(text, fnt, width_mm):
    """``text`` broken into lines no wider than ``width_mm`` (words kept
    whole; Japanese broken between any two characters)."""
    lines = []
    for para in str(text).split("\n"):
        line = ""
        for tok in _TOKEN.findall(para):
            trial = line + tok
            if line and QgsLayoutUtils.textWidthMM(fnt, trial.rstrip()) > width_mm:
                lines.append(line.rstrip())
                line = tok.lstrip()
            else:
                line = trial
        lines.append(line.rstrip())
    return lines


def load_template(layout, path):
    """Fill ``layout`` from a .qpt file; an unreadable template or one
    without the required items is one clear line."""
    try:
        with open(path, encoding="utf-8") as fh:
            xml = fh.read()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "cannot read the report template: {reason}"), reason=str(exc)),
                         path=path, field="template") from None
    doc = QDomDocument()
    ok = doc.setContent(xml)
    ok = ok[0] if isinstance(ok, tuple) else ok
    loaded = layout.loadFromTemplate(doc, QgsReadWriteContext()) if ok else ([], False)
    if not ok or not loaded[1] or layout.pageCollection().pageCount() == 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "not a QGIS print layout template (.qpt)")), path=path,
            field="template")
    missing = [i for i in REQUIRED_ITEMS if layout.itemById(i) is None]
    if missing:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the report template has no item with the id {ids}"),
            ids=", ".join(missing)), path=path, field="template")


class _Flow:
    """Places headings, paragraphs and tables down the pages, inserting pages
    where needed (``QgsLayoutPageCollection.insertPage`` moves the later
    pages' items along)."""

    def __init__(self, layout, page_index, top, bottom, left, width):
        self.layout = layout
        self.pages = layout.pageCollection()
        self.page = page_index
        self.top, self.bottom, self.left, self.width = top, bottom, left, width
        self.y = top
        self.ctx = QgsLayoutUtils.createRenderContextForLayout(layout, None)
        self.ctx.setFlag(QgsRenderContext.ApplyScalingWorkaroundForTextRendering, True)

    def new_page(self):
        size = self.pages.page(0).pageSize()
        page = QgsLayoutItemPage(self.layout)
        page.setPageSize(size)
        self.page += 1
        self.pages.insertPage(page, self.page)
        self.y = self.top

    def start_page(self):
        """Continue on a fresh page (unless this one is still empty)."""
        if self.y > self.top + 0.1:
            self.new_page()

    def room(self):
        return self.bottom - self.y

    def label(self, text, size=9.0, bold=False, gap=1.5, item_id="", keep=0.0):
        fnt = font(size, bold)
        lines = wrap_text(text, fnt, self.width - 1.0)
        line_h = QgsLayoutUtils.fontHeightMM(fnt) * 1.25
        height = line_h * len(lines) + 1.0
        if height + keep > self.room() and self.y > self.top + 0.1:
            self.new_page()
        lab = QgsLayoutItemLabel(self.layout)
        lab.setText("\n".join(lines))
        lab.setFont(fnt)
        lab.setMarginX(0)
        lab.setMarginY(0)
        if item_id:
            lab.setId(item_id)
        self.layout.addLayoutItem(lab)
        lab.attemptResize(QgsLayoutSize(self.width, height))
        lab.attemptMove(QgsLayoutPoint(self.left, self.y), page=self.page)
        self.y += height + gap
        return lab

    def heading(self, text, item_id=""):
        return self.label(text, 12.0, True, 2.0, item_id, keep=20.0)

    def subheading(self, text):
        return self.label(text, 9.5, True, 1.0, keep=15.0)

    def table(self, headers, rows, align=None, item_id="", widths=None, wrap=False):
        """A manual table over as many frames (pages) as it needs."""
        table = make_table(self.layout, headers, rows, align, widths, wrap=wrap)
        if item_id:
            table.setProperty("rockphoto_id", item_id)
        first, n = 0, len(rows)
        while first < n:
            k = min(table.rowsVisible(self.ctx, self.room(), first, True, False), n - first)
            if k < min(3, n - first) and self.y > self.top + 0.1:
                self.new_page()
                continue
            k = max(k, 1)
            h = self._height(table, first, k)
            frame = QgsLayoutFrame(self.layout, table)
            frame.attemptResize(QgsLayoutSize(self.width, h))
            frame.attemptMove(QgsLayoutPoint(self.left, self.y), page=self.page)
            if item_id:
                frame.setId(item_id if first == 0 else "%s_%d" % (item_id, len(table.frames())
                                                                  + 1))
            table.addFrame(frame)
            first += k
            self.y += h + 3.0
            if first < n:
                self.new_page()
        return table

    def _height(self, table, first, k):
        lo, hi = 0.0, max(self.room(), 1.0)
        for _ in range(18):
            mid = 0.5 * (lo + hi)
            if table.rowsVisible(self.ctx, mid, first, True, False) >= k:
                hi = mid
            else:
                lo = mid
        return hi + 1.0                   # the header's height is computed from its text


CELL_MARGIN_MM = 0.7
LINE_FACTOR = 1.05         # a cell's line height, times the font's height


def make_table(layout, headers, rows, align=None, widths=None, size=7.5, wrap=False):
    """A manual table whose every row has a preset height (text lines × line
    height + margins): the rows each frame shows are then the same when the
    layout is split into frames here and when QGIS draws it at the export's
    resolution (computed from the text, they were not: rows were lost at
    page breaks).  ``wrap``: texts of the columns with a width are broken
    into lines here (Japanese too, which has no spaces to break at)."""
    table = QgsLayoutItemManualTable.create(layout)
    layout.addMultiFrame(table)
    table.setContentTextFormat(text_format(size))
    table.setHeaderTextFormat(text_format(size, True))
    table.setCellMargin(CELL_MARGIN_MM)
    table.setGridStrokeWidth(0.15)
    table.setHeaderMode(QgsLayoutTable.AllFrames)
    table.setResizeMode(QgsLayoutMultiFrame.UseExistingFrames)
    table.setEmptyTableBehavior(QgsLayoutTable.HideTable)
    align = align or ["l"] * len(headers)
    fnt = font(size)
    line_h = QgsLayoutUtils.fontHeightMM(fnt) * LINE_FACTOR
    cells, heights = [], []
    for r in rows:
        line, n_lines = [], 1
        for k, v in enumerate(r):
            text = str(v)
            if wrap and widths and widths[k]:
                parts = wrap_text(text, fnt, widths[k] - 2 * CELL_MARGIN_MM - 0.5)
                text, n_lines = "\n".join(parts), max(n_lines, len(parts))
            c = QgsTableCell(text)
            if align[k] == "r":
                c.setHorizontalAlignment(Qt.AlignRight)
            line.append(c)
        cells.append(line)
        heights.append(n_lines * line_h + 2 * CELL_MARGIN_MM)
    table.setTableContents(cells)
    table.setRowHeights(heights)
    cols = []
    for k, h in enumerate(headers):
        col = QgsLayoutTableColumn(h)
        col.setHAlignment(Qt.AlignRight if align[k] == "r" else Qt.AlignLeft)
        cols.append(col)
    table.setHeaders(cols)
    table.setIncludeTableHeader(True)
    if widths:
        table.setColumnWidths([float(w) for w in widths])
    return table


def fill_table(layout, item_id, headers, rows, heights=None, size=8.0, widths=None):
    """Fill a template's manual table (found by the id of its first frame)."""
    frame = layout.itemById(item_id)
    if frame is None or not isinstance(frame, QgsLayoutFrame):
        return None
    table = frame.multiFrame()
    if not isinstance(table, QgsLayoutItemManualTable):
        return None
    table.setContentTextFormat(text_format(size))
    table.setHeaderTextFormat(text_format(size, True))
    table.setTableContents([[QgsTableCell(str(v)) for v in r] for r in rows])
    table.setIncludeTableHeader(bool(headers))
    if headers:
        table.setHeaders([QgsLayoutTableColumn(h) for h in headers])
    if widths:
        table.setColumnWidths(list(widths))
    if heights:
        table.setRowHeights(list(heights))
    return table


def _page_items(layout):
    """{page index: [items]} of the template's items (pages and frames' own
    multi-frames aside)."""
    out = {}
    for it in layout.items():
        if isinstance(it, QgsLayoutItem) and not isinstance(it, QgsLayoutItemPage) \
                and it.parentGroup() is None:
            out.setdefault(it.page(), []).append(it)
    return out


def _remove_page(layout, index):
    """Remove a page and every item on it."""
    for it in list(_page_items(layout).get(index, [])):
        if isinstance(it, QgsLayoutFrame) and it.multiFrame() is not None:
            layout.removeMultiFrame(it.multiFrame())
        else:
            layout.removeLayoutItem(it)
    pc = layout.pageCollection()
    pc.deletePage(index)


class ReportLayout:
    """Builds the layout of a :class:`app.report_content.ReportContent`."""

    def __init__(self, project, content, tr, template, layer_dir, feedback=None):
        self.project = project
        self.content = content
        self.tr = tr
        self.template = template
        self.layer_dir = layer_dir
        self.feedback = feedback
        self.layout = QgsPrintLayout(project)
        self.layers = {}

    # --- helpers ------------------------------------------------------------------------
    def t(self, text):
        return self.tr(text)

    def item(self, item_id):
        return self.layout.itemById(item_id)

    def drop(self, *ids):
        for i in ids:
            it = self.item(i)
            if it is not None:
                if isinstance(it, QgsLayoutFrame) and it.multiFrame() is not None:
                    self.layout.removeMultiFrame(it.multiFrame())
                else:
                    self.layout.removeLayoutItem(it)

    def _progress(self, fraction):
        if self.feedback is not None:
            self.feedback.progress(fraction)

    # --- build --------------------------------------------------------------------------
    def build(self):
        from . import sections
        lay = self.layout
        lay.initializeDefaults()
        load_template(lay, self.template)
        c = self.content
        name = self.t(QT_TRANSLATE_NOOP("RockPhotoReport", "Rock slope monitoring report"))
        lay.setName("%s — %s" % (name, c.site))
        pages = lay.pageCollection()
        page_h = pages.page(0).pageSize().height()
        page_w = pages.page(0).pageSize().width()
        footer = self.item("footer")
        bottom = footer.pagePositionWithUnits().y() - 4.0 if footer.page() == 0 else \
            page_h - MARGIN_MM
        left, width = MARGIN_MM, page_w - 2 * MARGIN_MM
        roles = self._page_roles(_page_items(lay))
        sections.cover(self)
        self._progress(0.75)
        # the template's pages that stay: the maps with a comparison's layers (the
        # plan with georeferencing), the plots with a series; the others go
        maps_ready = self._maps_ready()
        georef = maps_ready and self.content.crs is not None and \
            self.content.layers.layer("displacements") is not None
        wanted = {"maps": maps_ready, "plan": georef, "plots": c.compared}
        for idx in sorted(roles, reverse=True):
            if not wanted.get(roles[idx]):
                _remove_page(lay, idx)
                roles = {(p - 1 if p > idx else p): r for p, r in roles.items() if p != idx}
        if maps_ready:
            sections.maps(self)
        self._progress(0.8)
        # the tables after the maps (or the cover), the method and the appendix after
        # the plots (or the tables)
        after = max([p for p, r in roles.items() if r in ("maps", "plan")] or [0])
        plots_page = next((p for p, r in roles.items() if r == "plots"), None)
        flow = _Flow(lay, after, MARGIN_MM, bottom, left, width)
        flow.new_page()
        sections.tables(self, flow)
        if plots_page is not None:
            if plots_page > after:
                flow.page = plots_page + (flow.page - after)   # pages inserted before it
            sections.plots(self)
        flow.new_page()
        sections.method(self, flow)
        flow.start_page()
        sections.appendix(self, flow)
        self._drop_empty_pages()
        self._footers(footer)
        self._progress(0.85)
        return lay

    @staticmethod
    def _page_roles(items):
        """{template page index: "maps", "plan" or "plots"} (the cover is 0)."""
        roles = {}
        for p, its in items.items():
            ids = {i.id() for i in its}
            if p == 0:
                continue
            if ids & set(PLOT_ITEMS):
                roles[p] = "plots"
            elif "map_face" in ids:
                roles[p] = "maps"
            elif ids & set(MAP_ITEMS):
                roles[p] = "plan"
            else:
                roles[p] = "other"
        return roles

    def _drop_empty_pages(self):
        pc = self.layout.pageCollection()
        items = _page_items(self.layout)
        for idx in reversed(range(pc.pageCount())):
            if not [i for i in items.get(idx, []) if i.id() != "footer"] and idx != 0:
                pc.deletePage(idx)

    def _maps_ready(self):
        build = self.content.layers
        return build is not None and self.content.compared and \
            build.layer("face_displacements") is not None

    def _footers(self, footer):
        c = self.content
        text = "%s — %s %s    [%% @layout_page %%] / [%% @layout_numpages %%]" % (
            c.site, self.t(QT_TRANSLATE_NOOP("RockPhotoReport", "epoch")),
            c.latest.name or c.latest.label)
        footer.setText(text)
        if footer.font().family() in ("Noto Sans CJK JP", "Noto Sans CJK"):
            footer.setFont(font(footer.font().pointSizeF() or 7.0))
        pos = footer.pagePositionWithUnits()
        size = footer.sizeWithUnits()
        for k in range(1, self.layout.pageCollection().pageCount()):
            lab = QgsLayoutItemLabel(self.layout)
            lab.setText(text)
            lab.setFont(footer.font())
            lab.setHAlign(footer.hAlign())
            lab.setVAlign(footer.vAlign())
            lab.setMarginX(footer.marginX())
            lab.setMarginY(footer.marginY())
            lab.setId("footer_%d" % (k + 1))
            self.layout.addLayoutItem(lab)
            lab.attemptResize(size)
            lab.attemptMove(pos, page=k)

    # --- layers for the maps ------------------------------------------------------------
    def vector_layer(self, name, title=None):
        """A layer of the report's GeoPackage (written once: the latest
        epoch's displacements and strain, the reference's targets), with its
        default style."""
        path = os.path.join(self.layer_dir, "report_layers.gpkg")
        if not os.path.exists(path):
            self._write_layers(path)
        if self.content.layers.layer(name) is None:
            return None
        lyr = QgsVectorLayer("%s|layername=%s" % (path, name), title or name, "ogr")
        if not lyr.isValid():
            return None
        if self.tr.lang != "en":                 # the styles' legend labels are English
            from rockphoto_plugin.gui.monitoring_map import translate_legend
            translate_legend(lyr)
        self.project.addMapLayer(lyr, False)
        self.layers[name] = lyr
        return lyr

    def _write_layers(self, path):
        import dataclasses

        from rockphoto_plugin.app.gpkg_layers import write_layers
        latest, ref = self.content.latest.label, self.content.reference.label
        keep = {"displacements": ("epoch_to", latest), "strain": ("epoch_to", latest),
                "targets": ("epoch", ref), "ellipses": ("epoch", latest)}
        out = []
        for lyr in self.content.layers.layers:
            rule = keep.get(lyr.name[5:] if lyr.name.startswith("face_") else lyr.name)
            if rule is not None:
                lyr = dataclasses.replace(lyr, features=[
                    f for f in lyr.features if f[1].get(rule[0]) == rule[1]])
            out.append(lyr)
        write_layers(path, out)


def set_map(map_item, layers, crs=None, margin=0.08):
    layers = [lyr for lyr in layers if lyr is not None]
    map_item.setLayers(layers)
    map_item.setKeepLayerSet(True)
    if crs is not None:
        map_item.setCrs(crs)
    elif layers:
        map_item.setCrs(layers[0].crs())
    ext = QgsRectangle()
    ext.setMinimal()
    for lyr in layers:
        e = lyr.extent()
        if not e.isEmpty() or e.width() > 0 or e.height() > 0:
            ext.combineExtentWith(e)
    if ext.isFinite() and ext.width() > 0:
        ext = ext.buffered(margin * max(ext.width(), ext.height()))
        map_item.zoomToExtent(ext)
    map_item.setFrameEnabled(True)


def set_legend(legend, map_item, layers, title):
    """Fill a legend with ``layers``; one as wide as a page (A4) gets columns."""
    wide = legend.sizeWithUnits().width() > 100
    legend.setLinkedMap(map_item)
    legend.setAutoUpdateModel(False)
    root = legend.model().rootGroup()
    root.removeAllChildren()
    for lyr in layers:
        if lyr is not None:
            root.addLayer(lyr)
    legend.setTitle(title)
    legend.setSymbolWidth(6.0)
    legend.setSymbolHeight(3.5)
    legend.setSplitLayer(True)
    legend.setEqualColumnWidth(False)
    if wide:
        legend.setColumnCount(3)
    legend.setStyleFont(QgsLegendStyle.Title, font(8.5, True))
    legend.setStyleFont(QgsLegendStyle.Group, font(7.5, True))
    legend.setStyleFont(QgsLegendStyle.Subgroup, font(7.5, True))
    legend.setStyleFont(QgsLegendStyle.SymbolLabel, font(6.0))
    legend.adjustBoxSize()
    legend.refresh()


def set_north_arrow(item, map_item):
    from qgis.core import QgsApplication
    for base in QgsApplication.svgPaths():
        path = os.path.join(base, "arrows", "NorthArrow_02.svg")
        if os.path.isfile(path):
            item.setPicturePath(path)
            break
    item.setLinkedMap(map_item)
    item.setNorthMode(QgsLayoutItemPicture.GridNorth)


def set_scalebar(bar, map_item):
    bar.setLinkedMap(map_item)
    bar.setStyle("Single Box")
    bar.setUnits(QgsUnitTypes.DistanceMeters)
    bar.setUnitLabel("m")
    bar.setNumberOfSegmentsLeft(0)
    bar.setNumberOfSegments(2)
    bar.setTextFormat(text_format(7.0))
    bar.applyDefaultSize(QgsUnitTypes.DistanceMeters)
    bar.update()


def export_pdf(layout, path):
    """The layout as one PDF with its fonts embedded (text kept as text),
    written to a temporary file beside ``path`` and renamed: whole or not at
    all."""
    from rockphoto_plugin.core.outputs import atomic_path
    settings = QgsLayoutExporter.PdfExportSettings()
    settings.textRenderFormat = QgsRenderContext.TextFormatAlwaysText
    settings.forceVectorOutput = True
    settings.rasterizeWholeImage = False
    settings.dpi = 300
    with atomic_path(path) as tmp:
        os.remove(tmp)
        result = QgsLayoutExporter(layout).exportToPdf(tmp + ".pdf", settings)
        if result != QgsLayoutExporter.Success:
            if os.path.exists(tmp + ".pdf"):
                os.remove(tmp + ".pdf")
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "the PDF could not be written (QGIS export error {code})"),
                code=int(result)), path=path, field="--out")
        os.replace(tmp + ".pdf", tmp)


