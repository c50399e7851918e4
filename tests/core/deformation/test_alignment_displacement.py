import numpy as np
import pytest

from rockphoto_plugin.core.deformation import alignment, displacement, simulate
import mc


def test_fit_similarity_recovers_transform_and_guards_reflection():
    rng = np.random.default_rng(0)
    y = rng.normal(size=(10, 3)) * 10
    R = simulate.rotation_about([1, 2, 3], 0.7)
    x = 1.01 * y @ R.T + [5, -3, 2]
    T = alignment.fit_similarity(x, y)
    assert np.allclose(T.R, R) and np.isclose(T.s, 1.01) and np.allclose(T.apply(y), x)
    mirrored = y * [1, 1, -1]
    T2 = alignment.fit_similarity(mirrored, y, scale=False)
    assert np.isclose(np.linalg.det(T2.R), 1.0)


def test_detection_false_alarm_and_sigma():
    det_lo, fa_lo, z_lo, _ = mc.run_block(0.3, draws=150)
    det_hi, fa_hi, z_hi, _ = mc.run_block(2.0, draws=150)
    assert det_lo < 0.25
    assert det_hi > 0.95
    for fa in (fa_lo, fa_hi):
        assert 0.02 < fa < 0.09          # alpha = 0.05
    # estimates stay within their sigma: E[e^T C^-1 e] = 3
    assert 2.7 < z_hi < 3.3


def test_moved_reference_point_identified():
    rate, others, _ = mc.run_moved_reference(3.0, draws=100)
    assert rate > 0.9
    assert others < 0.4


def test_named_reference_points_not_pruned_but_test_fails():
    eps, _ = simulate.scenario(seed=3, days=(0, 1), moved_ref="T20",
                               moved_ref_shift=(0.05, 0, 0))
    names = ["T%02d" % i for i in range(15, 26)]
    al = alignment.align(eps[0], eps[1], stable=names)
    assert al.stable == names and not al.test["passed"] and al.warnings


def test_trend_plunge_convention():
    tr, pl = displacement.trend_plunge([[0, 0, -1], [1, 0, 0], [0, -1, 1], [0, 0, 1]])
    assert np.allclose(tr, [0, 90, 180, 180]) and np.allclose(pl, [0, 0, 45, 0])
    tr2, _ = displacement.trend_plunge([[1, 0, 0]], north_azimuth=100)
    assert np.isclose(tr2[0], 190)
    v = displacement.vector_from_trend_plunge(123.0, 31.0, 10.0)
    t3, p3 = displacement.trend_plunge(v, 10.0)
    assert np.isclose(t3[0], 123.0) and np.isclose(p3[0], 31.0)


def test_mdd_noncentrality_power():
    from scipy import stats
    lam = displacement.noncentrality(0.05, 0.8, 3)
    assert stats.ncx2.sf(stats.chi2.ppf(0.95, 3), 3, lam) == pytest.approx(0.8, abs=1e-6)


def test_toppling_block_detected_moving_out_of_face():
    top = ["T33", "T34", "T35", "T25", "T26", "T27"]
    hits = 0
    for seed in range(20):
        eps, tr = simulate.scenario(seed=seed, geometry_seed=0, days=(0, 1), topple=top,
                                    topple_rate=6e-3)
        al = alignment.align(eps[0], eps[1])
        D = displacement.displacements(eps[0], al.epoch, al.stable, al.u)
        idx = D.index()
        top_row = [t for t in top if tr["xyz0"][tr["targets"].index(t), 1] > 18]
        for t in top_row:
            i = idx[t]
            hits += bool(D.significant[i]) and D.d[i, 2] > 0
        assert abs(D.trend[idx[top_row[0]]] - 180) < 45
    assert hits / (20 * len(top_row)) > 0.85
