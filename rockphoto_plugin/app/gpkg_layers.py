"""Feature layers written into a GeoPackage with sqlite3 (no GDAL, no QGIS).

Geometries are GeoPackage blobs: the 'GP' header (version 0, little endian,
an XYZ envelope, the srs_id) followed by ISO WKB with Z (PointZ 1001,
LineStringZ 1002, PolygonZ 1003).  Coordinates are (x, y, z) = (east,
north, height) in a map CRS whatever the CRS's own axis order (the GIS
order GDAL and QGIS read GeoPackages in).  Each layer's default style (QML)
goes into the ``layer_styles`` table with ``useAsDefault`` so QGIS loads it.
Each layer gets the GeoPackage R-tree spatial index (extension
``gpkg_rtree_index``, registered in ``gpkg_extensions``, with the triggers
that keep it up to date, as GDAL makes them); the connections of this
module define the SQL functions those triggers call (``ST_MinX``, ...,
``ST_IsEmpty``), which GDAL and QGIS have of their own.  The files pass
GDAL's validator (``validate_gpkg --extra``: tests/gpkg_validation.py).

All layers are written in one transaction: into an existing GeoPackage
(a site: its other tables stay as they are, layers of the same name are
replaced) or into a new file built beside its place and moved there.
"""
import os
import sqlite3
import struct
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import atomic_path
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

GPKG_APPLICATION_ID = 0x47504B47
GPKG_USER_VERSION = 10300
WKB_TYPES = {"POINT": 1001, "LINESTRING": 1002, "POLYGON": 1003}

_CORE = """
CREATE TABLE IF NOT EXISTS gpkg_spatial_ref_sys (
    srs_name TEXT NOT NULL, srs_id INTEGER NOT NULL PRIMARY KEY,
    organization TEXT NOT NULL, organization_coordsys_id INTEGER NOT NULL,
    definition TEXT NOT NULL, description TEXT);
CREATE TABLE IF NOT EXISTS gpkg_contents (
    table_name TEXT NOT NULL PRIMARY KEY, data_type TEXT NOT NULL, identifier TEXT UNIQUE,
    description TEXT DEFAULT '',
    last_change DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
    min_x DOUBLE, min_y DOUBLE, max_x DOUBLE, max_y DOUBLE,
    srs_id INTEGER REFERENCES gpkg_spatial_ref_sys(srs_id));
CREATE TABLE IF NOT EXISTS gpkg_geometry_columns (
    table_name TEXT NOT NULL, column_name TEXT NOT NULL, geometry_type_name TEXT NOT NULL,
    srs_id INTEGER NOT NULL, z TINYINT NOT NULL, m TINYINT NOT NULL,
    CONSTRAINT pk_geom_cols PRIMARY KEY (table_name, column_name),
    CONSTRAINT fk_gc_tn FOREIGN KEY (table_name) REFERENCES gpkg_contents(table_name),
    CONSTRAINT fk_gc_srs FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys (srs_id));
CREATE TABLE IF NOT EXISTS gpkg_extensions (
    table_name TEXT, column_name TEXT, extension_name TEXT NOT NULL,
    definition TEXT NOT NULL, scope TEXT NOT NULL,
    CONSTRAINT ge_tce UNIQUE (table_name, column_name, extension_name));
INSERT OR IGNORE INTO gpkg_spatial_ref_sys VALUES
    ('Undefined cartesian SRS', -1, 'NONE', -1, 'undefined', 'undefined cartesian'),
    ('Undefined geographic SRS', 0, 'NONE', 0, 'undefined', 'undefined geographic'),
    ('WGS 84 geodetic', 4326, 'EPSG', 4326, 'GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID['
     || '"WGS 84",6378137,298.257223563,AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],'
     || 'PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],UNIT["degree",0.0174532925199433,'
     || 'AUTHORITY["EPSG","9122"]],AUTHORITY["EPSG","4326"]]', 'longitude/latitude WGS 84');
"""

#: the GeoPackage core tables and the three rows of gpkg_spatial_ref_sys the
#: standard requires (Req 11), for a new file (the site store's too)
GPKG_CORE = _CORE

RTREE_EXTENSION = ("gpkg_rtree_index", "http://www.geopackage.org/spec120/#extension_rtree",
                   "write-only")

#: the R-tree's triggers of the GeoPackage standard (annex F.3), as GDAL writes them
_RTREE_TRIGGERS = """
CREATE TRIGGER "{r}_insert" AFTER INSERT ON "{t}" WHEN (new."{g}" NOT NULL AND NOT
 ST_IsEmpty(NEW."{g}")) BEGIN INSERT OR REPLACE INTO "{r}" VALUES (NEW."{i}",ST_MinX(NEW."{g}"),
 ST_MaxX(NEW."{g}"),ST_MinY(NEW."{g}"), ST_MaxY(NEW."{g}")); END;
CREATE TRIGGER "{r}_update1" AFTER UPDATE OF "{g}" ON "{t}" WHEN OLD."{i}" = NEW."{i}" AND
 (NEW."{g}" NOTNULL AND NOT ST_IsEmpty(NEW."{g}")) BEGIN INSERT OR REPLACE INTO "{r}" VALUES
 (NEW."{i}",ST_MinX(NEW."{g}"), ST_MaxX(NEW."{g}"),ST_MinY(NEW."{g}"), ST_MaxY(NEW."{g}")); END;
CREATE TRIGGER "{r}_update2" AFTER UPDATE OF "{g}" ON "{t}" WHEN OLD."{i}" = NEW."{i}" AND
 (NEW."{g}" ISNULL OR ST_IsEmpty(NEW."{g}")) BEGIN DELETE FROM "{r}" WHERE id = OLD."{i}"; END;
CREATE TRIGGER "{r}_update3" AFTER UPDATE ON "{t}" WHEN OLD."{i}" != NEW."{i}" AND
 (NEW."{g}" NOTNULL AND NOT ST_IsEmpty(NEW."{g}")) BEGIN DELETE FROM "{r}" WHERE id = OLD."{i}";
 INSERT OR REPLACE INTO "{r}" VALUES (NEW."{i}",ST_MinX(NEW."{g}"), ST_MaxX(NEW."{g}"),
 ST_MinY(NEW."{g}"), ST_MaxY(NEW."{g}")); END;
CREATE TRIGGER "{r}_update4" AFTER UPDATE ON "{t}" WHEN OLD."{i}" != NEW."{i}" AND
 (NEW."{g}" ISNULL OR ST_IsEmpty(NEW."{g}")) BEGIN DELETE FROM "{r}" WHERE id IN
 (OLD."{i}", NEW."{i}"); END;
CREATE TRIGGER "{r}_delete" AFTER DELETE ON "{t}" WHEN old."{g}" NOT NULL BEGIN DELETE FROM
 "{r}" WHERE id = OLD."{i}"; END;
"""

_STYLES = """
CREATE TABLE IF NOT EXISTS layer_styles (
    id INTEGER PRIMARY KEY AUTOINCREMENT, f_table_catalog TEXT(256),
    f_table_schema TEXT(256), f_table_name TEXT(256), f_geometry_column TEXT(256),
    styleName TEXT(30), styleQML TEXT, styleSLD TEXT, useAsDefault BOOLEAN,
    description TEXT, owner TEXT(30), ui TEXT(30),
    update_time DATETIME DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')))
"""


@dataclass
class Srs:
    """A row of gpkg_spatial_ref_sys."""
    srs_id: int
    name: str
    organization: str
    code: int
    wkt: str
    description: str = ""


#: the face frame: a local engineering frame in metres (no map CRS).  Its srs_name and
#: description read in English and Japanese; the WKT's name stays ASCII, because PROJ
#: turns any other character of a WKT into "?" (QGIS shows that name, the face view and
#: the dock show the face frame's name in the user's language)
FACE_SRS = Srs(990001, "RockPhoto face frame / 法面座標系", "NONE", 990001,
               'LOCAL_CS["RockPhoto face frame (X along the face, Y up the dip, Z out of '
               'the face)",'
               'LOCAL_DATUM["face",0],UNIT["metre",1,AUTHORITY["EPSG","9001"]],'
               'AXIS["X",EAST],AXIS["Y",NORTH]]',
               "local engineering frame on the face: origin at the targets' centroid, "
               "X horizontal along the face, Y up the dip, Z out of the face (m) / "
               "法面の局所座標系：原点はターゲットの重心、X は法面に沿って水平、Y は傾斜の上向き、"
               "Z は法面の外向き（m）")


@dataclass
class FeatureLayer:
    """One layer: fields as (name, SQL type: TEXT, REAL, INTEGER, BOOLEAN,
    DATETIME); features as (geometry, {field: value}) with a point (3,), a
    line (n,3) or a polygon [ring (n,3), ...]."""
    name: str
    geometry_type: str                  # POINT, LINESTRING, POLYGON (all with Z)
    fields: list
    srs: Srs
    features: list = field(default_factory=list)
    description: str = ""
    style_qml: Optional[str] = None
    style_name: str = "rockphoto"

    def field_names(self):
        return [f for f, _t in self.fields]


def _coords(geometry_type, g):
    if geometry_type == "POINT":
        return np.asarray(g, float).reshape(1, 3)
    if geometry_type == "LINESTRING":
        return np.asarray(g, float).reshape(-1, 3)
    return np.vstack([np.asarray(r, float).reshape(-1, 3) for r in g])


def gpkg_blob(geometry_type, g, srs_id):
    """GeoPackage geometry blob of a Z geometry (see module doc)."""
    pts = _coords(geometry_type, g)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    head = b"GP" + bytes([0, (2 << 1) | 1]) + struct.pack("<i", srs_id) + \
        struct.pack("<6d", lo[0], hi[0], lo[1], hi[1], lo[2], hi[2])
    wkb = struct.pack("<BI", 1, WKB_TYPES[geometry_type])
    if geometry_type == "POINT":
        wkb += struct.pack("<3d", *pts[0])
    elif geometry_type == "LINESTRING":
        wkb += struct.pack("<I", len(pts)) + pts.astype("<f8").tobytes()
    else:
        rings = [np.asarray(r, float).reshape(-1, 3) for r in g]
        wkb += struct.pack("<I", len(rings))
        for r in rings:
            if not np.array_equal(r[0], r[-1]):
                r = np.vstack([r, r[:1]])
            wkb += struct.pack("<I", len(r)) + r.astype("<f8").tobytes()
    return head + wkb


def _envelope(blob):
    """(min x, max x, min y, max y) of a GeoPackage blob, from its header's
    envelope or its points; None for an empty geometry or no blob."""
    if blob is None or len(blob) < 8 or blob[:2] != b"GP":
        return None
    flags = blob[3]
    if flags & 0x10:                                        # the empty flag
        return None
    if (flags >> 1) & 7:
        return struct.unpack("<4d", blob[8:40])
    pts = parse_blob(blob)[1]
    if not len(pts):
        return None
    return (pts[:, 0].min(), pts[:, 0].max(), pts[:, 1].min(), pts[:, 1].max())


def _st(k):
    def f(blob):
        e = _envelope(bytes(blob)) if blob is not None else None
        return None if e is None else float(e[k])
    return f


def define_geometry_functions(db):
    """The SQL functions the R-tree triggers call, on a sqlite3 connection."""
    for k, name in enumerate(("ST_MinX", "ST_MaxX", "ST_MinY", "ST_MaxY")):
        db.create_function(name, 1, _st(k), deterministic=True)
    db.create_function("ST_IsEmpty", 1, lambda b: None if b is None else
                       int(_envelope(bytes(b)) is None), deterministic=True)


def _spatial_index(db, name):
    """The R-tree of layer ``name`` filled from its features, its triggers
    and its registration in gpkg_extensions."""
    r = "rtree_%s_geom" % name
    db.execute('CREATE VIRTUAL TABLE "%s" USING rtree(id, minx, maxx, miny, maxy)' % r)
    db.execute('INSERT INTO "%s" SELECT fid, ST_MinX(geom), ST_MaxX(geom), ST_MinY(geom), '
               'ST_MaxY(geom) FROM "%s" WHERE geom NOT NULL AND NOT ST_IsEmpty(geom)'
               % (r, name))
    for statement in _RTREE_TRIGGERS.format(r=r, t=name, g="geom", i="fid").split("END;"):
        if statement.strip():
            db.execute(statement + "END")
    db.execute("INSERT INTO gpkg_extensions VALUES (?, 'geom', ?, ?, ?)",
               (name,) + RTREE_EXTENSION)


def _value(v, sqltype):
    if v is None:
        return None
    if sqltype == "BOOLEAN":
        return 1 if bool(v) else 0
    if sqltype == "REAL":
        v = float(v)
        return v if np.isfinite(v) else None
    if sqltype == "INTEGER":
        return int(v)
    return str(v)


def _drop_layer(db, name):
    db.execute('DROP TABLE IF EXISTS "%s"' % name)
    db.execute('DROP TABLE IF EXISTS "rtree_%s_geom"' % name)
    tables = {r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type='table'")}
    if "gpkg_extensions" in tables:
        db.execute("DELETE FROM gpkg_extensions WHERE table_name = ?", (name,))
    if "gpkg_ogr_contents" in tables:
        db.execute("DELETE FROM gpkg_ogr_contents WHERE table_name = ?", (name,))
    db.execute("DELETE FROM gpkg_geometry_columns WHERE table_name = ?", (name,))
    db.execute("DELETE FROM gpkg_contents WHERE table_name = ?", (name,))
    db.execute("DELETE FROM layer_styles WHERE f_table_name = ?", (name,))


def write_layers_into(db, layers):
    """Write ``layers`` through an open sqlite3 connection to a GeoPackage,
    inside the caller's transaction (the site store's, or
    :func:`write_layers`'s).  Layers of the same name are replaced."""
    define_geometry_functions(db)
    for statement in _CORE.split(";"):       # (executescript would commit)
        if statement.strip():
            db.execute(statement)
    db.execute(_STYLES)
    exists = db.execute("SELECT 1 FROM gpkg_contents WHERE table_name = 'layer_styles'")
    if exists.fetchone() is None:
        db.execute("INSERT INTO gpkg_contents (table_name, data_type, identifier, description)"
                   " VALUES ('layer_styles', 'attributes', 'layer_styles', "
                   "'QGIS layer styles')")
    for layer in layers:
        s = layer.srs
        row = db.execute("SELECT definition FROM gpkg_spatial_ref_sys WHERE srs_id = ?",
                         (s.srs_id,)).fetchone()
        if row is None:
            db.execute("INSERT INTO gpkg_spatial_ref_sys (srs_name, srs_id, organization, "
                       "organization_coordsys_id, definition, description) "
                       "VALUES (?, ?, ?, ?, ?, ?)",
                       (s.name, s.srs_id, s.organization, s.code, s.wkt, s.description))
        elif s.srs_id == FACE_SRS.srs_id and row[0] != s.wkt:
            # the face frame is RockPhoto's own: a site written before gets today's name
            db.execute("UPDATE gpkg_spatial_ref_sys SET srs_name = ?, definition = ?, "
                       "description = ? WHERE srs_id = ?",
                       (s.name, s.wkt, s.description, s.srs_id))
        _drop_layer(db, layer.name)
        cols = ", ".join('"%s" %s' % (f, t) for f, t in layer.fields)
        db.execute('CREATE TABLE "%s" (fid INTEGER PRIMARY KEY AUTOINCREMENT, geom %s%s)'
                   % (layer.name, layer.geometry_type, ", " + cols if cols else ""))
        names = layer.field_names()
        sql = 'INSERT INTO "%s" (geom%s) VALUES (?%s)' % (
            layer.name, "".join(', "%s"' % f for f in names), ", ?" * len(names))
        lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
        rows = []
        for g, attrs in layer.features:
            pts = _coords(layer.geometry_type, g)
            lo, hi = np.minimum(lo, pts.min(axis=0)), np.maximum(hi, pts.max(axis=0))
            rows.append([gpkg_blob(layer.geometry_type, g, s.srs_id)]
                        + [_value(attrs.get(f), t) for f, t in layer.fields])
        db.executemany(sql, rows)
        _spatial_index(db, layer.name)
        ext = (None,) * 4 if not rows else (lo[0], lo[1], hi[0], hi[1])
        db.execute("INSERT INTO gpkg_contents (table_name, data_type, identifier, description,"
                   " min_x, min_y, max_x, max_y, srs_id) VALUES (?, 'features', ?, ?, ?, ?, "
                   "?, ?, ?)", (layer.name, layer.name, layer.description) + tuple(
                       None if v is None else float(v) for v in ext) + (s.srs_id,))
        db.execute("INSERT INTO gpkg_geometry_columns (table_name, column_name, "
                   "geometry_type_name, srs_id, z, m) VALUES (?, 'geom', ?, ?, 1, 0)",
                   (layer.name, layer.geometry_type, s.srs_id))
        if layer.style_qml:
            db.execute("INSERT INTO layer_styles (f_table_catalog, f_table_schema, "
                       "f_table_name, f_geometry_column, styleName, styleQML, styleSLD, "
                       "useAsDefault, description, owner, ui) VALUES ('', '', ?, 'geom', ?, "
                       "?, '', 1, ?, '', '')",
                       (layer.name, layer.style_name, layer.style_qml,
                        "rockphoto default style of %s" % layer.name))


def _is_gpkg(db):
    try:
        return db.execute("PRAGMA application_id").fetchone()[0] == GPKG_APPLICATION_ID
    except sqlite3.DatabaseError:
        return False


def write_layers(path, layers):
    """Write ``layers`` into the GeoPackage ``path``: an existing one gets
    them in one transaction (its other tables untouched), a new one is
    built under a temporary name and moved into place.  Nothing is half
    written: a failure leaves the file as it was."""
    path = os.fspath(path)
    try:
        if os.path.exists(path):
            db = sqlite3.connect(path, isolation_level=None)
            try:
                if not _is_gpkg(db):
                    raise InputError(Message(QT_TRANSLATE_NOOP(
                                             "EngineMessages",
                                             "exists and is not a GeoPackage: give a new file or "
                                             "a GeoPackage (a site)")), path=path, field="--out")
                db.execute("BEGIN IMMEDIATE")
                try:
                    write_layers_into(db, layers)
                except BaseException:
                    db.execute("ROLLBACK")
                    raise
                db.execute("COMMIT")
            finally:
                db.close()
            return
        with atomic_path(path) as tmp:
            db = sqlite3.connect(tmp, isolation_level=None)
            try:
                db.execute("PRAGMA application_id = %d" % GPKG_APPLICATION_ID)
                db.execute("PRAGMA user_version = %d" % GPKG_USER_VERSION)
                db.execute("BEGIN")
                write_layers_into(db, layers)
                db.execute("COMMIT")
            finally:
                db.close()
    except sqlite3.Error as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot write the GeoPackage: {msg}"),
                                 msg=message_of(exc)), path=path) from None


def layer_names(path) -> List[str]:
    """The feature layers of a GeoPackage (for tests and the GUI)."""
    db = sqlite3.connect(path)
    try:
        return [r[0] for r in db.execute(
            "SELECT table_name FROM gpkg_contents WHERE data_type = 'features' "
            "ORDER BY table_name")]
    finally:
        db.close()


def parse_blob(blob):
    """(geometry type, coordinates (n,3)) of a blob written by :func:`gpkg_blob`
    (all rings of a polygon together)."""
    flags = blob[3]
    env = {0: 0, 1: 32, 2: 48, 3: 48, 4: 64}[(flags >> 1) & 7]
    wkb = blob[8 + env:]
    _order, code = struct.unpack("<BI", wkb[:5])
    kind = {v: k for k, v in WKB_TYPES.items()}[code]
    if kind == "POINT":
        return kind, np.frombuffer(wkb[5:29], "<f8").reshape(1, 3)
    if kind == "LINESTRING":
        n = struct.unpack("<I", wkb[5:9])[0]
        return kind, np.frombuffer(wkb[9:9 + 24 * n], "<f8").reshape(n, 3)
    nr = struct.unpack("<I", wkb[5:9])[0]
    off, pts = 9, []
    for _ in range(nr):
        n = struct.unpack("<I", wkb[off:off + 4])[0]
        pts.append(np.frombuffer(wkb[off + 4:off + 4 + 24 * n], "<f8").reshape(n, 3))
        off += 4 + 24 * n
    return kind, np.vstack(pts)


def read_features(path, name):
    """[(coordinates (n,3), {field: value})] of a layer (tests, scripts)."""
    db = sqlite3.connect(path)
    try:
        cur = db.execute('SELECT * FROM "%s"' % name)
        cols = [d[0] for d in cur.description]
        out = []
        for row in cur.fetchall():
            rec = dict(zip(cols, row))
            out.append((parse_blob(rec.pop("geom"))[1], rec))
        return out
    finally:
        db.close()
