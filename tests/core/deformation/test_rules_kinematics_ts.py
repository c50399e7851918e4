import numpy as np
import pytest

from rockphoto_plugin.core.deformation import kinematics, rules, tscheck
from rockphoto_plugin.core.errors import InputError


def test_default_rules_have_seed_actions():
    rs = rules.default_rules()
    assert [lv["level"] for lv in rs["levels"]] == ["I", "II", "III", "IV"]
    assert rs["levels"][0]["action_ja"].startswith("通常の計測")
    assert all(lv["action_en"] for lv in rs["levels"])
    rules.validate(rs)


def _w(disp_mm, sig, mdd_mm, span=30.0):
    return {"disp_m": disp_mm / 1e3, "significant": sig, "mdd_m": mdd_mm / 1e3,
            "span_days": span, "scale": 1.0, "p_value": 0.01 if sig else 0.5}


def test_gating_and_cannot_support():
    c = {"quantity": "displacement", "window_days": 30, "threshold": 10.0}
    assert rules.evaluate_condition(c, _w(12, True, 5))["fires"]
    nd = rules.evaluate_condition(c, _w(12, False, 5))
    assert not nd["fires"] and "not statistically significant" in nd["note"]
    cs = rules.evaluate_condition(c, _w(3, False, 14))
    assert cs["cannot_support"] and "cannot support" in cs["note"]
    iv = {"quantity": "inverse_velocity", "window_days": 10, "threshold": 0.2}
    assert rules.evaluate_condition(iv, _w(60, True, 5, span=10))["fires"]
    assert not rules.evaluate_condition(iv, _w(20, True, 5, span=10))["fires"]


def test_and_combination_and_level():
    rs = rules.validate(rules.default_rules())
    lvl, fired, _ = rules.evaluate_target(rs, lambda w: _w(12, True, 5, span=w))
    assert lvl == "III" and "screening-10mm-30d" in fired
    lvl, _, _ = rules.evaluate_target(rs, lambda w: _w(0.5, False, 5, span=w))
    assert lvl == "I"


def test_rule_file_errors():
    with pytest.raises(InputError, match="level"):
        rules.validate({"rules": [{"level": "V", "all": []}]})
    with pytest.raises(InputError, match="quantity"):
        rules.validate({"rules": [{"level": "II", "all": [{"quantity": "x"}]}]})


def test_markland_modes():
    modes = kinematics.kinematic_checks(70, 180, {"J1": (45, 175), "J2": (75, 0),
                                                  "A": (60, 130), "B": (60, 230)}, 30)
    kinds = {(m["mode"], tuple(m["sets"])) for m in modes}
    assert ("planar", ("J1",)) in kinds
    assert ("toppling", ("J2",)) in kinds
    assert any(k[0] == "wedge" and set(k[1]) == {"A", "B"} for k in kinds)
    assert not any(k[0] == "planar" and k[1] == ("J2",) for k in kinds)
    cmp = kinematics.compare_directions(modes, {"T1": (175, 45)})
    assert cmp["T1"]["best"]["mode"] == "planar" and cmp["T1"]["best"]["angle_deg"] < 1


def test_tscheck_distances_outlier_and_similarity():
    rng = np.random.default_rng(0)
    ts_xyz = {"P%d" % i: rng.uniform(0, 20, 3) for i in range(6)}
    cov = np.eye(3) * 1e-6
    photo = {k: (v + rng.normal(0, 1e-3, 3), cov) for k, v in ts_xyz.items()}
    photo["P3"] = (photo["P3"][0] + [0.05, 0, 0], cov)
    rows, s = tscheck.compare_distances(photo, ts_xyz)
    assert s["pairs"] == 15 and any("P3" in o for o in s["outliers"])
    assert not any("P3" not in o for o in s["outliers"])
    assert s["suspect_points"] == ["P3"] and s["rms_mm_without_suspects"] < 5
    fit = tscheck.similarity_to_ts(photo, ts_xyz)
    assert fit.suspect == "P3" and "P3" not in fit.used
    assert max(fit.rows(), key=lambda r: r["r_mm"])["target"] == "P3"
