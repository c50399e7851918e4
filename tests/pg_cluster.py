"""A private PostgreSQL 15 + PostGIS 3 cluster for the tests (issue 19).

``initdb`` refuses to run as root, so when the tests run as root the cluster
belongs to the ``postgres`` OS user (``runuser -u postgres``), in a temporary
folder that user can read (mode 755).  The server listens only on a unix
socket in that folder (``listen_addresses=''``), with ``fsync=off``.  A
template database with the postgis extension is made once; each test gets a
fresh database copied from it.  Where PostgreSQL is absent the tests that
need it are skipped with the reason.
"""
import os
import shutil
import subprocess
import tempfile

import pytest

PG_BIN = "/usr/lib/postgresql/15/bin"
TEMPLATE = "rockphoto_template"


def _missing():
    if not os.path.isfile(os.path.join(PG_BIN, "initdb")):
        return "PostgreSQL 15 is not installed (Debian package postgresql-15)"
    if not os.path.isdir("/usr/share/postgresql/15/extension") or not any(
            n.startswith("postgis") for n in os.listdir("/usr/share/postgresql/15/extension")):
        return "PostGIS is not installed (Debian package postgresql-15-postgis-3)"
    try:
        import psycopg2  # noqa: F401
    except ImportError:
        return "psycopg2 is not installed (Debian package python3-psycopg2)"
    if os.geteuid() == 0 and shutil.which("runuser") is None:
        return "running as root without runuser"
    return None


class Cluster:
    """A running private cluster: ``url(db)`` names a database in it."""

    def __init__(self, folder, port, superuser):
        self.folder, self.port, self.superuser = folder, port, superuser
        self.socket = folder
        self._n = 0

    def dsn(self, db="postgres", user=None):
        return "host=%s port=%d dbname=%s user=%s" % (self.socket, self.port, db,
                                                      user or self.superuser)

    def url(self, db, site=None, user=None):
        from urllib.parse import quote
        url = "postgresql://%s@/%s?host=%s&port=%d" % (user or self.superuser, db,
                                                      quote(self.socket, safe=""), self.port)
        return url + ("&site=%s" % site if site else "")

    def connect(self, db="postgres", user=None):
        import psycopg2
        conn = psycopg2.connect(self.dsn(db, user))
        conn.autocommit = True
        return conn

    def new_database(self):
        self._n += 1
        name = "test_%d_%d" % (os.getpid(), self._n)
        conn = self.connect()
        try:
            conn.cursor().execute('CREATE DATABASE "%s" TEMPLATE %s' % (name, TEMPLATE))
        finally:
            conn.close()
        return name


def _as_owner(cmd):
    return (["runuser", "-u", "postgres", "--"] + cmd) if os.geteuid() == 0 else cmd


def start_cluster(folder):
    """initdb + start + the postgis template in ``folder`` (mode 755)."""
    import getpass
    os.chmod(folder, 0o755)
    data = os.path.join(folder, "data")
    os.mkdir(data)
    os.chmod(data, 0o700)
    if os.geteuid() == 0:
        shutil.chown(data, "postgres", "postgres")
        shutil.chown(folder, "postgres", "postgres")
        superuser = "postgres"
    else:
        superuser = getpass.getuser()
    env = dict(os.environ, LC_ALL="C.UTF-8", LANG="C.UTF-8")
    subprocess.run(_as_owner([os.path.join(PG_BIN, "initdb"), "-D", data, "-A", "trust",
                              "-U", superuser, "-E", "UTF8", "--no-sync"]),
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    port = 50000 + os.getpid() % 10000
    opts = "-k %s -p %d -c listen_addresses='' -c fsync=off" % (folder, port)
    subprocess.run(_as_owner([os.path.join(PG_BIN, "pg_ctl"), "-D", data, "-o", opts, "-l",
                              os.path.join(folder, "log"), "-w", "start"]),
                   check=True, stdout=subprocess.DEVNULL, env=env)
    cluster = Cluster(folder, port, superuser)
    conn = cluster.connect()
    try:
        cur = conn.cursor()
        cur.execute("CREATE DATABASE %s" % TEMPLATE)
    finally:
        conn.close()
    conn = cluster.connect(TEMPLATE)
    try:
        conn.cursor().execute("CREATE EXTENSION postgis")
    finally:
        conn.close()
    return cluster


def stop_cluster(cluster):
    subprocess.run(_as_owner([os.path.join(PG_BIN, "pg_ctl"), "-D",
                              os.path.join(cluster.folder, "data"), "-m", "immediate", "-w",
                              "stop"]), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


@pytest.fixture(scope="session")
def pg_cluster():
    reason = _missing()
    if reason:
        pytest.skip(reason)
    folder = tempfile.mkdtemp(prefix="rockphoto_pg_")
    home = tempfile.mkdtemp(prefix="rockphoto_pg_home_")
    saved = {k: os.environ.get(k) for k in ("HOME", "XDG_CONFIG_HOME", "XDG_DATA_HOME",
                                            "XDG_CACHE_HOME", "PGSERVICEFILE", "PGPASSFILE")}
    os.environ.update(HOME=home, XDG_CONFIG_HOME=os.path.join(home, ".config"),
                      XDG_DATA_HOME=os.path.join(home, ".local", "share"),
                      XDG_CACHE_HOME=os.path.join(home, ".cache"),
                      PGSERVICEFILE=os.path.join(home, ".pg_service.conf"),
                      PGPASSFILE=os.path.join(home, ".pgpass"))
    cluster = start_cluster(folder)
    try:
        yield cluster
    finally:
        stop_cluster(cluster)
        shutil.rmtree(folder, ignore_errors=True)
        shutil.rmtree(home, ignore_errors=True)
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@pytest.fixture
def pg_database(pg_cluster):
    """The name of a fresh database (postgis installed) in the private cluster."""
    name = pg_cluster.new_database()
    yield name
    conn = pg_cluster.connect()
    try:
        conn.cursor().execute('DROP DATABASE IF EXISTS "%s" WITH (FORCE)' % name)
    finally:
        conn.close()
