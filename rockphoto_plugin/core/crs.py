"""Projected coordinate systems of a site (pyproj; no QGIS).

JGD2011 / Japan Plane Rectangular CS I-XIX (EPSG:6669-6687) come first in
:data:`JAPAN_PLANE_CRS`.  Their axes are X = north, Y = east (the order the
EPSG definition gives and Japanese survey files follow); GeoPackage
geometries and all map coordinates of rockphoto are (east, north, height)
whatever the CRS's own axis order.  Heights are taken as given: an
ellipsoidal-to-orthometric conversion needs the GSIGEO geoid grid, which
PROJ does not bundle, so none is made.
"""
from dataclasses import dataclass

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

_ROMAN = ["I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII",
          "XIII", "XIV", "XV", "XVI", "XVII", "XVIII", "XIX"]

#: (EPSG code, name) of JGD2011 / Japan Plane Rectangular CS I-XIX, offered first
JAPAN_PLANE_CRS = [(6669 + i, "JGD2011 / Japan Plane Rectangular CS %s" % r)
                   for i, r in enumerate(_ROMAN)]


@dataclass
class CrsInfo:
    """What the layer writer and the total-station reader need of a CRS."""
    auth: str                 # "EPSG"
    code: int                 # 6677
    name: str
    wkt: str                  # WKT1 (GDAL flavour) for gpkg_spatial_ref_sys
    first_axis_north: bool    # True for JGD2011 plane CS: X = north, Y = east
    axis_names: tuple         # the CRS's own axis abbreviations, e.g. ("X", "Y")

    @property
    def authid(self):
        return "%s:%d" % (self.auth, self.code)


def crs_info(text, option="--crs"):
    """A projected CRS in metres from 'EPSG:NNNN' (or anything pyproj reads
    that has an authority code); InputError otherwise."""
    import pyproj

    try:
        crs = pyproj.CRS.from_user_input(str(text).strip())
    except (pyproj.exceptions.CRSError, TypeError, ValueError) as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not a coordinate reference system: {text!r} ({msg})"),
                                 text=text, msg=message_of(exc)),
                         field=option) from None
    horiz = crs.sub_crs_list[0] if crs.is_compound else crs
    if not horiz.is_projected:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{text} ({name}) is not a projected CRS: give a projected one "
                                 "in metres, e.g. EPSG:6669-6687 (JGD2011 / Japan Plane "
                                 "Rectangular CS I-XIX)"),
                                 text=text, name=crs.name), field=option)
    axes = horiz.axis_info
    if not axes or any(a.unit_name not in ("metre", "meter") for a in axes[:2]):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{text} ({name}) does not have its axes in metres"),
                                 text=text, name=crs.name),
                         field=option)
    auth = crs.to_authority() or horiz.to_authority()
    if auth is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{text} has no authority code (EPSG:NNNN)"),
                                 text=text), field=option)
    wkt = crs.to_wkt("WKT1_GDAL") or horiz.to_wkt("WKT1_GDAL")
    return CrsInfo(auth[0], int(auth[1]), crs.name, wkt,
                   axes[0].direction.lower() == "north",
                   tuple(a.abbrev for a in axes[:2]))
