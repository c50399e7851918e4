"""Where the plugin's data files are.  In an installed plugin (``make
package``, ``make dev-install``) ``resources/`` and ``i18n/`` sit beside the
code; in the source tree they are at the repository's top level, with
``metadata.txt`` (the layout of the design card)."""
import os

PLUGIN_DIR = os.path.dirname(os.path.abspath(__file__))


def _data_dir(name):
    inside = os.path.join(PLUGIN_DIR, name)
    if os.path.isdir(inside):
        return inside
    return os.path.join(os.path.dirname(PLUGIN_DIR), name)


RESOURCES_DIR = _data_dir("resources")
I18N_DIR = _data_dir("i18n")


def resource(name):
    """Path of a file in ``resources/``."""
    return os.path.join(RESOURCES_DIR, name)
