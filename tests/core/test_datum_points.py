"""The inner-constraint datum is defined by well-determined points only
(datum.select_datum_points): a point left out, seen twice, seen along nearly
parallel rays or too far away to intersect must not change the precision of
the others (issue 8: one ray added to the slope example once grew sX from
0.57 to 15.95 mm)."""
import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.rotation import rotation_matrix


def _with_point(sim, xyz, photos, name="EXTRA", sigma_px=0.1):
    return simulate.with_target(sim.network, sim.true_eo, xyz, photos, name, sigma_px)


@pytest.fixture(scope="module")
def base():
    sim = simulate.slope(seed=4, n_targets=40, n_stations=4)
    return sim, adjust(sim.network, datum="inner-points")


def _sigmas(res, n):
    """√trace of each point's covariance: the frame of a free network follows
    its approximations, which the added point may change (σX, σY, σZ then
    rotate into each other), the trace does not."""
    return np.sqrt(np.einsum("nii->n", res.precision.point_cov[:n]))


def _along_view(sim, photos, distance):
    """A point ``distance`` m from the photos' mean centre along their mean
    viewing direction (near the centre of every one of them)."""
    c = sim.true_eo[photos, :3].mean(axis=0)
    m = rotation_matrix(*sim.true_eo[photos, 3:].T)           # rows: camera axes
    d = -m[:, 2, :].mean(axis=0)                              # the camera looks along −z
    return c + distance * d / np.linalg.norm(d)


STATION = [0, 1, 2]          # the three rolled photos of one station, ~1 m apart
MIDDLE = [3, 4, 6]           # photos of the two middle stations, 22 m apart


CASES = {
    "one ray": lambda sim: (sim.true_points.mean(axis=0) + [1.0, 1.0, 0.5], [0]),
    "two rays": lambda sim: (sim.true_points.mean(axis=0) + [1.0, 1.0, 0.5], [0, 9]),
    "one station (rays ~1 deg apart)": lambda sim: (_along_view(sim, STATION, 55.0), STATION),
    "far behind the face": lambda sim: (_along_view(sim, MIDDLE, 3000.0), MIDDLE),
    "at infinity (parallel rays)": lambda sim: (_along_view(sim, STATION, 1e7), STATION),
}


@pytest.mark.parametrize("case", list(CASES))
def test_weak_point_leaves_the_others_sigma_alone(base, case):
    sim, ref = base
    xyz, photos = CASES[case](sim)
    net = _with_point(sim, xyz, photos)
    res = adjust(net, datum="inner-points")
    n = sim.network.n_targets
    ratio = _sigmas(res, n) / _sigmas(ref, n)
    assert np.all(np.abs(ratio - 1.0) < 0.01), (case, ratio.min(), ratio.max())
    assert res.datum_points[n] == False                         # noqa: E712
    assert "EXTRA" not in res.summary()["datum_points"]


def test_left_out_point_leaves_no_trace(base):
    """A one-ray target is left out before anything is computed: the result
    is the same to the last digits (the slope-example report of issue 8)."""
    sim, ref = base
    net = _with_point(sim, sim.true_points.mean(axis=0), [0])
    res = adjust(net, datum="inner-points")
    n = sim.network.n_targets
    np.testing.assert_allclose(res.state.points[:n], ref.state.points, atol=1e-9)
    np.testing.assert_allclose(res.precision.point_cov[:n], ref.precision.point_cov,
                               rtol=1e-7, atol=1e-16)
    assert any("EXTRA" in w and "one photo" in w for w in res.warnings)


def test_datum_points_are_named_in_the_summary(base):
    sim, ref = base
    s = ref.summary()
    assert len(s["datum_points"]) + len(s["datum_points_excluded"]) == ref.point_used.sum()
    assert len(s["datum_points"]) >= 0.8 * ref.point_used.sum()
    assert ">= 3 rays" in s["datum_rule"]


def test_weak_point_in_the_datum_would_change_the_others(base):
    """The check above can fail: the same target seen from one station,
    forced into the inner constraints, moves the σ of the others by far more
    than 1 %."""
    from rockphoto_plugin.core import datum as datum_mod
    sim, ref = base
    xyz, photos = CASES["one station (rays ~1 deg apart)"](sim)
    net = _with_point(sim, xyz, photos)
    n = sim.network.n_targets
    select = datum_mod.select_datum_points

    def with_extra(cov, rays, *a, **k):
        mask, rule = select(cov, rays, *a, **k)
        mask[n] = True
        return mask, rule
    datum_mod.select_datum_points = with_extra
    try:
        res = adjust(net, datum="inner-points")
    finally:
        datum_mod.select_datum_points = select
    ratio = _sigmas(res, n) / _sigmas(ref, n)
    assert np.max(np.abs(ratio - 1.0)) > 0.05, ratio.max()
