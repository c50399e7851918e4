"""Total-station coordinate files for georeferencing and checking: the one
reader of every command (``export --georef/--ts``, ``tscheck --ts``, the
desktop's comparison).  UTF-8 or Shift_JIS (CP932), see :mod:`core.textfile`.

SIMA common format (``.sim``, or any file whose first record is ``G00``,
``Z00`` or ``A00``; :mod:`core.sima`): ``A01`` records, X = north, Y = east,
H; a point without H is left out with a warning.

CSV, one header row, a target column (``target``, ``id``, ``name``,
``point``, ``点名`` or ``点番号``) and three coordinates:

* ``E,N,H`` or ``N,E,H`` (also ``east``/``north``/``height``, ``Z`` or
  ``elevation`` for the height): unambiguous, read by their labels;
* ``X,Y,H`` (or ``X,Y,Z``): under a CRS whose first axis is north, such as
  JGD2011 / Japan Plane Rectangular CS I-XIX (EPSG:6669-6687), X = north and
  Y = east, as Japanese total-station files are written; under other CRSs
  X = east, Y = north.  ``xy_order`` = ``ne`` or ``en`` says otherwise.

Heights are kept as given (no geoid conversion).  Coordinates are returned
as (east, north, height).
"""
import csv
import math
from dataclasses import dataclass, field

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP
from rockphoto_plugin.core.project_files import _name, _number, read_table
from rockphoto_plugin.core.sima import looks_like_sima, parse_sima
from rockphoto_plugin.core.textfile import log_encoding, read_text

TARGET_COLUMNS = ("target", "id", "name", "point", "点名", "点番号")
EAST = ("e", "east", "easting")
NORTH = ("n", "north", "northing")
HEIGHT = ("h", "height", "z", "elevation", "標高")
XY_ORDERS = ("auto", "ne", "en")


@dataclass
class TsPoints:
    path: str
    targets: list
    enh: np.ndarray                 # (n,3) east, north, height (m)
    lines: dict                     # target -> line of the file
    columns: str                    # how the columns were read, for the messages
    xy_swapped_possible: bool = False   # read from X,Y (so the order is a convention)
    warnings: list = field(default_factory=list)
    encoding: str = ""                  # how the file was decoded (textfile.UTF8, ...)

    def index(self):
        return {t: i for i, t in enumerate(self.targets)}


def _first(keys, names):
    return next((k for k in names if k in keys), None)


def read_ts_points(path, first_axis_north=True, xy_order="auto"):
    """Read a total-station file; see the module doc for the columns
    (``first_axis_north``: of the CRS; None when no CRS is given, X = east)."""
    if xy_order not in XY_ORDERS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the X,Y order is auto, ne (X north) or en (X east), not "
                                 "{xy_order!r}"),
                                 xy_order=xy_order), field="ts-xy")
    decoded = read_text(path, log=False)
    if str(path).lower().endswith(".sim") or looks_like_sima(decoded.text):
        return _from_sima(path, decoded, xy_order)
    header = next((r for r in csv.reader(decoded.text.splitlines())
                   if r and any(c.strip() for c in r)
                   and not r[0].lstrip().startswith("#")), None)
    if header is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the file is empty (no header row)")), path=path)
    keys = [h.strip().lower() for h in header]
    tcol = _first(keys, TARGET_COLUMNS)
    e, nn, h = _first(keys, EAST), _first(keys, NORTH), _first(keys, HEIGHT)
    if tcol is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "no target column (one of {value}) in the header (found: "
                                 "{value2})"),
                                 value=", ".join(TARGET_COLUMNS), value2=", ".join(keys)),
                         path=path, line=1,
                         field="target")
    if h is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "no height column (H, Z or height) in the header (found: "
                                 "{value})"),
                                 value=", ".join(keys)), path=path, line=1, field="H")
    from_xy = False
    if e and nn:
        cols = (e, nn, h)
        how = Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "{e} = east, {n} = north, {h} = height (by their labels)"),
            e=e.upper(), n=nn.upper(), h=h.upper())
    elif "x" in keys and "y" in keys:
        from_xy = True
        order = xy_order if xy_order != "auto" else ("ne" if first_axis_north else "en")
        if order == "ne":
            cols = ("y", "x", h)
            how = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                            "X = north, Y = east, {h} = height"), h=h.upper())
        else:
            cols = ("x", "y", h)
            how = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                            "X = east, Y = north, {h} = height"), h=h.upper())
        if xy_order == "auto" and first_axis_north is None:
            how = Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{columns} (no CRS given; --crs or --ts-xy says otherwise)"),
                columns=how)
        elif xy_order == "auto":
            how = Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{columns} (the CRS's axis order; --ts-xy says otherwise)"),
                columns=how)
    else:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "no coordinate columns: give E,N,H, N,E,H or X,Y,H (found: "
                                 "{value})"),
                                 value=", ".join(keys)), path=path, line=1, field="E")
    names, rows, lines = [], [], {}
    for line, rec in read_table(path, [tcol] + list(cols)):
        t = _name(rec, tcol, path, line)
        if t in lines:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target '{t}' listed twice (first on line {lines})"),
                                     t=t, lines=int(lines[t])),
                             path=path, line=line, field=tcol)
        lines[t] = line
        names.append(t)
        rows.append([_number(rec, c, path, line) for c in cols])
    if not names:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no target listed")),
                         path=path)
    return TsPoints(str(path), names, np.array(rows, float), lines, how, from_xy,
                    encoding=decoded.encoding)


def _from_sima(path, decoded, xy_order):
    """The A01 points of a SIMA file (X = north unless ``xy_order`` = en)."""
    sim = parse_sima(decoded.text, path, decoded.encoding)
    log_encoding(path, decoded.encoding)
    names, rows, lines, warnings = [], [], {}, []
    for p in sim.points:
        if p.name in lines:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target '{t}' listed twice (first on line {lines})"),
                                     t=p.name, lines=int(lines[p.name])),
                             path=path, line=p.line, field="point name")
        if not math.isfinite(p.height):
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{path}:{line}: point '{name}' has no height (H); "
                                    "it is left out"),
                                    path=str(path), line=p.line, name=p.name))
            continue
        lines[p.name] = p.line
        names.append(p.name)
        east, north = (p.north, p.east) if xy_order == "en" else (p.east, p.north)
        rows.append([east, north, p.height])
    if not names:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "no point of this SIMA file has a height (H)")),
                         path=path, field="H")
    if xy_order == "en":
        how = Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "X = east, Y = north, H = height (SIMA, as --ts-xy en says)"))
    else:
        how = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                        "X = north, Y = east, H = height (SIMA)"))
    return TsPoints(str(path), names, np.array(rows, float), lines, how, True, warnings,
                    sim.encoding)
