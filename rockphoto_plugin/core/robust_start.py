"""Robust start of data snooping: a contaminated set is cleaned before the
w-test rounds (:mod:`blunders`) see it.

Data snooping tests one observation at a time against the a-posteriori
sigma0 of a least-squares solution (seed 3.6.14).  When many observations
are wrong (a few per cent of 3–30 px blunders at σ = 0.1 px), the least
squares spread them over every residual, sigma0 grows tenfold, every |w|
shrinks by as much and nothing stands out: snooping stops at once.  The
remedy is an estimator whose scale the blunders do not set:

1. *detection* — the robust scale of the normalised residuals
   u = |v| / σ (the two image coordinates of an observation together) is
   read from their median (the median of the norm of a 2-D Gaussian is
   √(2 ln 2) times its per-coordinate σ); a least-squares RMS more than
   :data:`CONTAMINATION_RATIO` times that scale says the bulk itself is
   contaminated (a blunder-free set, even heavy-tailed, stays near 1–1.35:
   ROMA 1.35), and a scale above :data:`BENT_SCALE` a-priori sigmas says
   a gross error has bent the whole solution (a 2000 px blunder on a
   target of 14 rays moved the lens so that the median residual was 7 px
   at σ 0.1 px, the worst only 18 times that, the ratio 1.33);
2. *Huber reweighting* (IRLS, weight min(1, c·s/u)): a few weighted
   adjustments pull the solution towards the bulk without leaving any
   observation unweighted;
3. *trimming with re-admission* (a hard-redescending M-estimator): the
   observations whose u exceeds the Bonferroni value of the χ₂ norm for a
   global α of 5 % times the scale of the current inliers are left out
   (the level stretched, once the set is found, by how much wider than
   Gaussian the inliers' tail is at its 99 % point),
   the rest adjusted by least squares, and every observation tested again
   against that solution — one left out too early comes back — until the
   set no longer changes.  Each target with a ray left out is first
   intersected again (eq. 2.7.11) by consensus: from pairs of its rays,
   the point that most of its rays fit wins (a target whose rays are half
   wrong keeps its good half).

What stays out is reported as rejected (w = u/s); the w-test rounds then
start from the least squares of the rest, with the level of
:func:`blunders.rejection_level`, and at their fixed point every
observation the robust start left out is tested once more against that
level (:func:`readmissible`): those that fit come back.
"""
from dataclasses import dataclass, field

import numpy as np
from scipy import special

from .blunders import GLOBAL_ALPHA
from .camera_model import correct
from .collinearity import pixels_of_observations
from .dlt import intersect_many

#: median of the norm of a 2-D standard Gaussian: √(2 ln 2)
MEDIAN_NORM_2D = float(np.sqrt(2.0 * np.log(2.0)))
#: 99 % point of the norm of a 2-D standard Gaussian
Q99_NORM_2D = float(np.sqrt(special.chdtri(2, 0.01)))      # chi2.isf without scipy.stats
#: least-squares RMS / robust scale above which the bulk is taken as contaminated
CONTAMINATION_RATIO = 1.8
#: robust scale (in a-priori sigmas) above which the solution is taken as bent
#: by gross errors: the median residual 10 x the image sigma (ROMA: 0.58)
BENT_SCALE = 10.0
HUBER_C = 2.0
HUBER_STEPS = 3
MAX_TRIM_STEPS = 12
#: the trimming has converged when fewer than this fraction of the
#: observations change sides (a heavy-tailed bulk keeps a few flipping)
SETTLED = 1e-3
MAX_PAIRS = 40          # ray pairs tried per target in the consensus intersection


def normalised_norms(res, sigma):
    """u = |v| / σ of each observation from its residuals ``res`` (n, 2) and
    a-priori sigmas (n,), in the same unit; NaN where unknown."""
    return np.hypot(res[:, 0], res[:, 1]) / sigma


def robust_scale(u):
    """Per-coordinate scale of the normalised residuals from the median of
    their norms (a 2-D Gaussian's norm has median √(2 ln 2)·σ)."""
    u = u[np.isfinite(u)]
    if not len(u):
        return float("nan")
    return float(np.median(u)) / MEDIAN_NORM_2D


def contamination(u, scale=None):
    """Least-squares RMS per coordinate over the robust scale (``scale`` when
    known): about 1 for a Gaussian set, 1.1–1.3 for heavy-tailed but
    blunder-free sets, far above for a contaminated bulk."""
    u = u[np.isfinite(u)]
    s = robust_scale(u) if scale is None else scale
    if not len(u) or not s > 0:
        return 1.0
    return float(np.sqrt(np.mean(u * u) / 2.0)) / s


def needs_robust_start(u):
    """Whether the least-squares residuals' norms ``u`` call for the robust
    start: a contaminated bulk (:func:`contamination`) or a solution bent
    by gross errors (a robust scale above :data:`BENT_SCALE`)."""
    u = u[np.isfinite(u)]
    if not len(u):
        return False
    s = robust_scale(u)
    return bool(s > BENT_SCALE or contamination(u, s) > CONTAMINATION_RATIO)


def trim_level(n, alpha=GLOBAL_ALPHA, floor=4.0):
    """u/s above which an observation is left out: the Bonferroni value of
    the χ₂ norm for n observations and a global α, at least ``floor``."""
    return max(float(floor), float(np.sqrt(special.chdtri(2, alpha / max(n, 1)))))


def huber_weights(u, scale, c=HUBER_C):
    """IRLS weights of Huber's estimator on the normalised norms."""
    w = np.ones_like(u)
    big = u > c * scale
    w[big] = c * scale / u[big]
    return np.nan_to_num(w, nan=1.0)


@dataclass
class RobustStart:
    """What the robust start did (summary in the snooping summary)."""
    ratio: float                     # contamination of the first least squares
    sigma0_before: float = float("nan")   # sigma0 of the first least squares
    scale: float = float("nan")      # robust scale of the inliers at the end
    level: float = float("nan")      # u/s of the trimming
    tail_stretch: float = 1.0        # how much wider than Gaussian the inliers' tail is
    huber_steps: int = 0
    trim_steps: int = 0
    rejected: list = field(default_factory=list)   # [(obs index, u/s)]
    converged: bool = False

    def summary(self):
        return {"contamination": round(self.ratio, 2), "scale": round(self.scale, 4),
                "level": round(self.level, 3), "tail_stretch": round(self.tail_stretch, 3),
                "huber_steps": self.huber_steps,
                "trim_steps": self.trim_steps, "rejected": len(self.rejected),
                "converged": self.converged}


def readmissible(net, state, obs, sigma0, level):
    """Of the observations ``obs`` left out, those whose |v| / (σ0 σ) in
    both coordinates at ``state`` is within ``level`` (the w-test's, taken
    with redundancy 1: an observation outside the adjustment has a larger
    predicted residual variance, so this errs on the side of staying out)."""
    obs = np.asarray(obs, int)
    if not len(obs):
        return obs
    v = residuals_px(net, state)[obs] / (net.obs_sigma_px[obs, None] * max(sigma0, 1e-12))
    return obs[np.all(np.abs(v) <= level, axis=1)]


def residuals_px(net, state):
    """Observed − computed pixels (n_obs, 2) of every observation."""
    img, pt = net.obs_image, net.obs_target
    return net.obs_px - pixels_of_observations(net.cameras, state.interior,
                                               net.image_camera[img], state.eo[img],
                                               state.points[pt])


def consensus_points(net, state, targets, limit_u, seed=0):
    """Targets intersected again (eq. 2.7.11) by consensus from the adjusted
    photos and lens: for each, the intersections of up to :data:`MAX_PAIRS`
    pairs of its rays, the one with most rays within ``limit_u`` (u = |v|/σ)
    kept — when it has more than the current point — and intersected again
    from those rays.  Returns a copy of ``state.points``."""
    points = state.points.copy()
    if not len(targets):
        return points
    rng = np.random.default_rng(seed)
    xy_mm, _ = net.obs_image_mm()
    cam = net.image_camera[net.obs_image]
    xy = np.empty_like(xy_mm)
    for k in range(len(net.cameras)):
        m = cam == k
        xy[m, 0], xy[m, 1] = correct(xy_mm[m, 0], xy_mm[m, 1], state.interior[k])
    order = np.argsort(net.obs_target, kind="stable")
    start = np.r_[0, np.cumsum(np.bincount(net.obs_target, minlength=net.n_targets))]
    rays_of = {t: order[start[t]:start[t + 1]] for t in targets}
    # candidate points: pairs of rays of each target
    groups, obs, owner = [], [], []
    for t in targets:
        r = rays_of[t]
        if len(r) < 3:
            continue
        a, b = np.triu_indices(len(r), 1)
        if len(a) > MAX_PAIRS:
            pick = rng.choice(len(a), MAX_PAIRS, replace=False)
            a, b = a[pick], b[pick]
        g0 = len(owner)
        g = g0 + np.arange(len(a))
        groups += [g, g]
        obs += [r[a], r[b]]
        owner += [t] * len(a)
    if not owner:
        return points
    groups, obs, owner = np.concatenate(groups), np.concatenate(obs), np.array(owner)
    img = net.obs_image[obs]
    cand, _, _ = intersect_many(groups, xy[obs], state.eo[img], state.interior[cam[obs], 0])
    # every ray of the owner tested against each candidate
    test_g = np.concatenate([np.full(len(rays_of[t]), g) for g, t in enumerate(owner)])
    test_o = np.concatenate([rays_of[t] for t in owner])
    ok = np.isfinite(cand[test_g, 0])
    u = np.full(len(test_g), np.inf)
    ti = net.obs_image[test_o[ok]]
    px = pixels_of_observations(net.cameras, state.interior, net.image_camera[ti],
                                state.eo[ti], cand[test_g[ok]])
    u[ok] = np.hypot(*(net.obs_px[test_o[ok]] - px).T) / net.obs_sigma_px[test_o[ok]]
    inl = np.nan_to_num(u, nan=np.inf) <= limit_u
    support = np.bincount(test_g, weights=inl, minlength=len(owner))
    spread = np.bincount(test_g, weights=np.where(inl, u, 0.0), minlength=len(owner))
    now = np.hypot(*residuals_px(net, state).T) / net.obs_sigma_px
    for t in np.unique(owner):
        gs = np.flatnonzero(owner == t)
        best = gs[np.lexsort((spread[gs], -support[gs]))[0]]
        r = rays_of[t]
        if support[best] <= np.sum(now[r] <= limit_u) or support[best] < 2:
            continue
        keep = test_o[(test_g == best) & inl]
        x, _, _ = intersect_many(np.zeros(len(keep), int), xy[keep],
                                 state.eo[net.obs_image[keep]],
                                 state.interior[cam[keep], 0])
        points[t] = x[0] if np.all(np.isfinite(x[0])) else cand[best]
    return points


def clean_start(net, adjust_once, usable, state, ratio, huber_steps=HUBER_STEPS,
                max_trim_steps=MAX_TRIM_STEPS):
    """Steps 2 and 3 of the module from a least-squares ``state`` of the
    ``usable`` observations (bool, n_obs) of ``net``.

    ``adjust_once(active, state, weights)`` → (state, active actually used)
    adjusts the observations ``active`` (weights (n_obs,) or None for least
    squares; the caller drops photos and targets left with too few rays).
    Returns (state, active, RobustStart)."""
    out = RobustStart(ratio)
    usable = np.asarray(usable, bool)
    sigma = net.obs_sigma_px
    active = usable.copy()
    for _ in range(huber_steps):
        u = normalised_norms(residuals_px(net, state), sigma)
        s = robust_scale(u[active])
        if not s > 0:
            break
        w = np.ones(len(u))
        w[active] = huber_weights(u[active], s)
        state, active = adjust_once(active, state, w)
        out.huber_steps += 1
    out.level = trim_level(int(usable.sum()))
    inliers = active
    for _ in range(max_trim_steps):
        u = normalised_norms(residuals_px(net, state), sigma)
        s = robust_scale(u[inliers])
        if not s > 0:
            break
        out.scale = s
        out_now = usable & ~(u <= out.level * s)
        if out_now.any():
            st = type(state)(state.interior, state.eo,
                             consensus_points(net, state, np.unique(net.obs_target[out_now]),
                                              out.level * s))
            u = normalised_norms(residuals_px(net, st), sigma)
            state = st
        keep = usable & (u <= out.level * s)
        settled = max(0, int(SETTLED * usable.sum()))
        if out.trim_steps and np.sum(keep != inliers) <= settled:
            if out.tail_stretch == 1.0:
                # the inliers' own tail: a heavy-tailed bulk is not peeled
                # (as blunders.rejection_level does for the w-test rounds)
                tail = float(np.quantile(u[inliers], 0.99)) / (s * Q99_NORM_2D)
                if tail > 1.0:
                    out.tail_stretch = tail
                    out.level *= tail
                    keep = usable & (u <= out.level * s)
            if np.sum(keep != inliers) <= settled:
                out.converged = True
                if not np.array_equal(keep, inliers):
                    inliers = keep
                    state, active = adjust_once(keep, state, None)
                    out.trim_steps += 1
                break
        inliers = keep
        state, active = adjust_once(keep, state, None)
        out.trim_steps += 1
    u = normalised_norms(residuals_px(net, state), sigma)
    s = out.scale
    out.rejected = [(int(o), float(u[o] / s)) for o in np.flatnonzero(usable & ~inliers)]
    out.rejected.sort(key=lambda x: -x[1])
    return state, active, out
