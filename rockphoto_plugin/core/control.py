"""Control points as observations (seed 3.4): the datum their geometry can
give, and their agreement with the free network.

A control datum rests on the control coordinates, so a wrong coordinate or
a weak layout spoils every point.  Before the controlled adjustment:

* :func:`check_geometry` refuses control that cannot fix the 7 datum
  parameters (fewer than three points, points on one line);
* :func:`check_against_network` fits the control to the free network (the
  same photos, inner constraints) by a weighted similarity transformation,
  tests every control point (χ² of its 3D residual against its covariance,
  the control's σ plus the free network's), identifies a wrong point by
  leaving each out in turn, and measures how well the control fixes the
  network (the datum's own σ propagated to every target).
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np
from scipy import special

from .datum import fit_similarity, null_space_blocks
from .errors import AdjustmentError
from .rotation import small_rotation
from rockphoto_plugin.core.messages import Message, MessageList, QT_TRANSLATE_NOOP

#: control points closer to one line than this fraction of their extent are
#: refused: they leave the rotation about that line undetermined
COLLINEAR_LIMIT = 1e-3
#: a control set whose wrong point cannot be identified is refused rather
#: than used when its residuals exceed their σ this many times (RMS) and its
#: worst residual exceeds this fraction of the control's extent: a typo or a
#: misnamed point, not a precision problem (DBAT's calibration sheet, 0.7 mm
#: out of flat over 1 m, is reported, not refused).  Used anyway, such control
#: would only make data snooping reject the photos' rays of the control points.
GROSS_FACTOR = 10.0
GROSS_FRACTION = 0.002
#: the control fixes the network weakly when its datum σ at some target
#: exceeds the network's median internal σ this many times
WEAK_FACTOR = 10.0


def chi2_limit(critical_value, dof=3):
    """The χ² limit of a dof-dimensional test with the false-alarm rate of
    the two-sided normal test |w| > critical_value (data snooping)."""
    alpha = 2.0 * special.ndtr(-critical_value)      # scipy.stats.norm.sf, without
    return float(special.chdtri(dof, alpha))          # importing scipy.stats; chi2.isf


def _line_spread(xyz):
    """(RMS distance from the best-fitting line, extent) of points."""
    c = xyz - xyz.mean(axis=0)
    sv = np.linalg.svd(c, compute_uv=False) / np.sqrt(len(xyz))
    sv = np.r_[sv, np.zeros(3 - len(sv))]
    return float(np.hypot(sv[1], sv[2])), float(sv[0])


def check_geometry(names, xyz):
    """Refuse (AdjustmentError) control that cannot fix a 3D similarity
    datum: fewer than three points, or points on one line."""
    n = len(xyz)
    if n < 3:
        raise AdjustmentError(
            Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "{n} control point(s) ({value}) cannot fix the datum: three or more not on "
                    "one line are needed (or use --datum inner-points with scale bars)"),
                    n=int(n), value=", ".join(names) or "none"))
    lateral, extent = _line_spread(np.asarray(xyz, float))
    if lateral < COLLINEAR_LIMIT * max(extent, 1e-12):
        raise AdjustmentError(
            Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "the control points {points} lie on one line ({lateral:.3g} m from a line "
                    "over {x:.3g} m): they do not fix the rotation about it; add a control point "
                    "away from that line, or use --datum inner-points with scale bars"),
                    points=", ".join(names), lateral=lateral, x=2 * extent))


@dataclass
class ControlCheck:
    """The control's agreement with the free network."""
    names: List[str]
    residual_m: np.ndarray          # (n, 3) control − transformed free network, m
    test: np.ndarray                # (n,) χ²(3) of each residual
    limit: float
    scale: float                    # similarity scale free network → control
    rejected: List[str] = field(default_factory=list)
    warnings: List[str] = field(default_factory=list)
    transform: tuple = None         # (s, R, c_src, c_dst) free → control frame
    datum_sigma_max_m: float = float("nan")

    def summary(self):
        rej = set(self.rejected)
        return [{"target": n, "dX": float(v[0]), "dY": float(v[1]), "dZ": float(v[2]),
                 "test": float(t), "limit": round(self.limit, 2), "rejected": n in rej}
                for n, v, t in zip(self.names, self.residual_m, self.test)]


def _fit(src, cov_src, dst, cov_dst, iterations=3):
    """Weighted similarity dst ≈ s R (src − cs) + cd: SVD start (seed
    5.3.1–5.3.11), then Gauss–Newton on the 7 parameters with the 3×3
    covariance of every residual.  Returns (transformed src, residuals,
    their covariance blocks, Cov(params), design blocks, transform)."""
    s, r, cs, cd = fit_similarity(src, dst)
    for _ in range(iterations):
        moved = s * (src - cs) @ r.T + cd
        c = cov_dst + s * s * np.einsum("ij,njk,lk->nil", r, cov_src, r)
        p = np.linalg.inv(c)
        a, _ = null_space_blocks(moved, np.zeros((0, 6)), True, moved.mean(axis=0))
        v = dst - moved
        n = np.einsum("nkd,nkl,nle->de", a, p, a)
        cov_x = np.linalg.inv(n)
        dx = cov_x @ np.einsum("nkd,nkl,nl->d", a, p, v)
        # apply the small similarity dx about the centroid of the moved points
        rot = small_rotation(dx[3:6])
        sc = np.exp(dx[6])
        cm = moved.mean(axis=0)
        r = rot @ r
        s = s * sc
        cd = sc * (cd - cm) @ rot.T + cm + dx[:3]
        if np.max(np.abs(dx)) < 1e-12:
            break
    moved = s * (src - cs) @ r.T + cd
    v = dst - moved
    c = cov_dst + s * s * np.einsum("ij,njk,lk->nil", r, cov_src, r)
    a, _ = null_space_blocks(moved, np.zeros((0, 6)), True, moved.mean(axis=0))
    p = np.linalg.inv(c)
    cov_x = np.linalg.inv(np.einsum("nkd,nkl,nle->de", a, p, a))
    return moved, v, c, cov_x, a, (s, r, cs, cd)


def _tests(v, c, cov_x, a):
    """χ² of each residual with the covariance of the residual, C − A Q Aᵀ."""
    cv = c - np.einsum("nkd,de,nle->nkl", a, cov_x, a)
    return np.array([float(vi @ np.linalg.pinv(ci, rcond=1e-10) @ vi) for vi, ci in zip(v, cv)])


def _deleted_test(src, cov_src, dst, cov_dst, i):
    """Fit without point i: (χ² of i's predicted residual, the others' χ²,
    i's residual against the others' fit)."""
    keep = np.arange(len(src)) != i
    _, v, c, cov_x, a, (s, r, cs, cd) = _fit(src[keep], cov_src[keep], dst[keep], cov_dst[keep])
    pred = s * (src[i] - cs) @ r.T + cd
    ai, _ = null_space_blocks(pred[None], np.zeros((0, 6)), True,
                              (s * (src[keep] - cs) @ r.T + cd).mean(axis=0))
    ci = cov_dst[i] + s * s * r @ cov_src[i] @ r.T + ai[0] @ cov_x @ ai[0].T
    d = dst[i] - pred
    return float(d @ np.linalg.inv(ci) @ d), _tests(v, c, cov_x, a), d


def check_against_network(names, free_xyz, free_cov, ctrl_xyz, ctrl_sigma, network_xyz,
                          network_sigma, critical_value=4.0):
    """Test the control against the free network and reject what the data
    can single out.  ``free_xyz``/``free_cov``: the control targets in the
    free network; ``ctrl_sigma``: their given σ (0 = fixed); ``network_xyz``
    and ``network_sigma`` (3D σ per target, free units): every well-determined
    target, to measure how well the control fixes them.  Raises
    AdjustmentError when the control is grossly wrong and the wrong point
    cannot be identified."""
    names = list(names)
    src = np.asarray(free_xyz, float)
    cov_src = np.asarray(free_cov, float)
    dst = np.asarray(ctrl_xyz, float)
    cov_dst = np.einsum("ni,ij->nij", np.asarray(ctrl_sigma, float) ** 2, np.eye(3))
    limit = chi2_limit(critical_value)
    keep = np.ones(len(names), bool)
    rejected, warnings = [], []
    while True:
        idx = np.flatnonzero(keep)
        _, v, c, cov_x, a, tr = _fit(src[idx], cov_src[idx], dst[idx], cov_dst[idx])
        t = _tests(v, c, cov_x, a)
        redundancy = 3 * len(idx) - 7
        if redundancy <= 0 or t.max() <= limit:
            break
        found = []
        if len(idx) >= 4:
            for k, i in enumerate(idx):
                rest = np.delete(idx, k)
                lateral, extent = _line_spread(dst[rest])
                if lateral < COLLINEAR_LIMIT * extent:
                    continue
                t_del, t_rest, d = _deleted_test(src[idx], cov_src[idx], dst[idx],
                                                 cov_dst[idx], k)
                if t_del > limit and (3 * len(rest) - 7 <= 0 or t_rest.max() <= limit):
                    found.append((t_del, i, d))
        variance_factor = float(np.sum(t) / max(redundancy, 1))
        if len(found) == 1:
            t_del, i, d = found[0]
            keep[i] = False
            rejected.append(names[i])
            warnings.append(
                Message(QT_TRANSLATE_NOOP(
                        "EngineMessages",
                        "control point '{names}' disagrees with the photogrammetric network and "
                        "the other control points by {value} (test {t_del:.3g} > {limit:.3g}); "
                        "it was used as a tie point only"),
                        names=names[i], value=_fmt_vec(d), t_del=t_del, limit=limit))
            continue
        worst = ", ".join("%s %s" % (names[idx[k]], _fmt_vec(v[k]))
                          for k in np.argsort(-t)[:4])
        why = (Message(QT_TRANSLATE_NOOP(
                   "EngineMessages",
                   "the wrong point cannot be identified with {n} control points"), n=len(idx))
               if len(found) == 0 else
               Message(QT_TRANSLATE_NOOP("EngineMessages", "{names} fit equally badly"),
                       names=MessageList(["'%s'" % names[i] for _, i, _ in found], " or ")))
        _, extent = _line_spread(dst[idx])
        if (variance_factor > GROSS_FACTOR ** 2 and
                np.max(np.linalg.norm(v, axis=1)) > GROSS_FRACTION * 2 * extent):
            raise AdjustmentError(
                Message(QT_TRANSLATE_NOOP(
                        "EngineMessages",
                        "the control points do not fit the photogrammetric network (residuals "
                        "{x:.3g} × their sigma; worst: {worst}): {why} — check their coordinates "
                        "and names"),
                        x=np.sqrt(variance_factor), worst=worst, why=why))
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the control points fit the photogrammetric network {x:.3g} × "
                                "worse than their sigma and the free network's precision predict "
                                "(worst: {worst}); check the control or give it realistic sigmas"),
                                x=np.sqrt(variance_factor), worst=worst))
        break
    # every control point, the rejected ones included, against the final fit
    s, r, cs, cd = tr
    residual = dst - (s * (src - cs) @ r.T + cd)
    cfull = cov_dst + s * s * np.einsum("ij,njk,lk->nil", r, cov_src, r)
    test = np.array([float(d @ np.linalg.inv(ci) @ d) for d, ci in zip(residual, cfull)])
    test[keep] = t
    check = ControlCheck(names, residual, test, limit, s, rejected, warnings, tr)
    _datum_strength(check, cov_x, network_xyz, network_sigma, src[keep], dst[keep])
    return check


def _datum_strength(check, cov_x, network_xyz, network_sigma, src_kept, ctrl_kept):
    """Warn when the control's own uncertainty (the similarity's σ) moves
    some target far more than the network's internal σ."""
    s, r, cs, cd = check.transform
    moved = s * (np.asarray(network_xyz, float) - cs) @ r.T + cd
    # the similarity's parameters are motions about the centroid of the kept
    # control points moved by it (see _fit)
    a, _ = null_space_blocks(moved, np.zeros((0, 6)), True,
                             (s * (src_kept - cs) @ r.T + cd).mean(axis=0))
    sig = np.sqrt(np.einsum("nkd,de,nke->n", a, cov_x, a))
    check.datum_sigma_max_m = float(sig.max()) if len(sig) else float("nan")
    internal = s * np.median(network_sigma) if len(network_sigma) else 0.0
    if len(sig) and internal > 0 and sig.max() > WEAK_FACTOR * internal:
        lateral, extent = _line_spread(ctrl_kept)
        shape = (Message(QT_TRANSLATE_NOOP(
                     "EngineMessages",
                     "they lie nearly on one line ({lateral:.3g} m from it over {length:.3g} m)"),
                     lateral=lateral, length=2 * extent) if lateral < 0.05 * extent else
                 Message(QT_TRANSLATE_NOOP("EngineMessages",
                                           "their spread is small against the network's")))
        check.warnings.append(
            Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "the control fixes the network weakly: its geometry alone gives the targets "
                    "a sigma of up to {x:.3g} m against an internal precision of {internal:.3g} "
                    "m; {shape} — add control points that surround the targets"),
                    x=sig.max(), internal=internal, shape=shape))


def _fmt_vec(v):
    return "(%+.4g, %+.4g, %+.4g) m" % tuple(v)
