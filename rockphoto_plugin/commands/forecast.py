"""``forecast``: failure time by the inverse-velocity method (Fukuzono 1985)."""
from rockphoto_plugin.commands.options import at_least, probability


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


def run(args):
    from rockphoto_plugin.app.forecast_job import ForecastRequest, run_forecast
    res = run_forecast(ForecastRequest(args.series, args.out, args.smooth, args.min_points,
                                       args.level, args.bootstrap, args.seed))
    for line in res.messages:
        print(line)
    return 0
