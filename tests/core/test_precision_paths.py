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
