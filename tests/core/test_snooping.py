"""Data snooping rounds: the level follows the number of tested coordinates
and the tail of the bulk (blunders.rejection_level), the rounds end at a
fixed point or at an explicit, reported round limit, a heavy-tailed but
blunder-free set is not peeled, and real blunders in it are still found."""
import copy
import io

import numpy as np
import pytest
from scipy import stats

from rockphoto_plugin.commands.adjust import print_summary
from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.blunders import rejection_level

from test_blunders import inject


def test_level_is_bonferroni_for_gaussian_residuals():
    rng = np.random.default_rng(0)
    w = np.abs(rng.standard_normal((50000, 2)))
    level, k, s = rejection_level(w, 4.0)
    assert k == pytest.approx(stats.norm.isf(0.05 / (2 * w.size)))
    assert s == pytest.approx(1.0, abs=0.03)
    assert level == pytest.approx(k * s)
    # a few gross blunders do not move it (the stretch is read at the 99 % point)
    w[:20] = 50.0
    assert rejection_level(w, 4.0)[0] == pytest.approx(level, rel=0.01)
    # a small set keeps the critical value as its floor
    assert rejection_level(w[100:105], 4.0)[0] == 4.0


def test_level_stretches_with_a_heavy_tail():
    rng = np.random.default_rng(1)
    t = rng.standard_t(4, (50000, 2))
    w = np.abs(t / t.std())
    level, k, s = rejection_level(w, 4.0)
    assert 1.15 < s < 1.4
    assert level == pytest.approx(k * s)


@pytest.fixture(scope="module")
def heavy_tailed():
    """A slope of 200 targets with image noise 0.1 px Gaussian plus 0.1 px
    Student-t (5 degrees of freedom): heavy-tailed, no blunder."""
    net = simulate.slope(seed=3, n_targets=200).network
    noisy = copy.copy(net)
    noisy.obs_px = net.obs_px + 0.1 * np.random.default_rng(7).standard_t(5, net.obs_px.shape)
    return noisy


def test_heavy_tailed_set_is_not_peeled(heavy_tailed):
    r = adjust(heavy_tailed)
    sn = r.summary()["snooping"]
    # the fixed level |w| > 4 (the old rule) took 9 of these 2785 observations
    assert len(r.rejected) <= 0.002 * heavy_tailed.n_obs
    assert sn["stop"] == "fixed point" and sn["rounds"] <= 4
    assert sn["level"] > 4.0
    assert sn["sigma0_after"] > 0.97 * sn["sigma0_before"]


def test_blunders_in_a_heavy_tailed_set_are_found(heavy_tailed):
    net, names, idx = inject(heavy_tailed, np.random.default_rng(11), 4)
    r = adjust(net)
    found = {(i, t) for i, t, w in r.rejected}
    assert names <= found
    assert len(found) <= len(names) + 0.002 * net.n_obs
    assert r.snooping["stop"] == "fixed point"


@pytest.fixture(scope="module")
def blundered():
    """Four blunders of 2-5 px among 2800 observations: few enough for the
    w-test rounds alone (no robust start, see test_robust_start)."""
    sim = simulate.slope(seed=5, n_targets=200)
    return inject(sim.network, np.random.default_rng(5), 4)


def test_fixed_point_is_reported(blundered):
    net, names, idx = blundered
    r = adjust(net)
    s = r.summary()
    sn = s["snooping"]
    assert {(d["image"], d["target"]) for d in s["rejected"]} == names
    assert sn["stop"] == "fixed point" and sn["rejected"] == len(names)
    assert sn["sigma0_after"] < sn["sigma0_before"]
    assert "robust_start" not in sn
    # the last check uses exact redundancy numbers
    assert sn["exact_redundancy_rounds"] >= 2
    out = io.StringIO()
    print_summary(s, out)
    assert "stopped: fixed point" in out.getvalue()


def test_round_limit_is_reported(blundered):
    net, names, idx = blundered
    r = adjust(net, max_rounds=1)
    s = r.summary()
    assert s["snooping"]["stop"] == "round limit"
    assert any("round limit" in w for w in s["warnings"])
    assert len(r.rejected) >= 1


def test_no_snooping_summary_without_rejection(blundered):
    net, names, idx = blundered
    assert "snooping" not in adjust(net, reject=False).summary()
