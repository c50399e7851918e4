"""``report``: the client report as one PDF (issue 18), from a site or from
result folders.  Needs QGIS: a headless QgsApplication is started here."""
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import QT_TRANSLATE_NOOP, Message


def add_parser(subparsers):
    p = subparsers.add_parser(
        "report", help="the client report (PDF, Japanese or English) of a site or of "
                       "adjust/compare result folders; needs QGIS",
        description="Write the client report as one PDF built on a QGIS print layout "
                    "(title block, summary, face and plan maps, precision and displacement "
                    "tables, alerts, plots, method and quality, appendix). Give either "
                    "--site (a site GeoPackage; --epochs then names its epochs, the "
                    "reference first; default: the first and the latest adjusted epoch) or "
                    "--epochs (adjust output folders, the reference first) with --compare. "
                    "This command needs QGIS (PyQGIS under /usr/bin/python3): it starts a "
                    "headless QGIS application (QT_QPA_PLATFORM=offscreen).")
    p.add_argument("--site", metavar="site.gpkg", help="site GeoPackage")
    p.add_argument("--epochs", nargs="+", default=[], metavar="DIR|NAME",
                   help="adjust output folders (or, with --site, epoch names), the "
                        "reference first")
    p.add_argument("--compare", metavar="DIR", help="compare output folder of the epochs")
    p.add_argument("--georef", metavar="TS.csv",
                   help="total-station coordinates of >= 3 targets: the plan view in --crs")
    p.add_argument("--ts", metavar="TS.csv",
                   help="total-station check points (the seed's Table 5.2.2)")
    p.add_argument("--crs", metavar="EPSG:NNNN", help="projected CRS of the total station")
    p.add_argument("--lang", choices=["ja", "en"], required=True, help="report language")
    p.add_argument("--paper", choices=["a4", "a3"], default="a4",
                   help="A4 portrait (default) or A3 landscape")
    p.add_argument("--template", metavar="FILE.qpt",
                   help="a print-layout template of your own (items found by id)")
    p.add_argument("--client", default="", help="client named in the title block")
    p.add_argument("--surveyor", default="", help="surveyor named in the title block")
    p.add_argument("--out", required=True, metavar="report.pdf")
    p.set_defaults(func=run, out_kind="file")
    return p


def run(args):
    if args.site and args.compare:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "give --compare with result folders, not with --site")),
            field="--compare")
    app = _qgis_app()
    from rockphoto_plugin.report.job import ReportRequest, check_request, write_report
    req = ReportRequest(args.out, args.site, args.epochs, args.compare, args.georef, args.ts,
                        args.crs, args.lang, args.paper, args.template, args.client,
                        args.surveyor)
    check_request(req)
    res = write_report(req)
    print("report: %s (%d pages, %.1f s); management level %s; moved: %s" % (
        res.out, res.pages, res.seconds, res.level or "—", ", ".join(res.moved) or "none"))
    del app
    return 0


def _qgis_app():
    """The running QgsApplication, or a headless one (``report.qgis_app``)."""
    try:
        from rockphoto_plugin.report.qgis_app import qgis_application
        return qgis_application()
    except ImportError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "needs QGIS: run it with the Python that has PyQGIS "
                              "(/usr/bin/python3 on Debian)")), field="report") from None
