"""The engine's warnings and errors in the user's language.

The engine (no Qt) words its messages in English.  The desktop and
Processing show them translated: each is recognised by its template in
:mod:`.engine_catalogue`, whose ``{name}`` parts carry the variable parts
(names, numbers), and the template goes through Qt's translation (context
``EngineMessages``).  A message no template knows is shown as it is.

``tests/qgis/test_engine_message_coverage.py`` reads the engine's sources
and checks that every message built there is known and comes out
translated; ``tests/qgis/test_engine_messages.py`` does the same for the
messages of real runs.
"""
import re

from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.core.errors import location

from .engine_catalogue import CLAUSES, MESSAGES

translate = QCoreApplication.translate       # the name pylupdate5 looks for


def _english(context, text):
    return text


#: the parts that are optional clauses at the end of a list: what they can be
_PARTS = {"msg_more": r"(?: and \d+ more)?",
          "msg_hint": r"(?:; the columns must be separated by commas)?"}


def _pattern(template):
    """The regular expression of an English template: its literal text
    exactly, each ``{name}`` any text (as little as possible)."""
    out = []
    for literal, name in re.findall(r"((?:[^{}]|\{\{|\}\})*)(?:\{(\w+)\}|\Z)", template):
        out.append(re.escape(literal.replace("{{", "{").replace("}}", "}")))
        if name:
            out.append("(?P<%s>%s)" % (name, _PARTS.get(name, ".*?")))
    return re.compile("".join(out) + r"\Z", re.S)


def _compile():
    entries = []
    for entry in MESSAGES + CLAUSES:
        english = entry(_english)
        literal = len(re.sub(r"\{\w+\}", "", english))
        entries.append((literal, _pattern(english), entry, entry in CLAUSES))
    # the most specific first: a template with more literal text wins over a
    # shorter one that would also match (e.g. "photo '{photo}': {msg}")
    entries.sort(key=lambda e: -e[0])
    return ([(p, e) for _, p, e, _ in entries], [n for n, _, _, _ in entries],
            [c for _, _, _, c in entries])


#: (compiled pattern, entry) of every catalogue message, most specific first;
#: the number of literal characters of each; whether it is a clause
_COMPILED, _LITERAL, _CLAUSE = _compile()


def _list(value, sep):
    """A list of messages joined by ``sep`` (which may hold ``sep``
    themselves), each translated: the longest known run of parts at a time."""
    parts, out, i = value.split(sep), [], 0
    while i < len(parts):
        for j in range(len(parts), i, -1):
            known = _match(sep.join(parts[i:j]), True)
            if known is not None or j == i + 1:
                out.append(known[0] if known is not None else parts[i])
                i = j
                break
    return sep.join(out)


def _part(name, value):
    """(text, literal characters recognised) of a variable part: a message or
    clause of its own (``msg...``) translated, a list of them (``msgs...``
    joined by "; ", ``msgl...`` by ", ") likewise."""
    if name.startswith("msgs"):
        return _list(value, "; "), 0
    if name.startswith("msgl"):
        return _list(value, ", "), 0
    if name.startswith("msg") and value:
        return _text(value, True)
    return value, 0


def _match(text, clauses=False):
    """(translation, literal characters recognised) when a template matches
    all of ``text`` (a clause's only when ``clauses``: a part of a
    message), else None."""
    for (pattern, entry), literal, clause in zip(_COMPILED, _LITERAL, _CLAUSE):
        if clause and not clauses:
            continue
        m = pattern.match(text)
        if m:
            parts, score = {}, literal
            for k, v in m.groupdict().items():
                parts[k], s = _part(k, v)
                score += s
            try:
                return entry(translate).format(**parts), score
            except (KeyError, IndexError, ValueError):     # a broken translation
                return entry(_english).format(**parts), score
    return None


def _where(path, line, field):
    return location(path, line, field, translate("EngineMessages", "field '{0}': "))


_LOCATED = re.compile(r"field '(?P<field>[^']*)': (?P<problem>.*)\Z", re.S)


def _text(text, clauses=False):
    """(translation, literal characters recognised) of a message: the whole
    when a template knows it, or its tail after a location (``file:line:
    field 'x': ``, as a bad-input error forwarded as text has it) — whichever
    recognises more of it; else the text as it is."""
    best = _match(text, clauses) or (text, 0)
    start = 0
    while True:
        k = text.find(": ", start)
        if k < 0:
            return best
        head, tail = text[:k + 2], text[k + 2:]
        m = _LOCATED.match(tail)
        if m:
            problem = _match(m.group("problem"), clauses)
            score = problem[1] + len("field '': ") if problem is not None else 0
            if score > best[1]:
                best = (head + _where(None, None, m.group("field")) + problem[0], score)
        elif tail:
            known = _match(tail, clauses)
            if known is not None and known[1] > best[1]:
                best = (head + known[0], known[1])
        start = k + 1


def localize(message):
    """``message`` (text or exception) translated when a template knows it,
    else unchanged.  A bad-input error keeps its file and line; its field
    and problem are translated."""
    problem = getattr(message, "problem", None)
    if problem is not None:                      # an InputError: path, line, field, problem
        return _where(message.path, message.line, message.field) + _text(problem)[0]
    return _text(str(message))[0]
