"""The covariance of the inner-constraint solutions against the dense
formula of the seed, eq. 3.6.15: Q = (N + GᵀG)⁻¹ N (N + GᵀG)⁻¹, with G the
inner constraints on the points only (G3, eq. 4.3.3) or on the photos and the
points (G1G3, eq. 4.3.4)."""
import numpy as np
import pytest

from rockphoto_plugin.core import datum as datum_mod
from rockphoto_plugin.core import precision, simulate
from rockphoto_plugin.core.camera_model import parse_calib
from rockphoto_plugin.core.solver import Bundle, Options, State


def _dense_normals(b, st):
    """N = JᵀWJ of the whole bundle, unknowns ordered as the reduced block
    (interior, EO) then the points."""
    lay = b.layout
    f, jp, jc, _ = b.misclosures(st)
    img, pt, cam = b._obs()
    n_red = lay.n_red
    j = np.zeros((2 * len(f), n_red + 3 * lay.n_blocks))
    for o in range(len(f)):
        for a in range(2):
            r = 2 * o + a
            j[r, lay.eo_cols[img[o]]] = jc[o, a, :6]
            j[r, lay.cam_cols[cam[o]]] = jc[o, a, 6:]
            j[r, n_red + 3 * lay.pt_block[pt[o]] + np.arange(3)] = jp[o, a]
    w = np.repeat(1.0 / b.obs_sigma[b.active] ** 2, 2)
    return j.T @ (w[:, None] * j)


@pytest.mark.parametrize("datum", ["inner-points", "inner-all"])
def test_point_covariance_equals_eq_3_6_15(datum):
    sim = simulate.slope(seed=8, n_targets=14, n_stations=3, photos_per_station=2,
                         n_scalebars=0)
    net = sim.network
    b = Bundle(net, Options(datum=datum, calib=parse_calib("c,k1")))
    sol = b.run(State(sim.true_interior.copy(), sim.true_eo.copy(), sim.true_points.copy()))
    pr = precision.compute(b, sol)
    st = sol.state
    lay = b.layout
    n = _dense_normals(b, st)
    hp, he = datum_mod.null_space_blocks(st.points, st.eo, with_scale=True)
    h = np.zeros((n.shape[0], 7))
    h[lay.eo_cols.ravel()] = he.reshape(-1, 7)
    h[lay.n_red:] = hp.reshape(-1, 7)
    np.testing.assert_allclose(n @ h, 0.0, atol=1e-6 * np.abs(n).max())   # the 7 defects
    g = h.T.copy()
    if datum == "inner-points":
        g[:, :lay.n_red] = 0.0                       # G3: object points only
    a = np.linalg.inv(n + g.T @ g)
    q = a @ n @ a
    q_pts = q[lay.n_red:, lay.n_red:]
    blocks = np.stack([q_pts[3 * i:3 * i + 3, 3 * i:3 * i + 3] for i in range(net.n_targets)])
    np.testing.assert_allclose(pr.point_cov, pr.sigma0 ** 2 * blocks, rtol=1e-5,
                               atol=1e-9 * np.abs(blocks).max())
