"""``rockphoto:pipeline`` in a real headless QGIS: rendered photos of a
two-station slope survey to adjusted coordinates."""
import json

import pytest

from rockphoto_qgis_helpers import run_algorithm


@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    from rockphoto_plugin import demo
    folder = tmp_path_factory.mktemp("pipeline")
    return demo.render_slope_set(str(folder)), folder


def test_pipeline_algorithm_adjusts_rendered_photos(rockphoto_provider, rendered):
    s, folder = rendered
    out = folder / "out"
    res = run_algorithm("rockphoto:pipeline", {
        "IMAGES": s["images"], "CAMERAS": s["cameras"], "BARS_LIBRARY": s["bars"],
        "OUTPUT": str(out)})
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert summary["converged"] and summary["scale_defined"]
    assert res["SIGMA0_PX"] == pytest.approx(summary["sigma0_px"])
    assert res["MATCHED"] >= 45                       # of 48 uncoded targets
    assert 0 < res["SIGMA_XYZ"] < 0.002               # metres
    for name in ("observations.csv", "points.csv", "matching.json", "scalebars.csv"):
        assert (out / name).exists()
    ecc = json.loads((out / "matching.json").read_text(encoding="utf-8"))["eccentricity"]
    assert ecc["targets"] >= 58 and 0.004 < ecc["rms_px"] < 0.02


def test_pipeline_algorithm_without_eccentricity(rockphoto_provider, rendered):
    s, folder = rendered
    out = folder / "out_plain"
    run_algorithm("rockphoto:pipeline", {
        "IMAGES": s["images"], "CAMERAS": s["cameras"], "BARS_LIBRARY": s["bars"],
        "ECCENTRICITY": False, "OUTPUT": str(out)})
    assert json.loads((out / "matching.json").read_text(encoding="utf-8"))["eccentricity"] is None
    assert "ecc_col_px" not in (out / "observations.csv").read_text(encoding="utf-8")


def test_pipeline_algorithm_bad_cameras_file_names_it(rockphoto_provider, rendered, tmp_path):
    from qgis.core import QgsProcessingException
    s, _ = rendered
    bad = tmp_path / "cams.csv"
    bad.write_text("camera,width_px\nx,12\n", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="cams.csv"):
        run_algorithm("rockphoto:pipeline", {"IMAGES": s["images"], "CAMERAS": str(bad),
                                             "OUTPUT": str(tmp_path / "o")})


def test_pipeline_algorithm_unknown_code_family_is_refused(rockphoto_provider, rendered,
                                                           tmp_path):
    from qgis.core import QgsProcessingException
    s, _ = rendered
    with pytest.raises(QgsProcessingException, match="ring99"):
        run_algorithm("rockphoto:pipeline", {"IMAGES": s["images"], "CAMERAS": s["cameras"],
                                             "CODES": "ring99", "OUTPUT": str(tmp_path / "o")})
    with pytest.raises(QgsProcessingException, match="same 14-sector ring"):
        run_algorithm("rockphoto:pipeline", {"IMAGES": s["images"], "CAMERAS": s["cameras"],
                                             "CODES": "ring14,mmvii14",
                                             "OUTPUT": str(tmp_path / "o")})


def test_detect_algorithm_reads_mmvii14(rockphoto_provider, tmp_path):
    """rockphoto:detect with CODES mmvii14: MMVII's ids, a rotation-symmetric
    code (1) among them."""
    import csv

    import cv2

    from rockphoto_plugin.core import render
    from rockphoto_plugin.core.camera_model import Camera
    from rockphoto_plugin.core.targets import ringcodes

    camera = Camera("sim", 800, 600, 0.01, [8.0, 0.05, -0.03, 2e-3, 0, 0, 1e-4, 0, 0, 0])
    coded = [("mmvii14", ringcodes.code_of_id("mmvii14", i), i) for i in (1, 49, 300)]
    scene = render.flat_panel_scene(4, 3, 0.12, 0.012, coded=coded)
    img, _ = render.render_photo(scene, camera, render.look_at((0.1, 0, 1.1), (0, 0, 0)))
    cv2.imwrite(str(tmp_path / "p.png"), img)
    out = tmp_path / "obs.csv"
    res = run_algorithm("rockphoto:detect", {"IMAGES": str(tmp_path / "p.png"),
                                             "CODES": "mmvii14", "OUTPUT": str(out)})
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert {r["target"] for r in rows if r["kind"] == "mmvii14"} == \
        {"mmvii14_1", "mmvii14_49", "mmvii14_300"}
    assert res["CODED"] == 3 and res["OBSERVATIONS"] == 12
