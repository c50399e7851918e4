"""The site project: one GeoPackage per site (issue 9).

A site holds its cameras, epochs (date, operator, weather, notes), the
photos of each epoch, their image observations (with how each was measured:
detected, clicked, edited, imported), scale bars, control points, and each
epoch's adjustment results with their covariances.

:class:`SiteStore` is the interface the application uses;
:class:`GeoPackageSiteStore` keeps it in a GeoPackage (SQLite with the OGC
GeoPackage 1.3 metadata tables, so QGIS and GDAL open it; rockphoto's tables
are GeoPackage *attributes* tables).  A shared PostgreSQL store can implement
the same interface later.  Every change runs in a transaction: a crash or an
error inside one leaves the previous state.  The file holds data only —
numbers, text and JSON — and nothing in it is ever executed.
"""
import abc
import contextlib
import itertools
import json
import math
import os
import sqlite3
import urllib.parse
from dataclasses import dataclass, field
from datetime import datetime, timezone
from typing import Dict, Optional

import numpy as np

from rockphoto_plugin.core.camera_model import BASE_PARAMS, INTERIOR_PARAMS, PARAM_COLUMNS, Camera
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.network import Network, ScaleBar
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of, with_templates

from .gpkg_layers import GPKG_CORE

#: 2: rockphoto_site, rockphoto_cameras and rockphoto_control got an INTEGER
#: PRIMARY KEY (their keys UNIQUE): GeoPackage Req 119; a camera keeps its
#: body's serial number (sites of schema 1 are migrated on opening,
#: :func:`_migrate`)
SCHEMA_VERSION = 2
GPKG_APPLICATION_ID = 0x47504B47        # "GPKG"
GPKG_USER_VERSION = 10300               # GeoPackage 1.3
SOURCES = ("detected", "clicked", "edited", "imported")


class SiteError(InputError):
    """A site file that cannot be used, or a request that does not fit it."""


#: seconds a site waits for another program's write to end before giving up
BUSY_TIMEOUT_S = 10.0


def _busy_or_read_only(exc, path):
    """The :class:`SiteError` of SQLite's "locked" or "read-only" refusal
    (None for any other error)."""
    text = str(exc).lower()
    if "locked" in text or "busy" in text:
        return SiteError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the site is being written by another program; try again")),
            path=path)
    if "readonly" in text or "read-only" in text:
        return SiteError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the site file is read-only: it can be looked at, not changed")),
            path=path)
    return None


class _SiteConnection(sqlite3.Connection):
    """A connection whose "database is locked" (after the busy timeout) and
    "readonly database" refusals are :class:`SiteError` s naming the site."""

    site_path = ""

    def _guarded(self, call, *args):
        try:
            return call(*args)
        except sqlite3.OperationalError as exc:
            error = _busy_or_read_only(exc, self.site_path)
            if error is None:
                raise
            raise error from None

    def execute(self, *args):
        return self._guarded(super().execute, *args)

    def executemany(self, *args):
        return self._guarded(super().executemany, *args)

    def executescript(self, *args):
        return self._guarded(super().executescript, *args)

    def commit(self):
        return self._guarded(super().commit)


def _read_only(path):
    """Whether the site must be opened read-only: the file has no write
    permission (for anyone: root too respects it) or its folder cannot be
    written (SQLite's journal goes there)."""
    mode = os.stat(path).st_mode
    folder = os.path.dirname(os.path.abspath(path))
    return (not mode & 0o222 or not os.access(path, os.W_OK)
            or not os.access(folder, os.W_OK | os.X_OK))


@dataclass
class Epoch:
    name: str
    date: Optional[str] = None          # ISO 8601
    operator: str = ""
    weather: str = ""
    notes: str = ""
    id: Optional[int] = None


@dataclass
class Photo:
    epoch: str
    name: str
    camera: str
    path: str = ""
    exif: Dict = field(default_factory=dict)
    id: Optional[int] = None


@dataclass
class Observation:
    epoch: str
    photo: str
    target: str
    col_px: float
    row_px: float
    sigma_px: Optional[float] = None
    source: str = "imported"
    kind: str = ""                      # coded family or "uncoded"
    extra: Dict = field(default_factory=dict)


@dataclass
class ControlPoint:
    target: str
    xyz: tuple
    sigma: tuple = (0.0, 0.0, 0.0)


@dataclass
class Bar:
    start: str
    end: str
    length_m: float
    sigma_m: float
    name: str = ""


class SiteStore(abc.ABC):
    """What the application asks of a site, whatever keeps it (a GeoPackage
    file today; a shared database later)."""

    @abc.abstractmethod
    def transaction(self):
        """Context manager: everything inside is kept, or nothing."""

    @abc.abstractmethod
    def close(self):
        """Release the store."""

    @abc.abstractmethod
    def info(self):
        """Site metadata {key: text}: name, crs, created, schema_version."""

    @abc.abstractmethod
    def put_camera(self, camera, make="", model="", lens="", serial=None):
        """Add or replace a camera (``serial``: its body's; None keeps it)."""

    @abc.abstractmethod
    def cameras(self):
        """[Camera]"""

    @abc.abstractmethod
    def camera_details(self):
        """{camera name: {make, model, lens}}"""

    @abc.abstractmethod
    def delete_camera(self, name):
        """Remove a camera no photo uses."""

    @abc.abstractmethod
    def add_epoch(self, epoch):
        """Add an :class:`Epoch`; returns its id."""

    @abc.abstractmethod
    def update_epoch(self, name, epoch):
        """Change an epoch's name, date, operator, weather and notes."""

    @abc.abstractmethod
    def epochs(self):
        """[Epoch] by date."""

    @abc.abstractmethod
    def add_photo(self, photo):
        """Add a :class:`Photo` to its epoch."""

    @abc.abstractmethod
    def photos(self, epoch):
        """[Photo] of an epoch."""

    @abc.abstractmethod
    def set_observation(self, obs):
        """Add or replace an :class:`Observation`."""

    def set_observations(self, observations):
        """Add or replace many :class:`Observation` s, all or none."""
        with self.transaction():
            for obs in observations:
                self.set_observation(obs)

    @abc.abstractmethod
    def delete_observations(self, epoch, photo, source):
        """Remove one photo's observations of one source (e.g. all 'detected')."""

    @abc.abstractmethod
    def observation_counts(self, epoch):
        """{photo name: number of observations} of an epoch."""

    @abc.abstractmethod
    def delete_observation(self, epoch, photo, target):
        """Remove one observation."""

    @abc.abstractmethod
    def observations(self, epoch, photo=None):
        """[Observation] of an epoch (or of one photo)."""

    @abc.abstractmethod
    def add_scalebar(self, bar):
        """Add a :class:`Bar`."""

    @abc.abstractmethod
    def scalebars(self):
        """[Bar]"""

    @abc.abstractmethod
    def put_control(self, point):
        """Add or replace a :class:`ControlPoint`."""

    @abc.abstractmethod
    def control(self):
        """[ControlPoint]"""

    @abc.abstractmethod
    def network(self, epoch, default_sigma_px=0.1):
        """The epoch as the engine's Network."""

    @abc.abstractmethod
    def save_adjustment(self, epoch, result):
        """Keep an adjustment result as a new run; returns its id."""

    @abc.abstractmethod
    def runs(self, epoch):
        """The epoch's runs, oldest first, with their summaries."""

    @abc.abstractmethod
    def rename_targets(self, epoch, mapping, run_id=None, record=None):
        """Rename targets of one epoch, {old: new}, in one transaction: its
        observations (source kept, the old name noted in ``extra``) and one
        run's result points and residuals (``run_id``; None: the epoch's
        latest run), so no re-adjustment is needed.  Swaps (A↔B) work.
        ``record`` (a dict) is kept in that run's summary as ``target_names``."""

    @abc.abstractmethod
    def target_names_in_use(self, exclude_epoch=None):
        """Every target name the site uses (observations and run results of
        every epoch but ``exclude_epoch``, scale bars, control)."""


#: the tables whose TEXT primary key schema 2 replaced (GeoPackage attribute
#: tables need an INTEGER PRIMARY KEY, Req 119)
_KEYED_V2 = ("rockphoto_site", "rockphoto_cameras", "rockphoto_control")

_SCHEMA = """
CREATE TABLE rockphoto_site (
    id INTEGER PRIMARY KEY AUTOINCREMENT, key TEXT NOT NULL UNIQUE, value TEXT NOT NULL);
CREATE TABLE rockphoto_cameras (
    id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL UNIQUE,
    width_px INTEGER NOT NULL CHECK (width_px > 0),
    height_px INTEGER NOT NULL CHECK (height_px > 0),
    pixel_size_mm REAL NOT NULL CHECK (pixel_size_mm > 0),
    c_mm REAL NOT NULL CHECK (c_mm > 0), xp_mm REAL NOT NULL DEFAULT 0,
    yp_mm REAL NOT NULL DEFAULT 0, k1 REAL NOT NULL DEFAULT 0, k2 REAL NOT NULL DEFAULT 0,
    k3 REAL NOT NULL DEFAULT 0, p1 REAL NOT NULL DEFAULT 0, p2 REAL NOT NULL DEFAULT 0,
    b1 REAL NOT NULL DEFAULT 0, b2 REAL NOT NULL DEFAULT 0,
    make TEXT NOT NULL DEFAULT '', model TEXT NOT NULL DEFAULT '',
    lens TEXT NOT NULL DEFAULT '', serial TEXT NOT NULL DEFAULT '');
CREATE TABLE rockphoto_epochs (
    id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL UNIQUE, date TEXT,
    operator TEXT NOT NULL DEFAULT '', weather TEXT NOT NULL DEFAULT '',
    notes TEXT NOT NULL DEFAULT '');
CREATE TABLE rockphoto_photos (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    epoch_id INTEGER NOT NULL REFERENCES rockphoto_epochs(id) ON DELETE CASCADE,
    name TEXT NOT NULL, camera TEXT NOT NULL REFERENCES rockphoto_cameras(name),
    path TEXT NOT NULL DEFAULT '', exif TEXT NOT NULL DEFAULT '{}',
    UNIQUE (epoch_id, name));
CREATE TABLE rockphoto_observations (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    photo_id INTEGER NOT NULL REFERENCES rockphoto_photos(id) ON DELETE CASCADE,
    target TEXT NOT NULL, col_px REAL NOT NULL, row_px REAL NOT NULL, sigma_px REAL,
    source TEXT NOT NULL CHECK (source IN ('detected', 'clicked', 'edited', 'imported')),
    kind TEXT NOT NULL DEFAULT '', extra TEXT NOT NULL DEFAULT '{}',
    UNIQUE (photo_id, target));
CREATE TABLE rockphoto_scalebars (
    id INTEGER PRIMARY KEY AUTOINCREMENT, name TEXT NOT NULL DEFAULT '',
    start_target TEXT NOT NULL, end_target TEXT NOT NULL,
    length_m REAL NOT NULL CHECK (length_m > 0), sigma_m REAL NOT NULL CHECK (sigma_m > 0),
    CHECK (start_target <> end_target));
CREATE TABLE rockphoto_control (
    id INTEGER PRIMARY KEY AUTOINCREMENT, target TEXT NOT NULL UNIQUE,
    x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
    sx REAL NOT NULL DEFAULT 0 CHECK (sx >= 0), sy REAL NOT NULL DEFAULT 0 CHECK (sy >= 0),
    sz REAL NOT NULL DEFAULT 0 CHECK (sz >= 0));
CREATE TABLE rockphoto_runs (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    epoch_id INTEGER NOT NULL REFERENCES rockphoto_epochs(id) ON DELETE CASCADE,
    created TEXT NOT NULL, kind TEXT NOT NULL, summary TEXT NOT NULL);
CREATE TABLE rockphoto_result_points (
    run_id INTEGER NOT NULL REFERENCES rockphoto_runs(id) ON DELETE CASCADE,
    target TEXT NOT NULL, x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
    cxx REAL, cxy REAL, cxz REAL, cyy REAL, cyz REAL, czz REAL,
    datum INTEGER NOT NULL DEFAULT 0, PRIMARY KEY (run_id, target));
CREATE TABLE rockphoto_result_photos (
    run_id INTEGER NOT NULL REFERENCES rockphoto_runs(id) ON DELETE CASCADE,
    photo TEXT NOT NULL, x0 REAL, y0 REAL, z0 REAL, omega REAL, phi REAL, kappa REAL,
    rms_px REAL, PRIMARY KEY (run_id, photo));
CREATE TABLE rockphoto_result_cameras (
    run_id INTEGER NOT NULL REFERENCES rockphoto_runs(id) ON DELETE CASCADE,
    camera TEXT NOT NULL, param TEXT NOT NULL, value REAL NOT NULL, sigma REAL,
    PRIMARY KEY (run_id, camera, param));
CREATE TABLE rockphoto_result_residuals (
    run_id INTEGER NOT NULL REFERENCES rockphoto_runs(id) ON DELETE CASCADE,
    photo TEXT NOT NULL, target TEXT NOT NULL, v_col_px REAL, v_row_px REAL,
    rejected INTEGER NOT NULL, PRIMARY KEY (run_id, photo, target));
"""


_DESCRIPTIONS = {
    "rockphoto_site": "site metadata",
    "rockphoto_cameras": "cameras and lenses (interior orientation, starting values)",
    "rockphoto_epochs": "survey epochs",
    "rockphoto_photos": "photos of each epoch",
    "rockphoto_observations": "image observations of targets (pixels)",
    "rockphoto_scalebars": "scale bars",
    "rockphoto_control": "control points",
    "rockphoto_runs": "adjustment runs of each epoch",
    "rockphoto_result_points": "adjusted target coordinates and covariances (m, m2)",
    "rockphoto_result_photos": "adjusted exterior orientations",
    "rockphoto_result_cameras": "adjusted interior orientations",
    "rockphoto_result_residuals": "image residuals (pixels)",
}


_CAMERA_COLUMNS = (("name", "width_px", "height_px", "pixel_size_mm")
                   + PARAM_COLUMNS[:len(BASE_PARAMS)] + ("make", "model", "lens"))


def _upsert(table, columns):
    """INSERT of ``columns`` that updates the row of the same key (the first
    column) in place (its id kept)."""
    return ("INSERT INTO %s (%s) VALUES (%s) ON CONFLICT (%s) DO UPDATE SET %s"
            % (table, ", ".join(columns), ", ".join("?" * len(columns)), columns[0],
               ", ".join("%s = excluded.%s" % (c, c) for c in columns[1:])))


def _create_statements(schema):
    """{table: CREATE TABLE statement} of a schema script."""
    out = {}
    for st in schema.split(";"):
        st = st.strip()
        if st.startswith("CREATE TABLE"):
            out[st.split()[2]] = st
    return out


def _migrate(db, version, path):
    """Bring a site of an older schema to :data:`SCHEMA_VERSION`, its data
    kept, in one transaction.  1 -> 2: the tables of :data:`_KEYED_V2` are
    rebuilt with an INTEGER PRIMARY KEY (their rows, in order, and the photos'
    references to the cameras by name stay).  A site that cannot be written
    (read-only) is left as it is: it reads the same."""
    if version >= 2:
        return
    new = _create_statements(_SCHEMA)
    try:
        db.execute("PRAGMA foreign_keys = OFF")      # (the tables are rebuilt)
        db.execute("BEGIN IMMEDIATE")
    except sqlite3.OperationalError:
        return                                      # read-only, or busy: read as it is
    try:
        for table in _KEYED_V2:
            cols = [r[1] for r in db.execute("PRAGMA table_info(%s)" % table)]
            tmp = table + "_migrating"
            db.execute(new[table].replace(table, tmp, 1))
            names = ", ".join('"%s"' % c for c in cols)
            db.execute("INSERT INTO %s (%s) SELECT %s FROM %s ORDER BY rowid"
                       % (tmp, names, names, table))
            db.execute("DROP TABLE %s" % table)
            db.execute("ALTER TABLE %s RENAME TO %s" % (tmp, table))
        db.execute("INSERT INTO rockphoto_site (key, value) VALUES ('schema_version', ?) "
                   "ON CONFLICT (key) DO UPDATE SET value = excluded.value",
                   (str(SCHEMA_VERSION),))
        bad = db.execute("PRAGMA foreign_key_check").fetchall()
        if bad:
            raise sqlite3.IntegrityError("foreign keys broken by the migration: %s" % bad[:3])
        db.execute("COMMIT")
    except SiteError:                               # the connection's read-only or busy error
        db.execute("ROLLBACK")
        return                                      # read as it is
    except sqlite3.Error as exc:
        db.execute("ROLLBACK")
        if "readonly" in str(exc):
            return                                  # a read-only file: read as it is
        db.close()
        raise SiteError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "cannot bring the site from schema {old} to {new}: {reason}"),
            old=version, new=SCHEMA_VERSION, reason=str(exc)), path=path) from None


def _now():
    return datetime.now(timezone.utc).replace(microsecond=0).isoformat()


def _finite(x):
    return None if x is None or not math.isfinite(float(x)) else float(x)


def _finite_or_none(values):
    """:func:`_finite` of every value of an array, as a list."""
    values = np.asarray(values, float)
    out = values.astype(object)
    out[~np.isfinite(values)] = None
    return out.tolist()


class SqlSiteStore(SiteStore):
    """The SQL of a site, shared by the GeoPackage store and the PostGIS one
    (``app.postgis_store``): SQLite-flavoured statements with ``?``
    parameters on a DB-API connection.  The GeoPackage opening, creation and
    transactions below are this class's defaults (used by
    :class:`GeoPackageSiteStore`); a store on another database overrides
    them and the hooks ``_integrity_errors``, ``_begin_sql`` and
    ``_photo_folder``."""

    _integrity_errors = (sqlite3.IntegrityError,)
    _begin_sql = "BEGIN IMMEDIATE"

    def __init__(self, path, connection, read_only=False):
        self.path = os.path.abspath(path)
        self._db = connection
        self._depth = 0
        #: opened read-only (the file or its folder cannot be written): changes are refused
        self.read_only = read_only

    # --- opening ------------------------------------------------------------------------
    @classmethod
    def create(cls, path, name, crs=""):
        """A new, empty site file (refused if the file exists)."""
        path = os.fspath(path)
        if os.path.exists(path):
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the file exists already; open it or choose another name")),
                            path=path)
        folder = os.path.dirname(os.path.abspath(path))
        if not os.path.isdir(folder):
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the folder does not exist")), path=folder)
        tmp = path + ".creating"
        try:
            db = sqlite3.connect(tmp)
            with db:
                db.execute("PRAGMA application_id = %d" % GPKG_APPLICATION_ID)
                db.execute("PRAGMA user_version = %d" % GPKG_USER_VERSION)
                db.executescript(GPKG_CORE + _SCHEMA)
                for table, text in _DESCRIPTIONS.items():
                    db.execute("INSERT INTO gpkg_contents (table_name, data_type, identifier, "
                               "description) VALUES (?, 'attributes', ?, ?)",
                               (table, table, text))
                db.executemany("INSERT INTO rockphoto_site (key, value) VALUES (?, ?)",
                               [("schema_version", str(SCHEMA_VERSION)), ("name", name),
                                ("crs", crs or ""), ("created", _now())])
            db.close()
            os.replace(tmp, path)
        except (sqlite3.Error, OSError) as exc:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "cannot create the site file: {msg}"),
                                    msg=message_of(exc)), path=path) from None
        return cls.open(path)

    @classmethod
    def open(cls, path):
        """Open a site; a file that cannot be written is opened read-only
        (``read_only``), a site another program is writing is waited for
        :data:`BUSY_TIMEOUT_S` seconds."""
        path = os.fspath(path)
        if not os.path.isfile(path):
            raise SiteError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no such site file")),
                            path=path)
        read_only = _read_only(path)
        try:
            if read_only:
                db = sqlite3.connect("file:%s?mode=ro" % urllib.parse.quote(
                    os.path.abspath(path)), uri=True, isolation_level=None,
                    timeout=BUSY_TIMEOUT_S, factory=_SiteConnection)
            else:
                db = sqlite3.connect(path, isolation_level=None, timeout=BUSY_TIMEOUT_S,
                                     factory=_SiteConnection)
            db.site_path = path
            app_id = db.execute("PRAGMA application_id").fetchone()[0]
            tables = {r[0] for r in db.execute(
                "SELECT name FROM sqlite_master WHERE type = 'table'")}
        except sqlite3.DatabaseError as exc:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "not a GeoPackage ({msg})"),
                                    msg=message_of(exc)), path=path) from None
        if app_id != GPKG_APPLICATION_ID:
            db.close()
            raise SiteError(Message(QT_TRANSLATE_NOOP("EngineMessages", "not a GeoPackage")),
                            path=path)
        if "rockphoto_site" not in tables:
            db.close()
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "a GeoPackage, but not a rockphoto site (no rockphoto_site "
                                    "table)")),
                            path=path)
        meta = dict(db.execute("SELECT key, value FROM rockphoto_site"))
        try:
            version = int(meta.get("schema_version", "0"))
        except (TypeError, ValueError):
            db.close()
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "field 'schema_version': '{value}' is not a whole number "
                "(the site's table rockphoto_site is damaged)"),
                value=meta.get("schema_version")), path=path) from None
        if version > SCHEMA_VERSION:
            db.close()
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "made by a newer rockphoto (site schema {version}, this one "
                                    "reads up to {SCHEMA_VERSION})"),
                                    version=int(version), SCHEMA_VERSION=int(SCHEMA_VERSION)),
                            path=path)
        if version < SCHEMA_VERSION:
            _migrate(db, version, path)
        db.execute("PRAGMA foreign_keys = ON")
        return cls(path, db, read_only)

    def close(self):
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # --- transactions -------------------------------------------------------------------
    @contextlib.contextmanager
    def transaction(self):
        """All or nothing: changes inside are committed together at the end,
        or none of them when anything raises (nested calls join the outer
        transaction)."""
        if self._depth == 0:
            self._db.execute(self._begin_sql)
        self._depth += 1
        try:
            yield self
        except BaseException:
            self._depth -= 1
            if self._depth == 0:
                self._db.execute("ROLLBACK")
            raise
        self._depth -= 1
        if self._depth == 0:
            try:
                self._db.execute("COMMIT")
            except SiteError:              # still locked by a reader: nothing is kept
                self._db.execute("ROLLBACK")
                raise

    def _write(self, sql, args=()):
        try:
            with self.transaction():
                return self._db.execute(sql, args)
        except self._integrity_errors as exc:
            raise SiteError(str(exc), path=self.path) from None

    def _rows(self, sql, args=()):
        cur = self._db.execute(sql, args)
        cols = [d[0] for d in cur.description]
        return [dict(zip(cols, r)) for r in cur.fetchall()]

    # --- site ---------------------------------------------------------------------------
    def info(self):
        return dict(self._db.execute("SELECT key, value FROM rockphoto_site"))

    def set_info(self, key, value):
        self._write("INSERT INTO rockphoto_site (key, value) VALUES (?, ?) ON CONFLICT (key) "
                    "DO UPDATE SET value = excluded.value", (key, str(value)))

    # --- cameras ------------------------------------------------------------------------
    def put_camera(self, camera, make="", model="", lens="", serial=None):
        """Store a camera (replacing the one of the same name, its id kept);
        ``serial``: the body's serial number (None keeps the stored one)."""
        p = [float(v) for v in camera.params[:len(BASE_PARAMS)]]
        values = [camera.name, int(camera.width_px), int(camera.height_px),
                  float(camera.pixel_size_mm), *p, make, model, lens]
        cols = _CAMERA_COLUMNS
        if serial is not None:
            cols, values = cols + ("serial",), values + [str(serial)]
        self._write(_upsert("rockphoto_cameras", cols), values)

    def cameras(self):
        out = []
        for r in self._rows("SELECT * FROM rockphoto_cameras ORDER BY name"):
            params = np.array([r["c_mm"], r["xp_mm"], r["yp_mm"]] +
                              [r[k] for k in BASE_PARAMS[3:]], float)
            out.append(Camera(r["name"], r["width_px"], r["height_px"], r["pixel_size_mm"],
                              params))
        return out

    def camera_details(self):
        """{camera name: {make, model, lens, serial}} (the body a camera was
        proposed from)."""
        return {r["name"]: {"make": r["make"], "model": r["model"], "lens": r["lens"],
                            "serial": r.get("serial") or ""}
                for r in self._rows("SELECT * FROM rockphoto_cameras")}

    def delete_camera(self, name):
        """Remove a camera no photo uses (SiteError when one does)."""
        n = self._db.execute("SELECT COUNT(*) FROM rockphoto_photos WHERE camera = ?",
                             (name,)).fetchone()[0]
        if n:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "camera '{name}' is used by {n} photo(s); give them another "
                                    "camera first"),
                                    name=name, n=int(n)), field="camera")
        self._write("DELETE FROM rockphoto_cameras WHERE name = ?", (name,))

    # --- epochs -------------------------------------------------------------------------
    def update_epoch(self, name, epoch):
        """Change an epoch's name, date, operator, weather and notes."""
        self._check_date(epoch.date)
        self._write("UPDATE rockphoto_epochs SET name = ?, date = ?, operator = ?, weather = ?, "
                    "notes = ? WHERE id = ?", (epoch.name, epoch.date, epoch.operator,
                                               epoch.weather, epoch.notes, self._epoch_id(name)))

    @staticmethod
    def _check_date(date):
        if date:
            try:
                datetime.fromisoformat(date.replace("Z", "+00:00"))
            except ValueError:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "'{date}' is not an ISO 8601 date/time"),
                                        date=date),
                                field="date") from None

    def add_epoch(self, epoch):
        self._check_date(epoch.date)
        cur = self._write("INSERT INTO rockphoto_epochs (name, date, operator, weather, notes) "
                          "VALUES (?, ?, ?, ?, ?)", (epoch.name, epoch.date, epoch.operator,
                                                     epoch.weather, epoch.notes))
        return cur.lastrowid

    def epochs(self):
        return [Epoch(r["name"], r["date"], r["operator"], r["weather"], r["notes"], r["id"])
                for r in self._rows("SELECT * FROM rockphoto_epochs ORDER BY date, id")]

    def _epoch_id(self, name):
        r = self._db.execute("SELECT id FROM rockphoto_epochs WHERE name = ?", (name,)).fetchone()
        if r is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "no epoch '{name}' in this site"),
                                    name=name), path=self.path, field="epoch")
        return r[0]

    def delete_epoch(self, name):
        self._write("DELETE FROM rockphoto_epochs WHERE id = ?", (self._epoch_id(name),))

    # --- photos -------------------------------------------------------------------------
    def _stored_path(self, path):
        """Photos inside the site's folder are kept relative to it (the site
        can then be moved with its photos)."""
        if not path:
            return ""
        folder = self._photo_folder()
        if not folder:
            return os.path.abspath(path)
        full = os.path.abspath(path)
        try:
            rel = os.path.relpath(full, folder)
        except ValueError:              # another drive
            return full
        return rel if not rel.startswith("..") else full

    def photo_path(self, photo):
        """The absolute path of a stored photo."""
        if not photo.path or os.path.isabs(photo.path) or not self._photo_folder():
            return photo.path
        return os.path.normpath(os.path.join(self._photo_folder(), photo.path))

    def _photo_folder(self):
        """The folder relative photo paths start from (the site file's)."""
        return os.path.dirname(self.path)

    def add_photo(self, photo):
        eid = self._epoch_id(photo.epoch)
        if self._db.execute("SELECT 1 FROM rockphoto_cameras WHERE name = ?",
                            (photo.camera,)).fetchone() is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "camera '{camera}' is not in this site"),
                                    camera=photo.camera), field="camera")
        cur = self._write("INSERT INTO rockphoto_photos (epoch_id, name, camera, path, exif) "
                          "VALUES (?, ?, ?, ?, ?)",
                          (eid, photo.name, photo.camera, self._stored_path(photo.path),
                           json.dumps(photo.exif, ensure_ascii=False, allow_nan=False)))
        return cur.lastrowid

    def photos(self, epoch):
        eid = self._epoch_id(epoch)
        return [Photo(epoch, r["name"], r["camera"], r["path"], json.loads(r["exif"]), r["id"])
                for r in self._rows("SELECT * FROM rockphoto_photos WHERE epoch_id = ? "
                                    "ORDER BY name", (eid,))]

    def _photo_id(self, epoch, photo):
        r = self._db.execute("SELECT id FROM rockphoto_photos WHERE epoch_id = ? AND name = ?",
                             (self._epoch_id(epoch), photo)).fetchone()
        if r is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "no photo '{photo}' in epoch '{epoch}'"),
                                    photo=photo, epoch=epoch), field="photo")
        return r[0]

    def set_photo_camera(self, epoch, photo, camera):
        if self._db.execute("SELECT 1 FROM rockphoto_cameras WHERE name = ?",
                            (camera,)).fetchone() is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "camera '{camera}' is not in this site"),
                                    camera=camera), field="camera")
        self._write("UPDATE rockphoto_photos SET camera = ? WHERE id = ?",
                    (camera, self._photo_id(epoch, photo)))

    def delete_photo(self, epoch, photo):
        self._write("DELETE FROM rockphoto_photos WHERE id = ?", (self._photo_id(epoch, photo),))

    # --- observations -------------------------------------------------------------------
    def set_observation(self, obs):
        """Add an observation, or replace the one of that target in that photo."""
        self.set_observations([obs])

    def set_observations(self, observations):
        """Add observations, each replacing the one of its target in its
        photo: every one checked first, then all written in one statement
        (one transaction)."""
        rows, photo_ids = [], {}
        for obs in observations:
            if obs.source not in SOURCES:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "unknown source '{source}' (use {value})"),
                                        source=obs.source, value=", ".join(SOURCES)),
                                field="source")
            col, row = _finite(obs.col_px), _finite(obs.row_px)
            if col is None or row is None:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "pixel coordinates must be finite numbers")),
                                field="col_px")
            if obs.sigma_px is not None and not (_finite(obs.sigma_px) or 0) > 0:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "sigma_px must be positive")), field="sigma_px")
            key = (obs.epoch, obs.photo)
            if key not in photo_ids:
                photo_ids[key] = self._photo_id(obs.epoch, obs.photo)
            rows.append((photo_ids[key], obs.target, col, row, _finite(obs.sigma_px), obs.source,
                         obs.kind, json.dumps(obs.extra, ensure_ascii=False, allow_nan=False)
                         if obs.extra else "{}"))
        try:
            with self.transaction():
                self._db.executemany(
                    "INSERT INTO rockphoto_observations (photo_id, target, col_px, row_px, "
                    "sigma_px, source, kind, extra) VALUES (?, ?, ?, ?, ?, ?, ?, ?) "
                    "ON CONFLICT (photo_id, target) DO UPDATE SET col_px = excluded.col_px, "
                    "row_px = excluded.row_px, sigma_px = excluded.sigma_px, "
                    "source = excluded.source, kind = excluded.kind, extra = excluded.extra",
                    rows)
        except self._integrity_errors as exc:
            raise SiteError(str(exc), path=self.path) from None

    def delete_observations(self, epoch, photo, source):
        """Remove one photo's observations of one source (e.g. all 'detected')."""
        self._write("DELETE FROM rockphoto_observations WHERE photo_id = ? AND source = ?",
                    (self._photo_id(epoch, photo), source))

    def observation_counts(self, epoch):
        """{photo name: number of observations} of an epoch (photos without any: 0)."""
        rows = self._db.execute(
            "SELECT p.name, COUNT(o.id) FROM rockphoto_photos p LEFT JOIN "
            "rockphoto_observations o ON o.photo_id = p.id WHERE p.epoch_id = ? "
            "GROUP BY p.id", (self._epoch_id(epoch),)).fetchall()
        return dict(rows)

    def delete_observation(self, epoch, photo, target):
        self._write("DELETE FROM rockphoto_observations WHERE photo_id = ? AND target = ?",
                    (self._photo_id(epoch, photo), target))

    def rename_target(self, epoch, photo, old, new):
        """Give one photo's observation of ``old`` the id ``new``."""
        self._write("UPDATE rockphoto_observations SET target = ?, source = 'edited' "
                    "WHERE photo_id = ? AND target = ?", (new, self._photo_id(epoch, photo), old))

    def observations(self, epoch, photo=None):
        eid = self._epoch_id(epoch)
        sql = ("SELECT p.name AS photo, o.* FROM rockphoto_observations o JOIN rockphoto_photos p "
               "ON o.photo_id = p.id WHERE p.epoch_id = ?")
        args = [eid]
        if photo is not None:
            sql += " AND p.name = ?"
            args.append(photo)
        return [Observation(epoch, r["photo"], r["target"], r["col_px"], r["row_px"],
                            r["sigma_px"], r["source"], r["kind"], json.loads(r["extra"]))
                for r in self._rows(sql + " ORDER BY p.name, o.target", args)]

    # --- scale bars and control ---------------------------------------------------------
    def add_scalebar(self, bar):
        if not (_finite(bar.length_m) or 0) > 0 or not (_finite(bar.sigma_m) or 0) > 0:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "a scale bar needs a positive length and sigma")),
                            field="length_m")
        if bar.start == bar.end:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "a scale bar needs two different targets")), field="end")
        return self._write("INSERT INTO rockphoto_scalebars (name, start_target, end_target, "
                           "length_m, sigma_m) VALUES (?, ?, ?, ?, ?)",
                           (bar.name, bar.start, bar.end, float(bar.length_m),
                            float(bar.sigma_m))).lastrowid

    def scalebars(self):
        return [Bar(r["start_target"], r["end_target"], r["length_m"], r["sigma_m"], r["name"])
                for r in self._rows("SELECT * FROM rockphoto_scalebars ORDER BY id")]

    def delete_scalebar(self, start, end):
        self._write("DELETE FROM rockphoto_scalebars WHERE start_target = ? AND end_target = ?",
                    (start, end))

    def put_control(self, point):
        xyz = [_finite(v) for v in point.xyz]
        sig = [_finite(v) for v in point.sigma]
        if None in xyz or None in sig or min(sig) < 0:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "control point '{target}': coordinates must be finite and "
                                    "sigmas >= 0"),
                                    target=point.target), field="control")
        self._write(_upsert("rockphoto_control", ("target", "x", "y", "z", "sx", "sy", "sz")),
                    (point.target, *xyz, *sig))

    def control(self):
        return [ControlPoint(r["target"], (r["x"], r["y"], r["z"]), (r["sx"], r["sy"], r["sz"]))
                for r in self._rows("SELECT * FROM rockphoto_control ORDER BY target")]

    def delete_control(self, target):
        self._write("DELETE FROM rockphoto_control WHERE target = ?", (target,))

    # --- the engine's view --------------------------------------------------------------
    def network(self, epoch, default_sigma_px=0.1):
        """The epoch as the engine's :class:`Network`: its photos and their
        observations, the site's scale bars and control (those whose targets
        the photos see; the others are named in ``read_warnings``)."""
        cams = self.cameras()
        cam_index = {c.name: k for k, c in enumerate(cams)}
        photos = self.photos(epoch)
        if not photos:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "epoch '{epoch}' has no photo"),
                                    epoch=epoch), path=self.path)
        date = next((e.date for e in self.epochs() if e.name == epoch), None)
        names = [p.name for p in photos]
        img_index = {n: k for k, n in enumerate(names)}
        obs = self._db.execute(
            "SELECT p.name, o.target, o.col_px, o.row_px, o.sigma_px FROM rockphoto_observations "
            "o JOIN rockphoto_photos p ON o.photo_id = p.id WHERE p.epoch_id = ? "
            "ORDER BY p.name, o.target", (self._epoch_id(epoch),)).fetchall()
        if not obs:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "epoch '{epoch}' has no observation"),
                                    epoch=epoch), path=self.path)
        photo_of, target_of, col, row, sigma = zip(*obs)
        targets = sorted(set(target_of))
        t_index = {t: k for k, t in enumerate(targets)}
        n = len(obs)
        net = Network(cams, names, np.array([cam_index[p.camera] for p in photos], int),
                      targets, np.fromiter(map(img_index.__getitem__, photo_of), int, n),
                      np.fromiter(map(t_index.__getitem__, target_of), int, n),
                      np.stack([np.array(col, float), np.array(row, float)], axis=1),
                      np.array([s or default_sigma_px for s in sigma], float),
                      [date] * len(names), [self.photo_path(p) for p in photos])
        for b in self.scalebars():
            if b.start in t_index and b.end in t_index:
                net.scalebars.append(ScaleBar(t_index[b.start], t_index[b.end], b.length_m,
                                              b.sigma_m))
            else:
                net.read_warnings.append(Message(QT_TRANSLATE_NOOP(
                                                 "EngineMessages",
                                                 "scale bar {start}-{end}: a target is in no "
                                                 "photo of epoch '{epoch}'; it was left out"),
                                                 start=b.start, end=b.end, epoch=epoch))
        ctrl = [c for c in self.control() if c.target in t_index]
        for c in self.control():
            if c.target not in t_index:
                net.read_warnings.append(Message(QT_TRANSLATE_NOOP(
                                                 "EngineMessages",
                                                 "control point '{target}' is in no photo of "
                                                 "epoch '{epoch}'; it was left out"),
                                                 target=c.target, epoch=epoch))
        if ctrl:
            net.control_target = np.array([t_index[c.target] for c in ctrl], int)
            net.control_xyz = np.array([c.xyz for c in ctrl], float)
            net.control_sigma = np.array([c.sigma for c in ctrl], float)
        return net

    # --- results ------------------------------------------------------------------------
    def save_adjustment(self, epoch, result):
        """Store an :class:`AdjustmentResult` as a new run of the epoch (one
        transaction); returns the run id."""
        net, st, pr = result.network, result.state, result.precision
        summary = result.summary()
        summary["rms_px_per_photo"] = result.rms_per_photo()
        text = json.dumps(with_templates(summary), ensure_ascii=False, allow_nan=False,
                          default=_json_default)
        eid = self._epoch_id(epoch)
        with self.transaction():
            run = self._db.execute("INSERT INTO rockphoto_runs (epoch_id, created, kind, summary) "
                                   "VALUES (?, ?, 'adjust', ?)", (eid, _now(), text)).lastrowid
            datum = result.datum_points if result.datum_points is not None else \
                np.zeros(net.n_targets, bool)
            used = np.flatnonzero(result.point_used)
            cov = pr.point_cov[used]
            self._db.executemany(
                "INSERT INTO rockphoto_result_points VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                zip(itertools.repeat(run), [net.target_names[t] for t in used.tolist()],
                    *np.asarray(st.points[used], float).T.tolist(),
                    *(_finite_or_none(cov[:, i, j]) for i, j in ((0, 0), (0, 1), (0, 2),
                                                                 (1, 1), (1, 2), (2, 2))),
                    np.asarray(datum, bool)[used].astype(int).tolist()))
            rms = result.rms_per_photo()
            self._db.executemany(
                "INSERT INTO rockphoto_result_photos VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                [(run, net.image_names[j], *map(float, st.eo[j]), rms.get(net.image_names[j]))
                 for j in np.flatnonzero(result.image_used)])
            free = list(result.free_params)
            cam_rows = []
            for k, cam in enumerate(net.cameras):
                for i, p in enumerate(INTERIOR_PARAMS):
                    if p not in BASE_PARAMS and p not in free and st.interior[k, i] == 0:
                        continue                  # an extended term not in this model
                    sigma = None
                    if p in free:
                        kk = free.index(p)
                        sigma = _finite(np.sqrt(max(pr.interior_cov[k][kk, kk], 0.0)))
                    cam_rows.append((run, cam.name, p, float(st.interior[k, i]), sigma))
            self._db.executemany("INSERT INTO rockphoto_result_cameras VALUES (?, ?, ?, ?, ?)",
                                 cam_rows)
            self._db.executemany(
                "INSERT INTO rockphoto_result_residuals VALUES (?, ?, ?, ?, ?, ?)",
                zip(itertools.repeat(run), [net.image_names[j] for j in net.obs_image.tolist()],
                    [net.target_names[t] for t in net.obs_target.tolist()],
                    _finite_or_none(result.residual_px[:, 0]),
                    _finite_or_none(result.residual_px[:, 1]),
                    (~np.asarray(result.active, bool)).astype(int).tolist()))
        return run

    def runs(self, epoch):
        eid = self._epoch_id(epoch)
        return [dict(r, summary=json.loads(r["summary"])) for r in self._rows(
            "SELECT id, created, kind, summary FROM rockphoto_runs WHERE epoch_id = ? "
            "ORDER BY id", (eid,))]

    def rename_targets(self, epoch, mapping, run_id=None, record=None):
        """Rename targets of one epoch, {old: new}, in one transaction: the
        epoch's observations (their source kept, the old name added to
        ``extra["renamed_from"]``) and the result points and residuals of one
        run (``run_id``; None: the epoch's latest run, if any).  Two phases
        through temporary names, so swaps (A↔B) and cycles work.  A new name
        already held by a target of the epoch that is not renamed is refused.
        ``record`` (a dict) is kept in the run's summary as ``target_names``.
        Returns the number of observations renamed."""
        mapping = {str(o): str(n) for o, n in mapping.items() if o != n}
        if len(set(mapping.values())) != len(mapping):
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "two targets of epoch '{epoch}' would get the same name"),
                                    epoch=epoch),
                            field="target")
        eid = self._epoch_id(epoch)
        if run_id is None:
            r = self._db.execute("SELECT MAX(id) FROM rockphoto_runs WHERE epoch_id = ?",
                                 (eid,)).fetchone()
            run_id = r[0]
        elif self._db.execute("SELECT 1 FROM rockphoto_runs WHERE id = ? AND epoch_id = ?",
                              (run_id, eid)).fetchone() is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "run {run_id} is not a run of epoch '{epoch}'"),
                                    run_id=run_id, epoch=epoch), field="run")
        obs = self._rows("SELECT o.id, o.target, o.extra FROM rockphoto_observations o JOIN "
                         "rockphoto_photos p ON o.photo_id = p.id WHERE p.epoch_id = ?", (eid,))
        names = {r["target"] for r in obs}
        if run_id is not None:
            names |= {r[0] for r in self._db.execute(
                "SELECT target FROM rockphoto_result_points WHERE run_id = ?", (run_id,))}
        kept = names - set(mapping)
        clash = sorted(set(mapping.values()) & kept)
        if clash:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "epoch '{epoch}' already holds target(s) {value}, which are "
                                    "not renamed"),
                                    epoch=epoch, value=", ".join(clash)), field="target")
        tmp = {old: "__rockphoto_rename_%d__" % k for k, old in enumerate(sorted(mapping))}
        n = 0
        with self.transaction():
            for r in obs:
                old = r["target"]
                if old in mapping:
                    extra = json.loads(r["extra"] or "{}")
                    extra.setdefault("renamed_from", old)
                    self._db.execute("UPDATE rockphoto_observations SET target = ?, extra = ? "
                                     "WHERE id = ?", (tmp[old], json.dumps(
                                         extra, ensure_ascii=False, allow_nan=False), r["id"]))
                    n += 1
            if run_id is not None:
                for table in ("rockphoto_result_points", "rockphoto_result_residuals"):
                    self._db.executemany("UPDATE %s SET target = ? WHERE run_id = ? AND "
                                         "target = ?" % table,
                                         [(tmp[o], run_id, o) for o in mapping])
            for old, new in mapping.items():
                self._db.execute("UPDATE rockphoto_observations SET target = ? WHERE "
                                 "target = ? AND photo_id IN (SELECT id FROM rockphoto_photos "
                                 "WHERE epoch_id = ?)", (new, tmp[old], eid))
                if run_id is not None:
                    for table in ("rockphoto_result_points", "rockphoto_result_residuals"):
                        self._db.execute("UPDATE %s SET target = ? WHERE run_id = ? AND "
                                         "target = ?" % table, (new, run_id, tmp[old]))
            if run_id is not None and record is not None:
                summary = json.loads(self._db.execute(
                    "SELECT summary FROM rockphoto_runs WHERE id = ?", (run_id,)).fetchone()[0])
                summary["target_names"] = record
                self._db.execute("UPDATE rockphoto_runs SET summary = ? WHERE id = ?",
                                 (json.dumps(summary, ensure_ascii=False, allow_nan=False,
                                             default=_json_default), run_id))
        return n

    def target_names_in_use(self, exclude_epoch=None):
        """Every target name the site uses: the observations and run results
        of every epoch (but ``exclude_epoch``), the scale bars, the control."""
        eid = self._epoch_id(exclude_epoch) if exclude_epoch is not None else -1
        sql = ("SELECT o.target FROM rockphoto_observations o JOIN rockphoto_photos p ON "
               "o.photo_id = p.id WHERE p.epoch_id <> ? UNION SELECT r.target FROM "
               "rockphoto_result_points r JOIN rockphoto_runs u ON r.run_id = u.id WHERE "
               "u.epoch_id <> ? UNION SELECT start_target FROM rockphoto_scalebars UNION "
               "SELECT end_target FROM rockphoto_scalebars UNION SELECT target FROM "
               "rockphoto_control")
        return {r[0] for r in self._db.execute(sql, (eid, eid))}

    def result_points(self, run):
        """{target: (xyz (3,), covariance (3, 3))} of one run."""
        out = {}
        for r in self._rows("SELECT * FROM rockphoto_result_points WHERE run_id = ?", (run,)):
            c = np.array([[r["cxx"], r["cxy"], r["cxz"]], [r["cxy"], r["cyy"], r["cyz"]],
                          [r["cxz"], r["cyz"], r["czz"]]], float)
            out[r["target"]] = (np.array([r["x"], r["y"], r["z"]]), c)
        return out

    def residuals(self, run, photo=None):
        sql = "SELECT * FROM rockphoto_result_residuals WHERE run_id = ?"
        args = [run]
        if photo is not None:
            sql += " AND photo = ?"
            args.append(photo)
        return self._rows(sql + " ORDER BY photo, target", args)

    def result_orientation(self, run, photo):
        """The adjusted exterior orientation (X0, Y0, Z0, ω, φ, κ) (6,) of
        one photo in one run, or None when the run did not orient it."""
        keys = ("x0", "y0", "z0", "omega", "phi", "kappa")
        rows = self._rows("SELECT * FROM rockphoto_result_photos WHERE run_id = ? AND "
                          "photo = ?", (run, photo))
        if not rows or any(rows[0][k] is None for k in keys):
            return None
        return np.array([rows[0][k] for k in keys], float)

    def result_stations(self, run):
        """[(photo, camera position (3,))] of one run (the adjusted X0, Y0, Z0)."""
        return [(r["photo"], np.array([r["x0"], r["y0"], r["z0"]], float)) for r in self._rows(
            "SELECT * FROM rockphoto_result_photos WHERE run_id = ? ORDER BY photo", (run,))]

    def write_map_layers(self, layers):
        """Write feature layers (:class:`app.gpkg_layers.FeatureLayer`, e.g.
        ``app.map_layers.build_layers(...).layers``) into the site file with
        their default styles, in one transaction; layers of the same name are
        replaced, the site's own tables stay as they are."""
        from .gpkg_layers import write_layers_into

        with self.transaction():
            write_layers_into(self._db, layers)

    def result_cameras(self, run):
        """The run's interior orientations: rows (camera, param, value, sigma);
        sigma is None for a parameter held fixed."""
        return self._rows("SELECT camera, param, value, sigma FROM rockphoto_result_cameras "
                          "WHERE run_id = ? ORDER BY camera", (run,))


class GeoPackageSiteStore(SqlSiteStore):
    """A site kept in one GeoPackage file."""


def _json_default(x):
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, (np.floating,)):
        return _finite(x)
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError("not JSON: %r" % type(x))


def open_site(path):
    """Open a site by its name (the one entry point): a GeoPackage path, or
    a PostgreSQL URL ``postgresql://user@host:port/db?site=KEY`` (or
    ``...?service=NAME&site=KEY``) for a site in a shared database."""
    from .postgis_store import PostgisSiteStore, is_postgres_name
    if is_postgres_name(path):
        return PostgisSiteStore.open(path)
    return GeoPackageSiteStore.open(path)


def create_site(path, name, crs=""):
    """A new site named as :func:`open_site` names them."""
    from .postgis_store import PostgisSiteStore, is_postgres_name
    if is_postgres_name(path):
        return PostgisSiteStore.create(path, name, crs)
    return GeoPackageSiteStore.create(path, name, crs)


def add_new_scalebars(store, bars):
    """Add the :class:`Bar` s the site does not hold yet (same ends and
    length), in one transaction; returns how many were added."""
    existing = {(b.start, b.end, b.length_m) for b in store.scalebars()}
    n = 0
    with store.transaction():
        for b in bars:
            if (b.start, b.end, b.length_m) not in existing:
                store.add_scalebar(b)
                existing.add((b.start, b.end, b.length_m))
                n += 1
    return n


def import_project_files(store, epoch, cameras, images, observations, scalebars=None,
                         control=None, source="imported"):
    """Read the command line's CSV files (checked as ``adjust`` checks them)
    into the site: cameras, the epoch's photos (paths relative to the images
    file) and observations (with ``source``, and the ``kind`` column of
    ``detect``/``pipeline`` when there is one), scale bars and control — one
    transaction."""
    from rockphoto_plugin.core.project_files import (read_cameras, read_columns, read_control,
                                                     read_images, read_observations,
                                                     read_scalebars)
    cams = read_cameras(cameras)
    names, cam_idx, epochs, paths = read_images(images, cams)
    base = os.path.dirname(os.path.abspath(images))
    paths = [p if not p or os.path.isabs(p) else os.path.join(base, p) for p in paths]
    _, columns = read_columns(observations, ["image", "target"], ["kind"])
    kinds = dict(zip(zip(columns["image"], columns["target"]),
                     columns.get("kind") or itertools.repeat("")))
    # rows without sigma_px keep none (NaN here): the run's a-priori sigma applies
    targets, oi, ot, px, sg = read_observations(observations, names, cams, cam_idx,
                                                float("nan"))
    with store.transaction():
        known = {c.name for c in store.cameras()}
        for c in cams:
            if c.name not in known:
                store.put_camera(c)
        if epoch not in {e.name for e in store.epochs()}:
            dates = sorted(e for e in epochs if e)
            store.add_epoch(Epoch(epoch, dates[-1] if dates else None))
        for j, name in enumerate(names):
            store.add_photo(Photo(epoch, name, cams[cam_idx[j]].name, paths[j] or ""))
        photo_of = [names[j] for j in oi.tolist()]
        target_of = [targets[t] for t in ot.tolist()]
        store.set_observations([
            Observation(epoch, p, t, c, r, s, source, kinds.get((p, t), ""))
            for p, t, c, r, s in zip(photo_of, target_of, *px.T.tolist(),
                                     _finite_or_none(sg))])
        if scalebars:
            add_new_scalebars(store, [Bar(targets[b.start], targets[b.end], b.length_m,
                                          b.sigma_m) for b in read_scalebars(scalebars, targets)])
        if control:
            idx, xyz, sig = read_control(control, targets)
            for t, x, s in zip(idx, xyz, sig):
                store.put_control(ControlPoint(targets[t], tuple(x), tuple(s)))
