"""``copy-site``: copy a whole site into a new one, a GeoPackage into a shared
PostgreSQL/PostGIS database or back (issue 19)."""
from rockphoto_plugin.app.postgis_store import masked
from rockphoto_plugin.app.site_copy import copy_site_to
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def add_parser(sub):
    p = sub.add_parser("copy-site", help="copy a site (GeoPackage <-> PostgreSQL)",
                       description="Copies everything of a site (cameras, epochs, photos, "
                                   "observations, scale bars, control, adjustment runs with "
                                   "their coordinates, covariances, orientations and "
                                   "residuals) into a new site, in one transaction.  A site is "
                                   "a GeoPackage path or postgresql://user@host:port/db?site=KEY "
                                   "(or postgresql:///?service=NAME&site=KEY); passwords come "
                                   "from ~/.pgpass or pg_service.conf.")
    p.add_argument("source", help="the site to copy")
    p.add_argument("destination", help="the new site (refused if it exists)")
    p.add_argument("--name", help="the new site's name (default: the source's)")
    p.set_defaults(func=run)


def run(args):
    counts = copy_site_to(args.source, args.destination, args.name)
    print(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                    "copied {n} rows into {site} ({tables})"),
                  n=sum(counts.values()), site=masked(args.destination),
                  tables=", ".join("%s %d" % (t.replace("rockphoto_", ""), n)
                                   for t, n in counts.items())))
    return 0
