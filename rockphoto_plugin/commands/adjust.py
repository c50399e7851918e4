"""``adjust``: self-calibrating bundle adjustment of one survey."""
import sys

from rockphoto_plugin.commands.options import positive
from rockphoto_plugin.core.camera_model import DEFAULT_CALIB
from rockphoto_plugin.core.datum import DATUMS
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.core.split_check import KEYS as SPLIT_KEYS


def add_parser(sub):
    p = sub.add_parser("adjust", help="bundle adjustment of one survey",
                       description="Self-calibrating free-network bundle adjustment "
                                   "(seed ch. 2-4).")
    p.add_argument("--cameras", required=True, help="cameras CSV")
    p.add_argument("--images", required=True, help="images CSV")
    p.add_argument("--observations", required=True, help="image observations CSV")
    p.add_argument("--scalebars", help="scale bars CSV (from,to,length_m,sigma_m)")
    p.add_argument("--control", help="control points CSV (target,X,Y,Z,sX,sY,sZ)")
    p.add_argument("--datum", choices=DATUMS,
                   help="inner-points (G3, default without control), inner-all (G1G3) or "
                        "control (default with --control)")
    p.add_argument("--calib", default=DEFAULT_CALIB,
                   help="the lens model: 'default' (Brown's c,xp,yp,k1,k2,k3,p1,p2, and the "
                        "affinity b1,b2 when significant), 'extended' (also polynomial "
                        "corrections of degree 3-6, each group kept when significant), "
                        "'brown', or a list of free parameters, e.g. c,xp,yp,k1,k2 (groups b, "
                        "poly3..poly6; name=sigma weights one; 'none' for a calibrated camera)")
    p.add_argument("--split-check", choices=SPLIT_KEYS, metavar="BY",
                   help="check the stated precision without a reference: adjust two "
                        "independent photo sets (by camera, series or station) alone and "
                        "compare")
    p.add_argument("--sigma-px", type=positive, default=0.1,
                   help="a-priori image sigma where observations give none (default 0.1)")
    p.add_argument("--no-reject", action="store_true",
                   help="report blunders but do not reject them")
    p.add_argument("--critical-value", type=positive, default=4.0,
                   help="data-snooping critical value of the normalised residual (default 4)")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(func=run, out_kind="folder")


def run(args):
    from rockphoto_plugin.core.jobs import run_adjust
    try:
        s = run_adjust(args.cameras, args.images, args.observations, args.out,
                       scalebars=args.scalebars, control=args.control, datum=args.datum,
                       calib=args.calib, sigma_px=args.sigma_px, reject=not args.no_reject,
                       critical_value=args.critical_value, split_by=args.split_check)
    except AdjustmentError as exc:
        print("rockphoto: adjustment failed: %s" % exc, file=sys.stderr)
        return 3
    print_summary(s)
    return 0


def print_summary(s, stream=None):
    from rockphoto_plugin.app.run_report import SCALE_ARBITRARY, sigma_columns
    out = stream or sys.stdout
    print("datum %s, %d observations, %d unknowns, %d constraints, redundancy %d"
          % (s["datum"], s["observations"], s["unknowns"], s["constraints"], s["redundancy"]),
          file=out)
    print("sigma0 %.4f (%.4f px), RMS %.4f px, %d iterations%s"
          % (s["sigma0"], s["sigma0_px"], s["rms_px"], s["iterations"],
             "" if s["converged"] else " (NOT converged)"), file=out)
    texts, unit = sigma_columns([s[k] for k in ("sigma_X", "sigma_Y", "sigma_Z", "sigma_XYZ")],
                                s["scale_defined"])
    print("internal precision  sX %s  sY %s  sZ %s  sXYZ %s %s" % (*texts, unit or
                                                                  SCALE_ARBITRARY), file=out)
    sn = s.get("snooping")
    if sn:
        print("data snooping: %d rejected in %d round(s), level |w| > %.2f, sigma0 %.4f -> "
              "%.4f, stopped: %s" % (sn["rejected"], sn["rounds"], sn["level"],
                                     sn["sigma0_before"], sn["sigma0_after"], sn["stop"]),
              file=out)
        rs = sn.get("robust_start")
        if rs:
            print("robust start (the first least squares were contaminated: RMS %.2f x the "
                  "robust scale): %d left out by %d Huber and %d trimming step(s) at |v| > "
                  "%.2f x scale, %s re-admitted at the end"
                  % (rs["contamination"], rs["rejected"], rs["huber_steps"], rs["trim_steps"],
                     rs["level"], rs.get("readmitted") or 0), file=out)
    lm = s.get("lens_model")
    if lm:
        print("lens model %s: %s" % (lm["model"], ", ".join(lm["kept"]) or "Brown only"),
              file=out)
    sc = s.get("split_check")
    if sc:
        print("split check by %s: %d common targets, differences %.2f x their stated sigma "
              "(X %.2f, Y %.2f, Z %.2f)" % (sc["key"], sc["common_targets"], sc["ratio"],
                                            sc["ratio_X"], sc["ratio_Y"], sc["ratio_Z"]),
              file=out)
    for r in s["rejected"]:
        print("rejected: photo %s target %s (w = %.1f)" % (r["image"], r["target"], r["w"]),
              file=out)
    for w in s["warnings"]:
        print("warning: %s" % w, file=out)
    if s.get("seconds") is not None:
        print("%.2f s" % s["seconds"], file=out)


