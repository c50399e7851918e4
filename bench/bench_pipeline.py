"""Benchmark: photos to coordinates on a close-range coded panel (issue 11).

A rendered 39-photo project of the close-range panel of
:func:`rockphoto_plugin.core.simulate.panel` (2000×1333 px, a 0.8 m grid of
16 × 12 targets 1 m away, every other one ring14-coded, a scale bar) goes
through ``cli pipeline --codes ring14``: ours (the default worker count)
against the same pipeline run sequentially (``--workers 1``), side by side,
each in a fresh process, with its wall time, CPU time and peak memory (RSS
of the process; worker processes, with ``--processes``, apart).  With
``--previous`` the implementation before issue 11 (commit
:data:`PREVIOUS`, exported by ``git archive``) is run on the same photos
too.  The observations written must be identical.

    python bench/bench_pipeline.py [--quick] [--previous]

The photos are rendered once into ``bench/out/panel39`` (git-ignored).
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, REPO)

OUT = os.path.join(HERE, "out", "panel39")
#: the last commit before issue 11's changes
PREVIOUS = "8fab387"
#: dot radius (m): 16 px dots at 1 m, rings of 14 sectors of 6–9 px
DOT_RADIUS = 0.006


def panel_project(folder=OUT, n_photos=39, seed=0):
    """Render the coded panel project into ``folder`` once (photos/,
    images.csv, cameras.csv with the nominal c only, bars.csv, truth.csv);
    returns its paths."""
    import cv2
    import numpy as np

    from rockphoto_plugin.core import render as R
    from rockphoto_plugin.core import simulate
    from rockphoto_plugin.core.targets import ringcodes as RC
    paths = dict(folder=folder, images=os.path.join(folder, "images.csv"),
                 cameras=os.path.join(folder, "cameras.csv"),
                 bars=os.path.join(folder, "bars.csv"), truth=os.path.join(folder, "truth.csv"))
    stamp = os.path.join(folder, "done-%d-%d" % (n_photos, seed))
    if os.path.exists(stamp):
        return paths
    os.makedirs(os.path.join(folder, "photos"), exist_ok=True)
    sim = simulate.panel(seed=seed, n_photos=n_photos, n_scalebars=0)
    cam = sim.network.cameras[0]
    rng = np.random.default_rng(seed)
    surface = R.Plane((0, 0, 0), (0, 0, 1), albedo=0.06, texture=0.3, seed=seed)
    scene = R.Scene(surface)
    coded = []
    for k, p in enumerate(sim.true_points):
        if k % 2 == 0:
            ident = 1 + 3 * (k // 2)
            name = "ring14_%d" % ident
            scene.targets.append(R.Target(name, p, (0, 0, 1), DOT_RADIUS, "ring14",
                                          RC.code_of_id("ring14", ident),
                                          rng.uniform(0, 2 * np.pi)))
            coded.append(scene.targets[-1])
        else:
            scene.targets.append(R.Target("T%03d" % k, p, (0, 0, 1), DOT_RADIUS))
    if os.path.exists(paths["truth"]):
        os.remove(paths["truth"])
    names = []
    for k, eo in enumerate(sim.true_eo):
        name = "P%02d" % (k + 1)
        img, truth = R.render_photo(scene, cam, eo, seed=1000 + k, blur_px=0.7, noise=0.01,
                                    hotspot=0.3)
        cv2.imwrite(os.path.join(folder, "photos", name + ".png"), img)
        R.write_truth(paths["truth"], truth, name)
        names.append(name)
    with open(paths["images"], "w", encoding="utf-8") as fh:
        fh.write("image,camera,path\n")
        for n in names:
            fh.write("%s,%s,photos/%s.png\n" % (n, cam.name, n))
    with open(paths["cameras"], "w", encoding="utf-8") as fh:
        fh.write("camera,width_px,height_px,pixel_size_mm,c_mm\n%s,%d,%d,%g,%g\n"
                 % (cam.name, cam.width_px, cam.height_px, cam.pixel_size_mm, 16.0))
    a, b = coded[0], coded[-1]
    with open(paths["bars"], "w", encoding="utf-8") as fh:
        fh.write("bar,from_id,to_id,length_m,sigma_m\nBAR1,%s,%s,%.6f,0.00002\n"
                 % (a.name, b.name, float(np.linalg.norm(a.centre - b.centre))))
    open(stamp, "w").close()
    return paths


_CHILD = r"""
import json, resource, sys, time
sys.path.insert(0, %(repo)r)
from rockphoto_plugin import cli
t0 = time.perf_counter()
rc = cli.main(%(argv)r)
dt = time.perf_counter() - t0
me = resource.getrusage(resource.RUSAGE_SELF)
ch = resource.getrusage(resource.RUSAGE_CHILDREN)
# the peak RSS of this process's own memory: ru_maxrss keeps the parent's RSS
# at fork time across exec (a big parent, as make bench after ROMA, showed 5 GB)
hwm = [l for l in open("/proc/self/status") if l.startswith("VmHWM:")]
peak = float(hwm[0].split()[1]) / 1024.0 if hwm else me.ru_maxrss / 1024.0
print("BENCH " + json.dumps(dict(rc=rc, seconds=dt, rss_mb=peak,
                                 workers_rss_mb=ch.ru_maxrss / 1024.0,
                                 cpu_s=me.ru_utime + me.ru_stime + ch.ru_utime + ch.ru_stime)))
"""


def run_cli(paths, out, workers=None, extra=(), repo=REPO):
    """``cli pipeline`` (of the sources in ``repo``) in a fresh process:
    ({seconds, rss_mb: peak RSS of the process, workers_rss_mb: the largest
    of a worker process, cpu_s}, summary.json)."""
    argv = ["pipeline", "--images", paths["images"], "--cameras", paths["cameras"],
            "--bars-library", paths["bars"], "--codes", "ring14", "--out", out] + list(extra)
    if workers is not None:
        argv += ["--workers", str(workers)]
    code = _CHILD % dict(repo=repo, argv=argv)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env=dict(os.environ, PYTHONPATH=repo))
    line = [x for x in p.stdout.splitlines() if x.startswith("BENCH ")]
    if p.returncode or not line:
        raise RuntimeError("pipeline run failed:\n%s\n%s" % (p.stdout[-3000:], p.stderr[-3000:]))
    r = json.loads(line[-1][6:])
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as fh:
        summ = json.load(fh)
    return r, summ


def _obs(out):
    with open(os.path.join(out, "observations.csv"), encoding="utf-8") as fh:
        return fh.read()


def previous_sources():
    """The sources of :data:`PREVIOUS` in bench/out/previous (once), or None
    without git."""
    dest = os.path.join(HERE, "out", "previous-%s" % PREVIOUS)
    if os.path.isdir(os.path.join(dest, "rockphoto_plugin")):
        return dest
    os.makedirs(dest, exist_ok=True)
    try:
        arch = subprocess.run(["git", "-C", REPO, "archive", PREVIOUS, "rockphoto_plugin"],
                              capture_output=True, check=True).stdout
        subprocess.run(["tar", "-x", "-C", dest], input=arch, check=True)
    except (OSError, subprocess.CalledProcessError):
        return None
    return dest


def run(quick=False, previous=False):
    """Ours (default workers, threads) against the sequential run (and the
    previous implementation); printed and returned."""
    t0 = time.perf_counter()
    paths = panel_project()
    print("coded panel: 39 photos 2000x1333 in %s (ready in %.1f s), %d CPU(s)"
          % (OUT, time.perf_counter() - t0, os.cpu_count()))
    cases = [("ours (default workers: threads)", "run_ours", {}),
             ("peer: sequential (--workers 1)", "run_seq", dict(workers=1))]
    if not quick:
        cases.insert(1, ("ours, worker processes (--processes)", "run_proc",
                         dict(extra=("--processes",))))
    if previous:
        src = previous_sources()
        if src is None:
            print("previous implementation: git archive failed — skipped")
        else:
            cases.append(("peer: previous implementation (%s)" % PREVIOUS, "run_prev",
                          dict(repo=src)))
    results = []
    for name, folder, kw in cases:
        r, s = run_cli(paths, os.path.join(OUT, folder), **kw)
        results.append((name, folder, r, s))
    ref = _obs(os.path.join(OUT, "run_ours"))
    n_obs = ref.count("\n") - 1
    print("%-44s %8s %8s %8s %10s %9s %6s" % ("pipeline --codes ring14", "time s", "x ours",
                                              "CPU s", "RSS MB", "sigma0", "same"))
    base = results[0][2]["seconds"]
    out = {}
    for name, folder, r, s in results:
        same = _obs(os.path.join(OUT, folder)) == ref
        rss = "%.0f" % r["rss_mb"] + (" +%.0f/w" % r["workers_rss_mb"]
                                      if r["workers_rss_mb"] else "")
        print("%-44s %8.2f %8.2f %8.1f %10s %9.4f %6s" % (name, r["seconds"],
                                                          r["seconds"] / base, r["cpu_s"],
                                                          rss, s["sigma0"], same))
        out[folder] = dict(r, name=name, identical=same, ratio=r["seconds"] / base)
    print("%d observations; 'same': observations.csv identical to ours" % n_obs)
    return out


if __name__ == "__main__":
    run(quick="--quick" in sys.argv, previous="--previous" in sys.argv)
