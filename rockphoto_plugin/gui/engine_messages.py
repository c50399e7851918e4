"""The engine's warnings and errors in the user's language.

The engine (no Qt) words its messages in English as
:class:`~rockphoto_plugin.core.messages.Message` objects that carry their
template (marked ``QT_TRANSLATE_NOOP("EngineMessages", ...)``, which
``pylupdate5`` extracts from the engine's sources) and their values.  The
desktop and Processing translate them here, by template, through Qt's
translation; nothing recognises the English text again.

``tests/core/test_engine_message_sources.py`` checks that the engine builds
every message that way; ``tests/qgis/test_engine_message_translations.py``
that each template has its Japanese translation.
"""
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.core.messages import from_json, render


def localize(message):
    """``message`` in the user's language: a Message (or an exception
    carrying one, or a message stored as :func:`~.messages.to_json` gave it)
    translated by its template; plain text is shown as it is."""
    if isinstance(message, dict):
        message = from_json(message)
    return render(message, QCoreApplication.translate)
