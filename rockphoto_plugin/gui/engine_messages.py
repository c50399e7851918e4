"""The engine's warnings and errors in the user's language.

The engine (no Qt) words its messages in English.  The desktop shows the
common ones translated: each is recognised by a pattern whose named groups
carry the variable parts (names, numbers), and its template goes through
Qt's translation (context ``EngineMessages``).  A message no pattern knows is
shown as it is.  ``tests/qgis/test_engine_messages.py`` checks every pattern
against the engine's own wording.
"""
import re

from qgis.PyQt.QtCore import QCoreApplication


translate = QCoreApplication.translate       # the name pylupdate5 looks for

#: (pattern of the English message, the template to translate)
PATTERNS = [
    (r"target '(?P<t>[^']+)' is seen in one photo only and was left out",
     lambda: translate("EngineMessages",
                       "target '{t}' is seen in one photo only and was left out")),
    (r"photo '(?P<p>[^']+)' has only (?P<n>\d+) target\(s\) \(at least (?P<k>\d+) needed\) "
     r"and was left out",
     lambda: translate("EngineMessages",
                "photo '{p}' has only {n} target(s) (at least {k} needed) and was left out")),
    (r"camera '(?P<c>[^']+)': parameters (?P<a>\S+) and (?P<b>\S+) are correlated "
     r"\((?P<r>[-0-9.]+)\)",
     lambda: translate("EngineMessages",
                       "camera '{c}': parameters {a} and {b} are correlated ({r})")),
    (r"the adjustment did not converge in (?P<n>\d+) iterations",
     lambda: translate("EngineMessages", "the adjustment did not converge in {n} iterations")),
    (r"(?P<n>\d+) target\(s\) are seen under an intersection angle below (?P<a>\d+)° "
     r"\(weak geometry\): (?P<names>.*)",
     lambda: translate("EngineMessages",
                "{n} target(s) are seen under an intersection angle below {a}° (weak "
                "geometry): {names}")),
    (r"target '(?P<t>[^']+)': its rays do not intersect \(nearly parallel\); it was left out",
     lambda: translate("EngineMessages",
                "target '{t}': its rays do not intersect (nearly parallel); it was left out")),
    (r"target '(?P<t>[^']+)' could not be intersected and was left out",
     lambda: translate("EngineMessages",
                       "target '{t}' could not be intersected and was left out")),
    (r"the scale rests on one scale bar, (?P<bar>.*): nothing checks its length "
     r"\(a second bar would\)",
     lambda: translate("EngineMessages",
                "the scale rests on one scale bar, {bar}: nothing checks its length (a second "
                "bar would)")),
    (r"scale bar (?P<bar>.*) disagrees with the network: adjusted (?P<l>\S+) m, residual "
     r"(?P<v>\S+) m \(w = (?P<w>\S+)\); it was rejected",
     lambda: translate("EngineMessages",
                "scale bar {bar} disagrees with the network: adjusted {l} m, residual {v} m "
                "(w = {w}); it was rejected")),
    (r"control point '(?P<t>[^']+)' disagrees with the photogrammetric network and the other "
     r"control points by (?P<d>\(.*\) m) \(test (?P<x>\S+) > (?P<lim>\S+)\); it was used as a "
     r"tie point only",
     lambda: translate("EngineMessages",
                "control point '{t}' disagrees with the photogrammetric network and the other "
                "control points by {d} (test {x} > {lim}); it was used as a tie point only")),
    (r"the control fixes the network weakly: its geometry alone gives the targets a sigma of "
     r"up to (?P<s>\S+) m against an internal precision of (?P<i>\S+) m; (?P<why>.*) — add "
     r"control points that surround the targets",
     lambda: translate("EngineMessages",
                "the control fixes the network weakly: its geometry alone gives the targets a "
                "sigma of up to {s} m against an internal precision of {i} m; {why} — add "
                "control points that surround the targets")),
    (r"(?P<n>\d+) target\(s\) are far less precise than the others \(3D sigma more than "
     r"(?P<k>\S+) x the median (?P<m>.+?)\) and are left out of the datum and of the "
     r"summary's sigma: (?P<names>.*)",
     lambda: translate("EngineMessages",
                "{n} target(s) are far less precise than the others (3D sigma more than {k} x "
                "the median {m}) and are left out of the datum and of the summary's sigma: "
                "{names}")),
    (r"control points only place the free network; they do not constrain it with datum "
     r"'(?P<d>[^']+)'",
     lambda: translate("EngineMessages",
                "control points only place the free network; they do not constrain it with "
                "datum '{d}'")),
    (r"the scale bars (?P<bars>.*) contradict each other \((?P<detail>.*)\) and the data cannot "
     r"tell which is wrong: check their lengths and end targets",
     lambda: translate("EngineMessages",
                "the scale bars {bars} contradict each other ({detail}) and the data cannot "
                "tell which is wrong: check their lengths and end targets")),
    (r"the control points (?P<names>.*) lie on one line \((?P<d>.*)\): they do not fix the "
     r"rotation about it; add a control point away from that line, or use --datum "
     r"inner-points with scale bars",
     lambda: translate("EngineMessages",
                "the control points {names} lie on one line ({d}): they do not fix the "
                "rotation about it; add a control point away from that line, or use the "
                "inner-points datum with scale bars")),
]
#: the problems of bad input (InputError.problem; its file, line and field are
#: added around them)
INPUT_PATTERNS = [
    (r"value missing", lambda: translate("EngineMessages", "value missing")),
    (r"'(?P<v>.*)' is not a number", lambda: translate("EngineMessages", "'{v}' is not a number")),
    (r"'(?P<v>.*)' is not a finite number",
     lambda: translate("EngineMessages", "'{v}' is not a finite number")),
    (r"must be positive, got (?P<v>.*)",
     lambda: translate("EngineMessages", "must be positive, got {v}")),
    (r"file not found", lambda: translate("EngineMessages", "file not found")),
    (r"photo not found", lambda: translate("EngineMessages", "photo not found")),
    (r"not UTF-8 text \((?P<why>.*)\)",
     lambda: translate("EngineMessages", "not UTF-8 text ({why})")),
    (r"the file is empty \(no header row\)",
     lambda: translate("EngineMessages", "the file is empty (no header row)")),
    (r"missing column\(s\) (?P<cols>.*) in the header \(found: (?P<found>.*)\); the columns "
     r"must be separated by commas",
     lambda: translate("EngineMessages",
                       "missing column(s) {cols} in the header (found: {found}); the columns "
                       "must be separated by commas")),
    (r"missing column\(s\) (?P<cols>.*) in the header \(found: (?P<found>.*)\)",
     lambda: translate("EngineMessages",
                       "missing column(s) {cols} in the header (found: {found})")),
    (r"(?P<what>camera|image|target|control target) '(?P<n>[^']+)' listed twice "
     r"\(first on line (?P<l>\d+)\)",
     lambda: translate("EngineMessages", "'{n}' listed twice (first on line {l})")),
    (r"the photo is (?P<w>\d+)×(?P<h>\d+) px: too small to hold a target \(at least "
     r"(?P<k>\d+) px a side\)",
     lambda: translate("EngineMessages",
                       "the photo is {w}×{h} px: too small to hold a target (at least {k} px a "
                       "side)")),
    (r"truncated or corrupt JPEG \(the data end before the end-of-image marker\)",
     lambda: translate("EngineMessages",
                       "truncated or corrupt JPEG (the data end before the end-of-image "
                       "marker)")),
    (r"cannot read the photo \(not a JPEG/TIFF/PNG image, or corrupt\)",
     lambda: translate("EngineMessages",
                       "cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)")),
]
_COMPILED = [(re.compile(p + r"\Z"), t) for p, t in PATTERNS]
_INPUT = [(re.compile(p + r"\Z"), t) for p, t in INPUT_PATTERNS]


def _known(text, compiled):
    for pattern, template in compiled:
        m = pattern.match(text)
        if m:
            return template().format(**m.groupdict())
    return None


def localize(message):
    """``message`` (text or exception) translated when a pattern knows it,
    else unchanged.  A bad-input error keeps its file and line; its field
    and problem are translated."""
    problem = getattr(message, "problem", None)
    if problem is not None:                      # an InputError: path, line, field, problem
        where = ""
        if message.path is not None:
            where = str(message.path)
            if message.line is not None:
                where += ":%d" % message.line
            where += ": "
        if message.field is not None:
            where += translate("EngineMessages", "field '{0}': ").format(message.field)
        return where + (_known(problem, _INPUT) or _known(problem, _COMPILED) or problem)
    text = str(message)
    return _known(text, _COMPILED) or _known(text, _INPUT) or text
