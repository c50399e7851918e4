"""Failure-time forecast of one target's displacement series by the
inverse-velocity method (Fukuzono 1985): the typed job shared by the
``forecast`` command and the Processing algorithm."""
import datetime as _dt
import math
from dataclasses import dataclass, field
from typing import List

from rockphoto_plugin.core.deformation import analysis, forecast as fc
from rockphoto_plugin.core.deformation.epochs import format_time, parse_time
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import check_output
from rockphoto_plugin.core.project_files import _name, _number, read_table
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class ForecastRequest:
    series: str                      # CSV time,displacement_m (ISO 8601 or days)
    out: str                         # forecast.json
    smooth: int = 2                  # velocity over this many intervals
    min_points: int = 4              # least velocities in the accelerating phase
    level: float = 0.90              # prediction interval level
    bootstrap: int = 1000
    seed: int = 0


@dataclass
class ForecastResult:
    accelerating: bool
    failure_time: object             # ISO 8601 text, days, or None
    lower: object
    upper: object
    reason: str
    report: dict = field(default_factory=dict)      # the content of forecast.json
    messages: List[str] = field(default_factory=list)


#: most bootstrap replicates (each holds the whole accelerating phase: 10**12 would need
#: tens of TiB; 10**5 give the interval's quantiles to far better than the data do)
MAX_BOOTSTRAP = 100_000


def _check(req):
    if req.bootstrap > MAX_BOOTSTRAP:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "at most {most} replicates, not {value} (they would not fit in "
            "the memory)"), most=MAX_BOOTSTRAP, value=req.bootstrap), field="--bootstrap")
    for name, value, least in (("smooth", req.smooth, 1), ("min-points", req.min_points, 3),
                               ("bootstrap", req.bootstrap, 10)):
        if int(value) != value or value < least:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "must be a whole number of {least} or more, not {value}"),
                                     least=int(least), value=value),
                             field="--" + name)
    if not 0 < req.level < 1:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must lie between 0 and 1 (exclusive), not {level}"),
                                 level=req.level),
                         field="--level")


def _is_number(text):
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_series(path):
    """(times in days, displacements, first time or None) of a series CSV
    with times in days or ISO 8601 (one form throughout), strictly
    increasing."""
    times, disp, iso = [], [], None
    for line, rec in read_table(path, ["time", "displacement_m"]):
        text = _name(rec, "time", path, line)
        is_iso = not _is_number(text)
        t = parse_time(text, path, "time", line) if is_iso else _number(rec, "time", path, line)
        if iso is None:
            iso = is_iso
        elif iso != is_iso:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "mixed time formats (ISO and days)")), path=path, line=line,
                             field="time")
        if times and t <= times[-1]:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "times out of order or repeated")), path=path, line=line,
                             field="time")
        times.append(t)
        disp.append(_number(rec, "displacement_m", path, line))
    if not times:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no data rows")), path=path)
    if iso:
        t0 = times[0]
        days = [(t - t0).total_seconds() / 86400.0 for t in times]
        return days, disp, t0
    return times, disp, None


def _conv(v, t0):
    """A forecast time (days after t0) as ISO 8601, or None when there is no
    finite time or it lies beyond any calendar (a practically linear series)."""
    if v is None or not math.isfinite(v):
        return None
    if t0 is None:
        return v
    try:
        return format_time(t0 + _dt.timedelta(days=v))
    except OverflowError:
        return None


def run_forecast(req, feedback=None):
    """Read the series, forecast, write ``req.out`` (atomically)."""
    _check(req)
    check_output(req.out, "file")
    days, disp, t0 = read_series(req.series)
    if len(days) < req.min_points + req.smooth:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{n} epoch(s): a forecast needs at least {n2} (--min-points "
                                 "{min_points} velocities, each over --smooth {smooth} intervals)"),
                                 n=len(days), n2=int(req.min_points + req.smooth),
                                 min_points=int(req.min_points), smooth=int(req.smooth)),
                         path=req.series)
    kw = dict(smooth=req.smooth, min_points=req.min_points, level=req.level,
              n_boot=req.bootstrap, seed=req.seed)
    res = fc.forecast(days, disp, **kw)
    out = {"accelerating": res["accelerating"],
           "failure_time": _conv(res["failure_time"], t0),
           "lower": _conv(res["lower"], t0), "upper": _conv(res["upper"], t0),
           "points_used": res["points_used"], "reason": res["reason"],
           "level": req.level, "time_unit": "ISO 8601" if t0 else "days",
           "fit": res.get("fit")}
    if res["accelerating"] and res["upper"] == float("inf"):
        out["upper_note"] = "unbounded: some bootstrap series are not accelerating"
    if feedback is not None:
        feedback.progress(0.5, Message(QT_TRANSLATE_NOOP("EngineMessages", "forecast history")))
    hist = []
    for tl, r in fc.forecast_history(days, disp, **dict(kw, n_boot=min(req.bootstrap, 200))):
        hist.append({"last_epoch": _conv(tl, t0), "accelerating": r["accelerating"],
                     "failure_time": _conv(r["failure_time"], t0),
                     "lower": _conv(r["lower"], t0), "upper": _conv(r["upper"], t0),
                     "reason": r["reason"]})
    out["history"] = hist
    analysis.write_json(req.out, out)
    if res["accelerating"]:
        msg = Message(QT_TRANSLATE_NOOP(
                      "EngineMessages",
                      "forecast: failure {failure_time} ({x:g}% interval {lower} .. {value})"),
                      failure_time=out["failure_time"], x=100 * req.level, lower=out["lower"],
                      value=out["upper"] or "unbounded")
    else:
        msg = Message(QT_TRANSLATE_NOOP(
                      "EngineMessages",
                      "forecast: refused: {reason}"),
                      reason=res["reason"])
    return ForecastResult(bool(res["accelerating"]), out["failure_time"], out["lower"],
                          out["upper"], res["reason"], out, [msg])
