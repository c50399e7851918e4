"""The client report (issue 18) in a real, headless QGIS: the demo's
monitoring survey (two epochs of a slope with a sliding block, total-station
georeferencing and check points) and a site of two adjusted epochs, in
Japanese and English; the PDF read back with poppler (pdfinfo, pdftotext,
pdffonts).  Plus a user template without the plot item, a template without
the items it needs, cancelling, bad inputs, the CLI, Processing and the
dock's Report… button."""
import os
import re
import shutil
import subprocess
import unicodedata

import pytest

from rockphoto_qgis_helpers import run_algorithm

pytestmark = pytest.mark.skipif(shutil.which("pdftotext") is None,
                                reason="poppler-utils (pdftotext, pdffonts) not installed")


def pdf_text(path):
    """The PDF's text, NFKC-normalised (Noto CJK maps some kanji to their
    Kangxi radicals in its ToUnicode table: ⽬ for 目)."""
    out = subprocess.run(["pdftotext", "-layout", str(path), "-"], check=True,
                         capture_output=True, text=True).stdout
    return unicodedata.normalize("NFKC", out)


def pdf_pages(path):
    out = subprocess.run(["pdfinfo", str(path)], check=True, capture_output=True,
                         text=True).stdout
    return int(next(line.split()[-1] for line in out.splitlines() if line.startswith("Pages:")))


def pdf_fonts(path):
    """[(name, embedded)] from pdffonts."""
    out = subprocess.run(["pdffonts", str(path)], check=True, capture_output=True,
                         text=True).stdout.splitlines()[2:]
    return [(line.split()[0], line.split()[-5] == "yes") for line in out if line.strip()]


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    from rockphoto_plugin.core.deformation import simulate
    return simulate.site_scenario(str(tmp_path_factory.mktemp("report") / "monitoring"))


def _request(sc, out, lang, **kw):
    from rockphoto_plugin.report.job import ReportRequest
    return ReportRequest(str(out), epochs=sc["epochs"], compare=sc["compare"],
                         georef=sc["ts_georef"], ts=sc["ts_check"], crs=sc["crs"], lang=lang,
                         client=kw.pop("client", "国土交通省 近畿地方整備局"), **kw)


@pytest.fixture(scope="module")
def reports(qgis_app, scenario, tmp_path_factory):
    from rockphoto_plugin.report.job import write_report
    folder = tmp_path_factory.mktemp("pdf")
    return {lang: write_report(_request(scenario, folder / ("report_%s.pdf" % lang), lang))
            for lang in ("ja", "en")}


HEADINGS = {
    "en": ["Rock slope monitoring report", "Summary", "Map: face view", "Map: plan view",
           "Tables", "Precision of each epoch", "Check against the total station",
           "Displacements", "Alerts", "Plots", "Method and quality", "Prepared", "Checked"],
    "ja": ["岩盤斜面計測報告書", "要約", "図:正面図", "図:平面図", "表", "各計測回の精度",
           "トータルステーションとの比較", "変位", "警報", "グラフ", "方法と品質", "作成",
           "照査"],
}
LEVEL = {"en": "II (caution)", "ja": "II(注意)"}


@pytest.mark.parametrize("lang", ["ja", "en"])
def test_the_report_says_what_moved_at_what_level_in_both_languages(reports, scenario, lang):
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    res = reports[lang]
    assert os.path.isfile(res.out)
    assert pdf_pages(res.out) == res.pages == 7      # cover, 2 maps, 2 tables, plots, method
    text = pdf_text(res.out)
    for heading in HEADINGS[lang]:
        assert heading in text, heading
    # every moved target of the simulation is reported as moved, and nothing else
    assert set(res.moved) == set(scenario["block"])
    summary = text[text.index(HEADINGS[lang][1]):]
    for target in scenario["block"]:
        assert target in summary.split("\n\n")[0] or target in summary
    assert res.level == "II" and LEVEL[lang] in text
    # the σ0 of each run, in the precision table
    for folder in scenario["epochs"]:
        assert "%.3f" % read_epoch(folder).sigma0 in text
    # page numbers "n / N" with the site and epoch in every footer
    for k in range(1, res.pages + 1):
        assert re.search(r"\b%d\s*/\s*%d\b" % (k, res.pages), text), k
    assert text.count("monitoring — ") >= res.pages
    assert "国土交通省" in text                     # the client, in the title block
    # the comparison's warnings (kept with their templates) in the report's language
    assert ("規則 'screening-10mm-30d':" if lang == "ja" else
            "rule 'screening-10mm-30d': the survey cannot support") in text
    assert "JGD2011 / Japan Plane Rectangular CS IX" in text


def test_every_font_of_the_pdf_is_embedded(reports):
    for res in reports.values():
        fonts = pdf_fonts(res.out)
        assert fonts and all(emb for _name, emb in fonts), fonts
        assert any("NotoSansCJK" in name for name, _ in fonts)


def test_a_long_table_continues_on_new_pages_with_its_header(qgis_app, tmp_path):
    from qgis.core import QgsLayoutItemPage, QgsPrintLayout, QgsProject

    from rockphoto_plugin.report.layout import _Flow, export_pdf
    layout = QgsPrintLayout(QgsProject.instance())
    layout.initializeDefaults()
    layout.pageCollection().page(0).setPageSize("A4", QgsLayoutItemPage.Portrait)
    flow = _Flow(layout, 0, 15.0, 280.0, 15.0, 180.0)
    flow.heading("Long table")
    rows = [["T%03d" % k, "%.1f" % (k / 10)] for k in range(150)]
    flow.table(["Target", "d (mm)"], rows, ["l", "r"])
    flow.label("after the table")
    out = tmp_path / "long.pdf"
    export_pdf(layout, str(out))
    pages = pdf_text(out).split("\f")[:-1]
    assert len(pages) == layout.pageCollection().pageCount() >= 3
    assert all("Target" in p for p in pages)       # the header on every page
    text = "".join(pages)
    assert all(re.search(r"\bT%03d\b" % k, text) for k in range(150))
    assert "after the table" in pages[-1]


def test_a3_landscape(qgis_app, scenario, tmp_path):
    from rockphoto_plugin.report.job import write_report
    res = write_report(_request(scenario, tmp_path / "a3.pdf", "en", paper="a3"))
    out = subprocess.run(["pdfinfo", res.out], capture_output=True, text=True).stdout
    size = next(line for line in out.splitlines() if line.startswith("Page size"))
    assert "1191 x 842" in size                   # A3 landscape, points
    assert res.pages >= 5


def _template_without(tmp_path, *ids):
    from qgis.core import QgsPrintLayout, QgsProject, QgsReadWriteContext

    from rockphoto_plugin.report.layout import load_template, template_path
    layout = QgsPrintLayout(QgsProject.instance())
    load_template(layout, template_path("a4"))
    for i in ids:
        layout.removeLayoutItem(layout.itemById(i))
    path = str(tmp_path / ("without_%s.qpt" % "_".join(ids)))
    layout.saveAsTemplate(path, QgsReadWriteContext())
    return path


def test_a_user_template_without_the_plot_item_still_makes_the_report(qgis_app, scenario,
                                                                        tmp_path):
    from qgis.core import QgsProject

    from rockphoto_plugin.report.job import build_layout, write_report
    template = _template_without(tmp_path, "plot_series")
    req = _request(scenario, tmp_path / "own.pdf", "en", template=template)
    res = write_report(req)
    assert os.path.isfile(res.out) and res.pages == 7
    assert "Method and quality" in pdf_text(res.out)
    project = QgsProject()
    layout, _content = build_layout(req, project, str(tmp_path))
    assert layout.itemById("plot_series") is None
    assert layout.itemById("plot_vectors").picturePath().endswith("plot_vectors.svg")
    project.clear()


def test_a_template_without_its_footer_or_not_a_template_is_one_clear_line(
        qgis_app, scenario, tmp_path):
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.report.job import write_report
    template = _template_without(tmp_path, "footer")
    out = tmp_path / "x.pdf"
    with pytest.raises(InputError, match="has no item with the id footer") as err:
        write_report(_request(scenario, out, "en", template=template))
    assert template in str(err.value) and "\n" not in str(err.value)
    bad = tmp_path / "bad.qpt"
    bad.write_text("<not a layout/>", encoding="utf-8")
    with pytest.raises(InputError, match="not a QGIS print layout template"):
        write_report(_request(scenario, out, "en", template=str(bad)))
    assert not out.exists()


class _CancelAt:
    def __init__(self, at):
        self.at, self.calls = at, 0

    def progress(self, fraction, text=None):
        self.calls += 1

    def is_canceled(self):
        return self.calls >= self.at


@pytest.mark.parametrize("at", [1, 6])
def test_cancel_writes_nothing(qgis_app, scenario, tmp_path, at):
    from rockphoto_plugin.app.jobs import Cancelled
    from rockphoto_plugin.report.job import write_report
    with pytest.raises(Cancelled):
        write_report(_request(scenario, tmp_path / "c.pdf", "en"), _CancelAt(at))
    assert os.listdir(tmp_path) == []


def test_bad_inputs_are_one_clear_line_and_nothing_is_written(qgis_app, scenario, tmp_path):
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.report.job import write_report
    out = tmp_path / "r.pdf"
    other = os.path.join(os.path.dirname(scenario["epochs"][0]), "elsewhere")
    shutil.copytree(scenario["epochs"][1], other)
    with pytest.raises(InputError, match="not one of the comparison's epochs") as err:
        write_report(_request(dict(scenario, epochs=[scenario["epochs"][0], other]), out,
                              "en"))
    assert other in str(err.value)
    with pytest.raises(InputError, match="give the compare output folder"):
        write_report(_request(dict(scenario, compare=None), out, "en"))
    with pytest.raises(InputError, match="is a folder, not a file"):
        write_report(_request(scenario, tmp_path, "en"))
    blocked = tmp_path / "ro"
    blocked.mkdir()
    os.chmod(blocked, 0o500)
    try:
        if not os.access(blocked, os.W_OK):       # root writes anywhere
            with pytest.raises(InputError):
                write_report(_request(scenario, blocked / "r.pdf", "en"))
    finally:
        os.chmod(blocked, 0o700)
    with pytest.raises(InputError, match="ja or en"):
        write_report(_request(scenario, out, "fr"))
    assert not out.exists()


@pytest.fixture
def site(tmp_path, scenario):
    from tests.site_fixtures import site_with_runs
    path = str(tmp_path / "北斜面.gpkg")
    names = site_with_runs(path, scenario)
    return path, names


def test_the_report_of_a_site(qgis_app, site, scenario, tmp_path):
    from rockphoto_plugin.report.job import ReportRequest, write_report
    path, names = site
    res = write_report(ReportRequest(str(tmp_path / "site.pdf"), site=path, lang="ja",
                                     surveyor="山田"))
    text = pdf_text(res.out)
    assert set(res.moved) == set(scenario["block"]) and res.level == "II"
    assert "north slope" in text and "山田" in text
    assert "%s → %s" % tuple(names) in text
    assert "正面図のみ" in text                 # the site has a CRS but no TS file,
    assert "図:平面図" not in text             # so no plan view


def test_site_bad_epochs(qgis_app, site, tmp_path):
    from rockphoto_plugin.app.site_store import Epoch, open_site
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.report.job import ReportRequest, write_report
    path, names = site
    out = tmp_path / "s.pdf"
    with pytest.raises(InputError, match="no epoch '2030-01'"):
        write_report(ReportRequest(str(out), site=path, epochs=["2030-01"], lang="en"))
    with open_site(path) as s:
        s.add_epoch(Epoch("2024-06"))
    with pytest.raises(InputError, match="no adjustment run"):
        write_report(ReportRequest(str(out), site=path, epochs=[names[0], "2024-06"],
                                   lang="en"))
    assert not out.exists()


def test_cli_report(qgis_app, scenario, tmp_path, capsys):
    from rockphoto_plugin import cli
    out = tmp_path / "cli.pdf"
    rc = cli.main(["report", "--epochs", *scenario["epochs"], "--compare", scenario["compare"],
                   "--georef", scenario["ts_georef"], "--crs", scenario["crs"], "--lang", "en",
                   "--out", str(out)])
    assert rc == 0 and out.is_file()
    assert "management level II" in capsys.readouterr().out
    rc = cli.main(["report", "--epochs", scenario["epochs"][0], "--compare",
                   str(tmp_path / "missing"), "--lang", "ja", "--out", str(tmp_path / "y.pdf")])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "missing" in err
    assert not (tmp_path / "y.pdf").exists()


def test_processing_report(rockphoto_provider, scenario, tmp_path):
    out = tmp_path / "alg.pdf"
    res = run_algorithm("rockphoto:report", {
        "EPOCHS": ";".join(scenario["epochs"]), "COMPARE": scenario["compare"],
        "GEOREF": scenario["ts_georef"], "CRS": scenario["crs"], "LANGUAGE": 1,
        "OUTPUT": str(out)})
    assert res["PAGES"] == pdf_pages(out) and res["LEVEL"] == "II"


def test_report_button_of_the_dock(qgis_app, qgis_iface, qtbot, site, tmp_path, monkeypatch):
    from qgis.core import QgsProject
    from qgis.PyQt.QtWidgets import QDialog

    from rockphoto_plugin.gui import report_dialog
    from rockphoto_plugin.gui.dock import RockPhotoDock
    path, names = site
    opened = []
    monkeypatch.setattr(report_dialog, "open_pdf", opened.append)
    out = str(tmp_path / "dock.pdf")

    def exec_(dlg):
        assert dlg.epochs() == names
        dlg.language.setCurrentIndex(dlg.language.findData("en"))
        dlg.output.setFilePath(out)
        assert dlg.buttons.button(dlg.buttons.Ok).isEnabled(), dlg.problem.text()
        return QDialog.Accepted
    monkeypatch.setattr(report_dialog.ReportDialog, "exec_", exec_)
    dock = RockPhotoDock(qgis_iface)
    qtbot.addWidget(dock)
    dock.open_site(path)
    assert dock.report_button.isEnabled()
    dock.report_button.click()
    assert dock.task is not None
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    assert opened == [out] and "Rock slope monitoring report" in pdf_text(out)
    # Open as layout: a layout of the project, its layers kept beside the PDF's path
    monkeypatch.setattr(report_dialog.ReportDialog, "exec_",
                        lambda dlg: (dlg.output.setFilePath(out), dlg._as_layout(),
                                     QDialog.Accepted)[-1])
    dock.report_button.click()
    qtbot.waitUntil(lambda: dock.task is None, timeout=60000)
    layouts = QgsProject.instance().layoutManager().printLayouts()
    assert any(lay.itemById("map_face") is not None for lay in layouts)
    assert os.path.isfile(os.path.join(str(tmp_path), "dock_files", "report_layers.gpkg"))
    dock.close_site()
    QgsProject.instance().clear()


@pytest.fixture(scope="module")
def free_site(tmp_path_factory):
    """One epoch of the bundled example adjusted without its scale bars."""
    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import create_site, import_project_files
    from rockphoto_qgis_helpers import REPO_ROOT
    ex = os.path.join(REPO_ROOT, "examples", "slope")
    path = str(tmp_path_factory.mktemp("free") / "free.gpkg")
    with create_site(path, "free slope") as s:
        import_project_files(s, "2026-10", *(os.path.join(ex, n + ".csv")
                                             for n in ("cameras", "images", "observations")))
    out = adjust_epoch(AdjustEpochRequest(path, "2026-10"))
    assert out.summary["scale_defined"] is False
    return path, out.summary


SCALE_WORDS = {"en": ("scale arbitrary", "Scale arbitrary"), "ja": ("縮尺は任意", "縮尺は任意")}


@pytest.mark.parametrize("lang", ["en", "ja"])
def test_the_report_of_a_run_without_scale_says_scale_arbitrary(qgis_app, free_site, tmp_path,
                                                                lang):
    """Issue 17.3: the σ of the precision table in the network's own unit (no mm
    or µm), the scale column and the summary saying "scale arbitrary"."""
    from rockphoto_plugin.core.units import format_number
    from rockphoto_plugin.report.job import ReportRequest, write_report
    path, summary = free_site
    res = write_report(ReportRequest(str(tmp_path / ("free_%s.pdf" % lang)), site=path,
                                     lang=lang))
    text = pdf_text(res.out)
    words, sentence = SCALE_WORDS[lang]
    assert sentence in text and text.count(words) >= 2, text
    assert "field aliases" not in text          # the layers' note is not the reader's
    sx = format_number(summary["sigma_X"])
    rows = [ln for ln in text.splitlines() if sx in ln]
    assert rows, (sx, text)
    for row in rows:
        assert " mm" not in row and "µm" not in row, row
    assert "mm" not in text.split("\n\n")[0]
