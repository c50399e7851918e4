"""The Processing algorithms run the real engine (rockphoto_plugin.core.jobs).

These tests need the lead's ``rockphoto_plugin.core.jobs``; they import it inside
the test so the rest of the QGIS suite runs without it.
"""
import json

import pytest

from rockphoto_qgis_helpers import max_distance_error, read_points_csv, write_synthetic_network


def run_algorithm(algorithm_id, parameters):
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback, QgsProject

    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    return processing.run(algorithm_id, parameters, context=context,
                          feedback=QgsProcessingFeedback())


def adjust_parameters(paths, out_dir, **extra):
    params = {
        "CAMERAS": paths["cameras"],
        "IMAGES": paths["images"],
        "OBSERVATIONS": paths["observations"],
        "SCALEBARS": paths["scalebars"],
        "DATUM": 0,  # inner-points
        "CALIB": "none",
        "SIGMA_PX": 0.1,
        "OUTPUT": str(out_dir),
    }
    params.update(extra)
    return params


def test_adjust_writes_outputs_and_returns_numbers(rockphoto_provider, tmp_path):
    import rockphoto_plugin.core.jobs  # noqa: F401  (fails clearly until the engine lands)

    paths, truth = write_synthetic_network(tmp_path / "in")
    out_dir = tmp_path / "out"
    result = run_algorithm("rockphoto:adjust", adjust_parameters(paths, out_dir))

    assert result["OUTPUT"] == str(out_dir)
    for name in ("points.csv", "points_cov.csv", "cameras.csv", "images.csv",
                 "residuals.csv", "summary.json"):
        assert (out_dir / name).is_file(), name
    assert result["POINTS"] == str(out_dir / "points.csv")
    summary = json.loads((out_dir / "summary.json").read_text(encoding="utf-8"))
    assert summary["converged"] is True
    assert result["SIGMA0"] == pytest.approx(summary["sigma0"])
    assert result["RMS_PX"] == pytest.approx(summary["rms_px"])
    assert result["RMS_PX"] < 0.5
    # 0.05 px noise at ~1:600 scale: distances good to well below a millimetre
    assert max_distance_error(read_points_csv(out_dir / "points.csv"), truth) < 0.002


def test_adjust_can_load_points_layer(rockphoto_provider, tmp_path):
    import rockphoto_plugin.core.jobs  # noqa: F401
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback, QgsProject

    import processing

    paths, truth = write_synthetic_network(tmp_path / "in")
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    processing.run("rockphoto:adjust",
                   adjust_parameters(paths, tmp_path / "out", LOAD_POINTS=True),
                   context=context, feedback=QgsProcessingFeedback())
    layers = list(context.temporaryLayerStore().mapLayers().values())
    assert len(layers) == 1
    assert layers[0].featureCount() == len(truth)
    assert len(context.layersToLoadOnCompletion()) == 1


def test_engine_input_error_becomes_processing_exception(rockphoto_provider, tmp_path):
    from qgis.core import QgsProcessingException

    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.jobs import run_adjust

    paths, _ = write_synthetic_network(tmp_path / "in")
    with open(paths["cameras"], "w", encoding="utf-8") as handle:
        handle.write("camera,width_px,height_px,pixel_size_mm,c_mm\nCAM1,6000,4000,abc,24\n")

    with pytest.raises(InputError) as direct:
        run_adjust(paths["cameras"], paths["images"], paths["observations"],
                   str(tmp_path / "direct"), scalebars=paths["scalebars"], calib="none")
    message = str(direct.value)
    assert "cameras.csv" in message

    with pytest.raises(QgsProcessingException) as wrapped:
        run_algorithm("rockphoto:adjust", adjust_parameters(paths, tmp_path / "out"))
    assert message in str(wrapped.value)


def test_plan_runs_engine(rockphoto_provider, tmp_path):
    from qgis.core import QgsProcessingException

    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.jobs import run_plan

    design = tmp_path / "design.json"
    design.write_text("{not json", encoding="utf-8")
    with pytest.raises(InputError) as direct:
        run_plan(str(design), str(tmp_path / "direct"))
    with pytest.raises(QgsProcessingException) as wrapped:
        run_algorithm("rockphoto:plan", {"DESIGN": str(design), "OUTPUT": str(tmp_path / "o")})
    assert str(direct.value) in str(wrapped.value)


def test_feedback_adapter_maps_progress_and_cancel():
    from qgis.core import QgsProcessingFeedback

    from rockphoto_plugin.processing.feedback import ProcessingFeedbackAdapter

    feedback = QgsProcessingFeedback()
    seen = []
    feedback.progressChanged.connect(seen.append)
    adapter = ProcessingFeedbackAdapter(feedback)
    adapter.progress(0.25, "solving")
    adapter.progress(2.0, None)  # clamped
    assert seen == [pytest.approx(25.0), pytest.approx(100.0)]
    assert adapter.is_canceled() is False
    feedback.cancel()
    assert adapter.is_canceled() is True
    ProcessingFeedbackAdapter(None).progress(0.5, "no feedback")  # no-op


class _Recorder:
    """A QgsProcessingFeedback that keeps the warnings it is given."""

    def __new__(cls):
        from qgis.core import QgsProcessingFeedback

        class Feedback(QgsProcessingFeedback):
            def __init__(self):
                super().__init__()
                self.warnings = []
                self.infos = []

            def pushWarning(self, text):
                self.warnings.append(text)
                super().pushWarning(text)

            def pushInfo(self, text):
                self.infos.append(text)
                super().pushInfo(text)
        return Feedback()


def _control_file(path, truth, names, offsets=None, sigma=0.001):
    rows = ["target,X,Y,Z,sX,sY,sZ"]
    for k, name in enumerate(names):
        x = truth[name] + (offsets or {}).get(k, 0.0)
        rows.append("%s,%.5f,%.5f,%.5f,%g,%g,%g" % (name, *x, sigma, sigma, sigma))
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return str(path)


def test_wrong_control_point_is_named_in_the_processing_log(rockphoto_provider, tmp_path):
    """Issue 8: a control point 1 m off (σ 1 mm) is found against the free
    network, named in the log and used as a tie point only."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProject

    paths, truth = write_synthetic_network(tmp_path / "in")
    names = ["T01", "T05", "T09", "T14", "T20"]
    control = _control_file(tmp_path / "control.csv", truth, names,
                            offsets={2: [1.0, 0.0, 0.0]})
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    feedback = _Recorder()
    params = adjust_parameters(paths, tmp_path / "out", CONTROL=control, DATUM=3)
    processing.run("rockphoto:adjust", params, context=context, feedback=feedback)
    assert any("control point 'T09'" in w and "tie point" in w for w in feedback.warnings), \
        feedback.warnings
    summary = json.loads((tmp_path / "out" / "summary.json").read_text(encoding="utf-8"))
    assert summary["datum"] == "control"
    assert [c["target"] for c in summary["control_check"] if c["rejected"]] == ["T09"]
    assert max_distance_error(read_points_csv(tmp_path / "out" / "points.csv"), truth) < 0.005


def test_contradicting_scale_bars_are_refused(rockphoto_provider, tmp_path):
    from qgis.core import QgsProcessingException

    paths, _ = write_synthetic_network(tmp_path / "in")
    with open(paths["scalebars"], encoding="utf-8") as handle:
        header, first = handle.read().splitlines()[:2]
    a, b, length, sigma = first.split(",")
    with open(paths["scalebars"], "w", encoding="utf-8") as handle:
        handle.write("%s\n%s\n%s,%s,%.6f,%s\n" % (header, first, a, b, 0.8 * float(length), sigma))
    with pytest.raises(QgsProcessingException, match="contradict each other"):
        run_algorithm("rockphoto:adjust", adjust_parameters(paths, tmp_path / "out"))
    assert not (tmp_path / "out" / "summary.json").exists()


def test_run_log_is_readable(rockphoto_provider, tmp_path):
    """The log gives σ0, the internal precision with its unit and the
    rejections as sentences, not raw dicts and lists (issue 9)."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProject

    paths, _ = write_synthetic_network(tmp_path / "in")
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    feedback = _Recorder()
    processing.run("rockphoto:adjust", adjust_parameters(paths, tmp_path / "out"),
                   context=context, feedback=feedback)
    # (QGIS itself adds a "Results: {...}" line after the algorithm)
    text = "\n".join(t for t in feedback.infos if not t.startswith("Results:"))
    assert "σ0 " in text and "px" in text
    assert "Internal precision σX" in text and (" mm" in text or " µm" in text)
    assert "{" not in text and "[" not in text, text

    # without scale bars: the network's own units, "scale arbitrary", no mm or µm (17.3)
    feedback = _Recorder()
    processing.run("rockphoto:adjust", adjust_parameters(paths, tmp_path / "free",
                                                         SCALEBARS=None),
                   context=context, feedback=feedback)
    text = "\n".join(t for t in feedback.infos if not t.startswith("Results:"))
    line = next(t for t in text.splitlines() if "Internal precision" in t)
    assert "scale arbitrary" in line and " mm" not in line and "µm" not in line, line
    assert " mm" not in text and "µm" not in text, text


# --- issue 16.8: bad parameters in one line, not a traceback or a silent default -----------

def _refusal(algorithm_id, parameters):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as exc:
        run_algorithm(algorithm_id, parameters)
    lines = str(exc.value).strip().splitlines()
    if lines[0] == "Unable to execute algorithm":         # (processing.run's own first line)
        lines = lines[1:]
    assert len(lines) == 1 and "Traceback" not in lines[0], lines
    return lines[0]


def test_processing_output_under_sys_or_onto_a_file(rockphoto_provider, tmp_path):
    """OUTPUT under /sys or onto an existing file gave a PermissionError /
    FileExistsError traceback in the log; the file is kept as it was."""
    import os

    paths, _ = write_synthetic_network(tmp_path / "in")
    design = tmp_path / "design.json"
    design.write_text("{}")
    a_file = tmp_path / "a_file"
    a_file.write_text("keep")
    for algorithm, params in (("rockphoto:adjust", adjust_parameters(paths, a_file)),
                              ("rockphoto:plan", {"DESIGN": str(design), "OUTPUT": str(a_file)})):
        assert _refusal(algorithm, params) == "%s: field 'OUTPUT': is a file, not a folder" \
            % a_file
        if os.path.isdir("/sys"):
            params["OUTPUT"] = "/sys/rockphoto_test/out"
            assert _refusal(algorithm, params).startswith(
                "/sys/rockphoto_test/out: field 'OUTPUT': cannot write in the folder '/sys' (")
    assert a_file.read_text() == "keep"


def test_processing_unknown_parameter_nan_and_unknown_crs(rockphoto_provider, tmp_path):
    """A mistyped parameter was ignored (the default used without a word),
    SIGMA_PX=nan was named '--sigma-px' (the command line's option), and
    CRS=EPSG:99999 was reported as no CRS given."""
    paths, _ = write_synthetic_network(tmp_path / "in")
    out = tmp_path / "out"
    text = _refusal("rockphoto:adjust", adjust_parameters(paths, out, SIGMA=0.2))
    assert text.startswith("unknown parameter(s) SIGMA (this algorithm has: CALIB, CAMERAS, "), \
        text
    assert _refusal("rockphoto:adjust", adjust_parameters(paths, out, SIGMA_PX="nan")) == \
        "SIGMA_PX: 'nan' is not a finite number"
    assert _refusal("rockphoto:export", {"EPOCHS": str(tmp_path), "CRS": "EPSG:99999",
                                         "OUTPUT": str(tmp_path / "m.gpkg")}) == \
        "CRS: 'EPSG:99999' is not a coordinate reference system QGIS knows"
    assert not out.exists()
