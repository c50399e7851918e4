"""Sites for tests of the core and of QGIS (a module: both test folders
import it as ``tests.site_fixtures``)."""
import os

import numpy as np

from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.site_store import Bar, Epoch, Observation, Photo, create_site
from rockphoto_plugin.app.target_names import is_auto_name
from rockphoto_plugin.core import simulate

#: the block's displacement in site_with_renumbered_targets
SHIFT = np.array([0.0, -0.025, 0.010])


def site_with_runs(path, sc):
    """A site whose two epochs hold the simulated epochs as their adjustment runs."""
    import json as _json

    from rockphoto_plugin.app.site_store import Epoch as SiteEpoch, create_site
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    names = ["2024-04", "2024-05"]
    with create_site(path, "north slope", crs="EPSG:6677") as s:
        for name, folder in zip(names, sc["epochs"]):
            ep = read_epoch(folder)
            s.add_epoch(SiteEpoch(name, ep.summary["epoch"][:10]))
            eid = s._epoch_id(name)
            with s.transaction():
                run = s._db.execute(
                    "INSERT INTO rockphoto_runs (epoch_id, created, kind, summary) VALUES "
                    "(?, '2024-01-01', 'adjust', ?)", (eid, _json.dumps(ep.summary))).lastrowid
                s._db.executemany(
                    "INSERT INTO rockphoto_result_points VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
                    "?, 1)", [(run, t, *map(float, x), c[0, 0], c[0, 1], c[0, 2], c[1, 1],
                               c[1, 2], c[2, 2]) for t, x, c in zip(ep.targets, ep.xyz, ep.cov)])
                if name == names[0]:
                    s._db.executemany(
                        "INSERT INTO rockphoto_result_photos VALUES (?, ?, ?, ?, ?, 0, 0, 0, "
                        "0.1)", [(run, "IMG_%d" % k, *map(float, p))
                                 for k, p in enumerate([[5.0, 10, 25], [25.0, 10, 25]])])
    return names


def _store_network(site, epoch, date, net):
    site.add_epoch(Epoch(epoch, date))
    for j, name in enumerate(net.image_names):
        site.add_photo(Photo(epoch, name, net.cameras[net.image_camera[j]].name))
    for o in range(net.n_obs):
        t = net.target_names[net.obs_target[o]]
        site.set_observation(Observation(epoch, net.image_names[net.obs_image[o]], t,
                                         float(net.obs_px[o, 0]), float(net.obs_px[o, 1]),
                                         float(net.obs_sigma_px[o]), "detected",
                                         "uncoded" if is_auto_name(t) else "ring12"))


def site_with_renumbered_targets(path, n_coded=10):
    """A site of two adjusted epochs of a slope with 10 coded targets and 30
    uncoded ones, numbered anew in the second epoch (shuffled U names), a
    block of 4 moved by SHIFT, one target gone and one new.  Returns
    {epoch-2 name: true reference name (None: new)}, the moved reference
    names, the gone reference name."""
    sim = simulate.slope(seed=5, n_targets=40, n_stations=4, n_scalebars=0)
    net0 = sim.network
    n = net0.n_targets
    assert n >= 36
    ref_names = ["ring12_%d" % (k + 1) for k in range(n_coded)] + \
        ["U%04d" % (k + 1) for k in range(n - n_coded)]
    net0.target_names = list(ref_names)
    pts = sim.true_points.copy()
    uncoded = np.arange(n_coded, n)
    # a block: the 4 uncoded targets nearest one of them
    centre = pts[uncoded[0]]
    block = uncoded[np.argsort(np.linalg.norm(pts[uncoded] - centre, axis=1))[:4]]
    moved = pts.copy()
    moved[block] += SHIFT
    gone = int(next(i for i in uncoded[::-1] if i not in block))
    keep = [i for i in range(n) if i != gone]
    # the new target: in the middle of the face, away from the others
    grid = np.array([[x, y, 0.0] for x in np.linspace(-20, 20, 21)
                     for y in np.linspace(-12, 12, 13)])
    far = grid[np.argmax([np.min(np.linalg.norm(pts[:, :2] - g[:2], axis=1)) for g in grid])]
    pts1 = np.vstack([moved[keep], far])
    truth = [ref_names[i] for i in keep] + [None]
    rng = np.random.default_rng(11)
    n_auto = len(pts1) - n_coded
    shuffled = ["U%04d" % (k + 1) for k in rng.permutation(n_auto)]
    names1 = ref_names[:n_coded] + shuffled
    net1, used = simulate.observe(net0.cameras, net0.image_camera, sim.true_eo, pts1, 0.1,
                                  np.random.default_rng(9), image_names=net0.image_names,
                                  target_names=names1)
    assert len(used) == len(pts1)
    with create_site(path, "slope") as site:
        site.put_camera(net0.cameras[0])
        _store_network(site, "2026-09", "2026-09-01", net0)
        _store_network(site, "2026-10", "2026-10-01", net1)
        length = float(np.linalg.norm(pts[0] - pts[1]))
        site.add_scalebar(Bar(ref_names[0], ref_names[1], length, 0.0005))
    for e in ("2026-09", "2026-10"):
        adjust_epoch(AdjustEpochRequest(path, e, calib="none"))
    return (dict(zip(names1, truth)), [ref_names[i] for i in block], ref_names[gone])


def exported_scenario(folder, **options):
    """The simulated two-epoch slope (``simulate.site_scenario``) exported with
    its total-station files into ``folder/site.gpkg``: (scenario, gpkg path,
    ExportLayersResult); ``options`` go to the ExportLayersRequest."""
    from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
    from rockphoto_plugin.core.deformation import simulate as deformation_simulate
    sc = deformation_simulate.site_scenario(str(folder))
    out = os.path.join(str(folder), "site.gpkg")
    res = export_layers(ExportLayersRequest(sc["epochs"], out, sc["crs"], sc["compare"],
                                            sc["ts_georef"], sc["ts_check"], **options))
    return sc, out, res
