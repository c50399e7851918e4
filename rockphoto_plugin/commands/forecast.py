"""``forecast``: failure time by the inverse-velocity method (Fukuzono 1985)."""
import datetime as _dt
import math

from rockphoto_plugin.commands.options import at_least, probability
from rockphoto_plugin.core.deformation import analysis, forecast as fc
from rockphoto_plugin.core.deformation.epochs import format_time, parse_time
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.project_files import _name, _number, read_table


def add_parser(subparsers):
    p = subparsers.add_parser(
        "forecast", help="failure-time forecast from one target's displacement series",
        description="Inverse-velocity (Fukuzono) forecast with a bootstrap prediction "
                    "interval; refuses with a reason when the series is not accelerating.")
    p.add_argument("--series", required=True, metavar="FILE",
                   help="CSV time,displacement_m (time ISO 8601 or days)")
    p.add_argument("--smooth", type=at_least(1), default=2,
                   help="velocity over this many intervals")
    p.add_argument("--min-points", type=at_least(3), default=4,
                   help="least velocities in the accelerating phase (default 4)")
    p.add_argument("--level", type=probability, default=0.90,
                   help="prediction interval level")
    p.add_argument("--bootstrap", type=at_least(10), default=1000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", required=True, metavar="FILE")
    p.set_defaults(func=run, out_kind="file")
    return p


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
            raise InputError("mixed time formats (ISO and days)", path=path, line=line,
                             field="time")
        if times and t <= times[-1]:
            raise InputError("times out of order or repeated", path=path, line=line,
                             field="time")
        times.append(t)
        disp.append(_number(rec, "displacement_m", path, line))
    if not times:
        raise InputError("no data rows", path=path)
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


def run(args):
    days, disp, t0 = read_series(args.series)
    if len(days) < args.min_points + args.smooth:
        raise InputError("%d epoch(s): a forecast needs at least %d (--min-points %d velocities, "
                         "each over --smooth %d intervals)" % (
                             len(days), args.min_points + args.smooth, args.min_points,
                             args.smooth), path=args.series)
    kw = dict(smooth=args.smooth, min_points=args.min_points, level=args.level,
              n_boot=args.bootstrap, seed=args.seed)
    res = fc.forecast(days, disp, **kw)
    out = {"accelerating": res["accelerating"],
           "failure_time": _conv(res["failure_time"], t0),
           "lower": _conv(res["lower"], t0), "upper": _conv(res["upper"], t0),
           "points_used": res["points_used"], "reason": res["reason"],
           "level": args.level, "time_unit": "ISO 8601" if t0 else "days",
           "fit": res.get("fit")}
    if res["accelerating"] and res["upper"] == float("inf"):
        out["upper_note"] = "unbounded: some bootstrap series are not accelerating"
    hist = []
    for tl, r in fc.forecast_history(days, disp, **dict(kw, n_boot=min(args.bootstrap, 200))):
        hist.append({"last_epoch": _conv(tl, t0), "accelerating": r["accelerating"],
                     "failure_time": _conv(r["failure_time"], t0),
                     "lower": _conv(r["lower"], t0), "upper": _conv(r["upper"], t0),
                     "reason": r["reason"]})
    out["history"] = hist
    analysis.write_json(args.out, out)
    if res["accelerating"]:
        print("forecast: failure %s (%g%% interval %s .. %s)" % (
            out["failure_time"], 100 * args.level, out["lower"], out["upper"] or "unbounded"))
    else:
        print("forecast: refused: " + res["reason"])
    return 0
