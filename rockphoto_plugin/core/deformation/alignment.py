"""Alignment of an epoch onto the reference epoch on stable points.

* :func:`fit_similarity` -- the seed's SVD method, eqs. (5.3.1)-(5.3.11):
  centroids (5.3.1), reduction (5.3.2), scale ratio s = sqrt(sum|X|^2/sum|Y|^2)
  (5.3.3, 5.3.4), A = sum X_i Y_i^T = U L V^T (5.3.6, 5.3.7), R = U V^T (5.3.10)
  with a reflection guard (det R = +1), x_i = s R (y_i - y_g) + x_g (5.3.11).
* :func:`s_transform` -- S-transformation (Baarda) of a difference vector and
  its covariance into the datum defined by the stable points:
  S = I - H (H^T W H)^-1 H^T W, H the linearised 6/7-parameter Helmert
  design, W selecting the datum points.
* :func:`congruency` -- global congruency test of the reference points,
  Omega = min_theta (d - H theta)^T P (d - H theta), h = 3m - u degrees of
  freedom; a-priori chi^2(h) or a-posteriori F(h, f) with Omega/(h s0^2).
* :func:`align` -- the above with iterative identification of unstable
  reference points (remove the point whose removal lowers Omega most and
  repeat until congruent), every step reported.

Covariances are per-point 3x3 blocks (cross-point covariances not available
from the adjustment, see :mod:`epochs`), so P is block-diagonal; that is why
the automatic alignment is the similarity (7 parameters) even when the
epochs' scale is defined (:func:`choose_dof`).
"""
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.deformation.epochs import Epoch, common_targets
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class Transform:
    """x_ref = s R y + t."""
    s: float
    R: np.ndarray
    t: np.ndarray

    def apply(self, y):
        return self.s * (np.asarray(y) @ self.R.T) + self.t

    def apply_cov(self, c):
        return self.s ** 2 * np.einsum("ij,njk,lk->nil", self.R, c, self.R)

    def to_dict(self):
        return {"scale": float(self.s), "rotation": self.R.tolist(),
                "translation_m": self.t.tolist(),
                "equation": "x_ref = scale * rotation @ y + translation"}


def fit_similarity(x, y, scale=True):
    """Seed (5.3.1)-(5.3.11): Transform mapping points y onto x (n,3)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    xg = x.mean(axis=0)                         # (5.3.1)
    yg = y.mean(axis=0)
    X = x - xg                                  # (5.3.2)
    Y = y - yg
    s = float(np.sqrt((X * X).sum() / (Y * Y).sum())) if scale else 1.0   # (5.3.3)
    Y = s * Y                                   # (5.3.4)
    A = X.T @ Y                                 # A = sum X_i Y_i^T  (5.3.6)
    U, _lam, Vt = np.linalg.svd(A)              # A = U L V^T  (5.3.7)
    D = np.diag([1.0, 1.0, np.sign(np.linalg.det(U @ Vt)) or 1.0])  # reflection guard
    R = U @ D @ Vt                              # R = U V^T  (5.3.10)
    t = xg - s * R @ yg                         # x = s R (y - y_g) + x_g  (5.3.11)
    return Transform(s, R, t)


def helmert_design(p, u):
    """Linearised Helmert design (3n, u): translation, small rotation, scale."""
    p = np.asarray(p, float)
    n = len(p)
    H = np.zeros((3 * n, u))
    for i, (a, b, c) in enumerate(p):
        r = slice(3 * i, 3 * i + 3)
        H[r, 0:3] = np.eye(3)
        # omega x p = -[p]x omega
        H[r, 3:6] = -np.array([[0, -c, b], [c, 0, -a], [-b, a, 0]])
        if u == 7:
            H[r, 6] = (a, b, c)
    return H


def _block_diag(blocks):
    n = len(blocks)
    M = np.zeros((3 * n, 3 * n))
    for i, b in enumerate(blocks):
        M[3 * i:3 * i + 3, 3 * i:3 * i + 3] = b
    return M


def s_transform(d, Q, p, datum_mask, u):
    """S-transformation of differences d (n,3) with covariance Q (3n,3n or
    n,3,3 blocks) to the datum of the points where datum_mask is True.
    Returns (d_S (n,3), Q_S (3n,3n))."""
    d = np.asarray(d, float)
    Qf = _block_diag(Q) if np.ndim(Q) == 3 else np.asarray(Q, float)
    p = np.asarray(p, float)
    c = p[datum_mask].mean(axis=0)
    H = helmert_design(p - c, u)
    w = np.repeat(np.asarray(datum_mask, float), 3)
    HtW = H.T * w
    N = HtW @ H
    S = np.eye(3 * len(p)) - H @ np.linalg.solve(N, HtW)
    dS = (S @ d.reshape(-1)).reshape(-1, 3)
    QS = S @ Qf @ S.T
    return dS, QS


def _omega_parts(d, Qb, p, u):
    """Omega and the decrease of Omega when each point is left out."""
    P = np.linalg.inv(Qb)                           # (m,3,3)
    c = p.mean(axis=0)
    H = helmert_design(p - c, u).reshape(len(p), 3, u)
    PH = np.einsum("nij,njk->nik", P, H)            # (m,3,u)
    Pd = np.einsum("nij,nj->ni", P, d)
    Ni = np.einsum("nji,njk->nik", H, PH)           # H_i^T P_i H_i
    gi = np.einsum("nji,nj->ni", H, Pd)
    qi = np.einsum("ni,ni->n", d, Pd)
    N, g, q = Ni.sum(0), gi.sum(0), qi.sum()
    omega = float(q - g @ np.linalg.solve(N, g))
    dec = np.empty(len(p))
    for i in range(len(p)):
        Nr, gr = N - Ni[i], g - gi[i]
        try:
            om_i = q - qi[i] - gr @ np.linalg.solve(Nr, gr)
        except np.linalg.LinAlgError:
            om_i = np.inf
        dec[i] = omega - om_i
    return omega, dec


def pooled_variance(a, b):
    """Pooled a-posteriori variance factor and its degrees of freedom."""
    f = int(a.redundancy) + int(b.redundancy)
    if f <= 0:
        return 1.0, 0
    return (a.redundancy * a.sigma0 ** 2 + b.redundancy * b.sigma0 ** 2) / f, f


def test_statistic(omega, h, s2, f, alpha, test):
    """(value, critical, p_value) of the chi^2 (a priori) or F (a posteriori) test."""
    if test == "chi2" or f <= 0:
        return omega, float(stats.chi2.ppf(1 - alpha, h)), float(stats.chi2.sf(omega, h))
    v = omega / (h * s2)
    return v, float(stats.f.ppf(1 - alpha, h, f)), float(stats.f.sf(v, h, f))


def choose_dof(ref, ep, transform):
    """The alignment's kind and parameters.  ``auto`` is the similarity (7),
    whether or not the epochs' scale is defined: each epoch's scale comes
    from its own scale bars or control and its error is one error common to
    every target (on the simulated slope of ``site_with_renumbered_targets``
    one 14 m bar gives each epoch a scale error of ~1e-4, ~3 mm at the edge
    of the face, as large as the targets' σ).  The per-target 3×3 blocks
    carry that error in each target's σ but not its correlation between
    targets; only an S-transformation that also takes out the scale leaves
    a remainder for which the block-diagonal approximation is conservative
    (:mod:`epochs`).  With ``rigid`` the scale difference of the two epochs
    stays in the differences of the stable points, the congruency test
    rejects stable points one by one (none singled out by its own test)
    and the datum left on the survivors flags stable targets as moved: 5 of
    40 simulated pairs, 29 false alarms, against 2 and 2 for the similarity
    (the nominal 5 %), with the same detection and MDD (12.2 / 12.3 mm).
    ``rigid`` is kept for a frame whose scale is known far better than the
    targets' σ over the face."""
    if transform == "auto":
        transform = "similarity"
    if transform not in ("rigid", "similarity"):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "transform must be auto, rigid or similarity")), field="transform")
    return transform, (6 if transform == "rigid" else 7)


@dataclass
class Alignment:
    epoch: Epoch              # the epoch in the reference frame (all its targets)
    transform: Transform
    kind: str                 # rigid | similarity
    u: int
    stable: list
    rejected: list = field(default_factory=list)
    steps: list = field(default_factory=list)
    test: dict = field(default_factory=dict)
    s2: float = 1.0
    f: int = 0
    warnings: list = field(default_factory=list)

    def to_dict(self):
        return {"epoch": self.epoch.label, "path": self.epoch.path,
                "transformation_kind": self.kind, "parameters": self.u,
                "reference_points_used": list(self.stable),
                "rejected_unstable": self.rejected,
                "congruency_test": self.test, "steps": self.steps,
                "passed": bool(self.test.get("passed")),
                "transformation": self.transform.to_dict(),
                "pooled_variance_factor": self.s2, "dof": self.f,
                "warnings": self.warnings}


def _check_geometry(p, u, path):
    c = p - p.mean(axis=0)
    sv = np.linalg.svd(c, compute_uv=False)
    if len(p) < 3 or sv[1] < 1e-6 * max(sv[0], 1e-12):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "reference points are collinear or coincident: the "
                                 "{u}-parameter alignment is not determined"),
                                 u=int(u)), path=path, field="target")


def align(ref, ep, stable="auto", transform="auto", alpha=0.05, test="F",
          min_points=4):
    """Align ``ep`` onto ``ref`` (seed 5.3.1-5.3.11) on stable points.

    ``stable``: "auto" (all common points, unstable ones identified and
    removed) or a list of target names used as given (tested, not pruned).
    """
    kind, u = choose_dof(ref, ep, transform)
    common = common_targets(ref, ep)
    if stable == "auto" or stable is None:
        cand, auto = common, True
    else:
        missing = [t for t in stable if t not in common]
        if missing:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "reference point(s) {value} not in both epochs"),
                                     value=",".join(missing)), path=ep.path, field="stable")
        cand, auto = list(stable), False
    if len(cand) < min_points:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "too few common points to align: {n} (need at least "
                                 "{min_points}; reference {label}, epoch {label2})"),
                                 n=len(cand), min_points=int(min_points), label=ref.label,
                                 label2=ep.label),
                         path=ep.path, field="target")
    s2, f = pooled_variance(ref, ep)
    if f <= 0:
        test = "chi2"
    ir, ie = ref.index(), ep.index()
    current = list(cand)
    steps, rejected, warnings = [], [], []
    while True:
        xr = ref.xyz[[ir[t] for t in current]]
        ye = ep.xyz[[ie[t] for t in current]]
        _check_geometry(xr, u, ep.path)
        T = fit_similarity(xr, ye, scale=(u == 7))
        d = T.apply(ye) - xr
        Qb = ref.cofactor[[ir[t] for t in current]] + \
            T.apply_cov(ep.cofactor[[ie[t] for t in current]])
        omega, dec = _omega_parts(d, Qb, xr, u)
        h = 3 * len(current) - u
        val, crit, pval = test_statistic(omega, h, s2, f, alpha, test)
        step = {"points": len(current), "omega": omega, "dof_h": h, "test": test,
                "test_value": val, "critical_value": crit, "p_value": pval,
                "passed": bool(val <= crit),
                "rms_residual_m": float(np.sqrt((d * d).sum() / len(current)))}
        steps.append(step)
        if val <= crit or not auto:
            break
        if len(current) - 1 < min_points:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "no congruent set of at least {min_points} reference points "
                                    "found; the alignment uses the last {n} points and is "
                                    "unreliable"),
                                    min_points=int(min_points), n=len(current)))
            break
        k = int(np.argmax(dec))
        pt_val, pt_crit, pt_p = test_statistic(max(dec[k], 0.0), 3, s2, f, alpha, test)
        rej = {"target": current[k], "omega_decrease": float(dec[k]),
               "point_test_value": pt_val, "point_critical_value": pt_crit,
               "point_p_value": pt_p,
               "residual_m": [float(v) for v in d[k]],
               "global_test_value_before": val}
        rejected.append(rej)
        step["removed"] = current[k]
        del current[k]
    if not step["passed"]:
        if not auto:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "congruency test failed on the named reference points: at "
                                    "least one of them moved (use --stable auto to identify it)")))
    aligned = Epoch(list(ep.targets), T.apply(ep.xyz), T.apply_cov(ep.cov),
                    ep.sigma0, ep.redundancy, ep.datum, ep.scale_defined, ep.time,
                    ep.label, ep.path, dict(ep.summary))
    testd = dict(step)
    testd.pop("removed", None)
    testd["alpha"] = alpha
    return Alignment(aligned, T, kind, u, current, rejected, steps, testd, s2, f, warnings)
