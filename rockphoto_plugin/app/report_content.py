"""What the client report says (issue 18), gathered without Qt or QGIS.

:func:`content_from_site` reads a site's epochs (their latest runs) and
compares them (:func:`compare_job.compare_epochs`, seed ch. 5);
:func:`content_from_folders` reads ``adjust`` output folders and a
``compare`` output folder as ``export`` takes them.  Both give a
:class:`ReportContent`: the numbers of the precision table (seed Table
5.2.1), the total-station check (Table 5.2.2), the displacements with their
test and level, the alerts with the actions of seed Table 5.1.1, the
forecast when the series is long enough, and the map layers
(:func:`map_layers.build_layers`, in memory).  The words around these
numbers, and their language, are the report writer's
(``rockphoto_plugin.report``).
"""
import csv
import datetime as _dt
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from rockphoto_plugin.core.crs import crs_info
from rockphoto_plugin.core.deformation import forecast as forecast_mod
from rockphoto_plugin.core.deformation import rules as rules_mod
from rockphoto_plugin.core.deformation.analysis import check_scale
from rockphoto_plugin.core.deformation.epochs import read_epoch
from rockphoto_plugin.core.deformation.tsfile import read_ts_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.feedback import ProgressPart
from rockphoto_plugin.core.messages import (QT_TRANSLATE_NOOP, Message, MessageList,
                                            message_of, stored_warnings)
from rockphoto_plugin.core.units import _finite

from .export_job import read_compare_folder, read_stations, srs_of
from .jobs import Cancelled, NoFeedback
from .map_layers import LayerInputs, LayerOptions, build_layers, compare_data_from_result

#: the plugin's version (metadata.txt), printed in the title block
_METADATA = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "metadata.txt")


def software_version():
    """``rockphoto <version>`` from metadata.txt (beside the package when installed)."""
    for path in (_METADATA, os.path.join(os.path.dirname(os.path.dirname(
            os.path.abspath(__file__))), "metadata.txt")):
        try:
            with open(path, encoding="utf-8") as fh:
                for line in fh:
                    if line.startswith("version="):
                        return "rockphoto " + line.split("=", 1)[1].strip()
        except OSError:
            continue
    return "rockphoto"


@dataclass
class PhotoRms:
    photo: str
    observations: int
    rejected: int
    rms_px: Optional[float]


@dataclass
class RejectedObservation:
    photo: str
    target: str
    residual_px: Optional[float]
    w: Optional[float]


@dataclass
class CameraParameter:
    camera: str
    param: str
    value: float
    sigma: Optional[float]            # None: held fixed
    unit: str


@dataclass
class EpochRun:
    """One epoch's adjustment: a row of seed Table 5.2.1 and its details."""
    label: str                              # as the comparison calls it
    date: Optional[_dt.datetime] = None     # aware (UTC) or None
    name: str = ""                          # as the user calls it (site epoch, folder)
    operator: str = ""
    weather: str = ""
    photos: Optional[int] = None
    targets: int = 0
    observations: Optional[int] = None
    redundancy: Optional[int] = None
    sigma0: Optional[float] = None
    image_error_px: Optional[float] = None  # sigma0 in pixels (or the RMS of the residuals)
    sigma_xyz_m: tuple = (None, None, None)
    datum: str = ""
    datum_count: Optional[int] = None
    scale_defined: bool = False
    scalebars: list = field(default_factory=list)       # [{from, to, length_m, adjusted_m, v_m}]
    control_check: list = field(default_factory=list)
    free_params: List[str] = field(default_factory=list)
    cameras: List[str] = field(default_factory=list)    # "name (make model, lens)"
    iterations: Optional[int] = None
    converged: Optional[bool] = None
    warnings: list = field(default_factory=list)
    photo_rms: List[PhotoRms] = field(default_factory=list)
    rejected: List[RejectedObservation] = field(default_factory=list)
    interior: List[CameraParameter] = field(default_factory=list)
    lens_model: Optional[dict] = None       # summary.json's lens_model (issue 20)
    split_check: Optional[dict] = None      # the external precision check, when run


@dataclass
class DisplacementRow:
    target: str
    d_mm: float
    sigma_mm: float
    mdd_mm: float
    test_value: float
    critical: float
    significant: bool
    level: str
    in_datum: bool = False


@dataclass
class Alert:
    target: str
    rule: str
    level: str


@dataclass
class TsCheckRow:
    target: str
    dE_mm: float
    dN_mm: float
    dH_mm: float
    d_mm: float
    outlier: bool


@dataclass
class ReportContent:
    site: str
    epochs: List[EpochRun]                      # the reference first, the latest last
    client: str = ""
    surveyor: str = ""
    crs: Optional[str] = None                   # e.g. EPSG:6677 (None: face view only)
    crs_name: str = ""
    software: str = ""
    issued: Optional[_dt.datetime] = None       # aware
    level: Optional[str] = None                 # management level of the latest epoch
    levels: list = field(default_factory=list)  # seed Table 5.1.1 rows (state, action, ja/en)
    displacements: List[DisplacementRow] = field(default_factory=list)   # moved ones first
    series: Dict[str, list] = field(default_factory=dict)   # target -> [(date, d_mm, sigma_mm)]
    thresholds_mm: List[float] = field(default_factory=list)  # displacement rule thresholds
    alerts: List[Alert] = field(default_factory=list)
    cannot_support: List[str] = field(default_factory=list)   # rules the survey cannot support
    test: str = ""
    alpha: Optional[float] = None
    familywise: str = ""
    forecast: Optional[dict] = None             # forecast of the fastest moved target
    forecast_target: str = ""
    inverse_velocity: list = field(default_factory=list)   # [(date, day/mm)] of that target
    ts_check: List[TsCheckRow] = field(default_factory=list)
    ts_rms_mm: Optional[float] = None
    georef_rms_mm: Optional[float] = None
    georef_targets: List[str] = field(default_factory=list)
    layers: object = None                       # map_layers.LayerBuild, or None
    warnings: list = field(default_factory=list)

    @property
    def reference(self):
        return self.epochs[0] if self.epochs else None

    @property
    def latest(self):
        return self.epochs[-1] if self.epochs else None

    @property
    def compared(self):
        return len(self.epochs) > 1 and bool(self.displacements)

    @property
    def moved(self):
        return [r for r in self.displacements if r.significant]

    @property
    def largest(self):
        return max(self.displacements, key=lambda r: r.d_mm, default=None)

    def level_row(self, level=None):
        level = level or self.level
        return next((lv for lv in self.levels if lv.get("level") == level), {})


def _utc(value):
    """An epoch's date (ISO text or a naive UTC datetime) as an aware UTC datetime."""
    if value in (None, ""):
        return None
    if isinstance(value, _dt.datetime):
        return value if value.tzinfo else value.replace(tzinfo=_dt.timezone.utc)
    text = str(value).strip().replace("Z", "+00:00")
    try:
        d = _dt.datetime.fromisoformat(text)
    except ValueError:
        try:
            d = _dt.datetime.combine(_dt.date.fromisoformat(text[:10]), _dt.time())
        except ValueError:
            return None
    return d if d.tzinfo else d.replace(tzinfo=_dt.timezone.utc)


def _messages(items):
    """Warnings as messages (which keep their template, to be translated at
    the edge); plain text with its white space tidied."""
    return [w if isinstance(w, (Message, MessageList)) else " ".join(str(w).split())
            for w in items or []]


def _sigmas(summary):
    s = summary.get("sigma_XYZ")
    if isinstance(s, (list, tuple)) and len(s) == 3:
        return tuple(_finite(v) for v in s)
    return tuple(_finite(summary.get("sigma_" + a)) for a in "XYZ")


def _run_from_summary(label, summary, targets, date=None):
    s = summary or {}
    pts = s.get("datum_points")
    return EpochRun(
        label, _utc(date if date is not None else s.get("epoch")),
        photos=len(s["rms_px_per_photo"]) if s.get("rms_px_per_photo") else None,
        targets=int(targets), observations=s.get("observations"),
        redundancy=s.get("redundancy"), sigma0=_finite(s.get("sigma0")),
        image_error_px=_finite(s.get("sigma0_px")) or _finite(s.get("rms_px")),
        sigma_xyz_m=_sigmas(s), datum=str(s.get("datum") or ""),
        datum_count=len(pts) if isinstance(pts, list) else None,
        scale_defined=bool(s.get("scale_defined", False)),
        scalebars=list(s.get("scalebars") or []), control_check=list(s.get("control_check")
                                                                       or []),
        free_params=list(s.get("free_params") or s.get("calibrated") or []),
        iterations=s.get("iterations"), converged=s.get("converged"),
        warnings=_messages(stored_warnings(s)), lens_model=s.get("lens_model"),
        split_check=s.get("split_check"))


def _site_run(store, epoch):
    from .run_report import load_report
    rep = load_report(store, epoch.name)
    run = _run_from_summary(epoch.name, rep.summary, len(store.result_points(rep.run_id)),
                            epoch.date or rep.summary.get("epoch"))
    run.operator, run.weather = epoch.operator or "", epoch.weather or ""
    run.name = epoch.name
    run.photos = len(rep.photos) or run.photos
    run.photo_rms = [PhotoRms(p.photo, p.observations, p.rejected, p.rms_px)
                     for p in rep.photos]
    run.rejected = [RejectedObservation(r.photo, r.target, r.norm, r.w) for r in rep.rejected]
    run.interior = [CameraParameter(r.camera, r.param, r.value, r.sigma, r.unit)
                    for r in rep.interior]
    run.free_params = sorted({r.param for r in rep.interior if r.free}, key=[
        r.param for r in rep.interior].index) or run.free_params
    details = store.camera_details()
    used = sorted({p.camera for p in store.photos(epoch.name)})
    run.cameras = [_camera_text(c, details.get(c, {})) for c in used]
    return run


def _camera_text(name, detail):
    extra = " ".join(v for v in (detail.get("make"), detail.get("model")) if v)
    lens = detail.get("lens") or ""
    if extra and lens:
        return "%s (%s, %s)" % (name, extra, lens)
    if extra or lens:
        return "%s (%s)" % (name, extra or lens)
    return name


def _read_rows(path):
    if not os.path.isfile(path):
        return []
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def _folder_run(ep):
    run = _run_from_summary(ep.label, ep.summary, len(ep.targets), ep.time)
    run.name = os.path.basename(os.path.normpath(ep.path))
    res = _read_rows(os.path.join(ep.path, "residuals.csv"))
    by_photo = {}
    for r in res:
        vc, vr = _finite(r.get("v_col_px")), _finite(r.get("v_row_px"))
        norm = float(np.hypot(vc, vr)) if vc is not None and vr is not None else None
        rej = str(r.get("rejected", "")).strip().lower() in ("1", "true", "yes")
        by_photo.setdefault(r.get("image", ""), []).append((norm, rej))
        if rej:
            run.rejected.append(RejectedObservation(r.get("image", ""), r.get("target", ""),
                                                    norm, None))
    for photo in sorted(by_photo):
        rows = by_photo[photo]
        used = [n for n, rej in rows if not rej and n is not None]
        run.photo_rms.append(PhotoRms(photo, len(rows), sum(rej for _, rej in rows),
                                      float(np.sqrt(np.mean(np.square(used)))) if used
                                      else None))
    images = _read_rows(os.path.join(ep.path, "images.csv"))
    run.photos = len(by_photo) or len(images) or run.photos
    from .run_report import PARAM_UNITS
    for r in _read_rows(os.path.join(ep.path, "cameras.csv")):
        v = _finite(r.get("value"))
        if v is None or "param" not in r:
            continue
        run.interior.append(CameraParameter(r.get("camera", ""), r["param"], v,
                                            _finite(r.get("sigma")),
                                            PARAM_UNITS.get(r["param"], "")))
    run.cameras = sorted({p.camera for p in run.interior})
    if run.interior and not run.free_params:
        run.free_params = [p.param for p in run.interior if p.sigma is not None
                           and p.camera == run.interior[0].camera]
    return run


def _displacements(res_rows, latest):
    rows = []
    for r in res_rows:
        if r.get("epoch") != latest:
            continue
        rows.append(DisplacementRow(
            str(r["target"]), 1e3 * float(r["d_m"]), 1e3 * float(r["sigma_d_m"]),
            1e3 * float(r.get("mdd_familywise_m", r.get("mdd_m"))),
            float(r["test_value"]),
            float(r.get("critical_familywise", r.get("critical_value"))),
            _true(r["significant"]), str(r.get("level") or "I"), _true(r.get("in_datum"))))
    rows.sort(key=lambda r: (not r.significant, -r.d_mm, r.target))
    return rows


def _true(v):
    if isinstance(v, str):
        return v.strip().lower() in ("true", "1", "yes")
    return bool(v) and v == v


def _series(rows, epochs, targets):
    dates = {e.label: e.date for e in epochs}
    ref = epochs[0]
    out = {}
    for t in targets:
        pts = [(ref.date, 0.0, 0.0)]
        for r in rows:
            if r["target"] == t and r["epoch"] in dates:
                pts.append((dates[r["epoch"]], 1e3 * float(r["d_m"]),
                            1e3 * float(r["sigma_d_m"])))
        out[t] = pts
    return out


def _alerts(alerts):
    out, unsupported = [], []
    for t, a in sorted((alerts or {}).get("targets", {}).items()):
        for rule in a.get("rules") or []:
            out.append(Alert(t, rule.get("rule", ""), rule.get("level", "")))
    for r in (alerts or {}).get("rules_cannot_be_supported") or []:
        unsupported.append(r if isinstance(r, str) else str(r.get("rule", r)))
    out.sort(key=lambda a: (-rules_mod.LEVELS.index(a.level) if a.level in rules_mod.LEVELS
                            else 0, a.target, a.rule))
    return out, unsupported


def _thresholds(ruleset):
    return sorted({c["threshold"] for r in ruleset["rules"] for c in r["all"]
                   if c["quantity"] == "displacement"})


def _forecast(content):
    """Fukuzono's inverse-velocity forecast (seed ch. 5) of the fastest moved
    target, when its series is long enough; dates as days from the reference."""
    moved = content.moved
    if not moved or any(e.date is None for e in content.epochs):
        return
    t = moved[0].target
    pts = [p for p in content.series.get(t, []) if p[0] is not None]
    t0 = pts[0][0]
    days = np.array([(p[0] - t0).total_seconds() / 86400.0 for p in pts])
    disp = np.array([p[1] / 1e3 for p in pts])
    if len(days) < 2 or np.any(np.diff(days) <= 0):
        return
    v = np.diff(disp) / np.diff(days) * 1e3                 # mm/day
    content.forecast_target = t
    content.inverse_velocity = [(pts[k + 1][0], 1.0 / v[k]) for k in range(len(v))
                                if v[k] > 0]
    fc = forecast_mod.forecast(days, disp)
    if fc.get("accelerating"):
        fc = dict(fc, origin=t0)
    content.forecast = fc


def _ts_rows(build):
    rows = []
    lyr = build.layer("ts_points") if build is not None else None
    for _g, a in (lyr.features if lyr is not None else []):
        if a.get("role") == "check" and a.get("d_mm") is not None:
            rows.append(TsCheckRow(a["target"], a["dE_mm"], a["dN_mm"], a["dH_mm"], a["d_mm"],
                                   bool(a.get("outlier"))))
    return rows


def _finish(content, res, ruleset, inputs, info, feedback):
    """Displacements, alerts, series and forecast from analysis.compare's rows
    and alerts; then the layers."""
    if res is not None:
        latest = content.latest.label
        content.displacements = _displacements(res["displacements"], latest)
        alerts = res.get("alerts") or {}
        content.level = (alerts.get("overall") or {}).get("level") or max(
            (r.level for r in content.displacements), key=rules_mod.LEVELS.index, default="I")
        content.levels = list(alerts.get("levels") or ruleset["levels"])
        content.alerts, content.cannot_support = _alerts(alerts)
        content.test = str(alerts.get("test") or (res["displacements"][0].get("test")
                                                  if res["displacements"] else ""))
        content.alpha = _finite(alerts.get("alpha"))
        content.familywise = str((alerts.get("familywise") or {}).get("method", ""))
        content.series = _series(res["displacements"], content.epochs,
                                 [r.target for r in content.moved])
        content.thresholds_mm = _thresholds(ruleset)
        content.warnings += _messages(stored_warnings(alerts))
        _forecast(content)
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    feedback.progress(0.6)
    build = build_layers(inputs, srs_of(info) if info else None, LayerOptions(), feedback)
    content.layers = build
    content.ts_check = _ts_rows(build)
    ts = (build.report.get("ts_check") or {}).get("points") or {}
    content.ts_rms_mm = _finite(ts.get("rms_mm"))
    if build.georef is not None:
        content.georef_rms_mm = build.georef.rms_m * 1e3
        content.georef_targets = list((build.report.get("georeferencing") or {}).get(
            "targets_used") or [])
    # (the layers' own note on a run without scale: the summary says it to the reader)
    content.warnings += _messages(w for w in build.warnings if w is not build.scale_note)
    feedback.progress(0.7)
    return content


def _crs(crs, georef, ts):
    info = crs_info(crs, "crs") if crs else None
    if info is None and (georef or ts):
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "give the CRS of the total-station coordinates (e.g. EPSG:6677)")),
            field="--crs")
    return info


def _now():
    return _dt.datetime.now(_dt.timezone.utc)


def content_from_site(site, epochs: Optional[Sequence[str]] = None, georef=None, ts=None,
                      crs=None, client="", surveyor="", feedback=None) -> ReportContent:
    """The report of a site: ``epochs`` (names; default the first and the
    latest epoch that have a run), the first the reference."""
    from .compare_job import CompareEpochsRequest, compare_epochs, epoch_from_site
    from .site_store import SiteError, open_site

    feedback = feedback or NoFeedback()
    with open_site(site) as store:
        info_row = store.info()
        known = {e.name: e for e in store.epochs()}
        if not epochs:
            with_runs = [n for n in known if store.runs(n)]
            if not with_runs:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                    "EngineMessages", "the site has no adjusted epoch: adjust one first")),
                    path=site, field="epochs")
            epochs = with_runs[:1] + with_runs[-1:] if len(with_runs) > 1 else with_runs
        for name in epochs:
            if name not in known:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                    "EngineMessages", "the site has no epoch '{epoch}' (it has: {names})"),
                    epoch=name, names=", ".join(known) or "none"), path=site, field="epochs")
        runs, eps, stations = [], [], {}
        for k, name in enumerate(epochs):
            if feedback.is_canceled():
                raise Cancelled("cancelled by the user")
            feedback.progress(0.3 * k / len(epochs), Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "reading {folder}"), folder=name))
            ep = epoch_from_site(store, name)          # refuses an epoch without a run
            eps.append(ep)
            runs.append(_site_run(store, known[name]))
            st = store.result_stations(store.runs(name)[-1]["id"])
            if st:
                stations[ep.label] = st
        crs = crs or info_row.get("crs") or None
        content = ReportContent(info_row.get("name", os.path.basename(site)), runs,
                                client or info_row.get("client", ""),
                                surveyor or info_row.get("surveyor", "")
                                or next((r.operator for r in runs[::-1] if r.operator), ""),
                                software=software_version(), issued=_now())
    info = _crs(crs, georef, ts)
    if info is not None:
        content.crs, content.crs_name = "%s:%s" % (info.auth, info.code), info.name
    ruleset = rules_mod.load_rules()
    res = None
    if len(epochs) > 1:
        res = compare_epochs(CompareEpochsRequest(site, epochs[0], list(epochs[1:])),
                             ProgressPart(feedback, 0.3, 0.5)).report
    north = info.first_axis_north if info else True
    inputs = LayerInputs(eps, compare_data_from_result(res) if res else None, stations,
                         read_ts_points(georef, north, "auto") if georef else None,
                         read_ts_points(ts, north, "auto") if ts else None)
    return _finish(content, res, ruleset, inputs, info, feedback)


def _folder_site_name(paths):
    """The folder that holds the epoch folders (its parent when it is a
    plain "epochs" folder) names the site."""
    parent = os.path.dirname(os.path.commonpath([os.path.abspath(p) for p in paths]))
    if os.path.basename(parent).lower() in ("epochs", "results", "result"):
        parent = os.path.dirname(parent)
    return os.path.basename(parent) or parent


def _reference_path(compare):
    import json
    try:
        with open(os.path.join(str(compare), "alignment.json"), encoding="utf-8") as fh:
            return json.load(fh).get("reference_path")
    except (OSError, ValueError, AttributeError):
        return None


def content_from_folders(epochs: Sequence[str], compare=None, georef=None, ts=None, crs=None,
                         site="", client="", surveyor="", feedback=None) -> ReportContent:
    """The report of ``adjust`` output folders (the reference first) and a
    ``compare`` output folder of them."""
    import json

    feedback = feedback or NoFeedback()
    if not epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "give at least one epoch folder")), field="--epochs")
    info = _crs(crs, georef, ts)
    eps = []
    for k, folder in enumerate(epochs):
        if feedback.is_canceled():
            raise Cancelled("cancelled by the user")
        feedback.progress(0.3 * k / len(epochs), Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "reading {folder}"), folder=folder))
        eps.append(read_epoch(folder))
    cmp, res = None, None
    if compare:
        cmp = read_compare_folder(compare)
        by_path = {os.path.realpath(p): lab for lab, p in cmp.paths.items() if p}
        ref_path = _reference_path(compare)
        if ref_path:
            by_path[os.path.realpath(ref_path)] = cmp.reference
        for ep in eps:
            lab = by_path.get(os.path.realpath(ep.path))
            if lab is None:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                    "EngineMessages", "this epoch folder is not one of the comparison's "
                                      "epochs ({epochs})"),
                    epochs=", ".join([cmp.reference] + sorted(cmp.paths))), path=ep.path,
                    field="--compare")
            ep.label = lab
        p_alerts = os.path.join(str(compare), "alerts.json")
        try:
            with open(p_alerts, encoding="utf-8") as fh:
                alerts = json.load(fh)
        except FileNotFoundError:
            alerts = {}
        except ValueError as exc:
            raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "invalid JSON: {msg}"),
                                     msg=message_of(exc)), path=p_alerts) from None
        res = {"displacements": cmp.displacements, "alerts": alerts}
        if eps[0].label != cmp.reference:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "the first epoch folder must be the comparison's reference "
                                  "epoch '{reference}'"), reference=cmp.reference),
                path=eps[0].path, field="--epochs")
        # a comparison folder written before compare refused a reference without
        # scale: its displacements and levels are not in mm
        check_scale(eps[0], eps[1:])
    elif len(eps) > 1:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "give the compare output folder of these epochs")),
            field="--compare")
    runs = [_folder_run(ep) for ep in eps]
    content = ReportContent(site or _folder_site_name([e.path for e in eps]), runs, client,
                            surveyor, software=software_version(), issued=_now())
    if info is not None:
        content.crs, content.crs_name = "%s:%s" % (info.auth, info.code), info.name
    north = info.first_axis_north if info else True
    stations = {e.label: read_stations(e.path, e.label) for e in eps}
    inputs = LayerInputs(eps, cmp, {k: v for k, v in stations.items() if v},
                         read_ts_points(georef, north, "auto") if georef else None,
                         read_ts_points(ts, north, "auto") if ts else None)
    return _finish(content, res, rules_mod.load_rules(), inputs, info, feedback)

