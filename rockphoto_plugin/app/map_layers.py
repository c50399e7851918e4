"""The deformation results as map layers (issue 10): targets, camera
stations, displacement arrows, strain triangles and the total-station
points, in a projected CRS (after georeferencing) and in the face view.

Frames: every epoch is first put into the reference epoch's frame (the
``compare`` alignment, seed 5.3.1-5.3.11, or :func:`alignment.align` when
no comparison is given), then into the map by the georeferencing
(:mod:`core.georef`), then, for the face layers, into the face frame
(:mod:`core.faceframe`).  Map layers hold (east, north, height); their
``dx_m, dy_m, dz_m`` are east, north, up.  Face layers hold (along the face,
up the dip, out of the face).  Without georeferencing only the face layers
are made (in the face frame of the engine's frame).

Layers (see :data:`LAYER_FIELDS`): ``targets``, ``stations``,
``displacements``, ``strain``, ``ts_points``, ``ts_distances``, optional
``ellipses``; ``face_targets``, ``face_displacements``, ``face_strain``
(optional ``face_ellipses``).  Every layer with an epoch has
``epoch_date`` (DATETIME) for QGIS's temporal controller; the default
styles set it up.
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Tuple

import numpy as np
from scipy import stats

from rockphoto_plugin.core.deformation import alignment as align_mod
from rockphoto_plugin.core.deformation import tscheck
from rockphoto_plugin.core.deformation.displacement import adjust_pvalues
from rockphoto_plugin.core.deformation.epochs import Epoch
from rockphoto_plugin.core.errors import InputError, located
from rockphoto_plugin.core.faceframe import FaceFrame, face_frame
from rockphoto_plugin.core.georef import GeorefFit, GeorefTransform, fit_georef, fit_transform
from rockphoto_plugin.paths import resource

from .gpkg_layers import FACE_SRS, FeatureLayer, Srs
from .layer_scale import mark_scale_arbitrary
from .jobs import Cancelled, NoFeedback
from rockphoto_plugin.core.messages import Message, MessageList, QT_TRANSLATE_NOOP

_STRAIN_NUMBERS = ["area_strain", "e1", "e2", "gamma_max", "sigma_area_strain", "sigma_e1",
                   "sigma_e2", "sigma_gamma_max"]

#: fields of each layer (name, GeoPackage type); face_* layers have those of their map layer
LAYER_FIELDS = {
    "targets": [("target", "TEXT"), ("epoch", "TEXT"), ("epoch_date", "DATETIME"),
                ("sX", "REAL"), ("sY", "REAL"), ("sZ", "REAL"), ("level", "TEXT"),
                ("reference", "BOOLEAN")],
    "stations": [("image", "TEXT"), ("epoch", "TEXT"), ("epoch_date", "DATETIME")],
    "displacements": [("target", "TEXT"), ("epoch_from", "TEXT"), ("epoch_to", "TEXT"),
                      ("epoch_date", "DATETIME"), ("dx_m", "REAL"), ("dy_m", "REAL"),
                      ("dz_m", "REAL"), ("d_mm", "REAL"), ("sigma_mm", "REAL"),
                      ("mdd_mm", "REAL"), ("mdd_single_mm", "REAL"),
                      ("significant", "BOOLEAN"), ("level", "TEXT"),
                      ("exaggeration", "REAL")],
    "strain": [("triangle", "TEXT"), ("a", "TEXT"), ("b", "TEXT"), ("c", "TEXT"),
               ("epoch_from", "TEXT"), ("epoch_to", "TEXT"), ("epoch_date", "DATETIME")]
    + [(k, "REAL") for k in _STRAIN_NUMBERS] + [("significant", "BOOLEAN")],
    "ellipses": [("target", "TEXT"), ("epoch", "TEXT"), ("epoch_date", "DATETIME"),
                 ("semi_major_mm", "REAL"), ("semi_minor_mm", "REAL"),
                 ("azimuth_deg", "REAL"), ("confidence", "REAL"), ("exaggeration", "REAL")],
    "ts_points": [("target", "TEXT"), ("role", "TEXT"), ("source", "TEXT"),
                  ("line", "INTEGER"), ("used", "BOOLEAN"), ("rE_mm", "REAL"),
                  ("rN_mm", "REAL"), ("rH_mm", "REAL"), ("r_mm", "REAL"),
                  ("loo_r_mm", "REAL"), ("suspect", "BOOLEAN"), ("dE_mm", "REAL"),
                  ("dN_mm", "REAL"), ("dH_mm", "REAL"), ("d_mm", "REAL"),
                  ("sigma_mm", "REAL"), ("outlier", "BOOLEAN")],
    "ts_distances": [("a", "TEXT"), ("b", "TEXT"), ("photo_m", "REAL"), ("ts_m", "REAL"),
                     ("diff_mm", "REAL"), ("sigma_photo_mm", "REAL"),
                     ("sigma_ts_mm", "REAL"), ("normalized", "REAL"),
                     ("outlier", "BOOLEAN")],
}
STYLE_OF = {"targets": "targets", "stations": "stations", "displacements": "displacements",
            "strain": "strain", "ellipses": "ellipses", "ts_points": "ts_points",
            "ts_distances": "ts_distances", "face_targets": "targets",
            "face_displacements": "displacements", "face_strain": "strain",
            "face_ellipses": "ellipses"}


@dataclass
class CompareData:
    """What the layers need of a ``compare`` result (its output folder or
    the dict :func:`analysis.compare` returns)."""
    reference: str                        # label of the reference epoch
    transforms: Dict[str, object]         # epoch label -> alignment Transform onto the reference
    displacements: List[dict]             # rows of displacements.csv (numbers as floats)
    strain: List[dict]                    # rows of strain.csv
    alpha: float = 0.05
    paths: Dict[str, str] = field(default_factory=dict)


def decision_mdd_m(row):
    """The MDD (m) of the test that decided ``significant`` in a row of
    displacements.csv: the MDD at the family-wise level alpha/m when the
    targets were tested as a family (holm, bonferroni), else the single
    target's MDD at alpha (:mod:`deformation.displacement`)."""
    if row.get("familywise", "none") not in ("none", None, ""):
        try:
            fw = float(row.get("mdd_familywise_m"))
        except (TypeError, ValueError):
            fw = float("nan")
        if np.isfinite(fw):
            return fw
    return float(row["mdd_m"])


def compare_data_from_result(res) -> CompareData:
    """From :func:`analysis.compare`'s dict (``CompareEpochsResult.report``)."""
    al = res["alignment"]
    tr, paths = {}, {}
    for e in al["epochs"]:
        t = e["transformation"]
        tr[e["epoch"]] = align_mod.Transform(float(t["scale"]), np.array(t["rotation"]),
                                             np.array(t["translation_m"]))
        paths[e["epoch"]] = e.get("path")
    return CompareData(al["reference"], tr, list(res["displacements"]), list(res["strain"]),
                       float(al.get("alpha", 0.05)), paths)


@dataclass
class LayerOptions:
    transform: str = "similarity"         # georeferencing: similarity or rigid
    ts_sigma_mm: float = 3.0              # sigma of a total-station coordinate
    exaggeration: Optional[float] = None  # arrow length / displacement (None: automatic)
    ellipses: bool = False                # error ellipses layers
    ellipse_confidence: float = 0.95
    face: bool = True                     # also the face_* layers
    epochs_in_crs: bool = False           # the epochs are already in the map CRS (E, N, H)
    reject: bool = True                   # leave a georeferencing target out that does not fit
    outlier_k: float = 3.0                # TS check: outlier when |diff| > k sigma


@dataclass
class LayerInputs:
    """The data, whichever way it was read (folders or the site)."""
    epochs: List[Epoch]                                   # the reference first
    compare: Optional[CompareData] = None
    stations: Dict[str, List[Tuple[str, np.ndarray]]] = field(default_factory=dict)
    georef: object = None                                 # core.deformation.tsfile.TsPoints
    check: object = None                                  # TsPoints to compare with


@dataclass
class LayerBuild:
    layers: List[FeatureLayer]
    georef: Optional[GeorefFit]           # None without georeferencing
    transform: Optional[GeorefTransform]  # engine (reference frame) -> map
    face: FaceFrame
    exaggeration: float
    report: dict = field(default_factory=dict)   # the content of georef.json

    @property
    def scale_defined(self):
        """False when the layers' lengths are in a free network's arbitrary unit."""
        return bool(self.report.get("scale_defined", True))
    warnings: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)
    scale_note: object = None                    # the warning of layers without scale

    def layer(self, name):
        return next((lyr for lyr in self.layers if lyr.name == name), None)


def load_style(name, exaggeration):
    with open(resource("styles/%s.qml" % STYLE_OF[name]), encoding="utf-8") as fh:
        text = fh.read()
    return text.replace("@EXAGGERATION@", nice_number_text(exaggeration))


def nice_number_text(v):
    return ("%d" % v) if float(v).is_integer() else ("%g" % v)


def nice_exaggeration(extent_m, largest_m, fraction=0.08):
    """A round factor (1, 2, 5 x 10^k) making the largest arrow about
    ``fraction`` of the extent of the targets."""
    if not largest_m > 0 or not extent_m > 0:
        return 1.0
    raw = fraction * extent_m / largest_m
    if raw <= 1:
        return 1.0
    k = math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * 10 ** k >= raw * 0.7:
            return float(m * 10 ** k)
    return float(10 ** (k + 1))


def strain_significance(rows, alpha=0.05):
    """Per strain row: is its area strain significant?  Two-sided normal
    test of area_strain / sigma_area_strain, Holm-adjusted over the
    triangles of each epoch (one family, as the displacement tests)."""
    out = [False] * len(rows)
    by_epoch = {}
    for i, r in enumerate(rows):
        by_epoch.setdefault(r["epoch"], []).append(i)
    for idx in by_epoch.values():
        p = []
        for i in idx:
            a, s = float(rows[i]["area_strain"]), float(rows[i]["sigma_area_strain"])
            p.append(2 * stats.norm.sf(abs(a) / s) if s > 0 and np.isfinite(a) else np.nan)
        padj = adjust_pvalues(np.array(p), "holm")
        for i, q in zip(idx, padj):
            out[i] = bool(np.isfinite(q) and q <= alpha)
    return out


def _date(ep):
    return None if ep.time is None else ep.time.isoformat(timespec="milliseconds") + "Z"


def _ellipse(c2, k, n=36):
    """Outline (n,2) of the 2D error ellipse of covariance c2 scaled by k,
    with its semi-axes and the major axis's azimuth from +y clockwise."""
    w, V = np.linalg.eigh(c2)
    w = np.maximum(w, 0.0)
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    pts = (V @ (np.sqrt(w)[:, None] * np.vstack([np.cos(t), np.sin(t)]))).T * k
    major = V[:, 1]
    az = math.degrees(math.atan2(major[0], major[1])) % 180.0
    return pts, k * math.sqrt(w[1]), k * math.sqrt(w[0]), az


class _Frames:
    """Engine coordinates of every epoch -> reference frame -> output frame."""

    def __init__(self, ref, align, to_out):
        self.ref = ref
        self.align = align           # label -> Transform onto the reference (None: identity)
        self.to_out = to_out         # callable set: point(xyz), vec(d), cov(C, xyz), vcov(C, d)

    def point(self, label, xyz):
        a = self.align.get(label)
        return self.to_out["point"](xyz if a is None else a.apply(xyz))

    def cov(self, label, cov, xyz):
        a = self.align.get(label)
        if a is not None:
            cov, xyz = a.apply_cov(cov), a.apply(xyz)
        return self.to_out["cov"](cov, xyz)


def _georeference(inputs, ref, options):
    """Fit the georeferencing on the reference epoch (with the swapped-axes check)."""
    ts = inputs.georef
    iref = ref.index()
    common = [t for t in ts.targets if t in iref]
    unknown = [t for t in ts.targets if t not in iref]
    warnings = [located(Message(QT_TRANSLATE_NOOP(
                            "EngineMessages",
                            "target '{target}' is not among the photogrammetric targets of "
                            "the reference epoch {label}: left out"),
                            target=t, label=ref.label), ts.path, ts.lines[t])
                for t in unknown]
    if len(common) < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "georeferencing needs at least 3 targets that are both in this "
                                 "file and in the reference epoch {label}; found {n} "
                                 "({value}){detail}"),
                                 label=ref.label, n=len(common),
                                 value=", ".join(common) or Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages", "none")),
                                 detail=Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "; not in the photogrammetry: {targets}"),
                                     targets=MessageList(
                                         [Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                                    "'{target}' (line {line})"),
                                                  target=t, line=ts.lines[t])
                                          for t in unknown[:8]], ", "))
                                 if unknown else ""), path=ts.path, field="target")
    its = ts.index()
    x = ts.enh[[its[t] for t in common]]
    y = ref.xyz[[iref[t] for t in common]]
    cy = ref.cov[[iref[t] for t in common]]
    sig = options.ts_sigma_mm / 1000.0

    def swapped_hint(rms_all):
        """The error to raise when east and north exchanged fit far better."""
        _T, r_s, _c, _S = fit_transform(x[:, [1, 0, 2]], y, options.transform, sig, cy)
        rms_s = float(np.sqrt((r_s ** 2).sum() / len(common)))
        if rms_s >= 0.2 * rms_all:
            return None
        other = (Message(QT_TRANSLATE_NOOP("EngineMessages", "X = east, Y = north (--ts-xy en)"))
                 if "X = north" in ts.columns else
                 Message(QT_TRANSLATE_NOOP("EngineMessages", "X = north, Y = east (--ts-xy ne)"))
                 if "X = east" in ts.columns else
                 Message(QT_TRANSLATE_NOOP("EngineMessages",
                                           "with the east and north columns exchanged")))
        return InputError(Message(QT_TRANSLATE_NOOP(
                                  "EngineMessages",
                                  "the georeferencing residuals are large (RMS {x:.1f} mm) but "
                                  "with east and north exchanged they would be {x2:.1f} mm: the "
                                  "columns were read as {columns}; the file seems to have {other}"),
                                  x=rms_all * 1e3, x2=rms_s * 1e3, columns=ts.columns,
                                  other=other),
                          path=ts.path, field="target")

    try:
        fit = fit_georef(common, x, y, options.transform, sig, cy, reject=options.reject,
                         path=ts.path, columns=ts.columns)
    except InputError as exc:
        if "cannot be identified" not in exc.problem:
            raise
        _T, r, _c, _S = fit_transform(x, y, options.transform, sig, cy)
        hint = swapped_hint(float(np.sqrt((r ** 2).sum() / len(common))))
        raise (hint or exc) from None
    if not fit.global_passed or fit.suspect is not None:
        # swapped east/north: a mirror image no rotation fits
        hint = swapped_hint(float(np.sqrt((fit.residuals ** 2).sum() / len(common))))
        if hint is not None:
            raise hint
    if len(common) == 3 and ts.xy_swapped_possible:
        # a triangle and its mirror image are congruent: no residual shows swapped axes
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "{path}: with 3 targets east and north read the wrong way round "
                                "would fit as well (a triangle and its mirror image are "
                                "congruent): check that the columns are {value}, or give a "
                                "fourth target"),
                                path=ts.path, value=ts.columns.split(" (")[0]))
    fit.warnings[:0] = warnings
    return fit


def build_layers(inputs: LayerInputs, srs: Optional[Srs], options: LayerOptions = None,
                 feedback=None) -> LayerBuild:
    """All layers of the export (not yet written; see :func:`gpkg_layers.write_layers`).

    ``srs`` is the map CRS (None: only face layers, and no total-station
    layers); map layers need ``inputs.georef`` or ``options.epochs_in_crs``."""
    options = options or LayerOptions()
    feedback = feedback or NoFeedback()
    if not inputs.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "give at least one epoch (an adjust output folder)")),
                         field="epochs")
    cmp = inputs.compare
    by_label = {e.label: e for e in inputs.epochs}
    if cmp is not None:
        if cmp.reference not in by_label:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "the reference epoch of the comparison, {reference}, is not "
                                     "among the epochs given ({value})"),
                                     reference=cmp.reference, value=", ".join(by_label)),
                             field="epochs")
        ref = by_label[cmp.reference]
    else:
        ref = inputs.epochs[0]
    warnings, messages = [], []
    # 1. every epoch into the reference frame
    align = {}
    for ep in inputs.epochs:
        if ep is ref:
            continue
        if cmp is not None and ep.label in cmp.transforms:
            align[ep.label] = cmp.transforms[ep.label]
        elif ep.datum == "control" and ref.datum == "control":
            align[ep.label] = None
        else:
            align[ep.label] = align_mod.align(ref, ep).transform
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    feedback.progress(0.1, Message(QT_TRANSLATE_NOOP("EngineMessages", "georeferencing")))
    # 2. reference frame -> map
    fit, T = None, None
    map_ok = srs is not None and (inputs.georef is not None or options.epochs_in_crs)
    if srs is not None and not map_ok:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "no georeferencing (total-station coordinates of >= 3 targets): "
                                "only the face-view layers are written")))
    if map_ok:
        if options.epochs_in_crs:
            T = GeorefTransform.identity()
        else:
            fit = _georeference(inputs, ref, options)
            T = fit.transform
            warnings.extend(fit.warnings)
            own = [math.sqrt(np.trace(T.apply_cov(np.zeros((3, 3)), p))) for p in ref.xyz]
            k = int(np.argmax(own))
            if own[k] > 5 * options.ts_sigma_mm / 1000.0:
                warnings.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "the georeferencing targets fix the transformation "
                                        "weakly: its own uncertainty reaches {x:.1f} mm at "
                                        "target {targets} (targets nearly on one line or far "
                                        "from the others?)"),
                                        x=own[k] * 1e3, targets=ref.targets[k]))
            rms_e, rms_n, rms_h = fit.rms_axes_m * 1e3
            messages.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "georeferencing ({transform}, {n} targets): residual RMS {rms:.1f} mm "
                "(E {rms_e:.1f}, N {rms_n:.1f}, H {rms_h:.1f}){detail}"),
                transform=options.transform, n=len(fit.used), rms=fit.rms_m * 1e3,
                rms_e=rms_e, rms_n=rms_n, rms_h=rms_h,
                detail=Message(QT_TRANSLATE_NOOP("EngineMessages", "; left out: {targets}"),
                               targets=", ".join(t for t, _ in fit.excluded))
                if fit.excluded else ""))
            for row in fit.rows():
                messages.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "  {target:<10} rE {rE_mm:+6.1f}  rN {rN_mm:+6.1f}  rH "
                                        "{rH_mm:+6.1f}  r {r_mm:5.1f} mm  (predicted from the "
                                        "others: {loo_r_mm:5.1f} mm){detail}"),
                                        target=row["target"], rE_mm=row["rE_mm"],
                                        rN_mm=row["rN_mm"], rH_mm=row["rH_mm"],
                                        r_mm=row["r_mm"], loo_r_mm=row["loo_r_mm"],
                                        detail="" if row["used"] else Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages", "  NOT USED"))))
            messages.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "heights are taken as given in {path} (no geoid conversion)"),
                                    path=inputs.georef.path))
    iref = ref.index()
    # the viewer's side: the cameras, else the engine's +Z
    if T is not None:
        up = np.array([0.0, 0.0, 1.0])
        ref_xyz_map = T.apply(ref.xyz)
        toward = T.apply_vector(np.array([0.0, 0.0, 1.0]))
        if inputs.stations.get(ref.label):
            toward = T.apply(np.mean([p for _n, p in inputs.stations[ref.label]], axis=0)) \
                - ref_xyz_map.mean(axis=0)
        face = face_frame(ref_xyz_map, up, toward)
    else:
        up = np.array([0.0, 1.0, 0.0])
        toward = np.array([0.0, 0.0, 1.0])
        if inputs.stations.get(ref.label):
            toward = np.mean([p for _n, p in inputs.stations[ref.label]], axis=0) \
                - ref.xyz.mean(axis=0)
        face = face_frame(ref.xyz, up, toward)
    T_eng = T if T is not None else GeorefTransform.identity()

    def outputs(to_face):
        def point(x):
            m = T_eng.apply(x)
            return face.to_face(m) if to_face else m

        def vec(d):
            m = T_eng.apply_vector(d)
            return face.vector_to_face(m) if to_face else m

        def cov(c, x):
            m = T_eng.apply_cov(c, x)
            return face.cov_to_face(m) if to_face else m
        return {"point": point, "vec": vec, "cov": cov}

    # exaggeration
    rows = cmp.displacements if cmp is not None else []
    mags = [float(r["d_m"]) * T_eng.s for r in rows if np.isfinite(float(r["d_m"]))]
    sig_mags = [float(r["d_m"]) * T_eng.s for r in rows if r["significant"]]
    span = np.ptp(face.to_face(T_eng.apply(ref.xyz))[:, :2], axis=0).max()
    exag = options.exaggeration
    if exag is None:
        exag = nice_exaggeration(span, max(sig_mags or mags or [0.0]))
    if not exag > 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the exaggeration must be positive, not {exag}"),
                                 exag=exag),
                         field="exaggeration")
    kconf = float(np.sqrt(stats.chi2.ppf(options.ellipse_confidence, 2)))

    layers = []
    sets = []
    if map_ok:
        sets.append(("", srs, False))
    if options.face or not map_ok:
        sets.append(("face_", FACE_SRS, True))
    dates = {e.label: _date(e) for e in inputs.epochs}
    for prefix, lsrs, to_face in sets:
        if feedback.is_canceled():
            raise Cancelled("cancelled by the user")
        fr = _Frames(ref, align, outputs(to_face))
        frame_txt = ("face frame: X along the face, Y up the dip, Z out of the face"
                     if to_face else "%s: x east, y north, z height" % lsrs.name)
        # targets (+ ellipses)
        tl = FeatureLayer(prefix + "targets", "POINT", LAYER_FIELDS["targets"], lsrs,
                          description="targets per epoch, sigmas sX sY sZ in m (%s)" % frame_txt)
        el = FeatureLayer(prefix + "ellipses", "POLYGON", LAYER_FIELDS["ellipses"], lsrs,
                          description="horizontal error ellipses (%g %%) ×%s (%s)"
                          % (100 * options.ellipse_confidence, nice_number_text(exag),
                             frame_txt))
        levels = {(r["target"], r["epoch"]): r.get("level") for r in rows}
        for ep in inputs.epochs:
            pos = fr.point(ep.label if ep is not ref else None, ep.xyz)
            covs = fr.cov(ep.label if ep is not ref else None, ep.cov, ep.xyz)
            for t, p, c in zip(ep.targets, pos, covs):
                sd = np.sqrt(np.maximum(np.diag(c), 0.0))
                attrs = {"target": t, "epoch": ep.label, "epoch_date": dates[ep.label],
                         "sX": sd[0], "sY": sd[1], "sZ": sd[2],
                         "level": levels.get((t, ep.label)), "reference": ep is ref}
                tl.features.append((p, attrs))
                if options.ellipses:
                    outline, a, b, az = _ellipse(c[:2, :2], kconf)
                    ring = np.column_stack([p[0] + exag * outline[:, 0],
                                            p[1] + exag * outline[:, 1],
                                            np.full(len(outline), p[2])])
                    el.features.append(([ring], {
                        "target": t, "epoch": ep.label, "epoch_date": dates[ep.label],
                        "semi_major_mm": a * 1e3, "semi_minor_mm": b * 1e3,
                        "azimuth_deg": az, "confidence": options.ellipse_confidence,
                        "exaggeration": exag}))
        layers.append(tl)
        if options.ellipses:
            layers.append(el)
        if not to_face and inputs.stations:
            sl = FeatureLayer("stations", "POINT", LAYER_FIELDS["stations"], lsrs,
                              description="camera positions per epoch (%s)" % frame_txt)
            for label, lst in inputs.stations.items():
                if label not in dates:
                    continue
                for name, p in lst:
                    q = fr.point(label if label != ref.label else None,
                                 np.asarray(p, float)[None])[0]
                    sl.features.append((q, {"image": name, "epoch": label,
                                            "epoch_date": dates[label]}))
            layers.append(sl)
        if cmp is not None:
            dl = FeatureLayer(prefix + "displacements", "LINESTRING",
                              LAYER_FIELDS["displacements"], lsrs,
                              description="displacement arrows from each target's reference "
                              "position, length ×%s; dx_m dy_m dz_m true (%s), m"
                              % (nice_number_text(exag), "along, up-dip, out" if to_face
                                 else "east, north, up"))
            ref_pos = fr.point(None, ref.xyz)
            for r in rows:
                t = r["target"]
                if t not in iref:
                    continue
                d_ref = np.array([float(r["dX"]), float(r["dY"]), float(r["dZ"])])
                d = fr.to_out["vec"](d_ref)
                p0 = ref_pos[iref[t]]
                dl.features.append((np.vstack([p0, p0 + exag * d]), {
                    "target": t, "epoch_from": ref.label, "epoch_to": r["epoch"],
                    "epoch_date": dates.get(r["epoch"]), "dx_m": d[0], "dy_m": d[1],
                    "dz_m": d[2], "d_mm": float(np.linalg.norm(d)) * 1e3,
                    "sigma_mm": T_eng.s * float(r["sigma_d_m"]) * 1e3,
                    "mdd_mm": T_eng.s * decision_mdd_m(r) * 1e3,
                    "mdd_single_mm": T_eng.s * float(r["mdd_m"]) * 1e3,
                    "significant": bool(r["significant"]), "level": r.get("level"),
                    "exaggeration": exag}))
            layers.append(dl)
            stl = FeatureLayer(prefix + "strain", "POLYGON", LAYER_FIELDS["strain"], lsrs,
                               description="strain per triangle (dimensionless; legend in "
                               "microstrain); significant: area strain, Holm-adjusted over "
                               "the triangles of an epoch, at alpha %g" % cmp.alpha)
            sig_strain = strain_significance(cmp.strain, cmp.alpha)
            for r, sig in zip(cmp.strain, sig_strain):
                if not all(r[v] in iref for v in "abc"):
                    continue
                ring = ref_pos[[iref[r[v]] for v in "abc"]]
                vals = {k: float(r[k]) for k in _STRAIN_NUMBERS}
                stl.features.append(([ring], dict(vals, triangle=r["triangle"], a=r["a"],
                                                  b=r["b"], c=r["c"], epoch_from=ref.label,
                                                  epoch_to=r["epoch"],
                                                  epoch_date=dates.get(r["epoch"]),
                                                  significant=sig)))
            layers.append(stl)
    feedback.progress(0.7, Message(QT_TRANSLATE_NOOP("EngineMessages", "total-station points")))
    ts_report = {}
    if map_ok and (inputs.georef is not None or inputs.check is not None):
        pl = FeatureLayer("ts_points", "POINT", LAYER_FIELDS["ts_points"], srs,
                          description="total-station points: georeferencing residuals r "
                          "(TS - photogrammetry after the transformation) and check "
                          "differences d, mm (east, north, height)")
        if fit is not None:
            its = inputs.georef.index()
            for row in fit.rows():
                t = row["target"]
                pl.features.append((inputs.georef.enh[its[t]], dict(
                    row, role="georef", source=inputs.georef.path,
                    line=inputs.georef.lines[t])))
        if inputs.check is not None:
            chk = inputs.check
            if inputs.georef is not None and chk.path == inputs.georef.path:
                warnings.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "the check points are the georeferencing targets "
                                        "({path}): the check is not independent"),
                                        path=chk.path))
            sig_ts = options.ts_sigma_mm / 1000.0
            rows_chk, n_out = [], 0
            for i, t in enumerate(chk.targets):
                attrs = {"target": t, "role": "check", "source": chk.path,
                         "line": chk.lines[t]}
                if t in iref:
                    p = T_eng.apply(ref.xyz[iref[t]])
                    c = T_eng.apply_cov(ref.cov[iref[t]], ref.xyz[iref[t]]) + \
                        sig_ts ** 2 * np.eye(3)
                    d = chk.enh[i] - p
                    w = float(d @ np.linalg.solve(c, d))
                    out = w > stats.chi2.ppf(1 - 0.0027, 3) and \
                        np.linalg.norm(d) > options.outlier_k * sig_ts
                    n_out += int(out)
                    attrs.update({"dE_mm": d[0] * 1e3, "dN_mm": d[1] * 1e3,
                                  "dH_mm": d[2] * 1e3, "d_mm": np.linalg.norm(d) * 1e3,
                                  "sigma_mm": math.sqrt(np.trace(c)) * 1e3,
                                  "outlier": bool(out)})
                    rows_chk.append(attrs)
                else:
                    warnings.append(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "{path}:{lines}: check point '{t}' is not among the "
                                            "photogrammetric targets"),
                                            path=chk.path, lines=int(chk.lines[t]), t=t))
                pl.features.append((chk.enh[i], attrs))
            if rows_chk:
                dd = np.array([r["d_mm"] for r in rows_chk])
                ts_report["points"] = {"n": len(rows_chk), "rms_mm": float(np.sqrt(np.mean(
                    dd ** 2))), "outliers": [r["target"] for r in rows_chk if r["outlier"]],
                    "rows": [{k: r[k] for k in ("target", "dE_mm", "dN_mm", "dH_mm", "d_mm",
                                                "sigma_mm", "outlier")} for r in rows_chk]}
                messages.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "total-station check: {n} points, RMS {rms_mm:.1f} mm, "
                                        "{n_out} outlier(s)"),
                                        n=len(rows_chk), rms_mm=ts_report["points"]["rms_mm"],
                                        n_out=int(n_out)))
            # distances (Table 5.2.2): photogrammetric (engine frame) against TS
            photo = {t: (ref.xyz[iref[t]], ref.cov[iref[t]]) for t in chk.targets if t in iref}
            tsx = {t: chk.enh[k] for k, t in enumerate(chk.targets)}
            if len(photo) >= 2:
                drow, dsum = tscheck.compare_distances(photo, tsx, k=options.outlier_k)
                dl = FeatureLayer("ts_distances", "LINESTRING", LAYER_FIELDS["ts_distances"],
                                  srs, description="distances photogrammetry - total "
                                  "station (seed Table 5.2.2), mm; outlier beyond %g sigma"
                                  % options.outlier_k)
                ic = chk.index()
                for r in drow:
                    dl.features.append((np.vstack([chk.enh[ic[r["a"]]], chk.enh[ic[r["b"]]]]),
                                        r))
                layers.append(dl)
                ts_report["distances"] = dsum
        layers.append(pl)
    # a free network without scale keeps its arbitrary unit unless a similarity
    # on total-station points gives it the map's (a rigid one keeps it)
    scaled = bool(ref.scale_defined or options.epochs_in_crs
                  or (fit is not None and options.transform == "similarity"))
    for lyr in layers:
        lyr.style_qml = load_style(lyr.name, exag)
        if not scaled and not lyr.name.startswith("ts_"):
            mark_scale_arbitrary(lyr, STYLE_OF[lyr.name])
    report = {"crs": None if srs is None else {"srs_id": srs.srs_id, "name": srs.name},
              "reference_epoch": ref.label, "epochs": [e.label for e in inputs.epochs],
              "georeferencing": None if fit is None else dict(
                  fit.to_dict(), file=inputs.georef.path, columns=inputs.georef.columns,
                  ts_sigma_mm=options.ts_sigma_mm,
                  heights="as given in the file (no geoid conversion)"),
              "epochs_in_crs": bool(options.epochs_in_crs),
              "face_frame": dict(face.to_dict(), frame="map" if T is not None else "engine",
                                 dip_deg=face.dip_deg(up)),
              "exaggeration": exag, "ts_check": ts_report or None,
              "layers": {lyr.name: len(lyr.features) for lyr in layers},
              "scale_defined": scaled, "warnings": warnings}
    scale_note = None
    if not scaled:
        scale_note = Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the reference epoch {label} has no scale (no scale bar or "
                                "control point) and no similarity georeferencing gives it one: "
                                "the layers' lengths are in its arbitrary unit, not in mm "
                                "(their descriptions and field aliases say so)"),
                             label=ref.label)
        warnings.append(scale_note)
    feedback.progress(0.8, Message(QT_TRANSLATE_NOOP("EngineMessages", "layers ready")))
    return LayerBuild(layers, fit, T, face, exag, report, warnings, messages, scale_note)
