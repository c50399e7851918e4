"""``detect``: targets from photos → the engine's observations file with the
extra columns ``sigma_px,diameter_px,kind``."""
import sys

from rockphoto_plugin.commands.options import positive
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import atomic_path
from rockphoto_plugin.core.photos import CHANNELS
from rockphoto_plugin.core.targets.photo_targets import (background_warning, check_codes,
                                                         detect_photo, image_list,
                                                         write_observations)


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
    if args.max_diameter_px <= args.min_diameter_px:
        raise InputError("must be larger than --min-diameter-px (%g)" % args.min_diameter_px,
                         field="--max-diameter-px")
    from rockphoto_plugin.core.targets import aruco, ringcodes
    codes = []
    for c in (c.strip() for c in args.codes.split(",")):
        family, sep, dictionary = c.partition(":")
        family = family.lower()
        if family in ("", "none"):
            continue
        if family == "aruco":
            try:
                aruco._dictionary(dictionary.upper() or "DICT_4X4_50")
            except ValueError as exc:
                raise InputError(str(exc), field="--codes") from None
            codes.append(family + sep + dictionary.upper())
        elif family in ringcodes.KINDS and not sep:
            codes.append(family)
        else:
            raise InputError("unknown code family '%s' (%s, aruco[:DICT_4X4_50])"
                             % (c, ", ".join(ringcodes.KINDS)), field="--codes")
    return check_codes(codes)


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
    from rockphoto_plugin.core.photos import min_photo_side, read_photo
    codes = detection_codes(args)
    if not 0.0 <= args.min_contrast < 1.0:
        raise InputError("--min-contrast is a fraction of the full scale, 0 to 1, not %g"
                         % args.min_contrast, field="--min-contrast")
    images = image_list(args.images)
    seen = set()
    for name, _ in images:
        if name in seen:
            raise InputError("image '%s' listed twice" % name, path=args.images, field="image")
        seen.add(name)
    out_rows, failed, tilts = [], [], []
    for name, path in images:
        try:
            photo = read_photo(path, args.channel, min_photo_side(args.max_diameter_px))
        except InputError as exc:
            if len(images) == 1:
                raise
            print("rockphoto: warning: %s (photo '%s' skipped)" % (exc, name), file=sys.stderr)
            failed.append(name)
            continue
        rows, small, tilt = detect_photo(photo.gray, name, args.polarity, codes,
                                         args.min_diameter_px, args.max_diameter_px, args.centre,
                                         min_contrast=args.min_contrast, min_snr=args.min_snr)
        out_rows += rows
        tilts.append(tilt)
        print("%s: %d targets (%d coded)%s" % (
            name, len(rows), sum(r[6] != "uncoded" for r in rows),
            ", %d below the %.0f px size rule left out" % (small, args.min_diameter_px)
            if small else ""))
    if len(failed) == len(images):
        raise InputError("none of the %d photos could be read" % len(failed), path=args.images)
    with atomic_path(args.out) as tmp:
        write_observations(tmp, out_rows)
    warning = background_warning(tilts)
    if warning:
        print("rockphoto: warning: %s" % warning, file=sys.stderr)
    return 1 if failed else 0
