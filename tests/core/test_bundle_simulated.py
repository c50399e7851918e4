"""Self-calibrating free-network bundle on simulated networks with known
truth (slope ~60 m at 45–60 m with an 18 mm lens, a 3 m room, the tunnel):
honest precision, sigma0 ≈ 1, interior parameters recovered, start from
scratch converges."""
import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.camera_model import INTERIOR_PARAMS

from bundle_checks import error_ratio, true_error

SEEDS = (0, 1, 2, 3, 4)
KINDS = ("slope", "room", "tunnel")


@pytest.mark.parametrize("kind", KINDS)
def test_converges_from_scratch_and_sigma0_near_one(simulated, kind):
    for seed in SEEDS:
        sim, r = simulated.run(kind, seed)
        assert r.converged, (kind, seed, r.warnings)
        assert abs(r.precision.sigma0 - 1.0) < 0.15, (kind, seed, r.precision.sigma0)
        s = r.summary()
        assert s["sigma0_px"] == pytest.approx(0.1 * s["sigma0"], rel=1e-9)
        # the two scale bars are observations too (seed 3.4.1–3.4.5)
        n_bars = len(sim.network.scalebars)
        assert n_bars == 2
        assert s["redundancy"] == (s["observations"] + n_bars - s["unknowns"]
                                   + s["constraints"])
        assert s["constraints"] == 6 and s["scale_defined"] is True
        # every simulated observation is good: hardly anything rejected
        assert len(r.rejected) <= 2
        assert r.point_used.sum() == len(sim.true_points)


def test_slope_geometry_is_the_seed_case(simulated):
    sim, r = simulated.run("slope", 0)
    # camera-to-face distance (along Z, the face is at Z ≈ 0) 45–60 m
    d = sim.true_eo[:, 2] - sim.true_points[:, 2].mean()
    assert 44 <= d.min() and d.max() <= 61
    span = np.ptp(sim.true_points, axis=0)
    assert 50 < span[0] < 62
    assert sim.true_interior[0, 0] == 18.0


@pytest.mark.parametrize("kind", KINDS)
def test_true_error_over_predicted_sigma_near_one(simulated, kind):
    """Scale defined by the scale bars: rigid fit of the truth; RMS of
    |error|/sigma pooled over seeds in [0.6, 1.5]."""
    ratios = [error_ratio(simulated.run(kind, s)[1], simulated.sim(kind, s)) for s in SEEDS]
    pooled = float(np.sqrt(np.mean(np.square(ratios))))
    assert 0.6 <= pooled <= 1.5, (kind, ratios)
    assert max(ratios) < 3.0, (kind, ratios)


@pytest.mark.parametrize("kind", ("slope", "room"))
def test_arbitrary_scale_error_ratio(simulated, kind):
    """No scale bars: the scale is a 7th inner constraint, the output says it
    is arbitrary, and after a similarity fit with scale the ratio is ≈ 1."""
    ratios = []
    for seed in SEEDS[:4]:
        sim, r = simulated.run(kind, seed, n_scalebars=0)
        assert r.converged
        assert r.scale_defined is False and r.summary()["scale_defined"] is False
        assert r.defect == 7 and r.summary()["constraints"] == 7
        assert abs(r.precision.sigma0 - 1.0) < 0.15
        ratios.append(error_ratio(r, sim))
    pooled = float(np.sqrt(np.mean(np.square(ratios))))
    assert 0.6 <= pooled <= 1.5, (kind, ratios)


def test_point_errors_are_mahalanobis_consistent(simulated):
    """Per point: eᵀC⁻¹e averaged over all points and seeds of the slope ≈ 3
    (one per coordinate), i.e. the 3×3 covariances have the right shape too."""
    d2 = []
    for seed in SEEDS:
        sim, r = simulated.run("slope", seed)
        e = true_error(r.state.points, sim.true_points, with_scale=False)
        c = r.precision.point_cov
        d2.extend(np.einsum("ni,nij,nj->n", e, np.linalg.inv(c), e))
    m = float(np.mean(d2)) / 3.0
    assert 0.5 < m < 2.0, m


@pytest.mark.parametrize("kind", KINDS)
def test_self_calibration_recovers_interior(simulated, kind):
    zs = []
    for seed in SEEDS:
        sim, r = simulated.run(kind, seed)
        assert r.free_params == ["c", "xp", "yp", "k1", "k2", "k3", "p1", "p2"]
        cov = r.precision.interior_cov[0]
        for k, name in enumerate(r.free_params):
            i = INTERIOR_PARAMS.index(name)
            z = (r.state.interior[0, i] - sim.true_interior[0, i]) / np.sqrt(cov[k, k])
            assert abs(z) < 3.0, (kind, seed, name, z)
            zs.append(z)
        # not free: untouched
        np.testing.assert_array_equal(r.state.interior[0, 8:], 0.0)
    rms = float(np.sqrt(np.mean(np.square(zs))))
    assert 0.4 < rms < 1.6, rms


def test_calibrated_camera_keeps_interior(simulated):
    sim = simulated.sim("slope", 1)
    r = adjust(sim.network, calib="none")
    assert r.free_params == []
    np.testing.assert_array_equal(r.state.interior, sim.network.cameras[0].params[None])
    assert r.converged and abs(r.precision.sigma0 - 1) < 0.15
    assert r.summary()["unknowns"] == simulated.run("slope", 1)[1].summary()["unknowns"] - 8


def test_scratch_reaches_the_same_minimum_as_a_start_at_the_truth(simulated):
    sim, r = simulated.run("tunnel", 1)
    init = (sim.true_interior.copy(), sim.true_eo.copy(), sim.true_points.copy())
    r2 = adjust(sim.network, initial=init)
    assert r2.converged
    assert r2.precision.sigma0 == pytest.approx(r.precision.sigma0, rel=1e-6)
    fit = simulate.similarity_fit(r.state.points, r2.state.points, with_scale=False)
    sd = np.sqrt(np.einsum("nii->ni", r2.precision.point_cov))
    assert np.max(np.abs(fit - r2.state.points) / sd) < 1e-3
    np.testing.assert_allclose(r2.state.interior[0, :3], r.state.interior[0, :3], atol=1e-7)


def test_poor_start_is_damped_not_diverging(simulated):
    """Start from the truth disturbed by ~1 m and ~3°: Levenberg–Marquardt
    still converges to the same minimum."""
    sim, r = simulated.run("slope", 2)
    rng = np.random.default_rng(0)
    eo = sim.true_eo + np.c_[rng.normal(0, 1.0, (len(sim.true_eo), 3)),
                             rng.normal(0, 0.05, (len(sim.true_eo), 3))]
    pts = sim.true_points + rng.normal(0, 1.0, sim.true_points.shape)
    interior = sim.network.cameras[0].params[None].copy()
    interior[0, 1:] = 0.0
    r2 = adjust(sim.network, initial=(interior, eo, pts))
    assert r2.converged
    assert r2.precision.sigma0 == pytest.approx(r.precision.sigma0, rel=1e-5)


def test_residuals_and_rms(simulated):
    sim, r = simulated.run("room", 0)
    res = r.residual_px[r.active]
    assert np.all(np.isfinite(res))
    assert np.all(np.isnan(r.residual_px[~r.active]))
    rms = r.summary()["rms_px"]
    assert rms == pytest.approx(np.sqrt(np.mean(res ** 2)))
    assert 0.05 < rms < 0.12             # image sigma 0.1 px, less the redundancy share
    per = r.rms_per_photo()
    assert set(per) == set(sim.network.image_names)
    assert all(0.03 < v < 0.15 for v in per.values())


@pytest.mark.parametrize("reject", [False, True])
def test_targets_the_approximations_miss_are_intersected_after_a_looser_first_run(
        monkeypatch, reject):
    """Targets without start values are intersected again once the photos and
    the lens are adjusted (as on ROMA from the nominal lens).  The run before
    that ends at a looser tolerance (adjustment.RETRY_TOLERANCE): the result
    is the one of a first run converged to the end."""
    from rockphoto_plugin.core import adjustment as adj
    sim = simulate.slope(seed=3, n_targets=60)
    real = adj.initial_state
    missed = [4, 17, 33, 48]

    def without_some(net):
        interior, eo, points, w = real(net)
        points[missed] = np.nan
        return interior, eo, points, w

    monkeypatch.setattr(adj, "initial_state", without_some)
    recovered = []
    recover = adj._recover_targets
    monkeypatch.setattr(adj, "_recover_targets",
                        lambda *a, **k: recovered.append(recover(*a, **k)) or recovered[-1])
    results = []
    for tol in (adj.RETRY_TOLERANCE, 1e-12):
        monkeypatch.setattr(adj, "RETRY_TOLERANCE", tol)
        results.append(adj.adjust(sim.network, calib="c,xp,yp,k1,k2", reject=reject))
    loose, tight = results
    assert [sorted(r.tolist()) for r in recovered] == [missed, missed]
    assert loose.point_used[missed].all() and loose.converged
    assert loose.precision.sigma0 == pytest.approx(tight.precision.sigma0, rel=1e-9)
    np.testing.assert_allclose(loose.precision.point_cov[loose.point_used],
                               tight.precision.point_cov[tight.point_used], rtol=1e-6)
    np.testing.assert_array_equal(loose.active, tight.active)
    assert abs(loose.precision.sigma0 - 1.0) < 0.15


def test_a_sigma0_far_above_one_is_reported():
    """Residuals many times the image sigma (here the sigma is given 10×
    too small) are named in the warnings; a normal run says nothing."""
    from dataclasses import replace
    sim = simulate.slope(seed=1, n_targets=40)
    net = sim.network
    ok = adjust(net, calib="c,xp,yp,k1,k2", reject=False)
    assert not [w for w in ok.warnings if w.startswith("sigma0 is")]
    tight = replace(net, obs_sigma_px=net.obs_sigma_px / 10.0)
    r = adjust(tight, calib="c,xp,yp,k1,k2", reject=False)
    assert r.precision.sigma0 > 8
    msg = [w for w in r.warnings if w.startswith("sigma0 is")]
    assert msg and "%.1f" % r.precision.sigma0 in msg[0], r.warnings
