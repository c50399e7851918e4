"""One run of an epoch, shaped for reading (issue 9): what the results
panel shows, without Qt or QGIS.

:func:`load_report` reads a run from a site store (its summary, per-photo
RMS, residuals, interior orientation) into a :class:`RunReport`;
:func:`residual_plot` gives what a residual-vector plot of one photo needs;
:func:`format_length` and :func:`format_number` write numbers the way a
surveyor reads them (3 significant digits, mm or µm).
"""
import math
import re
from dataclasses import dataclass, field
from datetime import datetime
from typing import List, Optional

import numpy as np

from rockphoto_plugin.core.camera_model import POLY_PARAMS, poly_degree

from rockphoto_plugin.core.units import _finite, format_length, format_number  # noqa: F401

from .site_store import SiteError
from rockphoto_plugin.core.messages import Message, MessageList, QT_TRANSLATE_NOOP, stored_warnings

#: units of the interior parameters (image coordinates in mm, see core.camera_model)
PARAM_UNITS = {"c": "mm", "xp": "mm", "yp": "mm", "k1": "mm⁻²", "k2": "mm⁻⁴", "k3": "mm⁻⁶",
               "p1": "mm⁻¹", "p2": "mm⁻¹", "b1": "", "b2": "",
               **{p: "mm⁻" + "⁰¹²³⁴⁵"[poly_degree(p) - 1] for p in POLY_PARAMS}}
_CORRELATION = re.compile(r"camera '(.*)': parameters (\w+) and (\w+) are correlated "
                          r"\((-?[0-9.]+)\)")
WORST_RESIDUALS = 15


#: what a length of a run without scale is written with instead of a unit
SCALE_ARBITRARY = "(scale arbitrary: no scale bar or control)"


def sigma_columns(values, scale_defined=True):
    """σ values (m) printed side by side in one unit: three significant digits
    (trailing zeros kept), in mm, or in µm when the largest is below 0.1 mm
    (a panel's 0.004 mm is not '0.00'); "–" for a missing one.  Returns
    (texts, unit).  Without scale (``scale_defined`` False: a free network
    with no scale bar or control) the values are the network's own arbitrary
    units and the unit is None: the caller says "scale arbitrary" instead."""
    if not scale_defined:
        return ["%#.3g" % v if _finite(v) is not None else "–" for v in values], None
    finite = [v for v in values if _finite(v) is not None]
    unit, f = ("mm", 1e3) if not finite or max(finite) >= 1e-4 else ("µm", 1e6)
    return ["%#.3g" % (v * f) if _finite(v) is not None else "–" for v in values], unit


def format_px(x, decimals=3):
    """Pixels with fixed decimals (a column of them lines up); "—" for none."""
    x = _finite(x)
    return "—" if x is None else "%.*f" % (decimals, x)


def format_value_sigma(value, sigma):
    """(value, sigma) as text: sigma with 2 significant digits and the value
    rounded to the same last digit (exponent notation below 0.001)."""
    v, s = _finite(value), _finite(sigma)
    if v is None:
        return "—", format_number(s, 2)
    if s is None or not s > 0:
        return format_number(v, 4), "—"
    last = math.floor(math.log10(s)) - 1
    if v == 0 or abs(v) >= 1e-3:
        d = max(0, -last)
        return "%.*f" % (d, v), "%.*f" % (d, s)
    d = max(0, math.floor(math.log10(abs(v))) - last)
    return "%.*e" % (d, v), "%.1e" % s


def format_created(iso, tz=None):
    """An ISO 8601 time stamp as 'YYYY-MM-DD HH:MM' in local time (``tz``, a
    ``datetime.tzinfo``; default: the computer's zone), for a time stamp that
    names its zone; one without a zone is shown as it is."""
    text = str(iso or "")
    try:
        when = datetime.fromisoformat(text.replace("Z", "+00:00"))
    except ValueError:
        return text
    if when.tzinfo is not None:
        when = when.astimezone(tz)
    return when.strftime("%Y-%m-%d %H:%M")


def format_model_length(metres, scale_defined=True, digits=3):
    """A length of a run: :func:`format_length` when the run has a scale, else
    a bare number in the network's arbitrary unit (no mm or µm: a free
    network without scale bar or control has no metric scale)."""
    if scale_defined:
        return format_length(metres, digits)
    return format_number(metres, digits)


def run_sigmas(summary, points=None):
    """(σX, σY, σZ) of a run in metres (None where not known): the summary's
    own ``sigma_X``…, else a run imported from an ``adjust`` folder written by
    the deformation tools (``sigma_XYZ`` as a list of the three), else the
    RMS of the targets' σ from their covariances (``points``: the store's
    ``result_points``, {target: (xyz, 3×3 covariance)})."""
    own = [_finite(summary.get("sigma_" + a)) for a in "XYZ"]
    if all(v is not None for v in own):
        return tuple(own)
    listed = summary.get("sigma_XYZ")
    if isinstance(listed, (list, tuple)) and len(listed) == 3:
        values = [_finite(v) for v in listed]
        if all(v is not None for v in values):
            return tuple(values)
    if points:
        cov = np.array([np.asarray(c, float) for _xyz, c in points.values()])
        if cov.ndim == 3 and cov.shape[1:] == (3, 3):
            var = np.mean(cov[:, [0, 1, 2], [0, 1, 2]], axis=0)
            if np.all(np.isfinite(var)) and np.all(var >= 0):
                return tuple(float(v) for v in np.sqrt(var))
    return tuple(own)


@dataclass
class RunRow:
    """One run of an epoch as the dock lists it."""
    run_id: int
    created: str
    sigma0: Optional[float]
    datum: str
    scale_defined: bool
    rejected: int
    converged: bool


def run_rows(runs):
    """:class:`RunRow` of the epoch's runs (``store.runs(epoch)``), newest first."""
    out = []
    for r in runs:
        s = r.get("summary") or {}
        out.append(RunRow(int(r["id"]), str(r.get("created") or ""), _finite(s.get("sigma0")),
                          str(s.get("datum") or ""), bool(s.get("scale_defined", True)),
                          len(s.get("rejected") or []), bool(s.get("converged", True))))
    return out[::-1]


@dataclass
class PhotoRow:
    photo: str
    observations: int          # observations in the run (used and rejected)
    rejected: int
    rms_px: Optional[float]    # of the used observations
    max_px: Optional[float]    # largest |v| of a used observation


@dataclass
class ResidualRow:
    photo: str
    target: str
    v_col: Optional[float]
    v_row: Optional[float]
    norm: Optional[float]
    w: Optional[float]         # normalised residual, where the run gives it (rejected)
    rejected: bool
    col: Optional[float] = None    # where the observation is in the photo (pixels)
    row: Optional[float] = None


@dataclass
class InteriorRow:
    camera: str
    param: str
    value: float
    sigma: Optional[float]     # None: the parameter was held fixed
    unit: str

    @property
    def free(self):
        return self.sigma is not None

    @property
    def significance(self):
        """|value| / sigma: below about 3 the parameter is not determined."""
        if self.sigma is None or not self.sigma > 0:
            return None
        return abs(self.value) / self.sigma


@dataclass
class RunReport:
    epoch: str
    run_id: int
    created: str
    summary: dict
    photos: List[PhotoRow] = field(default_factory=list)
    residuals: List[ResidualRow] = field(default_factory=list)
    interior: List[InteriorRow] = field(default_factory=list)
    correlations: list = field(default_factory=list)   # [(camera, p, q, rho)]
    image_size: dict = field(default_factory=dict)     # {photo: (width_px, height_px)}
    runs: list = field(default_factory=list)           # [(id, created)] of the epoch

    # --- the summary's numbers ----------------------------------------------------------
    def get(self, key, default=None):
        return self.summary.get(key, default)

    @property
    def sigma0(self):
        return _finite(self.get("sigma0"))

    @property
    def sigma0_px(self):
        return _finite(self.get("sigma0_px"))

    @property
    def scale_defined(self):
        """False for a free network without scale bar or control: its lengths
        are in an arbitrary unit."""
        return bool(self.get("scale_defined", True))

    def length_text(self, metres):
        """A length of this run (:func:`format_model_length`)."""
        return format_model_length(metres, self.scale_defined)

    def sigma_text(self, axis):
        """"X", "Y", "Z" or "XYZ": the run's mean point sigma, in mm or µm
        (a bare number when the run has no scale); X, Y, Z also of a run
        imported from an adjust folder that lists them (:func:`run_sigmas`)."""
        if axis in ("X", "Y", "Z"):
            return self.length_text(run_sigmas(self.summary)["XYZ".index(axis)])
        value = self.get("sigma_" + axis)
        return self.length_text(None if isinstance(value, (list, tuple)) else value)

    @property
    def datum(self):
        return self.get("datum") or ""

    @property
    def datum_count(self):
        """How many targets define the datum (None when the run does not say)."""
        pts = self.get("datum_points")
        if pts is not None:
            return len(pts)
        if self.get("datum") == "control":
            return len(self.get("control_check") or []) or None
        return None

    @property
    def warnings(self):
        return [w if isinstance(w, (Message, MessageList)) else " ".join(str(w).split())
                for w in stored_warnings(self.summary)]

    @property
    def rejected(self):
        """The rejected observations, largest w first."""
        rows = [r for r in self.residuals if r.rejected]
        return sorted(rows, key=lambda r: (-(r.w if r.w is not None else -1),
                                           -(r.norm or 0), r.photo, r.target))

    def worst(self, n=WORST_RESIDUALS):
        """The ``n`` largest residuals of the observations the run kept."""
        rows = [r for r in self.residuals if not r.rejected and r.norm is not None]
        return sorted(rows, key=lambda r: -r.norm)[:n]

    @property
    def scalebars(self):
        """[{from, to, length_m, adjusted_m, v_m, w}] where the run has scale bars."""
        return list(self.get("scalebars") or [])

    @property
    def control_check(self):
        return list(self.get("control_check") or [])


def load_report(store, epoch, run_id=None):
    """The run ``run_id`` of ``epoch`` (default: the latest) from an open
    site store."""
    runs = store.runs(epoch)
    if not runs:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epoch '{epoch}' has no adjustment run yet"),
                                epoch=epoch), field="run")
    if run_id is None:
        run = runs[-1]
    else:
        run = next((r for r in runs if r["id"] == run_id), None)
        if run is None:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "epoch '{epoch}' has no run {run_id}"),
                                    epoch=epoch, run_id=run_id), field="run")
    summary = dict(run["summary"] or {})
    report = RunReport(epoch, run["id"], run["created"], summary,
                       runs=[(r["id"], r["created"]) for r in runs])
    w_of = {(r.get("image"), r.get("target")): _finite(r.get("w"))
            for r in summary.get("rejected") or []}
    where = {(o.photo, o.target): (o.col_px, o.row_px) for o in store.observations(epoch)}
    for r in store.residuals(run["id"]):
        vc, vr = _finite(r["v_col_px"]), _finite(r["v_row_px"])
        norm = math.hypot(vc, vr) if vc is not None and vr is not None else None
        col, row = where.get((r["photo"], r["target"]), (None, None))
        report.residuals.append(ResidualRow(r["photo"], r["target"], vc, vr, norm,
                                            w_of.get((r["photo"], r["target"])),
                                            bool(r["rejected"]), col, row))
    rms = summary.get("rms_px_per_photo") or {}
    by_photo = {}
    for r in report.residuals:
        by_photo.setdefault(r.photo, []).append(r)
    for photo in sorted(set(by_photo) | set(rms)):
        rows = by_photo.get(photo, [])
        used = [r.norm for r in rows if not r.rejected and r.norm is not None]
        report.photos.append(PhotoRow(photo, len(rows), sum(r.rejected for r in rows),
                                      _finite(rms.get(photo)), max(used) if used else None))
    cams = {c.name: c for c in store.cameras()}
    for p in store.photos(epoch):
        if p.camera in cams:
            report.image_size[p.name] = (cams[p.camera].width_px, cams[p.camera].height_px)
    report.interior = [InteriorRow(r["camera"], r["param"], r["value"], _finite(r["sigma"]),
                                   PARAM_UNITS.get(r["param"], ""))
                       for r in _interior_rows(store, run["id"])]
    for w in report.warnings:
        m = _CORRELATION.search(w)
        if m:
            report.correlations.append((m.group(1), m.group(2), m.group(3),
                                        float(m.group(4))))
    return report


def _interior_rows(store, run):
    order = {p: k for k, p in enumerate(PARAM_UNITS)}
    return sorted(store.result_cameras(run), key=lambda r: (r["camera"], order.get(r["param"], 99)))


def nice_step(x):
    """The 1-2-5 number nearest below ``x`` (for a scale arrow)."""
    x = _finite(x)
    if x is None or x <= 0:
        return 1.0
    e = math.floor(math.log10(x))
    for m in (5.0, 2.0, 1.0):
        if m * 10 ** e <= x * (1 + 1e-9):
            return m * 10 ** e
    return 10 ** e


@dataclass
class ResidualPlot:
    photo: str
    width: float               # the photo's frame (pixels); 0 when unknown
    height: float
    col: np.ndarray            # observation positions (pixels, rows downward)
    row: np.ndarray
    v_col: np.ndarray          # residuals (pixels; NaN where the run keeps none: rejected)
    v_row: np.ndarray
    rejected: np.ndarray       # bool
    scale: float               # drawn length (photo pixels) of 1 px of residual
    arrow_px: float            # the scale arrow's length, in residual pixels


def residual_plot(report, photo, arrow_fraction=0.08):
    """Residual vectors of one photo at the observations' positions, scaled
    so that a typical large residual (the 95th percentile of the kept ones)
    is drawn ``arrow_fraction`` of the frame's width long."""
    rows = [r for r in report.residuals if r.photo == photo and r.col is not None
            and (r.rejected or (r.v_col is not None and r.v_row is not None))]
    width, height = report.image_size.get(photo, (0, 0))
    col = np.array([r.col for r in rows], float)
    row = np.array([r.row for r in rows], float)
    if not width and len(rows):
        width, height = float(col.max() + col.min()), float(row.max() + row.min())
    v_col = np.array([np.nan if r.v_col is None else r.v_col for r in rows], float)
    v_row = np.array([np.nan if r.v_row is None else r.v_row for r in rows], float)
    rej = np.array([r.rejected for r in rows], bool)
    norm = np.hypot(v_col, v_row)
    kept = norm[~rej & np.isfinite(norm)]
    typical = float(np.percentile(kept, 95)) if len(kept) else 0.0
    if not typical > 0:
        typical = float(np.nanmax(norm)) if np.isfinite(norm).any() else 1.0
    typical = typical if typical > 0 else 1.0
    scale = arrow_fraction * (width or 1.0) / typical
    return ResidualPlot(photo, float(width), float(height), col, row, v_col, v_row, rej,
                        scale, nice_step(typical))
