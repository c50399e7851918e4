"""A rockphoto site file is a GeoPackage that QGIS itself opens (issue 9)."""
import os

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")


def test_qgis_opens_every_site_table(qgis_app, tmp_path):
    from qgis.core import QgsVectorLayer

    from rockphoto_plugin.app.site_store import create_site, import_project_files

    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
    with create_site(tmp_path / "計測_結果.gpkg", "slope") as site:
        import_project_files(site, "2026-10", *files)
        path = site.path
    obs = QgsVectorLayer("%s|layername=rockphoto_observations" % path, "obs", "ogr")
    assert obs.isValid()
    assert obs.featureCount() == 819
    names = {f.name() for f in obs.fields()}
    assert {"target", "col_px", "row_px", "source"} <= names
    photos = QgsVectorLayer("%s|layername=rockphoto_photos" % path, "photos", "ogr")
    assert photos.isValid() and photos.featureCount() == 15


def test_qgis_loads_every_layer_of_a_site_with_map_layers_and_its_rtree(qgis_app, tmp_path):
    """A site after compare + map layers, migrated from schema 1: QGIS's OGR
    provider loads every table, attribute or feature, each feature layer has
    its spatial index, and an edit made in QGIS keeps the index and the file
    valid."""
    import sqlite3

    from qgis.core import QgsFeature, QgsFeatureSource, QgsGeometry, QgsVectorLayer

    from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs
    from rockphoto_plugin.app.export_job import SiteLayersRequest, site_layers
    from rockphoto_plugin.app.site_store import open_site
    from tests.core.test_gpkg_valid import _as_schema_1
    from tests.gpkg_validation import assert_valid_gpkg
    from tests.site_fixtures import exported_scenario, site_with_runs

    sc, _out, _res = exported_scenario(tmp_path / "sc")
    path = str(tmp_path / "site.gpkg")
    names = site_with_runs(path, sc)
    cmp = compare_epochs(CompareEpochsRequest(path, names[0], [names[1]]))
    site_layers(SiteLayersRequest(path, names, cmp.report, georef=sc["ts_georef"]))
    _as_schema_1(path)
    open_site(path).close()                                   # migrated
    assert_valid_gpkg(path)
    db = sqlite3.connect(path)
    tables = dict(db.execute("SELECT table_name, data_type FROM gpkg_contents"))
    counts = {t: db.execute('SELECT count(*) FROM "%s"' % t).fetchone()[0] for t in tables}
    db.close()
    assert tables["rockphoto_cameras"] == "attributes" and tables["targets"] == "features"
    for table, kind in tables.items():
        layer = QgsVectorLayer("%s|layername=%s" % (path, table), table, "ogr")
        assert layer.isValid(), table
        assert layer.featureCount() == counts[table], table
        if kind == "features":
            assert layer.hasSpatialIndex() == QgsFeatureSource.SpatialIndexPresent, table
    site = QgsVectorLayer("%s|layername=rockphoto_site" % path, "site", "ogr")
    assert {f["key"]: f["value"] for f in site.getFeatures()}["name"] == "north slope"
    targets = QgsVectorLayer("%s|layername=targets" % path, "targets", "ogr")
    feat = QgsFeature(targets.fields())
    feat.setGeometry(QgsGeometry(next(targets.getFeatures()).geometry()))
    assert targets.startEditing()
    assert targets.addFeature(feat)
    assert targets.commitChanges(), targets.commitErrors()
    del targets, site
    db = sqlite3.connect(path)
    assert db.execute("SELECT count(*) FROM rtree_targets_geom").fetchone()[0] == \
        counts["targets"] + 1
    db.close()
    assert_valid_gpkg(path)
