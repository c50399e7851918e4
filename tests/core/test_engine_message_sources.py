"""The engine's messages carry their template (issue 16.9): read from the
sources with ``ast``, every text that reaches the user (a warning, a raised
error, a progress text, a log line, a job's message, a value put into a
message) is a ``Message(QT_TRANSLATE_NOOP("EngineMessages", "literal"),
...)`` given exactly its template's fields, and every template has a
finished Japanese translation in ``i18n/rockphoto_ja.ts`` that keeps all its
fields (``make i18n-update`` extracts them; fill the new entries with
``tools/fill_ts.py``)."""
import os
import pickle
import re
import string
import xml.etree.ElementTree as ET

import pytest

from engine_message_sources import REPO, read

from rockphoto_plugin.core.errors import AdjustmentError, InputError
from rockphoto_plugin.core.messages import (QT_TRANSLATE_NOOP, Message, MessageList,
                                            message_of, render, stored_warnings,
                                            with_templates)

TS = os.path.join(REPO, "i18n", "rockphoto_ja.ts")


@pytest.fixture(scope="module")
def sources():
    return read()


def _japanese():
    out = {}
    for ctx in ET.parse(TS).getroot().findall("context"):
        if ctx.find("name").text == "EngineMessages":
            for m in ctx.findall("message"):
                tr = m.find("translation")
                out[m.find("source").text] = None if tr.get("type") else tr.text
    return out


def _specs(template):
    """The fields of a template with their conversions and formats."""
    return sorted((f, c or "", s or "") for _, f, s, c in string.Formatter().parse(template)
                  if f is not None)


def test_the_reader_finds_the_messages(sources):
    """A guard against a reader that silently finds nothing."""
    templates, _ = sources
    assert len({t.template for t in templates}) > 350
    paths = {t.path.split("/")[1] for t in templates}
    assert {"core", "app", "commands"} <= paths


def test_no_message_is_built_as_text(sources):
    _, problems = sources
    assert not problems, "text for the user built by hand (write a Message):\n" + \
        "\n".join(map(str, problems))


def test_the_reader_sees_text_built_by_hand(tmp_path):
    """The check fails on the forms it is meant to catch."""
    src = tmp_path / "rockphoto_plugin" / "core"
    src.mkdir(parents=True)
    (src / "bad.py").write_text(
        "def f(warnings, name, exc):\n"
        "    warnings.append('photo %s is bad' % name)\n"
        "    warnings.append(f'photo {name} is bad')\n"
        "    raise InputError(str(exc))\n"
        "def g(warnings, name):\n"
        "    why = 'too few rays left'\n"
        "    warnings.append(Message(QT_TRANSLATE_NOOP('EngineMessages', '{a}: {why}'),\n"
        "                            a=name, why=why))\n"
        "    warnings.append(Message(QT_TRANSLATE_NOOP('EngineMessages', '{a}'), b=name))\n")
    _, problems = read(str(tmp_path), ("rockphoto_plugin/core",))
    whats = [p.what for p in problems]
    assert len(problems) == 5, whats


def test_every_template_is_translated_with_its_fields(sources):
    templates, _ = sources
    japanese = _japanese()
    missing = sorted({t.template for t in templates if not japanese.get(t.template)})
    assert not missing, "untranslated (make i18n-update, fill i18n/rockphoto_ja.ts):\n" + \
        "\n".join(missing)
    lost = [(t.template, japanese[t.template]) for t in templates
            if _specs(t.template) != _specs(japanese[t.template])]
    assert not lost, lost
    bad = [(t, j) for t, j in japanese.items() if j and _specs(t) != _specs(j)]
    assert not bad, bad


def test_every_template_renders(sources):
    """Each template formats with sample values of its kind (a number for a
    numeric format, text otherwise) and gives the same English through
    ``render``."""
    for t in {t.template for t in sources[0]}:
        values = {}
        for _, f, spec, _ in string.Formatter().parse(t):
            if f is not None:
                values[f] = 7 if (spec or "")[-1:] in ("d",) else \
                    1.25 if re.search(r"[eEfFgG%]$", spec or "") else "T01"
        m = Message(t, **values)
        assert render(m) == str(m) == t.format(**values)


def test_errors_carry_their_message():
    problem = Message(QT_TRANSLATE_NOOP("EngineMessages", "'{value}' is not a number"),
                      value="abc")
    err = InputError(problem, path="/d/cameras.csv", line=3, field="c_mm")
    assert str(err) == "/d/cameras.csv:3: field 'c_mm': 'abc' is not a number"
    assert message_of(err).template == "{path}:{line}: field '{field}': {problem}"
    assert message_of(err).values["problem"] is problem
    back = pickle.loads(pickle.dumps(err))
    assert str(back) == str(err) and back.line == 3 and back.problem.template == problem.template
    from rockphoto_plugin.app.site_store import SiteError
    site_err = pickle.loads(pickle.dumps(SiteError(problem, path="/d/site.gpkg")))
    assert isinstance(site_err, SiteError)
    assert str(site_err) == "/d/site.gpkg: 'abc' is not a number"
    assert str(InputError(problem)) == "'abc' is not a number"
    assert message_of(AdjustmentError(problem)) is problem
    assert message_of(ValueError("plain")) == "plain"
    fake = {"EngineMessages": {"'{value}' is not a number": "'{value}' は数値ではありません",
                               "{path}:{line}: field '{field}': {problem}":
                                   "{path}:{line}: 項目 '{field}'：{problem}"}}
    ja = render(err, lambda c, t: fake[c].get(t, t))
    assert ja == "/d/cameras.csv:3: 項目 'c_mm'：'abc' は数値ではありません"


def test_stored_warnings_keep_their_templates():
    w = Message(QT_TRANSLATE_NOOP("EngineMessages", "photo '{photo}' {unknown}"),
                photo="IMG_1", unknown=MessageList(["X0", "Y0"], ", "))
    import json
    data = json.loads(json.dumps(with_templates({"warnings": [w, "plain"], "n": 1})))
    assert data["warnings"] == [str(w), "plain"]
    back = stored_warnings(data)
    assert back[0].template == w.template and str(back[0]) == str(w) and back[1] == "plain"
    assert stored_warnings({"warnings": ["old run"]}) == ["old run"]
    import numpy as np
    odd = Message(QT_TRANSLATE_NOOP("EngineMessages", "sigma0 is {sigma0:.1f}, {n} photos"),
                  sigma0=np.float32("nan"), n=np.int64(3))
    text = json.dumps(with_templates({"warnings": [odd]}), allow_nan=False)
    again = stored_warnings(json.loads(text))[0]
    assert again.template == odd.template and str(again) == str(odd) == "sigma0 is nan, 3 photos"
