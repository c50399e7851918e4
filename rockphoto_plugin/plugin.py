"""The QGIS plugin object: RockPhoto menu, toolbar button, Processing provider."""
import os

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon
from qgis.PyQt.QtWidgets import QAction, QMenu

from rockphoto_plugin.translation import install_translator, remove_translator

PLUGIN_DIR = os.path.dirname(os.path.abspath(__file__))
ICON_PATH = os.path.join(PLUGIN_DIR, "resources", "icon.png")


class RockPhotoPlugin:
    """Created by ``classFactory(iface)``; ``iface`` is None under qgis_process."""

    MENU_OBJECT_NAME = "mRockPhotoMenu"
    TOOLBAR_OBJECT_NAME = "mRockPhotoToolBar"

    def __init__(self, iface):
        self.iface = iface
        self.provider = None
        self.menu = None
        self.toolbar = None
        self.actions = []
        self._dialogs = []
        install_translator()

    def tr(self, message):
        return QCoreApplication.translate("RockPhotoPlugin", message)

    # -- Processing -------------------------------------------------------------
    def initProcessing(self):  # noqa: N802 - QGIS API name
        from rockphoto_plugin.processing.provider import register_provider

        registry = QgsApplication.processingRegistry()
        if (self.provider is None or not _alive(self.provider)
                or registry.providerById(self.provider.id()) is None):
            self.provider = register_provider()

    # -- GUI --------------------------------------------------------------------
    def initGui(self):  # noqa: N802 - QGIS API name
        self.initProcessing()
        if self.iface is None:
            return
        main_window = self.iface.mainWindow()
        icon = QIcon(ICON_PATH)

        self.menu = QMenu(self.tr("&RockPhoto"), main_window)
        self.menu.setObjectName(self.MENU_OBJECT_NAME)
        self.toolbar = self.iface.addToolBar(self.tr("RockPhoto"))
        self.toolbar.setObjectName(self.TOOLBAR_OBJECT_NAME)

        adjust = QAction(icon, self.tr("Bundle adjustment…"), main_window)
        adjust.setObjectName("mActionRockPhotoAdjust")
        adjust.setToolTip(self.tr("Adjust one epoch of target photographs"))
        adjust.triggered.connect(lambda: self.open_algorithm("rockphoto:adjust"))
        plan = QAction(icon, self.tr("Network pre-analysis…"), main_window)
        plan.setObjectName("mActionRockPhotoPlan")
        plan.setToolTip(self.tr("Predict the precision of a planned camera network"))
        plan.triggered.connect(lambda: self.open_algorithm("rockphoto:plan"))

        for action in (adjust, plan):
            self.menu.addAction(action)
            self.actions.append(action)
        self.toolbar.addAction(adjust)

        menu_bar = main_window.menuBar()
        before = self._help_menu_action()
        if before is not None:
            menu_bar.insertMenu(before, self.menu)
        else:
            menu_bar.addMenu(self.menu)

    def _help_menu_action(self):
        """The Help menu's action in QGIS (to insert our menu before it), else None."""
        try:
            menu = self.iface.firstRightStandardMenu()
        except Exception:  # noqa: BLE001 - older or stub interfaces
            return None
        return menu.menuAction() if isinstance(menu, QMenu) else None

    def open_algorithm(self, algorithm_id):
        """Open the Processing dialog of one of our algorithms (non-modal)."""
        import processing

        dialog = processing.createAlgorithmDialog(algorithm_id)
        if dialog is None:
            return None
        self._dialogs = [d for d in self._dialogs if _alive(d)]
        self._dialogs.append(dialog)
        dialog.show()
        return dialog

    def unload(self):
        for dialog in self._dialogs:
            if _alive(dialog):
                dialog.close()
                dialog.deleteLater()
        self._dialogs = []
        if self.menu is not None:
            self.menu.clear()
            if self.iface is not None:
                self.iface.mainWindow().menuBar().removeAction(self.menu.menuAction())
            self.menu.deleteLater()
            self.menu = None
        for action in self.actions:
            if self.toolbar is not None:
                self.toolbar.removeAction(action)
            action.deleteLater()
        self.actions = []
        if self.toolbar is not None:
            if self.iface is not None:
                self.iface.mainWindow().removeToolBar(self.toolbar)
            self.toolbar.deleteLater()
            self.toolbar = None
        if self.provider is not None:
            from rockphoto_plugin.processing.provider import unregister_provider

            if _alive(self.provider):
                unregister_provider(self.provider)
            self.provider = None
        remove_translator()


def _alive(obj):
    try:
        from qgis.PyQt import sip

        return not sip.isdeleted(obj)
    except Exception:  # noqa: BLE001
        return False
