"""Photo import: JPEG, TIFF, PNG (8/16 bit, grey or colour) and a small
EXIF reader (JPEG APP1 / TIFF IFDs) to propose a camera's starting values
(camera constant c ≈ focal length, pixel size from the focal-plane
resolution or the camera table in ``resources/camera_table.csv``), and the
cameras of a set of photos (:func:`propose_cameras`: one per body -- by its
serial number where the EXIF or a Nikon maker note has one, else one per
photo series or folder -- and focal length).

A truncated JPEG or PNG (an interrupted copy) is refused: OpenCV would
decode a JPEG's missing part as flat grey without a word."""
import math
import os
import re
import struct
from dataclasses import dataclass, field

import cv2
import numpy as np

from ..paths import resource
from .errors import InputError
from .input_paths import check_regular_file
from .project_files import _name, _number, read_table
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".tif", ".tiff", ".png")
# Which band of a colour photo is measured.  Lateral chromatic aberration
# scales the red and blue images about the centre against the green one (on
# the DBAT camcal photos by 4–7e-4, i.e. 0.3–0.6 px at the edge), so a grey
# mix of the bands blurs and shifts the centres; one band avoids that.  Green
# is the default: half the photosites of a Bayer sensor, the best SNR.
CHANNELS = ("green", "red", "blue", "luma")
_BAND = {"blue": 0, "green": 1, "red": 2}
CAMERA_TABLE = resource("camera_table.csv")
_TAGS = {0x010F: "Make", 0x0110: "Model", 0x0100: "ImageWidth", 0x0101: "ImageLength",
         0x8769: "ExifIFD", 0x920A: "FocalLength", 0xA002: "PixelXDimension",
         0xA003: "PixelYDimension", 0xA20E: "FocalPlaneXResolution",
         0xA20F: "FocalPlaneYResolution", 0xA210: "FocalPlaneResolutionUnit",
         0xA405: "FocalLengthIn35mmFilm", 0xC614: "UniqueCameraModel",
         0x9003: "DateTimeOriginal",
         0xA431: "BodySerialNumber", 0xC62F: "CameraSerialNumber", 0x927C: "MakerNote"}
#: the serial number's tag in a Nikon maker note (type 3: "Nikon\0", version,
#: then a TIFF header of its own)
_NIKON_SERIAL = 0x001D
_SIZES = {1: 1, 2: 1, 3: 2, 4: 4, 5: 8, 7: 1, 9: 4, 10: 8}


@dataclass
class Photo:
    path: str
    gray: np.ndarray                 # 2-D, dtype as stored (uint8/uint16/float32)
    bit_depth: int
    exif: dict = field(default_factory=dict)

    def as_float(self):
        """Grey values scaled to 0…1 (float32)."""
        g = self.gray
        if g.dtype == np.uint8:
            return g.astype(np.float32) / 255.0
        if g.dtype == np.uint16:
            return g.astype(np.float32) / 65535.0
        return g.astype(np.float32)


#: the least side of a photo in which targets are looked for
MIN_PHOTO_SIDE_PX = 32


def min_photo_side(max_diameter_px):
    """Least side (px) of a photo that can hold a target of up to
    ``max_diameter_px`` (the detector's background window is a sixth of it)."""
    return max(MIN_PHOTO_SIDE_PX, int(math.ceil(max_diameter_px / 3.0)))


def _jpeg_complete(data):
    """Whether a JPEG's marker segments and entropy-coded data run to its
    end-of-image marker (FFD9); trailing data after it is allowed."""
    i, n = 2, len(data)
    while i + 2 <= n:
        if data[i] != 0xFF:
            return False
        marker = data[i + 1]
        if marker == 0xD9:
            return True
        if marker == 0xFF or 0xD0 <= marker <= 0xD7 or marker == 0x01:
            i += 1 if marker == 0xFF else 2
            continue
        if i + 4 > n:
            return False
        i += 2 + struct.unpack(">H", data[i + 2:i + 4])[0]
        if marker == 0xDA:                       # entropy-coded data up to the next marker
            while True:
                i = data.find(b"\xff", i)
                if i < 0 or i + 1 >= n:
                    return False
                if data[i + 1] == 0x00 or 0xD0 <= data[i + 1] <= 0xD7:
                    i += 2
                else:
                    break
    return False


def _truncated(data):
    """A problem of a truncated JPEG or PNG, or None."""
    if data[:2] == b"\xff\xd8" and not _jpeg_complete(data):
        return Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "truncated or corrupt JPEG (the data end before the end-of-image marker)"))
    if data[:8] == b"\x89PNG\r\n\x1a\n" and data.rfind(b"IEND") < 0:
        return Message(QT_TRANSLATE_NOOP("EngineMessages", "truncated PNG (no IEND chunk)"))
    return None


def read_photo(path, channel="green", min_side_px=0):
    """Read a photo as one grey band (dtype kept) with its EXIF: a colour
    photo gives its ``channel`` (green, red, blue, or luma = the ITU-R 601
    mix); a grey photo is taken as it is.  InputError naming the file when it
    is missing, not an image, truncated or corrupt, or smaller than
    ``min_side_px`` (see :func:`min_photo_side`)."""
    if channel not in CHANNELS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown colour channel '{channel}' ({channel2})"),
                                 channel=channel, channel2=", ".join(CHANNELS)),
                         field="channel")
    check_regular_file(path)
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except FileNotFoundError:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "photo not found")),
                         path=path) from None
    except OSError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot read the photo: {strerror}"),
                                 strerror=exc.strerror), path=path) from None
    problem = _truncated(data)
    if problem:
        raise InputError(problem, path=path)
    if not data:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the photo file is empty (0 bytes)")), path=path)
    try:
        img = cv2.imdecode(np.frombuffer(data, np.uint8),
                           cv2.IMREAD_UNCHANGED | cv2.IMREAD_ANYDEPTH)
    except cv2.error:
        img = None
    if img is None or img.size == 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)")),
                         path=path)
    if min(img.shape[:2]) < min_side_px:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the photo is {shape}×{shape2} px: too small to hold a target "
                                 "(at least {min_side_px} px a side)"),
                                 shape=int(img.shape[1]), shape2=int(img.shape[0]),
                                 min_side_px=int(min_side_px)), path=path)
    if img.dtype.kind == "f" and not np.isfinite(img).all():
        bad = int(np.count_nonzero(~np.isfinite(img)))
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "{bad} of the photo's {total} pixel values are not numbers "
            "(NaN or infinite): fill them or export the photo again"),
            bad=bad, total=int(img.size)), path=path)
    if img.ndim == 3 and img.shape[2] == 1:
        img = img[:, :, 0]
    if img.ndim == 3:
        if img.dtype not in (np.uint8, np.uint16, np.float32):
            img = img.astype(np.float32)
        if channel == "luma":
            code = cv2.COLOR_BGRA2GRAY if img.shape[2] == 4 else cv2.COLOR_BGR2GRAY
            img = cv2.cvtColor(img, code)
        else:
            img = np.ascontiguousarray(img[:, :, _BAND[channel]])
    bits = {np.dtype(np.uint8): 8, np.dtype(np.uint16): 16}.get(img.dtype, 32)
    try:
        exif = read_exif(path)
    except (ValueError, struct.error, IndexError):
        exif = {}
    return Photo(str(path), img, bits, exif)


def read_exif(path):
    """EXIF tags of :data:`_TAGS` from a JPEG (APP1 'Exif') or a TIFF file."""
    with open(path, "rb") as fh:
        data = fh.read(256 * 1024)
    if data[:2] == b"\xff\xd8":
        i = 2
        while i + 4 <= len(data) and data[i] == 0xFF:
            marker, ln = data[i + 1], struct.unpack(">H", data[i + 2:i + 4])[0]
            if marker == 0xE1 and data[i + 4:i + 10] == b"Exif\0\0":
                return _parse_tiff(data[i + 10:i + 2 + ln])
            if marker == 0xDA:
                break
            i += 2 + ln
        return {}
    if data[:4] in (b"II*\0", b"MM\0*"):
        return _parse_tiff(data)
    return {}


def _parse_tiff(t):
    bo = "<" if t[:2] == b"II" else ">"
    out = {}

    def ifd(off, depth=0):
        n = struct.unpack(bo + "H", t[off:off + 2])[0]
        for k in range(n):
            e = off + 2 + 12 * k
            tag, typ, cnt = struct.unpack(bo + "HHI", t[e:e + 8])
            if tag not in _TAGS or typ not in _SIZES:
                continue
            size = _SIZES[typ] * cnt
            vo = e + 8 if size <= 4 else struct.unpack(bo + "I", t[e + 8:e + 12])[0]
            raw = t[vo:vo + size]
            if typ == 2:
                val = raw.split(b"\0")[0].decode("latin-1").strip()
            elif typ == 3:
                val = struct.unpack(bo + "H", raw[:2])[0]
            elif typ in (4, 9):
                val = struct.unpack(bo + ("I" if typ == 4 else "i"), raw[:4])[0]
            elif typ in (5, 10):
                a, b = struct.unpack(bo + ("II" if typ == 5 else "ii"), raw[:8])
                val = a / b if b else 0.0
            else:
                val = raw
            name = _TAGS[tag]
            if name == "ExifIFD":
                if depth == 0:
                    ifd(val, 1)
            elif name == "MakerNote":
                serial = _maker_note_serial(bytes(val))
                if serial:
                    out["MakerNoteSerial"] = serial
            else:
                out[name] = val
    ifd(struct.unpack(bo + "I", t[4:8])[0])
    return out


def _maker_note_serial(note):
    """The body serial number of a Nikon (type 3) maker note, or None (other
    makers' notes are not read)."""
    if note[:6] != b"Nikon\0" or len(note) < 18:
        return None
    t = note[10:]
    if t[:2] not in (b"II", b"MM"):
        return None
    bo = "<" if t[:2] == b"II" else ">"
    off = struct.unpack(bo + "I", t[4:8])[0]
    n = struct.unpack(bo + "H", t[off:off + 2])[0]
    for k in range(n):
        e = off + 2 + 12 * k
        tag, typ, cnt = struct.unpack(bo + "HHI", t[e:e + 8])
        if tag == _NIKON_SERIAL and typ == 2:
            vo = e + 8 if cnt <= 4 else struct.unpack(bo + "I", t[e + 8:e + 12])[0]
            return t[vo:vo + cnt].split(b"\0")[0].decode("latin-1").strip() or None
    return None


def body_serial(exif):
    """The camera body's serial number from the EXIF (BodySerialNumber, a
    DNG's CameraSerialNumber, a Nikon maker note's serial), or None."""
    for key in ("BodySerialNumber", "CameraSerialNumber", "MakerNoteSerial"):
        v = str(exif.get(key, "") or "").strip()
        if v and v.strip("0"):
            return v
    return None


def _norm(text):
    """A camera name for comparison: lower case, punctuation and repeated
    blanks removed."""
    return " ".join(re.sub(r"[^0-9a-z+-]+", " ", str(text).lower()).split())


def load_camera_table(path=CAMERA_TABLE):
    """{(make, model) normalised: (sensor_width_mm, sensor_height_mm)}; a bad
    row is an InputError naming its line."""
    table = {}
    cols = ["make", "model", "sensor_width_mm", "sensor_height_mm"]
    for line, rec in read_table(path, cols):
        table[(_norm(_name(rec, "make", path, line)), _norm(_name(rec, "model", path, line)))] = \
            tuple(_number(rec, c, path, line, positive=True) for c in cols[2:])
    return table


def lookup_camera(table, make="", model="", unique=""):
    """(sensor width, height) mm of a camera body in the table, by EXIF
    Make/Model or else by DNG/TIFF UniqueCameraModel (matched against the
    table's model, 'make model' and 'first word of make + model'), or None."""
    key = (_norm(make), _norm(model))
    if key in table:
        return table[key]
    names = [n for n in (_norm(unique), _norm(model)) if n]
    for (mk, md), size in table.items():
        if names and set(names) & {md, _norm(mk + " " + md),
                                   _norm(mk.split(" ")[0] + " " + md)}:
            return size
    return None


def propose_camera(photo, table=None):
    """Starting values {c_mm, pixel_size_mm, width_px, height_px, source,
    camera, serial, missing} from EXIF (``serial``: :func:`body_serial`):
    c = focal length; pixel size from the focal-plane resolution, else from
    the camera table's sensor width (found by Make/Model or
    UniqueCameraModel), else from the 35 mm equivalent focal length.  Values
    that cannot be found are None and named in ``missing`` (a list of
    one-line reasons)."""
    ex = photo.exif
    h, w = photo.gray.shape
    make, model = str(ex.get("Make", "")).strip(), str(ex.get("Model", "")).strip()
    if make and model.lower().startswith(make.split(" ")[0].lower()):
        make = ""                                  # 'NIKON CORPORATION', 'NIKON D800'
    camera = " ".join(v for v in (make, model) if v) or ex.get("UniqueCameraModel") or None
    out = dict(width_px=w, height_px=h, c_mm=ex.get("FocalLength") or None,
               pixel_size_mm=None, source=None, camera=camera, missing=[],
               serial=body_serial(ex))
    unit = {2: 25.4, 3: 10.0, 4: 1.0}.get(ex.get("FocalPlaneResolutionUnit", 2), 25.4)
    fpx = ex.get("FocalPlaneXResolution")
    table = load_camera_table() if table is None else table
    sensor = lookup_camera(table, ex.get("Make", ""), ex.get("Model", ""),
                           ex.get("UniqueCameraModel", ""))
    f35, f = ex.get("FocalLengthIn35mmFilm"), ex.get("FocalLength")
    if fpx:
        full_w = ex.get("PixelXDimension") or ex.get("ImageWidth") or w
        out["pixel_size_mm"], out["source"] = full_w * unit / fpx / w, \
            "exif focal-plane resolution"
    elif sensor:
        out["pixel_size_mm"], out["source"] = sensor[0] / w, "camera table"
    elif f35 and f:
        out["pixel_size_mm"] = 43.2666 * f / f35 / np.hypot(w, h)
        out["source"] = "35 mm equivalent focal length"
    else:
        out["missing"].append(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "pixel size unknown: no focal-plane resolution in the EXIF and camera {camera} is "
            "not in the camera table ({table})"),
            camera="'%s'" % camera if camera else Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                                            "(no Make/Model)")),
            table=CAMERA_TABLE))
    if not out["c_mm"]:
        out["missing"].append(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "focal length unknown: no FocalLength in the EXIF; enter c_mm (the lens's focal "
            "length) by hand")))
    return out


def _series(path):
    """A photo's series: its folder and, for a camera's own file name (a
    prefix and a counter of 3 or more digits: 'DSC_0042', 'IMG_1234'), its
    prefix ('' for other names)."""
    base = os.path.splitext(os.path.basename(path))[0]
    m = re.match(r"(\D+)\d{3,}$", base)
    return (os.path.dirname(os.path.abspath(path)), m.group(1) if m else "")


def _series_labels(keys):
    """{series key: short label}: the folder's name where the folders
    differ, the prefix where they do not, both where both differ."""
    folders = {k[0] for k in keys}
    prefixes = {k[1] for k in keys}
    out = {}
    for folder, prefix in keys:
        name = os.path.basename(folder) or folder
        if len(folders) > 1 and len(prefixes) > 1:
            out[(folder, prefix)] = "%s/%s*" % (name, prefix)
        elif len(folders) > 1:
            out[(folder, prefix)] = name
        else:
            out[(folder, prefix)] = (prefix or "") + "*"
    return out


def proposed_camera_name(proposal, series=""):
    """The name of a proposed camera: body, serial number or series, focal
    length ('NIKON D5600 #6012345 18mm', 'NIKON D5600 (card_B) 18mm')."""
    parts = [proposal["camera"] or "camera"]
    if proposal.get("serial"):
        parts.append("#%s" % proposal["serial"])
    elif series:
        parts.append("(%s)" % series)
    if proposal["c_mm"]:
        parts.append("%gmm" % proposal["c_mm"])
    return " ".join(parts)


def propose_cameras(entries, focal_mm=None):
    """The cameras of a set of photos: ``entries`` [(photo name, path,
    :func:`propose_camera` proposal)].  A camera per body and focal length
    and size; bodies told apart by their serial numbers where the EXIF has
    them, else, when one body's photos come in several series (folders or
    file-name prefixes), one camera per series -- said in ``notes``, for the
    user to merge what one body took.  ``focal_mm`` fills in the focal
    length of photos whose EXIF has none (e.g. only ``UniqueCameraModel``);
    without it those photos are named in one line per body and left in
    ``no_focal``.  Returns {"camera_of": {photo: camera name}, "cameras":
    {camera name: proposal of its first photo}, "series": {camera name:
    series label or ""}, "notes": [Message], "no_focal": [photo]}."""
    warnings = []                               # (the notes)
    out = {"camera_of": {}, "cameras": {}, "series": {}, "notes": warnings, "no_focal": []}
    unserialled, no_focal = {}, {}
    for name, path, prop in entries:
        if not prop["c_mm"] and focal_mm:
            prop["c_mm"] = float(focal_mm)
            prop["missing"] = [m for m in prop["missing"] if not m.startswith("focal length")]
        if not prop["c_mm"]:
            no_focal.setdefault(prop["camera"] or "", []).append(name)
            continue
        if not prop.get("serial"):
            unserialled.setdefault(prop["camera"], {}).setdefault(_series(path), []).append(name)
    labels = {}
    for body, series in unserialled.items():
        if len(series) > 1:
            lab = _series_labels(list(series))
            for key, names in series.items():
                for n in names:
                    labels[n] = lab[key]
            warnings.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "the photos of camera '{camera}' carry no body serial number: one camera is "
                "proposed per photo series ({series}); give the photos of one body the same "
                "camera"), camera=body or "unknown",
                series=", ".join("%s: %d photo(s)" % (lab[k], len(v))
                                 for k, v in sorted(series.items()))))
    for name, path, prop in entries:
        if not prop["c_mm"]:
            continue
        cam = proposed_camera_name(prop, labels.get(name, ""))
        out["camera_of"][name] = cam
        out["cameras"].setdefault(cam, prop)
        out["series"].setdefault(cam, labels.get(name, ""))
    for body, names in no_focal.items():
        out["no_focal"].extend(names)
        warnings.append(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "{n} photo(s) of camera '{camera}' ({first}…) have no focal length in their EXIF: "
            "enter the focal length of the lens (mm)"),
            n=len(names), camera=body or "unknown", first=names[0]))
    return out
