"""Photo import: JPEG, TIFF, PNG (8/16 bit, grey or colour) and a small
EXIF reader (JPEG APP1 / TIFF IFDs) to propose a camera's starting values
(camera constant c ≈ focal length, pixel size from the focal-plane
resolution or the camera table in ``resources/camera_table.csv``)."""
import csv
import os
import struct
from dataclasses import dataclass, field

import cv2
import numpy as np

from .errors import InputError

IMAGE_EXTENSIONS = (".jpg", ".jpeg", ".tif", ".tiff", ".png")
# Which band of a colour photo is measured.  Lateral chromatic aberration
# scales the red and blue images about the centre against the green one (on
# the DBAT camcal photos by 4–7e-4, i.e. 0.3–0.6 px at the edge), so a grey
# mix of the bands blurs and shifts the centres; one band avoids that.  Green
# is the default: half the photosites of a Bayer sensor, the best SNR.
CHANNELS = ("green", "red", "blue", "luma")
_BAND = {"blue": 0, "green": 1, "red": 2}
CAMERA_TABLE = os.path.join(os.path.dirname(os.path.dirname(__file__)), "resources",
                            "camera_table.csv")
_TAGS = {0x010F: "Make", 0x0110: "Model", 0x0100: "ImageWidth", 0x0101: "ImageLength",
         0x8769: "ExifIFD", 0x920A: "FocalLength", 0xA002: "PixelXDimension",
         0xA003: "PixelYDimension", 0xA20E: "FocalPlaneXResolution",
         0xA20F: "FocalPlaneYResolution", 0xA210: "FocalPlaneResolutionUnit",
         0xA405: "FocalLengthIn35mmFilm"}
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


def read_photo(path, channel="green"):
    """Read a photo as one grey band (dtype kept) with its EXIF: a colour
    photo gives its ``channel`` (green, red, blue, or luma = the ITU-R 601
    mix); a grey photo is taken as it is.  InputError naming the file when it
    is missing, not an image, or corrupt."""
    if channel not in CHANNELS:
        raise InputError("unknown colour channel '%s' (%s)" % (channel, ", ".join(CHANNELS)),
                         field="channel")
    if not os.path.exists(path):
        raise InputError("photo not found", path=path)
    img = cv2.imread(str(path), cv2.IMREAD_UNCHANGED | cv2.IMREAD_ANYDEPTH)
    if img is None or img.size == 0:
        raise InputError("cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)",
                         path=path)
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
            else:
                out[name] = val
    ifd(struct.unpack(bo + "I", t[4:8])[0])
    return out


def load_camera_table(path=CAMERA_TABLE):
    """{(make, model) lower-case: (sensor_width_mm, sensor_height_mm)}."""
    table = {}
    if not os.path.exists(path):
        return table
    with open(path, newline="", encoding="utf-8") as fh:
        for rec in csv.DictReader(r for r in fh if not r.startswith("#")):
            try:
                table[(rec["make"].strip().lower(), rec["model"].strip().lower())] = (
                    float(rec["sensor_width_mm"]), float(rec["sensor_height_mm"]))
            except (KeyError, ValueError):
                continue
    return table


def propose_camera(photo, table=None):
    """Starting values {c_mm, pixel_size_mm, width_px, height_px, source}
    from EXIF: c = focal length; pixel size from the focal-plane resolution,
    else from the camera table's sensor width, else from the 35 mm
    equivalent focal length.  Values that cannot be found are None."""
    ex = photo.exif
    h, w = photo.gray.shape
    out = dict(width_px=w, height_px=h, c_mm=ex.get("FocalLength") or None,
               pixel_size_mm=None, source=None)
    unit = {2: 25.4, 3: 10.0, 4: 1.0}.get(ex.get("FocalPlaneResolutionUnit", 2), 25.4)
    fpx = ex.get("FocalPlaneXResolution")
    if fpx:
        full_w = ex.get("PixelXDimension") or ex.get("ImageWidth") or w
        sensor_w = full_w * unit / fpx
        out["pixel_size_mm"], out["source"] = sensor_w / w, "exif focal-plane resolution"
        return out
    table = load_camera_table() if table is None else table
    key = (str(ex.get("Make", "")).lower(), str(ex.get("Model", "")).lower())
    if key in table:
        out["pixel_size_mm"], out["source"] = table[key][0] / w, "camera table"
        return out
    f35, f = ex.get("FocalLengthIn35mmFilm"), ex.get("FocalLength")
    if f35 and f:
        diag = 43.2666 * f / f35
        out["pixel_size_mm"] = diag / np.hypot(w, h)
        out["source"] = "35 mm equivalent focal length"
    return out
