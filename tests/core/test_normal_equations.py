"""The normal equations, their Schur complement and the back substitution
(normal_equations.py) against the same quantities formed densely from the
Jacobian, on random Jacobians of a small network with every special case:
two cameras, observations in no particular order, points in the reduced
block (scale-bar ends), fixed control coordinates and a point observed twice
in one photo."""
import numpy as np
import pytest

from rockphoto_plugin.core.normal_equations import (Layout, Structure, assemble,
                                                    back_substitute, invert_blocks, schur)


def _network(rng, n_img=7, n_pt=30, shuffle=True, reduced=(3, 8), free=(0, 1, 2, 3, 4)):
    img, pt = [], []
    for t in range(n_pt):
        for i in rng.choice(n_img, size=rng.integers(2, 6), replace=False):
            img.append(i)
            pt.append(t)
    # two observations of one point in one photo (a point measured twice)
    img, pt = np.array(img + [img[0], img[5]]), np.array(pt + [pt[0], pt[5]])
    order = rng.permutation(len(img)) if shuffle else np.lexsort((pt, img))
    img, pt = img[order], pt[order]
    cam = img % 2
    fixed = np.zeros((n_pt, 3), bool)
    fixed[5] = True
    fixed[9, 2] = True
    fixed[reduced[0] if reduced else 0, 1] = True
    lay = Layout.build(2, n_img, n_pt, list(free), reduced, fixed)
    return lay, Structure(lay, img, pt, cam, n_img, 2)


def _dense(lay, st, f, jp, jc, w):
    """N and b over all unknowns: the reduced block, then 3 per point block."""
    n_red = lay.n_red
    n = n_red + 3 * lay.n_blocks
    a = np.zeros((2 * len(f), n))
    for i in range(len(f)):
        rows = slice(2 * i, 2 * i + 2)
        a[rows, st.cols[i]] += jc[i]
        t = st.pt[i]
        jpt = jp[i] * ~lay.fixed[t]
        if lay.pt_block[t] >= 0:
            a[rows, n_red + 3 * lay.pt_block[t] + np.arange(3)] += jpt
        else:
            a[rows, lay.pt_red_cols[t]] += jpt
    wr = np.repeat(w, 2)
    big_n = a.T @ (wr[:, None] * a)
    big_b = -a.T @ (wr * f.ravel())
    # fixed coordinates of eliminated points: a unit row/column (as assemble)
    for t in np.flatnonzero(lay.pt_block >= 0):
        for k in np.flatnonzero(lay.fixed[t]):
            j = n_red + 3 * lay.pt_block[t] + k
            big_n[j, :] = big_n[:, j] = 0.0
            big_n[j, j] = 1.0
    return big_n, big_b


@pytest.mark.parametrize("shuffle,reduced,free", [(True, (3, 8), (0, 1, 2, 3, 4)),
                                                  (False, (), (0, 1, 2, 3, 4)),
                                                  (True, (), (0, 3, 6)), (False, (2,), ())])
def test_schur_and_back_substitution_match_dense_elimination(shuffle, reduced, free):
    rng = np.random.default_rng(7)
    lay, st = _network(rng, shuffle=shuffle, reduced=reduced, free=free)
    n = len(st.pt)
    f = rng.standard_normal((n, 2))
    jp = rng.standard_normal((n, 2, 3))
    je = rng.standard_normal((n, 2, 6))
    ji = rng.standard_normal((n, 2, 10))
    w = rng.uniform(0.5, 2.0, n)
    jc = np.concatenate([je, ji[:, :, lay.free_interior]], axis=2)
    nrm = assemble(st, f, jp, jc, w, [])
    big_n, big_b = _dense(lay, st, f, jp, jc, w)
    n_red = lay.n_red
    cc, pp = slice(0, n_red), slice(n_red, None)
    np.testing.assert_allclose(nrm.n_cc, big_n[cc, cc], atol=1e-12)
    np.testing.assert_allclose(nrm.b_c, big_b[cc], atol=1e-12)
    blocks = np.array([big_n[pp, pp][3 * k:3 * k + 3, 3 * k:3 * k + 3]
                       for k in range(lay.n_blocks)])
    np.testing.assert_allclose(nrm.n_pp, blocks, atol=1e-12)
    np.testing.assert_allclose(nrm.b_p.ravel(), big_b[pp], atol=1e-12)
    assert nrm.cost == pytest.approx(float(np.sum(w[:, None] * f * f)))

    binv, bad = invert_blocks(nrm.n_pp)
    assert not bad.any()
    s, rhs = schur(st, nrm, nrm.n_cc, binv, chunk=7)        # several chunks of pairs
    n_pp_inv = np.linalg.inv(big_n[pp, pp])
    s_ref = big_n[cc, cc] - big_n[cc, pp] @ n_pp_inv @ big_n[pp, cc]
    rhs_ref = big_b[cc] - big_n[cc, pp] @ n_pp_inv @ big_b[pp]
    np.testing.assert_allclose(s, s_ref, atol=1e-9 * np.abs(s_ref).max())
    np.testing.assert_allclose(rhs, rhs_ref, atol=1e-9 * np.abs(rhs_ref).max())

    dc = rng.standard_normal(n_red)
    dp = back_substitute(st, nrm, binv, dc)
    dp_ref = n_pp_inv @ (big_b[pp] - big_n[pp, cc] @ dc)
    np.testing.assert_allclose(dp.ravel(), dp_ref, atol=1e-9 * np.abs(dp_ref).max())


def test_precision_pairs_are_every_ordered_pair_once_grouped_by_photo_pair():
    rng = np.random.default_rng(3)
    lay, st = _network(rng, reduced=(3,))
    sa, so, starts, gi, gj = st.precision_pairs()
    got = sorted(zip(sa.tolist(), so.tolist()))
    want = sorted((s, o) for s in range(len(st.elim)) for o in range(len(st.elim))
                  if st.e_blk[s] == st.e_blk[o])
    assert got == want
    assert st.n_ordered_pairs == len(want)
    bounds = np.r_[starts, len(sa)]
    for k in range(len(starts)):
        s_k, o_k = sa[bounds[k]:bounds[k + 1]], so[bounds[k]:bounds[k + 1]]
        assert np.all(st.e_img[s_k] == gi[k]) and np.all(st.e_img[o_k] == gj[k])
        assert len(np.unique(o_k)) == len(o_k) or st.has_twins


def test_precision_with_a_target_measured_twice_in_one_photo():
    """The photo-pair and the dense paths of the precision agree when a
    target has two observations in one photo (the pairs of one photo pair
    then share their destination)."""
    from dataclasses import replace

    from rockphoto_plugin.core import precision, simulate
    from rockphoto_plugin.core.camera_model import parse_calib
    from rockphoto_plugin.core.solver import Bundle, Options, State
    sim = simulate.slope(seed=4, n_targets=30, n_scalebars=0)
    net = sim.network
    k = 7
    add = lambda a: np.r_[a, a[k:k + 1]]          # noqa: E731
    net = replace(net, obs_image=add(net.obs_image), obs_target=add(net.obs_target),
                  obs_px=np.r_[net.obs_px, net.obs_px[k:k + 1] + 0.3],
                  obs_sigma_px=add(net.obs_sigma_px))
    b = Bundle(net, Options(calib=parse_calib("c,k1")))
    assert b.struct.has_twins
    sol = b.run(State(sim.true_interior.copy(), sim.true_eo.copy(), sim.true_points.copy()))
    dense = precision._dense_is_cheaper
    try:
        precision._dense_is_cheaper = lambda stc, lay: False
        p_pairs = precision.compute(b, sol)
        precision._dense_is_cheaper = lambda stc, lay: True
        p_dense = precision.compute(b, sol)
    finally:
        precision._dense_is_cheaper = dense
    np.testing.assert_allclose(p_pairs.point_cov, p_dense.point_cov, rtol=1e-8, atol=1e-16)
    np.testing.assert_allclose(p_pairs.redundancy_numbers, p_dense.redundancy_numbers,
                               atol=1e-10)
    assert abs(p_pairs.redundancy_numbers.sum() - p_pairs.redundancy) < 1e-6


@pytest.mark.parametrize("lam", [0.0, 1e-3, 1.0])
def test_predicted_decrease_is_the_linear_model_of_the_step(lam):
    """solver._predicted_decrease (which ends a run without evaluating its last
    step) against Σ w (F + J dx)² evaluated directly, for an undamped and damped
    step with the datum constraints, scale bars and weighted control."""
    from rockphoto_plugin.core import simulate
    from rockphoto_plugin.core.camera_model import parse_calib
    from rockphoto_plugin.core.solver import Bundle, Options, State, _predicted_decrease
    sim = simulate.slope(seed=2, n_targets=25)
    b = Bundle(sim.network, Options(calib=parse_calib("c,k1")))
    rng = np.random.default_rng(0)
    st = State(sim.true_interior.copy(), sim.true_eo + rng.normal(0, 1e-3, sim.true_eo.shape),
               sim.true_points + rng.normal(0, 5e-3, sim.true_points.shape))
    ev = b.evaluate(st)
    nrm = b.normals(st, ev)[0]
    dc, dp, bad, fact = b.solve_step(nrm, st, lam)
    # the linear model of the cost: Σ w F² − 2 dxᵀb + dxᵀ N dx with the undamped,
    # unconstrained N: dcᵀN_cc dc + 2 dpᵀN_pc dc + dpᵀN_pp dp
    st_ = b.struct
    v = np.einsum("nij,nj->ni", nrm.w_pe, dc[b.layout.eo_cols[st_.e_img]])
    v += np.einsum("nij,nj->ni", nrm.w_pi, dc[b.layout.cam_cols[st_.e_cam]])   # N_pc dc
    dxndx = (dc @ nrm.n_cc @ dc + 2 * np.sum(v * dp[st_.e_blk]) +
             np.einsum("ni,nij,nj->", dp, nrm.n_pp, dp))
    linear = 2 * (dc @ nrm.b_c + np.sum(dp * nrm.b_p)) - dxndx
    # and it is what the cost does for a small step
    actual = ev[-1] - b.evaluate(b.apply(st, dc, dp))[-1]
    assert actual == pytest.approx(linear, rel=2e-2)
    assert _predicted_decrease(nrm, dc, dp, lam, fact) == pytest.approx(linear, rel=1e-6)
