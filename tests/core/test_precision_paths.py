"""The two ways of forming E·Q_cc in the precision (pairs of observations,
dense product) give the same covariances and redundancy numbers."""
import numpy as np

from rockphoto_plugin.core import precision, simulate
from rockphoto_plugin.core.camera_model import parse_calib
from rockphoto_plugin.core.solver import Bundle, Options, State


def test_pairs_and_dense_paths_agree(monkeypatch):
    sim = simulate.slope(seed=5, n_targets=40)
    net = sim.network
    b = Bundle(net, Options(calib=parse_calib("c,xp,yp,k1,k2")))
    sol = b.run(State(sim.true_interior.copy(), sim.true_eo.copy(), sim.true_points.copy()))
    monkeypatch.setattr(precision, "_dense_is_cheaper", lambda stc, lay: False)
    p1 = precision.compute(b, sol)
    monkeypatch.setattr(precision, "_dense_is_cheaper", lambda stc, lay: True)
    monkeypatch.setattr(precision, "_e_q_dense",
                        lambda stc, lay, g, q, chunk_blocks=7: _orig(stc, lay, g, q, 7))
    p2 = precision.compute(b, sol)
    np.testing.assert_allclose(p2.point_cov, p1.point_cov, rtol=1e-8, atol=1e-16)
    np.testing.assert_allclose(p2.redundancy_numbers, p1.redundancy_numbers, atol=1e-10)
    assert 0.5 < np.mean(p1.redundancy_numbers) < 1.0


_orig = precision._e_q_dense


def test_observations_in_any_order_give_the_same_precision(monkeypatch):
    """The per-photo products of the Schur complement, back substitution and
    S-transformation gather the observations into photo order when they are
    not in it: shuffled observations give the same covariances and, per
    observation, the same redundancy numbers (both precision paths)."""
    from dataclasses import replace
    sim = simulate.slope(seed=8, n_targets=30)
    net = sim.network
    perm = np.random.default_rng(1).permutation(net.n_obs)
    shuffled = replace(net, obs_image=net.obs_image[perm], obs_target=net.obs_target[perm],
                       obs_px=net.obs_px[perm], obs_sigma_px=net.obs_sigma_px[perm])
    results = []
    for n in (net, shuffled):
        b = Bundle(n, Options(calib=parse_calib("c,xp,yp,k1,k2")))
        assert b.struct.e_img_sorted == (n is net)
        sol = b.run(State(sim.true_interior.copy(), sim.true_eo.copy(),
                          sim.true_points.copy()))
        for dense in (False, True):
            monkeypatch.setattr(precision, "_dense_is_cheaper", lambda stc, lay, d=dense: d)
            results.append(precision.compute(b, sol))
    ref = results[0]
    for pr in results[1:]:
        np.testing.assert_allclose(pr.point_cov, ref.point_cov, rtol=1e-7,
                                   atol=1e-8 * np.abs(ref.point_cov).max())
    back = np.argsort(perm)
    for pr in results[2:]:
        np.testing.assert_allclose(pr.redundancy_numbers[back], ref.redundancy_numbers,
                                   atol=1e-8)


def test_redundancy_numbers_of_some_points_equal_those_of_all():
    """precision.redundancy_numbers for a subset of the point blocks (what data
    snooping recomputes near its rejections) gives those observations the
    numbers of the whole computation, NaN to the other eliminated ones, and
    all of them equal compute's."""
    sim = simulate.slope(seed=5, n_targets=40)
    b = Bundle(sim.network, Options(calib=parse_calib("c,xp,yp,k1,k2")))
    sol = b.run(State(sim.true_interior.copy(), sim.true_eo.copy(), sim.true_points.copy()))
    full = precision.compute(b, sol).redundancy_numbers
    np.testing.assert_array_equal(precision.redundancy_numbers(b, sol)[2], full)
    blocks = np.zeros(b.layout.n_blocks, bool)
    blocks[::3] = True
    part = precision.redundancy_numbers(b, sol, blocks)[2]
    stc = b.struct
    inside = np.zeros(len(full), bool)
    inside[stc.elim[blocks[stc.e_blk]]] = True
    inside[stc.red_obs] = True
    assert 0 < inside.sum() < len(full)
    np.testing.assert_allclose(part[inside], full[inside], atol=1e-10)
    assert np.isnan(part[~inside]).all()
