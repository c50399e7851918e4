"""The whole adjustment of one survey: checks, approximate values, bundle,
data snooping, datum and precision — the engine's main entry point."""
import time
from dataclasses import dataclass, field, replace
from typing import List

import numpy as np

from . import datum as datum_mod
from . import precision as precision_mod
from .approximations import initial_state
from . import control as control_mod
from .blunders import normalised_coordinates, rejection_level, snoop, worst_scalebar
from . import lens_selection, residual_pattern
from . import split_check as split_check_mod
from .camera_check import check_camera
from .camera_model import DEFAULT_CALIB, parse_calib
from .feedback import ProgressPart
from .units import format_length
from .errors import AdjustmentError
from . import robust_start as robust_mod
from .solver import Bundle, Options, State
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

MIN_POINTS_PER_PHOTO = 6
WARM_LAMBDA = 1e-8          # first damping of a run that continues from a solution
RETRY_LAMBDA = 1e-6         # … with targets added, intersected from the adjusted photos
RETRY_TOLERANCE = 1e-3      # relative change of the cost that ends the run before them
ROBUST_TOLERANCE = 1e-5     # … that ends a run of the robust start (another follows)
#: sigma0 above this is reported: the residuals are that many times the image sigma
SIGMA0_WARNING = 3.0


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
    control_check: object = None     # control.ControlCheck (control datum)
    snooping: object = None          # dict: rounds, level, stop, sigma0 before/after
    lens_model: object = None        # dict: the named model's group tests (lens_selection)
    residual_pattern: object = None  # [residual_pattern.CameraPattern]
    split_check: object = None       # split_check.SplitCheck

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
            **({"snooping": self.snooping} if self.snooping is not None else {}),
            **self._pseudo_observations_summary(),
            **({"lens_model": self.lens_model} if self.lens_model is not None else {}),
            **({"residual_pattern": [p.summary() for p in self.residual_pattern]}
               if self.residual_pattern else {}),
            **({"split_check": self.split_check.summary()}
               if self.split_check is not None else {}),
            "warnings": list(self.warnings),
            "seconds": round(self.seconds, 3),
        }

    def _pseudo_observations_summary(self):
        """Scale bars and control points as tested observations."""
        out = {}
        net = self.network
        if net.scalebars:
            tests = self.precision.scalebar_tests or []
            out["scalebars"] = [
                {"from": net.target_names[b.start], "to": net.target_names[b.end],
                 "length_m": b.length_m, "sigma_m": b.sigma_m,
                 "adjusted_m": t.adjusted_m, "v_m": t.v_m, "r": round(t.r, 4),
                 "w": None if t.w is None else round(t.w, 2)}
                for b, t in zip(net.scalebars, tests)]
        if net.rejected_scalebars:
            out["scalebars_rejected"] = list(net.rejected_scalebars)
        if self.control_check is not None:
            out["control_check"] = self.control_check.summary()
        return out

    def _datum_points_summary(self):
        """Which targets define an inner datum, and the rule that chose them."""
        if self.datum_points is None:
            return {}
        names = self.network.target_names
        inside = [names[t] for t in np.flatnonzero(self.datum_points & self.point_used)]
        outside = [names[t] for t in np.flatnonzero(~self.datum_points & self.point_used)]
        out = {"datum_rule": self.datum_rule, "datum_points": inside,
               "datum_points_excluded": outside}
        if isinstance(self.datum_rule, Message):       # its template, to be translated
            out["datum_rule_i18n"] = self.datum_rule.to_dict()
        return out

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
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "photo '{image_names}' has only {per_img} target(s) (at "
                                    "least {MIN_POINTS_PER_PHOTO} needed) and was left out"),
                                    image_names=net.image_names[j], per_img=int(per_img[j]),
                                    MIN_POINTS_PER_PHOTO=int(MIN_POINTS_PER_PHOTO)))
            active &= net.obs_image != j
            changed = True
        per_t = np.bincount(net.obs_target[active], minlength=net.n_targets)
        for t in np.flatnonzero(per_t == 1):
            if t in keep_targets:
                continue
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "target '{target_names}' is seen in one photo only and was "
                                    "left out"),
                                    target_names=net.target_names[t]))
            active &= net.obs_target != t
            changed = True
        if not changed:
            return active


def adjust(net, datum=None, calib=DEFAULT_CALIB, reject=True, critical_value=4.0,
           feedback=None, initial=None, max_rounds=20, split_by=None):
    """Adjust one survey.  ``datum``: inner-points (G3, default without
    control), inner-all (G1G3) or control (default with control); ``calib``:
    the free interior parameters (see :func:`camera_model.parse_calib`), or
    a named model whose added parameter groups the data choose
    (:mod:`.lens_selection`).  The residuals are then tested for a pattern
    the lens model leaves (:mod:`.residual_pattern`).  ``split_by`` (camera,
    series or station) adds the reference-free check of the stated precision
    (:mod:`.split_check`): each part adjusted alone with the chosen model.
    """
    t0 = time.perf_counter()
    if lens_selection.is_model(calib):
        on_control = datum == datum_mod.DATUM_CONTROL or (datum is None and
                                                          len(net.control_target) > 0)

        def run(calib_d, start):
            # a control datum is checked afresh each time (no warm start past that check)
            start = initial if start is None or on_control else start
            return _adjust_fixed_model(net, datum, calib_d, reject, critical_value, feedback,
                                       start, max_rounds)
        result = lens_selection.adjust_with_model(net, calib, run)
    else:
        result = _adjust_fixed_model(net, datum, calib, reject, critical_value, feedback,
                                     initial, max_rounds)
    _pattern_test(result)
    if split_by:
        calib_used = ",".join(result.free_params) or "none"
        result.split_check = split_check_mod.split_check(
            net, split_by, lambda part: _adjust_fixed_model(
                part, datum_mod.DATUM_INNER_POINTS, calib_used, reject, critical_value, None,
                None, max_rounds), result)
        result.warnings.append(result.split_check.message())
    result.seconds = time.perf_counter() - t0
    return result


def _pattern_test(result):
    """The residual-pattern test of the result (its warnings added)."""
    result.residual_pattern = residual_pattern.analyse(result)
    result.warnings.extend(residual_pattern.warnings(
        result.residual_pattern, residual_pattern.hint(result.free_params)))


def _adjust_fixed_model(net, datum, calib, reject, critical_value, feedback, initial,
                        max_rounds):
    """One adjustment with the interior parameters ``calib`` (see :func:`adjust`).

    On a control datum the control is checked first (:mod:`control`): its
    geometry, then its agreement with the free network of the same photos;
    a control point the data single out as wrong is used as a tie point only,
    and the controlled adjustment starts from the free network moved onto
    the control."""
    t0 = time.perf_counter()
    for camera in net.cameras:
        check_camera(camera)
    warnings = list(net.read_warnings)
    has_control = len(net.control_target) > 0
    if datum is None:
        datum = datum_mod.DATUM_CONTROL if has_control else datum_mod.DATUM_INNER_POINTS
    if datum not in datum_mod.DATUMS:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "unknown datum '{datum}' (use {value})"),
                                      datum=datum, value=", ".join(datum_mod.DATUMS)))
    if datum == datum_mod.DATUM_CONTROL and not has_control:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "the control datum needs control points (--control)")))
    if has_control and datum != datum_mod.DATUM_CONTROL:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "control points only place the free network; they do not "
                                "constrain it with datum '{datum}'"),
                                datum=datum))
    args = dict(calib=calib, reject=reject, critical_value=critical_value,
                max_rounds=max_rounds)
    if datum == datum_mod.DATUM_CONTROL and initial is None:
        result = _adjust_on_control(net, warnings, feedback, **args)
    else:
        result = _adjust_network(net, datum, warnings, feedback=feedback, initial=initial,
                                 **args)
    result.seconds = time.perf_counter() - t0
    return result


def _adjust_on_control(net, warnings, feedback, calib, reject, critical_value, max_rounds):
    """Control datum: geometry check, free network, control check
    (:mod:`control`), then the controlled adjustment."""
    names = [net.target_names[t] for t in net.control_target]
    control_mod.check_geometry(names, net.control_xyz)

    def part(start, end):
        return None if feedback is None else ProgressPart(feedback, start, end)
    free = _adjust_network(net, datum_mod.DATUM_INNER_POINTS, [], part(0.0, 0.45), calib=calib,
                           reject=reject, critical_value=critical_value, max_rounds=max_rounds)
    seen = free.point_used[net.control_target]
    for t in net.control_target[~seen]:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "control point '{target_names}' is not intersected by the photos "
                                "alone (fewer than two rays); it cannot be checked"),
                                target_names=net.target_names[t]))
    ct = net.control_target[seen]
    well = free.well_determined
    check = None
    if seen.sum() >= 3:
        check = control_mod.check_against_network(
            [n for n, k in zip(names, seen) if k], free.state.points[ct],
            free.precision.point_cov[ct], net.control_xyz[seen], net.control_sigma[seen],
            free.state.points[well], np.sqrt(np.einsum("nii->n", free.precision.point_cov[well])),
            critical_value)
        warnings.extend(check.warnings)
    keep = np.array([not (check and n in check.rejected) for n in names])
    controlled = replace(net, control_target=net.control_target[keep],
                         control_xyz=net.control_xyz[keep], control_sigma=net.control_sigma[keep])
    control_mod.check_geometry([n for n, k in zip(names, keep) if k], controlled.control_xyz)
    if check is not None:
        points, eo = datum_mod.transform_state(check.transform, free.state.points, free.state.eo)
    else:
        points, eo = free.state.points.copy(), free.state.eo.copy()
    points[~free.point_used] = np.nan
    eo[~free.image_used] = np.nan
    lost = np.isnan(points[controlled.control_target, 0])
    points[controlled.control_target[lost]] = controlled.control_xyz[lost]
    result = _adjust_network(controlled, datum_mod.DATUM_CONTROL, warnings, part(0.5, 1.0),
                             calib=calib, reject=reject, critical_value=critical_value,
                             max_rounds=max_rounds,
                             initial=(free.state.interior.copy(), eo, points))
    result.control_check = check
    return result


def _adjust_network(net, datum, warnings, feedback=None, calib=DEFAULT_CALIB, reject=True,
                    critical_value=4.0, initial=None, max_rounds=20):
    """The adjustment proper on one datum (see :func:`adjust`)."""
    t0 = time.perf_counter()
    calib_d = parse_calib(calib) if isinstance(calib, str) else dict(calib)
    active = prune(net, np.ones(net.n_obs, bool), warnings,
                   keep_targets=net.control_target if datum == datum_mod.DATUM_CONTROL else ())
    if not active.any():
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "no usable observation is left (every photo has fewer than "
                                      "{MIN_POINTS_PER_PHOTO} targets or every target fewer than "
                                      "two rays)"),
                                      MIN_POINTS_PER_PHOTO=int(MIN_POINTS_PER_PHOTO)))
    if feedback is not None:
        feedback.progress(0.02, Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "approximate values")))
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
                                                 bundle.defect == 7, mask)
        return State(st.interior, eo2, pts)

    final_fn = to_inner_datum if inner else None
    snooper = _Snooping(critical_value, max_rounds) if reject else None
    warm = recovered = robust_checked = False
    while True:
        net = _usable_bars(net, active, warnings)
        bundle = Bundle(net, opt, active=active.copy())
        # snooping rounds stay in the iteration datum; only the last is moved.
        # Rounds after the first start from the last solution, nearly undamped.
        # With targets still to intersect again a run only prepares the next
        # one: it ends at a looser tolerance and is not factorised, but it is
        # moved into the datum, so that the targets intersected from it are in
        # the frame of the approximations (they join the datum's reference)
        preparing = retry.any()
        sol = bundle.run(state, feedback,
                         finalize=final_fn if not reject or preparing else None,
                         lambda0=WARM_LAMBDA if warm else (RETRY_LAMBDA if recovered else None),
                         factor=not (preparing or reject),
                         tolerance=RETRY_TOLERANCE if preparing else None)
        iterations += sol.iterations
        state = sol.state
        pr = None
        if preparing:
            back = _recover_targets(net, state, retry, bad_img)
            retry[:] = False
            if len(back):
                ref_points[back] = state.points[back]
                active |= ~bad_img[net.obs_image] & np.isin(net.obs_target, back)
                active = prune(net, active, warnings)
            recovered = True
            continue
        if not reject:
            break
        if not robust_checked:
            robust_checked = True
            cleaned = _robust_start(net, opt, bundle, sol, active, feedback)
            if cleaned is not None:
                state, active, info, its = cleaned
                iterations += its
                for o, w in info.rejected:
                    rejected.append((net.image_names[net.obs_image[o]],
                                     net.target_names[net.obs_target[o]], w))
                before = active.copy()
                active = prune(net, active, warnings)
                snooper.robust = info
                snooper.sigma0_first = info.sigma0_before
                snooper.rejected(net, [o for o, _ in info.rejected], before & ~active)
                warm = True
                continue
        new, bar, pr = snooper.round(bundle, sol, final_fn)
        state = sol.state
        warm = True
        if bar is not None:
            net = _reject_scalebar(net, pr, bar, warnings)
            continue
        if not new:
            back = _readmit(net, snooper, state, pr, rejected)
            if not len(back):
                break
            active[back] = True
            active = prune(net, active, warnings)
            continue
        for o, w in new:
            active[o] = False
            rejected.append((net.image_names[net.obs_image[o]],
                             net.target_names[net.obs_target[o]], w))
        before = active.copy()
        active = prune(net, active, warnings)
        snooper.rejected(net, [o for o, _ in new], before & ~active)
        if snooper.stop:
            # the round limit: adjust once more without the last rejections
            net = _usable_bars(net, active, warnings)
            bundle = Bundle(net, opt, active=active.copy())
            sol = bundle.run(state, feedback, finalize=final_fn, lambda0=WARM_LAMBDA)
            iterations += sol.iterations
            state = sol.state
            pr = None
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "data snooping stopped after {rounds} rounds with "
                                    "observations still above its level |w| > {level:.2f} (the "
                                    "round limit)"),
                                    rounds=int(snooper.rounds), level=snooper.level))
            break
    if sol.undetermined is not None and len(sol.undetermined):
        for t in sol.undetermined:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "target '{target_names}': its rays do not intersect (nearly "
                                    "parallel); it was left out"),
                                    target_names=net.target_names[t]))
        active &= ~np.isin(net.obs_target, sol.undetermined)
        active = prune(net, active, warnings)
        net = _usable_bars(net, active, warnings)
        bundle = Bundle(net, opt, active=active.copy())
        sol = bundle.run(state, feedback, finalize=to_inner_datum if inner else None)
        iterations += sol.iterations
        state = sol.state
        pr = None
    used_pt = np.zeros(net.n_targets, bool)
    used_pt[net.obs_target[active]] = True
    for t in np.flatnonzero(bad_pt & ~used_pt & (np.bincount(net.obs_target,
                                                            minlength=net.n_targets) > 1)):
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "target '{target_names}' could not be intersected and was left "
                                "out"),
                                target_names=net.target_names[t]))
    used_img = np.zeros(net.n_images, bool)
    used_img[net.obs_image[active]] = True
    if feedback is not None:
        feedback.progress(0.92, Message(QT_TRANSLATE_NOOP("EngineMessages", "precision")))
    if pr is None:
        pr = precision_mod.compute(bundle, sol)
    warnings.extend(sol.warnings)
    if not sol.converged:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the adjustment did not converge in {iterations} iterations"),
                                iterations=int(iterations)))
    if pr.sigma0 > SIGMA0_WARNING:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "sigma0 is {sigma0:.1f}: the residuals are that many times the "
                                "image sigma; either that sigma is too optimistic or the "
                                "adjustment has not found the solution (start values far from "
                                "it, a lens far from its nominal values, blunders): check the "
                                "residuals before using the coordinates"),
                                sigma0=pr.sigma0))
    for cam, p, q, rho in pr.correlations:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "camera '{cam}': parameters {p} and {q} are correlated "
                                "({rho:.3f})"),
                                cam=cam, p=p, q=q, rho=rho))
    well = datum_info.get("mask")
    if well is None:
        well, _ = datum_mod.select_datum_points(*precision_mod.intersection_covariance(bundle,
                                                                                     state))
    well = well & used_pt
    pr.sigma_xyz = precision_mod.sigma_summary(pr.point_cov, well)
    _weak_point_warnings(net, pr, used_pt, well, warnings)
    _scalebar_warnings(net, pr, critical_value, datum, warnings)
    _geometry_warnings(net, state, active, warnings)
    residual = _residuals_px(net, state, active)
    snooping = snooper.summary(len(rejected), pr.sigma0) if snooper is not None else None
    return AdjustmentResult(net, state, pr, active, rejected, residual, datum,
                            bool(net.scalebars) or datum == datum_mod.DATUM_CONTROL,
                            iterations, sol.converged, bundle.n_unknowns,
                            sol.n_equations, bundle.defect, time.perf_counter() - t0,
                            used_pt, used_img, bundle.layout.free_names(), warnings,
                            datum_info.get("mask"), datum_info.get("rule", ""), well,
                            snooping=snooping)


def _readmit(net, snooper, state, pr, rejected):
    """Once, at the fixed point after a robust start: the observations it
    left out that fit the solution within the snooping level come back
    (removed from ``rejected``).  Returns their indices."""
    info = snooper.robust
    if info is None or snooper.readmitted is not None or pr is None:
        return []
    left = [o for o, _ in info.rejected]
    back = robust_mod.readmissible(net, state, left, pr.sigma0, snooper.level)
    snooper.readmitted = len(back)
    if len(back):
        snooper.stop = None             # the rounds go on, with exact numbers
        snooper.r_full = None
        names = {(net.image_names[net.obs_image[o]], net.target_names[net.obs_target[o]])
                 for o in back}
        rejected[:] = [r for r in rejected if (r[0], r[1]) not in names]
    return back


def _robust_start(net, opt, bundle, sol, active, feedback):
    """The robust start of :mod:`robust_start` when the first least squares
    show a contaminated bulk or a solution bent by gross errors (see
    :func:`robust_start.needs_robust_start`): (state, active, RobustStart,
    iterations), or None for a set that snooping can take as it is (or
    whose trimmed network cannot be solved).  The rejections' w is u/s, the
    residual over the robust scale."""
    u = robust_mod.normalised_norms(sol.f, bundle.obs_sigma[bundle.active])
    if not robust_mod.needs_robust_start(u):
        return None
    ratio = robust_mod.contamination(u)
    redundancy = sol.n_equations - bundle.n_unknowns + sol.defect
    sigma0 = float(np.sqrt(sol.cost / redundancy)) if redundancy > 0 else float("nan")
    if feedback is not None:
        feedback.progress(0.5, Message(QT_TRANSLATE_NOOP("EngineMessages", "robust start")))
    iterations = [0]

    def adjust_once(use, st, weights):
        use = prune(net, use.copy(), [])
        b = Bundle(_usable_bars(net, use, []), opt, active=use.copy())
        b.obs_weight = weights
        s = b.run(st, feedback, lambda0=WARM_LAMBDA, factor=False, tolerance=ROBUST_TOLERANCE)
        iterations[0] += s.iterations
        return s.state, use

    try:
        state, used, info = robust_mod.clean_start(net, adjust_once, active, sol.state, ratio)
    except AdjustmentError:
        if feedback is not None and feedback.is_canceled():
            raise
        return None             # a trimmed network that cannot be solved: snoop as it is
    info.sigma0_before = sigma0
    return state, used, info, iterations[0]


class _Snooping:
    """The rounds of data snooping (see :mod:`blunders`), warm-started: each
    round continues from the previous solution.  The redundancy numbers are
    computed exactly in the first round (with the full precision, the result
    if nothing is rejected); after that only those of the points that lost an
    observation and of the observations near the level are recomputed, the
    others are kept (a few rejections among many barely move them).  A
    round that rejects nothing is checked with the exact numbers of the
    final precision: the rounds end at a fixed point (nothing above the
    level with exact numbers) or at the round limit, reported as ``stop``."""

    NEAR = 0.8          # observations above NEAR × level get exact numbers

    def __init__(self, critical_value, max_rounds):
        self.critical_value = critical_value
        self.max_rounds = max_rounds
        self.rounds = 0
        self.exact_rounds = 0
        self.r_full = None              # (n_obs, 2) last redundancy numbers
        self.touched = np.zeros(0, int)  # targets that lost an observation
        self.sigma0_first = None
        self.level = float(critical_value)
        self.k = self.s = float("nan")
        self.stop = None
        self.robust = None              # robust_start.RobustStart, when it ran
        self.readmitted = None          # observations it left out that came back

    def round(self, bundle, sol, final_fn):
        """(rejections, scale bar to reject, precision or None) of one round."""
        self.rounds += 1
        net = bundle.net
        obs = np.flatnonzero(bundle.active)
        sig = bundle.obs_sigma[bundle.active]
        pr = None
        if net.scalebars or self.r_full is None:
            # exact: the first round (the full precision, which is the result
            # when nothing is rejected) and every round with scale bars (they
            # are tested from the full precision)
            pr = self._exact(bundle, sol, final_fn)
            sigma0, rnum = pr.sigma0, pr.redundancy_numbers
        else:
            # moved into the datum and factorised once: for the numbers near
            # the level now, and for the precision if this is the last round
            self._finish(bundle, sol, final_fn)
            sigma0 = _sigma0(bundle, sol)
            rnum = self.r_full[obs]
            w = normalised_coordinates(sol.f, sig, rnum, sigma0)
            level = rejection_level(w, self.critical_value)[0]
            wo = np.fmax(w[:, 0], w[:, 1])
            near = (wo > self.NEAR * level) | np.isin(net.obs_target[obs], self.touched)
            blocks = np.zeros(bundle.layout.n_blocks, bool)
            pb = bundle.layout.pt_block[net.obs_target[obs[near]]]
            blocks[pb[pb >= 0]] = True
            exact = precision_mod.redundancy_numbers(bundle, sol, blocks)[2]
            rnum = np.where(np.isfinite(exact), exact, rnum)
        if self.sigma0_first is None:
            self.sigma0_first = float(sigma0)
        new, bar = self._test(bundle, sol, sigma0, rnum, obs, sig, pr)
        if not new and bar is None and pr is None:
            # a fixed point with the kept numbers: check it with exact ones
            pr = self._exact(bundle, sol, final_fn)
            new, bar = self._test(bundle, sol, pr.sigma0, pr.redundancy_numbers, obs, sig, pr)
            rnum = pr.redundancy_numbers
        self.r_full = np.full((net.n_obs, 2), np.nan)
        self.r_full[obs] = rnum
        if not new and bar is None:
            self.stop = "fixed point"
        elif new and self.rounds >= self.max_rounds:
            self.stop = "round limit"
        return new, bar, pr

    @staticmethod
    def _finish(bundle, sol, final_fn):
        """The run's solution moved into the datum (if inner) and factorised."""
        if final_fn is not None:
            bundle.finish(sol, final_fn)
        elif sol.factor is None and sol.singular is None:
            bundle.factorise(sol)
        sol.finished = True

    def _exact(self, bundle, sol, final_fn):
        if not getattr(sol, "finished", False):
            self._finish(bundle, sol, final_fn)
        self.exact_rounds += 1
        return precision_mod.compute(bundle, sol)

    def _test(self, bundle, sol, sigma0, rnum, obs, sig, pr):
        w = normalised_coordinates(sol.f, sig, rnum, sigma0)
        self.level, self.k, self.s = rejection_level(w, self.critical_value)
        wo = np.nan_to_num(np.fmax(w[:, 0], w[:, 1]), nan=0.0)
        new = snoop(bundle.net, obs, wo, self.level)
        bar = None
        if pr is not None:
            bar = worst_scalebar(pr.scalebar_tests, self.critical_value)
            if bar is not None and new and bar[1] < max(w for _, w in new):
                bar = None
            if bar is not None:
                new = []
        return new, bar

    def rejected(self, net, obs, pruned):
        """Note the targets whose redundancy numbers the rejections change."""
        self.touched = np.unique(np.concatenate([net.obs_target[obs],
                                                 net.obs_target[pruned]]))

    def summary(self, n_rejected, sigma0):
        stop = self.stop
        if stop == "fixed point" and sigma0 > SIGMA0_WARNING:
            stop = "sigma0 still high"
        return {"rounds": self.rounds, "stop": stop,
                "level": round(self.level, 3), "critical_value": self.critical_value,
                "bonferroni": None if not np.isfinite(self.k) else round(self.k, 3),
                "tail_stretch": round(self.s, 3), "rejected": n_rejected,
                "exact_redundancy_rounds": self.exact_rounds,
                "sigma0_before": self.sigma0_first, "sigma0_after": float(sigma0),
                **({"robust_start": dict(self.robust.summary(), readmitted=self.readmitted)}
                   if self.robust is not None else {})}


def _sigma0(bundle, sol):
    """sigma0 (3.6.14) of a solution."""
    return float(precision_mod.redundancy_and_sigma0(bundle, sol)[1])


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


def _bar_name(net, b):
    return "%s-%s (%.6g m)" % (net.target_names[b.start], net.target_names[b.end], b.length_m)


def _usable_bars(net, active, warnings):
    """The network without the scale bars whose end points have no active
    ray (a left-out target must not hold the scale), each named once."""
    seen = np.zeros(net.n_targets, bool)
    seen[net.obs_target[active]] = True
    if all(seen[b.start] and seen[b.end] for b in net.scalebars):
        return net
    keep = []
    for b in net.scalebars:
        if seen[b.start] and seen[b.end]:
            keep.append(b)
        else:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "scale bar {bar} was left out: its target {target_names} has "
                                    "no usable ray"),
                                    bar=_bar_name(net, b),
                                    target_names=net.target_names[b.start if not seen[b.start]
                                                                   else b.end]))
    return replace(net, scalebars=keep)


def _reject_scalebar(net, pr, worst, warnings):
    """Drop the scale bar that data snooping singles out, or refuse when
    others fit as badly (the data cannot tell which is wrong)."""
    i, w, tied = worst
    t = pr.scalebar_tests[i]
    b = net.scalebars[i]
    if tied:
        names = [_bar_name(net, net.scalebars[k]) for k in [i] + tied]
        raise AdjustmentError(
            Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "the scale bars {value} contradict each other (scale bar {bar}: adjusted "
                    "{adjusted_m:.6g} m, residual {v_m:.4g} m, w = {w:.1f}) and the data cannot "
                    "tell which is wrong: check their lengths and end targets"),
                    value=" and ".join(names), bar=_bar_name(net, b), adjusted_m=t.adjusted_m,
                    v_m=t.v_m, w=w))
    warnings.append(Message(QT_TRANSLATE_NOOP(
                            "EngineMessages",
                            "scale bar {bar} disagrees with the network: adjusted "
                            "{adjusted_m:.6g} m, residual {v_m:.4g} m (w = {w:.1f}); it was "
                            "rejected"),
                            bar=_bar_name(net, b), adjusted_m=t.adjusted_m, v_m=t.v_m, w=w))
    return replace(net, scalebars=[x for k, x in enumerate(net.scalebars) if k != i],
                   rejected_scalebars=list(net.rejected_scalebars) + [
                       {"from": net.target_names[b.start], "to": net.target_names[b.end],
                        "length_m": b.length_m, "adjusted_m": t.adjusted_m, "w": round(w, 2)}])


def _scalebar_warnings(net, pr, critical_value, datum, warnings):
    """Say when nothing checks the scale, and name bars that fail their test
    (when rejection is off)."""
    tests = pr.scalebar_tests or []
    if len(net.scalebars) == 1 and datum != datum_mod.DATUM_CONTROL:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the scale rests on one scale bar, {bar}: nothing checks its "
                                "length (a second bar would)"),
                                bar=_bar_name(net, net.scalebars[0])))
    for b, t in zip(net.scalebars, tests):
        if t.w is not None and t.w > critical_value:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "scale bar {bar} fails its test: adjusted {adjusted_m:.6g} "
                                    "m, residual {v_m:.4g} m (w = {w:.1f})"),
                                    bar=_bar_name(net, b), adjusted_m=t.adjusted_m, v_m=t.v_m,
                                    w=t.w))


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
        more = Message(QT_TRANSLATE_NOOP("EngineMessages", " and {n} more"),
                       n=len(weak) - 10) if len(weak) > 10 else ""
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "{n} target(s) are far less precise than the others (3D sigma "
                                "more than {ratio:g} x the median {value}) and are left out of "
                                "the datum and of the summary's sigma: {names}{more}"),
                                n=len(weak), ratio=ratio, value=format_length(limit / ratio),
                                names=names, more=more))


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
        more = Message(QT_TRANSLATE_NOOP("EngineMessages", " and {n} more"),
                       n=len(weak) - 10) if len(weak) > 10 else ""
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "{n} target(s) are seen under an intersection angle below "
                                "{min_angle_deg:.0f}° (weak geometry): {names}{more}"),
                                n=len(weak), min_angle_deg=min_angle_deg, names=names,
                                more=more))
