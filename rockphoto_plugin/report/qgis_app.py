"""A QGIS application for the command line's ``report`` (headless,
``QT_QPA_PLATFORM=offscreen``), or the one already running."""
import os

_APP = None


def qgis_application():
    """The running QgsApplication, or a headless one started for this process."""
    global _APP
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.core import QgsApplication
    if QgsApplication.instance() is None:
        _APP = QgsApplication([], False)
        _APP.initQgis()
    return QgsApplication.instance()
