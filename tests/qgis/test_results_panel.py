"""The results panel in a headless QGIS (issue 9): a run of the example
site shown as a surveyor reads it; sortable tables; a double-click on a
rejected observation opens its photo on the target; a site without a run
says so; the run's targets as a map layer."""
import os

import pytest
from qgis.PyQt.QtCore import Qt

from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.run_report import format_length
from rockphoto_plugin.app.site_store import create_site, import_project_files, open_site
from rockphoto_plugin.gui.result_layers import result_points_layer, scalebars_layer
from rockphoto_plugin.gui.results_panel import ResultsPanel

from rockphoto_qgis_helpers import REPO_ROOT, process_deferred_deletes

EXAMPLE = os.path.join(REPO_ROOT, "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                     "scalebars")]
EPOCH = "2026-10"


@pytest.fixture(scope="module")
def adjusted(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("site") / "site.gpkg")
    with create_site(path, "slope") as site:
        import_project_files(site, EPOCH, *FILES[:3], scalebars=FILES[3])
    out = adjust_epoch(AdjustEpochRequest(path, EPOCH))
    return path, out


class _View:
    def __init__(self, photo):
        self.photo = photo
        self.store = object()
        self.selected = []

    def show_photo(self, photo):
        self.photo = photo

    def select_target(self, target, centre=False):
        self.selected.append((self.photo, target, centre))


@pytest.fixture
def panel(adjusted):
    opened = []

    def opener(path, epoch, photo):
        opened.append((path, epoch, photo))
        return _View(photo)
    p = ResultsPanel(adjusted[0], EPOCH, opener=opener)
    p.opened = opened
    yield p
    p.close()
    p.deleteLater()
    process_deferred_deletes()


def _column(table, j):
    return [table.item(i, j).text() for i in range(table.rowCount())]


def test_summary_numbers(panel, adjusted):
    _, out = adjusted
    s = out.summary
    v = {k: lab.text() for k, lab in panel.values.items()}
    assert v["sigma0"].startswith("%.3f" % s["sigma0"]) and "px" in v["sigma0"]
    # each value keeps its unit on its line (a no-break space): the panel wraps between values
    assert v["sigma"].split("   ") == [format_length(s["sigma_" + a]).replace(" ", "\u00a0")
                                      for a in "XYZ"]
    assert v["sigma_xyz"] == format_length(s["sigma_XYZ"]) and v["sigma_xyz"].endswith(" mm")
    assert v["redundancy"] == str(s["redundancy"])
    assert "converged" in v["iterations"] and "NOT" not in v["iterations"]
    assert "inner (datum targets)" in v["datum"] and "60" in v["datum"]
    assert v["rejected"].startswith("3")
    assert panel.run_box.count() == 1 and panel.run_box.currentData() == out.run_id
    assert panel.warning_list.count() == len(s["warnings"])
    assert panel.tabs.tabText(panel.tabs.indexOf(panel.warning_list)).endswith("(2)")


def test_rejected_table_and_double_click(panel, adjusted):
    _, out = adjusted
    t = panel.rejected_table
    assert [(a, b) for a, b in zip(_column(t, 0), _column(t, 1))] == [
        (r["image"], r["target"]) for r in out.summary["rejected"]]
    assert _column(t, 5) == ["%.1f" % r["w"] for r in out.summary["rejected"]]
    t.cellDoubleClicked.emit(1, 0)
    assert panel.opened == [(adjusted[0], EPOCH, "IMG_010")]
    assert panel.view.selected == [("IMG_010", "T0021", True)]
    # a second double-click reuses the open view
    panel.worst_table.cellDoubleClicked.emit(0, 1)
    photo, target = panel.worst_table.item(0, 0).data(Qt.UserRole + 1)
    assert len(panel.opened) == 1 and panel.view.selected[-1] == (photo, target, True)


def test_tables_sort_by_number(panel):
    t = panel.photo_table
    assert t.rowCount() == 15 and t.isSortingEnabled()
    t.sortItems(3, Qt.AscendingOrder)
    rms = [float(x) for x in _column(t, 3)]
    assert rms == sorted(rms)
    t.sortItems(1, Qt.DescendingOrder)
    n = [int(x) for x in _column(t, 1)]
    assert n == sorted(n, reverse=True) and n[0] == 60
    worst = [float(x) for x in _column(panel.worst_table, 4)]
    assert worst == sorted(worst, reverse=True)


def test_camera_checks_and_plot(panel):
    params = _column(panel.interior_table, 1)
    assert params == ["c", "xp", "yp", "k1", "k2", "k3", "p1", "p2", "b1", "b2"]
    assert _column(panel.interior_table, 3)[-1] == "fixed"
    assert panel.correlation_table.rowCount() == 2
    assert panel.scalebar_table.rowCount() == 2 and panel.control_table.rowCount() == 0
    assert "none" in panel.control_box.title_label.text()
    photo = panel.photo_table.item(2, 0).text()
    panel.photo_table.selectRow(2)
    assert panel.plot.plot is not None and panel.plot.plot.photo == photo
    assert len(panel.plot.figure.axes) == 1


def test_a_site_without_a_run(tmp_path):
    path = str(tmp_path / "empty.gpkg")
    with create_site(path, "slope") as site:
        import_project_files(site, EPOCH, *FILES[:3])
    p = ResultsPanel(path, EPOCH, opener=lambda *a: None)
    try:
        assert p.report is None and "no adjustment run" in p.message.text()
        assert p.tabs.isHidden()
        adjust_epoch(AdjustEpochRequest(path, EPOCH))
        p.refresh()
        assert p.report is not None and not p.tabs.isHidden() and p.message.isHidden()
    finally:
        p.close()


def test_result_layers(adjusted):
    path, out = adjusted
    with open_site(path) as site:
        pts = result_points_layer(site, out.run_id,
                                  datum_targets=out.summary["datum_points"][:10])
        bars = scalebars_layer(site, out.run_id)
    assert pts.isValid() and pts.featureCount() == 60
    f = next(pts.getFeatures())
    assert f["sx_mm"] > 0 and f.geometry().constGet().z() == pytest.approx(f["z"])
    assert sum(x["datum"] for x in pts.getFeatures()) == 10
    assert bars.featureCount() == 2


def test_japanese(adjusted):
    import string
    import xml.etree.ElementTree as ET

    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    ts = os.path.join(REPO_ROOT, "i18n", "rockphoto_ja.ts")
    for ctx in ET.parse(ts).getroot():
        if ctx.find("name").text not in ("ResultsPanel", "ResidualPlotCanvas", "ResultLayers",
                                         "JobTask"):
            continue
        for m in ctx.findall("message"):
            src, tra = m.find("source").text, m.find("translation").text
            assert tra, src
            fields = [f for _, f, _, _ in string.Formatter().parse(src) if f is not None]
            assert sorted(fields) == sorted(f for _, f, _, _ in string.Formatter().parse(tra)
                                            if f is not None), src
    tr = QTranslator()
    assert tr.load(os.path.join(REPO_ROOT, "i18n", "rockphoto_ja.qm"))
    QCoreApplication.installTranslator(tr)
    try:
        p = ResultsPanel(adjusted[0], EPOCH, opener=lambda *a: None)
        labels = [p.form.itemAt(i, p.form.LabelRole).widget().text()
                  for i in range(p.form.rowCount())]
        assert "冗長度" in labels and "σ0" in labels
        assert p.tabs.tabText(0) == "残差" and p.values["rejected"].text() == "3 観測"
        assert p.title.text().startswith("計測回 ")
        # the rule that chose the datum's targets, stored with its template
        assert p.values["datum"].toolTip().startswith("3 枚以上の写真に写り"), \
            p.values["datum"].toolTip()
        p.close()
    finally:
        QCoreApplication.removeTranslator(tr)
    process_deferred_deletes()


def test_lens_tab_model_pattern_and_split_check(panel, adjusted):
    """Issue 20: the panel says which lens parameters were estimated and why,
    draws the residual pattern per camera and shows the split check."""
    tabs = [panel.tabs.tabText(i) for i in range(panel.tabs.count())]
    assert "Lens" in tabs
    text = panel.lens_label.text()
    assert "Lens model 'default'" in text and "b: not significant" in text
    assert "No split check" in text
    assert panel.pattern_plot.pattern["camera"] == "D7500_18mm"
    out = adjust_epoch(AdjustEpochRequest(adjusted[0], EPOCH, split_by="station"))
    panel.show_run(out.run_id)
    text = panel.lens_label.text()
    assert "External precision check (split by station)" in text
    assert "%.2f" % out.summary["split_check"]["ratio"] in text
