"""Processing provider ``rockphoto`` and helpers to (un)register it.

``register_provider()`` works without ``iface`` (qgis_process, scripts, tests).
"""

from qgis.core import QgsApplication, QgsProcessingProvider
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from rockphoto_plugin.paths import resource

PROVIDER_ID = "rockphoto"

#: Python reference to the registered provider: the registry owns the C++ object, but
#: without a live Python wrapper the overridden methods (id, loadAlgorithms...) are lost.
_PROVIDER = None
ICON_PATH = resource("icon.png")


class RockPhotoProvider(QgsProcessingProvider):
    def tr(self, string):
        return QCoreApplication.translate("RockPhotoProvider", string)

    def id(self):
        return PROVIDER_ID

    def name(self):
        return self.tr("RockPhoto")

    def longName(self):
        return self.tr("RockPhoto close-range photogrammetry")

    def icon(self):
        return QIcon(ICON_PATH)

    def svgIconPath(self):
        return ICON_PATH

    def loadAlgorithms(self):
        from rockphoto_plugin.processing.adjust_algorithm import AdjustAlgorithm
        from rockphoto_plugin.processing.deformation_algorithms import (
            CompareAlgorithm,
            ForecastAlgorithm,
            TsCheckAlgorithm,
        )
        from rockphoto_plugin.processing.detect_algorithm import DetectAlgorithm
        from rockphoto_plugin.processing.export_algorithm import ExportLayersAlgorithm
        from rockphoto_plugin.processing.pipeline_algorithm import PipelineAlgorithm
        from rockphoto_plugin.processing.plan_algorithm import PlanAlgorithm
        from rockphoto_plugin.processing.report_algorithm import ReportAlgorithm

        self.addAlgorithm(AdjustAlgorithm())
        self.addAlgorithm(PlanAlgorithm())
        self.addAlgorithm(CompareAlgorithm())
        self.addAlgorithm(ForecastAlgorithm())
        self.addAlgorithm(TsCheckAlgorithm())
        self.addAlgorithm(DetectAlgorithm())
        self.addAlgorithm(PipelineAlgorithm())
        self.addAlgorithm(ExportLayersAlgorithm())
        self.addAlgorithm(ReportAlgorithm())


def register_provider():
    """Register the ``rockphoto`` provider (once) and return it.

    Also installs the plugin translator so that algorithm names are translated
    when the provider is used without the GUI plugin (e.g. in qgis_process).
    """
    global _PROVIDER
    from rockphoto_plugin.translation import install_translator

    install_translator()
    registry = QgsApplication.processingRegistry()
    provider = registry.providerById(PROVIDER_ID)
    if provider is None:
        provider = RockPhotoProvider()
        if not registry.addProvider(provider):
            raise RuntimeError("could not register the Processing provider 'rockphoto'")
    _PROVIDER = provider
    return provider


def unregister_provider(provider=None):
    """Remove the ``rockphoto`` provider (the given one, or whatever is registered)."""
    global _PROVIDER
    registry = QgsApplication.processingRegistry()
    provider_id = provider.id() if provider is not None else PROVIDER_ID
    if registry.providerById(provider_id) is not None:
        registry.removeProvider(provider_id)
    _PROVIDER = None
