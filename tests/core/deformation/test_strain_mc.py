"""Monte Carlo check of the strain sigmas on the simulated site slope.

The epochs of :func:`simulate.scenario` are drawn with N(0, Q) noise and
report C = s0^2 Q (s0^2 ~ chi^2(r)/r), the covariance the engine propagates:
displacements S-transformed to the stable datum (both epochs and the
alignment in the 3n x 3n covariance), then the full 9x9 block of each
triangle through the Jacobian of the area strain.  Over a few hundred
realisations the stated sigma of a stable triangle's area strain must match
its empirical scatter, the per-triangle test at alpha must reject about
alpha of the time, and the triangles spanning the sliding block must still
be detected at the family-wise (Holm first step) level.

Measured once with all 56 triangles (300 draws, nothing moving / 200 draws,
block sliding 18 mm): empirical / stated sigma of area strain median 0.99 /
0.98 (range 0.89-1.10, the sampling error of a 200-300 draw std is ~5 %),
Holm family-wise false-alarm rate over the stable triangles 0.040 / 0.045
at alpha = 0.05.  The -3.8 sigma of T03-T04-T11 in site_scenario (seed 3)
is such a rare draw (T04's own displacement test p = 0.004): P(some of ~48
stable triangles |z| >= 3.76) ~ 1 %.
"""
import numpy as np
from scipy import stats

import mc

STABLE = [("T03", "T04", "T11"), ("T04", "T11", "T12"), ("T13", "T14", "T22"),
          ("T25", "T26", "T34"), ("T29", "T30", "T38"), ("T19", "T20", "T28")]
MOVED = [("T09", "T17", "T18"), ("T09", "T10", "T18")]     # block corner vs stable
N_TRIANGLES = 56                                          # family of site_scenario
DRAWS = 200


def test_area_strain_sigma_matches_scatter_and_block_detected():
    vals, sigs, true = mc.run_strain(STABLE + MOVED, draws=DRAWS)
    a, s = vals["area_strain"], sigs["sigma_area_strain"]
    ns = len(STABLE)
    # stated sigma (rms over draws: s0 varies) vs empirical scatter, stable triangles
    ratio = a[:, :ns].std(axis=0, ddof=1) / np.sqrt((s[:, :ns] ** 2).mean(axis=0))
    assert np.all(np.abs(ratio - 1) < 0.15), ratio
    z = (a - true) / s
    assert abs(z[:, :ns].std() - 1) < 0.08, z[:, :ns].std()
    assert np.all(np.abs(z[:, :ns].mean(axis=0)) < 0.25)          # unbiased
    # per-triangle false-alarm rate of the two-sided test at alpha = 0.05
    fa = np.mean(np.abs(a[:, :ns] / s[:, :ns]) > stats.norm.isf(0.025))
    assert 0.03 < fa < 0.075, fa
    # moved block: unbiased strain, and detected at the Holm first-step level
    # (alpha / 56; true |z| ~ 3.6 and 3.2) in most realisations
    assert np.all(np.abs(z[:, ns:].mean(axis=0)) < 0.25)
    zc = stats.norm.isf(0.05 / N_TRIANGLES / 2)
    det = np.abs(a[:, ns:] / s[:, ns:]) > zc
    assert det[:, 0].mean() > 0.45 and det.any(axis=1).mean() > 0.6, det.mean(axis=0)


def test_principal_strain_sigmas_not_optimistic_at_zero_strain():
    """e1, e2 and gamma_max are eigenvalue functions, non-linear at zero
    strain: the linearised sigma over-states their scatter (gamma_max >= 0
    is Rayleigh-like, std ~ 0.65 sigma) but never under-states it."""
    vals, sigs, _true = mc.run_strain(STABLE[:3], draws=120, seed0=30000, moving=False)
    for q in ("e1", "e2", "gamma_max"):
        ratio = vals[q].std(axis=0, ddof=1) / np.sqrt((sigs["sigma_" + q] ** 2).mean(axis=0))
        assert np.all(ratio < 1.1), (q, ratio)
