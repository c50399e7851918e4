"""``tscheck``: photogrammetry against total-station coordinates/distances
(seed Table 5.2.2)."""
from rockphoto_plugin.commands.options import non_negative, positive


def add_parser(subparsers):
    p = subparsers.add_parser(
        "tscheck", help="compare with total-station coordinates and distances",
        description="Distances between target pairs from photogrammetry beside the total "
                    "station's (seed Table 5.2.2), and a 3D similarity to the TS frame.")
    p.add_argument("--points", required=True, metavar="FILE",
                   help="points.csv of an adjust output (points_cov.csv beside it is used)")
    p.add_argument("--ts", metavar="FILE",
                   help="total-station coordinates: CSV (target,E,N,H, target,N,E,H or "
                        "target,X,Y,H; H or Z; UTF-8 or Shift_JIS) or SIMA (.sim)")
    p.add_argument("--crs", metavar="EPSG:NNNN",
                   help="CRS of the total-station coordinates: its axis order says how X,Y "
                        "columns are read (JGD2011 EPSG:6669-6687: X north, Y east); without "
                        "it X = east")
    p.add_argument("--ts-xy", choices=["auto", "ne", "en"], default="auto",
                   help="X,Y columns: auto = by the CRS's axis order, ne = X north, "
                        "en = X east")
    p.add_argument("--pairs", metavar="FILE",
                   help="pairs a,b[,distance_m] (distance = measured by the TS)")
    p.add_argument("--ts-sigma-mm", type=non_negative, default=3.0)
    p.add_argument("--ts-ppm", type=non_negative, default=3.0)
    p.add_argument("--k", type=positive, default=3.0, help="outlier factor")
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=run, out_kind="folder")
    return p


def run(args):
    from rockphoto_plugin.app.tscheck_job import TsCheckRequest, run_tscheck
    res = run_tscheck(TsCheckRequest(args.points, args.out, args.ts, args.pairs,
                                     args.ts_sigma_mm, args.ts_ppm, args.k, args.crs,
                                     args.ts_xy))
    for line in res.messages:
        print(line)
    for w in res.warnings:
        print("warning: " + w)
    return 0
