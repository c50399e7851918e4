"""Every GeoPackage rockphoto writes passes GDAL's validator (issue 16.4):
a new site, a site with an adjustment and control, a site of the old schema
(migrated forward, its data kept), and the exported map with its R-tree
spatial indexes (the export and a site after compare + layers are checked
in test_export_layers.py)."""
import os
import sqlite3

import numpy as np
import pytest

from rockphoto_plugin.app.gpkg_layers import define_geometry_functions, layer_names
from rockphoto_plugin.app.site_store import (ControlPoint, SiteError, create_site,
                                             import_project_files, open_site)
from rockphoto_plugin.core.adjustment import adjust
from tests.gpkg_validation import assert_valid_gpkg, gpkg_problems
from tests.site_fixtures import exported_scenario

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
BARS = os.path.join(EXAMPLE, "scalebars.csv")

#: the three tables as schema 1 made them (TEXT primary keys)
SCHEMA_1 = {
    "rockphoto_site": "CREATE TABLE rockphoto_site (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
    "rockphoto_cameras": """CREATE TABLE rockphoto_cameras (
        name TEXT PRIMARY KEY, width_px INTEGER NOT NULL CHECK (width_px > 0),
        height_px INTEGER NOT NULL CHECK (height_px > 0),
        pixel_size_mm REAL NOT NULL CHECK (pixel_size_mm > 0),
        c_mm REAL NOT NULL CHECK (c_mm > 0), xp_mm REAL NOT NULL DEFAULT 0,
        yp_mm REAL NOT NULL DEFAULT 0, k1 REAL NOT NULL DEFAULT 0, k2 REAL NOT NULL DEFAULT 0,
        k3 REAL NOT NULL DEFAULT 0, p1 REAL NOT NULL DEFAULT 0, p2 REAL NOT NULL DEFAULT 0,
        b1 REAL NOT NULL DEFAULT 0, b2 REAL NOT NULL DEFAULT 0,
        make TEXT NOT NULL DEFAULT '', model TEXT NOT NULL DEFAULT '',
        lens TEXT NOT NULL DEFAULT '')""",
    "rockphoto_control": """CREATE TABLE rockphoto_control (
        target TEXT PRIMARY KEY, x REAL NOT NULL, y REAL NOT NULL, z REAL NOT NULL,
        sx REAL NOT NULL DEFAULT 0 CHECK (sx >= 0), sy REAL NOT NULL DEFAULT 0 CHECK (sy >= 0),
        sz REAL NOT NULL DEFAULT 0 CHECK (sz >= 0))""",
}


def _site_with_data(path):
    with create_site(path, "法面 A", crs="EPSG:6677") as s:
        import_project_files(s, "2026-10", *FILES, scalebars=BARS)
        s.save_adjustment("2026-10", adjust(s.network("2026-10")))
        s.put_control(ControlPoint("T0001", (1.0, 2.0, 3.0), (0.001, 0.001, 0.002)))
        s.put_control(ControlPoint("T0002", (4.0, 5.0, 6.0)))
    return path


def _as_schema_1(path):
    """Rewrite a site's three keyed tables as schema 1 had them (data kept)."""
    db = sqlite3.connect(path, isolation_level=None)
    db.execute("PRAGMA foreign_keys = OFF")
    db.execute("BEGIN")
    for table, ddl in SCHEMA_1.items():
        db.execute(ddl.replace(table, table + "_v1", 1))
        cols = [r[1] for r in db.execute("PRAGMA table_info(%s_v1)" % table)]
        db.execute("INSERT INTO %s_v1 SELECT %s FROM %s" % (table, ", ".join(cols), table))
        db.execute("DROP TABLE %s" % table)
        db.execute("ALTER TABLE %s_v1 RENAME TO %s" % (table, table))
    db.execute("UPDATE rockphoto_site SET value = '1' WHERE key = 'schema_version'")
    db.execute("COMMIT")
    db.close()


def _contents(s):
    return (s.info(), [(c.name, c.width_px, list(c.params)) for c in s.cameras()],
            {k: {f: v for f, v in d.items() if f != "serial"}    # (not in schema 1)
             for k, d in s.camera_details().items()},
            [(p.target, p.xyz, p.sigma) for p in s.control()],
            [(p.name, p.camera) for p in s.photos("2026-10")],
            [r["id"] for r in s.runs("2026-10")])


def test_new_site_passes_the_validator(tmp_path):
    path = str(tmp_path / "new.gpkg")
    create_site(path, "s").close()
    assert_valid_gpkg(path)


def test_site_with_photos_adjustment_and_control_passes(tmp_path):
    path = _site_with_data(str(tmp_path / "site.gpkg"))
    assert_valid_gpkg(path)
    with open_site(path) as s:                    # updates keep the rows' ids
        cam = s.cameras()[0]
        s.put_camera(cam, make="Nikon", model="D5600")
        s.put_control(ControlPoint("T0001", (1.5, 2.0, 3.0)))
        s.set_info("name", "法面 B")
        assert s.camera_details()[cam.name]["model"] == "D5600"
        assert s.info()["name"] == "法面 B"
        assert [p.xyz for p in s.control()][0] == (1.5, 2.0, 3.0)
    assert_valid_gpkg(path)


def test_site_of_schema_1_is_migrated_with_its_data(tmp_path):
    path = _site_with_data(str(tmp_path / "old.gpkg"))
    with open_site(path) as s:
        before = _contents(s)
    _as_schema_1(path)
    errors, _ = gpkg_problems(path)
    assert sum("Req 119" in e for e in errors) == 3         # what the old schema fails
    with open_site(path) as s:
        after = _contents(s)
        assert s.info()["schema_version"] == "2"
        s.put_camera(s.cameras()[0], lens="18-55mm")        # still writable
    assert after[1:] == before[1:]
    assert {k: v for k, v in after[0].items() if k != "schema_version"} == \
        {k: v for k, v in before[0].items() if k != "schema_version"}
    assert_valid_gpkg(path)
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA foreign_key_check").fetchall() == []
    db.close()


def test_a_site_of_a_newer_schema_is_refused(tmp_path):
    path = str(tmp_path / "new.gpkg")
    with create_site(path, "s") as s:
        s.set_info("schema_version", "99")
    with pytest.raises(SiteError, match="newer rockphoto"):
        open_site(path)


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    return exported_scenario(tmp_path_factory.mktemp("gpkg"), ellipses=True)[1]


def test_exported_map_passes_with_an_rtree_per_layer(exported):
    assert_valid_gpkg(exported)
    names = layer_names(exported)
    db = sqlite3.connect(exported)
    ext = {r[0] for r in db.execute("SELECT table_name FROM gpkg_extensions WHERE "
                                    "extension_name = 'gpkg_rtree_index' AND column_name = "
                                    "'geom' AND scope = 'write-only'")}
    assert ext == set(names)
    define_geometry_functions(db)
    for name in names:
        n = db.execute('SELECT count(*) FROM "%s"' % name).fetchone()[0]
        rt = db.execute('SELECT id, minx, maxx, miny, maxy FROM "rtree_%s_geom" ORDER BY id'
                        % name).fetchall()
        env = db.execute('SELECT fid, ST_MinX(geom), ST_MaxX(geom), ST_MinY(geom), '
                         'ST_MaxY(geom) FROM "%s" ORDER BY fid' % name).fetchall()
        assert len(rt) == n > 0
        # (the R-tree keeps 32-bit floats, rounded outwards)
        np.testing.assert_allclose(np.array(rt, float), np.array(env, float), rtol=1e-6)
    db.close()


def test_rtree_triggers_follow_edits(exported, tmp_path):
    path = str(tmp_path / "edit.gpkg")
    with open(exported, "rb") as src, open(path, "wb") as dst:
        dst.write(src.read())
    db = sqlite3.connect(path)
    define_geometry_functions(db)
    fid, geom = db.execute('SELECT fid, geom FROM targets LIMIT 1').fetchone()
    cur = db.execute('INSERT INTO targets (geom) VALUES (?)', (geom,))
    new = cur.lastrowid
    assert db.execute("SELECT count(*) FROM rtree_targets_geom WHERE id = ?",
                      (new,)).fetchone()[0] == 1
    db.execute("DELETE FROM targets WHERE fid = ?", (fid,))
    assert db.execute("SELECT count(*) FROM rtree_targets_geom WHERE id = ?",
                      (fid,)).fetchone()[0] == 0
    db.commit()
    db.close()
    assert_valid_gpkg(path)


def test_gdal_uses_the_spatial_index(exported):
    ogr = pytest.importorskip("osgeo.ogr")
    ds = ogr.Open(exported)
    for name in layer_names(exported):
        lyr = ds.GetLayerByName(name)
        assert lyr.TestCapability(ogr.OLCFastSpatialFilter), name
        x0, x1, y0, y1 = lyr.GetExtent()
        lyr.SetSpatialFilterRect(x0 - 1, y0 - 1, x1 + 1, y1 + 1)
        assert lyr.GetFeatureCount() == ds.GetLayerByName(name).GetFeatureCount()
    ds = None


def test_a_read_only_site_of_schema_1_opens_as_it_is(tmp_path, monkeypatch):
    path = _site_with_data(str(tmp_path / "ro.gpkg"))
    with open_site(path) as s:
        before = _contents(s)
    _as_schema_1(path)
    connect = sqlite3.connect
    monkeypatch.setattr(sqlite3, "connect", lambda p, **kw: connect(
        "file:%s?mode=ro" % p, uri=True, **kw))
    with open_site(path) as s:                    # not migrated, read the same
        assert s.info()["schema_version"] == "1"
        assert _contents(s)[1:] == before[1:]
