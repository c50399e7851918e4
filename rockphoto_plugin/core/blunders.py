"""Data snooping (Baarda) with the a-posteriori sigma0: normalised residuals
w = v / (σ0 σ_v √r) with the redundancy numbers r of :mod:`precision`, and
automatic rejection of blunders, worst first.

The rejection level of a round is not the per-observation critical value
alone.  With n tested coordinates a blunder-free set exceeds 4.0 about
n·6e-5 times (11 times on ROMA's 172,197 tested coordinates with Gaussian
noise), so the level is raised to the Bonferroni value k = Φ⁻¹(1 − α/2n)
for a global α = 5 % (Baarda's global test level; 5.13 on ROMA), and
stretched by how much wider than Gaussian the bulk of the residuals is at
its 99 % point (s = Q99(|w|) / 2.576, at least 1; 1.32 on ROMA): an
observation is rejected when |w| exceeds the critical value and k·s, i.e.
when it stands clearly apart from the bulk of a heavy-tailed but
blunder-free set.  The 99 % point is not moved by blunders as long as they
are fewer than ~0.5 % of the coordinates; with more, the first rounds take
only the worst and the level falls as they go.
"""
import numpy as np
# the normal quantiles from scipy.special (ndtri: the inverse of the normal
# distribution function, what scipy.stats.norm.isf computes), so that an
# adjustment does not import scipy.stats (~0.3 s, issue 16.7)
from scipy import special

GLOBAL_ALPHA = 0.05
Q99_GAUSS = float(-special.ndtri(0.005))


def normalised_coordinates(f, sigma, rnum, sigma0):
    """|w| per coordinate (n, 2) of misclosures ``f`` with a-priori sigmas
    and redundancy numbers; NaN where r < 1e-3 (uncontrolled: cannot be
    tested) or unknown."""
    r = np.clip(rnum, 1e-6, 1.0)
    w = np.abs(f) / (sigma[:, None] * np.sqrt(r) * max(sigma0, 1e-12))
    w[~(rnum >= 1e-3)] = np.nan
    return w


def normalised_residuals(bundle, sol, pr):
    """|w| per active observation (max of its two coordinates, 0 if untested)."""
    w = normalised_coordinates(sol.f, bundle.obs_sigma[bundle.active], pr.redundancy_numbers,
                               pr.sigma0)
    return np.nan_to_num(np.fmax(w[:, 0], w[:, 1]), nan=0.0)


def rejection_level(w, critical_value=4.0, alpha=GLOBAL_ALPHA):
    """(level, k, s) of one round from the |w| (n, 2) of every coordinate:
    level = max(critical value, k·s) with k the Bonferroni value for the
    tested coordinates and s the stretch of the bulk at its 99 % point."""
    tested = w[np.isfinite(w)]
    if len(tested) == 0:
        return float(critical_value), float("nan"), 1.0
    k = float(-special.ndtri(alpha / (2.0 * len(tested))))
    s = max(1.0, float(np.quantile(tested, 0.99)) / Q99_GAUSS)
    return max(float(critical_value), k * s), k, s


def snoop(net, obs, w_obs, level, max_fraction=0.02):
    """Observations to reject in this round: those with |w| above ``level``,
    the worst first, at most one per photo and one per target in a round (a
    blunder spreads into its neighbours), and at most ``max_fraction`` of the
    observations.  ``obs``: the observation index of each entry of ``w_obs``.
    Returns [(obs index, w)]."""
    order = np.argsort(-w_obs)
    out = []
    seen_img, seen_pt = set(), set()
    cap = max(1, int(max_fraction * len(obs)))
    for k in order:
        if not w_obs[k] > level or len(out) >= cap:
            break
        o = obs[k]
        j, t = net.obs_image[o], net.obs_target[o]
        if j in seen_img or t in seen_pt:
            continue
        seen_img.add(j)
        seen_pt.add(t)
        out.append((int(o), float(w_obs[k])))
    return out


def worst_scalebar(tests, critical_value=4.0, separable=1.25):
    """The scale bar to reject, from :func:`precision.scalebar_tests`:
    (index, w, tied) where ``tied`` lists the bars whose w comes within a
    factor ``separable`` of the worst (the data cannot say which of them is
    wrong; two bars that alone fix the scale always tie).  None when every
    testable bar passes."""
    tested = [t for t in tests if t.w is not None]
    if not tested:
        return None
    tested.sort(key=lambda t: -t.w)
    worst = tested[0]
    if worst.w <= critical_value:
        return None
    tied = [t.index for t in tested[1:] if t.w * separable >= worst.w]
    return worst.index, worst.w, tied
