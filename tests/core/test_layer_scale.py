"""Map layers of a survey without scale (issue 17.3): a free network with no
scale bar or control point has lengths in an arbitrary unit.  Its layers say
so where a reader of the GeoPackage sees it (the description in
gpkg_contents, the default style's layer notes, aliases without a unit,
labels without "mm"); a similarity georeferencing on total-station points
gives the map layers a scale, and then nothing is flagged."""
import sqlite3

import pytest

from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
from rockphoto_plugin.app.layer_scale import SCALE_ARBITRARY
from rockphoto_plugin.core.deformation import simulate
from rockphoto_plugin.core.deformation.epochs import read_epoch
from tests.gpkg_validation import assert_valid_gpkg


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    return simulate.site_scenario(str(tmp_path_factory.mktemp("scale") / "slope"))


def _tables(path):
    db = sqlite3.connect(path)
    try:
        desc = dict(db.execute("SELECT table_name, description FROM gpkg_contents "
                               "WHERE data_type = 'features'"))
        qml = dict(db.execute("SELECT f_table_name, styleQML FROM layer_styles"))
    finally:
        db.close()
    return desc, qml


def test_a_free_epoch_face_layers_say_scale_arbitrary(scenario, tmp_path):
    free = scenario["epochs"][1]
    assert not read_epoch(free).scale_defined
    out = str(tmp_path / "free.gpkg")
    res = export_layers(ExportLayersRequest([free], out, ellipses=True))
    desc, qml = _tables(out)
    assert set(desc) == {"face_targets", "face_ellipses"}
    for name in desc:
        assert desc[name].startswith(SCALE_ARBITRARY), desc[name]
        assert "<userNotes value=" in qml[name] and "Scale arbitrary" in qml[name]
    assert '<alias field="sX" name="sX (scale arbitrary)"' in qml["face_targets"]
    assert '<alias field="semi_major_mm" name="semi-major (scale arbitrary, ×1000)"' \
        in qml["face_ellipses"]
    assert any("has no scale" in str(w) for w in res.warnings), res.warnings
    assert_valid_gpkg(out)


def test_a_scaled_epoch_and_a_similarity_georeferencing_flag_nothing(scenario, tmp_path):
    ref = scenario["epochs"][0]
    assert read_epoch(ref).scale_defined
    out = str(tmp_path / "scaled.gpkg")
    export_layers(ExportLayersRequest([ref], out))
    desc, qml = _tables(out)
    assert desc and not any(d.startswith(SCALE_ARBITRARY) for d in desc.values())
    assert not any("userNotes" in q for q in qml.values())
    # the free epoch on total-station points by a similarity: the map's metres
    out = str(tmp_path / "georef.gpkg")
    res = export_layers(ExportLayersRequest([scenario["epochs"][1]], out, scenario["crs"],
                                            georef=scenario["ts_georef"]))
    desc, qml = _tables(out)
    assert {"targets", "face_targets", "ts_points"} <= set(desc)
    assert not any(d.startswith(SCALE_ARBITRARY) for d in desc.values()), desc
    assert not any("has no scale" in str(w) for w in res.warnings)


def test_displacement_labels_and_aliases_without_mm():
    """The displacement style (its label is "d mm" for a significant arrow)."""
    from rockphoto_plugin.app.gpkg_layers import FACE_SRS, FeatureLayer
    from rockphoto_plugin.app.layer_scale import mark_scale_arbitrary
    from rockphoto_plugin.app.map_layers import LAYER_FIELDS, load_style
    lyr = FeatureLayer("face_displacements", "LINESTRING", LAYER_FIELDS["displacements"],
                       FACE_SRS, description="arrows", style_qml=load_style("face_displacements",
                                                                            10.0))
    assert "' mm'" in lyr.style_qml
    mark_scale_arbitrary(lyr, "displacements")
    assert "' mm'" not in lyr.style_qml and 'format_number(&quot;d_mm&quot;, 1)' in lyr.style_qml
    for f in ("d_mm", "sigma_mm", "mdd_mm", "dx_m"):
        assert '<alias field="%s" name="' % f in lyr.style_qml
    assert lyr.style_qml.count("<userNotes") == 1
    mark_scale_arbitrary(lyr, "displacements")          # once is enough
    assert lyr.style_qml.count("<userNotes") == 1
    assert lyr.description.count(SCALE_ARBITRARY) == 1
