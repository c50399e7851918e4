"""``make demo``: (1) render photos of a small slope with coded and uncoded
targets, detect, match, adjust and compare with the render's truth;
(2) adjust the bundled example (a simulated rock face, examples/slope)."""
import csv
import math
import os
import shutil
import sys
import time

import numpy as np

from rockphoto_plugin.commands.adjust import print_summary
from rockphoto_plugin.core.jobs import run_adjust
from rockphoto_plugin.core.simulate import similarity_fit

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "slope")

#: the rendered camera (true interior: the pipeline starts from c only)
TRUE_PARAMS = [20.0, 0.1, -0.05, 8e-5, 0, 0, 2e-5, 0, 0, 0]


def _read_points(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return {r["target"]: np.array([float(r[c]) for c in ("X", "Y", "Z")])
                for r in csv.DictReader(fh)}


def slope_design(n_coded=12, n_uncoded=48, seed=3, stations=(-7.0, 7.0)):
    """Scene, camera and poses of the rendered two-station slope survey: a
    24 × 16 m face, 1200 × 800 px photos from two stations 14 m apart at
    25 m, five photos each (three aims, two rolled ±90°), taken with a flash
    exposed for the retro-reflective targets (the seed's case, section
    4.1.2): the textured rock comes out at 3 % of the targets' brightness."""
    from rockphoto_plugin.core import render as R
    from rockphoto_plugin.core.camera_model import Camera
    from rockphoto_plugin.core.targets import ringcodes as RC
    cam = Camera("sim1200", 1200, 800, 0.02, TRUE_PARAMS)
    coded = [("ring12", RC.code_of_id(12, i), i) for i in range(3, 3 + n_coded)]
    scene = R.slope_scene(width=24, height=16, n_targets=n_coded + n_uncoded, radius=0.1,
                          coded=coded, seed=seed, rock_albedo=0.03)
    for t in scene.targets:
        if t.kind != "uncoded":
            t.radius_m = 0.16              # coded targets: larger, so their ring reads
    poses = []
    for x in stations:
        for aim, roll in (((0, 0, 0), 0.0), ((-5, 2, 0), 0.0), ((5, -2, 0), 0.0),
                          ((0, 0, 0), math.pi / 2), ((0, 0, 0), -math.pi / 2)):
            poses.append(R.look_at((x, 3.0, 25.0), aim, roll=roll))
    return scene, cam, poses


def render_slope_set(folder, n_coded=12, n_uncoded=48, seed=3, stations=(-7.0, 7.0),
                     scene_hook=None):
    """Render the slope survey into ``folder`` (photos/, images.csv,
    cameras.csv with the nominal c only, bars.csv, truth.csv,
    truth_points.csv); idempotent.  Returns a dict of paths, the scene and
    the bar.  ``scene_hook(scene)`` may edit the scene before rendering."""
    import cv2
    from rockphoto_plugin.core import render as R
    scene, cam, poses = slope_design(n_coded, n_uncoded, seed, stations)
    if scene_hook is not None:
        scene_hook(scene)
    photos = os.path.join(folder, "photos")
    if os.path.isdir(photos):
        shutil.rmtree(photos)
    os.makedirs(photos)
    truth_csv = os.path.join(folder, "truth.csv")
    if os.path.exists(truth_csv):
        os.remove(truth_csv)
    names = []
    for k, eo in enumerate(poses):
        name = "IMG_%02d" % (k + 1)
        img, truth = R.render_photo(scene, cam, eo, seed=seed * 100 + k, hotspot=0.3,
                                    blur_px=0.7, noise=0.01)
        cv2.imwrite(os.path.join(photos, name + ".png"), img)
        R.write_truth(truth_csv, truth, name)
        names.append(name)
    with open(os.path.join(folder, "images.csv"), "w", encoding="utf-8") as fh:
        fh.write("image,camera,path\n")
        for n in names:
            fh.write("%s,%s,photos/%s.png\n" % (n, cam.name, n))
    with open(os.path.join(folder, "cameras.csv"), "w", encoding="utf-8") as fh:
        fh.write("camera,width_px,height_px,pixel_size_mm,c_mm\n%s,%d,%d,%g,%g\n"
                 % (cam.name, cam.width_px, cam.height_px, cam.pixel_size_mm, 20.0))
    with open(os.path.join(folder, "truth_points.csv"), "w", encoding="utf-8") as fh:
        fh.write("target,X,Y,Z,kind\n")
        for t in scene.targets:
            fh.write("%s,%.6f,%.6f,%.6f,%s\n" % (t.name, *t.centre, t.kind))
    coded = [t for t in scene.targets if t.kind != "uncoded"]
    a, b = max(((p, q) for p in coded for q in coded if p.name < q.name),
               key=lambda pq: np.linalg.norm(pq[0].centre - pq[1].centre))
    length = float(np.linalg.norm(a.centre - b.centre))
    with open(os.path.join(folder, "bars.csv"), "w", encoding="utf-8") as fh:
        fh.write("bar,from_id,to_id,length_m,sigma_m\nBAR1,%s,%s,%.6f,0.0002\n"
                 % (a.name, b.name, length))
    return dict(folder=folder, images=os.path.join(folder, "images.csv"),
                cameras=os.path.join(folder, "cameras.csv"),
                bars=os.path.join(folder, "bars.csv"), truth=truth_csv,
                truth_points=os.path.join(folder, "truth_points.csv"), scene=scene,
                bar=(a.name, b.name, length))


def photo_demo(out_root):
    """Section 1: rendered photos through the whole pipeline."""
    from rockphoto_plugin.core.pipeline import run_pipeline
    t0 = time.perf_counter()
    folder = os.path.join(out_root, "")
    print("rockphoto demo 1: rendering 10 photos of a 24 x 16 m slope (12 coded, 48 uncoded "
          "targets) into %s" % os.path.join(os.path.normpath(out_root), "photos"))
    s = render_slope_set(folder)
    t1 = time.perf_counter()
    print("rendered in %.1f s; detect, orient from coded targets, match, adjust ..." % (t1 - t0))
    res = os.path.join(out_root, "result")
    summ = run_pipeline(s["images"], s["cameras"], res, bars_library=s["bars"])
    m = summ["matching"]
    print("matching: %d uncoded targets matched (%d detections of %d; rays per target %s); "
          "%d ambiguous point(s), %d ambiguous ray(s) left out; tolerance %.1f px"
          % (m["tracks"], m["matched_detections"], m["uncoded_detections"],
             m["rays_per_track"], m["ambiguous_points"], m["ambiguous_rays"], m["tol_px"]))
    print("scale bar %s-%s %.3f m" % s["bar"])
    e = summ["eccentricity"]
    print("perspective eccentricity of the targets corrected: %d observations of %d targets, "
          "RMS %.4f px, max %.4f px" % (e["observations"], e["targets"], e["rms_px"],
                                         e["max_px"]))
    summ = dict(summ, warnings=[w for w in summ["warnings"]
                                if "correlated" not in w][:8])
    print_summary(summ)
    names, err, sig = _named_error(os.path.join(res, "points.csv"), s)
    ratio = err / sig
    print("true error after a rigid fit to the render's truth: RMS %.2f mm over %d targets "
          "(error/sigma RMS %.2f)" % (1e3 * np.sqrt(np.mean(err ** 2)), len(names),
                                      np.sqrt(np.mean(ratio ** 2))))
    print("section 1 took %.1f s; results in %s" % (time.perf_counter() - t0,
                                                   os.path.normpath(res)))


def _named_error(points_csv, s):
    """True error of the estimated points: coded targets by their id,
    matched uncoded ones by the nearest true target (matching is blind to
    the truth names)."""
    from rockphoto_plugin.core.simulate import similarity_fit as fit
    with open(points_csv, newline="", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    truth = _read_points(s["truth_points"])
    est = {r["target"]: np.array([float(r[c]) for c in ("X", "Y", "Z")]) for r in rows}
    sig = {r["target"]: np.array([float(r[c]) for c in ("sX", "sY", "sZ")]) for r in rows}
    coded = sorted(n for n in est if n in truth)
    a = np.array([truth[n] for n in coded])
    b = np.array([est[n] for n in coded])
    # frame of the truth → frame of the result, from the coded targets
    cs, cd = a.mean(0), b.mean(0)
    u, sv, vt = np.linalg.svd((b - cd).T @ (a - cs))
    r = u @ np.diag([1, 1, np.sign(np.linalg.det(u @ vt))]) @ vt
    tnames = list(truth)
    tx = (np.array([truth[n] for n in tnames]) - cs) @ r.T + cd
    pairs = []
    for n in est:
        d = np.linalg.norm(tx - est[n], axis=1)
        j = int(np.argmin(d))
        if d[j] < 0.1:
            pairs.append((n, tnames[j]))
    names = [p[0] for p in pairs]
    a = np.array([truth[t] for _, t in pairs])
    b = np.array([est[n] for n in names])
    return names, b - fit(a, b, with_scale=False), np.array([sig[n] for n in names])


def example_demo(out_dir):
    """Section 2: the bundled example CSVs."""
    ex = os.path.normpath(EXAMPLE)
    print("\nrockphoto demo 2: bundle adjustment of the bundled example %s" % ex)
    s = run_adjust(os.path.join(ex, "cameras.csv"), os.path.join(ex, "images.csv"),
                   os.path.join(ex, "observations.csv"), out_dir,
                   scalebars=os.path.join(ex, "scalebars.csv"))
    print_summary(s)
    est = _read_points(os.path.join(out_dir, "points.csv"))
    truth = _read_points(os.path.join(ex, "truth_points.csv"))
    names = sorted(set(est) & set(truth))
    a = np.array([truth[n] for n in names])
    b = np.array([est[n] for n in names])
    err = b - similarity_fit(a, b, with_scale=False)
    print("true error after a rigid fit to the truth: RMS %.2f mm over %d targets"
          % (1e3 * np.sqrt(np.mean(np.sum(err ** 2, axis=1)) / 3), len(names)))
    print("results written to %s" % os.path.normpath(out_dir))


def site_demo(root):
    """Section 3: the rendered survey as a site GeoPackage (photos,
    detected observations, the scale bar and the adjustment run), to open
    in QGIS with the RockPhoto dock.  Made anew on every run."""
    from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
    from rockphoto_plugin.app.site_store import create_site, import_project_files
    path = os.path.join(root, "demo_site.gpkg")
    if os.path.exists(path):
        os.remove(path)
    res = os.path.join(root, "result")
    with create_site(path, "rockphoto demo slope") as site:
        import_project_files(site, "2026-10", os.path.join(root, "cameras.csv"),
                             os.path.join(root, "images.csv"),
                             os.path.join(res, "observations.csv"),
                             scalebars=os.path.join(res, "scalebars.csv"), source="detected")
    out = adjust_epoch(AdjustEpochRequest(path, "2026-10"))
    print("\nrockphoto demo 3: site %s (epoch 2026-10: %d photos, run %d, sigma0 %.3f); open "
          "it in QGIS with RockPhoto > Site dock > Open site" % (
              os.path.normpath(path), len(out.result.network.image_names), out.run_id,
              out.summary["sigma0"]))


def monitoring_demo(root):
    """Section 4: two epochs of a slope with a sliding block, compared and
    georeferenced into JGD2011 / Japan Plane Rectangular CS IX by a
    total-station file written X = north; the map layers (with their styles)
    in a GeoPackage to open in QGIS."""
    from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
    from rockphoto_plugin.core.deformation import simulate
    folder = os.path.join(root, "monitoring")
    if os.path.isdir(folder):
        shutil.rmtree(folder)
    sc = simulate.site_scenario(folder)
    out = os.path.join(root, "monitoring_map.gpkg")
    if os.path.exists(out):
        os.remove(out)
    res = export_layers(ExportLayersRequest(sc["epochs"], out, sc["crs"], sc["compare"],
                                            sc["ts_georef"], sc["ts_check"]))
    moved = sorted(sc["block"])
    sig = sorted({a for a, s in _significant(out)})
    print("\nrockphoto demo 4: monitoring map %s (%s): georeferenced on %d total-station "
          "targets, residual RMS %.1f mm; significant displacements: %s (moved in the "
          "simulation: %s); layers %s; open it in QGIS (Layer > Add Layer > Add Vector "
          "Layer) or through the site dock's Compare..." % (
              os.path.normpath(out), sc["crs"], len(res.report["georeferencing"]["targets_used"]),
              res.georef_rms_mm, ", ".join(sig) or "none", ", ".join(moved),
              ", ".join("%s (%d)" % kv for kv in sorted(res.layers.items()))))
    return sc


def _significant(gpkg):
    from rockphoto_plugin.app.gpkg_layers import read_features
    return [(a["target"], a["significant"]) for _g, a in read_features(gpkg, "displacements")
            if a["significant"]]


def report_demo(root, sc, langs=("ja", "en")):
    """Section 5: the client report of the monitoring survey (section 4), in
    Japanese and English (needs QGIS: a headless QgsApplication).  Returns
    the PDF paths."""
    try:
        from rockphoto_plugin.report.qgis_app import qgis_application
        qgis_application()
    except ImportError as exc:
        print("\nrockphoto demo 5: no report without QGIS (%s)" % exc)
        return []
    from rockphoto_plugin.report.job import ReportRequest, write_report
    paths = []
    for lang in langs:
        out = os.path.join(root, "monitoring_report_%s.pdf" % lang)
        res = write_report(ReportRequest(out, epochs=sc["epochs"], compare=sc["compare"],
                                         georef=sc["ts_georef"], ts=sc["ts_check"],
                                         crs=sc["crs"], lang=lang, client="demo client",
                                         surveyor="rockphoto demo"))
        paths.append(os.path.normpath(res.out))
        print("\nrockphoto demo 5: client report (%s, %d pages, %.1f s; management level %s, "
              "moved: %s): %s" % (lang, res.pages, res.seconds, res.level,
                                  ", ".join(res.moved), os.path.normpath(res.out)))
    return paths


def main(out_dir=None):
    root = out_dir or os.path.join(HERE, "..", "demo_out")
    photo_demo(root)
    example_demo(os.path.join(root, "slope"))
    site_demo(root)
    sc = monitoring_demo(root)
    report_demo(root, sc)
    return 0


if __name__ == "__main__":
    sys.exit(main())
