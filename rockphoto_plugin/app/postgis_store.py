"""Sites in a shared PostgreSQL/PostGIS database (issue 19).

Many sites live in one database, one schema per site (``site_<key>``) listed
in ``public.rockphoto_sites``; each schema holds the GeoPackage site's tables
(the same columns, so :class:`app.site_store.SqlSiteStore`'s SQL runs on both:
:class:`_PgConnection` turns its SQLite-flavoured statements into
PostgreSQL's) and the monitoring layers as PostGIS tables.

- A site is named by a URL, ``postgresql://user@host:port/db?site=KEY`` or
  ``postgresql:///?service=NAME&site=KEY`` (``pg_service.conf``); passwords
  come from ``.pgpass``, the service file or a QGIS authentication
  configuration and are masked in every message (:func:`masked`).
- Schema migrations are versioned and run forward only (:data:`MIGRATIONS`):
  an older site schema is upgraded when opened, a newer one is refused.
- Concurrency: each epoch row carries a version; a change to an epoch is
  committed only if the epoch's version is still the one this store read
  (else "epoch X was changed by … at …; reload").  Different epochs lock
  different rows and never wait on each other.  Every change is one
  transaction: a connection lost in the middle leaves nothing of it.
- A role with SELECT rights only opens and reads a site; a write says
  "read-only" in one line.

psycopg2 is the driver: Debian ships it as ``python3-psycopg2`` and QGIS's
Windows installers bundle it, and the engine and the command line need it
without a running QGIS (the provider connection API does not).
"""
import contextlib
import functools
import getpass
import re
import socket
from datetime import datetime, timezone
from urllib.parse import parse_qsl, quote, urlsplit

from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

from .site_names import (QGIS_CONNECTION, SITE_KEY, is_postgres_name, keyword_values,  # noqa: F401
                         masked, quoted, site_key, with_site)
from .site_store import _SCHEMA, SiteError, SqlSiteStore

REGISTRY = "public.rockphoto_sites"
#: seconds to wait for a server that does not answer (the dock lists sites in the UI thread)
CONNECT_TIMEOUT_S = 10
#: tables whose ``INSERT OR REPLACE`` replaces on this key
_UPSERT_KEYS = {"rockphoto_site": ("key",), "rockphoto_cameras": ("name",),
                "rockphoto_control": ("target",)}
#: tables whose ``id`` an INSERT returns (``cursor.lastrowid``)
_ID_TABLES = {"rockphoto_site", "rockphoto_cameras", "rockphoto_control", "rockphoto_epochs",
              "rockphoto_photos", "rockphoto_observations", "rockphoto_scalebars",
              "rockphoto_runs"}


#: how a QGIS connection becomes a libpq connection string (set by the plugin's
#: GUI, which alone can read QGIS's settings and authentication configurations)
_connection_resolver = None
#: the surveyor's local folder of a site's photos (set by the plugin's GUI)
_photo_root_resolver = None


def set_connection_resolver(resolve):
    """``resolve(connection name)`` -> libpq connection string (keywords,
    with the user and password of the connection's authentication
    configuration); None: QGIS connections cannot be used (the command line)."""
    global _connection_resolver
    _connection_resolver = resolve


def set_photo_root_resolver(resolve):
    """``resolve(site name)`` -> the local folder of the site's photos, or ''
    for the site's own photo root; None: always the site's own."""
    global _photo_root_resolver
    _photo_root_resolver = resolve


def _qgis_connection_dsn(connection, name):
    if _connection_resolver is None:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the QGIS connection '{value}' is known only inside QGIS; "
                                "name the site with postgresql://… or service=… here"),
                                value=connection), path=masked(name), field="qgis-connection")
    return _connection_resolver(connection)


def parse_site_name(name):
    """(libpq connection string, site key, {other options}) of a site name."""
    name = str(name).strip()
    if name.startswith(("postgresql://", "postgres://")):
        parts = urlsplit(name)
        query = parse_qsl(parts.query, keep_blank_values=True)
        ours = {k: v for k, v in query if k in ("site", "photo_root")}
        rest = "&".join("%s=%s" % (k, quote(v, safe="")) for k, v in query
                        if k not in ("site", "photo_root"))
        dsn = "%s://%s%s%s" % (parts.scheme, parts.netloc, parts.path,
                               "?" + rest if rest else "")
    else:
        words = keyword_values(name)
        ours = {k: v for k, v in words.items() if k in ("site", "photo_root")}
        if QGIS_CONNECTION in words:
            dsn = _qgis_connection_dsn(words[QGIS_CONNECTION], name)
        else:
            dsn = " ".join("%s=%s" % (k, quoted(v)) for k, v in words.items()
                           if k not in ("site", "photo_root"))
    site = ours.get("site", "")
    if not SITE_KEY.match(site):
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "a PostgreSQL site name needs site=KEY (letters, digits, _ or -, "
                                "at most 40)")), path=masked(name), field="site")
    return dsn, site, ours


def _pg_ddl(sqlite_ddl):
    """The GeoPackage site's DDL for PostgreSQL: identity keys, double
    precision for REAL (PostgreSQL's REAL is 4 bytes), byte-order text
    (the same sort order as SQLite's)."""
    ddl = sqlite_ddl.replace("INTEGER PRIMARY KEY AUTOINCREMENT",
                             "BIGINT GENERATED BY DEFAULT AS IDENTITY PRIMARY KEY")
    ddl = re.sub(r"\bREAL\b", "DOUBLE PRECISION", ddl)
    ddl = re.sub(r"\bINTEGER\b", "BIGINT", ddl)
    return re.sub(r"\bTEXT\b", 'TEXT COLLATE "C"', ddl)


#: forward-only schema migrations of a site's schema: version -> SQL
MIGRATIONS = {
    1: _pg_ddl(_SCHEMA),
    2: "ALTER TABLE rockphoto_epochs ADD COLUMN version BIGINT NOT NULL DEFAULT 0, "
       "ADD COLUMN changed_by TEXT NOT NULL DEFAULT '', "
       "ADD COLUMN changed_at TEXT NOT NULL DEFAULT ''",
}
PG_SCHEMA_VERSION = max(MIGRATIONS)


def _now():
    return datetime.now(timezone.utc).replace(microsecond=0).isoformat()


def _first_line(exc):
    """psycopg2's message (and its DETAIL) on one line."""
    text = " ".join(x.strip() for x in str(exc).strip().splitlines() if x.strip())
    return text or type(exc).__name__


class _IntegrityError(Exception):
    """A constraint violation, on one line (the store names it)."""


class _Cursor:
    def __init__(self, cur, lastrowid=None):
        self._cur, self.lastrowid = cur, lastrowid
        self.description = cur.description

    def fetchone(self):
        return self._cur.fetchone()

    def fetchall(self):
        return self._cur.fetchall()

    def __iter__(self):
        return iter(self._cur.fetchall())


class _PgConnection:
    """The part of sqlite3's connection the SQL store uses, on psycopg2:
    ``?`` parameters, ``INSERT OR REPLACE``/``OR IGNORE``, ``lastrowid``,
    NULL dates first; psycopg2's errors as the store's."""

    def __init__(self, conn, label):
        self.conn, self.label = conn, label
        self.read_only = False
        self.wrote = False
        self.before_write = None        # called before each write statement
        self._columns = {}

    def _translate(self, sql):
        sql = sql.replace("%", "%%").replace("?", "%s")
        sql = sql.replace("ORDER BY date, id", "ORDER BY date NULLS FIRST, id")
        m = re.match(r"\s*INSERT OR (REPLACE|IGNORE) INTO (\w+)", sql)
        if m:
            sql = "INSERT INTO %s%s" % (m.group(2), sql[m.end():])
            if m.group(1) == "IGNORE":
                sql += " ON CONFLICT DO NOTHING"
            else:
                key = _UPSERT_KEYS[m.group(2)]
                cols = [c for c in self._table_columns(m.group(2)) if c not in key]
                sql += " ON CONFLICT (%s) DO UPDATE SET %s" % (
                    ", ".join(key), ", ".join("%s = EXCLUDED.%s" % (c, c) for c in cols))
        return sql

    def _table_columns(self, table):
        if table not in self._columns:
            cur = self.conn.cursor()
            cur.execute("SELECT column_name FROM information_schema.columns WHERE "
                        "table_schema = current_schema() AND table_name = %s "
                        "ORDER BY ordinal_position", (table,))
            self._columns[table] = [r[0] for r in cur.fetchall()]
        return self._columns[table]

    def _is_write(self, sql):
        return bool(re.match(r"\s*(INSERT|UPDATE|DELETE|CREATE|DROP|ALTER)\b", sql, re.I))

    @contextlib.contextmanager
    def _errors(self):
        import psycopg2
        from psycopg2 import errors
        try:
            yield
        except errors.InsufficientPrivilege:
            raise self.read_only_error() from None
        except psycopg2.IntegrityError as exc:
            raise _IntegrityError(_first_line(exc)) from None
        except (psycopg2.OperationalError, psycopg2.InterfaceError) as exc:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the connection to the database was lost ({msg}); nothing "
                                    "of the unfinished change was saved"),
                                    msg=_first_line(exc)), path=self.label) from None
        except psycopg2.Error as exc:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the database refused the request: {msg}"),
                                    msg=_first_line(exc)), path=self.label) from None

    def read_only_error(self):
        return SiteError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "read-only: this database role may read the site but not "
                                 "change it; nothing was changed")), path=self.label)

    def _check_write(self, sql):
        if self._is_write(sql):
            if self.read_only:
                raise self.read_only_error()
            self.wrote = True
            if self.before_write is not None:
                self.before_write()

    def execute(self, sql, args=()):
        self._check_write(sql)
        pg = self._translate(sql)
        m = re.match(r"\s*INSERT INTO (\w+)", pg)
        returning = bool(m and m.group(1) in _ID_TABLES and "RETURNING" not in pg)
        if returning:
            pg += " RETURNING id"
        with self._errors():
            cur = self.conn.cursor()
            cur.execute(pg, tuple(args))
            lastrowid = cur.fetchone()[0] if returning else None
        return _Cursor(cur, lastrowid)

    def executemany(self, sql, rows):
        from psycopg2.extras import execute_batch
        self._check_write(sql)
        with self._errors():
            cur = self.conn.cursor()
            execute_batch(cur, self._translate(sql), [tuple(r) for r in rows], page_size=500)
        return _Cursor(cur)

    def close(self):
        self.conn.close()


def _register_numpy():
    """psycopg2 adapts numpy's integers and floats as numbers."""
    import numpy as np
    from psycopg2.extensions import AsIs, Float, register_adapter
    for t in (np.int8, np.int16, np.int32, np.int64, np.uint8, np.uint16, np.uint32,
              np.uint64, np.bool_):
        register_adapter(t, lambda v: AsIs(int(v)))
    register_adapter(np.float32, lambda v: Float(float(v)))


def _connect(dsn, label):
    try:
        import psycopg2
    except ImportError:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "PostgreSQL sites need psycopg2 (Debian: python3-psycopg2)")),
                        path=label) from None
    _register_numpy()
    try:
        extra = {} if "connect_timeout" in dsn else {"connect_timeout": CONNECT_TIMEOUT_S}
        conn = psycopg2.connect(dsn, application_name="rockphoto %s@%s" % (
            getpass.getuser(), socket.gethostname()), **extra)
    except psycopg2.Error as exc:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "cannot connect to the database: {msg}"),
                                msg=masked(_first_line(exc))), path=label) from None
    conn.autocommit = True
    return conn


def _schema(site):
    return "site_" + site.lower()


def _registry_exists(cur):
    cur.execute("SELECT to_regclass(%s)", (REGISTRY,))
    return cur.fetchone()[0] is not None


def list_sites(name):
    """[(site key, site name)] of the database a site name (or a URL
    without site=) points to."""
    label = masked(name)
    dsn = parse_site_name(name if site_key(name) else with_site(name, "_"))[0]
    conn = _connect(dsn, label)
    try:
        cur = conn.cursor()
        if not _registry_exists(cur):
            return []
        cur.execute("SELECT site, name FROM %s ORDER BY site" % REGISTRY)
        return cur.fetchall()
    finally:
        conn.close()


@contextlib.contextmanager
def _admin_transaction(name):
    """(cursor, site key, masked name) on the database of the site ``name``,
    in one transaction: committed when the block ends, rolled back when it
    raises; the connection closed after either."""
    dsn, site, _ = parse_site_name(name)
    label = masked(name)
    conn = _PgConnection(_connect(dsn, label), label)
    try:
        with conn._errors():
            cur = conn.conn.cursor()
            cur.execute("BEGIN")
            try:
                yield cur, site, label
                cur.execute("COMMIT")
            except BaseException:
                cur.execute("ROLLBACK")
                raise
    finally:
        conn.close()


def drop_site(name):
    """Remove a site (its schema and its line in the registry) from the database."""
    with _admin_transaction(name) as (cur, site, _label):
        cur.execute('DROP SCHEMA IF EXISTS "%s" CASCADE' % _schema(site))
        cur.execute("DELETE FROM %s WHERE site = %%s" % REGISTRY, (site,))


def _migrate(cur, schema, current, upto=PG_SCHEMA_VERSION):
    """Run the migrations after ``current`` up to ``upto`` (inside the
    caller's transaction)."""
    cur.execute('SET LOCAL search_path TO "%s", public' % schema)
    for version in sorted(v for v in MIGRATIONS if current < v <= upto):
        for statement in MIGRATIONS[version].split(";"):
            if statement.strip():
                cur.execute(statement)
    if current:
        cur.execute("UPDATE rockphoto_site SET value = %s WHERE key = 'schema_version'",
                    (str(PG_SCHEMA_VERSION),))


def create_schema(name, title, crs="", upto=PG_SCHEMA_VERSION):
    """Make a new, empty site's schema in the database (one transaction;
    refused if the key is taken); ``upto`` stops the migrations early (for
    tests of upgrading an older site)."""
    with _admin_transaction(name) as (cur, site, label):
        cur.execute("CREATE TABLE IF NOT EXISTS %s (site TEXT PRIMARY KEY, "
                    "schema_name TEXT NOT NULL UNIQUE, name TEXT NOT NULL, "
                    "created TEXT NOT NULL)" % REGISTRY)
        cur.execute("SELECT 1 FROM %s WHERE site = %%s" % REGISTRY, (site,))
        if cur.fetchone() is not None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the database holds a site '{site}' already; "
                                    "open it or choose another key"),
                                    site=site), path=label, field="site")
        schema = _schema(site)
        cur.execute('CREATE SCHEMA "%s"' % schema)
        cur.execute("INSERT INTO %s VALUES (%%s, %%s, %%s, %%s)" % REGISTRY,
                    (site, schema, title, _now()))
        _migrate(cur, schema, 0, upto)
        cur.executemany("INSERT INTO rockphoto_site (key, value) VALUES (%s, %s)",
                        [("schema_version", str(upto)), ("name", title),
                         ("crs", crs or ""), ("created", _now())])


class PostgisSiteStore(SqlSiteStore):
    """A site kept in a schema of a PostgreSQL/PostGIS database."""

    _integrity_errors = (_IntegrityError,)
    _begin_sql = "BEGIN"

    def __init__(self, label, connection, site, photo_root=""):
        super().__init__(label, connection, read_only=connection.read_only)
        self.path = label               # the masked site name, for messages
        self.site = site
        self.schema = _schema(site)
        self.photo_root = photo_root
        self._seen = {}                 # epoch id -> version this store read
        self._tx_epochs = set()         # epochs looked up in this transaction
        self._tx_claimed = {}           # of those, locked for this change: new version
        connection.before_write = self._claim_epochs

    # --- opening ------------------------------------------------------------------------
    @classmethod
    def create(cls, name, title, crs=""):
        """A new, empty site in the database (refused if the key is taken)."""
        create_schema(name, title, crs)
        return cls.open(name)

    @classmethod
    def open(cls, name, photo_root=None):
        dsn, site, opts = parse_site_name(name)
        label = masked(name)
        conn = _PgConnection(_connect(dsn, label), label)
        try:
            with conn._errors():
                cur = conn.conn.cursor()
                if not _registry_exists(cur):
                    raise SiteError(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "this database holds no rockphoto site")),
                                    path=label)
                cur.execute("SELECT schema_name FROM %s WHERE site = %%s" % REGISTRY, (site,))
                row = cur.fetchone()
                if row is None:
                    cur.execute("SELECT site FROM %s ORDER BY site" % REGISTRY)
                    raise SiteError(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "no site '{site}' in this database (it holds: "
                                            "{value})"),
                                            site=site, value=", ".join(
                                                r[0] for r in cur.fetchall()) or "-"),
                                    path=label, field="site")
                schema = row[0]
                cur.execute('SET search_path TO "%s", public' % schema)
                cur.execute("SELECT value FROM rockphoto_site WHERE key = 'schema_version'")
                version = int(cur.fetchone()[0])
                if version > PG_SCHEMA_VERSION:
                    raise SiteError(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "made by a newer rockphoto (site schema {version}, "
                                            "this one reads up to {SCHEMA_VERSION})"),
                                            version=version,
                                            SCHEMA_VERSION=PG_SCHEMA_VERSION), path=label)
                cur.execute("SELECT has_table_privilege('rockphoto_observations', 'INSERT')")
                conn.read_only = not cur.fetchone()[0]
                if version < PG_SCHEMA_VERSION:
                    if conn.read_only:
                        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                                "EngineMessages",
                                                "read-only: the site's schema {version} needs "
                                                "an upgrade to {SCHEMA_VERSION}, which this "
                                                "role may not do"),
                                                version=version,
                                                SCHEMA_VERSION=PG_SCHEMA_VERSION), path=label)
                    cur.execute("BEGIN")
                    try:
                        cur.execute("SELECT pg_advisory_xact_lock(hashtext(%s))", (schema,))
                        cur.execute("SELECT value FROM rockphoto_site WHERE key = "
                                    "'schema_version'")
                        now = int(cur.fetchone()[0])
                        if now < PG_SCHEMA_VERSION:
                            _migrate(cur, schema, now)
                        cur.execute("COMMIT")
                    except BaseException:
                        cur.execute("ROLLBACK")
                        raise
                    cur.execute('SET search_path TO "%s", public' % schema)
        except BaseException:
            conn.close()
            raise
        if photo_root is None:
            photo_root = opts.get("photo_root", "")
        if not photo_root and _photo_root_resolver is not None:
            photo_root = _photo_root_resolver(label) or ""
        store = cls(label, conn, site, photo_root)
        if not store.photo_root:
            store.photo_root = store.info().get("photo_root", "")
        return store

    def close(self):
        if self._db is not None:
            with contextlib.suppress(Exception):
                self._db.close()
            self._db = None

    # --- photos: relative to the surveyor's copy of the shared photo folder -------------
    def _photo_folder(self):
        return self.photo_root

    # --- transactions and the epochs' versions ------------------------------------------
    def reload(self):
        """Forget the epoch versions read so far (after a conflict: the next
        reads see the other writer's change)."""
        self._seen.clear()

    def _epoch_id(self, name):
        r = self._db.execute("SELECT id, version FROM rockphoto_epochs WHERE name = ?",
                             (name,)).fetchone()
        if r is None:
            return super()._epoch_id(name)          # names the missing epoch
        self._seen.setdefault(r[0], r[1])
        if self._depth:
            self._tx_epochs.add(r[0])
        return r[0]

    @contextlib.contextmanager
    def transaction(self):
        """All or nothing; at the outer end the epochs this transaction
        changed are checked against the versions this store read and get a
        new version.  A nested call is a savepoint: when it raises, its part
        alone is undone (its epoch claims and row locks too) and the outer
        transaction may go on."""
        savepoint = None
        if self._depth == 0:
            self._db.wrote = False
            self._tx_epochs, self._tx_claimed = set(), {}
            self._db.execute(self._begin_sql)
        else:
            savepoint = ("rockphoto_%d" % self._depth, set(self._tx_epochs),
                         dict(self._tx_claimed))
            self._db.execute("SAVEPOINT " + savepoint[0])
        self._depth += 1
        try:
            yield self
        except BaseException:
            self._depth -= 1
            if savepoint is not None:
                with contextlib.suppress(Exception):
                    self._db.conn.cursor().execute("ROLLBACK TO SAVEPOINT " + savepoint[0])
                self._tx_epochs, self._tx_claimed = savepoint[1], savepoint[2]
            elif self._depth == 0:
                with contextlib.suppress(Exception):
                    self._db.conn.cursor().execute("ROLLBACK")
                self._tx_epochs, self._tx_claimed = set(), {}
            raise
        self._depth -= 1
        if savepoint is not None:
            self._db.execute("RELEASE SAVEPOINT " + savepoint[0])
        elif self._depth == 0:
            self._db.execute("COMMIT")
            self._seen.update((k, v) for k, v in self._tx_claimed.items() if v is not None)
            self._tx_epochs, self._tx_claimed = set(), {}

    def _claim_epochs(self):
        """Before a write: lock the rows of the epochs this transaction looked
        up (FOR NO KEY UPDATE, held to the end of the transaction: a writer of
        the same epoch waits, other epochs and the foreign keys of this
        epoch's rows do not), refuse when another writer changed one since
        this store read it, else count a new version."""
        ids = sorted(self._tx_epochs - set(self._tx_claimed))
        if not ids or not self._depth:
            return
        self._tx_claimed.update((i, None) for i in ids)     # (no recursion below)
        rows = self._db.execute(
            "SELECT id, name, version, changed_by, changed_at FROM rockphoto_epochs WHERE "
            "id = ANY(?) ORDER BY id FOR NO KEY UPDATE", (ids,)).fetchall()
        for eid, name, version, by, at in rows:
            if version != self._seen.get(eid, version):
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "epoch '{epoch}' was changed by {user} at {time}; "
                                        "reload the site and do it again (nothing of this "
                                        "change was saved)"),
                                        epoch=name, user=by or "?", time=at or "?"),
                                path=self.path, field="epoch")
        who = "%s (%s@%s)" % (self._db.execute("SELECT session_user").fetchone()[0],
                              getpass.getuser(), socket.gethostname())
        at = _now()
        for eid, _name, version, _by, _at in rows:
            self._db.execute("UPDATE rockphoto_epochs SET version = version + 1, "
                             "changed_by = ?, changed_at = ? WHERE id = ?", (who, at, eid))
            self._tx_claimed[eid] = version + 1

    def epoch_version(self, name):
        """(version, changed_by, changed_at) of an epoch, as stored now."""
        return tuple(self._db.execute("SELECT version, changed_by, changed_at FROM "
                                      "rockphoto_epochs WHERE name = ?", (name,)).fetchone())

    def _after_copy(self, tables):
        """After rows were copied with their ids: the identity columns go on
        after the largest id."""
        for table in tables:
            if table in _ID_TABLES:
                self._db.execute("SELECT setval(pg_get_serial_sequence(?, 'id'), "
                                 "GREATEST((SELECT MAX(id) FROM %s), 1), "
                                 "(SELECT MAX(id) FROM %s) IS NOT NULL)" % (table, table),
                                 (table,))

    # --- map layers ---------------------------------------------------------------------
    def write_map_layers(self, layers):
        """The monitoring layers as PostGIS tables in the site's schema (see
        :mod:`app.postgis_layers`), in one transaction."""
        from .postgis_layers import write_layers_into

        with self.transaction():
            write_layers_into(self._db, self.schema, layers)


#: the store's changes that concern one epoch: each runs in one transaction so
#: that the epochs it looks up are the ones whose versions it claims
EPOCH_WRITES = ("update_epoch", "delete_epoch", "add_photo", "set_photo_camera",
                "delete_photo", "set_observation", "set_observations", "delete_observations",
                "delete_observation", "rename_target", "save_adjustment", "rename_targets")


def _in_one_transaction(name):
    base = getattr(SqlSiteStore, name)

    @functools.wraps(base)
    def method(self, *args, **kwargs):
        with self.transaction():
            return base(self, *args, **kwargs)
    return method


for _name in EPOCH_WRITES:
    setattr(PostgisSiteStore, _name, _in_one_transaction(_name))
