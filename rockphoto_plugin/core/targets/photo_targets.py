"""Targets in one photo: detection (seed 4.1.1), coded-target decoding and
provisional ids for the uncoded ones — shared by the ``detect`` command, its
Processing algorithm and the photo pipeline."""
import csv
import math
import os

import numpy as np

from ..csv_cells import spreadsheet_safe
from ..errors import InputError
from ..photos import IMAGE_EXTENSIONS
from ..project_files import read_table
from . import aruco, ringcodes
from .detection import detect_targets
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

#: observations.csv of ``detect`` and ``pipeline``: the engine's columns plus
#: the detector's sigma, the imaged ellipse (full axes, major axis direction
#: from the column axis toward the row axis) and the kind of target
OBS_COLUMNS = ["image", "target", "col_px", "row_px", "sigma_px", "diameter_px", "minor_px",
               "angle_deg", "kind"]


def image_list(path):
    """(image name, photo path) of an images CSV (paths relative to its folder)
    or of a single photo."""
    if path.lower().endswith(IMAGE_EXTENSIONS):
        return [(os.path.splitext(os.path.basename(path))[0], path)]
    rows = read_table(path, ["image"], ["path", "camera"])
    base = os.path.dirname(os.path.abspath(path))
    out = []
    for line, rec in rows:
        p = rec.get("path") or rec["image"]
        if not p:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "no path for image '{image}'"),
                                     image=rec["image"]), path=path, line=line,
                             field="path")
        out.append((rec["image"], p if os.path.isabs(p) else os.path.join(base, p)))
    if not out:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no image listed")), path=path)
    return out


def check_codes(codes):
    """The coded families asked for (``ringcodes.KINDS``, ``aruco[:DICT_…]``)
    as a tuple; InputError (field ``--codes``) for an unknown family or two
    families printed with the same ring (their tables share words)."""
    out = tuple(c.strip().lower() for c in codes if c.strip())
    known = ", ".join(list(ringcodes.KINDS) + ["aruco"])
    for c in out:
        if c not in ringcodes.KINDS and not c.startswith("aruco"):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "unknown code family '{c}' ({known})"),
                                     c=c, known=known), field="--codes")
    rings = [c for c in out if c in ringcodes.KINDS]
    for a in rings:
        same = [b for b in rings if b != a and ringcodes.KINDS[b] == ringcodes.KINDS[a]]
        if same:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{a} and {same} have the same {KINDS}-sector ring and "
                                     "cannot be read together: use one"),
                                     a=a, same=same[0], KINDS=int(ringcodes.KINDS[a])),
                             field="--codes")
    return out


def parse_codes(text, min_diameter_px=5.0, max_diameter_px=60.0):
    """The checked coded families of a ``--codes`` text (comma-separated;
    ``none`` or empty for none), and the diameter range."""
    if max_diameter_px <= min_diameter_px:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be larger than --min-diameter-px ({min_diameter_px:g})"),
                                 min_diameter_px=min_diameter_px),
                         field="--max-diameter-px")
    codes = []
    for c in (c.strip() for c in (text or "").split(",")):
        family, sep, dictionary = c.partition(":")
        family = family.lower()
        if family in ("", "none"):
            continue
        if family == "aruco":
            try:
                aruco._dictionary(dictionary.upper() or "DICT_4X4_50")
            except ValueError as exc:
                raise InputError(message_of(exc), field="--codes") from None
            codes.append(family + sep + dictionary.upper())
        elif family in ringcodes.KINDS and not sep:
            codes.append(family)
        else:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "unknown code family '{c}' ({value}, aruco[:DICT_4X4_50])"),
                                     c=c, value=", ".join(ringcodes.KINDS)), field="--codes")
    return check_codes(codes)


def detect_photo(gray, name, polarity="bright", codes=("ring12",), min_diameter_px=5.0,
                 max_diameter_px=60.0, centre="ellipse", min_contrast=0.03, min_snr=8.0):
    """Rows (image, target, col, row, sigma, diameter, kind, minor, angle in
    radians) for one photo, the number of targets below the size rule and
    the median background tilt of its bright targets (NaN for dark ones; see
    :func:`background_warning`).  ``min_contrast`` is a
    fraction of the full scale (0.15: retro-reflective targets, fast)."""
    ts = detect_targets(gray, polarity, min_diameter_px=min(min_diameter_px, 5.0),
                        max_diameter_px=max_diameter_px, min_contrast=min_contrast,
                        min_snr=min_snr)
    small = int((ts.diameter < min_diameter_px).sum())
    col = ts.col_ellipse.copy() if centre == "ellipse" else ts.col.copy()
    row = ts.row_ellipse.copy() if centre == "ellipse" else ts.row.copy()
    bad = ~np.isfinite(col)
    col[bad], row[bad] = ts.col[bad], ts.row[bad]
    rows, used = [], np.zeros(len(ts), bool)
    rings = [c for c in codes if c in ringcodes.KINDS]
    if rings and len(ts):
        img = np.asarray(gray, np.float32)
        if ts.polarity == "dark":
            img = -img
        decoded = ringcodes.decode(img, ts, kinds=tuple(rings))
        for i, kind, ident, _ in decoded:
            rows.append((name, "%s_%d" % (kind, ident), col[i], row[i], ts.sigma[i],
                         ts.diameter[i], kind, ts.minor[i], ts.angle[i]))
            used[i] = True
        used |= _ring_fragments(img, ts, decoded)
    for c in codes:
        if c.startswith("aruco"):
            dic = c.split(":", 1)[1] if ":" in c else "DICT_4X4_50"
            for ident, mc, mr, _ in aruco.detect_markers(gray, dic):
                rows.append((name, "aruco_%d" % ident, mc, mr, 0.1, float("nan"), "aruco",
                             float("nan"), float("nan")))
    k = 0
    for i in range(len(ts)):
        if used[i] or ts.diameter[i] < min_diameter_px:
            continue
        k += 1
        rows.append((name, "u_%s_%04d" % (name, k), col[i], row[i], ts.sigma[i],
                     ts.diameter[i], "uncoded", ts.minor[i], ts.angle[i]))
    tilt = float(np.median(ts.background_tilt)) if len(ts) and ts.polarity == "bright" \
        else float("nan")
    return rows, small, tilt


def detect_file(job):
    """:func:`detect_photo` on a photo file, for a worker of
    :func:`..parallel.ordered_map`: ``job`` is (path, name, channel,
    least photo side, (width, height) expected or None, then the arguments of
    :func:`detect_photo` after ``name``).  Returns ("ok", rows, small, tilt),
    ("size", width, height) when the photo is not of the expected size, or
    ("error", message, path, line, field) for a photo that cannot be read
    (the parts of its InputError)."""
    from ..photos import read_photo
    path, name, channel, min_side, expect = job[:5]
    try:
        photo = read_photo(path, channel, min_side)
    except InputError as exc:
        return ("error", exc.problem, exc.path, exc.line, exc.field)
    h, w = photo.gray.shape
    if expect is not None and (w, h) != tuple(expect):
        return ("size", w, h)
    rows, small, tilt = detect_photo(photo.gray, name, *job[5:])
    return ("ok", rows, small, tilt)


def _ring_fragments(img, ts, decoded):
    """Dots that are pieces of a coded target (code-ring sectors, MMVII's
    corner digits): anything within a decoded target's printed extent, and,
    around a dot that carries a ring it could not read (a shadowed ring,
    another family), the dots with the place and shape of a ring sector
    (:func:`ringcodes.ring_sectors`) -- not the round plain dots that happen
    to lie near a larger one in a dense field."""
    out = np.zeros(len(ts), bool)
    done = set()
    for i, kind, _, _ in decoded:
        out |= ringcodes.within_target(ts, i, 1.1 * ringcodes.outer_radius(kind))
        done.add(i)
    hosts = [i for i in np.flatnonzero(ringcodes.ring_bearing(img, ts)) if i not in done]
    return out | ringcodes.ring_sectors(ts, hosts)


#: median background tilt (change of the background across a target's radius
#: per unit of its amplitude) above which the predicted precision is flagged:
#: on rendered surveys 0.001-0.0025 gave true error/sigma 0.98-1.02, 0.010
#: (rock at 25 % of the targets' brightness, in daylight) 1.2-1.4
BACKGROUND_TILT_WARN = 0.005


def background_warning(tilts):
    """A warning when the surface under the (bright) targets is uneven
    enough to bias their centres the same way in every photo, or None.
    ``tilts``: the per-photo medians of :func:`detect_photo`."""
    t = np.asarray([v for v in tilts if np.isfinite(v)])
    if not len(t) or np.median(t) <= BACKGROUND_TILT_WARN:
        return None
    return (Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "the surface around the targets is bright and uneven (its brightness changes "
                    "by {x:.1f} % of the targets' contrast across a target's radius, median of "
                    "{n} photos): this biases each target's centre the same way in every photo, "
                    "which the adjustment cannot see, so the predicted sigmas may be optimistic "
                    "(by 1.2-1.4x on rendered surveys of this kind); flash-lit retro-reflective "
                    "targets or targets on a dark mask avoid it"),
                    x=100 * np.median(t), n=len(t)))


#: least sigma_px written for a detected target (``detect``, ``pipeline`` and
#: their Processing algorithms).  The detector's sigma propagates the pixel
#: noise only; on rendered targets the true error per axis is 0.010 px for
#: 7 px dots, 0.007 px for 15 px, 0.005 px for 30 px at 1 % noise, and at 0.3 %
#: noise the stated sigma of 15 px dots is 0.004 px against 0.0045 px true.
#: On the rendered slope survey (``make demo``) the pipeline's sigma0 is 1.30
#: with a floor of 0.005 px, 0.97 with 0.009, 0.90 with 0.01, 0.47 with 0.02
#: (coordinate error / predicted sigma 1.07, 0.995, 0.99, 1.01).
SIGMA_FLOOR_PX = 0.01


def write_observations(path, rows, sigma_floor_px=SIGMA_FLOOR_PX, extra=None):
    """observations.csv (:data:`OBS_COLUMNS`) of detection rows; sigma_px is
    the detector's estimate, at least ``sigma_floor_px``.  ``extra`` adds
    columns: {name: per-row values (numbers, NaN written empty)}."""
    extra = extra or {}
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(OBS_COLUMNS + list(extra))
        for k, r in enumerate(rows):
            w.writerow([spreadsheet_safe(r[0]), spreadsheet_safe(r[1]), "%.4f" % r[2],
                        "%.4f" % r[3],
                        "%.4f" % max(r[4], sigma_floor_px), _num("%.2f", r[5]),
                        _num("%.2f", r[7]), _num("%.1f", math.degrees(r[8])), r[6]]
                       + [_num("%.4f", v[k]) for v in extra.values()])


def _num(fmt, value):
    return fmt % value if np.isfinite(value) else ""
