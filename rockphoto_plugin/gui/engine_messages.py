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
_COMPILED = [(re.compile(p + r"\Z"), t) for p, t in PATTERNS]


def localize(message):
    """``message`` translated when a pattern knows it, else unchanged."""
    text = str(message)
    for pattern, template in _COMPILED:
        m = pattern.match(text)
        if m:
            return template().format(**m.groupdict())
    return text
