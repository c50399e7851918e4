"""``plan``: network pre-analysis of a survey design (seed 4.1.2, 4.1.4)."""
import sys

from rockphoto_plugin.core.errors import AdjustmentError


def add_parser(sub):
    p = sub.add_parser("plan", help="predict the precision of a planned survey",
                       description="Network pre-analysis: predicted sX sY sZ of a design "
                                   "(targets, stations, lens, pixel size, image sigma).")
    p.add_argument("--design", required=True, help="design JSON file (see README)")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(func=run, out_kind="folder")


def run(args):
    from rockphoto_plugin.app.run_report import sigma_columns
    from rockphoto_plugin.core.jobs import run_plan
    try:
        s = run_plan(args.design, args.out)
    except AdjustmentError as exc:
        print("rockphoto: pre-analysis failed: %s" % exc, file=sys.stderr)
        return 3
    print("%d photos, %d of %d targets seen in two photos or more, %.1f rays per target"
          % (s["photos"], s["targets_seen"], s["targets"], s["rays_per_target_mean"]))
    texts, unit = sigma_columns([s[k] for k in ("sigma_X", "sigma_Y", "sigma_Z", "sigma_XYZ")])
    print("predicted precision  sX %s  sY %s  sZ %s  sXYZ %s %s (image sigma %.3g px)"
          % (*texts, unit, s["sigma_px"]))
    if s["targets_not_seen_twice"]:
        print("warning: not seen in two photos: %s" % ", ".join(s["targets_not_seen_twice"]))
    if s["targets_undetermined"]:
        print("warning: seen along parallel rays only (from one station), not determined: %s"
              % ", ".join(s["targets_undetermined"]))
    return 0
