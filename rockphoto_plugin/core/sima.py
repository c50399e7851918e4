"""SIMA common format coordinate files (日本測量機器工業会 SIMA 共通フォーマット,
``.sim``): how Japanese total stations, CAD and survey software exchange points.

One record a line, the first field its kind; the coordinates are the ``A01``
records between ``A00,`` and ``A99,``::

    G00,01,site name,
    Z00,座標データ,
    A00,
    A01,1,T001,-35100.500,-5200.250,152.100,
    A99,

``A01,<point number>,<point name>,<X>,<Y>,<H>,`` with X = north and Y = east
(plane rectangular CS), H (orthometric height) possibly empty.  Fields may be
padded with blanks; files are usually Shift_JIS (CP932) with CRLF line ends.
Reading is tolerant (blanks, any line end, UTF-8 or CP932, records of other
kinds skipped); writing is plain (CP932, CRLF, 3 decimals = millimetres).
"""
import math
from dataclasses import dataclass
from typing import List

from .errors import InputError
from .messages import Message, QT_TRANSLATE_NOOP
from .textfile import read_text

#: kinds of record that start a SIMA file (to recognise one without its extension)
HEADER_KINDS = ("G00", "Z00", "A00")


@dataclass
class SimaPoint:
    line: int            # line of the file
    number: str          # point number (field 2)
    name: str            # point name (field 3; the number when empty)
    north: float         # X
    east: float          # Y
    height: float        # H (NaN when empty)


@dataclass
class SimaFile:
    path: str
    points: List[SimaPoint]
    encoding: str


def looks_like_sima(text):
    """True when the first record of ``text`` is a SIMA header record."""
    for raw in text.splitlines():
        if raw.strip():
            return raw.split(",", 1)[0].strip().upper() in HEADER_KINDS
    return False


def _coordinate(fields, k, name, path, line, optional=False):
    text = fields[k].strip() if k < len(fields) else ""
    if text == "":
        if optional:
            return math.nan
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "A01 record without {axis}"), axis=name),
                         path=path, line=line, field=name)
    try:
        value = float(text)
    except ValueError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "'{text}' is not a number"), text=text),
                         path=path, line=line, field=name) from None
    if not math.isfinite(value):
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "'{text}' is not a finite number"),
                                 text=text), path=path, line=line, field=name)
    return value


def parse_sima(text, path=None, encoding=""):
    """The ``A01`` points of a SIMA text; see the module doc."""
    points = []
    for line, raw in enumerate(text.splitlines(), start=1):
        fields = raw.split(",")
        if fields[0].strip().upper() != "A01":
            continue
        number = fields[1].strip() if len(fields) > 1 else ""
        name = fields[2].strip() if len(fields) > 2 else ""
        if not name and not number:
            raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                        "A01 record without point number or name")),
                             path=path, line=line, field="point name")
        points.append(SimaPoint(line, number, name or number,
                                _coordinate(fields, 3, "X", path, line),
                                _coordinate(fields, 4, "Y", path, line),
                                _coordinate(fields, 5, "H", path, line, optional=True)))
    if not points:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                    "no coordinate record (A01) in this SIMA file")), path=path)
    return SimaFile(str(path), points, encoding)


def read_sima(path):
    """A SIMA file (UTF-8 or CP932, see :mod:`textfile`)."""
    decoded = read_text(path)
    return parse_sima(decoded.text, path, decoded.encoding)


def sima_text(names, enh, title="rockphoto"):
    """SIMA text of points ``names`` at (east, north, height) ``enh``: A01
    records numbered from 1, X = north, Y = east, heights in metres to the
    millimetre (empty when not finite)."""
    lines = ["G00,01,%s," % _plain(title), "Z00,%s," % "座標データ", "A00,"]
    for k, (name, (e, n, h)) in enumerate(zip(names, enh), start=1):
        lines.append("A01,%d,%s,%.3f,%.3f,%s," % (k, _plain(name), n, e,
                                                   "%.3f" % h if math.isfinite(h) else ""))
    lines.append("A99,")
    return "\r\n".join(lines) + "\r\n"


def _plain(text):
    """A field without the separators of the format."""
    return str(text).replace(",", " ").replace("\r", " ").replace("\n", " ")


def sima_bytes(names, enh, title="rockphoto", path=None):
    """:func:`sima_text` encoded in CP932 (Shift_JIS), as SIMA software
    expects; a name that Shift_JIS cannot hold is an InputError naming it."""
    for name in list(names) + [title]:
        try:
            str(name).encode("cp932")
        except UnicodeEncodeError:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "the name '{name}' cannot be written "
                                        "in Shift_JIS (SIMA)"), name=name),
                             path=path, field="target") from None
    return sima_text(names, enh, title).encode("cp932")
