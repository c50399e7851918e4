"""The messages the engine words for the user, read from its sources.

``message_sites()`` parses ``rockphoto_plugin/core`` and ``rockphoto_plugin/app``
with :mod:`ast` and yields every message built for the user:

* the text of an ``InputError`` / ``AdjustmentError`` / ``SiteError`` /
  ``SheetIdentificationError`` made anywhere (raised, kept, returned), and of
  a raised ``ValueError`` / ``RuntimeError``;
* every ``<...>warnings.append(...)`` / ``warn.append(...)`` and the texts a
  ``*_warning`` function returns;
* the progress texts (``feedback.progress(f, "...")``), the pipeline's log
  lines (``_say(feedback, "...")``) and the jobs' one-line messages
  (``msg = "..."``, ``<...>messages.append("...")``) built from a literal.

Each message is rebuilt from its literal (``"..." % (...)``, f-strings,
``"...".format(...)``, implicit and explicit concatenation, a variable set
in the same function, both arms of ``a if c else b``) with every variable
part filled by a distinct sample value (strings ``T01``, ``T02``..., integers
``7``, ``8``..., floats formatted as the code formats them).  A message whose
text is not a literal at all (``str(exc)``, a variable passed in) is yielded
with ``sample=None``: it forwards a message made elsewhere.

``python tests/qgis/engine_message_sites.py`` lists them.
"""
import ast
import itertools
import os
import re
from dataclasses import dataclass, field
from typing import List, Optional

REPO = os.path.join(os.path.dirname(__file__), "..", "..")
ENGINE_DIRS = ("rockphoto_plugin/core", "rockphoto_plugin/app")

#: exception classes whose text the user reads, made anywhere
USER_ERRORS = {"InputError", "AdjustmentError", "SiteError", "SheetIdentificationError"}
#: built-in exceptions whose text the user reads when raised by the engine
RAISED_ERRORS = {"ValueError", "RuntimeError"}
#: exceptions whose text, forwarded (``str(exc)``), is a message of the engine
#: (each raise of theirs is a site of its own)
ENGINE_ERRORS = USER_ERRORS | RAISED_ERRORS | {"MemoryError"}


@dataclass
class Site:
    path: str                       # relative to the repo
    line: int
    kind: str                       # the exception class, or "warning"
    sample: Optional[str]           # the message with sample values; None: not a literal
    values: List[str] = field(default_factory=list)   # the sample values in it
    code: str = ""                  # the message's expression in the source
    forwarded: Optional[str] = None  # not a literal: where the message comes from

    @property
    def where(self):
        return "%s:%d" % (self.path, self.line)


class _Samples:
    """Distinct sample values: T01, T02... for text, 7, 8... for integers,
    0.25, 0.375... for floats (formatted by the code's own format)."""

    def __init__(self):
        self.n_str = itertools.count(1)
        self.n_int = itertools.count(7)
        self.n_float = itertools.count(1)

    def text(self):
        return "T%02d" % next(self.n_str)

    def integer(self):
        n = next(self.n_int)
        return n + 1 if n in (10, 100) else n       # avoid 10 ("1" and "0" are in others)

    def real(self):
        return 0.25 + 0.125 * next(self.n_float)


_PERCENT = re.compile(r"%(?:\((\w+)\))?([-+ #0]*)(\d+|\*)?(?:\.(\d+))?([diouxXeEfFgGcrsa%])")


#: placeholder names after the word in front of them
_NOUNS = {w: w for w in ("photo", "target", "camera", "epoch", "line", "bar", "datum", "run",
                         "rule", "family", "source", "channel", "polarity", "centre", "pair",
                         "row", "column", "key", "parameter", "controls", "weakest", "worst",
                         "found", "known", "shape", "dictionary")}
_NOUNS.update({"photos": "photos", "targets": "targets", "points": "names", "parameters": "a",
               "and": "b", "by": "d", "got": "v", "not": "v", "use": "known", "median": "m",
               "than": "k", "ring": "ring"})


class _Unresolved(Exception):
    pass


class _Builder:
    """Evaluates a message expression: the alternative texts it can take,
    each variable part filled with a sample value (or, with
    ``placeholders``, written ``{name}``)."""

    def __init__(self, assigns, functions, placeholders=False):
        self.assigns = assigns                  # name -> [value nodes] in the function
        self.functions = functions              # the module's functions: name -> node
        self.placeholders = placeholders
        self.samples = _Samples()
        self.values = []
        self.n_placeholder = itertools.count(1)

    def _fill(self, conv, spec, before, arg=None):
        """The text of one variable part: ``conv`` its conversion (s, r, d,
        f...), ``spec`` its format, ``before`` the text in front of it,
        ``arg`` its expression."""
        if self.placeholders:
            return self._placeholder(conv, before, arg)
        if conv in "diouxXc":
            v = self.samples.integer()
        elif conv in "eEfFgG":
            v = self.samples.real()
        else:
            v = self.samples.text()
        text = repr(v) if conv == "r" else (spec(v) if spec else str(v))
        self.values.append(text.strip("'"))
        return text

    def _placeholder(self, conv, before, arg):
        """``{name}``: ``msg`` for an exception's text, else named after the
        word in front of it or the kind of value."""
        word = re.findall(r"[A-Za-z]+", before[-30:])
        word = word[-1].lower() if word else ""
        if isinstance(arg, ast.Name) and arg.id in ("exc", "last", "err", "error"):
            name = "msg"
        elif word in _NOUNS:
            name = _NOUNS[word]
        else:
            name = "n" if conv in "diouxXc" else "x" if conv in "eEfFgG" else "s"
        self.used = getattr(self, "used", [])
        k = 1
        while (name + (str(k) if k > 1 else "")) in self.used:
            k += 1
        name += str(k) if k > 1 else ""
        self.used.append(name)
        text = "{%s}" % name
        return "'%s'" % text if conv == "r" else text

    def evaluate(self, node, depth=0):
        """List of alternative texts."""
        if depth > 8:
            raise _Unresolved()
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            return [node.value.replace("{", "{{").replace("}", "}}")
                    if self.placeholders else node.value]
        if isinstance(node, ast.JoinedStr):
            outs = [""]
            for part in node.values:
                if isinstance(part, ast.Constant):
                    outs = [o + self._literal(part.value) for o in outs]
                    continue
                fmt = ""
                if part.format_spec is not None:
                    fmt = "".join(p.value for p in part.format_spec.values
                                  if isinstance(p, ast.Constant))
                conv = fmt[-1:] if fmt[-1:].isalpha() else ("r" if part.conversion == 114
                                                             else "s")
                outs = [o + self._fill(conv, (lambda v, f=fmt: format(v, f)) if fmt else None,
                                       o, part.value) for o in outs]
            return outs
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
            return [a + b for a in self.evaluate(node.left, depth + 1)
                    for b in self.evaluate(node.right, depth + 1)]
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Mod):
            args = node.right.elts if isinstance(node.right, ast.Tuple) else [node.right]
            return [a for t in self._raw(node.left, depth) for a in self._percent(t, args)]
        if isinstance(node, ast.IfExp):
            return self.evaluate(node.body, depth + 1) + self.evaluate(node.orelse, depth + 1)
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) \
                and node.func.attr == "format":
            return [self._format(t, node.args) for t in self._raw(node.func.value, depth)]
        if isinstance(node, ast.Call) and _call_name(node.func) == "Message" and node.args:
            # core.messages.Message(QT_TRANSLATE_NOOP("EngineMessages", template), field=...)
            tmpl = node.args[0]
            if isinstance(tmpl, ast.Call) and _call_name(tmpl.func) in (
                    "N_", "QT_TRANSLATE_NOOP") and len(tmpl.args) == 2:
                tmpl = tmpl.args[1]
            named = {k.arg: k.value for k in node.keywords if k.arg}
            return [self._format(t, named=named) for t in self._raw(tmpl, depth)]
        if isinstance(node, ast.Call):                  # a function of the module's
            name = _call_name(node.func)
            fn = self.functions.get(name)
            if fn is not None:
                sub = _Builder(_assigns(fn), self.functions, self.placeholders)
                sub.samples, sub.n_placeholder = self.samples, self.n_placeholder
                outs = []
                for r in ast.walk(fn):
                    if isinstance(r, ast.Return) and r.value is not None:
                        try:
                            outs += sub.evaluate(r.value, depth + 1)
                        except _Unresolved:
                            pass
                self.values += sub.values
                if outs:
                    return outs
        if isinstance(node, ast.Name) and node.id in self.assigns:
            outs = []
            for value in self.assigns[node.id]:
                try:
                    outs += self.evaluate(value, depth + 1)
                except _Unresolved:
                    pass
            if outs:
                return outs
        raise _Unresolved()

    def _literal(self, text):
        return text.replace("{", "{{").replace("}", "}}") if self.placeholders else text

    def _raw(self, node, depth):
        """The format string of a ``%`` or ``.format``: literals only."""
        saved, self.placeholders = self.placeholders, False
        try:
            return self.evaluate(node, depth + 1)
        finally:
            self.placeholders = saved

    def _percent(self, template, args=()):
        """The alternatives of ``template % args``: a variable of the
        function that holds literal texts (a clause or nothing) gives each
        of them, any other argument a sample."""
        alternatives, last, k = [[]], 0, 0
        for m in _PERCENT.finditer(template):
            lit = self._literal(template[last:m.start()])
            alternatives = [a + [lit] for a in alternatives]
            last = m.end()
            conv = m.group(5)
            if conv == "%":
                alternatives = [a + ["%"] for a in alternatives]
                continue
            arg = args[k] if k < len(args) else None
            k += 1
            options = self._clauses(arg) if conv == "s" and not self.placeholders else None
            if options is None:
                spec = "%" + m.group(2) + (m.group(3) or "") + \
                    ("." + m.group(4) if m.group(4) is not None else "") + conv
                options = [self._fill(conv, lambda v, s=spec: s % (v,), template[:m.start()],
                                      arg)]
            alternatives = [a + [o] for a in alternatives for o in options]
        return ["".join(a) + self._literal(template[last:]) for a in alternatives]

    def _clauses(self, arg):
        """The texts an argument can be when it is made of literal texts (a
        variable holding clauses, an if-expression of two...), else None."""
        if not isinstance(arg, (ast.Name, ast.IfExp, ast.BinOp, ast.JoinedStr, ast.Constant)) \
                or isinstance(arg, ast.Name) and arg.id not in self.assigns:
            return None
        try:
            return self.evaluate(arg)
        except _Unresolved:
            return None

    def _format(self, template, args=(), named=None):
        """``template.format(*args)``, or with ``named`` {field: value node}."""
        pieces, last, k = [], 0, 0
        for m in re.finditer(r"\{\{|\}\}|\{([^{}:!]*)(?:![rsa])?(?::([^{}]*))?\}", template):
            pieces.append(self._literal(template[last:m.start()]))
            last = m.end()
            if m.group(0) in ("{{", "}}"):
                pieces.append(self._literal(m.group(0)[0]))
                continue
            fmt = m.group(2) or ""
            conv = fmt[-1:] if fmt[-1:].isalpha() else "s"
            if named is not None:
                arg = named.get(m.group(1))
            else:
                arg = args[k] if k < len(args) else None
            k += 1
            pieces.append(self._fill(conv, (lambda v, f=fmt: format(v, f)) if fmt else None,
                                     template[:m.start()], arg))
        pieces.append(self._literal(template[last:]))
        return "".join(pieces)


def _call_name(func):
    if isinstance(func, ast.Name):
        return func.id
    if isinstance(func, ast.Attribute):
        return func.attr
    return None


def _assigns(node):
    """name -> the values assigned to it in ``node`` (a function)."""
    out = {}
    for n in ast.walk(node):
        if isinstance(n, ast.Assign):
            for t in n.targets:
                if isinstance(t, ast.Name):
                    out.setdefault(t.id, []).append(n.value)
    return out


def _is_warning_list(node):
    """``warnings``, ``read_warnings``, ``out.warnings``, ``warn``..."""
    name = _call_name(node)
    return name is not None and (name.endswith("warnings") or name == "warn")


class _Visitor(ast.NodeVisitor):
    def __init__(self, path, source, tree, placeholders=False):
        self.path = path
        self.source = source
        self.placeholders = placeholders
        self.sites = []
        self.scopes = [{}]
        self.function_names = [None]
        self.handlers = []                      # (name, exception names) of except clauses
        self.functions = {n.name: n for n in ast.walk(tree)
                          if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))}

    def visit_FunctionDef(self, node):
        self.scopes.append(_assigns(node))
        self.function_names.append(node.name)
        self.generic_visit(node)
        self.scopes.pop()
        self.function_names.pop()

    visit_AsyncFunctionDef = visit_FunctionDef

    def visit_ExceptHandler(self, node):
        types = node.type.elts if isinstance(node.type, ast.Tuple) else [node.type]
        self.handlers.append((node.name, {_call_name(t) for t in types if t is not None}))
        self.generic_visit(node)
        self.handlers.pop()

    def _forwarded(self, expr):
        """Where a message that is no literal comes from, when it is
        an engine message made elsewhere; else None."""
        if isinstance(expr, ast.Call) and _call_name(expr.func) == "str" and expr.args \
                and isinstance(expr.args[0], ast.Name):
            for name, types in reversed(self.handlers):
                if name == expr.args[0].id:
                    if types <= ENGINE_ERRORS:
                        return "the text of a caught %s" % "/".join(sorted(types))
                    return None
        if isinstance(expr, ast.Name):
            values = self.scopes[-1].get(expr.id, [])
            if values and all(isinstance(v, ast.Call) and
                              (_call_name(v.func) or "").endswith("_warning") for v in values):
                return "the text of %s()" % _call_name(values[0].func)
        return None

    def _add(self, node, kind, expr):
        code = " ".join((ast.get_source_segment(self.source, expr) or "").split())
        b = _Builder(self.scopes[-1], self.functions, self.placeholders)
        try:
            texts = b.evaluate(expr)
        except _Unresolved:
            self.sites.append(Site(self.path, node.lineno, kind, None, code=code,
                                   forwarded=self._forwarded(expr)))
            return
        for t in dict.fromkeys(texts):
            self.sites.append(Site(self.path, node.lineno, kind, t,
                                   [v for v in b.values if v in t], code))

    def _add_literal(self, node, kind, expr):
        """A progress text, log line or job message: a site when it is built
        from a literal (a bare name or file name passed on is not a message)."""
        b = _Builder(self.scopes[-1], self.functions, self.placeholders)
        try:
            texts = b.evaluate(expr)
        except _Unresolved:
            return
        code = " ".join((ast.get_source_segment(self.source, expr) or "").split())
        for t in dict.fromkeys(texts):
            self.sites.append(Site(self.path, node.lineno, kind, t,
                                   [v for v in b.values if v in t], code))

    def visit_Call(self, node):
        name = _call_name(node.func)
        if name in USER_ERRORS and node.args:
            self._add(node, name, node.args[0])
        elif name == "append" and isinstance(node.func, ast.Attribute) \
                and _is_warning_list(node.func.value) and node.args:
            self._add(node, "warning", node.args[0])
        elif name == "append" and isinstance(node.func, ast.Attribute) \
                and (_call_name(node.func.value) or "").endswith("messages") and node.args:
            self._add_literal(node, "message", node.args[0])
        elif name == "progress" and isinstance(node.func, ast.Attribute) \
                and len(node.args) >= 2:
            self._add_literal(node, "progress", node.args[1])
        elif name == "_say" and len(node.args) >= 2:
            self._add_literal(node, "log", node.args[1])
        self.generic_visit(node)

    def visit_Assign(self, node):
        # a job's one-line message (``msg = ...``, returned in its ``messages``)
        if any(isinstance(t, ast.Name) and t.id == "msg" for t in node.targets):
            self._add_literal(node, "message", node.value)
        self.generic_visit(node)

    def visit_Raise(self, node):
        exc = node.exc
        if isinstance(exc, ast.Call) and _call_name(exc.func) in RAISED_ERRORS and exc.args:
            self._add(node, _call_name(exc.func), exc.args[0])
        self.generic_visit(node)

    def visit_Return(self, node):
        fn = self.function_names[-1]
        if fn and fn.endswith("_warning") and node.value is not None \
                and not (isinstance(node.value, ast.Constant) and node.value.value is None):
            self._add(node, "warning", node.value)
        self.generic_visit(node)


def message_sites(repo=REPO, placeholders=False):
    """Every :class:`Site` of the engine's sources (``placeholders``: the
    messages with ``{name}`` for their variable parts instead of samples)."""
    for d in ENGINE_DIRS:
        for root, _, files in sorted(os.walk(os.path.join(repo, d))):
            for f in sorted(files):
                if not f.endswith(".py"):
                    continue
                full = os.path.join(root, f)
                rel = os.path.relpath(full, repo)
                with open(full, encoding="utf-8") as fh:
                    source = fh.read()
                tree = ast.parse(source, rel)
                v = _Visitor(rel, source, tree, placeholders)
                v.visit(tree)
                yield from v.sites


if __name__ == "__main__":
    import sys
    for s in message_sites(placeholders="-t" in sys.argv):
        print("%s [%s] %s   %s" % (s.where, s.kind, s.sample if s.sample is not None
                                   else "<%s> %s" % (s.code, s.forwarded), s.values))
