"""Loading and unloading the plugin in a real (headless) QGIS."""
import configparser
import os

import pytest

from rockphoto_qgis_helpers import PLUGIN_DIR, process_deferred_deletes

ALGORITHM_IDS = ["rockphoto:adjust", "rockphoto:compare", "rockphoto:detect", "rockphoto:export",
                 "rockphoto:forecast", "rockphoto:pipeline", "rockphoto:plan", "rockphoto:report",
                 "rockphoto:tscheck"]
REQUIRED_METADATA = ["name", "description", "version", "qgisMinimumVersion", "author",
                     "email", "about", "tracker", "repository"]


def read_metadata():
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str  # keys are case-sensitive (qgisMinimumVersion)
    with open(PLUGIN_DIR.parent / "metadata.txt", encoding="utf-8") as handle:
        parser.read_file(handle)
    return parser["general"]


def rockphoto_menus(main_window):
    from qgis.PyQt.QtWidgets import QMenu

    return [a.menu() for a in main_window.menuBar().actions()
            if isinstance(a.menu(), QMenu) and a.menu().objectName() == "mRockPhotoMenu"]


def rockphoto_toolbars(main_window):
    from qgis.PyQt.QtWidgets import QToolBar

    return [t for t in main_window.findChildren(QToolBar)
            if t.objectName() == "mRockPhotoToolBar"]


def algorithm_ids(provider):
    return sorted(alg.id() for alg in provider.algorithms())


def test_metadata_has_required_fields():
    meta = read_metadata()
    for key in REQUIRED_METADATA:
        assert meta.get(key, "").strip(), "metadata.txt lacks %s" % key
    assert meta["name"] == "RockPhoto"
    assert meta["version"] == "0.2.0"
    assert meta["changelog"].startswith(meta["version"] + " - ")   # the newest entry first
    assert meta["qgisMinimumVersion"] == "3.22"
    assert meta["hasProcessingProvider"] == "yes"
    assert meta["tracker"].startswith("https://")
    assert meta["repository"].startswith("https://")
    assert (PLUGIN_DIR.parent / meta["icon"]).is_file()   # resources/ at the top level


def test_metadata_version_accepted_by_this_qgis():
    from qgis.core import Qgis

    major, minor = (int(x) for x in read_metadata()["qgisMinimumVersion"].split(".")[:2])
    assert Qgis.QGIS_VERSION_INT >= major * 10000 + minor * 100


def test_icon_is_64px_png():
    from qgis.PyQt.QtGui import QImage

    image = QImage(str(PLUGIN_DIR.parent / "resources" / "icon.png"))
    assert not image.isNull()
    assert (image.width(), image.height()) == (64, 64)


def test_initgui_adds_menu_toolbar_and_provider(loaded_plugin, qgis_iface):
    from qgis.core import QgsApplication

    main_window = qgis_iface.mainWindow()
    menus = rockphoto_menus(main_window)
    assert len(menus) == 1
    actions = [a for a in menus[0].actions() if not a.isSeparator()]
    assert [a.objectName() for a in actions] == [
        "mActionRockPhotoSiteDock", "mActionRockPhotoAdjust", "mActionRockPhotoPlan",
        "mActionRockPhotoSettings"]
    assert all(a.text() and not a.icon().isNull() for a in actions)
    assert actions[0].isCheckable()
    toolbars = rockphoto_toolbars(main_window)
    assert len(toolbars) == 1
    tool_actions = toolbars[0].actions()
    assert len(tool_actions) == 2
    assert all(not a.icon().isNull() for a in tool_actions)

    provider = QgsApplication.processingRegistry().providerById("rockphoto")
    assert provider is not None
    assert algorithm_ids(provider) == ALGORITHM_IDS
    assert not provider.icon().isNull()


#: QGIS 3.22's main menus (context MainWindow of its own translations; Processing's
#: menu comes from its plugin) and their accelerators in English and Japanese
QGIS_MENUS = [("MainWindow", t) for t in ("Pro&ject", "&Edit", "&View", "&Layer", "&Settings",
                                          "&Plugins", "Vect&or", "&Raster", "&Mesh", "&Help")] \
    + [("QgisApp", "&Database"), ("QgisApp", "&Web"), ("ProcessingPlugin", "Pro&cessing")]


def _accelerator(text):
    import re

    m = re.search(r"&([^&])", text)
    return m.group(1).lower() if m else None


def test_menu_accelerator_is_free_in_english_and_japanese(loaded_plugin, qgis_iface):
    from qgis.PyQt.QtCore import QTranslator

    from rockphoto_plugin.translation import translation_file

    ours = rockphoto_menus(qgis_iface.mainWindow())[0].title()
    english = {_accelerator(t) for _, t in QGIS_MENUS}
    assert _accelerator(ours) not in english, (ours, sorted(english))
    qgis_ja = QTranslator()
    assert qgis_ja.load("/usr/share/qgis/i18n/qgis_ja.qm")
    japanese = {_accelerator(qgis_ja.translate(c, t) or t) for c, t in QGIS_MENUS}
    assert "r" in japanese and "j" in japanese          # ラスタ(&R), プロジェクト(&J)
    ours_ja = QTranslator()
    assert ours_ja.load(translation_file("ja_JP"))
    title_ja = ours_ja.translate("RockPhotoPlugin", "Roc&kPhoto")
    assert title_ja == "RockPhoto(&K)" and _accelerator(title_ja) not in japanese
    # and none of the menus in this (test) main window shares it
    others = [a.text() for a in qgis_iface.mainWindow().menuBar().actions()
              if a.text() != ours]
    assert _accelerator(ours) not in {_accelerator(t) for t in others}


def test_site_dock_action_toggles_the_dock(loaded_plugin, qgis_iface, monkeypatch):
    from rockphoto_plugin.gui.dock import RockPhotoDock

    main_window = qgis_iface.mainWindow()      # the stub iface does not dock: do it here
    monkeypatch.setattr(qgis_iface, "addDockWidget", main_window.addDockWidget)
    monkeypatch.setattr(qgis_iface, "removeDockWidget", main_window.removeDockWidget)
    main_window.show()
    action = loaded_plugin.dock_action
    assert loaded_plugin.dock is None                       # made when first asked for
    action.setChecked(True)
    dock = loaded_plugin.dock
    assert isinstance(dock, RockPhotoDock) and dock.isUserVisible()
    action.setChecked(False)
    assert not dock.isUserVisible()
    dock.setUserVisible(True)                               # closed or shown elsewhere
    assert action.isChecked()
    loaded_plugin.unload()
    process_deferred_deletes()
    assert loaded_plugin.dock is None and loaded_plugin.actions == []
    main_window.hide()


def test_unload_removes_everything(loaded_plugin, qgis_iface):
    from qgis.core import QgsApplication

    main_window = qgis_iface.mainWindow()
    n_menu_actions = len(main_window.menuBar().actions())
    loaded_plugin.unload()
    process_deferred_deletes()
    assert rockphoto_menus(main_window) == []
    assert rockphoto_toolbars(main_window) == []
    assert len(main_window.menuBar().actions()) == n_menu_actions - 1
    assert loaded_plugin.actions == []
    assert QgsApplication.processingRegistry().providerById("rockphoto") is None


def test_load_unload_twice_leaves_no_duplicates(qgis_iface, qgis_processing,
                                                no_rockphoto_provider):
    import rockphoto_plugin

    main_window = qgis_iface.mainWindow()
    for _ in range(2):
        plugin = rockphoto_plugin.classFactory(qgis_iface)
        plugin.initGui()
        assert len(rockphoto_menus(main_window)) == 1
        assert len(rockphoto_toolbars(main_window)) == 1
        plugin.unload()
        process_deferred_deletes()
    assert rockphoto_menus(main_window) == []
    assert no_rockphoto_provider.providerById("rockphoto") is None


def test_provider_registers_without_iface(qgis_processing, no_rockphoto_provider):
    import rockphoto_plugin
    from rockphoto_plugin.processing.provider import register_provider, unregister_provider

    registry = no_rockphoto_provider
    provider = register_provider()
    assert registry.providerById("rockphoto") is not None
    assert register_provider() is provider  # idempotent
    assert algorithm_ids(provider) == ALGORITHM_IDS
    unregister_provider()
    assert registry.providerById("rockphoto") is None

    # the way qgis_process starts a plugin: classFactory(None) + initProcessing()
    plugin = rockphoto_plugin.classFactory(None)
    plugin.initProcessing()
    assert registry.algorithmById("rockphoto:adjust") is not None
    plugin.initGui()  # no iface: nothing to add, must not fail
    plugin.unload()
    assert registry.providerById("rockphoto") is None


def test_provider_survives_without_caller_reference(qgis_processing, no_rockphoto_provider):
    """The registry owns the C++ provider; its Python half must stay alive too."""
    import gc

    from rockphoto_plugin.processing.provider import register_provider

    register_provider()  # return value dropped on purpose
    gc.collect()
    registry = no_rockphoto_provider
    assert registry.algorithmById("rockphoto:adjust") is not None
    assert registry.providerById("rockphoto").id() == "rockphoto"


def test_algorithm_parameters(rockphoto_provider):
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    adjust = registry.algorithmById("rockphoto:adjust")
    names = [p.name() for p in adjust.parameterDefinitions()]
    for name in ("CAMERAS", "IMAGES", "OBSERVATIONS", "SCALEBARS", "CONTROL", "DATUM",
                 "CALIB", "SIGMA_PX", "OUTPUT"):
        assert name in names
    # the options are translated labels of inner-points (G3), inner-all (G1G3), control
    labels = adjust.parameterDefinition("DATUM").options()
    assert "G3" in labels[0] and "G1G3" in labels[1] and len(labels) == 4
    assert adjust.parameterDefinition("DATUM").options()[3].startswith("auto")
    assert adjust.parameterDefinition("DATUM").defaultValue() == 3
    assert adjust.parameterDefinition("CALIB").defaultValue() == "default"   # the lens model
    assert adjust.parameterDefinition("SPLIT_CHECK").defaultValue() == 0    # none
    assert adjust.parameterDefinition("SIGMA_PX").defaultValue() == pytest.approx(0.1)
    assert adjust.parameterDefinition("SCALEBARS").flags() & \
        adjust.parameterDefinition("SCALEBARS").FlagOptional
    outputs = [o.name() for o in adjust.outputDefinitions()]
    for name in ("OUTPUT", "SIGMA0", "RMS_PX", "POINTS", "SUMMARY"):
        assert name in outputs
    plan = registry.algorithmById("rockphoto:plan")
    assert [p.name() for p in plan.parameterDefinitions()] == ["DESIGN", "OUTPUT"]
    assert adjust.shortHelpString() and plan.shortHelpString()


def test_toolbar_action_opens_adjust_dialog(loaded_plugin, qgis_iface, monkeypatch):
    from qgis.gui import QgsBrowserGuiModel

    # pytest-qgis' stub iface answers browserModel() with a MagicMock, which the
    # real Processing dialog rejects: give it a real browser model.
    model = QgsBrowserGuiModel()
    monkeypatch.setattr(qgis_iface, "browserModel", lambda: model, raising=False)
    action = next(a for a in loaded_plugin.toolbar.actions()
                  if a.objectName() == "mActionRockPhotoAdjust")
    action.trigger()
    dialog = loaded_plugin._dialogs[-1] if loaded_plugin._dialogs else None
    assert dialog is not None
    try:
        assert dialog.isVisible()
        assert dialog.algorithm().id() == "rockphoto:adjust"
    finally:
        dialog.close()


def test_japanese_translation_is_complete_and_loads():
    import xml.etree.ElementTree as ET

    from qgis.PyQt.QtCore import QTranslator

    from rockphoto_plugin.translation import translation_file

    ts = ET.parse(PLUGIN_DIR.parent / "i18n" / "rockphoto_ja.ts").getroot()
    unfinished = [m.findtext("source") for m in ts.iter("message")
                  if m.find("translation").get("type") == "unfinished"
                  or not (m.findtext("translation") or "").strip()]
    assert unfinished == []

    path = translation_file("ja_JP")
    assert path is not None and path.endswith("rockphoto_ja.qm"), "run make setup (lrelease)"
    translator = QTranslator()
    assert translator.load(path)
    assert translator.translate("AdjustAlgorithm", "Bundle adjustment") == "バンドル調整"
    assert translator.translate("RockPhotoPlugin", "Roc&kPhoto") == "RockPhoto(&K)"
    assert translator.translate("RockPhotoDock", "Detect targets") == "ターゲット検出"
    assert translator.translate("EpochDialog", "Edit epoch") == "計測回の編集"
    assert translator.translate("PlanAlgorithm", "Design file (JSON)") == "設計ファイル (JSON)"


def test_provider_does_not_import_the_plugin_object():
    """No plugin ↔ provider import circle (issue 9): the provider and its
    algorithms load without rockphoto_plugin.plugin."""
    import subprocess
    import sys

    code = ("import sys; sys.path.insert(0, %r)\n"
            "from qgis.core import QgsApplication\n"
            "app = QgsApplication([], False); app.initQgis()\n"
            "import rockphoto_plugin.processing.provider as p\n"
            "p.register_provider(); p.RockPhotoProvider().loadAlgorithms()\n"
            "print('rockphoto_plugin.plugin' in sys.modules)" % str(PLUGIN_DIR.parent))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=dict(os.environ, QT_QPA_PLATFORM="offscreen"))
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "False"
