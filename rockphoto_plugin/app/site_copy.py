"""Copy a whole site from one store to another (issue 19): a GeoPackage site
into PostGIS and back, without loss.

Every table of the site is copied row by row with its ids (so runs keep
their numbers), in one transaction of the destination; photos' paths are
made absolute from the source's photo folder and stored as the destination
stores them (relative to its own folder or photo root when inside it).  The
destination must be a new, empty site.  Map layers are not copied: they are
built from the site's content (``monitoring``) wherever it lives.
"""
from dataclasses import dataclass, field
from typing import Dict, Optional

from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

from .site_store import Photo, SiteError, create_site, open_site

#: the site's tables, parents first
TABLES = ("rockphoto_site", "rockphoto_cameras", "rockphoto_epochs", "rockphoto_photos",
          "rockphoto_observations", "rockphoto_scalebars", "rockphoto_control",
          "rockphoto_runs", "rockphoto_result_points", "rockphoto_result_photos",
          "rockphoto_result_cameras", "rockphoto_result_residuals")
#: kept by each store itself
_OWN_KEYS = {"schema_version"}


def _columns(store, table):
    return [d[0] for d in store._db.execute("SELECT * FROM %s WHERE 1 = 0" % table).description]


def copy_site(src, dst, feedback=None, photo_root=None):
    """Copy everything of the open site ``src`` into the open, empty site
    ``dst`` (one transaction); returns {table: rows copied}.  ``feedback``
    (``progress``/``is_canceled``) hears of each table and may cancel
    (:class:`app.jobs.Cancelled`, nothing kept); ``photo_root``, when given,
    becomes the destination's photo root (its photos' paths relative to it)."""
    from .jobs import Cancelled, NoFeedback
    feedback = feedback or NoFeedback()
    if dst.epochs() or dst.cameras() or dst.control() or dst.scalebars():
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the destination site is not empty; copy into a new site")),
                        path=dst.path)
    counts = {}
    with dst.transaction():
        if photo_root is not None:
            dst.photo_root = photo_root
        for k, table in enumerate(TABLES):
            if feedback.is_canceled():
                raise Cancelled("cancelled by the user")
            feedback.progress(k / len(TABLES), table)
            src_cols = _columns(src, table)
            cols = [c for c in _columns(dst, table) if c in src_cols
                    and not (table == "rockphoto_site" and c == "id")]
            rows = src._rows("SELECT %s FROM %s" % (", ".join(cols), table))
            if table == "rockphoto_site":
                dst._db.executemany("DELETE FROM rockphoto_site WHERE key = ?",
                                    [(r["key"],) for r in rows if r["key"] not in _OWN_KEYS])
                rows = [r for r in rows if r["key"] not in _OWN_KEYS]
            elif table == "rockphoto_photos":
                for r in rows:
                    full = src.photo_path(Photo("", r["name"], r["camera"], r["path"]))
                    r["path"] = dst._stored_path(full)
            dst._db.executemany("INSERT INTO %s (%s) VALUES (%s)" % (
                table, ", ".join(cols), ", ".join("?" * len(cols))),
                [tuple(r[c] for c in cols) for r in rows])
            counts[table] = len(rows)
        if photo_root is not None:
            dst.set_info("photo_root", photo_root)
        if feedback.is_canceled():
            raise Cancelled("cancelled by the user")
        reset = getattr(dst, "_after_copy", None)
        if reset is not None:
            reset(TABLES)
    return counts


def copy_site_to(source, destination, name=None, feedback=None, photo_root=None):
    """Copy the site named ``source`` into a new site named ``destination``
    (a GeoPackage path or a PostgreSQL URL); returns {table: rows copied}.
    A failed or cancelled copy leaves no destination behind."""
    with open_site(source) as src:
        info = src.info()
        if feedback is not None and feedback.is_canceled():
            from .jobs import Cancelled
            raise Cancelled("cancelled by the user")
        dst = create_site(destination, name or info.get("name", ""), info.get("crs", ""))
        try:
            return copy_site(src, dst, feedback, photo_root)
        except BaseException:
            dst.close()
            _remove_site(destination)
            raise
        finally:
            dst.close()


def _remove_site(name):
    import os

    from .postgis_store import drop_site, is_postgres_name
    if is_postgres_name(name):
        drop_site(name)
    elif os.path.exists(name):
        os.remove(name)


@dataclass
class CopySiteRequest:
    source: str                    # the open site's name
    destination: str               # a new GeoPackage path or PostgreSQL site name
    name: Optional[str] = None     # the new site's name (default: the source's)
    photo_root: Optional[str] = None   # the destination's photo root (None: as it comes)


@dataclass
class CopySiteResult:
    destination: str
    counts: Dict[str, int] = field(default_factory=dict)


def copy_site_job(request, feedback=None):
    """The copy as an app job (progress, cancel): :func:`copy_site_to`."""
    counts = copy_site_to(request.source, request.destination, request.name, feedback,
                          request.photo_root)
    if feedback is not None:
        feedback.progress(1.0, "done")
    return CopySiteResult(request.destination, counts)
