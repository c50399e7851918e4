"""QGIS's postgres provider loads a PostGIS site's layers (issue 19) with their
CRS, Z and default styles from public.layer_styles (the same expectations as
the GeoPackage's layers in test_map_layers)."""
import pytest

from tests.core.test_postgis_layers import built, scenario, write_site_layers  # noqa: F401


@pytest.mark.qgis
def test_qgis_loads_postgis_layers_styled(pg_cluster, pg_database, built):  # noqa: F811
    from qgis.core import QgsDataSourceUri, QgsVectorLayer, QgsWkbTypes
    from qgis.PyQt.QtCore import QVariant

    write_site_layers(pg_cluster.url(pg_database, "north"), built)
    expect = {"targets": ("PointZ", "categorizedSymbol"),
              "displacements": ("LineStringZ", "RuleRenderer"),
              "strain": ("PolygonZ", "graduatedSymbol"),
              "ts_points": ("PointZ", "RuleRenderer"),
              "ts_distances": ("LineStringZ", "categorizedSymbol"),
              "face_targets": ("PointZ", "categorizedSymbol"),
              "face_displacements": ("LineStringZ", "RuleRenderer"),
              "face_strain": ("PolygonZ", "graduatedSymbol")}
    names = {lyr.name for lyr in built.layers}
    assert {"targets", "displacements", "strain", "face_targets"} <= names
    for name, (wkb, renderer) in expect.items():
        if name not in names:
            continue
        uri = QgsDataSourceUri()
        uri.setConnection(pg_cluster.socket, str(pg_cluster.port), pg_database,
                          pg_cluster.superuser, "")
        uri.setDataSource("site_north", name, "geom", "", "fid")
        layer = QgsVectorLayer(uri.uri(False), name, "postgres")
        assert layer.isValid(), name
        assert QgsWkbTypes.displayString(layer.wkbType()) == wkb, name
        assert layer.featureCount() == len(built.layer(name).features), name
        assert next(layer.getFeatures()).geometry().constGet().is3D(), name
        assert layer.renderer().type() == renderer, name      # from public.layer_styles
        if name.startswith("face_"):
            assert "face frame" in layer.crs().toWkt(), name
        else:
            assert layer.crs().authid() == "EPSG:6677", name
        if name in ("targets", "displacements", "strain"):
            assert layer.fields().field("epoch_date").type() == QVariant.DateTime
