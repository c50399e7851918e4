"""``tscheck``: photogrammetry against total-station coordinates/distances
(seed Table 5.2.2)."""
import os

import numpy as np

from rockphoto_plugin.commands.options import non_negative, positive
from rockphoto_plugin.core.deformation import analysis, tscheck as ts
from rockphoto_plugin.core.deformation.epochs import read_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import json_text, write_folder
from rockphoto_plugin.core.project_files import _name, _number, read_table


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
    p.add_argument("--ts-sigma-mm", type=non_negative, default=3.0)
    p.add_argument("--ts-ppm", type=non_negative, default=3.0)
    p.add_argument("--k", type=positive, default=3.0, help="outlier factor")
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=run, out_kind="folder")
    return p


def _read_ts(path):
    """Total-station coordinates {target: xyz}."""
    out, first = {}, {}
    for line, rec in read_table(path, ["target", "x", "y", "z"]):
        t = _name(rec, "target", path, line)
        if t in out:
            raise InputError("target '%s' listed twice (first on line %d)" % (t, first[t]),
                             path=path, line=line, field="target")
        first[t] = line
        out[t] = np.array([_number(rec, c, path, line) for c in "xyz"])
    if not out:
        raise InputError("no target listed", path=path)
    return out


def _read_pairs(path, known, ts_xyz):
    """Pairs (a, b, TS distance or None) of targets in ``known``; a pair
    without a distance needs both targets in ``ts_xyz``."""
    out = []
    for line, rec in read_table(path, ["a", "b"], ["distance_m"]):
        a, b = _name(rec, "a", path, line), _name(rec, "b", path, line)
        for f, t in (("a", a), ("b", b)):
            if t not in known:
                raise InputError("target '%s' is not in the photogrammetric points" % t,
                                 path=path, line=line, field=f)
        if a == b:
            raise InputError("a pair needs two different targets", path=path, line=line,
                             field="b")
        d = None
        if rec.get("distance_m"):
            d = _number(rec, "distance_m", path, line, positive=True)
        elif a not in ts_xyz or b not in ts_xyz:
            raise InputError("no distance, and no total-station coordinates (--ts) of both "
                             "targets", path=path, line=line, field="distance_m")
        out.append((a, b, d))
    if not out:
        raise InputError("no pair listed", path=path)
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
    common = [t for t in tsx if t in photo]
    if args.ts and len(common) < 2:
        raise InputError("only %d of its targets are in the photogrammetric points %s (at least "
                         "2 are needed)" % (len(common), args.points), path=args.ts,
                         field="target")
    pairs = _read_pairs(args.pairs, photo, tsx) if args.pairs else None
    rows, summary = ts.compare_distances(photo, tsx, pairs, args.ts_sigma_mm, args.ts_ppm,
                                         args.k)
    files = {"distances.csv": analysis.csv_text(list(rows[0]), rows)}
    result = {"distances": summary}
    if len(common) >= 3:
        T, res, rms = ts.similarity_to_ts(photo, tsx)
        files["residuals.csv"] = analysis.csv_text(list(res[0]), res)
        result["similarity"] = {"transformation": T.to_dict(), "rms_mm": rms,
                                "points": len(res)}
    files["tscheck.json"] = json_text(result)
    write_folder(args.out, files, stale=("residuals.csv",))
    print("tscheck: %d pairs, RMS %.2f mm, %d outlier(s)%s" % (
        summary["pairs"], summary["rms_mm"], len(summary["outliers"]),
        "; similarity RMS %.2f mm" % result["similarity"]["rms_mm"]
        if "similarity" in result else ""))
    return 0
