"""The monitoring layers written into a PostGIS site (issue 19): tables in the
site's schema, in the site CRS with Z, a GiST index, the default styles in
public.layer_styles; rewriting replaces them."""
import pytest

from tests.site_fixtures import exported_scenario


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    return exported_scenario(tmp_path_factory.mktemp("georef"), ellipses=True)


@pytest.fixture(scope="module")
def built(scenario):
    from rockphoto_plugin.app.export_job import read_compare_folder, srs_of
    from rockphoto_plugin.app.map_layers import LayerInputs, build_layers
    from rockphoto_plugin.core.crs import crs_info
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    from rockphoto_plugin.core.deformation.tsfile import read_ts_points
    sc, _out, _res = scenario
    eps = [read_epoch(p) for p in sc["epochs"]]
    return build_layers(LayerInputs(eps, read_compare_folder(sc["compare"]),
                                    georef=read_ts_points(sc["ts_georef"])),
                        srs_of(crs_info("EPSG:6677")))


def write_site_layers(url, build):
    from rockphoto_plugin.app.site_store import create_site
    with create_site(url, "s", crs="EPSG:6677") as s:
        s.write_map_layers(build.layers)
        s.write_map_layers(build.layers)        # replaced, not doubled


def test_layers_in_postgis_with_crs_z_index_and_styles(pg_cluster, pg_database, built):
    write_site_layers(pg_cluster.url(pg_database, "north"), built)
    cur = pg_cluster.connect(pg_database).cursor()
    cur.execute("SELECT f_table_name, type, srid, coord_dimension FROM geometry_columns "
                "WHERE f_table_schema = 'site_north' ORDER BY 1")
    got = {r[0]: r[1:] for r in cur.fetchall()}
    assert got["targets"] == ("POINT", 6677, 3)
    assert got["displacements"] == ("LINESTRING", 6677, 3)
    assert got["strain"][0] == "POLYGON"
    targets = built.layer("targets")
    cur.execute("SELECT count(*), min(ST_Z(geom)), max(ST_Z(geom)) FROM site_north.targets")
    n, zmin, zmax = cur.fetchone()
    zs = [float(g[2]) for g, _a in targets.features]
    assert n == len(targets.features) and zmin == pytest.approx(min(zs))
    assert zmax == pytest.approx(max(zs))
    cur.execute("SELECT indexdef FROM pg_indexes WHERE schemaname = 'site_north' AND "
                "tablename = 'targets'")
    assert any("USING gist (geom)" in r[0] for r in cur.fetchall())
    cur.execute("SELECT f_table_name, count(*) FROM public.layer_styles WHERE "
                "f_table_schema = 'site_north' AND useasdefault GROUP BY 1")
    styles = dict(cur.fetchall())
    assert styles["targets"] == 1 and styles["displacements"] == 1
    face = [lyr for lyr in built.layers if lyr.srs.organization != "EPSG"]
    for lyr in face:
        cur.execute("SELECT srid FROM geometry_columns WHERE f_table_schema = 'site_north' AND "
                    "f_table_name = %s", (lyr.name,))
        assert cur.fetchone()[0] == lyr.srs.srs_id


def test_cli_export_into_a_database_site(pg_cluster, pg_database, scenario, tmp_path, capsys,
                                         monkeypatch):
    """``export --out postgresql://…?site=KEY``: the site is made (or opened) and
    its layers written; the report goes to the current folder."""
    from rockphoto_plugin.cli import main
    sc, _out, _res = scenario
    monkeypatch.chdir(tmp_path)
    url = pg_cluster.url(pg_database, "east")
    args = ["export", "--epochs"] + sc["epochs"] + ["--compare", sc["compare"], "--georef",
                                                   sc["ts_georef"], "--crs", "EPSG:6677",
                                                   "--out", url]
    assert main(args) == 0
    assert main(args) == 0                      # opened the second time, layers replaced
    assert "layers written to postgresql://" in capsys.readouterr().out
    assert (tmp_path / "georef.json").is_file()
    cur = pg_cluster.connect(pg_database).cursor()
    cur.execute("SELECT count(*) FROM site_east.targets")
    assert cur.fetchone()[0] > 0
    cur.execute("SELECT value FROM site_east.rockphoto_site WHERE key = 'crs'")
    assert cur.fetchone()[0] == "EPSG:6677"


def test_layers_without_scale_say_so_in_postgis(pg_cluster, pg_database, scenario):
    """A free epoch's face layers (issue 17.3): the table comment and the
    default style's notes and aliases say "scale arbitrary", as in a GeoPackage."""
    from rockphoto_plugin.app.layer_scale import SCALE_ARBITRARY
    from rockphoto_plugin.app.map_layers import LayerInputs, build_layers
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    sc, _out, _res = scenario
    free = read_epoch(sc["epochs"][1])
    assert not free.scale_defined
    build = build_layers(LayerInputs([free]), None)
    write_site_layers(pg_cluster.url(pg_database, "free"), build)
    cur = pg_cluster.connect(pg_database).cursor()
    cur.execute("SELECT obj_description('site_free.face_targets'::regclass)")
    assert cur.fetchone()[0].startswith(SCALE_ARBITRARY)
    cur.execute("SELECT styleqml FROM public.layer_styles WHERE f_table_schema = 'site_free' "
                "AND f_table_name = 'face_targets' AND useasdefault")
    qml = cur.fetchone()[0]
    assert "<userNotes value=" in qml and 'name="sX (scale arbitrary)"' in qml
