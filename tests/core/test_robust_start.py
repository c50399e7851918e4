"""Blunders under contamination (issue 16.1): the bundled example
``examples/slope`` (σ 0.1 px, three blunders of its own) with 2–20 % of its
image points moved by 3–30 px, and with one 2000 px blunder in different
photos, is cleaned by the robust start (:mod:`robust_start`) and data
snooping: ≥ 95 % of the blunders found, ≤ 5 % of the rejections false,
sigma0 back at the clean value.  Clean and heavy-tailed (Student-t) sets do
not start robustly and are not peeled; a fixed point with sigma0 far above
1 is not called a fixed point."""
import copy
import csv
import io
import os
import time

import numpy as np
import pytest

from rockphoto_plugin.commands.adjust import print_summary
from rockphoto_plugin.core import robust_start, simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.project_files import read_network

EX = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")


@pytest.fixture(scope="module")
def example():
    """The example network, its own blunders (truth_blunders.csv) and the
    sigma0 of its clean adjustment."""
    p = lambda n: os.path.join(EX, n)         # noqa: E731
    net = read_network(p("cameras.csv"), p("images.csv"), p("observations.csv"),
                       p("scalebars.csv"))
    index = {(net.image_names[j], net.target_names[t]): o
             for o, (j, t) in enumerate(zip(net.obs_image, net.obs_target))}
    with open(p("truth_blunders.csv"), newline="", encoding="utf-8") as fh:
        own = {index[(r["image"], r["target"])] for r in csv.DictReader(fh)}
    clean = adjust(net)
    assert {index[(i, t)] for i, t, _ in clean.rejected} == own
    return net, index, own, clean.precision.sigma0


def contaminate(net, fraction, rng, low=3.0, high=30.0):
    """``fraction`` of the observations moved by low–high px in random
    directions: (network, moved observation indices)."""
    bad = copy.copy(net)
    bad.obs_px = net.obs_px.copy()
    n = int(round(fraction * net.n_obs))
    idx = rng.choice(net.n_obs, n, replace=False)
    a = rng.uniform(0, 2 * np.pi, n)
    r = rng.uniform(low, high, n)
    bad.obs_px[idx] += np.c_[r * np.cos(a), r * np.sin(a)]
    return bad, set(idx.tolist())


def found_and_false(res, index, truth):
    rej = {index[(i, t)] for i, t, _ in res.rejected}
    return len(rej & truth), len(rej - truth)


@pytest.mark.parametrize("fraction", [0.02, 0.05, 0.10, 0.20])
def test_contamination_is_found(example, fraction):
    net, index, own, sigma0_clean = example
    for seed in (0, 1):
        bad, moved = contaminate(net, fraction, np.random.default_rng(seed))
        truth = moved | own
        t0 = time.process_time()
        res = adjust(bad)
        seconds = time.process_time() - t0
        found, false = found_and_false(res, index, truth)
        sn = res.summary()["snooping"]
        print("%2.0f %% (seed %d): %d blunders, %d found, %d false, sigma0 %.3f (clean %.3f), "
              "%.2f s CPU, robust start %s" % (100 * fraction, seed, len(truth), found, false,
                                                res.precision.sigma0, sigma0_clean, seconds,
                                                sn.get("robust_start")))
        assert found >= 0.95 * len(truth)
        assert false <= 0.05 * len(res.rejected)
        assert abs(res.precision.sigma0 - sigma0_clean) < 0.05 * sigma0_clean
        assert sn["stop"] == "fixed point"
        assert "robust_start" in sn and sn["robust_start"]["converged"]
    out = io.StringIO()
    print_summary(res.summary(), out)
    assert "robust start" in out.getvalue() and "stopped: fixed point" in out.getvalue()


@pytest.mark.parametrize("photo,target,angle", [("IMG_002", "T0041", 0.0),
                                                ("IMG_013", "T0005", 152.0),
                                                ("IMG_004", "T0001", 329.0),
                                                ("IMG_010", "T0052", 263.0)])
def test_one_gross_blunder(example, photo, target, angle):
    """One 2000 px blunder: found, nothing else rejected (before, it bent the
    first least squares so that snooping took up to 11 good observations)."""
    net, index, own, sigma0_clean = example
    bad = copy.copy(net)
    bad.obs_px = net.obs_px.copy()
    o = index[(photo, target)]
    a = np.radians(angle)
    bad.obs_px[o] += 2000.0 * np.array([np.cos(a), np.sin(a)])
    res = adjust(bad)
    found, false = found_and_false(res, index, own | {o})
    assert found == len(own) + 1 and false == 0, res.rejected
    assert abs(res.precision.sigma0 - sigma0_clean) < 0.05 * sigma0_clean
    assert res.summary()["snooping"]["robust_start"]["rejected"] >= 1


def heavy(net, df, seed=7):
    noisy = copy.copy(net)
    noisy.obs_px = net.obs_px + 0.1 * np.random.default_rng(seed).standard_t(df,
                                                                              net.obs_px.shape)
    return noisy


@pytest.mark.parametrize("df", [3, 5])
def test_heavy_tailed_set_starts_plainly_and_is_not_peeled(df):
    """Student-t noise (3 or 5 degrees of freedom) on a 200-target slope, no
    blunder: no robust start, at most 0.7 % rejected (the tail's extremes)."""
    net = heavy(simulate.slope(seed=3, n_targets=200).network, df)
    res = adjust(net)
    sn = res.summary()["snooping"]
    assert "robust_start" not in sn
    assert len(res.rejected) <= 0.007 * net.n_obs
    assert sn["stop"] == "fixed point"


def test_clean_networks_start_plainly(simulated):
    for kind in ("slope", "room", "tunnel"):
        sn = simulated.run(kind, 0)[1].summary()["snooping"]
        assert "robust_start" not in sn, kind


def test_detection_statistics():
    rng = np.random.default_rng(0)
    u = np.hypot(*rng.standard_normal((2, 20000)))
    assert robust_start.robust_scale(u) == pytest.approx(1.0, abs=0.03)
    assert robust_start.contamination(u) == pytest.approx(1.0, abs=0.03)
    assert not robust_start.needs_robust_start(u)
    t = np.hypot(*rng.standard_t(3, (2, 20000)))
    assert not robust_start.needs_robust_start(t)
    # 5 % of 30–300 sigma: a contaminated bulk
    bad = u.copy()
    bad[:1000] = rng.uniform(30, 300, 1000)
    assert robust_start.contamination(bad) > 3 and robust_start.needs_robust_start(bad)
    # a solution bent by a gross error: the median residual 10 x sigma and more
    assert robust_start.needs_robust_start(20.0 * u)
    assert not robust_start.needs_robust_start(5.0 * u)
    assert robust_start.trim_level(820) == pytest.approx(4.41, abs=0.01)


def test_sigma0_still_high_is_not_a_fixed_point(example):
    """Image sigma ten times too optimistic, no blunder beyond the example's
    own: snooping ends with nothing above its level but sigma0 ~10; the
    summary does not call that a fixed point."""
    net, index, own, sigma0_clean = example
    opt = copy.copy(net)
    opt.obs_sigma_px = net.obs_sigma_px / 10.0
    res = adjust(opt)
    s = res.summary()
    assert s["sigma0"] > 5
    assert s["snooping"]["stop"] == "sigma0 still high"
    out = io.StringIO()
    print_summary(s, out)
    text = out.getvalue()
    assert "fixed point" not in text and "sigma0 still high" in text
    assert any("sigma0 is" in w for w in s["warnings"])
