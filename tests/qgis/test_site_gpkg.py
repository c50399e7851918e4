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
