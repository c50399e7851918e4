"""Total-station coordinate files for georeferencing and checking.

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
from dataclasses import dataclass, field

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.project_files import _name, _number, read_table
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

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

    def index(self):
        return {t: i for i, t in enumerate(self.targets)}


def _first(keys, names):
    return next((k for k in names if k in keys), None)


def read_ts_points(path, first_axis_north=True, xy_order="auto"):
    """Read a total-station file; see the module doc for the columns."""
    if xy_order not in XY_ORDERS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the X,Y order is auto, ne (X north) or en (X east), not "
                                 "{xy_order!r}"),
                                 xy_order=xy_order), field="ts-xy")
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            header = next((r for r in csv.reader(fh)
                           if r and any(c.strip() for c in r)
                           and not r[0].lstrip().startswith("#")), None)
    except FileNotFoundError:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file not found")),
                         path=path) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot read: {msg}"),
                                 msg=message_of(exc)), path=path) from None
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
        if xy_order == "auto":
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
    return TsPoints(str(path), names, np.array(rows, float), lines, how, from_xy)
