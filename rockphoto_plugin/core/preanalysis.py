"""Network pre-analysis (seed 4.1.2, 4.1.4, Table 4.1.3): predict σX σY σZ of
a planned survey — targets, camera stations, lens, pixel size, image sigma —
before anyone goes out, with the same simulator and bundle as the tests.

Noise-free observations are simulated; the covariance is that of the bundle
at the true values, scaled by the a-priori sigma0 = 1 (so it is proportional
to the image sigma and falls as 1/√(number of photos), as the seed found).
"""
import json
import os

import numpy as np

from . import precision as precision_mod
from .camera_model import DEFAULT_CALIB, Camera, parse_calib
from .errors import InputError
from .results_files import _csv_text, point_rows
from .simulate import look_at, observe
from .solver import Bundle, Options, State
from .network import ScaleBar


def read_design(path):
    try:
        with open(path, encoding="utf-8-sig") as fh:
            d = json.load(fh)
    except FileNotFoundError:
        raise InputError("file not found", path=path) from None
    except json.JSONDecodeError as exc:
        raise InputError("not valid JSON: %s" % exc.msg, path=path, line=exc.lineno) from None
    if not isinstance(d, dict):
        raise InputError("the design must be a JSON object", path=path)
    for key in ("camera", "targets", "stations"):
        if key not in d and not (key == "targets" and "targets_csv" in d):
            raise InputError("missing key", path=path, field=key)
    return d


def _num(obj, key, path, where, positive=False, default=None):
    if key not in obj:
        if default is not None:
            return default
        raise InputError("missing in %s" % where, path=path, field=key)
    try:
        v = float(obj[key])
    except (TypeError, ValueError):
        raise InputError("'%s' is not a number (%s)" % (obj[key], where), path=path,
                         field=key) from None
    if positive and not v > 0:
        raise InputError("must be positive (%s)" % where, path=path, field=key)
    return v


def design_network(d, path="design"):
    """Camera, true EO and targets of a design, and the simulated
    (noise-free) network."""
    cd = d["camera"]
    params = np.zeros(10)
    params[0] = _num(cd, "c_mm", path, "camera", positive=True)
    cam = Camera(str(cd.get("name", "design")), int(_num(cd, "width_px", path, "camera", True)),
                 int(_num(cd, "height_px", path, "camera", True)),
                 _num(cd, "pixel_size_mm", path, "camera", True), params)
    if "targets_csv" in d:
        from .project_files import read_table
        csv_path = os.path.join(os.path.dirname(os.path.abspath(path)), d["targets_csv"])
        rows = read_table(csv_path, ["target", "x", "y", "z"])
        names = [r["target"] for _, r in rows]
        pts = np.array([[float(r[c]) for c in "xyz"] for _, r in rows])
    else:
        names, pts = [], []
        for k, t in enumerate(d["targets"]):
            where = "targets[%d]" % k
            names.append(str(t.get("target", "T%d" % (k + 1))))
            pts.append([_num(t, c, path, where) for c in ("X", "Y", "Z")])
        pts = np.array(pts, float)
    if len(pts) < 6:
        raise InputError("at least 6 targets are needed", path=path, field="targets")
    eo, inames = [], []
    for k, s in enumerate(d["stations"]):
        where = "stations[%d]" % k
        centre = [_num(s, c, path, where) for c in ("X", "Y", "Z")]
        aim = s.get("aim", list(pts.mean(axis=0)))
        for r in s.get("rolls_deg", [0.0]):
            eo.append(look_at(centre, aim, roll=np.radians(float(r))))
            inames.append("S%d_%d" % (k + 1, int(r)))
    eo = np.array(eo)
    sigma_px = _num(d, "sigma_px", path, "design", positive=True, default=0.1)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px,
                        np.random.default_rng(0), image_names=inames, target_names=names)
    net.obs_px = _noise_free(cam, eo, pts, net, used)
    net.scalebars = []
    for k, b in enumerate(d.get("scalebars", [])):
        try:
            a, c = net.target_names.index(b["from"]), net.target_names.index(b["to"])
        except (KeyError, ValueError):
            raise InputError("scale bar %d: unknown or unseen target" % k, path=path,
                             field="scalebars") from None
        length = float(np.linalg.norm(pts[used[a]] - pts[used[c]]))
        net.scalebars.append(ScaleBar(a, c, length, _num(b, "sigma_m", path, "scalebars", True)))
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
    sol = b.run(State(interior, eo.copy(), points.copy()))
    return b, sol, precision_mod.compute(b, sol, sigma0_apriori=1.0)


def plan_from_design(d, path="design"):
    net, eo, pts, used, names = design_network(d, path)
    calib = d.get("calib", DEFAULT_CALIB)
    datum = d.get("datum", "inner-points")
    if datum == "control":
        raise InputError("pre-analysis supports the inner datums only", path=path, field="datum")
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
               "max_point_sigma": float(np.sqrt(np.einsum("nii->n", pr.point_cov)).max())}
    files = {"points.csv": _csv_text(["target", "X", "Y", "Z", "sX", "sY", "sZ"], rows),
             "points_cov.csv": _csv_text(["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"],
                                         covs)}
    return files, summary
