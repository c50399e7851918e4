"""The report's language: Qt translation of its fixed texts (context
``RockPhotoReport``, marked with ``QT_TRANSLATE_NOOP`` so that pylupdate5
files them), numbers with units and dates in the user's time zone.

The language is the report's own (``--lang``), not necessarily that of the
QGIS interface: :class:`ReportTexts` loads the plugin's ``.qm`` file for it
and asks that translator directly.
"""
import contextlib
import datetime as _dt
import math

from qgis.PyQt.QtCore import QCoreApplication, QT_TRANSLATE_NOOP, QTranslator

from rockphoto_plugin.core.units import _finite, format_length
from rockphoto_plugin.translation import translation_file, user_locale

CONTEXT = "RockPhotoReport"
LANGUAGES = ("ja", "en")


def default_language():
    """The plugin's report language setting, else the QGIS locale's (ja or en)."""
    from qgis.core import QgsSettings
    value = str(QgsSettings().value("rockphoto/report_language", "") or "")
    if value in LANGUAGES:
        return value
    return "ja" if user_locale().startswith("ja") else "en"


class ReportTexts:
    """Translate the report's texts into ``lang`` ("ja" or "en")."""

    def __init__(self, lang):
        if lang not in LANGUAGES:
            raise ValueError(lang)
        self.lang = lang
        self._translator = None
        if lang != "en":
            path = translation_file(lang)
            tr = QTranslator()
            if path and tr.load(path):
                self._translator = tr

    def __call__(self, text):
        if self._translator is None:
            return text
        # (PyQt passes a str as ASCII to the const char* of QTranslator.translate)
        return self._translator.translate(CONTEXT, text.encode("utf-8")) or text

    @contextlib.contextmanager
    def engine_language(self):
        """While the block runs, the engine's messages come out in the
        report's language (its translator installed; the English report
        shows them as they are)."""
        if self._translator is None:
            yield
            return
        QCoreApplication.installTranslator(self._translator)
        try:
            yield
        finally:
            QCoreApplication.removeTranslator(self._translator)

    def engine(self, message):
        """An engine message (warning) in the report's language."""
        from rockphoto_plugin.core.messages import render
        if self.lang == "en":
            return render(message)
        from rockphoto_plugin.gui.engine_messages import localize
        with self.engine_language():
            return localize(message)

    # --- numbers and dates ------------------------------------------------------------
    @staticmethod
    def mm(value, decimals=1):
        v = _finite(value)
        return "—" if v is None else "%.*f mm" % (decimals, v)

    @staticmethod
    def number(value, decimals=2):
        v = _finite(value)
        return "—" if v is None else "%.*f" % (decimals, v)

    @staticmethod
    def length(metres):
        return format_length(metres)

    @staticmethod
    def px(value):
        v = _finite(value)
        if v is None:
            return "—"
        return "%.*f px" % (max(2, 1 - math.floor(math.log10(abs(v)))) if v else 2, v)

    def date(self, value):
        """A date in the user's time zone (the machine's)."""
        if value is None:
            return "—"
        if isinstance(value, _dt.datetime):
            value = value.astimezone() if value.tzinfo else value
            return value.strftime("%Y-%m-%d")
        return str(value)

    def date_time(self, value):
        if value is None:
            return "—"
        local = value.astimezone() if value.tzinfo else value
        return local.strftime("%Y-%m-%d %H:%M ") + (local.tzname() or "")

    def yes_no(self, flag):
        return self(QT_TRANSLATE_NOOP("RockPhotoReport", "yes")) if flag else \
            self(QT_TRANSLATE_NOOP("RockPhotoReport", "no"))

    def list_sep(self):
        return "、" if self.lang == "ja" else ", "

    def join(self, items):
        return self.list_sep().join(str(i) for i in items)
