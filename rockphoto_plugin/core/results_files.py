"""The texts of the engine's output folder (written by
:func:`.outputs.write_folder`: whole or not at all)."""
import csv
import io
import math
import re

import numpy as np

from .camera_model import INTERIOR_PARAMS, N_BASE, PARAM_COLUMNS
from .csv_cells import FORMULA_STARTS, spreadsheet_safe
from .gc_pause import gc_paused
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


def _number_texts(values, fmts):
    """Each row of the 2-D array ``values`` as the text of its fields, field
    k formatted with ``fmts[k]`` (e.g. ``"%.6f"``) and "" where not finite
    (as :func:`_f` and :func:`_g` write one number), joined by commas."""
    values = np.asarray(values, float).reshape(-1, len(fmts))
    texts = list(map((",".join(fmts)).__mod__, map(tuple, values.tolist())))
    finite = math.isfinite
    for k in np.flatnonzero(~np.isfinite(values).all(axis=1)).tolist():
        texts[k] = ",".join(f % v if finite(v) else "" for f, v in zip(fmts, values[k].tolist()))
    return texts


#: texts made of these characters only are written unquoted by csv.writer
_PLAIN = re.compile(r"[A-Za-z0-9_.+\-]*")


def _quoted(texts):
    """Each text as csv.writer writes it as one field of a row (quoted where
    needed); None when a text holds a line break (its field spans lines)."""
    joined = "".join(texts)
    if _PLAIN.fullmatch(joined):                  # nothing csv would quote
        return texts
    if "\n" in joined or "\r" in joined:
        return None
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows([t, ""] for t in texts)
    return [line[:-1] for line in buf.getvalue().split("\n")[:-1]]


def _safe_column(texts):
    """A text column as :func:`_csv_text` writes it: names a spreadsheet
    would run as formulas escaped (:func:`csv_cells.spreadsheet_safe`)."""
    joined = "\n" + "\n".join(texts)        # a quick look first (a name rarely starts so)
    if any("\n" + c in joined for c in FORMULA_STARTS) and \
            any(t[:1] in FORMULA_STARTS for t in texts):
        return [spreadsheet_safe(t) for t in texts]
    return texts


def _table_text(header, columns):
    """The text :func:`_csv_text` writes, made a column at a time (for
    tables of many rows): each of ``columns`` is a list of texts (one field
    each) or a block of numbers (2-D array, formats; :func:`_number_texts`)."""
    with gc_paused():
        parts = [_number_texts(*c) if isinstance(c, tuple) else _safe_column(c)
                 for c in columns]
        quoted = [p if isinstance(c, tuple) else _quoted(p) for c, p in zip(columns, parts)]
        if any(q is None for q in quoted):       # a line break in a name: field by field
            return _csv_text(header, [
                [f for c, field in zip(columns, row)
                 for f in (field.split(",") if isinstance(c, tuple) else [field])]
                for row in zip(*parts)])
        body = "\n".join(map(",".join, zip(*quoted)))
    return _csv_text(header, []) + body + ("\n" if body else "")


#: the covariance entries written (upper triangle, row by row)
COV_ENTRIES = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


def point_tables(names, points, cov, used):
    """The texts of points.csv and points_cov.csv (the rows of
    :func:`point_rows`)."""
    used = np.flatnonzero(used)
    cov = np.asarray(cov, float)[used]
    sigma = np.sqrt(np.maximum(np.einsum("nii->ni", cov), 0.0))
    kept = [names[t] for t in used.tolist()]
    pts = _table_text(["target", "X", "Y", "Z", "sX", "sY", "sZ"],
                      [kept, (np.asarray(points, float)[used], ["%.6f"] * 3),
                       (sigma, ["%.7f"] * 3)])
    covs = _table_text(["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"],
                       [kept, (np.stack([cov[:, i, j] for i, j in COV_ENTRIES], axis=1),
                               ["%.10g"] * 6)])
    return pts, covs


def adjustment_files(result):
    """The output folder of ``adjust`` as {file name: text}."""
    net, st, pr = result.network, result.state, result.precision
    pts, covs = point_tables(net.target_names, st.points, pr.point_cov, result.point_used)
    free = list(result.free_params)
    cam_rows = []
    for k, cam in enumerate(net.cameras):
        for i, (p, col) in enumerate(zip(INTERIOR_PARAMS, PARAM_COLUMNS)):
            if i >= N_BASE and p not in free and st.interior[k, i] == 0:
                continue                          # an extended term not in this model
            sigma = ""
            if p in free:
                kk = free.index(p)
                sigma = _g(np.sqrt(max(pr.interior_cov[k][kk, kk], 0.0)))
            cam_rows.append([cam.name, col, _g(st.interior[k, i]), sigma])
    used = np.flatnonzero(result.image_used)
    images = _table_text(["image", "X0", "Y0", "Z0", "omega", "phi", "kappa"],
                         [[net.image_names[j] for j in used.tolist()],
                          (st.eo[used], ["%.6f"] * 3 + ["%.9f"] * 3)])
    residuals = _table_text(["image", "target", "v_col_px", "v_row_px", "rejected"],
                            [[net.image_names[j] for j in net.obs_image.tolist()],
                             [net.target_names[t] for t in net.obs_target.tolist()],
                             (result.residual_px, ["%.4f"] * 2),
                             ["0" if a else "1" for a in np.asarray(result.active).tolist()]])
    summary = result.summary()
    summary["rms_px_per_photo"] = result.rms_per_photo()
    return {
        "points.csv": pts,
        "points_cov.csv": covs,
        "cameras.csv": _csv_text(["camera", "param", "value", "sigma"], cam_rows),
        "images.csv": images,
        "residuals.csv": residuals,
        "summary.json": json_text(summary),
    }
