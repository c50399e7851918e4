"""Tiny JPEGs carrying EXIF written byte by byte (tests of the camera
proposal)."""
import struct

import cv2
import numpy as np

#: tag numbers of the EXIF fields the tests write
TAGS = {"Make": 0x010F, "Model": 0x0110, "UniqueCameraModel": 0xC614, "FocalLength": 0x920A,
        "FocalPlaneXResolution": 0xA20E, "FocalPlaneResolutionUnit": 0xA210,
        "FocalLengthIn35mmFilm": 0xA405, "BodySerialNumber": 0xA431, "MakerNote": 0x927C}
EXIF_IFD = {"FocalLength", "FocalPlaneXResolution", "FocalPlaneResolutionUnit",
            "FocalLengthIn35mmFilm", "BodySerialNumber", "MakerNote"}


def _ifd(entries, start):
    """The bytes of one little-endian IFD at offset ``start`` (with its
    values).  ``entries``: [(tag, value)], str ASCII, float
    RATIONAL, int SHORT, ("L", int) LONG, bytes UNDEFINED."""
    entries = sorted(entries)
    data_at = start + 2 + 12 * len(entries) + 4
    head, data = [struct.pack("<H", len(entries))], b""
    for tag, v in entries:
        if isinstance(v, str):
            raw, typ, cnt = v.encode("latin-1") + b"\0", 2, len(v) + 1
        elif isinstance(v, bytes):
            raw, typ, cnt = v, 7, len(v)
        elif isinstance(v, tuple):
            raw, typ, cnt = struct.pack("<I", v[1]), 4, 1
        elif isinstance(v, float):
            raw, typ, cnt = struct.pack("<II", int(round(v * 1000)), 1000), 5, 1
        else:
            raw, typ, cnt = struct.pack("<H", v), 3, 1
        if len(raw) <= 4:
            head.append(struct.pack("<HHI", tag, typ, cnt) + raw.ljust(4, b"\0"))
        else:
            head.append(struct.pack("<HHII", tag, typ, cnt, data_at + len(data)))
            data += raw + (b"\0" if len(raw) % 2 else b"")
    return b"".join(head) + b"\0\0\0\0" + data


def exif_jpeg(path, width=64, height=48, **tags):
    """Write a grey JPEG of ``width``×``height`` px whose APP1 holds ``tags``."""
    ifd0 = [(TAGS[k], v) for k, v in tags.items() if k not in EXIF_IFD]
    sub = [(TAGS[k], v) for k, v in tags.items() if k in EXIF_IFD]
    if sub:                         # IFD0 points to the Exif IFD written after it
        size0 = len(_ifd(ifd0 + [(0x8769, ("L", 0))], 8))
        tiff = _ifd(ifd0 + [(0x8769, ("L", 8 + size0))], 8) + _ifd(sub, 8 + size0)
    else:
        tiff = _ifd(ifd0, 8)
    tiff = b"II*\0" + struct.pack("<I", 8) + tiff
    app1 = b"Exif\0\0" + tiff
    ok, jpg = cv2.imencode(".jpg", np.full((height, width), 128, np.uint8))
    jpg = jpg.tobytes()
    with open(path, "wb") as fh:
        fh.write(jpg[:2] + b"\xff\xe1" + struct.pack(">H", len(app1) + 2) + app1 + jpg[2:])
    return str(path)


def nikon_maker_note(serial):
    """A Nikon type-3 maker note holding only the body's serial number
    (tag 0x001D), its offsets relative to its own TIFF header."""
    return b"Nikon\0\x02\x10\0\0" + b"II*\0" + struct.pack("<I", 8) + _ifd([(0x001D, serial)], 8)
