"""The application layer's file jobs (detect, forecast, tscheck): typed
request in, result object out — what the command line and Processing share
(issue 9), called here without either."""
import json

import cv2
import numpy as np
import pytest

from rockphoto_plugin.app.detect_job import DetectFilesRequest, detect_files
from rockphoto_plugin.app.forecast_job import ForecastRequest, run_forecast
from rockphoto_plugin.app.tscheck_job import TsCheckRequest, run_tscheck
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera
from rockphoto_plugin.core.deformation import simulate
from rockphoto_plugin.core.deformation.epochs import write_epoch
from rockphoto_plugin.core.errors import InputError


class _Progress:
    def __init__(self):
        self.seen = []

    def progress(self, fraction, text=None):
        self.seen.append(fraction)

    def is_canceled(self):
        return False


def test_detect_files_result_and_skipped_photo(tmp_path):
    camera = Camera("sim", 800, 600, 0.01, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    img, truth = R.render_photo(R.flat_panel_scene(5, 4, 0.1, 0.012), camera,
                                R.look_at((0.1, 0.05, 1.2), (0, 0, 0)), seed=1)
    cv2.imwrite(str(tmp_path / "a.png"), img)
    (tmp_path / "b.jpg").write_bytes(cv2.imencode(".jpg", img)[1].tobytes()[:-200])
    (tmp_path / "images.csv").write_text("image,path\nA,a.png\nB,b.jpg\n")
    progress = _Progress()
    res = detect_files(DetectFilesRequest(str(tmp_path / "images.csv"),
                                          str(tmp_path / "obs.csv"), codes="none"), progress)
    assert res.observations == len(truth) and res.coded == 0
    assert res.skipped == ["B"] and "truncated" in res.warnings[0]
    assert res.messages == ["A: %d targets (0 coded)" % len(truth)]
    assert progress.seen == [0.0, 0.5]
    with pytest.raises(InputError, match="polarity"):
        detect_files(DetectFilesRequest(str(tmp_path / "a.png"), str(tmp_path / "o.csv"),
                                        polarity="grey"))


def test_forecast_result(tmp_path):
    t = np.arange(0, 91, 3.0)
    d = np.where(t < 40, t / 6e3, 40 / 6e3 + (np.log(60) - np.log(100 - t)) / 100)
    series = tmp_path / "s.csv"
    series.write_text("time,displacement_m\n" + "".join("%g,%.6f\n" % v for v in zip(t, d)))
    res = run_forecast(ForecastRequest(str(series), str(tmp_path / "f.json"), bootstrap=100))
    assert res.accelerating and 95 < res.failure_time < 110
    assert json.loads((tmp_path / "f.json").read_text())["failure_time"] == res.failure_time
    with pytest.raises(InputError, match="--level"):
        run_forecast(ForecastRequest(str(series), str(tmp_path / "g.json"), level=1.5))


def test_tscheck_result(tmp_path):
    eps, _ = simulate.scenario(seed=2, days=(0,))
    write_epoch(str(tmp_path / "e"), eps[0])
    ts = tmp_path / "ts.csv"
    ts.write_text("target,X,Y,Z\n" + "".join(
        "%s,%.4f,%.4f,%.4f\n" % (n, *x) for n, x in zip(eps[0].targets[:6], eps[0].xyz[:6])))
    res = run_tscheck(TsCheckRequest(str(tmp_path / "e" / "points.csv"), str(tmp_path / "o"),
                                     ts=str(ts)))
    assert res.pairs == 15 and res.similarity_rms_mm is not None
    assert res.messages[0].startswith("tscheck: 15 pairs")
    with pytest.raises(InputError, match="--k"):
        run_tscheck(TsCheckRequest(str(tmp_path / "e" / "points.csv"), str(tmp_path / "o"),
                                   ts=str(ts), k=0))
