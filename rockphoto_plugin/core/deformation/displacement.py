"""Displacement of each target between two epochs in a common frame.

d = x_b - x_a after alignment, S-transformed to the datum of the stable
points (:func:`alignment.s_transform`), so its covariance contains the
uncertainty of the alignment itself.  Cofactor Q_d = S (Q_a + Q_b) S^T,
Q = C / sigma0^2 per epoch; a-posteriori covariance C_d = s0^2 Q_d with the
pooled variance factor s0^2 = (r_a s_a^2 + r_b s_b^2) / (r_a + r_b).

Tests per target (3 degrees of freedom):
  a-priori    T = d^T Q_d^-1 d            ~ chi^2(3)
  a-posteriori F = d^T Q_d^-1 d / (3 s0^2) ~ F(3, r_a + r_b)
Minimal detectable displacement (Baarda): non-centrality lambda0 with
P(chi^2(3, lambda0) > chi^2_{1-alpha}(3)) = power; along unit direction e
MDD(e) = sqrt(lambda0 / (e^T C_d^-1 e)); the worst direction gives
MDD_max = sqrt(lambda0 * lambda_max(C_d)).

Trend and plunge (face frame, Y assumed vertical up -- true only if the
reference frame is levelled): the horizontal plane is X-Z.  Trend is the
azimuth of the horizontal projection, clockwise seen from above, measured
from -Z (into the face) towards +X (right): trend = atan2(dX, -dZ).  With
``north_azimuth`` = the true azimuth of -Z the trend becomes a compass
azimuth.  A vector falling out of the face has trend 180 (+north_azimuth).
Plunge is positive downward: plunge = asin(-dY / |d|).

Family-wise control (``familywise``): the m targets of one displacement set
(one pair of epochs) are one family of m tests.  Testing each at alpha gives a
family-wise false-alarm rate of 1 - (1 - alpha)^m (87 % for 40 stable
targets at alpha = 0.05): nearly every epoch would raise an alarm on some
stable target.  ``holm`` (default) and ``bonferroni`` adjust the per-target
p-values so that P(any stable target flagged) <= alpha under any dependence
between the tests (the S-transformation correlates them):
  bonferroni  p_adj = min(1, m p)
  holm        p_(1) <= ... <= p_(m):  p_adj(i) = max_{j<=i} min(1, (m-j+1) p_(j))
and a target is significant when p_adj <= alpha; ``none`` keeps the
per-target test (p_adj = p).  The raw p-value, the adjusted one and the
per-target decision are all kept.  The MDD consistent with the family-wise
test is the MDD at the level alpha/m (non-centrality lambda0(alpha/m)): any
target whose p <= alpha/m is flagged by Holm and Bonferroni alike, so a
single moving target of that size is detected with at least the stated
power whatever the other targets do (Holm can only be more powerful when
several targets move).  It is reported beside the per-test MDD and used for
the "survey cannot support this alarm" check of :mod:`rules`.
"""
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import optimize, stats

from rockphoto_plugin.core.deformation.alignment import (
    pooled_variance, s_transform)
from rockphoto_plugin.core.deformation.epochs import common_targets
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@lru_cache(maxsize=64)
def noncentrality(alpha=0.05, power=0.80, dof=3):
    """lambda0 of the MDD for a chi^2(dof) test at level alpha with this power."""
    crit = stats.chi2.ppf(1 - alpha, dof)
    return float(optimize.brentq(lambda lam: stats.ncx2.sf(crit, dof, lam) - power,
                                 1e-6, 1e3))


FAMILYWISE = ("holm", "bonferroni", "none")


def adjust_pvalues(p, method="holm"):
    """Family-wise adjusted p-values (see module doc); NaN p-values stay NaN
    and do not count in the family."""
    p = np.asarray(p, float)
    if method not in FAMILYWISE:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "familywise must be one of {value} (got {method!r})"),
                                 value=", ".join(FAMILYWISE), method=method))
    out = p.copy()
    ok = np.isfinite(p)
    m = int(ok.sum())
    if method == "none" or m == 0:
        return out
    q = p[ok]
    if method == "bonferroni":
        out[ok] = np.minimum(1.0, m * q)
        return out
    order = np.argsort(q, kind="stable")
    steps = np.minimum(1.0, (m - np.arange(m)) * q[order])
    adj = np.empty(m)
    adj[order] = np.maximum.accumulate(steps)
    out[ok] = adj
    return out


def familywise_levels(p, alpha, method="holm"):
    """Per-target level at which each test is compared: alpha/m (Bonferroni),
    alpha/(m - rank + 1) (Holm step of the target), alpha (none)."""
    p = np.asarray(p, float)
    m = max(int(np.isfinite(p).sum()), 1)
    if method == "none":
        return np.full(p.shape, float(alpha))
    if method == "bonferroni":
        return np.full(p.shape, alpha / m)
    rank = np.empty(len(p), int)
    rank[np.argsort(np.where(np.isfinite(p), p, np.inf), kind="stable")] = np.arange(len(p))
    return alpha / np.maximum(m - rank, 1)


def trend_plunge(d, north_azimuth=0.0):
    """(trend_deg, plunge_deg) of vectors d (n,3) in the face frame, see module doc."""
    d = np.atleast_2d(np.asarray(d, float))
    n = np.linalg.norm(d, axis=1)
    trend = (np.degrees(np.arctan2(d[:, 0], -d[:, 2])) + north_azimuth) % 360.0
    with np.errstate(invalid="ignore", divide="ignore"):
        plunge = np.degrees(np.arcsin(np.clip(-d[:, 1] / n, -1, 1)))
    trend = np.where(n > 0, trend, np.nan)
    return trend, plunge


def vector_from_trend_plunge(trend, plunge, north_azimuth=0.0):
    """Unit vector in the face frame from trend/plunge (inverse of trend_plunge)."""
    tr = np.radians(np.asarray(trend, float) - north_azimuth)
    pl = np.radians(np.asarray(plunge, float))
    return np.stack([np.cos(pl) * np.sin(tr), -np.sin(pl), -np.cos(pl) * np.cos(tr)], -1)


@dataclass
class Displacements:
    targets: list
    d: np.ndarray           # (n,3) m
    Q: np.ndarray           # (3n,3n) cofactor, S-transformed
    C: np.ndarray           # (3n,3n) a-posteriori covariance
    s2: float
    f: int
    test: str
    alpha: float
    power: float
    test_value: np.ndarray
    critical: float
    p_value: np.ndarray
    significant: np.ndarray
    magnitude: np.ndarray
    sigma_magnitude: np.ndarray
    mdd_max: np.ndarray
    mdd_dir: np.ndarray
    trend: np.ndarray
    plunge: np.ndarray
    stable: list
    familywise: str = "none"
    p_adjusted: np.ndarray = None            # family-wise adjusted p-values
    significant_unadjusted: np.ndarray = None   # per-target test at alpha
    critical_familywise: np.ndarray = None   # critical value at each target's level
    alpha_familywise: float = None           # alpha/m (none: alpha), level of the MDD
    mdd_familywise: np.ndarray = None        # MDD (worst direction) at alpha_familywise
    mdd_familywise_dir: np.ndarray = None    # ... along the displacement direction

    def block(self, i, which="C"):
        M = self.C if which == "C" else self.Q
        return M[3 * i:3 * i + 3, 3 * i:3 * i + 3]

    def index(self):
        return {t: i for i, t in enumerate(self.targets)}


def _mdd(Cb, e, alpha, power):
    lam0 = noncentrality(alpha, power, 3)
    mdd_dir = np.sqrt(lam0 / np.einsum("ni,nij,nj->n", e, np.linalg.inv(Cb), e))
    mdd_max = np.sqrt(lam0 * np.linalg.eigvalsh(Cb)[:, -1])
    return mdd_max, mdd_dir


def point_tests(d, Qb, s2, f, alpha=0.05, test="F", power=0.80, familywise=None):
    """Per-point 3-DOF tests; d (n,3), Qb (n,3,3) cofactor blocks.

    Without ``familywise`` returns the per-target tests (val, crit, p, sig, mag,
    sig_mag, mdd_max, mdd_dir); with it a dict of those plus the family-wise
    quantities (p_adjusted, significant = p_adjusted <= alpha,
    significant_unadjusted, critical_familywise, alpha_familywise,
    mdd_familywise, mdd_familywise_dir)."""
    Pb = np.linalg.inv(Qb)
    omega = np.einsum("ni,nij,nj->n", d, Pb, d)
    if test == "chi2" or f <= 0:
        val = omega
        crit = float(stats.chi2.ppf(1 - alpha, 3))
        p = stats.chi2.sf(omega, 3)
        ppf = lambda a: stats.chi2.ppf(1 - a, 3)        # noqa: E731
    else:
        val = omega / (3 * s2)
        crit = float(stats.f.ppf(1 - alpha, 3, f))
        p = stats.f.sf(val, 3, f)
        ppf = lambda a: stats.f.ppf(1 - a, 3, f)        # noqa: E731
    Cb = s2 * Qb
    mag = np.linalg.norm(d, axis=1)
    e = np.where(mag[:, None] > 0, d / np.where(mag > 0, mag, 1)[:, None], [1.0, 0, 0])
    sig_mag = np.sqrt(np.einsum("ni,nij,nj->n", e, Cb, e))
    mdd_max, mdd_dir = _mdd(Cb, e, alpha, power)
    if familywise is None:
        return val, crit, p, val > crit, mag, sig_mag, mdd_max, mdd_dir
    p_adj = adjust_pvalues(p, familywise)
    m = max(len(p), 1)
    a_fw = float(alpha) if familywise == "none" else alpha / m
    if a_fw == alpha:
        mdd_fw, mdd_fw_dir = mdd_max, mdd_dir
    else:
        mdd_fw, mdd_fw_dir = _mdd(Cb, e, a_fw, power)
    return {"test_value": val, "critical": crit, "p_value": p,
            "significant": p_adj <= alpha, "significant_unadjusted": val > crit,
            "p_adjusted": p_adj,
            "critical_familywise": ppf(familywise_levels(p, alpha, familywise)),
            "alpha_familywise": a_fw, "magnitude": mag, "sigma_magnitude": sig_mag,
            "mdd_max": mdd_max, "mdd_dir": mdd_dir, "mdd_familywise": mdd_fw,
            "mdd_familywise_dir": mdd_fw_dir}


def displacements(a, b, stable, u, alpha=0.05, test="F", power=0.80,
                  north_azimuth=0.0, targets=None, familywise="holm"):
    """Displacements b - a of the common targets; a and b in the same frame
    (b already aligned), datum = the stable points (S-transformation).
    ``familywise``: holm (default), bonferroni or none over the targets of
    this pair of epochs (module doc); ``significant`` is the adjusted decision."""
    if familywise not in FAMILYWISE:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "familywise must be one of {value} (got {familywise!r})"),
                                 value=", ".join(FAMILYWISE), familywise=familywise))
    names = targets if targets is not None else common_targets(a, b)
    ia, ib = a.index(), b.index()
    sa = [ia[t] for t in names]
    sb = [ib[t] for t in names]
    d = b.xyz[sb] - a.xyz[sa]
    Qb = a.cofactor[sa] + b.cofactor[sb]
    stable_set = set(stable)
    mask = np.array([t in stable_set for t in names])
    u_eff = u
    dS, QS = s_transform(d, Qb, a.xyz[sa], mask, u_eff)
    s2, f = pooled_variance(a, b)
    if f <= 0:
        test = "chi2"
    n = len(names)
    blocks = np.array([QS[3 * i:3 * i + 3, 3 * i:3 * i + 3] for i in range(n)])
    r = point_tests(dS, blocks, s2, f, alpha, test, power, familywise)
    tr, pl = trend_plunge(dS, north_azimuth)
    return Displacements(targets=list(names), d=dS, Q=QS, C=s2 * QS, s2=s2, f=f, test=test,
                         alpha=alpha, power=power, trend=tr, plunge=pl,
                         stable=[t for t in names if t in stable_set],
                         familywise=familywise, **r)
