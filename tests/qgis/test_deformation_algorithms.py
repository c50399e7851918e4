"""rockphoto:compare, :forecast, :tscheck and :detect in a real, headless QGIS.

Synthetic epochs come from ``rockphoto_plugin.core.deformation.simulate``: a block of
four targets (T01, T02, T09, T10) moves 0.6 mm/day down and out of the face, and the
would-be reference point T20 is shifted 30 mm from epoch 1 on.
"""
import json
import os

import numpy as np
import pytest
from rockphoto_qgis_helpers import run_algorithm

from test_qgis_process import QGIS_PROCESS, qgis_process_env, run  # noqa: F401

BLOCK = ["T01", "T02", "T09", "T10"]


@pytest.fixture
def epoch_folders(tmp_path):
    from rockphoto_plugin.core.deformation import simulate

    epochs, _truth = simulate.scenario(
        seed=1, days=(0, 15, 30), block=BLOCK, block_velocity=(0, -6e-4, 6e-4),
        moved_ref="T20", moved_ref_shift=(0.03, 0, 0))
    return simulate.write_scenario(tmp_path / "epochs", epochs)


def write_series(path, accelerating=True):
    """Dated series: accelerating towards failure near day 100 (2024-04-10), or
    decelerating (square root of time)."""
    t = np.arange(0, 91, 3.0)
    if accelerating:
        d = np.where(t < 40, t / 6e3, 40 / 6e3 + (np.log(60) - np.log(100 - t)) / 100)
    else:
        d = np.sqrt(t) / 1e3
    lines = ["%s,%.6f" % ((np.datetime64("2024-01-01") + np.timedelta64(int(x), "D"))
                          .astype(str), y) for x, y in zip(t, d)]
    path.write_text("time,displacement_m\n" + "\n".join(lines) + "\n", encoding="utf-8")
    return str(path)


def test_algorithms_registered(rockphoto_provider):
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    compare = registry.algorithmById("rockphoto:compare")
    assert [p.name() for p in compare.parameterDefinitions()][:5] == [
        "REFERENCE", "EPOCHS", "STABLE", "RULES", "ALPHA"]
    assert compare.parameterDefinition("REFERENCE").behavior() == \
        compare.parameterDefinition("REFERENCE").Folder
    assert compare.parameterDefinition("STABLE").defaultValue() == "auto"
    assert compare.parameterDefinition("RULES").flags() & \
        compare.parameterDefinition("RULES").FlagOptional
    assert "ALERT_LEVEL" in [o.name() for o in compare.outputDefinitions()]
    familywise = compare.parameterDefinition("FAMILYWISE")
    assert familywise.options()[familywise.defaultValue()].lower().startswith("holm")
    forecast = registry.algorithmById("rockphoto:forecast")
    assert {"ACCELERATING", "FAILURE_TIME", "LOWER", "UPPER"} <= {
        o.name() for o in forecast.outputDefinitions()}
    tscheck = registry.algorithmById("rockphoto:tscheck")
    assert [p.name() for p in tscheck.parameterDefinitions()][:3] == ["POINTS", "TS", "PAIRS"]
    for alg in (compare, forecast, tscheck):
        assert alg.shortHelpString() and alg.group()


def test_compare_flags_moved_block_and_writes_layer(rockphoto_provider, epoch_folders,
                                                    tmp_path):
    from qgis.core import QgsVectorLayer

    out_dir = tmp_path / "out"
    layer_path = str(tmp_path / "displacements.gpkg")
    result = run_algorithm("rockphoto:compare", {
        "REFERENCE": epoch_folders[0],
        # one folder per line and ';' both separate epochs
        "EPOCHS": epoch_folders[1] + "\n" + " ; " + epoch_folders[2],
        "STABLE": "auto", "ALPHA": 0.05, "OUTPUT": str(out_dir),
        "DISPLACEMENT_LAYER": layer_path,
    })
    for name in ("displacements.csv", "alignment.json", "strain.csv", "alerts.json",
                 "velocity.csv"):
        assert (out_dir / name).is_file(), name
    assert result["DISPLACEMENTS"] == str(out_dir / "displacements.csv")
    alerts = json.loads((out_dir / "alerts.json").read_text(encoding="utf-8"))
    assert result["ALERT_LEVEL"] == alerts["overall"]["level"]
    assert result["ALERT_LEVEL"] in ("II", "III", "IV")
    assert result["LATEST_EPOCH"] == alerts["epoch"]
    assert alerts["targets"]["T01"]["level"] != "I"
    alignment = json.loads((out_dir / "alignment.json").read_text(encoding="utf-8"))
    assert all("T20" in [r["target"] for r in e["rejected_unstable"]]
               for e in alignment["epochs"])

    layer = QgsVectorLayer(result["DISPLACEMENT_LAYER"], "d", "ogr")
    assert layer.isValid()
    latest = [f for f in layer.getFeatures() if f["epoch"] == result["LATEST_EPOCH"]]
    assert len(latest) == 40
    by_target = {f["target"]: f for f in latest}
    for target in BLOCK:
        assert by_target[target]["significant"], target
        # 30 days x 0.6 mm/day down (-Y) and out of the face (+Z)
        assert by_target[target]["dY_mm"] == pytest.approx(-18.0, abs=5.0)
        assert by_target[target]["dZ_mm"] == pytest.approx(18.0, abs=8.0)
    assert result["SIGNIFICANT"] == sum(1 for f in latest if f["significant"])
    assert not by_target["T05"]["significant"]
    # geometry: X, Y of the reference epoch (face view)
    point = by_target["T01"].geometry().asPoint()
    assert (point.x(), point.y()) == pytest.approx((by_target["T01"]["X"],
                                                     by_target["T01"]["Y"]))


def test_compare_named_stable_points_and_rules_file(rockphoto_provider, epoch_folders,
                                                    tmp_path):
    from rockphoto_plugin.core.deformation import rules

    rule_file = tmp_path / "rules.json"
    data = rules.default_rules()
    data["rules"] = [{"name": "any-2mm", "level": "III",
                      "all": [{"quantity": "displacement", "window_days": 30,
                               "threshold": 2.0}]}]
    rule_file.write_text(json.dumps(data), encoding="utf-8")
    stable = ",".join("T%02d" % i for i in (21, 22, 23, 24, 25, 26, 27, 28))
    result = run_algorithm("rockphoto:compare", {
        "REFERENCE": epoch_folders[0], "EPOCHS": epoch_folders[2], "STABLE": stable,
        "RULES": str(rule_file), "OUTPUT": str(tmp_path / "out")})
    assert result["ALERT_LEVEL"] == "III"
    assert result["VELOCITY"] is not None and os.path.isfile(result["VELOCITY"])


def test_compare_bad_input_names_the_file(rockphoto_provider, epoch_folders, tmp_path):
    from qgis.core import QgsProcessingException

    cov = os.path.join(epoch_folders[2], "points_cov.csv")
    os.remove(cov)
    with pytest.raises(QgsProcessingException, match="points_cov.csv") as info:
        run_algorithm("rockphoto:compare", {
            "REFERENCE": epoch_folders[0], "EPOCHS": ";".join(epoch_folders[1:]),
            "OUTPUT": str(tmp_path / "out")})
    assert epoch_folders[2] in str(info.value)
    with pytest.raises(QgsProcessingException, match="out of order"):
        run_algorithm("rockphoto:compare", {
            "REFERENCE": epoch_folders[1], "EPOCHS": epoch_folders[0],
            "OUTPUT": str(tmp_path / "out2")})
    bad_rules = tmp_path / "bad_rules.json"
    bad_rules.write_text("{not json", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="bad_rules.json"):
        run_algorithm("rockphoto:compare", {
            "REFERENCE": epoch_folders[0], "EPOCHS": epoch_folders[1],
            "RULES": str(bad_rules), "OUTPUT": str(tmp_path / "out3")})


def test_forecast_outputs_and_refusal(rockphoto_provider, tmp_path):
    out = tmp_path / "f" / "forecast.json"
    result = run_algorithm("rockphoto:forecast", {
        "SERIES": write_series(tmp_path / "series.csv"), "BOOTSTRAP": 100,
        "OUTPUT": str(out)})
    data = json.loads(out.read_text(encoding="utf-8"))
    assert result["OUTPUT"] == str(out)
    assert result["ACCELERATING"] is True
    assert result["FAILURE_TIME"] == data["failure_time"]
    assert result["FAILURE_TIME"].startswith("2024-04-1")
    assert result["LOWER"] == data["lower"]
    assert result["UPPER"] == data["upper"]

    result = run_algorithm("rockphoto:forecast", {
        "SERIES": write_series(tmp_path / "linear.csv", accelerating=False),
        "BOOTSTRAP": 50, "OUTPUT": str(tmp_path / "linear.json")})
    assert result["ACCELERATING"] is False
    assert result["FAILURE_TIME"] is None
    assert result["REASON"]


def test_forecast_bad_series_names_the_file(rockphoto_provider, tmp_path):
    from qgis.core import QgsProcessingException

    series = tmp_path / "disordered.csv"
    series.write_text("time,displacement_m\n0,0\n2,0.001\n1,0.002\n", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="disordered.csv:4.*out of order"):
        run_algorithm("rockphoto:forecast", {"SERIES": str(series),
                                             "OUTPUT": str(tmp_path / "f.json")})


def test_tscheck_writes_report(rockphoto_provider, tmp_path):
    from qgis.core import QgsProcessingException

    from rockphoto_plugin.core.deformation import simulate
    from rockphoto_plugin.core.deformation.epochs import write_epoch

    epochs, _ = simulate.scenario(seed=2, days=(0,))
    epoch = epochs[0]
    write_epoch(str(tmp_path / "e"), epoch)
    ts = tmp_path / "ts.csv"
    ts.write_text("target,X,Y,Z\n" + "".join(
        "%s,%.4f,%.4f,%.4f\n" % (n, *x) for n, x in zip(epoch.targets[:6], epoch.xyz[:6])),
        encoding="utf-8")
    points = str(tmp_path / "e" / "points.csv")
    out_dir = tmp_path / "tso"
    result = run_algorithm("rockphoto:tscheck", {"POINTS": points, "TS": str(ts),
                                                 "OUTPUT": str(out_dir)})
    report = json.loads((out_dir / "tscheck.json").read_text(encoding="utf-8"))
    assert result["PAIR_COUNT"] == 15 == report["distances"]["pairs"]
    assert result["RMS_MM"] == pytest.approx(report["distances"]["rms_mm"])
    assert result["SIMILARITY_RMS_MM"] == pytest.approx(report["similarity"]["rms_mm"])
    assert result["DISTANCES"] == str(out_dir / "distances.csv")
    assert os.path.isfile(result["RESIDUALS"])

    with pytest.raises(QgsProcessingException, match="total-station"):
        run_algorithm("rockphoto:tscheck", {"POINTS": points, "OUTPUT": str(out_dir)})
    ts.write_text("target,X,Y\nT01,1,2\n", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="ts.csv:1: field 'H'"):
        run_algorithm("rockphoto:tscheck", {"POINTS": points, "TS": str(ts),
                                            "OUTPUT": str(out_dir)})


@pytest.mark.skipif(not os.path.exists(QGIS_PROCESS), reason="qgis_process.bin not installed")
def test_forecast_through_qgis_process(qgis_process_env, tmp_path):  # noqa: F811
    out = tmp_path / "forecast.json"
    result = run(qgis_process_env, "run", "rockphoto:forecast", "--json", "--",
                 "SERIES=" + write_series(tmp_path / "series.csv"), "BOOTSTRAP=100",
                 "OUTPUT=" + str(out))
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    payload = json.loads(result.stdout[result.stdout.index("{"):])
    assert payload["results"]["ACCELERATING"] is True
    assert payload["results"]["FAILURE_TIME"].startswith("2024-04-1")
    assert out.is_file()


def test_detect_writes_observations(rockphoto_provider, tmp_path):
    """rockphoto:detect (issue 3) over two rendered photos of a flat target panel."""
    import csv

    import cv2
    from qgis.core import QgsProcessingException

    from rockphoto_plugin.core import render
    from rockphoto_plugin.core.camera_model import Camera
    from rockphoto_plugin.core.targets import ringcodes

    camera = Camera("sim", 800, 600, 0.01, [8.0, 0.05, -0.03, 2e-3, 0, 0, 1e-4, 0, 0, 0])
    coded = [("ring12", ringcodes.code_of_id(12, 5), 5),
             ("ring12", ringcodes.code_of_id(12, 40), 40)]
    scene = render.flat_panel_scene(5, 4, 0.1, 0.012, coded=coded)
    (tmp_path / "photos").mkdir()
    for k, pos in enumerate([(0, 0, 1.1), (0.3, 0.1, 1.0)]):
        img, _truth = render.render_photo(scene, camera, render.look_at(pos, (0, 0, 0)),
                                          seed=k)
        cv2.imwrite(str(tmp_path / "photos" / ("p%d.png" % k)), img)
    (tmp_path / "photos" / "broken.jpg").write_bytes(b"garbage")
    images = tmp_path / "images.csv"
    images.write_text("image,camera,path\np0,c,photos/p0.png\np1,c,photos/p1.png\n"
                      "bad,c,photos/broken.jpg\n", encoding="utf-8")
    out = tmp_path / "obs" / "observations.csv"
    result = run_algorithm("rockphoto:detect", {"IMAGES": str(images), "OUTPUT": str(out)})
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert result["OBSERVATIONS"] == len(rows) == 40
    assert result["CODED"] == 4
    assert result["SKIPPED"] == 1
    assert {r["target"] for r in rows if r["kind"] == "ring12"} == {"ring12_5", "ring12_40"}

    from rockphoto_plugin.core.photos import CHANNELS
    from rockphoto_plugin.processing.detect_algorithm import CHANNELS as ALGORITHM_CHANNELS
    assert ALGORITHM_CHANNELS == list(CHANNELS)
    # a colour photo whose red band is shifted by one column: the band chosen
    # (green by default, red as CHANNEL 1) is the one measured
    grey = cv2.imread(str(tmp_path / "photos" / "p0.png"), cv2.IMREAD_GRAYSCALE)
    colour = cv2.merge([grey, grey, np.roll(grey, 1, axis=1)])
    cv2.imwrite(str(tmp_path / "photos" / "colour.png"), colour)
    cols = {}
    for channel in (0, 1):
        run_algorithm("rockphoto:detect", {"IMAGES": str(tmp_path / "photos" / "colour.png"),
                                           "CHANNEL": channel,
                                           "OUTPUT": str(out)})
        cols[channel] = sorted(float(r["col_px"]) for r in csv.DictReader(out.open()))
    assert len(cols[0]) == len(cols[1]) == 20
    assert abs(np.mean(cols[1]) - np.mean(cols[0]) - 1.0) < 0.01

    with pytest.raises(QgsProcessingException, match="ring99"):
        run_algorithm("rockphoto:detect", {"IMAGES": str(images), "CODES": "ring99",
                                           "OUTPUT": str(out)})
    # the only photo, unreadable: the error names it
    images.write_text("image,camera,path\nbad,c,photos/broken.jpg\n", encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="broken.jpg: cannot read the photo"):
        run_algorithm("rockphoto:detect", {"IMAGES": str(images), "OUTPUT": str(out)})
    images.write_text("image,camera,path\nbad,c,photos/broken.jpg\nbad2,c,photos/broken.jpg\n",
                      encoding="utf-8")
    with pytest.raises(QgsProcessingException, match="images.csv: none of the 2 photos"):
        run_algorithm("rockphoto:detect", {"IMAGES": str(images), "OUTPUT": str(out)})


def test_japanese_names_of_new_algorithms():
    from qgis.PyQt.QtCore import QTranslator

    from rockphoto_plugin.translation import translation_file

    translator = QTranslator()
    assert translator.load(translation_file("ja_JP")), "run make setup (lrelease)"
    assert translator.translate("CompareAlgorithm", "Deformation") == "変状解析"
    assert translator.translate("ForecastAlgorithm", "Failure time") == "崩壊予測時刻"
    assert translator.translate("TsCheckAlgorithm", "Check against total station") == \
        "トータルステーションとの照合"
    assert translator.translate("DetectAlgorithm", "Detect targets in photos") == \
        "写真からターゲットを検出"
