"""Every message the engine builds for the user is known to the desktop's
catalogue and comes out in Japanese (issue 9: "every string translatable —
labels, options, log lines and error messages").

The messages are read from the engine's sources (``engine_message_sites``:
every InputError / AdjustmentError / SiteError text, every raised
ValueError, every warning appended to a result), rebuilt with sample
values, and must match a template of ``gui/engine_catalogue.py``; with the
Japanese translation loaded they must come out in Japanese with their
sample names and numbers.  A message added to the engine later fails here
until its template and translation are added (``make i18n-update``, fill
``i18n/rockphoto_ja.ts``, ``make translations``).
"""
import ast
import os
import re
import xml.etree.ElementTree as ET

import pytest

from engine_message_sites import REPO, message_sites

#: sites whose text is not translated, each with the reason (path, code)
EXCEPTIONS = {
    ("rockphoto_plugin/app/site_store.py", "str(exc)"):
        "the text of a sqlite3.IntegrityError: SQLite's own wording of a broken table "
        "constraint, which the store's checks prevent (a programming error, not the user's)",
    ("rockphoto_plugin/core/pipeline.py", "*res[1:]"):
        "an InputError raised in a detection worker, rebuilt from its arguments in the "
        "caller: the same message as the worker's own (covered where it is raised)",
}
#: the client report's messages are core.messages.Message (their template carried, the
#: catalogue lists it): this reader does not read Message(...) yet
EXCEPTIONS.update({
    ("rockphoto_plugin/app/report_content.py", code): "a Message carrying its template"
    for code in (
        'Message(QT_TRANSLATE_NOOP( "EngineMessages", "the site has no adjusted epoch: adjust '
        'one first"))',
        'Message(QT_TRANSLATE_NOOP( "EngineMessages", "the site has no epoch \'{epoch}\' (it '
        'has: {names})"), epoch=name, names=", ".join(known) or "none")',
        'Message(QT_TRANSLATE_NOOP( "EngineMessages", "this epoch folder is not one of the '
        'comparison\'s " "epochs ({epochs})"), epochs=", ".join([cmp.reference] + '
        'sorted(cmp.paths)))',
        'Message(QT_TRANSLATE_NOOP( "EngineMessages", "the first epoch folder must be the '
        'comparison\'s reference " "epoch \'{reference}\'"), reference=cmp.reference)',
        'Message(QT_TRANSLATE_NOOP( "EngineMessages", "give the compare output folder of these '
        'epochs"))')})

TS = os.path.join(REPO, "i18n", "rockphoto_ja.ts")


@pytest.fixture(scope="module")
def sites():
    return list(message_sites())


@pytest.fixture(scope="module")
def japanese(qgis_app):
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.translation import translation_file

    tr = QTranslator()
    assert tr.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(tr)
    yield
    QCoreApplication.removeTranslator(tr)


def _templates():
    from rockphoto_plugin.gui.engine_catalogue import CLAUSES, MESSAGES
    from rockphoto_plugin.gui.engine_messages import _english
    return [m(_english) for m in MESSAGES], [c(_english) for c in CLAUSES]


def _matching(text):
    from rockphoto_plugin.gui.engine_messages import _COMPILED
    return [p for p, _ in _COMPILED if p.match(text)]


def test_the_sources_hold_the_messages(sites):
    """The reader finds the engine's messages (a guard against a reader
    that silently finds nothing)."""
    assert len(sites) > 200
    kinds = {s.kind for s in sites}
    assert {"InputError", "AdjustmentError", "SiteError", "ValueError", "warning"} <= kinds


def test_every_engine_message_is_in_the_catalogue(qgis_app, sites):
    unknown = ["%s [%s] %s" % (s.where, s.kind, s.sample) for s in sites
               if s.sample is not None and not _matching(s.sample)]
    assert not unknown, "messages without a template in gui/engine_catalogue.py:\n" + \
        "\n".join(unknown)


def test_every_message_that_is_no_literal_is_forwarded_or_excepted(sites):
    """A message made of no literal forwards an engine message made elsewhere
    (the text of a caught engine error, a *_warning function's text: those
    are sites of their own), or is one of the listed exceptions."""
    loose = ["%s [%s] %s" % (s.where, s.kind, s.code) for s in sites
             if s.sample is None and s.forwarded is None
             and (s.path, s.code) not in EXCEPTIONS]
    assert not loose, "messages the test cannot read (add a literal, or an exception with " \
        "its reason):\n" + "\n".join(loose)
    stale = [k for k in EXCEPTIONS
             if not any((s.path, s.code) == k and s.sample is None for s in sites)]
    assert not stale, ("exceptions that no longer exist", stale)


def _marked_templates():
    """The EngineMessages templates the sources mark with QT_TRANSLATE_NOOP (the
    core.messages.Message of the client report: used where they are marked)."""
    out = set()
    for d in ("core", "app", "report"):
        for root, _, files in os.walk(os.path.join(REPO, "rockphoto_plugin", d)):
            for f in files:
                if f.endswith(".py"):
                    with open(os.path.join(root, f), encoding="utf-8") as fh:
                        tree = ast.parse(fh.read())
                    out |= {n.args[1].value for n in ast.walk(tree)
                            if isinstance(n, ast.Call) and getattr(n.func, "id", "")
                            == "QT_TRANSLATE_NOOP" and len(n.args) == 2
                            and isinstance(n.args[0], ast.Constant)
                            and n.args[0].value == "EngineMessages"
                            and isinstance(n.args[1], ast.Constant)}
    return out


def test_every_template_is_still_used(qgis_app, sites):
    """No stale template: each message template matches a message of the
    sources, each clause's text is in the sources."""
    messages, clauses = _templates()
    from rockphoto_plugin.gui.engine_messages import _pattern
    samples = [s.sample for s in sites if s.sample is not None]
    marked = _marked_templates()
    unused = [t for t in messages if t not in marked
              and not any(_pattern(t).match(m) for m in samples)]
    assert not unused, ("templates no engine message matches", unused)
    literals = []
    for d in ("core", "app"):
        for root, _, files in os.walk(os.path.join(REPO, "rockphoto_plugin", d)):
            for f in files:
                if f.endswith(".py"):
                    with open(os.path.join(root, f), encoding="utf-8") as fh:
                        tree = ast.parse(fh.read())
                    literals += [n.value for n in ast.walk(tree)
                                 if isinstance(n, ast.Constant) and isinstance(n.value, str)]
    for t in clauses:
        longest = max(re.split(r"\{\w+\}", t), key=len).strip(" '")
        assert any(longest in v for v in literals), ("clause not in the engine's sources", t)


def test_engine_messages_come_out_in_japanese(japanese, sites):
    from rockphoto_plugin.gui.engine_messages import localize
    bad = []
    for s in sites:
        if s.sample is None:
            continue
        text = localize(s.sample)
        lost = [v for v in s.values if v not in text]
        if text == s.sample or not any(ord(ch) > 0x3000 for ch in text) or lost:
            bad.append("%s: %s -> %s (lost: %s)" % (s.where, s.sample, text, lost))
    assert not bad, "\n".join(bad)


def test_bad_input_keeps_its_place(japanese, sites):
    """An InputError / SiteError problem keeps its file, line and field,
    also when the error is forwarded as text (a warning of ``str(exc)``)."""
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.gui.engine_messages import localize
    for s in sites:
        if s.sample is None or s.kind not in ("InputError", "SiteError"):
            continue
        err = InputError(s.sample, path="/data/cameras.csv", line=3, field="c_mm")
        problem = localize(s.sample)
        assert localize(err) == "/data/cameras.csv:3: 項目 'c_mm'：" + problem, s.where
        as_text = localize(str(err))
        assert as_text.startswith("/data/cameras.csv:3: ") and as_text != str(err), \
            (s.where, as_text)
        assert all(v in as_text for v in s.values), (s.where, as_text)


def test_parts_that_are_messages_are_translated(japanese):
    """A part that is a message of its own comes out translated too."""
    from rockphoto_plugin.gui.engine_messages import localize
    text = localize("photo 'IMG_1': cannot read the photo (not a JPEG/TIFF/PNG image, or "
                    "corrupt)")
    assert text == "写真 'IMG_1'：写真を読み込めません（JPEG/TIFF/PNG 画像でないか、壊れています）"
    text = localize("/site/IMG_2.jpg: no camera for this photo (pixel size unknown: no "
                    "focal-plane resolution in the EXIF and camera 'X Y' is not in the camera "
                    "table (cameras.csv); focal length unknown: no FocalLength in the EXIF; "
                    "enter c_mm (the lens's focal length) by hand); add one in the camera "
                    "table and choose it")
    assert "EXIF" in text and "unknown" not in text and "/site/IMG_2.jpg" in text, text
    text = localize("12 target(s) are seen under an intersection angle below 3° (weak "
                    "geometry): T1, T2 and 2 more")
    assert text.endswith("T1, T2 ほか 2 点"), text


def test_translations_keep_every_placeholder():
    """Each EngineMessages translation is finished and has the {names} of its
    English, and every template of the catalogue is in the .ts file."""
    root = ET.parse(TS).getroot()
    sources = {}
    for ctx in root.findall("context"):
        if ctx.find("name").text != "EngineMessages":
            continue
        for m in ctx.findall("message"):
            src, tr = m.find("source").text, m.find("translation")
            sources[src] = tr.text
            assert tr.get("type") is None and tr.text, ("untranslated", src)
            assert sorted(re.findall(r"\{\w*\}", src)) == \
                sorted(re.findall(r"\{\w*\}", tr.text)), (src, tr.text)
    messages, clauses = _templates()
    missing = [t for t in messages + clauses if t not in sources]
    assert not missing, ("run make i18n-update and translate", missing)
