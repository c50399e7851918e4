"""The QGIS plugin object: RockPhoto menu (site dock, Processing entries,
settings), toolbar buttons, the site dock, Processing provider."""
import os

from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QCoreApplication, Qt
from qgis.PyQt.QtGui import QIcon
from qgis.PyQt.QtWidgets import QAction, QMenu

from rockphoto_plugin.paths import resource
from rockphoto_plugin.translation import install_translator, remove_translator

PLUGIN_DIR = os.path.dirname(os.path.abspath(__file__))
ICON_PATH = resource("icon.png")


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
        self.dock = None
        self.dock_action = None
        self._dialogs = []
        install_translator()

    def tr(self, message):
        return QCoreApplication.translate("RockPhotoPlugin", message)

    # -- Processing -------------------------------------------------------------
    def initProcessing(self):  # noqa: N802 - QGIS API name
        from rockphoto_plugin.gui.tasks import install_log_handler
        from rockphoto_plugin.processing.provider import register_provider

        install_log_handler()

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

        # the accelerator K: QGIS 3.22's main menus take J (Project), E, V, L, S, P,
        # O (Vector), R (Raster), D, W, M, C (Processing) and H, in English and Japanese
        self.menu = QMenu(self.tr("Roc&kPhoto"), main_window)
        self.menu.setObjectName(self.MENU_OBJECT_NAME)
        self.toolbar = self.iface.addToolBar(self.tr("RockPhoto"))
        self.toolbar.setObjectName(self.TOOLBAR_OBJECT_NAME)

        dock = QAction(_icon("site_dock.svg"), self.tr("Site dock"), main_window)
        dock.setObjectName("mActionRockPhotoSiteDock")
        dock.setCheckable(True)
        dock.setToolTip(self.tr("Show or hide the RockPhoto site dock (epochs, photos, "
                                "targets, adjustment)"))
        dock.toggled.connect(self.show_dock)
        self.dock_action = dock
        # the dock's Adjust works on the open site; this one is the Processing form that
        # adjusts a project given as CSV files: its own icon and name (issue 17.10)
        adjust = QAction(_icon("adjust_files.svg"), self.tr("Adjust from CSV files…"),
                         main_window)
        adjust.setObjectName("mActionRockPhotoAdjust")
        adjust.setToolTip(self.tr("Bundle adjustment of a project given as CSV files "
                                  "(cameras, images, observations), in a Processing form; "
                                  "the site dock's Adjust works on the open site"))
        adjust.triggered.connect(lambda: self.open_algorithm("rockphoto:adjust"))
        plan = QAction(_icon("plan.svg"), self.tr("Network pre-analysis…"), main_window)
        plan.setObjectName("mActionRockPhotoPlan")
        plan.setToolTip(self.tr("Predict the precision of a planned camera network"))
        plan.triggered.connect(lambda: self.open_algorithm("rockphoto:plan"))
        settings = QAction(_icon("settings.svg"), self.tr("Settings…"), main_window)
        settings.setObjectName("mActionRockPhotoSettings")
        settings.triggered.connect(self.edit_settings)

        self.menu.addAction(dock)
        self.menu.addSeparator()
        for action in (adjust, plan):
            self.menu.addAction(action)
        self.menu.addSeparator()
        self.menu.addAction(settings)
        self.actions.extend([dock, adjust, plan, settings])
        self.toolbar.addAction(dock)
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

    # -- the site dock ----------------------------------------------------------------
    def show_dock(self, visible=True):
        """Show (creating it the first time) or hide the site dock."""
        if self.iface is None:
            return None
        if self.dock is None:
            if not visible:
                return None
            from rockphoto_plugin.gui.dock import RockPhotoDock

            self.dock = RockPhotoDock(self.iface, self.iface.mainWindow())
            self.dock.visibilityChanged.connect(self._dock_visibility)
            self.iface.addDockWidget(Qt.RightDockWidgetArea, self.dock)
        self.dock.setUserVisible(visible)
        return self.dock

    def _dock_visibility(self, visible):
        if self.dock_action is not None and self.dock is not None:
            self.dock_action.blockSignals(True)
            self.dock_action.setChecked(self.dock.isUserVisible())
            self.dock_action.blockSignals(False)

    def edit_settings(self):
        from rockphoto_plugin.gui.settings import SettingsDialog, load_settings, save_settings

        dialog = SettingsDialog(load_settings(), self.iface.mainWindow())
        if dialog.exec_():
            save_settings(dialog.values())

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
        if self.dock is not None:
            if _alive(self.dock):
                self.dock.cancel_job()
                self.dock.close_site()
                if self.iface is not None:
                    self.iface.removeDockWidget(self.dock)
                self.dock.deleteLater()
            self.dock = None
            from rockphoto_plugin.gui import pg_connections
            pg_connections.uninstall()          # credentials read stay in no memory
        self.dock_action = None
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


def _icon(name):
    path = resource(name)
    return QIcon(path if os.path.exists(path) else ICON_PATH)


def _alive(obj):
    try:
        from qgis.PyQt import sip

        return not sip.isdeleted(obj)
    except Exception:  # noqa: BLE001
        return False
