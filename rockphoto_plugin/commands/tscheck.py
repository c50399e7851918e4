"""``tscheck``: photogrammetry against total-station coordinates/distances
(seed Table 5.2.2)."""
import csv
import os

import numpy as np

from rockphoto_plugin.core.deformation import analysis, tscheck as ts
from rockphoto_plugin.core.deformation.epochs import read_points
from rockphoto_plugin.core.errors import InputError


def add_parser(subparsers):
    p = subparsers.add_parser(
        "tscheck", help="compare with total-station coordinates and distances",
        description="Distances between target pairs from photogrammetry beside the total "
                    "station's (seed Table 5.2.2), and a 3D similarity to the TS frame.")
    p.add_argument("--points", required=True, metavar="FILE",
                   help="points.csv of an adjust output (points_cov.csv beside it is used)")
    p.add_argument("--ts", metavar="FILE", help="total-station coordinates target,X,Y,Z")
    p.add_argument("--pairs", metavar="FILE",
                   help="pairs a,b[,distance_m] (distance = measured by the TS)")
    p.add_argument("--ts-sigma-mm", type=float, default=3.0)
    p.add_argument("--ts-ppm", type=float, default=3.0)
    p.add_argument("--k", type=float, default=3.0, help="outlier factor")
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=run)
    return p


def _read_ts(path):
    if not os.path.isfile(path):
        raise InputError("file missing", path=path)
    out = {}
    with open(path, newline="", encoding="utf-8-sig") as fh:
        r = csv.DictReader(fh)
        for f in ("target", "X", "Y", "Z"):
            if f not in (r.fieldnames or []):
                raise InputError("header lacks column %s" % f, path=path, line=1, field=f)
        for line, row in enumerate(r, start=2):
            t = row["target"].strip()
            if t in out:
                raise InputError("duplicate target %r" % t, path=path, line=line,
                                 field="target")
            try:
                out[t] = np.array([float(row[f]) for f in ("X", "Y", "Z")])
            except ValueError:
                raise InputError("coordinate not a number", path=path, line=line)
    return out


def _read_pairs(path):
    if not os.path.isfile(path):
        raise InputError("file missing", path=path)
    out = []
    with open(path, newline="", encoding="utf-8-sig") as fh:
        r = csv.DictReader(fh)
        for f in ("a", "b"):
            if f not in (r.fieldnames or []):
                raise InputError("header lacks column %s" % f, path=path, line=1, field=f)
        for line, row in enumerate(r, start=2):
            d = (row.get("distance_m") or "").strip()
            try:
                d = float(d) if d else None
            except ValueError:
                raise InputError("distance not a number", path=path, line=line,
                                 field="distance_m")
            out.append((row["a"].strip(), row["b"].strip(), d))
    return out


def run(args):
    if not args.ts and not args.pairs:
        raise InputError("give --ts coordinates and/or --pairs with measured distances")
    names, xyz, sig, _ = read_points(args.points)
    cov_path = os.path.join(os.path.dirname(os.path.abspath(args.points)), "points_cov.csv")
    covs = {t: np.diag(s ** 2) for t, s in zip(names, sig)}
    if os.path.isfile(cov_path):
        from rockphoto_plugin.core.deformation.epochs import COV_FIELDS, _read_table
        _o, rows = _read_table(cov_path, COV_FIELDS)
        for t, (_l, (xx, xy, xz, yy, yz, zz)) in rows.items():
            if t in covs:
                covs[t] = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    photo = {t: (x, covs[t]) for t, x in zip(names, xyz)}
    tsx = _read_ts(args.ts) if args.ts else {}
    pairs = _read_pairs(args.pairs) if args.pairs else None
    rows, summary = ts.compare_distances(photo, tsx, pairs, args.ts_sigma_mm, args.ts_ppm,
                                         args.k)
    os.makedirs(args.out, exist_ok=True)
    analysis.write_csv(os.path.join(args.out, "distances.csv"), list(rows[0]), rows)
    result = {"distances": summary}
    if len([t for t in photo if t in tsx]) >= 3:
        T, res, rms = ts.similarity_to_ts(photo, tsx)
        analysis.write_csv(os.path.join(args.out, "residuals.csv"), list(res[0]), res)
        result["similarity"] = {"transformation": T.to_dict(), "rms_mm": rms,
                                "points": len(res)}
    analysis.write_json(os.path.join(args.out, "tscheck.json"), result)
    print("tscheck: %d pairs, RMS %.2f mm, %d outlier(s)%s" % (
        summary["pairs"], summary["rms_mm"], len(summary["outliers"]),
        "; similarity RMS %.2f mm" % result["similarity"]["rms_mm"]
        if "similarity" in result else ""))
    return 0
