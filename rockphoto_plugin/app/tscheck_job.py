"""Photogrammetry against total-station coordinates and distances (seed
Table 5.2.2): the typed job shared by the ``tscheck`` command and the
Processing algorithm."""
import os
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from rockphoto_plugin.core.deformation import analysis, tscheck as ts
from rockphoto_plugin.core.deformation.epochs import read_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import check_output, json_text, write_folder
from rockphoto_plugin.core.project_files import _name, _number, read_table
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class TsCheckRequest:
    points: str                      # points.csv of an adjust output
    out: str                         # output folder
    ts: Optional[str] = None         # total-station coordinates target,X,Y,Z
    pairs: Optional[str] = None      # pairs a,b[,distance_m]
    ts_sigma_mm: float = 3.0
    ts_ppm: float = 3.0
    k: float = 3.0                   # outlier factor


@dataclass
class TsCheckResult:
    pairs: int
    rms_mm: float
    outliers: list
    similarity_rms_mm: Optional[float]
    report: dict = field(default_factory=dict)      # the content of tscheck.json
    files: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)


def _read_ts(path):
    """Total-station coordinates {target: xyz}."""
    out, first = {}, {}
    for line, rec in read_table(path, ["target", "x", "y", "z"]):
        t = _name(rec, "target", path, line)
        if t in out:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target '{t}' listed twice (first on line {first})"),
                                     t=t, first=int(first[t])),
                             path=path, line=line, field="target")
        first[t] = line
        out[t] = np.array([_number(rec, c, path, line) for c in "xyz"])
    if not out:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no target listed")),
                         path=path)
    return out


def _read_pairs(path, known, ts_xyz):
    """Pairs (a, b, TS distance or None) of targets in ``known``; a pair
    without a distance needs both targets in ``ts_xyz``."""
    out = []
    for line, rec in read_table(path, ["a", "b"], ["distance_m"]):
        a, b = _name(rec, "a", path, line), _name(rec, "b", path, line)
        for f, t in (("a", a), ("b", b)):
            if t not in known:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "target '{t}' is not in the photogrammetric points"),
                                         t=t),
                                 path=path, line=line, field=f)
        if a == b:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "a pair needs two different targets")), path=path, line=line,
                             field="b")
        d = None
        if rec.get("distance_m"):
            d = _number(rec, "distance_m", path, line, positive=True)
        elif a not in ts_xyz or b not in ts_xyz:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "no distance, and no total-station coordinates (--ts) of "
                                     "both targets")), path=path, line=line, field="distance_m")
        out.append((a, b, d))
    if not out:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no pair listed")), path=path)
    return out


def run_tscheck(req, feedback=None):
    """Compare, and write the output folder whole (distances.csv,
    residuals.csv with ≥ 3 common targets, tscheck.json)."""
    if not req.ts and not req.pairs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "give --ts coordinates and/or --pairs with measured distances")))
    for name, value in (("ts-sigma-mm", req.ts_sigma_mm), ("ts-ppm", req.ts_ppm)):
        if not value >= 0:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "must be 0 or more, not {value}"),
                                     value=value), field="--" + name)
    if not req.k > 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be positive, not {k}"),
                                 k=req.k), field="--k")
    check_output(req.out, "folder")
    names, xyz, sig, _ = read_points(req.points)
    cov_path = os.path.join(os.path.dirname(os.path.abspath(req.points)), "points_cov.csv")
    covs = {t: np.diag(s ** 2) for t, s in zip(names, sig)}
    if os.path.isfile(cov_path):
        from rockphoto_plugin.core.deformation.epochs import COV_FIELDS, _read_table
        _o, rows = _read_table(cov_path, COV_FIELDS)
        for t, (_l, (xx, xy, xz, yy, yz, zz)) in rows.items():
            if t in covs:
                covs[t] = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    photo = {t: (x, covs[t]) for t, x in zip(names, xyz)}
    tsx = _read_ts(req.ts) if req.ts else {}
    common = [t for t in tsx if t in photo]
    if req.ts and len(common) < 2:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "only {n} of its targets are in the photogrammetric points "
                                 "{points} (at least 2 are needed)"),
                                 n=len(common), points=req.points), path=req.ts,
                         field="target")
    pairs = _read_pairs(req.pairs, photo, tsx) if req.pairs else None
    rows, summary = ts.compare_distances(photo, tsx, pairs, req.ts_sigma_mm, req.ts_ppm, req.k)
    files = {"distances.csv": analysis.csv_text(list(rows[0]), rows)}
    result = {"distances": summary}
    if len(common) >= 3:
        T, res, rms = ts.similarity_to_ts(photo, tsx)
        files["residuals.csv"] = analysis.csv_text(list(res[0]), res)
        result["similarity"] = {"transformation": T.to_dict(), "rms_mm": rms,
                                "points": len(res)}
    files["tscheck.json"] = json_text(result)
    write_folder(req.out, files, stale=("residuals.csv",))
    sim = result.get("similarity", {}).get("rms_mm")
    msg = Message(QT_TRANSLATE_NOOP(
                  "EngineMessages",
                  "tscheck: {pairs} pairs, RMS {rms_mm:.2f} mm, {n} outlier(s){detail}"),
                  pairs=int(summary["pairs"]), rms_mm=summary["rms_mm"],
                  n=len(summary["outliers"]),
                  detail=(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "; similarity RMS {sim:.2f} mm"),
                                      sim=sim) if sim is not None else ""))
    return TsCheckResult(summary["pairs"], summary["rms_mm"], list(summary["outliers"]), sim,
                         result, [os.path.join(req.out, f) for f in files], [msg])
