"""Photogrammetry against total-station coordinates and distances (seed
Table 5.2.2): the typed job shared by the ``tscheck`` command and the
Processing algorithm."""
import os
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from rockphoto_plugin.core.crs import crs_info
from rockphoto_plugin.core.deformation import analysis, tscheck as ts
from rockphoto_plugin.core.deformation.epochs import read_points
from rockphoto_plugin.core.deformation.tsfile import TsPoints, read_ts_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP
from rockphoto_plugin.core.outputs import check_output, json_text, write_folder
from rockphoto_plugin.core.project_files import _name, _number, read_table


@dataclass
class TsCheckRequest:
    points: str                      # points.csv of an adjust output
    out: str                         # output folder
    ts: Optional[object] = None      # total-station file (CSV or SIMA) or TsPoints
    pairs: Optional[str] = None      # pairs a,b[,distance_m]
    ts_sigma_mm: float = 3.0
    ts_ppm: float = 3.0
    k: float = 3.0                   # outlier factor
    crs: Optional[str] = None        # CRS of the TS file: its axis order reads X,Y columns
    ts_xy: str = "auto"              # X,Y columns: auto (by the CRS; none: X east), ne, en


@dataclass
class TsCheckResult:
    pairs: int
    rms_mm: float
    outliers: list
    similarity_rms_mm: Optional[float]
    report: dict = field(default_factory=dict)      # the content of tscheck.json
    files: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)
    warnings: List[str] = field(default_factory=list)
    suspects: List[str] = field(default_factory=list)   # points named by the check


def read_ts(source, crs=None, ts_xy="auto"):
    """Total-station points of a file (CSV or SIMA, :func:`tsfile.read_ts_points`;
    X,Y columns by the axis order of ``crs``, or X = east without one) or
    TsPoints already read (e.g. from a QGIS layer)."""
    if isinstance(source, TsPoints):
        return source
    north = crs_info(crs).first_axis_north if crs else None
    return read_ts_points(source, north, ts_xy)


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
    points = read_ts(req.ts, req.crs, req.ts_xy) if req.ts else None
    tsx = {t: points.enh[i] for i, t in enumerate(points.targets)} if points else {}
    warnings = list(points.warnings) if points else []
    common = [t for t in tsx if t in photo]
    if req.ts and len(common) < 2:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "only {n} of its targets are in the photogrammetric points "
                                 "{points} (at least 2 are needed)"),
                                 n=len(common), points=req.points), path=points.path,
                         field="target")
    pairs = _read_pairs(req.pairs, photo, tsx) if req.pairs else None
    rows, summary = ts.compare_distances(photo, tsx, pairs, req.ts_sigma_mm, req.ts_ppm, req.k)
    files = {"distances.csv": analysis.csv_text(list(rows[0]), rows, excel=True)}
    result = {"distances": summary}
    if points is not None:
        result["ts_file"] = {"path": points.path, "columns": points.columns,
                             "encoding": points.encoding}
    sim, fit = None, None
    if points is not None:
        try:
            fit = ts.similarity_to_ts(photo, tsx, req.ts_sigma_mm / 1000.0, points.path,
                                      points.columns)
        except InputError as exc:
            result["similarity"] = {"fitted": False, "reason": str(exc)}
            warnings.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "no similarity to the total-station "
                                       "frame: {reason}"), reason=exc.problem)
                            if len(common) >= 3 else
                            Message(QT_TRANSLATE_NOOP(
                                "EngineMessages", "no similarity to the total-station "
                                       "frame: it needs at least 3 targets not on one line, "
                                       "and only {n} ({names}) are in both; the distances "
                                       "alone are checked"), n=len(common),
                                    names=", ".join(common)))
    if fit is not None:
        res = fit.rows()
        files["residuals.csv"] = analysis.csv_text(list(res[0]), res, excel=True)
        sim = fit.rms_m * 1e3
        result["similarity"] = dict(fit.to_dict(), fitted=True, n_used=len(fit.used))
        warnings += list(fit.warnings)
    files["tscheck.json"] = json_text(dict(result, warnings=[str(w) for w in warnings]))
    write_folder(req.out, files, stale=("residuals.csv",))
    suspects = list(summary["suspect_points"])
    if fit is not None and fit.suspect and fit.suspect not in suspects:
        suspects.append(fit.suspect)
    msg = Message(QT_TRANSLATE_NOOP(
                  "EngineMessages",
                  "tscheck: {pairs} pairs, RMS {rms_mm:.2f} mm, {n} outlier(s){detail}"),
                  pairs=int(summary["pairs"]), rms_mm=summary["rms_mm"],
                  n=len(summary["outliers"]), detail="")
    messages = [msg]
    for t in summary["suspect_points"]:
        k = sum(1 for o in summary["outliers"] if t in o.split("-"))
        messages.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "tscheck: {k} of the outlying pairs involve {target}: that "
                                "point is off (distances without it: RMS {rms:.2f} mm)"),
                                k=k, target=t,
                                rms=summary["rms_mm_without_suspects"] or float("nan")))
    if fit is not None:
        left = (Message(QT_TRANSLATE_NOOP("EngineMessages", ", {target} left out"),
                        target=fit.excluded[0][0]) if fit.excluded else "")
        messages.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "tscheck: similarity RMS {rms:.2f} mm on {n} points{left}"),
                                rms=sim, n=len(fit.used), left=left))
    return TsCheckResult(summary["pairs"], summary["rms_mm"], list(summary["outliers"]), sim,
                         result, [os.path.join(req.out, f) for f in files], messages, warnings,
                         suspects)
