"""Time to write the demo's client report (issue 18): the simulated
monitoring survey of ``make demo`` (two epochs, a sliding block, total-station
georeferencing and check points), A4, in Japanese and English.

    QT_QPA_PLATFORM=offscreen .venv/bin/python bench/bench_report.py [--repeat N]

Prints, per language, the wall-clock and the CPU seconds of
``report.job.write_report`` (content, layout, plots, PDF) after one warm-up
run; the QGIS start-up is timed apart.  The aim is ≤ 10 s.  CPU seconds are
printed because the wall clock of a shared machine says more about its load
than about the report.
"""
import argparse
import os
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    t0 = time.perf_counter()
    from qgis.core import QgsApplication
    app = QgsApplication([], False)
    app.initQgis()
    print("QGIS start-up: %.2f s" % (time.perf_counter() - t0))
    from rockphoto_plugin.core.deformation import simulate
    from rockphoto_plugin.report.job import ReportRequest, write_report
    with tempfile.TemporaryDirectory() as tmp:
        sc = simulate.site_scenario(os.path.join(tmp, "monitoring"))

        def run(lang):
            return write_report(ReportRequest(
                os.path.join(tmp, "report_%s.pdf" % lang), epochs=sc["epochs"],
                compare=sc["compare"], georef=sc["ts_georef"], ts=sc["ts_check"],
                crs=sc["crs"], lang=lang))
        run("en")                                    # warm-up (fonts, matplotlib)
        for lang in ("ja", "en"):
            walls, cpus = [], []
            for _ in range(args.repeat):
                w, c = time.perf_counter(), time.process_time()
                res = run(lang)
                walls.append(time.perf_counter() - w)
                cpus.append(time.process_time() - c)
            print("report %s: %d pages; wall %s s (best %.2f), CPU %s s (best %.2f)" % (
                lang, res.pages, " ".join("%.2f" % v for v in walls), min(walls),
                " ".join("%.2f" % v for v in cpus), min(cpus)))
    app.exitQgis()
    return 0


if __name__ == "__main__":
    sys.exit(main())
