"""The ``compare`` pipeline: epochs -> alignment, displacements, strain,
velocities, management levels (and optional kinematic hints).

Every epoch is aligned onto the reference (seed 5.3.1-5.3.11) on its stable
set; displacements epoch - reference are S-transformed to that datum.  Rule
windows use the displacement between two epochs j < k, both in the
reference frame, S-transformed to the datum of the points stable in both.

Each displacement set (epoch vs reference, and every window pair) is one
family of tests over its targets, controlled by ``familywise`` (holm by
default, see :mod:`displacement`); ``significant`` in displacements.csv and
in the rules is the family-wise decision, ``p_value`` the raw per-target
p-value, ``p_adjusted`` the adjusted one, ``significant_unadjusted`` the
per-target decision at alpha and ``mdd_familywise_m`` the MDD at alpha/m
(used for the "survey cannot support this alarm" check).
"""
import csv
import io

import numpy as np

from rockphoto_plugin.core.deformation import (alignment, displacement, kinematics,
                                               rules as rules_mod, strain, timeseries)
from rockphoto_plugin.core.deformation.epochs import check_order, format_time
from rockphoto_plugin.core.csv_cells import spreadsheet_safe
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import json_text, write_file, write_folder
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def _common_all(epochs):
    names = list(epochs[0].targets)
    for ep in epochs[1:]:
        s = set(ep.targets)
        names = [t for t in names if t in s]
    return names


def face_orientation(xyz, north_azimuth=0.0):
    """(dip, dip direction) of the face plane (Y up, see displacement doc)."""
    _c, _h, _v, n = strain.face_plane(xyz)
    dip = float(np.degrees(np.arccos(np.clip(abs(n[1]), 0, 1))))
    tr, _pl = displacement.trend_plunge(n * np.sign(n[2] or 1), north_azimuth)
    return dip, float(tr[0])


def check_scale(ref, epochs, transform="auto"):
    """Refuse a comparison whose numbers would be in an arbitrary unit.
    Every epoch is put into the reference's frame and scale (5.3.1-5.3.11),
    so a reference without scale (a free network with no scale bar or
    control point) leaves every displacement, σ and MDD in its arbitrary
    unit, and the management levels, whose thresholds are in mm (Tables
    5.1.1, 5.1.2), would be decided on numbers that are not mm: a false
    alarm or a false all-clear.  A later epoch without scale takes the
    reference's through the similarity; a rigid alignment would keep its own
    arbitrary scale in the displacements."""
    if not ref.scale_defined:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the reference epoch {label} has no scale (no scale bar or "
                                 "control point in its adjustment): its displacements and "
                                 "management levels (thresholds in mm) cannot be given in mm; "
                                 "adjust it again with a scale bar or control points"),
                                 label=ref.label), path=ref.path, field="reference")
    if transform == "rigid":
        for ep in epochs:
            if not ep.scale_defined:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "epoch {label} has no scale (no scale bar or control "
                                         "point): a rigid alignment would keep its arbitrary "
                                         "scale in the displacements; align it by the "
                                         "similarity (transform auto)"),
                                         label=ep.label), path=ep.path, field="transform")


def compare(ref, epochs, stable="auto", ruleset=None, alpha=0.05, test="F", power=0.80,
            transform="auto", north_azimuth=0.0, min_angle=15.0, max_edge=None,
            lines=None, joints=None, friction=30.0, slope=None, familywise="holm"):
    if familywise not in displacement.FAMILYWISE:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "familywise must be one of {value} (got {familywise!r})"),
                                 value=", ".join(displacement.FAMILYWISE),
                                 familywise=familywise),
                         field="familywise")
    if not epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "give at least one --epoch to compare with the reference")))
    labels = [ref.label] + [e.label for e in epochs]
    if len(set(labels)) != len(labels):
        for i, e in enumerate(epochs):
            e.label = "%s#%d" % (e.label, i + 1)
    check_order([ref] + list(epochs))
    check_scale(ref, epochs, transform)
    ruleset = ruleset or rules_mod.load_rules(None)
    als = [alignment.align(ref, ep, stable, transform, alpha, test) for ep in epochs]
    allep = [ref] + [a.epoch for a in als]
    stab = [None] + [set(a.stable) for a in als]
    disps = [displacement.displacements(ref, a.epoch, a.stable, a.u, alpha, test, power,
                                        north_azimuth, familywise=familywise) for a in als]
    dated = all(e.time is not None for e in allep)
    times = [timeseries.days_between(ref.time, e.time) for e in allep] if dated else None
    cache = {}

    def pair(j, k):
        if j == 0:
            return disps[k - 1]
        if (j, k) not in cache:
            st = sorted(stab[j] & stab[k])
            u = max(als[j - 1].u, als[k - 1].u)
            if len(st) < 4:
                cache[(j, k)] = None
            else:
                cache[(j, k)] = displacement.displacements(allep[j], allep[k], st, u, alpha,
                                                           test, power, north_azimuth,
                                                           familywise=familywise)
        return cache[(j, k)]

    def window_fn(target, k):
        def stats(window):
            if times is None:
                return None
            j, span, scale = timeseries.window_base(times, k, window)
            D = pair(j, k)
            if D is None or target not in D.index():
                return None
            i = D.index()[target]
            return {"disp_m": float(D.magnitude[i]), "significant": bool(D.significant[i]),
                    "mdd_m": float(D.mdd_familywise[i]), "span_days": span, "scale": scale,
                    "p_value": float(D.p_value[i]), "p_adjusted": float(D.p_adjusted[i]),
                    "base": allep[j].label}
        return stats

    rows, levels = [], {}
    for k, D in enumerate(disps, start=1):
        for i, t in enumerate(D.targets):
            prev = levels.get((k - 1, t))
            lvl, fired, det = rules_mod.evaluate_target(ruleset, window_fn(t, k),
                                                        prev[2] if prev else None)
            levels[(k, t)] = (lvl, fired, det)
            rows.append({"target": t, "epoch": allep[k].label,
                         "dX": D.d[i, 0], "dY": D.d[i, 1], "dZ": D.d[i, 2],
                         "d_m": D.magnitude[i], "sigma_d_m": D.sigma_magnitude[i],
                         "test_value": D.test_value[i], "significant": bool(D.significant[i]),
                         "trend_deg": D.trend[i], "plunge_deg": D.plunge[i], "level": lvl,
                         "p_value": D.p_value[i], "mdd_m": D.mdd_max[i],
                         "mdd_along_m": D.mdd_dir[i], "in_datum": t in set(D.stable),
                         "test": D.test, "critical_value": D.critical,
                         "p_adjusted": D.p_adjusted[i],
                         "significant_unadjusted": bool(D.significant_unadjusted[i]),
                         "critical_familywise": D.critical_familywise[i],
                         "mdd_familywise_m": D.mdd_familywise[i],
                         "familywise": D.familywise})
    # strain on targets common to all epochs, one triangulation
    common = _common_all(allep)
    strain_rows, excluded = [], []
    if len(common) >= 3:
        iref = ref.index()
        p0 = ref.xyz[[iref[t] for t in common]]
        tris, excl = strain.triangulate(p0, min_angle, max_edge)
        excluded = [{"a": common[a], "b": common[b], "c": common[c], "reason": r}
                    for (a, b, c), r in excl]
        for k, D in enumerate(disps, start=1):
            di = D.index()
            sel = [di[t] for t in common]
            ix = np.concatenate([np.arange(3 * s, 3 * s + 3) for s in sel])
            res = strain.strain_field(p0, D.d[sel], D.C[np.ix_(ix, ix)], tris)
            for m, r in enumerate(res):
                a, b, c = r.pop("vertices")
                strain_rows.append(dict({"triangle": "tri%03d" % (m + 1), "a": common[a],
                                         "b": common[b], "c": common[c],
                                         "epoch": allep[k].label}, **r))
    line_rows = []
    for (ta, tb) in (lines or []):
        for k, D in enumerate(disps, start=1):
            di = D.index()
            if ta not in di or tb not in di:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "line {ta}-{tb}: target not in both epochs"),
                                         ta=ta, tb=tb),
                                 field="lines")
            ia, ib = di[ta], di[tb]
            ix = np.r_[3 * ia:3 * ia + 3, 3 * ib:3 * ib + 3]
            r = strain.line_strain(ref.xyz[ref.index()[ta]], ref.xyz[ref.index()[tb]],
                                   D.d[ia], D.d[ib], D.C[np.ix_(ix, ix)])
            line_rows.append(dict({"a": ta, "b": tb, "epoch": allep[k].label}, **r))
    vel_rows = []
    if times is not None and len(allep) >= 2:
        for t in common:
            xs = np.array([e.xyz[e.index()[t]] for e in allep])
            cs = np.array([e.cov[e.index()[t]] for e in allep])
            v = timeseries.velocity(times, xs, cs)
            vel_rows.append({"target": t, "vX_mm_d": v["v"][0] * 1e3,
                             "vY_mm_d": v["v"][1] * 1e3, "vZ_mm_d": v["v"][2] * 1e3,
                             "speed_mm_d": v["speed"] * 1e3,
                             "sigma_speed_mm_d": v["sigma_speed"] * 1e3,
                             "epochs": len(allep)})
    # alerts for the latest epoch
    K = len(allep) - 1
    targets_alert, overall = {}, "I"
    for t in disps[-1].targets:
        lvl, fired, det = levels[(K, t)]
        unsupported = sorted({d["rule"] for d in det for c in d["conditions"]
                              if c.get("cannot_support")})
        targets_alert[t] = {"level": lvl, "fired": fired,
                            "rules": [d for d in det if d["fires"]] or None,
                            "cannot_support_rules": unsupported}
        if rules_mod.LEVELS.index(lvl) > rules_mod.LEVELS.index(overall):
            overall = lvl
    unsupported_all = sorted({r for v in targets_alert.values()
                              for r in v["cannot_support_rules"]})
    warnings = [w for a in als for w in a.warnings]
    if times is None:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epoch dates missing: time-window rules and velocities not "
                                "evaluated")))
    for r in unsupported_all:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "rule {r!r}: the survey cannot support this alarm for some "
                                "targets (minimal detectable displacement at the family-wise "
                                "level larger than the threshold)"),
                                r=r))
    alerts = {"epoch": allep[K].label, "time": format_time(allep[K].time),
              "overall": dict(rules_mod.level_info(ruleset, overall),
                              targets_at_level=[t for t, v in targets_alert.items()
                                                if v["level"] == overall]),
              "alpha": alpha, "test": disps[-1].test,
              "familywise": {"method": familywise, "family": "targets of one epoch pair",
                             "targets_in_family": len(disps[-1].targets),
                             "alpha_mdd": disps[-1].alpha_familywise,
                             "persist_epochs": sorted({int(r.get("persist_epochs", 1))
                                                       for r in ruleset["rules"]})},
              "targets": targets_alert,
              "rules_cannot_be_supported": unsupported_all, "warnings": warnings,
              "levels": ruleset["levels"]}
    kin = None
    if joints:
        if slope is None:
            slope = face_orientation(ref.xyz, north_azimuth)
        modes = kinematics.kinematic_checks(slope[0], slope[1], joints, friction)
        sig = {}
        D = disps[-1]
        for i, t in enumerate(D.targets):
            if D.significant[i]:
                sig[t] = (float(D.trend[i]), float(D.plunge[i]))
        kin = {"slope_dip": slope[0], "slope_dipdir": slope[1], "friction": friction,
               "north_azimuth": north_azimuth, "feasible_modes": modes,
               "targets": kinematics.compare_directions(modes, sig)}
    align_json = {"reference": ref.label, "reference_path": ref.path, "alpha": alpha,
                  "test": test, "familywise": familywise,
                  "covariance_model": "per-point 3x3 blocks (cross-point "
                  "covariance not available: block-diagonal)",
                  "epochs": [a.to_dict() for a in als],
                  "strain_triangles_excluded": excluded}
    return {"displacements": rows, "alignment": align_json, "strain": strain_rows,
            "alerts": alerts, "velocity": vel_rows, "lines": line_rows, "kinematics": kin}


DISP_FIELDS = ["target", "epoch", "dX", "dY", "dZ", "d_m", "sigma_d_m", "test_value",
               "significant", "trend_deg", "plunge_deg", "level", "p_value", "mdd_m",
               "mdd_along_m", "in_datum", "test", "critical_value", "p_adjusted",
               "significant_unadjusted", "critical_familywise", "mdd_familywise_m",
               "familywise"]
STRAIN_FIELDS = ["triangle", "a", "b", "c", "epoch", "area_strain", "e1", "e2", "gamma_max",
                 "dilatation", "sigma_area_strain", "sigma_e1", "sigma_e2",
                 "sigma_gamma_max", "sigma_dilatation", "theta_deg", "normal_disp_m",
                 "sigma_normal_disp_m"]


def _fmt(v):
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, (float, np.floating)):
        return "" if not np.isfinite(v) else "%.6g" % v
    return v


def csv_text(fields, rows, excel=False):
    """CSV text of dict rows (booleans true/false, non-finite numbers empty);
    ``excel``: a table a surveyor opens in a spreadsheet, so it starts with a
    byte-order mark (Excel reads UTF-8 only with it; the engine's readers skip it)."""
    buf = io.StringIO()
    if excel:
        buf.write("\ufeff")
    w = csv.writer(buf)
    w.writerow(fields)
    for r in rows:
        w.writerow([spreadsheet_safe(_fmt(r.get(f, ""))) for f in fields])
    return buf.getvalue()


def write_json(path, data):
    """One JSON file, written atomically (NaN/Infinity written null)."""
    write_file(path, json_text(data))


#: files of ``compare`` written only by some runs (removed when a later run
#: does not write them, so a folder never mixes two runs)
OPTIONAL_FILES = ("velocity.csv", "lines.csv", "kinematics.json")


def output_files(res):
    """The output folder of ``compare`` as {file name: text}."""
    files = {"displacements.csv": csv_text(DISP_FIELDS, res["displacements"], excel=True),
             "alignment.json": json_text(res["alignment"]),
             "strain.csv": csv_text(STRAIN_FIELDS, res["strain"], excel=True),
             "alerts.json": json_text(res["alerts"])}
    if res["velocity"]:
        files["velocity.csv"] = csv_text(list(res["velocity"][0]), res["velocity"],
                                         excel=True)
    if res["lines"]:
        files["lines.csv"] = csv_text(list(res["lines"][0]), res["lines"], excel=True)
    if res["kinematics"] is not None:
        files["kinematics.json"] = json_text(res["kinematics"])
    return files


def write_outputs(out_dir, res):
    """Write the output folder of ``compare`` whole or not at all."""
    write_folder(out_dir, output_files(res), stale=OPTIONAL_FILES)
