"""``pipeline``: photos → detect → identify codes → scale bars → orient from
the coded targets → match the uncoded targets → bundle adjustment."""
import sys

from rockphoto_plugin.commands.detect import add_detection_arguments, detection_codes
from rockphoto_plugin.commands.options import at_least, positive
from rockphoto_plugin.core.camera_model import DEFAULT_CALIB
from rockphoto_plugin.core.datum import DATUMS
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.core.parallel import MAX_DEFAULT_WORKERS
from rockphoto_plugin.core.targets.photo_targets import SIGMA_FLOOR_PX


def add_parser(sub):
    p = sub.add_parser("pipeline", help="photos to coordinates: detect, identify, match, adjust",
                       description="Detects and decodes targets, orients the photos from the "
                                   "coded targets, matches the uncoded ones and adjusts; writes "
                                   "the adjust output folder plus observations.csv, "
                                   "scalebars.csv and matching.json.")
    p.add_argument("--images", required=True,
                   help="images CSV (image,camera,path; paths relative to its folder)")
    p.add_argument("--cameras", required=True, help="cameras CSV (starting values)")
    p.add_argument("--scalebars", help="scale bars CSV (from,to,length_m,sigma_m)")
    p.add_argument("--bars-library", help="bar library CSV (bar,from_id,to_id,length_m,sigma_m)"
                                          ": bars whose coded targets are found are used")
    p.add_argument("--control", help="control points CSV (target,X,Y,Z,sX,sY,sZ)")
    add_detection_arguments(p)
    p.add_argument("--datum", choices=DATUMS)
    p.add_argument("--calib", default=DEFAULT_CALIB, help="free interior parameters (as adjust)")
    p.add_argument("--sigma-floor-px", type=positive, default=SIGMA_FLOOR_PX,
                   help="lower bound of the detector's sigma per observation (default "
                        "%(default)s px, as detect)")
    p.add_argument("--match-tol-px", type=positive,
                   help="matching tolerance (default: from the coded orientation's RMS)")
    p.add_argument("--no-reject", action="store_true", help="report blunders, do not reject")
    p.add_argument("--no-eccentricity", action="store_true",
                   help="do not correct the perspective eccentricity of the circular targets "
                        "(estimated from a first adjustment: disc normal and radius from the "
                        "imaged ellipses)")
    p.add_argument("--workers", type=at_least(0), default=0,
                   help="photos detected at once, in threads (default 0: one per core, at "
                        "most %d; 1: one by one); the result does not depend on it"
                   % MAX_DEFAULT_WORKERS)
    p.add_argument("--processes", action="store_true",
                   help="detect in worker processes instead of threads (each loads its own "
                        "numpy and OpenCV, ~150 MB); the result is the same")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(func=run, out_kind="folder")


def run(args):
    from rockphoto_plugin.commands.adjust import print_summary
    from rockphoto_plugin.core.pipeline import run_pipeline
    codes = detection_codes(args)
    try:
        s = run_pipeline(args.images, args.cameras, args.out, scalebars=args.scalebars,
                         bars_library=args.bars_library, control=args.control,
                         polarity=args.polarity, channel=args.channel, codes=codes,
                         min_diameter_px=args.min_diameter_px,
                         max_diameter_px=args.max_diameter_px, centre=args.centre,
                         datum=args.datum, calib=args.calib,
                         sigma_floor_px=args.sigma_floor_px, tol_px=args.match_tol_px,
                         reject=not args.no_reject, eccentricity=not args.no_eccentricity,
                         feedback=print, workers=args.workers,
                         processes=args.processes)
    except AdjustmentError as exc:
        print("rockphoto: pipeline failed: %s" % exc, file=sys.stderr)
        return 3
    m = s["matching"]
    print("matching: %d uncoded targets from %d of %d detections (rays per target %s), "
          "%d ambiguous point(s) and %d ambiguous ray(s) left out, tolerance %.2f px"
          % (m["tracks"], m["matched_detections"], m["uncoded_detections"],
             m["rays_per_track"], m["ambiguous_points"], m["ambiguous_rays"], m["tol_px"]))
    print_summary(s)
    return 0
