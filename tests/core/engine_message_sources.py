"""The engine's messages read from its sources with :mod:`ast`.

:func:`templates` gives every ``Message(QT_TRANSLATE_NOOP("EngineMessages",
"..."), field=value, ...)`` of the engine (``core``, ``app``, ``commands``,
``cli.py``); :func:`problems` every place where text for the user is still
built by hand: a string (literal, f-string, ``%`` or ``.format``) that
reaches a warning list, a raised error, a progress text, a log line or a
job's message, or that is put into a message as one of its values, instead of
a :class:`~rockphoto_plugin.core.messages.Message` made from a literal
template (``tests/core/test_engine_message_sources.py`` checks there is none).

``python tests/core/engine_message_sources.py`` lists both.
"""
import ast
import os
import re
import string
from dataclasses import dataclass

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ENGINE = ("rockphoto_plugin/core", "rockphoto_plugin/app", "rockphoto_plugin/commands",
          "rockphoto_plugin/cli.py")

#: exceptions whose text reaches the user when the engine makes them
USER_ERRORS = {"InputError", "AdjustmentError", "SiteError", "SheetIdentificationError",
               "ValueError", "RuntimeError"}
#: lists whose items the user reads (``result.warnings.append(...)``...)
MESSAGE_LISTS = ("warnings", "warn", "messages", "msgs", "problems", "missing", "reasons")

#: places that keep plain text, each with its reason ((path, code) -> reason)
EXCEPTIONS = {
    ("rockphoto_plugin/app/site_store.py", "str(exc)"):
        "the text of a sqlite3.IntegrityError: SQLite's own wording of a broken table "
        "constraint, which the store's checks prevent (a programming error, not the user's)",
}


@dataclass
class Template:
    path: str
    line: int
    template: str
    fields: tuple          # the keyword arguments given


@dataclass
class Problem:
    path: str
    line: int
    what: str
    code: str

    def __str__(self):
        return "%s:%d: %s: %s" % (self.path, self.line, self.what, self.code)


def _name(func):
    if isinstance(func, ast.Name):
        return func.id
    if isinstance(func, ast.Attribute):
        return func.attr
    if isinstance(func, ast.Subscript) and isinstance(func.slice, ast.Constant) \
            and isinstance(func.slice.value, str):          # out["warnings"]
        return func.slice.value
    return None


def _words(text):
    """Prose (a word and a space), not a name or a column ("stations[3]")."""
    return bool(re.search(r"[A-Za-z]{2}", text)) and " " in text.strip()


def _is_text(node):
    """A string built here: a literal with words, an f-string, ``%`` or
    ``.format`` on a literal, a concatenation with one."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return _words(node.value)
    if isinstance(node, ast.JoinedStr):
        return _words("".join(v.value for v in node.values if isinstance(v, ast.Constant)))
    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Mod, ast.Add)):
        return _is_text(node.left) or isinstance(node.op, ast.Add) and _is_text(node.right)
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
            and node.func.attr == "format":
        return _is_text(node.func.value)
    if isinstance(node, ast.IfExp):
        return _is_text(node.body) or _is_text(node.orelse)
    return False


def template_of(node):
    """The template of a ``Message(QT_TRANSLATE_NOOP("EngineMessages",
    "..."), ...)`` call, else None."""
    if not (isinstance(node, ast.Call) and _name(node.func) == "Message" and node.args):
        return None
    mark = node.args[0]
    if isinstance(mark, ast.Call) and _name(mark.func) == "QT_TRANSLATE_NOOP" \
            and len(mark.args) == 2 and all(isinstance(a, ast.Constant) and
                                            isinstance(a.value, str) for a in mark.args) \
            and mark.args[0].value == "EngineMessages":
        return mark.args[1].value
    return None


def fields_of(template):
    """The field names of a :meth:`str.format` template."""
    return {f for _, f, _, _ in string.Formatter().parse(template) if f is not None}


class _Reader(ast.NodeVisitor):
    def __init__(self, path, source):
        self.path, self.source = path, source
        self.templates, self.problems = [], []
        self.scopes = [{}]
        self.functions = {}

    def code(self, node):
        return " ".join((ast.get_source_segment(self.source, node) or "").split())[:160]

    def problem(self, node, what):
        code = self.code(node)
        if (self.path, code) not in EXCEPTIONS:
            self.problems.append(Problem(self.path, node.lineno, what, code))

    def visit_FunctionDef(self, node):
        assigns = {}
        for n in ast.walk(node):
            if isinstance(n, ast.Assign):
                for t in n.targets:
                    if isinstance(t, ast.Name):
                        assigns.setdefault(t.id, []).append(n.value)
            elif isinstance(n, ast.AugAssign) and isinstance(n.target, ast.Name) \
                    and isinstance(n.op, ast.Add):
                assigns.setdefault(n.target.id, []).append(n.value)
        self.scopes.append(assigns)
        self.generic_visit(node)
        self.scopes.pop()

    visit_AsyncFunctionDef = visit_FunctionDef

    def message(self, node, what, depth=0):
        """``node`` reaches the user: it must not be text built here (a
        variable: none of the texts assigned to it in the function)."""
        if isinstance(node, (ast.List, ast.Tuple)):
            for e in node.elts:
                self.message(e, what, depth)
        elif isinstance(node, (ast.ListComp, ast.GeneratorExp)):
            self.message(node.elt, what, depth)
        elif isinstance(node, ast.IfExp):
            self.message(node.body, what, depth)
            self.message(node.orelse, what, depth)
        elif isinstance(node, ast.Call) and _name(node.func) == "str" and node.args \
                and isinstance(node.args[0], ast.Name) \
                and node.args[0].id in ("exc", "err", "error", "e"):
            self.problem(node, what + " (the text of an error: message_of(exc) keeps its "
                         "template)")
        elif isinstance(node, ast.Call) and _name(node.func) in self.functions and depth < 3:
            for r in ast.walk(self.functions[_name(node.func)]):      # a helper's texts
                if isinstance(r, ast.Return) and r.value is not None:
                    self.message(r.value, what + " (returned by %s)" % _name(node.func),
                                 depth + 1)
        elif isinstance(node, ast.Name) and depth < 3:
            for value in self.scopes[-1].get(node.id, []):
                self.message(value, what, depth + 1)
        elif _is_text(node):
            self.problem(node, what + " built as text")

    def visit_Call(self, node):
        name, func = _name(node.func), node.func
        template = template_of(node)
        if name == "Message" and template is None:
            self.problem(node, "a Message whose template is no QT_TRANSLATE_NOOP"
                         "(\"EngineMessages\", literal)")
        if template is not None:
            given = tuple(k.arg for k in node.keywords)
            self.templates.append(Template(self.path, node.lineno, template, given))
            if set(given) != fields_of(template) or None in given:
                self.problem(node, "fields %s given %s" % (sorted(fields_of(template)),
                                                           sorted(map(str, given))))
            for k in node.keywords:
                self.message(k.value, "the value %s" % k.arg)
        elif name in USER_ERRORS and node.args:
            self.message(node.args[0], name)
        elif name in ("append", "extend") and isinstance(func, ast.Attribute) and node.args \
                and (_name(func.value) or "").endswith(MESSAGE_LISTS):
            self.message(node.args[0], "a %s item" % _name(func.value))
        elif name == "progress" and isinstance(func, ast.Attribute) and len(node.args) >= 2:
            self.message(node.args[1], "a progress text")
        elif name == "_say" and len(node.args) >= 2:
            self.message(node.args[1], "a log line")
        self.generic_visit(node)

    def visit_AugAssign(self, node):
        if isinstance(node.op, ast.Add) and (_name(node.target) or "").endswith(MESSAGE_LISTS):
            self.message(node.value, "a %s item" % _name(node.target))
        self.generic_visit(node)

    def visit_Assign(self, node):
        for t in node.targets:
            if (_name(t) or "") == "msg" or (_name(t) or "").endswith(MESSAGE_LISTS):
                self.message(node.value, "a message (%s = ...)" % _name(t))
        self.generic_visit(node)



def _files(repo, dirs):
    for d in dirs:
        full = os.path.join(repo, d)
        if full.endswith(".py"):
            yield full
            continue
        for root, _, files in sorted(os.walk(full)):
            for f in sorted(files):
                if f.endswith(".py") and not (f == "messages.py" and root.endswith("core")):
                    yield os.path.join(root, f)


def read(repo=REPO, dirs=ENGINE):
    """(templates, problems) of the engine's sources (``dirs`` in ``repo``)."""
    templates, problems = [], []
    for full in _files(repo, dirs):
        rel = os.path.relpath(full, repo)
        with open(full, encoding="utf-8") as fh:
            source = fh.read()
        r = _Reader(rel, source)
        tree = ast.parse(source, rel)
        r.functions = {n.name: n for n in ast.walk(tree)
                       if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))}
        r.visit(tree)
        templates += r.templates
        problems += r.problems
    return templates, problems


if __name__ == "__main__":
    t, p = read()
    print("%d templates (%d distinct)" % (len(t), len({x.template for x in t})))
    for x in p:
        print(x)
