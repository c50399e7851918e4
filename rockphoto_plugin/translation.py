"""The plugin's translation (Qt .qm files in ``i18n/``), shared by the
plugin object and the Processing provider (which also runs without the GUI,
e.g. under qgis_process)."""
import os

from qgis.core import QgsSettings
from qgis.PyQt.QtCore import QCoreApplication, QLocale, QTranslator

from rockphoto_plugin.paths import I18N_DIR

#: the one translator installed for this process (shared by plugin and provider)
_TRANSLATOR = None


def user_locale():
    """Locale chosen in QGIS (``locale/userLocale``), else the system's, e.g. 'ja_JP'."""
    value = QgsSettings().value("locale/userLocale", QLocale().name())
    return str(value or QLocale().name() or "en")


def translation_file(locale=None):
    """Path of ``i18n/rockphoto_<locale>.qm`` for the locale (full name, then language)."""
    locale = locale or user_locale()
    for name in (locale, locale[:2]):
        path = os.path.join(I18N_DIR, "rockphoto_{}.qm".format(name))
        if os.path.exists(path):
            return path
    return None


def install_translator(locale=None):
    """Install the plugin's QTranslator once; return it, or None without a .qm file."""
    global _TRANSLATOR
    if _TRANSLATOR is not None:
        return _TRANSLATOR
    path = translation_file(locale)
    if path is None:
        return None
    translator = QTranslator()
    if translator.load(path) and QCoreApplication.installTranslator(translator):
        _TRANSLATOR = translator
    return _TRANSLATOR


def remove_translator():
    global _TRANSLATOR
    if _TRANSLATOR is not None:
        QCoreApplication.removeTranslator(_TRANSLATOR)
        _TRANSLATOR = None
