"""Network pre-analysis (seed 4.1.2, 4.1.4, Table 4.1.3): predict σX σY σZ of
a planned survey — targets, camera stations, lens, pixel size, image sigma —
before anyone goes out, with the same simulator and bundle as the tests.

Noise-free observations are simulated; the covariance is that of the bundle
at the true values, scaled by the a-priori sigma0 = 1 (so it is proportional
to the image sigma and falls as 1/√(number of photos), as the seed found).
"""
import json
import math
import os

import numpy as np

from . import precision as precision_mod
from .camera_check import check_camera
from .camera_model import DEFAULT_CALIB, Camera, parse_calib
from .datum import DATUMS, select_datum_points
from .errors import InputError
from .input_paths import check_regular_file
from .results_files import _csv_text, point_rows
from .simulate import look_at, observe
from .solver import Bundle, Options, State
from .network import ScaleBar
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of


def read_design(path):
    check_regular_file(path)
    try:
        with open(path, encoding="utf-8-sig") as fh:
            d = json.load(fh)
    except FileNotFoundError:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file not found")),
                         path=path) from None
    except UnicodeDecodeError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not UTF-8 text ({reason})"),
                                 reason=exc.reason), path=path) from None
    except json.JSONDecodeError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not valid JSON: {msg}"),
                                 msg=exc.msg), path=path, line=exc.lineno) from None
    except OSError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot read: {strerror}"),
                                 strerror=exc.strerror), path=path) from None
    if not isinstance(d, dict):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the design must be a JSON object")), path=path)
    for key in ("camera", "targets", "stations"):
        if key not in d and not (key == "targets" and "targets_csv" in d):
            raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "missing key")),
                             path=path, field=key)
    return d


def _num(obj, key, path, where, positive=False, default=None, integer=False):
    if key not in obj:
        if default is not None:
            return default
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "missing in {where}"),
                                 where=where), path=path, field=key)
    try:
        v = float(obj[key])
    except (TypeError, ValueError):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{obj}' is not a number ({where})"),
                                 obj=obj[key], where=where), path=path,
                         field=key) from None
    if not math.isfinite(v):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{obj}' is not a finite number ({where})"),
                                 obj=obj[key], where=where), path=path,
                         field=key)
    if positive and not v > 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be positive ({where})"),
                                 where=where), path=path, field=key)
    if integer and v != int(v):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{obj}' is not a whole number ({where})"),
                                 obj=obj[key], where=where), path=path,
                         field=key)
    return v


def _items(d, key, kind, path, where=None):
    """``d[key]`` checked to be a JSON object (kind dict) or a non-empty list
    of objects (kind list)."""
    v = d.get(key)
    if kind is dict:
        if not isinstance(v, dict):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "must be an object {{...}}")), path=path, field=where or key)
        return v
    if not isinstance(v, list) or not v:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be a non-empty list [...]")), path=path, field=key)
    for k, item in enumerate(v):
        if not isinstance(item, dict):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{key}[{k}] must be an object {{...}}"),
                                     key=key, k=int(k)), path=path, field=key)
    return v


def _point(value, path, where, field):
    """A point [X, Y, Z] of finite numbers."""
    try:
        p = np.array(value, float).reshape(3)
    except (TypeError, ValueError):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be [X, Y, Z] ({where})"),
                                 where=where), path=path, field=field) from None
    if not np.all(np.isfinite(p)):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be finite numbers ({where})"),
                                 where=where), path=path, field=field)
    return p


def _targets(d, path):
    """Names and coordinates of the design's targets (``targets`` or
    ``targets_csv``)."""
    if "targets_csv" in d:
        from .project_files import _name, _number, read_table
        if not isinstance(d["targets_csv"], str):
            raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "must be a file name")),
                             path=path, field="targets_csv")
        csv_path = os.path.join(os.path.dirname(os.path.abspath(path)), d["targets_csv"])
        src = [(_name(r, "target", csv_path, line), line,
                [_number(r, c, csv_path, line) for c in "xyz"])
               for line, r in read_table(csv_path, ["target", "x", "y", "z"])]
    else:
        csv_path, src = path, []
        for k, t in enumerate(_items(d, "targets", list, path)):
            where = "targets[%d]" % k
            src.append((str(t.get("target", "T%d" % (k + 1))), where,
                        [_num(t, c, path, where) for c in ("X", "Y", "Z")]))
    first = {}
    for name, where, _ in src:
        if name in first:
            line = where if isinstance(where, int) else None     # a line of targets_csv
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target '{name}' listed twice (first at {first})"),
                                     name=name, first=first[name]),
                             path=csv_path, line=line, field="target")
        first[name] = where
    if len(src) < 6:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "at least 6 targets are needed, found {n}"),
                                 n=len(src)), path=csv_path,
                         field="targets")
    return [n for n, _, _ in src], np.array([p for _, _, p in src], float)


def design_network(d, path="design"):
    """Camera, true EO and targets of a design, and the simulated
    (noise-free) network."""
    cd = _items(d, "camera", dict, path)
    params = np.zeros(10)
    params[0] = _num(cd, "c_mm", path, "camera", positive=True)
    cam = Camera(str(cd.get("name", "design")),
                 int(_num(cd, "width_px", path, "camera", True, integer=True)),
                 int(_num(cd, "height_px", path, "camera", True, integer=True)),
                 _num(cd, "pixel_size_mm", path, "camera", True), params)
    check_camera(cam, path)
    names, pts = _targets(d, path)
    eo, inames = [], []
    for k, s in enumerate(_items(d, "stations", list, path)):
        where = "stations[%d]" % k
        centre = np.array([_num(s, c, path, where) for c in ("X", "Y", "Z")])
        aim = _point(s.get("aim", pts.mean(axis=0)), path, where, "aim")
        if np.linalg.norm(aim - centre) < 1e-9 * max(1.0, np.abs(centre).max()):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{where} aims at its own position (no viewing direction)"),
                                     where=where),
                             path=path, field="aim")
        rolls = s.get("rolls_deg", [0.0])
        if not isinstance(rolls, list) or not rolls:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "must be a non-empty list of angles ({where})"),
                                     where=where), path=path,
                             field="rolls_deg")
        for j in range(len(rolls)):
            r = _num({"rolls_deg": rolls[j]}, "rolls_deg", path, "%s, roll %d" % (where, j + 1))
            eo.append(look_at(centre, aim, roll=np.radians(r)))
            if abs(np.cos(eo[-1][4])) < 1e-6:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "{where} looks straight along the Y axis: the angles "
                                         "omega, phi, kappa are undefined there (phi = ±90°); "
                                         "aim it slightly off the vertical"),
                                         where=where), path=path, field="aim")
            inames.append("S%d_%g" % (k + 1, r))
    eo = np.array(eo)
    sigma_px = _num(d, "sigma_px", path, "design", positive=True, default=0.1)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px,
                        np.random.default_rng(0), image_names=inames, target_names=names)
    if net.n_targets < 6:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "only {n_targets} target(s) fall inside two photos or more (at "
                                 "least 6 are needed): check the stations' positions and aims "
                                 "against the targets"),
                                 n_targets=int(net.n_targets)), path=path, field="stations")
    net.obs_px = _noise_free(cam, eo, pts, net, used)
    net.scalebars = []
    bars = d.get("scalebars", [])
    if not isinstance(bars, list):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "must be a list [...]")),
                         path=path, field="scalebars")
    for k, b in enumerate(bars):
        where = "scalebars[%d]" % k
        if not isinstance(b, dict):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{where} must be an object {{...}}"),
                                     where=where), path=path, field="scalebars")
        try:
            a, c = net.target_names.index(b["from"]), net.target_names.index(b["to"])
        except (KeyError, ValueError):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{where}: unknown target, or one not seen in two photos"),
                                     where=where),
                             path=path, field="scalebars") from None
        if a == c:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "{where}: a scale bar needs two different targets"),
                                     where=where),
                             path=path, field="scalebars")
        length = float(np.linalg.norm(pts[used[a]] - pts[used[c]]))
        net.scalebars.append(ScaleBar(a, c, length, _num(b, "sigma_m", path, where, True)))
    return net, eo, pts[used], used, names


def _noise_free(cam, eo, pts, net, used):
    from .collinearity import pixels_of
    col, row, _ = pixels_of(cam, cam.params, pts[used][net.obs_target], eo[net.obs_image])
    return np.stack([col, row], axis=1)


def predict(net, eo, points, calib=DEFAULT_CALIB, datum="inner-points"):
    """Predicted precision of a simulated network at its true values."""
    opt = Options(datum=datum, calib=parse_calib(calib), max_iterations=1)
    b = Bundle(net, opt)
    interior = np.array([c.params for c in net.cameras])
    st = State(interior, eo.copy(), points.copy())
    # the datum of the adjustment to come: its well-determined points
    b.datum_points, _ = select_datum_points(*precision_mod.intersection_covariance(b, st))
    sol = b.run(st)
    return b, sol, precision_mod.compute(b, sol, sigma0_apriori=1.0)


def plan_from_design(d, path="design"):
    calib = d.get("calib", DEFAULT_CALIB)
    try:
        parse_calib(calib if isinstance(calib, str) else None)
    except ValueError as exc:
        raise InputError(message_of(exc), path=path, field="calib") from None
    if not isinstance(calib, str):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be a text such as \"c,xp,yp,k1,k2\"")), path=path,
                         field="calib")
    datum = d.get("datum", "inner-points")
    if datum not in DATUMS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown datum {datum!r} (inner-points or inner-all)"),
                                 datum=datum), path=path,
                         field="datum")
    if datum == "control":
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "pre-analysis supports the inner datums only")), path=path,
                         field="datum")
    net, eo, pts, used, names = design_network(d, path)
    b, sol, pr = predict(net, eo, pts, calib, datum)
    rows, covs = point_rows(net.target_names, pts, pr.point_cov, np.ones(len(pts), bool))
    rays = np.bincount(net.obs_target, minlength=net.n_targets)
    unseen = [n for k, n in enumerate(names) if k not in set(used.tolist())]
    sx, sy, sz, sxyz = pr.sigma_xyz
    summary = {"photos": int(net.n_images), "targets": len(names),
               "targets_seen": int(net.n_targets), "targets_not_seen_twice": unseen,
               "observations": int(2 * net.n_obs), "rays_per_target_mean": float(rays.mean()),
               "sigma_px": float(net.obs_sigma_px[0]), "calib": calib, "datum": datum,
               "scale_defined": bool(net.scalebars),
               "sigma_X": sx, "sigma_Y": sy, "sigma_Z": sz, "sigma_XYZ": sxyz,
               "max_point_sigma": float(np.nanmax(np.sqrt(np.einsum("nii->n", pr.point_cov)))),
               "targets_undetermined": [net.target_names[t] for t in sol.undetermined]}
    files = {"points.csv": _csv_text(["target", "X", "Y", "Z", "sX", "sY", "sZ"], rows),
             "points_cov.csv": _csv_text(["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"],
                                         covs)}
    return files, summary
