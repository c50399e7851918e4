"""Control points and scale bars are observations too (issue 8): a wrong
control coordinate or bar length is found and named, a control layout that
cannot fix the datum is refused before adjusting, a weak one is measured."""
import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.control import check_geometry
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.core.network import ScaleBar


@pytest.fixture(scope="module")
def sim():
    return simulate.slope(seed=11, n_targets=50, n_stations=4, n_scalebars=0)


def _spread(sim, k=5):
    """Targets at the corners and the centre of the face."""
    p = sim.true_points
    picks = [np.argmin(p[:, 0] + p[:, 1]), np.argmax(p[:, 0] + p[:, 1]),
             np.argmin(p[:, 0] - p[:, 1]), np.argmax(p[:, 0] - p[:, 1]),
             np.argmin(np.linalg.norm(p - p.mean(axis=0), axis=1))]
    return np.array(picks[:k])


def _with_control(sim, targets, sigma=0.001, offsets=None, seed=0):
    """The simulated network with control at ``targets``: true coordinates
    plus N(0, sigma) (σ 0 = fixed, no noise), plus ``offsets`` {index: xyz}."""
    rng = np.random.default_rng(seed)
    net = simulate.with_target(sim.network, sim.true_eo, sim.true_points[0], [0, 1], "DUMMY")
    net = net.subset(np.arange(net.n_obs) < sim.network.n_obs)      # a copy, no extra
    net.target_names = list(sim.network.target_names)
    xyz = sim.true_points[targets] + rng.normal(0, sigma, (len(targets), 3))
    for i, d in (offsets or {}).items():
        xyz[i] += d
    net.control_target = np.asarray(targets, int)
    net.control_xyz = xyz
    net.control_sigma = np.full((len(targets), 3), float(sigma))
    return net


def _true_error(res, sim):
    return np.sqrt(np.mean((res.state.points - sim.true_points) ** 2))


def test_good_control_passes_its_check(sim):
    res = adjust(_with_control(sim, _spread(sim)))
    s = res.summary()
    assert res.converged and not res.control_check.rejected
    assert all(not c["rejected"] and c["test"] < c["limit"] for c in s["control_check"])
    assert not any("control" in w for w in res.warnings), res.warnings
    assert _true_error(res, sim) < 0.003


@pytest.mark.parametrize("sigma", [0.001, 0.0])
def test_control_point_one_metre_off_is_found_and_named(sim, sigma):
    """Issue 8: 1 m off with σ 1 mm gave sigma0 19 and points 0.5 m wrong;
    held fixed (σ 0) it cannot be tested inside the adjustment at all."""
    targets = _spread(sim)
    net = _with_control(sim, targets, sigma, offsets={2: [1.0, 0.0, 0.0]})
    res = adjust(net)
    bad = sim.network.target_names[targets[2]]
    assert res.control_check.rejected == [bad]
    assert any(("control point '%s'" % bad) in w and "tie point" in w for w in res.warnings)
    entry = [c for c in res.summary()["control_check"] if c["target"] == bad][0]
    assert entry["rejected"] and abs(entry["dX"] - 1.0) < 0.02       # control − network
    assert res.precision.sigma0 < 1.2
    assert _true_error(res, sim) < 0.005                  # nothing is 0.5 m wrong


def test_three_control_points_with_a_blunder_are_refused(sim):
    """With three points the wrong one cannot be singled out: refuse, and
    name the points with their misfits."""
    targets = _spread(sim, 3)
    net = _with_control(sim, targets, 0.001, offsets={1: [0.0, 1.0, 0.0]})
    with pytest.raises(AdjustmentError, match="cannot be identified with 3 control points") as e:
        adjust(net)
    for t in targets:
        assert sim.network.target_names[t] in str(e.value)


def test_noisy_fixed_control_is_reported_not_rejected(sim):
    """Control held fixed but a few mm out of shape (two corners pulled one
    way, two the other): no single point is to blame; the adjustment goes on
    and says how badly the control fits."""
    net = _with_control(sim, _spread(sim), 0.0)
    net.control_xyz = net.control_xyz + [[0.004, 0, 0], [0.004, 0, 0], [-0.004, 0, 0],
                                         [-0.004, 0, 0], [0, 0, 0]]
    res = adjust(net)
    assert not res.control_check.rejected
    assert any("worse than their sigma" in w for w in res.warnings), res.warnings


def test_too_few_or_collinear_control_is_refused_before_adjusting():
    with pytest.raises(AdjustmentError, match="2 control point.*cannot fix the datum"):
        check_geometry(["A", "B"], np.array([[0, 0, 0], [10, 0, 0.0]]))
    line = np.array([[0, 0, 0], [20, 0.001, 0], [40, -0.002, 0.001]])
    with pytest.raises(AdjustmentError, match="lie on one line") as e:
        check_geometry(["A", "B", "C"], line)
    assert "'A'" not in str(e.value) and "A, B, C" in str(e.value)
    check_geometry(["A", "B", "C"], line + [[0, 0, 0], [0, 2.0, 0], [0, 0, 0]])


def test_two_control_points_refused_by_adjust(sim):
    with pytest.raises(AdjustmentError, match="cannot fix the datum"):
        adjust(_with_control(sim, _spread(sim, 2)))


def test_nearly_collinear_control_converges_and_warns(sim):
    """Three control points within ~0.4 m of a 40 m line: the rotation about
    the line is weakly fixed.  The adjustment converges (it starts from the
    free network moved onto the control) and says how weak the control is."""
    p = sim.true_points
    a, b = np.argmin(p[:, 0]), np.argmax(p[:, 0])
    u = (p[b] - p[a]) / np.linalg.norm(p[b] - p[a])
    lateral = np.linalg.norm(np.cross(p - p[a], u), axis=1)
    lateral[[a, b]] = np.inf
    c = int(np.argmin(lateral))
    res = adjust(_with_control(sim, np.array([a, b, c])))
    assert res.converged
    msg = [w for w in res.warnings if "fixes the network weakly" in w]
    assert msg and "nearly on one line" in msg[0], res.warnings


# --- scale bars ----------------------------------------------------------------------

def _with_bars(sim, pairs):
    """pairs: [(i, j, length or None for the true length)]."""
    net = _with_control(sim, _spread(sim))
    net.control_target = np.zeros(0, int)
    net.control_xyz = np.zeros((0, 3))
    net.control_sigma = np.zeros((0, 3))
    bars = []
    for i, j, length in pairs:
        true = float(np.linalg.norm(sim.true_points[i] - sim.true_points[j]))
        bars.append(ScaleBar(i, j, true if length is None else length, 0.001))
    net.scalebars = bars
    return net


def _far_pairs(sim, n):
    order = np.argsort(sim.true_points[:, 0])
    return [(int(order[k]), int(order[-1 - k])) for k in range(n)]


def test_two_contradicting_bars_are_refused(sim):
    """Issue 8: a 50 m bar between the same targets as the 63.83 m one gave
    sigma0 276 and no word.  Two bars that alone fix the scale tie: refuse."""
    (i, j), = _far_pairs(sim, 1)
    net = _with_bars(sim, [(i, j, None), (i, j, 50.0)])
    with pytest.raises(AdjustmentError, match="contradict each other") as e:
        adjust(net)
    assert "(50 m)" in str(e.value)


def test_one_wrong_bar_among_three_is_rejected(sim):
    pairs = _far_pairs(sim, 3)
    net = _with_bars(sim, [(pairs[0][0], pairs[0][1], None), (pairs[1][0], pairs[1][1], None),
                           (pairs[2][0], pairs[2][1], 30.0)])
    res = adjust(net)
    s = res.summary()
    assert len(s["scalebars"]) == 2 and s["scalebars_rejected"][0]["length_m"] == 30.0
    assert any("disagrees with the network" in w and "(30 m)" in w for w in res.warnings)
    assert all(b["w"] is not None and b["w"] < 4 for b in s["scalebars"])


def test_single_bar_is_said_to_be_unchecked(sim):
    (i, j), = _far_pairs(sim, 1)
    res = adjust(_with_bars(sim, [(i, j, None)]))
    assert any("rests on one scale bar" in w for w in res.warnings)
    assert res.summary()["scalebars"][0]["w"] is None


def test_wrong_bar_is_named_without_rejection(sim):
    pairs = _far_pairs(sim, 3)
    net = _with_bars(sim, [(a, b, None) for a, b in pairs[:2]] + [(*pairs[2], 30.0)])
    res = adjust(net, reject=False)
    assert any("fails its test" in w and "(30 m)" in w for w in res.warnings)
