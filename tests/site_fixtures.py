"""Sites for tests of the core and of QGIS (a module: both test folders
import it as ``tests.site_fixtures``)."""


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
