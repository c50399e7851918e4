"""RockPhoto: close-range photogrammetry for rock-slope monitoring.

This package is at the same time a QGIS plugin (``classFactory`` below) and a
plain Python package: the engine (``rockphoto_plugin.core``) and the command line
(``rockphoto_plugin.cli``) must import without QGIS, so nothing here imports
``qgis`` at module level.
"""


def classFactory(iface):  # noqa: N802 - name required by QGIS
    """Entry point QGIS calls to create the plugin (``iface`` is None in qgis_process)."""
    from rockphoto_plugin.plugin import RockPhotoPlugin

    return RockPhotoPlugin(iface)
