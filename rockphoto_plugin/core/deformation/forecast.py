"""Failure-time forecast by the inverse-velocity method (Fukuzono 1985).

In the accelerating (tertiary creep) phase 1/v decreases linearly with time
(Fukuzono's alpha = 2): 1/v = a + b t, failure at t_f = -a / b (b < 0).

1. smoothing: velocity over ``smooth`` intervals,
   v_i = (d_{i+k} - d_i) / (t_{i+k} - t_i) at the interval midpoint;
2. accelerating phase: from the last minimum of the smoothed velocity to
   the end; refused unless it has ``min_points`` velocities, all positive,
   and the slope of 1/v is significantly negative (one-sided t-test, 5 %);
3. fit of 1/v on t by iteratively reweighted least squares,
   var(1/v) ~ var(v) / v^4, so w_i = (t_{i+k}-t_i)^2 * yhat_i^-4;
4. prediction interval of t_f: parametric bootstrap -- the displacement
   model d(t) = c + ln(a + b t) / b of the phase plus N(0, s^2) noise
   (s from its residuals), the whole procedure (steps 1, 3) repeated;
   basic-bootstrap interval (2 t_f - q_hi, 2 t_f - q_lo), unbounded above
   when replicates stop accelerating;
5. :func:`forecast_history` refits at each new epoch.
"""
import numpy as np
from scipy import stats

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def _velocities(t, d, k):
    dt = t[k:] - t[:-k]
    v = (d[..., k:] - d[..., :-k]) / dt
    return 0.5 * (t[k:] + t[:-k]), v, dt


def _fit_inv(tm, v, dt, iters=3):
    """IRLS line 1/v = a + b t; v (..., m) allowed (vectorised over replicates);
    non-positive velocities get zero weight."""
    pos = v > 0
    y = np.where(pos, 1.0 / np.where(pos, v, 1.0), 0.0)
    w = pos.astype(float)
    for _ in range(iters):
        sw = w.sum(-1)
        tb = (w * tm).sum(-1) / sw
        yb = (w * y).sum(-1) / sw
        b = (w * (tm - tb[..., None]) * (y - yb[..., None])).sum(-1) / \
            (w * (tm - tb[..., None]) ** 2).sum(-1)
        a = yb - b * tb
        yhat = a[..., None] + b[..., None] * tm
        yhat = np.maximum(yhat, 0.05 * np.abs(y).max(-1, keepdims=True) + 1e-12)
        w = np.where(pos, dt ** 2 / yhat ** 4, 0.0)
        w = w / w.max(-1, keepdims=True)
    return a, b, w, y


def _refuse(reason, n_used=0, **extra):
    out = {"accelerating": False, "failure_time": None, "lower": None, "upper": None,
           "points_used": int(n_used), "reason": reason}
    out.update(extra)
    return out


def forecast(t_days, disp_m, smooth=2, min_points=4, level=0.90, n_boot=400,
             seed=0, interval="basic"):
    """Fukuzono forecast; times in days (any origin), displacement in m.

    Returns dict: accelerating, failure_time, lower, upper (days, same origin),
    points_used, reason, and fit details."""
    t = np.asarray(t_days, float)
    d = np.asarray(disp_m, float)
    if t.ndim != 1 or t.shape != d.shape:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "time and displacement must be equal-length lists")))
    if np.any(np.diff(t) <= 0):
        k = int(np.argmax(np.diff(t) <= 0)) + 1
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "times must increase strictly (row {row})"),
                                 row=int(k + 1)), field="time")
    k = int(smooth)
    if k < 1:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "smooth must be >= 1")),
                         field="smooth")
    if len(t) < min_points + k:
        return _refuse(Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "too few epochs: {n} (need at least {n2} for {min_points} "
                               "smoothed velocities)"),
                               n=len(t), n2=int(min_points + k), min_points=int(min_points)))
    tm, v, dt = _velocities(t, d, k)
    onset = int(len(v) - 1 - np.argmin(v[::-1]))       # last minimum
    sel = slice(onset, None)
    tms, vs, dts = tm[sel], v[sel], dt[sel]
    n = len(vs)
    if n < min_points:
        return _refuse(Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "not accelerating: the velocity reached its minimum {n} epoch(s) "
                               "before the end; need {min_points} velocities in the accelerating "
                               "phase"),
                               n=int(n), min_points=int(min_points)), n)
    if (vs > 0).sum() < min_points or vs[-1] <= 0:
        return _refuse(Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "displacement not increasing in the latest phase (velocity <= 0)")),
                       n)
    a, b, w, y = _fit_inv(tms, vs, dts)
    # significance of the slope (weighted regression, one-sided b < 0)
    yhat = a + b * tms
    sw = w.sum()
    tb = (w * tms).sum() / sw
    s2 = (w * (y - yhat) ** 2).sum() / max(n - 2, 1)
    se_b = np.sqrt(s2 / (w * (tms - tb) ** 2).sum())
    p = float(stats.t.cdf(b / se_b, max(n - 2, 1))) if se_b > 0 else (0.0 if b < 0 else 1.0)
    fit = {"intercept": float(a), "slope": float(b), "slope_p_value": p,
           "onset_time": float(tms[0]), "smooth": k, "level": level}
    if not (b < 0 and p < 0.05):
        return _refuse(Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "not accelerating: slope of inverse velocity is not significantly "
                               "negative (slope {b:.3g}, p = {p:.3g})"),
                               b=b, p=p), n, fit=fit)
    tf = -a / b
    # parametric bootstrap in displacement space over the phase
    i0 = onset
    tt, dd = t[i0:], d[i0:]
    arg = a + b * tt
    if np.any(arg <= 0):
        arg = np.maximum(arg, 1e-12)
    g = np.log(arg) / b
    c = float(np.mean(dd - g))
    resid = dd - (c + g)
    s = float(np.sqrt((resid ** 2).sum() / max(len(dd) - 3, 1)))
    rng = np.random.default_rng(seed)
    dstar = (c + g)[None, :] + rng.normal(0, s, (n_boot, len(dd)))
    _tmb, vb, dtb = _velocities(tt, dstar, k)
    ok = (vb > 0).sum(axis=1) >= 3
    tfs = np.full(n_boot, np.inf)
    if ok.any():
        ab, bb, _w, _y = _fit_inv(_tmb, vb[ok], dtb)
        tfs[ok] = np.where(bb < 0, -ab / np.where(bb < 0, bb, -1), np.inf)
    # replicates that stop accelerating -> failure time unbounded
    srt = np.sort(tfs)
    lo_q = srt[int(np.floor((1 - level) / 2 * (n_boot - 1)))]
    hi_q = srt[int(np.ceil((1 + level) / 2 * (n_boot - 1)))]
    if interval == "percentile":
        lower, upper = lo_q, hi_q
    else:
        lower = 2 * tf - hi_q if np.isfinite(hi_q) else -np.inf
        upper = 2 * tf - lo_q
    lower = max(lower, t[-1]) if np.isfinite(lower) else t[-1]
    if not np.isfinite(hi_q):
        upper = np.inf
    reason = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                       "accelerating: inverse velocity decreasing linearly"))
    if tf < t[-1]:
        reason = Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "{reason}; the fitted failure time precedes the last observation"),
            reason=reason)
    fit.update({"noise_m": s, "bootstrap": int(n_boot),
                "bootstrap_unbounded_fraction": float(np.mean(~np.isfinite(tfs)))})
    return {"accelerating": True, "failure_time": float(tf), "lower": float(lower),
            "upper": float(upper), "points_used": int(n + k), "reason": reason,
            "fit": fit}


def forecast_history(t_days, disp_m, **kw):
    """Refit at each new epoch: list of (t_last, result)."""
    t = np.asarray(t_days, float)
    d = np.asarray(disp_m, float)
    out = []
    start = kw.get("min_points", 4) + kw.get("smooth", 2)
    for m in range(start, len(t) + 1):
        out.append((float(t[m - 1]), forecast(t[:m], d[:m], **kw)))
    return out
