"""Family-wise control of the alarms over the targets of one epoch (Holm /
Bonferroni / none), the MDD at the family-wise level, and the persistence rule.
Seeded Monte Carlo with modest draws; measured rates are printed (pytest -s)."""
import argparse
import csv
import json
import os

import numpy as np
import pytest

from rockphoto_plugin.commands import compare as compare_cmd
from rockphoto_plugin.core.deformation import analysis, displacement, rules, simulate
from rockphoto_plugin.core.errors import InputError
import mc

ALPHA = 0.05


def test_adjust_pvalues_known_values():
    p = np.array([0.01, 0.04, 0.03, 0.005])
    assert np.allclose(displacement.adjust_pvalues(p, "bonferroni"), [0.04, 0.16, 0.12, 0.02])
    # Holm: sorted 0.005*4, 0.01*3, 0.03*2, 0.04*1 -> running max 0.02 0.03 0.06 0.06
    assert np.allclose(displacement.adjust_pvalues(p, "holm"), [0.03, 0.06, 0.06, 0.02])
    assert np.allclose(displacement.adjust_pvalues(p, "none"), p)
    assert np.allclose(displacement.familywise_levels(p, 0.05, "holm"),
                       [0.05 / 3, 0.05 / 1, 0.05 / 2, 0.05 / 4])
    with pytest.raises(ValueError):
        displacement.adjust_pvalues(p, "fdr")


def test_familywise_false_alarm_rate_holm_vs_none():
    draws = 250
    r = mc.run_stable(draws, ALPHA)
    print("family-wise false-alarm rate, 40 stable targets, %d draws: %s" % (draws, r))
    se = np.sqrt(ALPHA * (1 - ALPHA) / draws)
    assert r["holm"] <= ALPHA + 2 * se
    assert r["bonferroni"] <= r["holm"]           # Holm rejects at least what Bonferroni does
    expect_none = 1 - (1 - ALPHA) ** 40           # 0.871
    se_none = np.sqrt(expect_none * (1 - expect_none) / draws)
    assert abs(r["none"] - expect_none) < 3 * se_none
    assert r["none"] > 10 * max(r["holm"], 1.0 / draws)


def test_block_detected_at_twice_familywise_mdd():
    det, fa, z2, mag = mc.run_block(2.0, draws=100, familywise="holm")
    print("block at 2x family-wise MDD (%.1f mm): detection %.3f, per-target false "
          "alarm %.4f" % (mag * 1e3, det, fa))
    assert det >= 0.80
    assert fa < ALPHA / 10
    assert 2.7 < z2 < 3.3
    # the engine's reported family-wise MDD is the MDD at alpha/m
    eps, truth = simulate.scenario(seed=1, geometry_seed=0, days=(0, 1))
    from rockphoto_plugin.core.deformation import alignment
    al = alignment.align(eps[0], eps[1])
    D = displacement.displacements(eps[0], al.epoch, al.stable, al.u)
    assert D.familywise == "holm" and D.alpha_familywise == pytest.approx(ALPHA / 40)
    ratio = np.sqrt(displacement.noncentrality(ALPHA / 40, 0.8, 3)
                    / displacement.noncentrality(ALPHA, 0.8, 3))
    assert np.allclose(D.mdd_familywise / D.mdd_max, ratio)
    assert np.all(D.p_adjusted >= D.p_value)
    Dn = displacement.displacements(eps[0], al.epoch, al.stable, al.u, familywise="none")
    assert np.allclose(Dn.mdd_familywise, Dn.mdd_max) and np.array_equal(
        Dn.significant, Dn.significant_unadjusted)


def _rules_persist():
    cond = [{"quantity": "displacement", "window_days": 10, "threshold": 0.01}]
    return rules.validate({"rules": [
        {"name": "each-epoch", "level": "II", "all": cond},
        {"name": "two-epochs", "level": "III", "persist_epochs": 2, "all": cond}]})


def _levels(res, targets=None):
    out = {}
    for r in res["displacements"]:
        if targets is None or r["target"] in targets:
            out[(r["epoch"], r["target"])] = r["level"]
    return out


@pytest.fixture
def no_strain(monkeypatch):
    # strain is irrelevant here and dominates the run time
    monkeypatch.setattr(analysis.strain, "strain_field", lambda *a, **k: [])


def test_persistence_suppresses_flukes_keeps_sustained_motion(no_strain):
    rs = _rules_persist()
    days = tuple(range(0, 80, 10))
    # stable slope, per-target test (familywise none): many single-epoch flukes
    n = p1 = p2 = 0
    for s in range(8):
        eps, _ = simulate.scenario(seed=900 + s, geometry_seed=0, days=days)
        lv = _levels(analysis.compare(eps[0], eps[1:], ruleset=rs, familywise="none"))
        n += len(lv)
        p1 += sum(v != "I" for v in lv.values())
        p2 += sum(v == "III" for v in lv.values())
    print("stable slope, 10-day windows: alarms per target-epoch persist=1 %.4f, "
          "persist=2 %.4f" % (p1 / n, p2 / n))
    assert 0.03 < p1 / n < 0.08
    assert p2 / n < p1 / n / 4
    # sustained motion: block at 2x the family-wise MDD per 10 days, Holm
    _e, truth = simulate.scenario(seed=0, days=(0, 1), geometry_seed=0)
    m = mc.mdd_along(truth["targets"], truth["Q"], ALPHA / 40)
    v = 2.0 * max(m[t] for t in mc.BLOCK) / 10.0 * mc.DIRECTION
    hit1 = hit2 = tot = 0
    for s in range(5):
        eps, _ = simulate.scenario(seed=950 + s, geometry_seed=0, days=days, block=mc.BLOCK,
                                   block_velocity=tuple(v))
        lv = _levels(analysis.compare(eps[0], eps[1:], ruleset=rs), mc.BLOCK)
        first = eps[1].label
        for (ep, t), lvl in lv.items():
            assert ep != first or lvl != "III"    # persistence needs two epochs
            if ep != first:
                tot += 1
                hit1 += lvl != "I"
                hit2 += lvl == "III"
    print("sustained block: detection persist=1 %.3f, persist=2 %.3f" % (hit1 / tot,
                                                                         hit2 / tot))
    assert hit2 / tot >= 0.80


def test_persist_epochs_rule_file():
    rs = rules.default_rules()
    assert rs["persist_epochs"] == 1 and "persist_epochs_help" in rs
    v = rules.validate(rs)
    assert all(r["persist_epochs"] == 1 for r in v["rules"])
    rs["persist_epochs"] = 2
    rs["rules"][0]["persist_epochs"] = 3
    v = rules.validate(rs)
    assert [r["persist_epochs"] for r in v["rules"]] == [3, 2, 2, 2]
    for bad in (0, 1.5, "2", True):
        rs["persist_epochs"] = bad
        with pytest.raises(InputError, match="persist_epochs"):
            rules.validate(rs)
    # a fluke, then two significant epochs: fires on the second only
    one = rules.validate({"persist_epochs": 2, "rules": [{"level": "II", "all": [
        {"quantity": "displacement", "window_days": 10, "threshold": 1.0}]}]})
    w = lambda sig: (lambda _w: {"disp_m": 2e-3, "significant": sig, "mdd_m": 5e-4,  # noqa
                                 "span_days": 10, "scale": 1.0, "p_value": 0.01})
    prev, seq = None, []
    for sig in (True, False, True, True, True):
        lvl, _f, prev = rules.evaluate_target(one, w(sig), prev)
        seq.append(lvl)
    assert seq == ["I", "I", "I", "II", "II"]
    assert prev[0]["consecutive_epochs"] == 3


def _run_cli(argv):
    ap = argparse.ArgumentParser()
    compare_cmd.add_parser(ap.add_subparsers())
    a = ap.parse_args(argv)
    return a.func(a)


def test_cli_familywise_columns(tmp_path, no_strain):
    eps, _ = simulate.scenario(seed=4, days=(0, 10), block=mc.BLOCK,
                               block_velocity=(0, -2e-3, 2e-3))
    f = simulate.write_scenario(tmp_path, eps)
    rows = {}
    for meth in ("holm", "none"):
        out = str(tmp_path / meth)
        argv = ["compare", "--reference", f[0], "--epoch", f[1], "--out", out]
        assert _run_cli(argv + (["--familywise", meth] if meth != "holm" else [])) == 0
        with open(os.path.join(out, "displacements.csv"), encoding="utf-8-sig") as fh:
            rd = csv.DictReader(fh)
            header = rd.fieldnames
            rows[meth] = list(rd)
        assert header[:18] == [                   # existing columns, unchanged order
            "target", "epoch", "dX", "dY", "dZ", "d_m", "sigma_d_m", "test_value",
            "significant", "trend_deg", "plunge_deg", "level", "p_value", "mdd_m",
            "mdd_along_m", "in_datum", "test", "critical_value"]
        assert header[-5:] == ["p_adjusted", "significant_unadjusted", "critical_familywise",
                               "mdd_familywise_m", "familywise"]
        assert all(r["familywise"] == meth for r in rows[meth])
        alerts = json.load(open(os.path.join(out, "alerts.json")))
        assert alerts["familywise"]["method"] == meth
    for h, n in zip(rows["holm"], rows["none"]):
        assert float(h["p_adjusted"]) >= float(h["p_value"]) == pytest.approx(
            float(n["p_value"]))
        assert float(h["mdd_familywise_m"]) > float(h["mdd_m"])
        assert h["significant"] == ("true" if float(h["p_adjusted"]) <= ALPHA else "false")
        if h["target"] in mc.BLOCK:
            assert h["significant"] == "true"
    with pytest.raises(SystemExit):
        _run_cli(["compare", "--reference", f[0], "--epoch", f[1], "--out", "x",
                  "--familywise", "fdr"])
