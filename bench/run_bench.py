"""Benchmark: our bundle adjustment against scipy.optimize.least_squares.

For each case, the same model (``collinearity``: scipy gets the misclosures
alone, ``collinearity.misclosures``, ours their analytic Jacobians too),
the same data, the same free parameters and the same starting values are
given to

* ours: ``solver.Bundle.run`` + ``precision.compute`` (Schur complement,
  damped Gauss–Newton, with the 3×3 covariance of every point);
* scipy: ``least_squares(method="trf", jac_sparsity=..., x_scale="jac")`` on
  the residuals weighted by 1/sigma (finite-difference Jacobian grouped by
  the sparsity pattern, as the brief asks), no covariances.

Cases: (a) ROMA (DBAT, 60 photos, 26,321 points) when ``../shared/datasets``
is present, from the nominal lens (c only, K1 = K2 = 0): our whole
``adjustment.adjust`` with the default options (data snooping on), the
same with ``reject=False`` (``--no-reject``), both timed from the raw
observations (approximations included, best of three runs, all printed), and
scipy from our approximations;
(b) a synthetic slope of 200 photos × 2,000 targets (each target in ~20–60
photos) and (c) one of 300 photos × 3,000 targets (each in ~55), both started
from the perturbed truth.  ``--quick`` runs a small synthetic network only.
If ``bench/bench_detection.py`` (and ``bench/bench_pipeline.py``) exist their
``run()`` is run too.  A scipy run stopped at ``--scipy-cap`` gives a lower
bound of the ratio (printed with ">").

Usage: PYTHONPATH=. python3 bench/run_bench.py [--quick] [--scipy-cap SECONDS]
"""
import argparse
import inspect
import os
import sys
import time

import numpy as np
import scipy.sparse as sp
from scipy.optimize import least_squares

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, REPO)
sys.path.insert(0, os.path.join(REPO, "tests"))

from rockphoto_plugin.core import precision as precision_mod  # noqa: E402
from rockphoto_plugin.core import simulate  # noqa: E402
from rockphoto_plugin.core.camera_model import parse_calib  # noqa: E402
from rockphoto_plugin.core.collinearity import misclosures  # noqa: E402
from rockphoto_plugin.core.network import Network  # noqa: E402
from rockphoto_plugin.core.solver import Bundle, Options, State  # noqa: E402


# ----------------------------------------------------------------------
class ScipyProblem:
    """The bundle as a plain least-squares problem for scipy: parameters
    (free interior per camera, EO per photo, free point coordinates), residuals
    F / sigma from collinearity.misclosures."""

    def __init__(self, bundle, state):
        self.b = bundle
        lay = bundle.layout
        self.free = lay.free_interior
        self.n_cam = len(bundle.net.cameras)
        self.n_img = bundle.net.n_images
        self.img, self.pt, self.cam = bundle._obs()
        self.xy = bundle.obs_xy[bundle.active]
        self.sig = bundle.obs_sigma[bundle.active]
        self.base = state.copy()
        self.pmask = ~bundle.fixed                       # (n_pt, 3) free coordinates
        self.n_int = self.n_cam * len(self.free)
        self.n_eo = 6 * self.n_img
        self.nfev = 0

    def pack(self, st):
        return np.concatenate([st.interior[:, self.free].ravel(), st.eo.ravel(),
                               st.points[self.pmask]])

    def unpack(self, x):
        st = self.base.copy()
        st.interior[:, self.free] = x[:self.n_int].reshape(self.n_cam, -1)
        st.eo = x[self.n_int:self.n_int + self.n_eo].reshape(self.n_img, 6).copy()
        st.points[self.pmask] = x[self.n_int + self.n_eo:]
        return st

    def fun(self, x):
        self.nfev += 1
        st = self.unpack(x)
        f = misclosures(self.xy, self.img, self.pt, self.cam, st.points, st.eo, st.interior)
        return (f / self.sig[:, None]).ravel()

    def sparsity(self):
        n = len(self.img)
        rows, cols = [], []
        obs_rows = np.stack([2 * np.arange(n), 2 * np.arange(n) + 1], axis=1)   # (n, 2)
        nf = len(self.free)
        for k in range(nf):
            c = self.cam * nf + k
            rows.append(obs_rows.ravel())
            cols.append(np.repeat(c, 2))
        for k in range(6):
            c = self.n_int + 6 * self.img + k
            rows.append(obs_rows.ravel())
            cols.append(np.repeat(c, 2))
        # point columns: running index of the free coordinates
        colidx = -np.ones(self.pmask.shape, int)
        colidx[self.pmask] = self.n_int + self.n_eo + np.arange(self.pmask.sum())
        for k in range(3):
            c = colidx[self.pt, k]
            ok = np.repeat(c >= 0, 2)
            rows.append(obs_rows.ravel()[ok])
            cols.append(np.repeat(c, 2)[ok])
        rows = np.concatenate(rows)
        cols = np.concatenate(cols)
        m = 2 * n
        ncol = self.n_int + self.n_eo + int(self.pmask.sum())
        return sp.csr_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(m, ncol))


class _Deadline(Exception):
    pass


def run_scipy(bundle, state, cap_seconds, max_nfev=None):
    """least_squares on the same problem; stops at ``cap_seconds`` of wall
    time (or max_nfev) and reports the cost it had reached."""
    prob = ScipyProblem(bundle, state)
    x0 = prob.pack(state)
    t0 = time.perf_counter()
    best = {"cost": 0.5 * float(np.sum(prob.fun(x0) ** 2)), "x": x0}
    prob.nfev = 0

    def fun(x):
        r = prob.fun(x)
        c = 0.5 * float(r @ r)
        if c < best["cost"]:
            best["cost"], best["x"] = c, x.copy()
        if time.perf_counter() - t0 > cap_seconds:
            raise _Deadline()
        return r

    capped = False
    try:
        res = least_squares(fun, x0, jac_sparsity=prob.sparsity(), method="trf", x_scale="jac",
                            max_nfev=max_nfev, verbose=0)
        cost, nfev, njev, status = res.cost, res.nfev, res.njev, res.status
        converged = res.status > 0
    except _Deadline:
        capped = True
        cost, nfev, njev, status, converged = best["cost"], None, None, "time cap", False
    dt = time.perf_counter() - t0
    return {"seconds": dt, "cost": 2.0 * cost, "nfev": nfev, "njev": njev, "status": status,
            "converged": converged, "capped": capped, "fun_calls": prob.nfev}


def run_ours(bundle, state):
    t0 = time.perf_counter()
    sol = bundle.run(state)
    t1 = time.perf_counter()
    pr = precision_mod.compute(bundle, sol)
    t2 = time.perf_counter()
    return {"seconds": t2 - t0, "bundle_s": t1 - t0, "precision_s": t2 - t1, "cost": sol.cost,
            "iterations": sol.iterations, "converged": sol.converged,
            "redundancy": pr.redundancy, "sigma0": pr.sigma0}


def compare(name, bundle, state, sigma_px, cap_seconds, with_scipy=True):
    print("\n== %s: %d photos, %d targets, %d observations, %d unknowns"
          % (name, bundle.net.n_images, bundle.net.n_targets, int(bundle.active.sum()),
             bundle.layout.n_unknowns))
    ours = run_ours(bundle, state)
    r = ours["redundancy"]
    print("ours : %7.2f s (bundle %.2f s + precision %.2f s), %d iterations, converged %s, "
          "cost %.6g, sigma0 %.6f (%.6f px)"
          % (ours["seconds"], ours["bundle_s"], ours["precision_s"], ours["iterations"],
             ours["converged"], ours["cost"], ours["sigma0"], ours["sigma0"] * sigma_px))
    out = {"case": name, "ours": ours}
    if not with_scipy:
        return out
    sc = run_scipy(bundle, state, cap_seconds)
    s0 = np.sqrt(sc["cost"] / r)
    print("scipy: %7.2f s, nfev %s, njev %s, status %s, cost %.6g, sigma0 %.6f (%.6f px)%s"
          % (sc["seconds"], sc["nfev"], sc["njev"], sc["status"], sc["cost"], s0, s0 * sigma_px,
             "  [stopped at the %.0f s cap: NOT converged, cost at the cap]" % cap_seconds
             if sc["capped"] else ""))
    rel = (sc["cost"] - ours["cost"]) / ours["cost"]
    print("ratio scipy/ours: %s   cost difference (scipy − ours)/ours: %+.2e%s"
          % (_ratio(sc, ours["seconds"]), rel,
             "  (agree)" if abs(rel) < 1e-4 else "  (COSTS DIFFER)"))
    out["scipy"] = sc
    return out


def _ratio(sc, seconds):
    """scipy/ours; a lower bound (">") when scipy was stopped at its cap."""
    return "%s%.1f×" % (">" if sc["capped"] else "", sc["seconds"] / seconds)


# ----------------------------------------------------------------------
def synthetic_network(n_photos=200, n_targets=2000, seed=1, sigma_px=0.1, width=300.0,
                      height=40.0):
    """A long rock face (``width`` × ``height`` m) seen from a road 45–60 m away
    by ``n_photos`` photos (18 mm lens, 6000×4000 px), rolled 0/90/−90/180° in
    turn; every photo sees ~1/5 of the face, so a target is in ~20–60 photos."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-width / 2, width / 2, n_targets)
    y = rng.uniform(-height / 2, height / 2, n_targets)
    z = 3.0 * np.sin(x / 9.0) * np.cos(y / 7.0) + rng.normal(0, 1.0, n_targets)
    pts = np.stack([x, y, z], axis=1)
    cam = simulate._camera()
    eo = []
    xs = np.linspace(-0.55 * width, 0.55 * width, n_photos)
    for k, xk in enumerate(xs):
        centre = (xk + rng.normal(0, 1.0), -height / 2 - 2 + rng.normal(0, 0.5),
                  rng.uniform(45.0, 60.0))
        aim = (xk + rng.normal(0, 6.0), rng.normal(0, 3.0), 0.0)
        roll = (0.0, np.pi / 2, -np.pi / 2, np.pi)[k % 4]
        eo.append(simulate.look_at(centre, aim, roll=roll))
    eo = np.array(eo)
    net, used = simulate.observe([cam], np.zeros(n_photos, int), eo, pts, sigma_px, rng)
    return net, pts[used], eo, np.array([cam.params])


def case_synthetic(quick, cap_seconds, seed=1, size=(200, 2000)):
    n_photos, n_targets = (40, 300) if quick else size
    net, pts, eo, interior = synthetic_network(n_photos, n_targets, seed)
    rays = np.bincount(net.obs_target)
    print("\nsynthetic: rays per target min %d, median %d, max %d"
          % (rays.min(), np.median(rays), rays.max()))
    rng = np.random.default_rng(seed + 100)
    start_int = interior.copy()
    start_int[0, 0] += 0.02
    start_int[0, 1:3] += 0.01
    start_int[0, 3:8] *= 0.9
    start_eo = eo + np.concatenate([rng.normal(0, 0.1, (len(eo), 3)),
                                    rng.normal(0, 0.002, (len(eo), 3))], axis=1)
    start_pts = pts + rng.normal(0, 0.05, pts.shape)
    opt = Options(datum="inner-points", calib=parse_calib("c,xp,yp,k1,k2,k3,p1,p2"))
    bundle = Bundle(net, opt)
    return compare("synthetic %d photos × %d targets" % (n_photos, n_targets), bundle,
                   State(start_int, start_eo, start_pts), 0.1, cap_seconds)


def _compact(net, interior, eo, points):
    """Leave out photos and targets the approximations could not place."""
    bad_i = np.isnan(eo[:, 0])
    bad_t = np.isnan(points[:, 0])
    keep = ~bad_i[net.obs_image] & ~bad_t[net.obs_target]
    img_used = np.unique(net.obs_image[keep])
    tgt_used = np.unique(net.obs_target[keep])
    ri = -np.ones(net.n_images, int)
    ri[img_used] = np.arange(len(img_used))
    rt = -np.ones(net.n_targets, int)
    rt[tgt_used] = np.arange(len(tgt_used))
    sub = Network(net.cameras, [net.image_names[i] for i in img_used],
                  net.image_camera[img_used], [net.target_names[t] for t in tgt_used],
                  ri[net.obs_image[keep]], rt[net.obs_target[keep]], net.obs_px[keep],
                  net.obs_sigma_px[keep])
    return sub, interior, eo[img_used], points[tgt_used], (len(net.image_names) - len(img_used),
                                                           len(net.target_names) - len(tgt_used))


def _roma_network(lens):
    import tempfile

    import dbat_data
    from rockphoto_plugin.core.project_files import read_network
    with tempfile.TemporaryDirectory() as tmp:
        f = dbat_data.write_roma(tmp, prior_lens=(lens == "prior"))
        return read_network(f["cameras"], f["images"], f["observations"], sigma_px=1.0)


def case_roma(cap_seconds, start="approximations", lens="nominal", repeat=3):
    """ROMA: our whole adjustment with the default options (snooping on) and
    with --no-reject, then scipy on the bundle from our approximations."""
    import dbat_data
    if dbat_data.data_root() is None:
        print("\nROMA: DBAT data not found in ../shared/datasets — skipped")
        return None
    from rockphoto_plugin.core.adjustment import adjust
    net = _roma_network(lens)
    print("\n== ROMA (DBAT published sigma0 0.582769 px), %s lens: %d photos, %d targets, "
          "%d observations" % (lens, net.n_images, net.n_targets, 2 * net.n_obs))
    runs = {}
    for name, reject in (("default (snooping on)", True), ("--no-reject", False)):
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            r = adjust(net, datum="inner-points", calib="c,xp,yp,k1,k2", reject=reject)
            times.append(time.perf_counter() - t0)
        dt = min(times)
        sm = r.summary()
        sn = sm.get("snooping")
        extra = ""
        if sn:
            extra = (", snooping %d round(s), %d rejected (level |w| > %.2f), sigma0 %.6f -> "
                     "%.6f px, stop: %s" % (sn["rounds"], sn["rejected"], sn["level"],
                                             sn["sigma0_before"], sn["sigma0_after"],
                                             sn["stop"]))
        print("ours %-22s: %6.2f s (best of %d: %s; approximations, bundle, precision of "
              "every point), %d iterations, sigma0 %.6f px%s"
              % (name, dt, repeat, " ".join("%.2f" % t for t in times), sm["iterations"],
                 sm["sigma0_px"], extra))
        runs[name] = dt
    interior = np.array([c.params for c in net.cameras])
    t0 = time.perf_counter()
    if start == "approximations":
        from rockphoto_plugin.core.approximations import initial_state
        interior, eo, points = initial_state(net)[:3]
    else:
        eo = dbat_data.roma_prior_eo(net.image_names)
        points = dbat_data.intersect(net, eo, interior)
    net, interior, eo, points, dropped = _compact(net, interior, eo, points)
    print("starting values for the bundle-only comparison from %s in %.1f s (not timed "
          "below); left out %d photos, %d targets" % (start, time.perf_counter() - t0, *dropped))
    bundle = Bundle(net, Options(datum="inner-points", calib=parse_calib("c,xp,yp,k1,k2")))
    out = compare("ROMA bundle only (%s lens)" % lens, bundle, State(interior, eo, points), 1.0,
                  cap_seconds)
    sc = out.get("scipy")
    if sc is not None:
        for name, dt in runs.items():
            print("ratio scipy bundle / ours whole adjustment %-22s: %s"
                  % (name, _ratio(sc, dt)))
    out["adjust"] = runs
    return out


def _best_run(runs):
    """The run (wall, engine) of least wall time, and all runs as text."""
    return min(runs), " ".join("%.2f/%.2f" % r for r in runs)


def _cli_adjust(files, out, reject):
    """One ``adjust`` of ROMA in a fresh process: (wall s, engine s)."""
    import subprocess
    cmd = [sys.executable, "-m", "rockphoto_plugin.cli", "adjust",
           "--cameras", files["cameras"], "--images", files["images"],
           "--observations", files["observations"], "--sigma-px", "1",
           "--datum", "inner-points", "--calib", "c,xp,yp,k1,k2", "--out", out]
    if not reject:
        cmd.append("--no-reject")
    env = dict(os.environ, PYTHONPATH=REPO)
    t0 = time.perf_counter()
    run = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if run.returncode != 0:
        raise RuntimeError("adjust failed: %s" % run.stderr.strip())
    engine = float(run.stdout.strip().splitlines()[-1].split()[0])     # the "%.2f s" line
    return wall, engine


def case_end_to_end(repeat=3):
    """ROMA end to end: the command line's ``adjust`` (a subprocess) and a
    site's import + ``adjust_epoch``, each beside the engine's own time."""
    import tempfile

    import dbat_data
    if dbat_data.data_root() is None:
        print("\nend to end: DBAT data not found in ../shared/datasets — skipped")
        return None
    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import create_site, import_project_files
    print("\n== ROMA end to end (nominal lens; the run of least wall time of %d, all printed)"
          % repeat)
    out = {}
    with tempfile.TemporaryDirectory() as tmp:
        files = dbat_data.write_roma(os.path.join(tmp, "in"), prior_lens=False)
        for name, reject in (("--no-reject", False), ("default (snooping on)", True)):
            runs = [_cli_adjust(files, os.path.join(tmp, "out"), reject) for _ in range(repeat)]
            (wall, engine), texts = _best_run(runs)
            print("CLI adjust %-22s: wall %6.2f s, engine %6.2f s, wall/engine %.2f "
                  "(runs wall/engine: %s)" % (name, wall, engine, wall / engine, texts))
            out["cli " + name] = (wall, engine)
        imports = []
        for k in range(repeat):
            path = os.path.join(tmp, "site%d.gpkg" % k)
            t0 = time.perf_counter()
            with create_site(path, "ROMA") as site:
                import_project_files(site, "e1", files["cameras"], files["images"],
                                     files["observations"])
            imports.append(time.perf_counter() - t0)
        t = min(imports)
        print("site create + import_project_files       : %6.2f s (runs: %s)"
              % (t, " ".join("%.2f" % x for x in imports)))
        out["site import"] = t
        for name, reject in (("--no-reject", False), ("default (snooping on)", True)):
            runs = []
            for _ in range(repeat):
                t0 = time.perf_counter()
                r = adjust_epoch(AdjustEpochRequest(path, "e1", datum="inner-points",
                                                    calib="c,xp,yp,k1,k2", sigma_px=1.0,
                                                    reject=reject))
                runs.append((time.perf_counter() - t0, r.result.seconds))
            (wall, engine), texts = _best_run(runs)
            print("site adjust_epoch %-22s: wall %6.2f s, engine %6.2f s, wall/engine %.2f "
                  "(runs wall/engine: %s)" % (name, wall, engine, wall / engine, texts))
            out["site " + name] = (wall, engine)
    return out


def _hook(quick, module, title):
    """run() of bench/<module>.py when that file exists (written elsewhere)."""
    path = os.path.join(HERE, module + ".py")
    if not os.path.exists(path):
        print("\n%s.py: not present — skipped" % module)
        return None
    if HERE not in sys.path:
        sys.path.insert(0, HERE)
    mod = __import__(module)
    print("\n== %s (bench/%s.py)" % (title, module))
    params = inspect.signature(mod.run).parameters
    return mod.run(quick=quick) if "quick" in params else mod.run()


def case_detection(quick):
    return _hook(quick, "bench_detection", "detection")


def case_pipeline(quick):
    return _hook(quick, "bench_pipeline", "pipeline")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="a small synthetic network only")
    ap.add_argument("--scipy-cap", type=float, default=600.0,
                    help="wall-clock cap of one scipy run in seconds (default 600)")
    ap.add_argument("--roma-start", choices=("approximations", "prior"),
                    default="approximations",
                    help="ROMA starting values: our approximations from scratch (default) "
                         "or DBAT's prior EO + intersection")
    ap.add_argument("--roma-lens", choices=("nominal", "prior"), default="nominal",
                    help="ROMA starting lens: the nominal c with K1 = K2 = 0 (default) or "
                         "DBAT's loaded K1 K2")
    ap.add_argument("--case", choices=("all", "roma", "endtoend", "synthetic", "synthetic300",
                                       "detection", "pipeline"), default="all")
    a = ap.parse_args(argv)
    print("numpy %s, scipy %s, %d CPU(s)" % (np.__version__, __import__("scipy").__version__,
                                            os.cpu_count()))
    if a.case in ("all", "roma") and not a.quick:
        case_roma(a.scipy_cap, a.roma_start, a.roma_lens)
    if a.case in ("all", "endtoend") and not a.quick:
        case_end_to_end()
    if a.case in ("all", "synthetic"):
        case_synthetic(a.quick, a.scipy_cap)
    if a.case in ("all", "synthetic300") and not a.quick:
        case_synthetic(False, a.scipy_cap, size=(300, 3000))
    if a.case in ("all", "detection"):
        case_detection(a.quick)
    if a.case in ("all", "pipeline"):
        case_pipeline(a.quick)


if __name__ == "__main__":
    main()
