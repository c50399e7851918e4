"""Time series and velocity of targets over all epochs.

Velocity: generalised least squares line x_k = a + v t_k per target through
its aligned positions (reference frame), each epoch weighted by its own
3x3 covariance (epochs independent; alignment uncertainty neglected).

Window quantities (rules, Table 5.1.2 "10 mm in 30 days"): for the latest
epoch k and a window W, the base epoch j is the latest epoch at least W days
before t_k (or the first epoch if none is); the displacement over the window
is |x_k - x_j| * min(1, W / span) -- scaled to the window when the epochs are
further apart than W (constant velocity assumed), unscaled when the whole
series is shorter than W.
"""
import numpy as np


def days_between(t0, t1):
    return (t1 - t0).total_seconds() / 86400.0


def velocity(times_days, xyz, cov):
    """GLS velocity of one target: times (m,), xyz (m,3), cov (m,3,3).
    Returns dict v (3,), Cv (3,3), speed, sigma_speed (m/day)."""
    t = np.asarray(times_days, float)
    if len(t) < 2:
        return None
    tm = t.mean()
    N = np.zeros((6, 6))
    b = np.zeros(6)
    for tk, xk, ck in zip(t - tm, xyz, cov):
        P = np.linalg.inv(ck)
        A = np.hstack([np.eye(3), tk * np.eye(3)])
        N += A.T @ P @ A
        b += A.T @ P @ xk
    Ninv = np.linalg.inv(N)
    sol = Ninv @ b
    v = sol[3:]
    Cv = Ninv[3:, 3:]
    resid = [xk - sol[:3] - tk * v for tk, xk in zip(t - tm, xyz)]
    chi2 = float(sum(r @ np.linalg.solve(c, r) for r, c in zip(resid, cov)))
    speed = float(np.linalg.norm(v))
    e = v / speed if speed > 0 else np.array([1.0, 0, 0])
    return {"v": v, "Cv": Cv, "speed": speed, "sigma_speed": float(np.sqrt(e @ Cv @ e)),
            "chi2": chi2, "dof": 3 * (len(t) - 2)}


def window_base(times_days, k, window_days):
    """(j, span_days, scale) for the window ending at epoch k (see module doc)."""
    t = np.asarray(times_days, float)
    cand = [j for j in range(k) if t[j] <= t[k] - window_days + 1e-9]
    j = cand[-1] if cand else 0
    span = t[k] - t[j]
    scale = min(1.0, window_days / span) if span > 0 else 1.0
    return j, float(span), float(scale)
