"""Every message template of the engine comes out in Japanese (issue 16.9):
the templates are read from the engine's sources (tests/core/
engine_message_sources.py), filled with sample values and rendered through
Qt's translation with the compiled Japanese catalogue; the translation must
be Japanese and keep every value.  (That each template is in the .ts file
with its fields is checked without QGIS in
tests/core/test_engine_message_sources.py.)"""
import os
import re
import string
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "core"))
from engine_message_sources import read  # noqa: E402


@pytest.fixture(scope="module")
def japanese(qgis_app):
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.translation import translation_file

    tr = QTranslator()
    assert tr.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(tr)
    yield
    QCoreApplication.removeTranslator(tr)


def _samples(template):
    """Distinct sample values: 7, 8... for integers, 1.25... for numeric
    formats, T01... for the rest."""
    values, k = {}, 0
    for _, f, spec, _ in string.Formatter().parse(template):
        if f is None or f in values:
            continue
        k += 1
        spec = spec or ""
        values[f] = (6 + k if spec.endswith("d") else 1.25 * k
                     if re.search(r"[eEfFgG%]$", spec) else "T%02d" % k)
    return values


def test_every_template_renders_in_japanese(japanese):
    from qgis.PyQt.QtCore import QCoreApplication

    from rockphoto_plugin.core.messages import Message
    templates = sorted({t.template for t in read()[0]})
    assert len(templates) > 350
    bad = []
    for t in templates:
        values = _samples(t)
        m = Message(t, **values)
        text = m.render(QCoreApplication.translate)
        prose = re.search(r"[A-Za-z]{3,}", re.sub(r"\{[^{}]*\}|--[\w-]+", "", t))
        if prose and not any(ord(ch) > 0x3000 for ch in text):
            bad.append("not Japanese: %s -> %s" % (m, text))
        lost = [v for v in values.values() if isinstance(v, str) and v not in text]
        if lost:
            bad.append("lost %s: %s -> %s" % (lost, m, text))
    assert not bad, "\n".join(bad)


def test_a_message_in_a_message_is_translated(japanese):
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.photos import read_photo
    from rockphoto_plugin.gui.engine_messages import localize
    with pytest.raises(InputError) as e:
        read_photo("/nonexistent/IMG_1.JPG")
    text = localize(e.value)
    assert text.startswith("/nonexistent/IMG_1.JPG: ") and text != str(e.value), text
    assert any(ord(ch) > 0x3000 for ch in text), text
