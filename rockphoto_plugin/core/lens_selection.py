"""Additional lens parameters chosen by the data.

A named model of ``--calib`` (see :data:`camera_model.CALIB_MODELS`) is a base
set of interior parameters (Brown, eq. 2.4.8) and groups that are added one
after the other — Fraser's affinity b1, b2, then the extended model's
polynomial corrections of degree 3 … 6.  Each group is estimated together
with what was kept before and kept only when

* it is significant: the Wald test T = Σ x̂ᵀ C⁻¹ x̂ / (k m) over the m
  cameras, with C a camera's covariance of the group (σ0² Q, seed 3.6.15)
  and x̂ its change from the camera's starting value, exceeds F(k m, r) at
  ``ALPHA`` (the group is estimated for every camera; the camera with the
  largest share is reported); and
* it is not too correlated: no parameter of the group correlates with
  another free interior parameter of that camera beyond ``MAX_CORRELATION``.

So a weak network keeps the simple default (its extra parameters are not
significant or are confounded), and a strong one gets what its residuals
show.  Every decision is reported (``lens_model`` in summary.json).
"""
from dataclasses import dataclass

import numpy as np
from scipy import special

from .camera_model import CALIB_MODELS, INTERIOR_PARAMS, PARAM_GROUPS, parse_calib
from .messages import Message, QT_TRANSLATE_NOOP

ALPHA = 0.001
MAX_CORRELATION = 0.999


@dataclass
class GroupTest:
    group: str
    kept: bool
    reason: str              # "significant", "not significant", "too correlated"
    statistic: float         # T over all cameras
    p_value: float
    camera: str              # the camera with the largest share of T
    max_correlation: float
    correlated_with: str
    attempt: int = 0         # 0 forward, 1 tried again, -1 the final fit's test

    def summary(self):
        return {"group": self.group, "kept": self.kept, "reason": self.reason,
                "attempt": {0: "forward", 1: "again", -1: "final"}[self.attempt],
                "F": round(self.statistic, 2), "p": float("%.3g" % self.p_value),
                "camera": self.camera, "max_correlation": round(self.max_correlation, 4),
                "correlated_with": self.correlated_with}


def is_model(calib):
    return isinstance(calib, str) and calib.strip().lower() in CALIB_MODELS


def group_test(result, group, alpha=ALPHA, max_correlation=MAX_CORRELATION):
    """The test of ``group`` (a name of PARAM_GROUPS) in an adjustment that
    estimated it."""
    free = list(result.free_params)
    names = PARAM_GROUPS[group]
    idx = [free.index(p) for p in names]
    other = [i for i in range(len(free)) if i not in idx and free[i] != "c"]
    pr, net = result.precision, result.network
    k = len(idx)
    r = max(int(pr.redundancy), 1)
    ncam = len(net.cameras)
    best = (-1.0, 1.0, "")
    corr_best, corr_with = 0.0, ""
    total, m = 0.0, 0
    for cam in range(ncam):
        if not np.any(result.image_used & (net.image_camera == cam)):
            continue
        cov = pr.interior_cov[cam]
        pi = [INTERIOR_PARAMS.index(p) for p in names]
        x = result.state.interior[cam, pi] - net.cameras[cam].params[pi]
        c = cov[np.ix_(idx, idx)]
        try:
            t = float(x @ np.linalg.solve(c, x)) / k
        except np.linalg.LinAlgError:
            t = float("inf")
        total += t * k
        m += 1
        if t > best[0]:
            best = (t, 0.0, net.cameras[cam].name)
        sd = np.sqrt(np.maximum(np.diag(cov), 1e-300))
        rho = np.abs(cov / sd[:, None] / sd[None, :])
        for a in idx:
            for b in other + [i for i in idx if i != a]:
                if rho[a, b] > corr_best:
                    corr_best, corr_with = float(rho[a, b]), "%s/%s" % (free[a], free[b])
    stat = total / (k * max(m, 1))
    p_value = float(special.fdtrc(k * max(m, 1), r, stat)) if np.isfinite(stat) else 0.0
    if not p_value < alpha:
        reason = "not significant"
    elif corr_best > max_correlation:
        reason = "too correlated"
    else:
        reason = "significant"
    return GroupTest(group, reason == "significant", reason, stat, p_value, best[2],
                     corr_best, corr_with)


def _warm_start(result, dropped=()):
    """Start values from a result: photos and targets it did not use are
    left to the approximations (NaN), parameters of dropped groups go back
    to the cameras' starting values."""
    st, net = result.state, result.network
    interior = st.interior.copy()
    for p in dropped:
        i = INTERIOR_PARAMS.index(p)
        interior[:, i] = [c.params[i] for c in net.cameras]
    eo = st.eo.copy()
    eo[~result.image_used] = np.nan
    points = st.points.copy()
    points[~result.point_used] = np.nan
    return interior, eo, points


def adjust_with_model(net, model, run, warm=True):
    """Adjust with the named ``model``: ``run(calib_dict, initial)`` runs one
    adjustment (``initial`` None or (interior, eo, points)).  Returns the
    result of the chosen parameters, with ``lens_model`` set.

    The groups are tried forward in their order (b1, b2 first, then the
    polynomials by degree: a lower degree is preferred to a higher one that
    could mimic it); those left out are tried once more against the model
    chosen (a group can look insignificant while a larger error is still
    unmodelled); finally every kept group is tested again in the final fit
    and the least significant one that fails is left out, until all pass."""
    base, groups = CALIB_MODELS[model.strip().lower()]
    base = parse_calib(base)
    kept, tests = [], []
    state = {"best": None, "last": None}

    def fit(chosen):
        calib = dict(base)
        for g in chosen:
            calib.update({p: None for p in PARAM_GROUPS[g]})
        start = state["last"]
        initial = _warm_start(start, dropped=_dropped(start, calib)) if (
            warm and start is not None) else None
        result = run(calib, initial)
        state["last"] = result
        return result

    for attempt in (0, 1):
        added = False
        for g in groups:
            if g in kept:
                continue
            trial = fit(kept + [g])
            test = group_test(trial, g)
            test.attempt = attempt
            tests.append(test)
            if test.kept:
                kept.append(g)
                state["best"] = trial
                added = True
        if not added or attempt == 1 or len(kept) == len(groups):
            break
    best = state["best"]
    while kept:
        if best is None or list(best.free_params) != _ordered(base, kept):
            best = state["best"] = fit(kept)
        again = [group_test(best, g) for g in kept]
        failed = [t for t in again if not t.kept]
        if not failed:
            break
        worst = max(failed, key=lambda t: t.p_value)
        worst.attempt = -1
        tests.append(worst)
        kept.remove(worst.group)
        best = None
    if best is None or list(best.free_params) != _ordered(base, kept):
        best = fit(kept)
    best.lens_model = {"model": model, "estimated": list(best.free_params),
                       "groups": [t.summary() for t in tests],
                       "kept": [g for g in groups if g in kept]}
    best.warnings.extend(_messages(tests, kept))
    return best


def _ordered(base, groups):
    names = set(base) | {p for g in groups for p in PARAM_GROUPS[g]}
    return [p for p in INTERIOR_PARAMS if p in names]


def _dropped(result, calib):
    return [p for p in result.free_params if p not in calib]


def _messages(tests, kept):
    out = []
    for g in kept:
        t = [t for t in tests if t.group == g][-1]
        out.append(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "lens model: {group} estimated (significant: F = {f:.1f}, p = {p:.2g}, "
            "camera '{camera}')"), group=g, f=t.statistic, p=t.p_value, camera=t.camera))
    for t in tests:
        if t.reason == "too correlated" and t.group not in kept:
            out.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "lens model: {group} left out: its parameters cannot be told apart from the "
                "others with these photos ({pair} correlated {rho:.4f})"),
                group=t.group, pair=t.correlated_with, rho=t.max_correlation))
    return out
