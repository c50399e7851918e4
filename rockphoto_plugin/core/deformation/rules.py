"""Management levels I-IV (seed Table 5.1.1) and alarm rules (Table 5.1.2).

A rule file (JSON, editable and shareable) holds the levels with the
seed's actions (Japanese and English) and a list of rules; a rule assigns a
level when *all* its conditions fire (AND); several rules give OR; a
target's level is the highest fired, level I otherwise.

Condition: ``{"quantity": "displacement"|"velocity"|"inverse_velocity",
"window_days": W, "threshold": x}`` with units mm, mm/day, day/mm
(``threshold_mm`` etc. accepted).  displacement/velocity fire when value >=
threshold, inverse_velocity when value <= threshold -- and only when the
displacement over the window is statistically significant (3-DOF test of
:mod:`displacement`).  If the survey's minimal detectable displacement over
the window exceeds the threshold (for inverse velocity: the detectable
velocity exceeds 1/threshold) the condition is flagged ``cannot_support``:
the survey cannot support that alarm (its silence is no evidence).

"Significant" is the family-wise decision over the targets of one pair of
epochs (Holm by default, see :mod:`displacement`), and the detectable change
of the ``cannot_support`` check is the MDD at the family-wise level alpha/m,
so both are consistent with the test actually used.

Persistence: ``"persist_epochs": P`` (top level, default 1 = every epoch on
its own; a rule may override it) -- a rule counts as fired for a target only
when all its conditions fire in P consecutive epochs of the comparison
(this epoch and the P-1 before it, each with its own window).  With P = 2 a
single-epoch fluke (probability alpha per family and epoch) no longer raises
a level; a sustained motion does, one epoch later; the first P-1 epochs
after the reference can never fire.
"""
import copy
import json
import math
import os

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.input_paths import check_regular_file
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of

LEVELS = ["I", "II", "III", "IV"]

DEFAULT_RULES = {
    "format": "rockphoto-rules/1",
    "persist_epochs": 1,
    "persist_epochs_help": "A rule fires for a target only when all its conditions are "
                           "exceeded and statistically significant in this many "
                           "consecutive epochs (1 = each epoch on its own). 2 suppresses "
                           "single-epoch flukes at the cost of one epoch of delay; a rule "
                           "may set its own persist_epochs.",
    "source": "Kyoto University 2003 report, seed Tables 5.1.1 (levels, actions) and "
              "5.1.2 (threshold examples). The seed notes that threshold values are set "
              "for each site (管理基準値は各現場において設定される); edit this file.",
    "levels": [
        {"level": "I", "state_ja": "安定", "state_en": "stable",
         "action_ja": "通常の計測および観察を続行する",
         "action_en": "Continue routine measurement and observation."},
        {"level": "II", "state_ja": "注意", "state_en": "caution",
         "action_ja": "変状・崩壊等の異常原因の調査を実施.計測回数の頻度を増し、また精度の"
                      "向上を図ることで地山の安定状態の確認に努める.",
         "action_en": "Investigate the cause of the anomaly (deformation, collapse). Measure "
                      "more often and more precisely to confirm whether the rock mass is "
                      "stable."},
        {"level": "III", "state_ja": "異常", "state_en": "abnormal",
         "action_ja": "異常の原因追求により主因に対する対策工を実施する.対策工は簡単な変更で"
                      "済むものを実施し、レベルIIの計測を続行する.",
         "action_en": "Trace the cause of the anomaly and carry out countermeasures against "
                      "the main cause, limited to simple changes; continue level II "
                      "measurement."},
        {"level": "IV", "state_ja": "限界", "state_en": "limit",
         "action_ja": "工法全体の見直し、切り直し、抑制工および抑止工等の併用を含めて、大規模"
                      "な対応策の変更を考える.レベルIIの計測を実施する.",
         "action_en": "Consider a major change of the countermeasures, including a review of "
                      "the whole method, re-cutting of the slope and combined control and "
                      "restraint works; carry out level II measurement."},
    ],
    "rules": [
        {"name": "screening-10mm-30d", "level": "II",
         "source": "Table 5.1.2, extensometer/EDM row: 10 mm or more in 30 days "
                   "(点検・要注意または観測強化); the level I screening specification",
         "all": [{"quantity": "displacement", "window_days": 30, "threshold": 10.0}]},
        {"name": "focused-1mm-10d", "level": "II",
         "source": "Table 5.1.2, inclinometer row: 1 mm or more in 10 days; the "
                   "specification of level II and higher surveys",
         "all": [{"quantity": "displacement", "window_days": 10, "threshold": 1.0}]},
        {"name": "fast-1mm-per-day", "level": "III",
         "source": "illustrative (not in the seed): set per site",
         "all": [{"quantity": "displacement", "window_days": 30, "threshold": 10.0},
                 {"quantity": "velocity", "window_days": 10, "threshold": 1.0}]},
        {"name": "inverse-velocity-limit", "level": "IV",
         "source": "illustrative (not in the seed): inverse velocity 0.2 day/mm "
                   "(5 mm/day) over 10 days; set per site",
         "all": [{"quantity": "displacement", "window_days": 10, "threshold": 10.0},
                 {"quantity": "inverse_velocity", "window_days": 10, "threshold": 0.2}]},
    ],
}

UNITS = {"displacement": "mm", "velocity": "mm/day", "inverse_velocity": "day/mm"}


def default_rules():
    return copy.deepcopy(DEFAULT_RULES)


def validate(rules, path=None):
    """Check a rule set; normalise thresholds; raise InputError on problems."""
    if not isinstance(rules, dict) or not isinstance(rules.get("rules"), list):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "rule file must be an object with a 'rules' list")), path=path,
                         field="rules")
    levels = rules.get("levels") or DEFAULT_RULES["levels"]
    if not isinstance(levels, list) or not all(isinstance(lv, dict) for lv in levels):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'levels' must be a list of objects")), path=path, field="levels")
    names = [lv.get("level") for lv in levels]
    if names != LEVELS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'levels' must list I, II, III, IV in order")), path=path,
                         field="levels")
    persist = _persist(rules.get("persist_epochs", 1), path, "persist_epochs")
    out = {"levels": levels, "rules": [], "persist_epochs": persist}
    for k, r in enumerate(rules["rules"]):
        where = "rules[%d]" % k
        if not isinstance(r, dict):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "a rule must be an object {{...}}")), path=path, field=where)
        if r.get("level") not in LEVELS:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "level must be one of I, II, III, IV")), path=path,
                             field=where + ".level")
        conds = r.get("all")
        if not isinstance(conds, list) or not conds:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "'all' must be a non-empty list of conditions")), path=path,
                             field=where + ".all")
        nc = []
        for m, c in enumerate(conds):
            fw = "%s.all[%d]" % (where, m)
            if not isinstance(c, dict):
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "a condition must be an object {{...}}")), path=path,
                                 field=fw)
            q = c.get("quantity")
            if q not in UNITS:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "quantity must be displacement, velocity or "
                                         "inverse_velocity")), path=path, field=fw + ".quantity")
            thr = c.get("threshold", c.get("threshold_mm", c.get("threshold_mm_per_day",
                                                                  c.get("threshold_day_per_mm"))))
            w = c.get("window_days")
            if not _positive(thr):
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "threshold must be a positive number ({UNITS})"),
                                         UNITS=UNITS[q]),
                                 path=path, field=fw + ".threshold")
            if not _positive(w):
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "window_days must be a positive number")), path=path,
                                 field=fw + ".window_days")
            nc.append({"quantity": q, "window_days": float(w), "threshold": float(thr)})
        out["rules"].append({"name": r.get("name", where), "level": r["level"],
                             "source": r.get("source", ""), "all": nc,
                             "persist_epochs": _persist(r.get("persist_epochs", persist),
                                                        path, where + ".persist_epochs")})
    return out


def _positive(value):
    """A positive finite JSON number (not true/false)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) \
        and math.isfinite(value) and value > 0


def _persist(value, path, field):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value < 1 \
            or int(value) != value:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "persist_epochs must be a whole number >= 1")), path=path,
                         field=field)
    return int(value)


def load_rules(path=None):
    if path is None:
        return validate(default_rules())
    if not os.path.isfile(path):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "rule file missing")),
                         path=path)
    check_regular_file(path)
    try:
        with open(path, encoding="utf-8") as fh:
            data = json.load(fh)
    except ValueError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "invalid JSON: {msg}"),
                                 msg=message_of(exc)), path=path)
    return validate(data, path)


def evaluate_condition(cond, w):
    """w: window statistics dict (disp_m, significant, mdd_m, span_days, scale,
    p_value, base) or None.  Returns a detail dict with 'fires'."""
    q, thr = cond["quantity"], cond["threshold"]
    det = dict(cond, unit=UNITS[q])
    if w is None:
        det.update(fires=False, evaluable=False,
                   note="not evaluable: epoch dates missing or no earlier epoch")
        return det
    mm = w["disp_m"] * 1000.0
    mdd = w["mdd_m"] * 1000.0
    span = max(w["span_days"], 1e-9)
    if q == "displacement":
        value, limit = mm * w["scale"], mdd * w["scale"]
        exceeded, unsupported = value >= thr, limit > thr
    elif q == "velocity":
        value, limit = mm / span, mdd / span
        exceeded, unsupported = value >= thr, limit > thr
    else:
        value = span / mm if mm > 0 else float("inf")
        limit = span / mdd if mdd > 0 else float("inf")     # smallest detectable 1/v
        exceeded, unsupported = value <= thr, (mdd / span) > 1.0 / thr
    fires = bool(exceeded and w["significant"])
    det.update(evaluable=True, value=float(value), detection_limit=float(limit),
               exceeded=bool(exceeded), significant=bool(w["significant"]),
               p_value=float(w["p_value"]), fires=fires, base_epoch=w.get("base"),
               span_days=float(w["span_days"]), cannot_support=bool(unsupported))
    if "p_adjusted" in w:
        det["p_adjusted"] = float(w["p_adjusted"])
    if exceeded and not w["significant"]:
        det["note"] = "threshold exceeded but the change is not statistically significant"
    if unsupported:
        det["note"] = ("the survey cannot support this alarm: its minimal detectable "
                       "change (%.3g %s) is larger than the threshold"
                       % (limit if q != "inverse_velocity" else mdd / span,
                          UNITS[q] if q != "inverse_velocity" else "mm/day"))
    return det


def evaluate_target(ruleset, window_stats, previous=None):
    """window_stats(window_days) -> dict or None; ``previous``: the details this
    function returned for the same target at the previous epoch (None: no
    previous epoch, or the target was not in it).  Returns (level, fired,
    details); a rule fires when its conditions held in ``persist_epochs``
    consecutive epochs (module doc)."""
    level, fired, details = "I", [], []
    cache = {}
    previous = previous if previous and len(previous) == len(ruleset["rules"]) else None
    for k, r in enumerate(ruleset["rules"]):
        conds = []
        for c in r["all"]:
            w = c["window_days"]
            if w not in cache:
                cache[w] = window_stats(w)
            conds.append(evaluate_condition(c, cache[w]))
        now = all(c["fires"] for c in conds)
        need = int(r.get("persist_epochs", 1))
        run = ((previous[k].get("consecutive_epochs", 0) if previous else 0) + 1) if now \
            else 0
        ok = now and run >= need
        det = {"rule": r["name"], "level": r["level"], "fires": ok,
               "fires_this_epoch": now, "consecutive_epochs": run,
               "persist_epochs": need, "conditions": conds}
        if now and not ok:
            det["note"] = ("conditions met in %d of the %d consecutive epochs required "
                           "(persist_epochs)" % (run, need))
        details.append(det)
        if ok:
            fired.append(r["name"])
            if LEVELS.index(r["level"]) > LEVELS.index(level):
                level = r["level"]
    return level, fired, details


def level_info(ruleset, level):
    for lv in ruleset["levels"]:
        if lv["level"] == level:
            return dict(lv)
    return {"level": level}
