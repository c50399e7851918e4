"""Benchmark (issue 19): sites in one PostgreSQL/PostGIS database against the
same sites as GeoPackage files.

N sites (default 200) × 10 epochs × 100 targets, each epoch with one
adjustment run (coordinates and covariances); the PostGIS sites are copied
from the GeoPackage one by ``app.site_copy``, so both hold the same rows.
Timed, best of ``--repeat`` (3), on one site amid the others:

* the site list: PostgreSQL's ``list_sites`` against opening every
  GeoPackage of a folder and reading its name;
* a comparison: ``compare_job.compare_epochs`` of the last epoch with the
  first;
* the site's layers: ``export_job.site_layers`` of those two epochs (builds
  the monitoring layers and writes them into the site).

The server is a private cluster started here (``tests/pg_cluster.py``: unix
socket, fsync off); the ratio PostGIS / GeoPackage is printed (goal: < 2).

Usage: PYTHONPATH=. python3 bench/bench_postgis.py [--sites N]
"""
import argparse
import json
import os
import shutil
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs  # noqa: E402
from rockphoto_plugin.app.export_job import SiteLayersRequest, site_layers  # noqa: E402
from rockphoto_plugin.app.postgis_store import list_sites  # noqa: E402
from rockphoto_plugin.app.site_copy import copy_site_to  # noqa: E402
from rockphoto_plugin.app.site_store import Epoch, create_site, open_site  # noqa: E402
from tests.pg_cluster import start_cluster, stop_cluster  # noqa: E402

EPOCHS = ["2024-%02d" % m for m in range(1, 11)]


def log(text):
    print(time.strftime("%H:%M:%S"), text, file=sys.stderr, flush=True)


def make_site(path, n_targets=100, seed=0):
    """A GeoPackage site of 10 epochs, each with a run of ``n_targets``
    targets on a 40 m × 20 m face; 5 targets slide 2 mm per epoch."""
    rng = np.random.default_rng(seed)
    xyz0 = np.column_stack([rng.uniform(0, 40, n_targets), rng.uniform(0, 20, n_targets),
                            rng.normal(0, 0.5, n_targets)])
    names = ["T%03d" % i for i in range(n_targets)]
    with create_site(path, "bench slope", crs="EPSG:6677") as s:
        for k, e in enumerate(EPOCHS):
            s.add_epoch(Epoch(e, e + "-15"))
            xyz = xyz0 + rng.normal(0, 0.0005, xyz0.shape)
            xyz[:5, 1] -= 0.002 * k
            summary = {"sigma0": 1.0, "redundancy": 3 * n_targets, "datum": "inner-all",
                       "scale_defined": True}
            eid = s._epoch_id(e)
            with s.transaction():
                run = s._db.execute("INSERT INTO rockphoto_runs (epoch_id, created, kind, "
                                    "summary) VALUES (?, '2024-01-01', 'adjust', ?)",
                                    (eid, json.dumps(summary))).lastrowid
                s._db.executemany(
                    "INSERT INTO rockphoto_result_points VALUES (?, ?, ?, ?, ?, ?, 0, 0, ?, "
                    "0, ?, 1)", [(run, t, *map(float, x), 1e-6, 1e-6, 2e-6)
                                 for t, x in zip(names, xyz)])


def best(f):
    times = []
    for _ in range(REPEAT):
        t0 = time.perf_counter()
        f()
        times.append(time.perf_counter() - t0)
    return min(times)


REPEAT = 3


def work(site, folder=None):
    """{task: seconds} of the three tasks on one site (``folder``: the
    GeoPackage sites' folder; None: the database)."""
    def site_list():
        if folder is None:
            return list_sites(site)
        out = []
        for n in sorted(os.listdir(folder)):
            with open_site(os.path.join(folder, n)) as s:
                out.append((n, s.info()["name"]))
        return out

    def comparison():
        return compare_epochs(CompareEpochsRequest(site, EPOCHS[0], EPOCHS[-1:]))

    report = comparison().report

    def layers():
        return site_layers(SiteLayersRequest(site, [EPOCHS[0], EPOCHS[-1]], report,
                                             face=False))
    return {"site list": best(site_list), "comparison": best(comparison),
            "layers": best(layers)}


def run(n_sites=200):
    tmp = tempfile.mkdtemp(prefix="rockphoto_bench_pg_")
    cluster = None
    try:
        template = os.path.join(tmp, "template.gpkg")
        make_site(template)
        folder = os.path.join(tmp, "sites")
        os.mkdir(folder)
        for i in range(n_sites):
            shutil.copy(template, os.path.join(folder, "site_%03d.gpkg" % i))
        pg_folder = tempfile.mkdtemp(prefix="rockphoto_bench_pgdata_")  # (postgres reads it)
        cluster = start_cluster(pg_folder)
        conn = cluster.connect()
        conn.cursor().execute("CREATE DATABASE bench TEMPLATE rockphoto_template")
        conn.close()
        t0 = time.perf_counter()
        for i in range(n_sites):
            copy_site_to(template, cluster.url("bench", "s%03d" % i))
        fill = time.perf_counter() - t0
        log("%d sites in the database" % n_sites)
        k = n_sites * 2 // 3
        gpkg = work(os.path.join(folder, "site_%03d.gpkg" % k), folder)
        pg = work(cluster.url("bench", "s%03d" % k))
        print("%d sites × %d epochs × 100 targets; %d PostGIS sites copied in %.1f s "
              "(%.2f s each)" % (n_sites, len(EPOCHS), n_sites, fill, fill / n_sites))
        print("%-12s %10s %10s %7s" % ("task", "GeoPackage", "PostGIS", "ratio"))
        for task in gpkg:
            print("%-12s %9.3fs %9.3fs %7.2f" % (task, gpkg[task], pg[task],
                                                  pg[task] / gpkg[task]))
        return gpkg, pg
    finally:
        if cluster is not None:
            stop_cluster(cluster)
            shutil.rmtree(cluster.folder, ignore_errors=True)
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sites", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    REPEAT = a.repeat
    run(a.sites)
