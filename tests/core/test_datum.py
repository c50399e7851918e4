"""Datum: inner constraints on the points (G3), on photos and points (G1G3),
control points fixed or weighted — same shape up to a similarity, honest
precision in each datum."""
import copy

import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.rotation import rotation_matrix


def sd_of(r):
    return np.sqrt(np.einsum("nii->ni", r.precision.point_cov))


def shape_diff(a, b, sd):
    """max |a − similarity(b→a)| / sd."""
    fit = simulate.similarity_fit(b, a, with_scale=True)
    return float(np.max(np.abs(fit - a) / sd))


def with_control(net, idx, xyz, sigma):
    n = copy.copy(net)
    n.control_target = np.asarray(idx, int)
    n.control_xyz = np.asarray(xyz, float)
    n.control_sigma = np.asarray(sigma, float)
    return n


@pytest.fixture(scope="module")
def slope3(simulated):
    sim = simulated.sim("slope", 3)
    g3 = simulated.run("slope", 3)[1]
    g13 = simulated.run("slope", 3, datum="inner-all")[1]
    return sim, g3, g13


@pytest.mark.parametrize("kind", ["slope", "room"])
def test_g3_and_g1g3_same_shape_g3_more_precise(simulated, kind):
    g3 = simulated.run(kind, 3)[1]
    g13 = simulated.run(kind, 3, datum="inner-all")[1]
    assert g3.datum == "inner-points" and g13.datum == "inner-all"
    assert shape_diff(g3.state.points, g13.state.points, sd_of(g3)) < 1e-3
    assert g3.precision.sigma0 == pytest.approx(g13.precision.sigma0, rel=1e-8)
    s3, s13 = g3.summary(), g13.summary()
    assert s3["sigma_XYZ"] <= s13["sigma_XYZ"]
    # G3 minimises the trace of the point covariance among all datums
    assert (np.einsum("nii->", g3.precision.point_cov)
            <= np.einsum("nii->", g13.precision.point_cov))
    assert s3["constraints"] == s13["constraints"] == 6
    # the interior parameters and their precision do not depend on the datum
    np.testing.assert_allclose(g3.state.interior, g13.state.interior, rtol=1e-7, atol=1e-12)
    np.testing.assert_allclose(g3.precision.interior_cov, g13.precision.interior_cov,
                               rtol=1e-4, atol=1e-20)


def test_distances_are_datum_invariant(slope3):
    sim, g3, g13 = slope3
    p3, p13 = g3.state.points, g13.state.points
    d3 = np.linalg.norm(p3[:, None] - p3[None], axis=2)
    d13 = np.linalg.norm(p13[:, None] - p13[None], axis=2)
    np.testing.assert_allclose(d3, d13, atol=1e-8)


def test_control_minimal_fixed_same_shape(slope3):
    """A, B, C fixed in 3+2+1 coordinates (the minimum with scale bars), the
    rest of their coordinates practically free: identical shape; the fixed
    coordinates keep their values and have zero sigma."""
    sim, g3, _ = slope3
    tp = sim.true_points
    idx = [0, 5, 10]
    sig = [[0, 0, 0], [1e3, 0, 0], [1e3, 1e3, 0]]
    r = adjust(with_control(sim.network, idx, tp[idx], sig))
    assert r.datum == "control" and r.defect == 0 and r.converged
    assert r.scale_defined
    assert shape_diff(g3.state.points, r.state.points, sd_of(g3)) < 1e-3
    fixed = np.array(sig) == 0
    np.testing.assert_allclose(r.state.points[idx][fixed], tp[idx][fixed], atol=1e-12)
    sd = sd_of(r)
    np.testing.assert_allclose(sd[idx][fixed], 0.0, atol=1e-12)
    assert np.all(sd[idx][~fixed] > 1e-5)
    assert r.summary()["sigma_XYZ"] > g3.summary()["sigma_XYZ"]


def test_control_weighted_loose_same_shape(slope3):
    sim, g3, _ = slope3
    tp = sim.true_points
    idx = [0, 5, 10, 20]
    r = adjust(with_control(sim.network, idx, tp[idx], np.full((4, 3), 0.05)))
    assert r.datum == "control" and r.converged
    assert shape_diff(g3.state.points, r.state.points, sd_of(g3)) < 0.01
    # the datum now comes from 5 cm control: the points are only that good
    assert 0.005 < r.summary()["sigma_XYZ"] < 0.06


def test_control_weighted_realistic(simulated):
    """Control from the truth with 2 mm noise and sigma 2 mm on 6 points:
    coordinates in the control frame, true error consistent with sigma."""
    vals = []
    for seed in (1, 2):
        sim = simulated.sim("slope", seed)
        rng = np.random.default_rng(seed)
        tp = sim.true_points
        idx = rng.choice(len(tp), 6, replace=False)
        xyz = tp[idx] + rng.normal(0, 0.002, (6, 3))
        r = adjust(with_control(sim.network, idx, xyz, np.full((6, 3), 0.002)))
        assert r.converged and abs(r.precision.sigma0 - 1) < 0.15
        e = r.state.points - tp                        # no fit: the control is the datum
        vals.append(np.sum(e ** 2) / np.einsum("nii->", r.precision.point_cov))
    ratio = float(np.sqrt(np.mean(vals)))
    assert 0.5 < ratio < 1.8, ratio


def test_control_fixed_on_scale_bar_points_has_zero_sigma(slope3):
    """Regression: a fixed control point that is also a scale-bar end (kept in
    the reduced block) reported a sigma of ~1 m (sigma0 × 1 m²) instead of 0,
    inflating σXYZ a hundredfold."""
    sim, g3, _ = slope3
    net = sim.network
    bar_ends = [net.scalebars[0].start, net.scalebars[0].end]
    idx = bar_ends + [5, 10]
    r = adjust(with_control(net, idx, sim.true_points[idx], np.zeros((4, 3))))
    sd = sd_of(r)
    np.testing.assert_allclose(sd[idx], 0.0, atol=1e-12)
    assert r.summary()["sigma_XYZ"] < 3 * g3.summary()["sigma_XYZ"]
    assert np.all(sd[np.setdiff1d(np.flatnonzero(r.point_used), idx)].max(axis=1) < 0.01)


def test_control_given_with_inner_datum_warns(slope3):
    sim, g3, _ = slope3
    idx = [0, 5, 10]
    net = with_control(sim.network, idx, sim.true_points[idx], np.zeros((3, 3)))
    r = adjust(net, datum="inner-points")
    assert r.datum == "inner-points"
    assert any("control points only place the free network" in w for w in r.warnings)
    assert shape_diff(g3.state.points, r.state.points, sd_of(g3)) < 1e-3


def _perturbed_start(sim, rng, dp=0.02, de=0.005):
    eo = sim.true_eo + np.c_[rng.normal(0, dp, (len(sim.true_eo), 3)),
                             rng.normal(0, de, (len(sim.true_eo), 3))]
    pts = sim.true_points + rng.normal(0, dp, sim.true_points.shape)
    return sim.network.cameras[0].params[None].copy(), eo, pts


@pytest.mark.parametrize("bars", [2, 0])
def test_inner_points_constraints_hold_relative_to_the_start(simulated, bars):
    """G3: Σ Δᵢ = 0, Σ pᵢ × Δᵢ = 0 (and Σ pᵢ·Δᵢ = 0 when the scale is free),
    Δ = adjusted − approximate point.  So the centroid of the points is fixed
    by the start: its covariance is zero."""
    sim = simulated.sim("slope", 4, n_scalebars=bars)
    init = _perturbed_start(sim, np.random.default_rng(1))
    r = adjust(sim.network, initial=init)
    x0 = init[2]
    d = r.state.points - x0
    p = x0 - x0.mean(axis=0)
    size = np.sqrt(np.mean(d ** 2))
    assert size > 1e-3                     # the adjustment did move the points
    assert np.linalg.norm(d.mean(axis=0)) < 1e-6 * size
    assert np.linalg.norm(np.cross(p, d).mean(axis=0)) < 1e-5 * size * np.abs(p).max()
    if bars == 0:
        # the scale condition holds with the motions evaluated at the solution
        # (the engine's non-linear form of G; at the start it differs by Σ|Δ|²)
        pc = r.state.points - r.state.points.mean(axis=0)
        assert abs(np.mean(np.sum(pc * d, axis=1))) < 1e-5 * size * np.abs(p).max()


def test_inner_all_constraints_hold_relative_to_the_start(simulated):
    sim = simulated.sim("slope", 4)
    init = _perturbed_start(sim, np.random.default_rng(2))
    r = adjust(sim.network, datum="inner-all", initial=init)
    dp = r.state.points - init[2]
    de = r.state.eo[:, :3] - init[1][:, :3]
    size = np.sqrt(np.mean(dp ** 2))
    # translation part of G1G3: points and projection centres together
    assert np.linalg.norm(dp.sum(axis=0) + de.sum(axis=0)) < 1e-6 * size * len(dp)
    # ... and the points alone do not satisfy it (G1G3 ≠ G3)
    assert np.linalg.norm(dp.mean(axis=0)) > 1e-4 * size


def test_scale_not_defined_without_bars_or_control(simulated):
    sim, r = simulated.run("slope", 0, n_scalebars=0)
    s = r.summary()
    assert s["scale_defined"] is False and s["constraints"] == 7
    from rockphoto_plugin.commands.adjust import print_summary
    import io
    buf = io.StringIO()
    print_summary(s, buf)
    assert "scale arbitrary" in buf.getvalue()
    sim2, r2 = simulated.run("slope", 0)
    buf = io.StringIO()
    print_summary(r2.summary(), buf)
    assert "scale arbitrary" not in buf.getvalue()


def test_exterior_orientation_convention(simulated):
    """images.csv angles are the seed's: the adjusted EO, moved onto the truth
    by the rigid fit of the points, reproduces the true rotation matrices."""
    sim, r = simulated.run("slope", 0)
    src, dst = r.state.points, sim.true_points
    cs, cd = src.mean(axis=0), dst.mean(axis=0)
    u, _, vt = np.linalg.svd((dst - cd).T @ (src - cs))
    rot = u @ np.diag([1, 1, np.sign(np.linalg.det(u @ vt))]) @ vt
    for j in range(len(sim.true_eo)):
        m_est = rotation_matrix(*r.state.eo[j, 3:]) @ rot.T
        m_true = rotation_matrix(*sim.true_eo[j, 3:])
        assert np.linalg.norm(m_est - m_true) < 1e-3
        c_est = rot @ (r.state.eo[j, :3] - cs) + cd
        assert np.linalg.norm(c_est - sim.true_eo[j, :3]) < 0.05
