"""Each surveyor's local folder of a shared site's photos (issue 19): a
setting in ``QgsSettings`` (``rockphoto/photo_roots``, one entry per site
name) that maps the site's photo root to where this computer sees the shared
photos (another drive letter, another mount point)."""
import json

from qgis.core import QgsSettings

KEY = "rockphoto/photo_roots"


def _all():
    try:
        value = json.loads(QgsSettings().value(KEY, "{}") or "{}")
    except (TypeError, ValueError):
        return {}
    return value if isinstance(value, dict) else {}


def local_photo_root(site_name):
    """The local folder set for the site ('' when none is set)."""
    return str(_all().get(str(site_name), ""))


def set_local_photo_root(site_name, folder):
    """Set (or, with '', clear) the site's local photo folder."""
    roots = _all()
    if folder:
        roots[str(site_name)] = str(folder)
    else:
        roots.pop(str(site_name), None)
    QgsSettings().setValue(KEY, json.dumps(roots, ensure_ascii=False, sort_keys=True))
