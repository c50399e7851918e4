"""The monitoring map of a site (issue 10), as one job the desktop runs in a
task: compare the epochs' latest runs (:func:`compare_job.compare_epochs`,
seed ch. 5), then write the map and face-view layers into the site file
(:func:`export_job.site_layers`: georeferencing by the total-station file,
displacements, strain, stations).  Nothing is written before the last step,
which is one transaction: a cancelled or failed job leaves the site as it
was.

:func:`target_series` and :func:`triangle_series` read a target's
displacement and a triangle's strain over the epochs back from those layers,
for the time-series windows.
"""
import sqlite3
from dataclasses import dataclass
from typing import List, Optional, Sequence

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.feedback import ProgressPart

from .compare_job import CompareEpochsRequest, CompareEpochsResult, compare_epochs
from .export_job import ExportLayersResult, SiteLayersRequest, site_layers
from .jobs import NoFeedback
from .site_names import is_postgres_name
from .site_store import open_site
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class MonitoringRequest:
    site: str
    reference: str                      # the reference epoch
    epochs: Sequence[str]               # compared with it, oldest first
    stable: object = "auto"             # "auto" or target names
    alpha: float = 0.05
    familywise: str = "holm"
    rules: Optional[str] = None         # rules JSON (None: seed Tables 5.1.1/5.1.2)
    crs: Optional[str] = None           # map CRS (None: the site's; "" : face view only)
    georef: Optional[str] = None        # total-station file of common targets
    ts_xy: str = "auto"                 # X,Y columns: auto (by the CRS), "ne" or "en"
    transform: str = "similarity"       # or "rigid"
    exaggeration: Optional[float] = None
    check: Optional[str] = None         # total-station check points (seed Table 5.2.2)
    ellipses: bool = False              # 95 % error ellipses as a layer
    report: Optional[str] = None        # georef.json (default: beside the site file)


@dataclass
class MonitoringResult:
    site: str
    compare: CompareEpochsResult
    layers: ExportLayersResult
    georeferenced: bool

    @property
    def warnings(self) -> List[str]:
        return list(self.compare.warnings) + list(self.layers.warnings)

    @property
    def messages(self) -> List[str]:
        return list(self.compare.messages) + list(self.layers.messages)


def monitor_epochs(request, feedback=None):
    """Compare, then write the site's monitoring layers (one transaction)."""
    feedback = feedback or NoFeedback()
    if request.georef and request.crs == "":
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "choose the map CRS of the total-station file")), field="crs")
    cmp = compare_epochs(CompareEpochsRequest(
        request.site, request.reference, list(request.epochs), stable=request.stable,
        alpha=request.alpha, familywise=request.familywise, rules=request.rules),
        ProgressPart(feedback, 0.0, 0.5))
    georef = bool(request.georef)
    layers = site_layers(SiteLayersRequest(
        request.site, [request.reference] + list(request.epochs), compare=cmp.report,
        crs=request.crs or None, georef=request.georef, transform=request.transform,
        ts=request.check, ts_xy=request.ts_xy, exaggeration=request.exaggeration,
        ellipses=request.ellipses, report=request.report), ProgressPart(feedback, 0.5, 1.0))
    return MonitoringResult(request.site, cmp, layers, georef)


def _rows(site, layer, where, args, order="epoch_date, epoch_to"):
    if is_postgres_name(site):
        return _pg_rows(site, layer, where, args, order)
    db = sqlite3.connect(site)
    db.row_factory = sqlite3.Row
    try:
        exists = db.execute("SELECT 1 FROM gpkg_contents WHERE table_name = ?",
                            (layer,)).fetchone()
        if not exists:
            return []
        return [dict(r) for r in db.execute('SELECT * FROM "%s" WHERE %s ORDER BY %s'
                                            % (layer, where, order), args)]
    finally:
        db.close()


def _pg_rows(site, layer, where, args, order):
    """The rows of a monitoring layer of a PostGIS site, dates as ISO text
    (as the GeoPackage's)."""
    from .postgis_layers import layer_tables
    with open_site(site) as store:
        if layer not in layer_tables(store):
            return []
        cur = store._db.execute('SELECT * FROM "%s"."%s" WHERE %s ORDER BY %s'
                                % (store.schema, layer, where, order), args)
        cols = [d[0] for d in cur.description]
        rows = [dict(zip(cols, r)) for r in cur.fetchall()]
    for r in rows:
        for k, v in r.items():
            if hasattr(v, "isoformat"):
                r[k] = v.isoformat()
    return rows


def _epoch_dates(site):
    with open_site(site) as store:
        return {e.name: e.date for e in store.epochs()}


def target_series(site, target, face=False):
    """A target's displacement from the reference per epoch, oldest first:
    dicts with epoch, date, reference, reference_date, d_mm, sigma_mm,
    mdd_mm (the MDD of the decision: family-wise when the targets were tested
    as a family), mdd_single_mm (one target tested alone), significant, level
    and the components (de_mm, dn_mm, du_mm:
    east/north/up on the map; along the face, up the face and out of it in
    the face view)."""
    layer = "face_displacements" if face else "displacements"
    dates = _epoch_dates(site)
    out = []
    for r in _rows(site, layer, "target = ?", (target,)):
        out.append(dict(epoch=r["epoch_to"], date=r.get("epoch_date") or dates.get(r["epoch_to"]),
                        reference=r["epoch_from"], reference_date=dates.get(r["epoch_from"]),
                        d_mm=r["d_mm"], sigma_mm=r.get("sigma_mm"), mdd_mm=r.get("mdd_mm"),
                        mdd_single_mm=r.get("mdd_single_mm"),
                        significant=bool(r.get("significant")), level=r.get("level"),
                        de_mm=1e3 * r["dx_m"], dn_mm=1e3 * r["dy_m"], du_mm=1e3 * r["dz_m"]))
    return out


def triangle_series(site, triangle, face=False):
    """A strain triangle per epoch, oldest first: ``(corners, rows)`` with the
    rows' epoch, date, area_strain, e1, e2, gamma_max, their sigmas and
    significant."""
    layer = "face_strain" if face else "strain"
    dates = _epoch_dates(site)
    rows = _rows(site, layer, "triangle = ?", (triangle,))
    corners = [rows[0][k] for k in ("a", "b", "c")] if rows else []
    out = []
    for r in rows:
        d = dict(r)
        d.pop("geom", None)
        d["epoch"] = r["epoch_to"]
        d["date"] = r.get("epoch_date") or dates.get(r["epoch_to"])
        d["significant"] = bool(r.get("significant"))
        out.append(d)
    return corners, out
