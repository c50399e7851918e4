"""``detect``: targets from photos → the engine's observations file with the
extra columns ``sigma_px,diameter_px,kind``."""
import sys

from rockphoto_plugin.app.detect_job import DetectFilesRequest, detect_files
from rockphoto_plugin.commands.options import positive
from rockphoto_plugin.core.photos import CHANNELS
from rockphoto_plugin.core.targets.photo_targets import parse_codes


def add_detection_arguments(p):
    """The options of the detector shared with ``pipeline``: --polarity,
    --channel, --codes, --min/--max-diameter-px, --centre."""
    p.add_argument("--polarity", choices=("bright", "dark", "auto"), default="bright")
    p.add_argument("--channel", choices=CHANNELS, default="green",
                   help="band of a colour photo that is measured: green (default; lateral "
                        "chromatic aberration shifts red and blue), red, blue, or luma (grey "
                        "mix)")
    p.add_argument("--codes", default="ring12",
                   help="coded families, comma-separated: ring12, ring14, mmvii14 (MicMac "
                        "MMVII's 14-bit numbering), aruco[:DICT_4X4_50], none")
    p.add_argument("--min-diameter-px", type=positive, default=5.0,
                   help="seed's size rule: smaller targets are left out (default 5)")
    p.add_argument("--max-diameter-px", type=positive, default=60.0)
    p.add_argument("--centre", choices=("centroid", "ellipse"), default="ellipse",
                   help="ellipse-fit centre (default: measured more accurate on rendered "
                        "and real photos) or the centroid of eq. 4.1.1")


def detection_codes(args):
    """The checked coded families of ``--codes`` (and the diameter range)."""
    return parse_codes(args.codes, args.min_diameter_px, args.max_diameter_px)


def add_parser(subparsers):
    p = subparsers.add_parser("detect", help="detect targets in photos (seed 4.1.2)")
    p.add_argument("--images", required=True,
                   help="images.csv (image,camera,path; paths relative to its folder) "
                        "or one photo file")
    add_detection_arguments(p)
    p.add_argument("--min-contrast", type=float, default=0.03,
                   help="least target contrast as a fraction of the full scale (default "
                        "0.03); 0.15 suits retro-reflective targets lit by a flash and is "
                        "the fast path on textured rock (texture is rejected earlier)")
    p.add_argument("--min-snr", type=positive, default=8.0,
                   help="least target amplitude over the pixel noise (default 8)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=run, out_kind="file")


def run(args):
    res = detect_files(DetectFilesRequest(
        args.images, args.out, args.polarity, args.channel, args.codes, args.min_diameter_px,
        args.max_diameter_px, args.centre, args.min_contrast, args.min_snr))
    for line in res.messages:
        print(line)
    for line in res.warnings:
        print("rockphoto: warning: %s" % line, file=sys.stderr)
    return 1 if res.skipped else 0
