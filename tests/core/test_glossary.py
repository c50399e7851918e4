"""One Japanese term per concept (issue 9): every translation in the .ts
file uses the glossary's term and none of the variants it lists to avoid."""
import csv
import os
import re
import xml.etree.ElementTree as ET

import pytest

I18N = os.path.join(os.path.dirname(__file__), "..", "..", "i18n")


def _glossary():
    with open(os.path.join(I18N, "glossary_ja.csv"), newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _messages():
    root = ET.parse(os.path.join(I18N, "rockphoto_ja.ts")).getroot()
    for ctx in root.findall("context"):
        for m in ctx.findall("message"):
            yield (ctx.find("name").text, m.find("source").text or "",
                   m.find("translation").text or "")


@pytest.mark.parametrize("row", _glossary(), ids=lambda r: r["english"])
def test_translations_follow_the_glossary(row):
    avoid = [a for a in row["avoid"].split(";") if a]
    # a template's {fields} are names in the code, not words of the translation
    bad = [(c, s, t) for c, s, t in _messages()
           if any(a in re.sub(r"\{[^{}]*\}", "", t) for a in avoid)]
    assert not bad, "%s: use %s, not %s: %s" % (row["english"], row["japanese"], avoid, bad[:3])


#: phrases whose words a glossary entry's note (or the domain) gives another
#: rendering: "bundle adjustment" = バンドル調整, a "control target" is a
#: control point (基準点)
_RENDERED_APART = {"adjustment": r"bundle adjustment", "target": r"control target"}


@pytest.mark.parametrize("row", _glossary(), ids=lambda r: r["english"])
def test_engine_messages_use_the_glossary_terms(row):
    """An engine message (context EngineMessages) that names a glossary term
    says it with the glossary's Japanese."""
    term = re.compile(r"\b%s(?:s|\(s\))?\b" % re.escape(row["english"]).replace(r"\ ", "[- ]"),
                      re.I)
    bad = []
    for context, source, translation in _messages():
        if context != "EngineMessages":
            continue
        english = re.sub(r"\{[^{}]*\}", "", source)
        english = re.sub(_RENDERED_APART.get(row["english"], r"^\Z"), "", english, flags=re.I)
        if term.search(english) and row["japanese"] not in translation:
            bad.append((source, translation))
    assert not bad, "%s: say %s: %s" % (row["english"], row["japanese"], bad[:3])
