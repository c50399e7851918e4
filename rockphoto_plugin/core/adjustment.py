"""The whole adjustment of one survey: checks, approximate values, bundle,
data snooping, datum and precision — the engine's main entry point."""
import time
from dataclasses import dataclass, field
from typing import List

import numpy as np

from . import datum as datum_mod
from . import precision as precision_mod
from .approximations import initial_state
from .blunders import snoop
from .camera_model import DEFAULT_CALIB, parse_calib
from .errors import AdjustmentError
from .solver import Bundle, Options, State

MIN_POINTS_PER_PHOTO = 6


@dataclass
class AdjustmentResult:
    network: object
    state: State
    precision: object
    active: np.ndarray               # observations used
    rejected: list                   # [(image, target, w)]
    residual_px: np.ndarray          # (n_obs, 2) observed − computed, pixels (NaN if unused)
    datum: str
    scale_defined: bool
    iterations: int
    converged: bool
    n_unknowns: int
    n_equations: int
    defect: int
    seconds: float
    point_used: np.ndarray
    image_used: np.ndarray
    free_params: list
    warnings: List[str] = field(default_factory=list)
    datum_points: object = None      # (n_pt,) bool: the points of the inner constraints
    datum_rule: str = ""
    well_determined: object = None   # (n_pt,) bool: the points of the summary's σ

    def summary(self):
        pr = self.precision
        res = self.residual_px[self.active]
        rms = float(np.sqrt(np.mean(res ** 2))) if len(res) else float("nan")
        sig_px = self.network.obs_sigma_px[self.active]
        sx, sy, sz, sxyz = pr.sigma_xyz
        return {
            "sigma0": pr.sigma0,
            "sigma0_px": float(pr.sigma0 * np.sqrt(np.mean(sig_px ** 2))),
            "iterations": self.iterations,
            "converged": bool(self.converged),
            "observations": int(2 * self.active.sum()),
            "unknowns": self.n_unknowns,
            "constraints": self.defect,
            "redundancy": pr.redundancy,
            "sigma_X": sx, "sigma_Y": sy, "sigma_Z": sz, "sigma_XYZ": sxyz,
            "sigma_targets": int(np.sum(self.well_determined)) if self.well_determined
            is not None else int(np.sum(self.point_used)),
            "rms_px": rms,
            "datum": self.datum,
            **self._datum_points_summary(),
            "scale_defined": self.scale_defined,
            "epoch": self.network.epoch(),
            "rejected": [{"image": i, "target": t, "w": round(float(w), 2)}
                         for i, t, w in self.rejected],
            "warnings": list(self.warnings),
            "seconds": round(self.seconds, 3),
        }

    def _datum_points_summary(self):
        """Which targets define an inner datum, and the rule that chose them."""
        if self.datum_points is None:
            return {}
        names = self.network.target_names
        inside = [names[t] for t in np.flatnonzero(self.datum_points & self.point_used)]
        outside = [names[t] for t in np.flatnonzero(~self.datum_points & self.point_used)]
        return {"datum_rule": self.datum_rule, "datum_points": inside,
                "datum_points_excluded": outside}

    def rms_per_photo(self):
        out = {}
        net = self.network
        for j, name in enumerate(net.image_names):
            sel = self.active & (net.obs_image == j)
            if sel.any():
                out[name] = float(np.sqrt(np.mean(self.residual_px[sel] ** 2)))
        return out


def prune(net, active, warnings, keep_targets=()):
    """Drop photos with fewer than 6 observations and targets with fewer than
    two rays (repeatedly, since one removal can cause another), with a
    warning naming each."""
    keep_targets = set(keep_targets)
    while True:
        changed = False
        per_img = np.bincount(net.obs_image[active], minlength=net.n_images)
        for j in np.flatnonzero((per_img > 0) & (per_img < MIN_POINTS_PER_PHOTO)):
            warnings.append("photo '%s' has only %d target(s) (at least %d needed) and was "
                            "left out" % (net.image_names[j], per_img[j], MIN_POINTS_PER_PHOTO))
            active &= net.obs_image != j
            changed = True
        per_t = np.bincount(net.obs_target[active], minlength=net.n_targets)
        for t in np.flatnonzero(per_t == 1):
            if t in keep_targets:
                continue
            warnings.append("target '%s' is seen in one photo only and was left out"
                            % net.target_names[t])
            active &= net.obs_target != t
            changed = True
        if not changed:
            return active


def adjust(net, datum=None, calib=DEFAULT_CALIB, reject=True, critical_value=4.0,
           feedback=None, initial=None, max_rounds=20):
    """Adjust one survey.  ``datum``: inner-points (G3, default without
    control), inner-all (G1G3) or control (default with control); ``calib``:
    the free interior parameters (see :func:`camera_model.parse_calib`)."""
    t0 = time.perf_counter()
    warnings = []
    has_control = len(net.control_target) > 0
    if datum is None:
        datum = datum_mod.DATUM_CONTROL if has_control else datum_mod.DATUM_INNER_POINTS
    if datum not in datum_mod.DATUMS:
        raise AdjustmentError("unknown datum '%s' (use %s)" % (datum, ", ".join(datum_mod.DATUMS)))
    if datum == datum_mod.DATUM_CONTROL and not has_control:
        raise AdjustmentError("the control datum needs control points (--control)")
    if has_control and datum != datum_mod.DATUM_CONTROL:
        warnings.append("control points only place the free network; they do not constrain it "
                        "with datum '%s'" % datum)
    calib_d = parse_calib(calib) if isinstance(calib, str) else dict(calib)
    active = prune(net, np.ones(net.n_obs, bool), warnings,
                   keep_targets=net.control_target if datum == datum_mod.DATUM_CONTROL else ())
    if not active.any():
        raise AdjustmentError("no usable observation is left (every photo has fewer than %d "
                              "targets or every target fewer than two rays)"
                              % MIN_POINTS_PER_PHOTO)
    if feedback is not None:
        feedback.progress(0.02, "approximate values")
    if initial is None:
        sub = net.subset(active)
        interior, eo, points, w = initial_state(sub)
        warnings.extend(w)
    else:
        interior, eo, points = (np.array(a, float) for a in initial)
    bad_img = np.isnan(eo[:, 0])
    bad_pt = np.isnan(points[:, 0])
    # observations of targets the approximations could not intersect: tried
    # again once the photos and the lens are adjusted
    retry = active & ~bad_img[net.obs_image] & bad_pt[net.obs_target]
    active &= ~bad_img[net.obs_image] & ~bad_pt[net.obs_target]
    active = prune(net, active, warnings)
    eo[np.isnan(eo)] = 0.0
    points[np.isnan(points)] = 0.0
    opt = Options(datum=datum, calib=calib_d)
    state = State(interior, eo, points)
    ref_points, ref_eo = points.copy(), eo.copy()
    rejected = []
    iterations = 0
    inner = datum != datum_mod.DATUM_CONTROL

    datum_info = {}

    def to_inner_datum(bundle, st):
        """The inner constraints on the well-determined points: no similarity
        between their approximations and the result (see
        datum.restore_inner_datum, datum.select_datum_points)."""
        cov, rays = precision_mod.intersection_covariance(bundle, st)
        mask, rule = datum_mod.select_datum_points(cov, rays)
        bundle.datum_points = mask
        datum_info.update(mask=mask, rule=rule)
        pts, eo2 = datum_mod.restore_inner_datum(st.points, st.eo, ref_points, ref_eo, datum,
                                                 not (net.scalebars), mask)
        return State(st.interior, eo2, pts)

    for _ in range(max_rounds):
        bundle = Bundle(net, opt, active=active.copy())
        sol = bundle.run(state, feedback, finalize=to_inner_datum if inner else None)
        iterations += sol.iterations
        state = sol.state
        pr = None
        if retry.any():
            back = _recover_targets(net, state, retry, bad_img)
            retry[:] = False
            if len(back):
                ref_points[back] = state.points[back]
                active |= ~bad_img[net.obs_image] & np.isin(net.obs_target, back)
                active = prune(net, active, warnings)
                continue
        if not reject:
            break
        pr = precision_mod.compute(bundle, sol)
        new = snoop(bundle, sol, pr, critical_value)
        if not new:
            break
        for o, w in new:
            active[o] = False
            rejected.append((net.image_names[net.obs_image[o]],
                             net.target_names[net.obs_target[o]], w))
        active = prune(net, active, warnings)
    else:
        # the last round still rejected: adjust once more without those
        bundle = Bundle(net, opt, active=active.copy())
        sol = bundle.run(state, feedback, finalize=to_inner_datum if inner else None)
        iterations += sol.iterations
        state = sol.state
        pr = None
    if sol.undetermined is not None and len(sol.undetermined):
        for t in sol.undetermined:
            warnings.append("target '%s': its rays do not intersect (nearly parallel); it was "
                            "left out" % net.target_names[t])
        active &= ~np.isin(net.obs_target, sol.undetermined)
        active = prune(net, active, warnings)
        bundle = Bundle(net, opt, active=active.copy())
        sol = bundle.run(state, feedback, finalize=to_inner_datum if inner else None)
        iterations += sol.iterations
        state = sol.state
        pr = None
    used_pt = np.zeros(net.n_targets, bool)
    used_pt[net.obs_target[active]] = True
    for t in np.flatnonzero(bad_pt & ~used_pt & (np.bincount(net.obs_target,
                                                            minlength=net.n_targets) > 1)):
        warnings.append("target '%s' could not be intersected and was left out"
                        % net.target_names[t])
    used_img = np.zeros(net.n_images, bool)
    used_img[net.obs_image[active]] = True
    if feedback is not None:
        feedback.progress(0.92, "precision")
    if pr is None:
        pr = precision_mod.compute(bundle, sol)
    warnings.extend(sol.warnings)
    if not sol.converged:
        warnings.append("the adjustment did not converge in %d iterations" % iterations)
    for cam, p, q, rho in pr.correlations:
        warnings.append("camera '%s': parameters %s and %s are correlated (%.3f)"
                        % (cam, p, q, rho))
    well = datum_info.get("mask")
    if well is None:
        well, _ = datum_mod.select_datum_points(*precision_mod.intersection_covariance(bundle,
                                                                                     state))
    well = well & used_pt
    pr.sigma_xyz = precision_mod.sigma_summary(pr.point_cov, well)
    _weak_point_warnings(net, pr, used_pt, well, warnings)
    _geometry_warnings(net, state, active, warnings)
    residual = _residuals_px(net, state, active)
    return AdjustmentResult(net, state, pr, active, rejected, residual, datum,
                            bool(net.scalebars) or datum == datum_mod.DATUM_CONTROL,
                            iterations, sol.converged, bundle.n_unknowns,
                            sol.n_equations, bundle.defect, time.perf_counter() - t0,
                            used_pt, used_img, bundle.layout.free_names(), warnings,
                            datum_info.get("mask"), datum_info.get("rule", ""), well)


def _recover_targets(net, state, retry, bad_img, tolerance=2e-3):
    """Intersect again (eq. 2.7.11), with the adjusted photos and lens, the
    targets the approximations left out; their coordinates are written into
    ``state.points``.  Returns the targets recovered."""
    from .approximations import normalised_coordinates, triangulate
    targets = np.zeros(net.n_targets, bool)
    targets[net.obs_target[retry]] = True
    eo = state.eo.copy()
    eo[bad_img] = np.nan
    vis = np.zeros((net.n_images, net.n_targets), bool)
    vis[net.obs_image, net.obs_target] = True
    pts = np.full_like(state.points, np.nan)
    triangulate(net, normalised_coordinates(net, state.interior), eo, pts, vis, tolerance,
                 targets=targets, min_angle_deg=0.05)
    back = np.flatnonzero(targets & ~np.isnan(pts[:, 0]))
    state.points[back] = pts[back]
    return back


def _residuals_px(net, state, active):
    """Observed minus computed pixel coordinates (the model projected and
    distorted back into the photo)."""
    from .collinearity import pixels_of_observations
    out = np.full((net.n_obs, 2), np.nan)
    img, pt = net.obs_image[active], net.obs_target[active]
    out[active] = net.obs_px[active] - pixels_of_observations(
        net.cameras, state.interior, net.image_camera[img], state.eo[img], state.points[pt])
    return out


def _weak_point_warnings(net, pr, used, well, warnings, ratio=datum_mod.DATUM_MAX_SIGMA_RATIO):
    """Name the targets far less precise than the well-determined ones: they
    are in points.csv with their own σ, but neither in the datum nor in the
    summary's σX σY σZ."""
    s = np.sqrt(np.einsum("nii->n", pr.point_cov))
    if not well.any():
        return
    limit = ratio * np.median(s[well])
    weak = np.flatnonzero(used & ~well & (s > limit))
    if len(weak):
        weak = weak[np.argsort(-s[weak])]
        names = ", ".join("%s (%s)" % (net.target_names[t], format_length(s[t]))
                          for t in weak[:10])
        more = " and %d more" % (len(weak) - 10) if len(weak) > 10 else ""
        warnings.append("%d target(s) are far less precise than the others (3D sigma more "
                        "than %g x the median %s) and are left out of the datum and of the "
                        "summary's sigma: %s%s" % (len(weak), ratio, format_length(limit / ratio),
                                                   names, more))


def format_length(metres):
    """A length or sigma for a report: m, mm or µm with three significant
    digits, so that 0.004 mm is not printed as 0.00."""
    a = abs(metres)
    if not np.isfinite(a):
        return "%s m" % metres
    if a >= 1.0:
        return "%.3g m" % metres
    if a >= 1e-3:
        return "%.3g mm" % (metres * 1e3)
    return "%.3g µm" % (metres * 1e6)


def _geometry_warnings(net, state, active, warnings, min_angle_deg=3.0):
    """Name targets whose rays intersect at a small angle (weak geometry)."""
    img, pt = net.obs_image[active], net.obs_target[active]
    d = state.points[pt] - state.eo[img, :3]
    d /= np.linalg.norm(d, axis=1)[:, None]
    mean = np.zeros((net.n_targets, 3))
    np.add.at(mean, pt, d)
    mean /= np.maximum(np.linalg.norm(mean, axis=1), 1e-12)[:, None]
    ang = np.degrees(np.arccos(np.clip(np.sum(d * mean[pt], axis=1), -1, 1)))
    amax = np.zeros(net.n_targets)
    np.maximum.at(amax, pt, ang)
    weak = np.flatnonzero((np.bincount(pt, minlength=net.n_targets) > 0) &
                          (2 * amax < min_angle_deg))
    if len(weak):
        names = ", ".join(net.target_names[t] for t in weak[:10])
        more = " and %d more" % (len(weak) - 10) if len(weak) > 10 else ""
        warnings.append("%d target(s) are seen under an intersection angle below %.0f° "
                        "(weak geometry): %s%s" % (len(weak), min_angle_deg, names, more))
