"""How a site is named (issue 19): a GeoPackage path, or a PostgreSQL URL
``postgresql://user@host:port/db?site=KEY`` (``…?service=NAME&site=KEY``, or
libpq keywords ``service=NAME site=KEY``).  Standard library only, so the
command line can tell the two apart without loading the stores."""
import os
import re


def is_postgres_name(name):
    """True for a PostgreSQL site name (URL or libpq keywords)."""
    name = name if isinstance(name, str) else os.fspath(name)
    return name.startswith(("postgresql://", "postgres://")) or bool(
        re.match(r"^\s*(service|dbname|host)=", name))


def masked(name):
    """The site name with any password replaced by ``***``."""
    name = re.sub(r"(password=)[^&\s]*", r"\1***", str(name), flags=re.I)
    return re.sub(r"(://[^:/@?]*):[^@/?]*@", r"\1:***@", name)
