"""What the whole-window screenshots showed at 1366×768 (issue 17): the site
dock and the results panel in QGIS's default ~300 px wide dock, every
button's and label's text inside its widget and nothing that needs a
horizontal scroll bar, in English and Japanese; the time series' dates in the
user's language and its MDDs named."""
import re

import pytest

from test_desktop import SCREEN, _site, _wait, window  # noqa: F401 - a fixture
from test_monitoring_map import slope_site  # noqa: F401 - a fixture

#: the width QGIS 3.22 gives a dock on the right at 1366×768 (seen in its window)
DOCK_WIDTH = 300


@pytest.fixture(params=["en", "ja"])
def language(request, qgis_app):
    from qgis.core import QgsSettings
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.translation import translation_file

    settings = QgsSettings()
    before = settings.value("locale/userLocale")
    tr = None
    if request.param == "ja":
        tr = QTranslator()
        assert tr.load(translation_file("ja_JP")), "run make translations"
        QCoreApplication.installTranslator(tr)
        settings.setValue("locale/userLocale", "ja_JP")
    else:
        settings.setValue("locale/userLocale", "en_US")
    yield request.param
    if tr is not None:
        QCoreApplication.removeTranslator(tr)
    if before is None:
        settings.remove("locale/userLocale")
    else:
        settings.setValue("locale/userLocale", before)


def _too_narrow(root):
    """The shown buttons, labels and tabs under ``root`` whose text does not
    fit their width: [(kind, text, needed px, width px)]."""
    from qgis.PyQt.QtWidgets import QAbstractButton, QLabel, QTabBar

    from rockphoto_plugin.gui.message_line import ElidedLabel

    bad = []
    for b in root.findChildren(QAbstractButton):
        if b.isVisibleTo(root) and b.text() and b.sizeHint().width() > b.width():
            bad.append(("button", b.text(), b.sizeHint().width(), b.width()))
    for lab in root.findChildren(QLabel):
        if not lab.isVisibleTo(root) or isinstance(lab, ElidedLabel) or not lab.text():
            continue
        fm = lab.fontMetrics()
        width = lab.contentsRect().width()
        lines = lab.text().split("\n")
        if lab.wordWrap():
            # wrapped: every unbreakable run must fit (Latin words; Japanese breaks between
            # any two characters), and the label must be tall enough for all its lines
            words = [w for w in re.split(r"[\s\u3000-\u9fff\uff00-\uffef]+", lab.text()) if w]
            need = max((fm.horizontalAdvance(w) for w in words), default=0)
            if need > width or lab.heightForWidth(width) > lab.height() + 1:
                bad.append(("wrapped label", lab.text(), need, width))
        else:
            need = max(fm.horizontalAdvance(line) for line in lines)
            if need > width:
                bad.append(("label", lab.text(), need, width))
    for bar in root.findChildren(QTabBar):
        if not bar.isVisibleTo(root):
            continue
        for k in range(bar.count()):
            need = bar.fontMetrics().horizontalAdvance(bar.tabText(k))
            if need > bar.tabRect(k).width():
                bad.append(("tab", bar.tabText(k), need, bar.tabRect(k).width()))
    return bad


def _scrolls_sideways(root):
    from qgis.PyQt.QtWidgets import QScrollArea
    out = []
    for area in root.findChildren(QScrollArea):
        if area.isVisibleTo(root) and area.widget() is not None and \
                type(area) is QScrollArea:
            need = area.widget().minimumSizeHint().width()
            if need > area.viewport().width():
                out.append((area.widget().objectName() or type(area.widget()).__name__,
                            need, area.viewport().width()))
    return out


def test_site_dock_and_results_panel_fit_a_default_dock(window, language, qgis_iface, qtbot,  # noqa: F811
                                                        tmp_path):
    from qgis.PyQt.QtCore import Qt

    from rockphoto_plugin.gui.dock import RockPhotoDock

    dock = RockPhotoDock(qgis_iface, window)
    qgis_iface.addDockWidget(Qt.RightDockWidgetArea, dock)
    window.resizeDocks([dock], [DOCK_WIDTH], Qt.Horizontal)
    dock.show()
    qtbot.waitExposed(dock)
    try:
        dock.open_site(_site(tmp_path))
        dock.adjust_button.click()
        _wait(qtbot, dock)
        panel = dock.results_panel
        assert panel is not None and panel.dock.isVisible()
        window.resizeDocks([panel.dock], [DOCK_WIDTH], Qt.Horizontal)
        # the datum by its name in the user's language, not the engine's "inner-points"
        datum = {"en": "inner (datum targets)", "ja": "内部（基準ターゲット）"}[language]
        assert dock.run_list.item(0, 3).text() == datum
        assert panel.values["datum"].text().startswith(datum)
        # the comparison's buttons shown, as after a comparison
        dock.show_comparison_views(True)
        qtbot.wait(200)
        assert (window.width(), window.height()) == SCREEN
        assert abs(dock.width() - DOCK_WIDTH) <= 12, dock.width()
        for root, tabs in ((dock, dock.tabs), (panel.dock, panel.tabs)):
            root.raise_()
            qtbot.wait(150)
            for k in range(tabs.count()):
                tabs.setCurrentIndex(k)
                qtbot.wait(50)
                assert not _too_narrow(root), (language, tabs.tabText(k), _too_narrow(root))
                assert not _scrolls_sideways(root), (language, _scrolls_sideways(root))
        # the σ line (the widest value) wraps inside the panel instead of being cut
        sigma = panel.values["sigma"]
        assert sigma.text() and sigma.geometry().right() <= panel.width()
    finally:
        dock.cancel_job()
        qtbot.waitUntil(lambda: dock.task is None, timeout=20000)
        dock.close_site()


def test_time_series_dates_in_the_users_language_and_the_mdds_named(language, qtbot):
    from rockphoto_plugin.gui.time_series import TimeSeriesDialog

    rows = [dict(epoch="2026-11", date="2026-11-02T00:00:00", reference="2026-10",
                 reference_date="2026-10-01T00:00:00", d_mm=18.07, sigma_mm=4.85,
                 mdd_mm=23.8, mdd_single_mm=17.2, significant=True, level="II",
                 de_mm=10.0, dn_mm=-14.0, du_mm=2.0)]
    dlg = TimeSeriesDialog("T01", rows, "2026-10")
    qtbot.addWidget(dlg)
    ax = dlg.figure.axes[0]
    ticks = [t.get_text() for t in ax.get_xticklabels()]
    if language == "ja":
        assert ticks == ["2026年10月1日", "2026年11月2日"], ticks
    else:
        assert ticks == ["1 Oct 2026", "2 Nov 2026"], ticks
    # both MDDs drawn and named in the legend: the decision's (family-wise) as the band
    legend = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(dlg.mdd_labels) == 2 and set(dlg.mdd_labels) <= set(legend)
    band = ax.collections[0].get_paths()[0].vertices[:, 1]
    assert abs(band.max() - 23.8) < 1e-9
    single = [line for line in ax.get_lines() if line.get_label() == dlg.mdd_labels[1]][0]
    assert list(single.get_ydata()) == [17.2, 17.2]
    # the caption says why a significant point can sit below an MDD
    assert "MDD" in dlg.caption.text() and "18.07" in dlg.caption.text()


def test_face_view_says_its_frame_and_arrows_in_the_users_language(language, slope_site,  # noqa: F811
                                                                    qtbot):
    from qgis.core import QgsProject

    from rockphoto_plugin.app.monitoring_job import MonitoringRequest, monitor_epochs
    from rockphoto_plugin.gui.face_view import FaceView
    from rockphoto_plugin.gui.monitoring_map import add_monitoring_layers

    sc, path, names = slope_site
    res = monitor_epochs(MonitoringRequest(path, names[0], names[1:], crs="EPSG:6677",
                                           georef=sc["ts_georef"], exaggeration=150))
    project = QgsProject()
    layers = add_monitoring_layers(path, "north slope", res.layers.exaggeration, project)
    view = FaceView(layers)
    qtbot.addWidget(view)
    text = view.frame_label.text()
    legend = [n.name() for n in view.legend_root.findLayers()]
    if language == "ja":
        assert "法面座標系" in text and "×150" in text and "拡大" in text, text
        assert "ターゲット" in legend and "変位 (×150)" in legend, legend
    else:
        assert "Face frame" in text and "exaggerated ×150" in text, text
        assert "Targets" in legend and "Displacements (×150)" in legend, legend


def test_compare_dialog_keeps_its_buttons_on_the_screen(language, qtbot):
    """The comparison dialog (its groups grew with the total-station and check
    rows) opened with its Compare button below a 768 px screen's edge: its
    groups scroll, the buttons stay on the screen."""
    from qgis.PyQt.QtCore import QPoint, QRect
    from qgis.PyQt.QtWidgets import QDialogButtonBox

    from rockphoto_plugin.gui.compare_dialog import CompareDialog

    epochs = [("2026-%02d" % m, "2026-%02d-01" % m) for m in range(1, 13)]
    dlg = CompareDialog(epochs, ["T%02d" % k for k in range(1, 41)], "EPSG:6677")
    qtbot.addWidget(dlg)
    dlg.show()
    qtbot.waitExposed(dlg)
    qtbot.wait(50)
    room = dlg.screen().availableGeometry()
    assert dlg.frameGeometry().height() <= room.height()
    ok = dlg.buttons.button(QDialogButtonBox.Ok)
    assert room.contains(QRect(ok.mapToGlobal(QPoint(0, 0)), ok.size())), (room, ok.geometry())
    assert dlg.scroll.widget() is dlg.body and dlg.body.isAncestorOf(dlg.crs)
