"""How a site is named (issue 19): a GeoPackage path, or a PostgreSQL URL
``postgresql://user@host:port/db?site=KEY`` (``…?service=NAME&site=KEY``, or
libpq keywords ``service=NAME site=KEY``), or, inside QGIS, a connection
saved in QGIS (Browser › PostgreSQL) ``qgis-connection='NAME' site=KEY``:
the connection's host, database and user, or its authentication
configuration, are looked up when the site is opened, so the name holds no
password.  Standard library only, so the command line can tell the kinds
apart without loading the stores."""
import os
import re
from urllib.parse import parse_qsl, urlsplit

#: the keyword of a site in a PostgreSQL connection saved in QGIS
QGIS_CONNECTION = "qgis-connection"
#: a site's key in a database: letters, digits, _ or -, at most 40
SITE_KEY = re.compile(r"^[A-Za-z0-9_-]{1,40}$")


def is_postgres_name(name):
    """True for a PostgreSQL site name (URL, libpq keywords or a QGIS connection)."""
    name = name if isinstance(name, str) else os.fspath(name)
    return name.startswith(("postgresql://", "postgres://")) or bool(
        re.match(r"^\s*(service|dbname|host|%s)=" % QGIS_CONNECTION, name))


def masked(name):
    """The site name with any password replaced by ``***``."""
    name = re.sub(r"(password=)[^&\s]*", r"\1***", str(name), flags=re.I)
    return re.sub(r"(://[^:/@?]*):[^@/?]*@", r"\1:***@", name)


def quoted(value):
    """A libpq keyword value, quoted when it holds spaces, quotes or backslashes."""
    value = str(value)
    if value and not re.search(r"[\s'\\]", value):
        return value
    return "'%s'" % value.replace("\\", "\\\\").replace("'", "\\'")


def keyword_values(name):
    """{keyword: value} of a libpq keyword name (``key=value key='a b'``)."""
    return {k: re.sub(r"\\(.)", r"\1", v[1:-1]) if v.startswith("'") else v
            for k, v in re.findall(r"([\w-]+)=('(?:[^'\\]|\\.)*'|\S*)", str(name))}


def qgis_connection_site(connection, site=None):
    """The name of site ``site`` (or, without it, of the database) in the
    PostgreSQL connection saved in QGIS as ``connection``."""
    name = "%s=%s" % (QGIS_CONNECTION, quoted(connection))
    return name + (" site=%s" % site if site else "")


def qgis_connection_of(name):
    """The QGIS connection a site name refers to, or None."""
    if not str(name).lstrip().startswith(QGIS_CONNECTION + "="):
        return None
    return keyword_values(name).get(QGIS_CONNECTION)


def with_site(name, site):
    """The database's name ``name`` (a site name without ``site=``) naming site ``site``."""
    name = str(name).strip()
    if name.startswith(("postgresql://", "postgres://")):
        return name + ("&" if "?" in name else "?") + "site=" + site
    return name + " site=" + site


def site_key(name):
    """The site key of a PostgreSQL site name ('' when it has none)."""
    name = str(name).strip()
    if name.startswith(("postgresql://", "postgres://")):
        return dict(parse_qsl(urlsplit(name).query)).get("site", "")
    return keyword_values(name).get("site", "")


def site_key_from(text):
    """A site key proposed from a name (a file name, a site's title): the
    letters, digits, _ and - of it, others as _, at most 40 ('' if none)."""
    key = re.sub(r"[^A-Za-z0-9_-]+", "_", str(text)).strip("_")[:40]
    return key
