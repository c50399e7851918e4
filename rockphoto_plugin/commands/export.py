"""``export``: the deformation results as GeoPackage layers (issue 10)."""
from rockphoto_plugin.commands.options import positive


def add_parser(subparsers):
    p = subparsers.add_parser(
        "export", help="targets, displacements, strain and total-station points as "
                       "GeoPackage layers in a projected CRS and in the face view",
        description="Write the results of adjust (and compare) as GeoPackage layers with "
                    "default styles: targets, stations, displacements, strain, ts_points, "
                    "ts_distances in the CRS (georeferenced by a 3D similarity from >= 3 "
                    "total-station targets) and face_targets, face_displacements, "
                    "face_strain in the face view. Heights are taken as given (no geoid "
                    "conversion).")
    p.add_argument("--epochs", required=True, nargs="+", metavar="DIR",
                   help="adjust output folders, the reference first")
    p.add_argument("--compare", metavar="DIR", help="compare output folder")
    p.add_argument("--georef", metavar="TS.csv",
                   help="total-station coordinates of >= 3 targets: CSV (target,E,N,H, "
                        "target,N,E,H or target,X,Y,H; UTF-8 or Shift_JIS) or SIMA (.sim)")
    p.add_argument("--ts", metavar="TS.csv",
                   help="total-station points to check against (CSV or SIMA)")
    p.add_argument("--crs", metavar="EPSG:NNNN",
                   help="projected CRS of the total-station coordinates, e.g. EPSG:6669-6687 "
                        "(JGD2011 / Japan Plane Rectangular CS I-XIX)")
    p.add_argument("--ts-xy", choices=["auto", "ne", "en"], default="auto",
                   help="X,Y columns: auto = by the CRS's axis order (JGD2011: X north, "
                        "Y east), ne = X north, en = X east")
    p.add_argument("--transform", choices=["similarity", "rigid"], default="similarity")
    p.add_argument("--ts-sigma-mm", type=positive, default=3.0,
                   help="sigma of a total-station coordinate (mm)")
    p.add_argument("--exaggeration", type=positive, default=None,
                   help="arrow length / displacement (default: a round automatic factor)")
    p.add_argument("--ellipses", action="store_true", help="also error-ellipse layers")
    p.add_argument("--no-face", action="store_true", help="no face-view layers")
    p.add_argument("--epochs-in-crs", action="store_true",
                   help="the epochs were adjusted on control given in the CRS (E, N, H)")
    p.add_argument("--keep-all", action="store_true",
                   help="keep a georeferencing target that does not fit (default: left out "
                        "and named)")
    p.add_argument("--report", metavar="FILE", help="georef.json (default: beside --out)")
    p.add_argument("--sima", metavar="FILE.sim",
                   help="also write the last epoch's targets in the CRS as a SIMA file "
                        "(X = north, Y = east, H; Shift_JIS) for CAD and stake-out")
    p.add_argument("--out", required=True, metavar="site.gpkg")
    p.set_defaults(func=run, out_kind="file")
    return p


def run(args):
    from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
    res = export_layers(ExportLayersRequest(
        args.epochs, args.out, args.crs, args.compare, args.georef, args.ts, args.transform,
        args.ts_xy, args.ts_sigma_mm, args.exaggeration, args.ellipses, not args.no_face,
        args.epochs_in_crs, not args.keep_all, args.report, args.sima))
    for m in res.messages:
        print(m)
    for w in res.warnings:
        print("warning: " + w)
    return 0
