"""Data snooping: injected blunders of 2–5 px are found, rejected and
reported by photo and target; with reject=False nothing is rejected."""
import copy

import numpy as np
import pytest

from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.results_files import adjustment_files


def inject(net, rng, n):
    """Blunders in n observations of distinct photos and targets seen ≥ 4 times."""
    rays = np.bincount(net.obs_target, minlength=net.n_targets)
    order = rng.permutation(net.n_obs)
    chosen, imgs, tgts = [], set(), set()
    for o in order:
        j, t = net.obs_image[o], net.obs_target[o]
        if rays[t] >= 4 and j not in imgs and t not in tgts:
            chosen.append(o)
            imgs.add(j)
            tgts.add(t)
        if len(chosen) == n:
            break
    bad = copy.copy(net)
    bad.obs_px = net.obs_px.copy()
    size = rng.uniform(2.0, 5.0, n) * rng.choice([-1, 1], n)
    axis = rng.integers(0, 3, n)          # col, row or both
    for o, s, a in zip(chosen, size, axis):
        if a == 2:
            bad.obs_px[o] += s / np.sqrt(2)
        else:
            bad.obs_px[o, a] += s
    names = {(net.image_names[net.obs_image[o]], net.target_names[net.obs_target[o]])
             for o in chosen}
    return bad, names, np.array(chosen)


@pytest.fixture(scope="module")
def blundered(simulated):
    out = []
    for kind, seed, n in (("slope", 5, 4), ("room", 5, 3), ("tunnel", 5, 5)):
        sim = simulated.sim(kind, seed)
        net, names, idx = inject(sim.network, np.random.default_rng(seed), n)
        out.append((kind, sim, net, names, idx))
    return out


def test_blunders_found_and_rejected(blundered):
    for kind, sim, net, names, idx in blundered:
        r = adjust(net)
        found = {(i, t) for i, t, w in r.rejected}
        assert found == names, (kind, found, names)
        assert all(w > 4.0 for _, _, w in r.rejected)
        assert not r.active[idx].any()
        assert r.active.sum() == net.n_obs - len(idx)
        assert abs(r.precision.sigma0 - 1.0) < 0.15
        s = r.summary()
        assert {(d["image"], d["target"]) for d in s["rejected"]} == names
        # residuals.csv flags exactly those observations
        rows = adjustment_files(r)["residuals.csv"].splitlines()[1:]
        flagged = {tuple(x.split(",")[:2]) for x in rows if x.endswith(",1")}
        assert flagged == names


def test_no_rejection_when_disabled(blundered):
    kind, sim, net, names, idx = blundered[0]
    r = adjust(net, reject=False)
    assert r.rejected == [] and r.summary()["rejected"] == []
    assert r.active.all()
    assert r.precision.sigma0 > 2.0        # the blunders are still in there
    # the blundered observations carry the largest residuals
    big = np.argsort(-np.hypot(*r.residual_px.T))[:len(idx)]
    assert len(set(big) & set(idx)) >= len(idx) - 1


def test_clean_network_rejects_almost_nothing(simulated):
    total = sum(len(simulated.run(k, s)[1].rejected)
                for k in ("slope", "room", "tunnel") for s in (0, 1, 2))
    assert total <= 2


def test_critical_value_controls_rejection(blundered):
    kind, sim, net, names, idx = blundered[0]
    r = adjust(net, critical_value=1e6)
    assert r.rejected == []
