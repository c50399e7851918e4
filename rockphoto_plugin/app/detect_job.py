"""Targets from a list of photos into an observations file: the typed job
shared by the ``detect`` command and the Processing algorithm."""
from dataclasses import dataclass, field
from typing import List

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import atomic_path, check_output
from rockphoto_plugin.core.photos import CHANNELS, min_photo_side, read_photo
from rockphoto_plugin.core.targets.photo_targets import (background_warning, detect_photo,
                                                         image_list, parse_codes,
                                                         write_observations)
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of


@dataclass
class DetectFilesRequest:
    images: str                      # images.csv (image,path) or one photo
    out: str                         # observations.csv
    polarity: str = "bright"         # bright, dark or auto
    channel: str = "green"
    codes: str = "ring12"            # comma-separated families, or none
    min_diameter_px: float = 5.0
    max_diameter_px: float = 60.0
    centre: str = "ellipse"          # ellipse or centroid (eq. 4.1.1)
    min_contrast: float = 0.03
    min_snr: float = 8.0


@dataclass
class DetectFilesResult:
    observations: int
    coded: int
    skipped: List[str] = field(default_factory=list)        # photos that could not be read
    messages: List[str] = field(default_factory=list)       # one line per photo
    warnings: List[str] = field(default_factory=list)


def _check(req):
    if req.polarity not in ("bright", "dark", "auto"):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown polarity '{polarity}' (bright, dark, auto)"),
                                 polarity=req.polarity),
                         field="--polarity")
    if req.channel not in CHANNELS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown colour channel '{channel}' ({channel2})"),
                                 channel=req.channel, channel2=", ".join(CHANNELS)),
                         field="--channel")
    if req.centre not in ("ellipse", "centroid"):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown centre '{centre}' (ellipse, centroid)"),
                                 centre=req.centre), field="--centre")
    for name, value in (("min-diameter-px", req.min_diameter_px),
                        ("max-diameter-px", req.max_diameter_px), ("min-snr", req.min_snr)):
        if not value > 0:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "must be positive, not {value}"),
                                     value=value), field="--" + name)
    if not 0.0 <= req.min_contrast < 1.0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "--min-contrast is a fraction of the full scale, 0 to 1, not "
                                 "{min_contrast:g}"),
                                 min_contrast=req.min_contrast), field="--min-contrast")


def detect_files(req, feedback=None):
    """Detect and decode the targets of every photo; a photo that cannot be
    read is skipped and named (it is the error when it is the only one);
    ``req.out`` is written at the end, atomically."""
    _check(req)
    codes = parse_codes(req.codes, req.min_diameter_px, req.max_diameter_px)
    check_output(req.out, "file")
    images = image_list(req.images)
    seen = set()
    for name, _ in images:
        if name in seen:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "image '{name}' listed twice"),
                                     name=name), path=req.images, field="image")
        seen.add(name)
    out_rows, tilts = [], []
    res = DetectFilesResult(0, 0)
    for k, (name, path) in enumerate(images):
        if feedback is not None:
            if feedback.is_canceled():
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "cancelled by the user")))
            feedback.progress(k / len(images), name)
        try:
            photo = read_photo(path, req.channel, min_photo_side(req.max_diameter_px))
        except InputError as exc:
            if len(images) == 1:
                raise
            res.warnings.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "{msg} (photo '{name}' skipped)"),
                                        msg=message_of(exc), name=name))
            res.skipped.append(name)
            continue
        rows, small, tilt = detect_photo(photo.gray, name, req.polarity, codes,
                                         req.min_diameter_px, req.max_diameter_px, req.centre,
                                         min_contrast=req.min_contrast, min_snr=req.min_snr)
        out_rows += rows
        tilts.append(tilt)
        coded = sum(r[6] != "uncoded" for r in rows)
        res.messages.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{name}: {n} targets ({coded} coded){detail}"),
                                    name=name, n=len(rows), coded=int(coded),
                                    detail=Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        ", {small} below the {min_diameter_px:.0f} px size rule "
                                        "left out"),
                                        small=int(small), min_diameter_px=req.min_diameter_px)
                                    if small else ""))
    if len(res.skipped) == len(images):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "none of the {n} photos could be read"),
                                 n=len(images)), path=req.images)
    with atomic_path(req.out) as tmp:
        write_observations(tmp, out_rows)
    warning = background_warning(tilts)
    if warning:
        res.warnings.append(warning)
    res.observations = len(out_rows)
    res.coded = sum(r[6] != "uncoded" for r in out_rows)
    return res
