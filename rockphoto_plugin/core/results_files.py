"""The texts of the engine's output folder (written by
:func:`.outputs.write_folder`: whole or not at all)."""
import csv
import io

import numpy as np

from .csv_cells import spreadsheet_safe
from .camera_model import INTERIOR_PARAMS, PARAM_COLUMNS
from .outputs import json_text


def _csv_text(header, rows):
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    w.writerows([spreadsheet_safe(c) for c in row] for row in rows)
    return buf.getvalue()


def _f(x, digits=6):
    return "" if not np.isfinite(x) else ("%.*f" % (digits, x))


def _g(x):
    return "" if not np.isfinite(x) else ("%.10g" % x)


def point_rows(names, points, cov, used):
    pts, covs = [], []
    for t, name in enumerate(names):
        if not used[t]:
            continue
        c = cov[t]
        s = np.sqrt(np.maximum(np.diag(c), 0.0))
        pts.append([name, *(_f(v) for v in points[t]), *(_f(v, 7) for v in s)])
        covs.append([name, *(_g(c[i, j]) for i, j in ((0, 0), (0, 1), (0, 2), (1, 1),
                                                       (1, 2), (2, 2)))])
    return pts, covs


def adjustment_files(result):
    """The output folder of ``adjust`` as {file name: text}."""
    net, st, pr = result.network, result.state, result.precision
    pts, covs = point_rows(net.target_names, st.points, pr.point_cov, result.point_used)
    free = list(result.free_params)
    cam_rows = []
    for k, cam in enumerate(net.cameras):
        for i, (p, col) in enumerate(zip(INTERIOR_PARAMS, PARAM_COLUMNS)):
            sigma = ""
            if p in free:
                kk = free.index(p)
                sigma = _g(np.sqrt(max(pr.interior_cov[k][kk, kk], 0.0)))
            cam_rows.append([cam.name, col, _g(st.interior[k, i]), sigma])
    img_rows = []
    for j, name in enumerate(net.image_names):
        if result.image_used[j]:
            e = st.eo[j]
            img_rows.append([name, *(_f(v) for v in e[:3]), *(_f(v, 9) for v in e[3:])])
    res_rows = []
    for o in range(net.n_obs):
        v = result.residual_px[o]
        res_rows.append([net.image_names[net.obs_image[o]], net.target_names[net.obs_target[o]],
                         _f(v[0], 4), _f(v[1], 4), "0" if result.active[o] else "1"])
    summary = result.summary()
    summary["rms_px_per_photo"] = result.rms_per_photo()
    return {
        "points.csv": _csv_text(["target", "X", "Y", "Z", "sX", "sY", "sZ"], pts),
        "points_cov.csv": _csv_text(["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"], covs),
        "cameras.csv": _csv_text(["camera", "param", "value", "sigma"], cam_rows),
        "images.csv": _csv_text(["image", "X0", "Y0", "Z0", "omega", "phi", "kappa"], img_rows),
        "residuals.csv": _csv_text(["image", "target", "v_col_px", "v_row_px", "rejected"],
                                   res_rows),
        "summary.json": json_text(summary),
    }
