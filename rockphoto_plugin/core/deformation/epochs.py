"""One survey epoch: adjusted target coordinates, covariance and date.

Reads the ``adjust`` output folder: ``points.csv`` (target,X,Y,Z,sX,sY,sZ, m),
``points_cov.csv`` (target,cXX,cXY,cXZ,cYY,cYZ,cZZ, m^2) and ``summary.json``
(sigma0, redundancy, datum, scale_defined, epoch).

Approximation: only the per-point 3x3 covariance blocks are written by the
adjustment; cross-point covariances are taken as zero (block-diagonal).  For
a free network this drops the datum correlations between points; since the
similarity part is projected out again by the S-transformation
(:mod:`alignment`), the effect is a slightly conservative congruency and
displacement test.  This holds for the whole similarity only: the scale an
epoch takes from its scale bars or control is uncertain too, by one error
common to every target, so a rigid (6-parameter) alignment leaves that
correlated error in the tests (false alarms); the automatic alignment is
therefore the similarity (:func:`alignment.choose_dof`).

The covariance in ``points_cov.csv`` is taken as the a-posteriori covariance
``C = sigma0^2 Q`` (consistent with ``sX = sqrt(cXX)``); the cofactor used by
the a-priori chi^2 test is ``Q = C / sigma0^2``.
"""
import datetime as _dt
import json
import math
import os
from dataclasses import dataclass, field

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import json_text, write_folder
from rockphoto_plugin.core.project_files import _name, _number, read_table
from rockphoto_plugin.core.results_files import _csv_text
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

POINT_FIELDS = ["target", "X", "Y", "Z", "sX", "sY", "sZ"]
COV_FIELDS = ["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"]


@dataclass
class Epoch:
    """Adjusted coordinates of one survey (all arrays row-aligned with targets)."""
    targets: list
    xyz: np.ndarray            # (n, 3) m
    cov: np.ndarray            # (n, 3, 3) m^2, a-posteriori
    sigma0: float = 1.0
    redundancy: int = 0
    datum: str = "inner-all"
    scale_defined: bool = True
    time: object = None        # datetime.datetime (naive, UTC) or None
    label: str = ""
    path: str = None
    summary: dict = field(default_factory=dict)

    def index(self):
        return {t: i for i, t in enumerate(self.targets)}

    @property
    def cofactor(self):
        """Q = C / sigma0^2 (a-priori unit weight)."""
        s2 = self.sigma0 ** 2 if self.sigma0 and self.sigma0 > 0 else 1.0
        return self.cov / s2

    def subset(self, names):
        idx = self.index()
        sel = [idx[t] for t in names]
        return Epoch(list(names), self.xyz[sel].copy(), self.cov[sel].copy(),
                     self.sigma0, self.redundancy, self.datum,
                     self.scale_defined, self.time, self.label, self.path,
                     dict(self.summary))


def parse_time(text, path=None, field_name="epoch", line=None):
    """ISO 8601 -> naive UTC datetime; None/'' -> None."""
    if text is None or (isinstance(text, str) and not text.strip()):
        return None
    if not isinstance(text, str):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "expected an ISO 8601 date string, got {text!r}"),
                                 text=text),
                         path=path, line=line, field=field_name)
    s = text.strip()
    if s.endswith("Z") or s.endswith("z"):
        s = s[:-1] + "+00:00"
    try:
        t = _dt.datetime.fromisoformat(s)
    except ValueError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not an ISO 8601 date/time: {text!r}"),
                                 text=text),
                         path=path, line=line, field=field_name)
    if t.tzinfo is not None:
        t = t.astimezone(_dt.timezone.utc).replace(tzinfo=None)
    return t


def format_time(t):
    return None if t is None else t.isoformat(timespec="seconds") + "Z"


def _read_table(path, fields):
    """{target: (line, [numbers of fields[1:]])} and the targets in order, of
    a points.csv / points_cov.csv (the columns matched without case)."""
    if not os.path.isfile(path):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file missing")), path=path)
    rows, order = {}, []
    for lineno, rec in read_table(path, [f.lower() for f in fields]):
        name = _name(rec, "target", path, lineno)
        if name in rows:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "duplicate target {name!r} (first on line {line})"),
                                     name=name, line=int(rows[name][0])), path=path, line=lineno,
                             field="target")
        rows[name] = (lineno, [_number(rec, f.lower(), path, lineno) for f in fields[1:]])
        order.append(name)
    if not order:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no targets")), path=path)
    return order, rows


def read_points(path):
    """points.csv -> (targets, xyz, sigmas)."""
    order, rows = _read_table(path, POINT_FIELDS)
    arr = np.array([rows[t][1] for t in order], float)
    return order, arr[:, :3], arr[:, 3:], {t: rows[t][0] for t in order}


def read_epoch(folder, label=None):
    """Read an ``adjust`` output folder into an :class:`Epoch`."""
    folder = str(folder)
    if not os.path.isdir(folder):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not a folder (expected an adjust output folder)")), path=folder)
    p_points = os.path.join(folder, "points.csv")
    p_cov = os.path.join(folder, "points_cov.csv")
    p_sum = os.path.join(folder, "summary.json")
    targets, xyz, _sig, _lines = read_points(p_points)
    if not os.path.isfile(p_cov):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "covariance file points_cov.csv missing: the deformation tests "
                                 "need each target's 3x3 covariance")), path=p_cov)
    corder, crows = _read_table(p_cov, COV_FIELDS)
    cov = np.zeros((len(targets), 3, 3))
    for i, t in enumerate(targets):
        if t not in crows:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target {t!r} of points.csv has no covariance row"),
                                     t=t),
                             path=p_cov, field="target")
        line, (xx, xy, xz, yy, yz, zz) = crows[t]
        c = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        try:
            np.linalg.cholesky(c)
        except np.linalg.LinAlgError:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "covariance of {t!r} is not positive definite"),
                                     t=t),
                             path=p_cov, line=line)
        cov[i] = c
    if not os.path.isfile(p_sum):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file missing")), path=p_sum)
    try:
        with open(p_sum, encoding="utf-8") as fh:
            summary = json.load(fh)
    except ValueError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "invalid JSON: {msg}"),
                                 msg=message_of(exc)), path=p_sum)
    if not isinstance(summary, dict):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not the summary of an adjust output (a JSON object)")),
                         path=p_sum)
    sigma0 = summary.get("sigma0")
    if not isinstance(sigma0, (int, float)) or not 0 < sigma0 < math.inf:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "sigma0 must be a positive number, got {sigma0!r}"),
                                 sigma0=sigma0),
                         path=p_sum, field="sigma0")
    red = summary.get("redundancy", 0)
    if not isinstance(red, int) or red < 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "redundancy must be a non-negative integer")), path=p_sum,
                         field="redundancy")
    time = parse_time(summary.get("epoch"), path=p_sum)
    if label is None:
        label = summary.get("epoch") or os.path.basename(os.path.normpath(folder))
    return Epoch(targets, xyz, cov, float(sigma0), red,
                 summary.get("datum", "inner-all"),
                 bool(summary.get("scale_defined", True)), time, str(label),
                 folder, summary)


def write_epoch(folder, ep):
    """Write an epoch in the ``adjust`` output format (used by :mod:`simulate`)."""
    points = [[t] + ["%.6f" % v for v in x] + ["%.6f" % math.sqrt(c[k, k]) for k in range(3)]
              for t, x, c in zip(ep.targets, ep.xyz, ep.cov)]
    covs = [[t] + ["%.9e" % v for v in (c[0, 0], c[0, 1], c[0, 2], c[1, 1], c[1, 2], c[2, 2])]
            for t, c in zip(ep.targets, ep.cov)]
    summary = dict(ep.summary)
    summary.update({"sigma0": ep.sigma0, "redundancy": int(ep.redundancy),
                    "datum": ep.datum, "scale_defined": bool(ep.scale_defined),
                    "epoch": format_time(ep.time)})
    sd = np.sqrt(np.mean(ep.cov[:, [0, 1, 2], [0, 1, 2]], axis=0))
    summary.setdefault("sigma_XYZ", [float(v) for v in sd])
    write_folder(folder, {"points.csv": _csv_text(POINT_FIELDS, points),
                          "points_cov.csv": _csv_text(COV_FIELDS, covs),
                          "summary.json": json_text(summary)})


def check_order(epochs):
    """Dates must increase in the order given (undated epochs are skipped)."""
    last = None
    for ep in epochs:
        if ep.time is None:
            continue
        if last is not None and ep.time <= last.time:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "epoch dates out of order: {value} is not after {value2} "
                                     "({value3}); give the reference first and the epochs in "
                                     "time order"),
                                     value=format_time(ep.time), value2=format_time(last.time),
                                     value3=last.path or last.label),
                             path=os.path.join(ep.path, "summary.json") if ep.path else None,
                             field="epoch")
        last = ep


def common_targets(a, b):
    """Targets present in both epochs, in a's order."""
    ib = set(b.targets)
    return [t for t in a.targets if t in ib]
