"""Total-station points from the records of a map layer (issue 17: "the
survey data they already have"): a point layer in the QGIS project, read by
the desktop into plain records, becomes the same :class:`TsPoints` a
total-station file gives, so georeferencing and the check take either.

Each record is (feature id, name, x, y, height) in the layer's CRS, x = east
and y = north as QGIS keeps every geometry; the height is the chosen field or
the geometry's Z.  When the layer's CRS is not the comparison's map CRS the
horizontal coordinates are transformed by pyproj (heights as given: no geoid
model).  A record without a name is an error naming the feature; one without
a height is left out with a warning.
"""
import math
from typing import Iterable, Optional, Tuple

import numpy as np

from rockphoto_plugin.core.deformation.tsfile import TsPoints
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

Record = Tuple[int, object, float, float, Optional[float]]


def _number(value):
    try:
        v = float(value)
    except (TypeError, ValueError):
        return math.nan
    return v if math.isfinite(v) else math.nan


def ts_points_from_records(records: Iterable[Record], source: str, name_field: str,
                           height_from: str, layer_crs: Optional[str] = None,
                           map_crs: Optional[str] = None) -> TsPoints:
    """TsPoints (east, north, height in ``map_crs``) of layer ``source``'s
    records; ``name_field`` and ``height_from`` (a field or "Z") name the
    columns for the messages."""
    names, rows, lines, warnings = [], [], {}, []
    for fid, name, x, y, h in records:
        name = "" if name is None else str(name).strip()
        if not name or name.upper() == "NULL":
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "feature {fid} has no name"),
                                     fid=fid), path=source, field=name_field)
        if name in lines:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "target '{name}' is in features "
                                        "{first} and {fid}"), name=name, first=lines[name],
                                     fid=fid), path=source, field=name_field)
        x, y, h = _number(x), _number(y), _number(h)
        if not (math.isfinite(x) and math.isfinite(y)):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "feature {fid} ('{name}') has no "
                                        "point geometry"), fid=fid, name=name),
                             path=source, field="geometry")
        if not math.isfinite(h):
            warnings.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{source}: feature {fid} ('{name}') "
                                       "has no height ({field}); it is left out"),
                                    source=source, fid=fid, name=name, field=height_from))
            continue
        lines[name] = int(fid)
        names.append(name)
        rows.append([x, y, h])
    if not names:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "no point with a name and a height in "
                                    "this layer")), path=source, field=height_from)
    enh = np.array(rows, float)
    how = "layer: name from '%s', height from %s" % (
        name_field, "the geometry's Z" if height_from == "Z" else "'%s'" % height_from)
    if layer_crs and map_crs and layer_crs != map_crs:
        import pyproj
        try:
            tr = pyproj.Transformer.from_crs(layer_crs, map_crs, always_xy=True)
        except pyproj.exceptions.CRSError as exc:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "no transformation from the layer's "
                                        "CRS {src} to {dst} ({reason})"), src=layer_crs,
                                     dst=map_crs, reason=exc), path=source) from None
        e, n = tr.transform(enh[:, 0], enh[:, 1])
        enh[:, 0], enh[:, 1] = e, n
        if not np.all(np.isfinite(enh)):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "the points cannot be transformed "
                                        "from {src} to {dst}"), src=layer_crs, dst=map_crs),
                             path=source)
        how += ", transformed from %s" % layer_crs
    return TsPoints(source, names, enh, lines, how, False, warnings, "")
