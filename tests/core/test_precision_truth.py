"""Stated precision against the true error on a realistic close-range panel
(issue 8's real case: 39 photos 2000×1333 of a 0.8 m panel 1 m away, σ0
0.02 px, ~40 rays per target), with the junk a real detection leaves:
targets seen once, ring fragments seen from one station, points too far to
intersect.  The junk must leave the stated σ alone, and the σ must match the
error found against the truth."""
import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.rotation import rotation_matrix


def _junk(sim, rng):
    """Targets a real detection adds: 8 seen once, 4 fragments seen in two or
    three photos of one station, 2 reflections at infinity."""
    net = sim.network
    eo = sim.true_eo
    for k in range(8):
        j = int(rng.integers(net.n_images))
        net = simulate.with_target(net, eo, sim.true_points[k] + [0.004, 0.004, 0.0], [j],
                                   "ONCE%d" % k, 0.02, rng)
    for k in range(4):
        j = 4 * k
        photos = [j, j + 1] if k % 2 else [j, j + 1, j + 2]
        net = simulate.with_target(net, eo, sim.true_points[20 + 9 * k] + [0.004, 0, 0],
                                   photos, "FRAG%d" % k, 0.02, rng)
    for k in range(2):
        photos = [10 * k, 10 * k + 1]
        d = -rotation_matrix(*eo[photos, 3:].T)[:, 2, :].mean(axis=0)
        xyz = eo[photos, :3].mean(axis=0) + 1e7 * d
        net = simulate.with_target(net, eo, xyz, photos, "FAR%d" % k, 0.02, rng)
    return net


def _metric_sigma(res, sim):
    """σ of each coordinate (n, 3) in metres: a free network's unit is that of
    its approximations, so σ is scaled as the similarity onto the truth."""
    n = len(sim.true_points)
    s, _, _, _ = simulate.fit_similarity(res.state.points[:n], sim.true_points)
    return s * np.sqrt(np.einsum("nii->ni", res.precision.point_cov[:n]))


def _error_over_sigma(res, sim):
    """RMS true error after a similarity fit over RMS stated σ."""
    n = len(sim.true_points)
    err = simulate.similarity_fit(res.state.points[:n], sim.true_points) - sim.true_points
    return np.sqrt(np.mean(err ** 2)) / np.sqrt(np.mean(_metric_sigma(res, sim) ** 2))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_free_network_sigma_matches_true_error(seed):
    sim = simulate.panel(seed=seed, n_scalebars=0)
    clean = adjust(sim.network)
    junk = adjust(_junk(sim, np.random.default_rng(seed)))
    assert clean.converged and junk.converged
    assert 0.95 < clean.precision.sigma0 < 1.05
    ratio = _error_over_sigma(clean, sim)
    assert 0.8 < ratio < 1.25, ratio
    # the junk changes neither the points' σ nor their agreement with the truth
    tr = np.linalg.norm(_metric_sigma(clean, sim), axis=1)
    tr_junk = np.linalg.norm(_metric_sigma(junk, sim), axis=1)
    assert np.max(np.abs(tr_junk / tr - 1)) < 0.01
    assert abs(_error_over_sigma(junk, sim) / ratio - 1) < 0.02
    s = junk.summary()
    assert not any(t.startswith(("ONCE", "FRAG", "FAR")) for t in s["datum_points"])


def test_scale_bar_sigma_stays_at_the_networks_size():
    """One scale bar (σ 20 µm) gives the network a scale: the stated σ in mm
    stays at the size of the free network's (issue 8 saw 7.75 mm against
    0.013 mm of true error), and the true error is inside it."""
    sim = simulate.panel(seed=3, n_scalebars=1)
    res = adjust(_junk(sim, np.random.default_rng(3)))
    n = len(sim.true_points)
    err = simulate.similarity_fit(res.state.points[:n], sim.true_points, with_scale=False) \
        - sim.true_points
    sxyz = res.summary()["sigma_XYZ"]
    assert res.scale_defined
    assert 2e-6 < sxyz < 2e-5, sxyz
    assert np.sqrt(np.mean(err ** 2)) < 3 * sxyz
