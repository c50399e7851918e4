"""The command line, run as users run it (subprocess) on the bundled example:
exit codes, output files and their exact headers; bad input gives a non-zero
exit and one clear line naming file, line and field."""
import csv
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EX = os.path.join(ROOT, "examples", "slope")

SUMMARY_KEYS = {"sigma0", "sigma0_px", "iterations", "converged", "observations", "unknowns",
                "constraints", "redundancy", "sigma_X", "sigma_Y", "sigma_Z", "sigma_XYZ",
                "rms_px", "datum", "scale_defined", "epoch", "rejected", "warnings", "seconds"}


def cli(*args):
    env = dict(os.environ, PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "rockphoto_plugin.cli", *args], cwd=ROOT,
                          env=env, capture_output=True, text=True, timeout=120)


def example_args(out, *extra, observations=None):
    return ["adjust", "--cameras", os.path.join(EX, "cameras.csv"),
            "--images", os.path.join(EX, "images.csv"),
            "--observations", observations or os.path.join(EX, "observations.csv"),
            *extra, "--out", str(out)]


def rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.reader(fh))


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "out"
    p = cli(*example_args(out, "--scalebars", os.path.join(EX, "scalebars.csv")))
    return p, out


def test_adjust_example_exit_and_files(example_run):
    p, out = example_run
    assert p.returncode == 0, p.stderr
    assert sorted(os.listdir(out)) == ["cameras.csv", "images.csv", "points.csv",
                                       "points_cov.csv", "residuals.csv", "summary.json"]
    assert "sigma0" in p.stdout and "rejected: photo" in p.stdout


def test_output_headers_exact(example_run):
    _, out = example_run
    assert rows(out / "points.csv")[0] == ["target", "X", "Y", "Z", "sX", "sY", "sZ"]
    assert rows(out / "points_cov.csv")[0] == ["target", "cXX", "cXY", "cXZ", "cYY", "cYZ",
                                               "cZZ"]
    assert rows(out / "cameras.csv")[0] == ["camera", "param", "value", "sigma"]
    assert rows(out / "images.csv")[0] == ["image", "X0", "Y0", "Z0", "omega", "phi", "kappa"]
    assert rows(out / "residuals.csv")[0] == ["image", "target", "v_col_px", "v_row_px",
                                              "rejected"]


def test_output_contents(example_run):
    _, out = example_run
    pts = rows(out / "points.csv")[1:]
    assert len(pts) == 60
    truth = {r[0]: [float(v) for v in r[1:]] for r in rows(os.path.join(EX,
                                                                         "truth_points.csv"))[1:]}
    assert {r[0] for r in pts} == set(truth)
    for r in pts:
        s = [float(v) for v in r[4:]]
        assert all(0 < v < 0.005 for v in s)            # sub-mm to few mm at 50 m
    cov = {r[0]: [float(v) for v in r[1:]] for r in rows(out / "points_cov.csv")[1:]}
    for r in pts:
        c = cov[r[0]]
        assert float(r[4]) == pytest.approx(c[0] ** 0.5, abs=1e-7)
        assert float(r[6]) == pytest.approx(c[5] ** 0.5, abs=1e-7)
    cams = rows(out / "cameras.csv")[1:]
    assert [r[1] for r in cams] == ["c_mm", "xp_mm", "yp_mm", "k1", "k2", "k3", "p1", "p2",
                                    "b1", "b2"]
    by = {r[1]: r for r in cams}
    assert float(by["c_mm"][2]) == pytest.approx(18.0, abs=0.01)
    assert by["c_mm"][3] != "" and by["b1"][3] == ""    # b1 not free: no sigma
    imgs = rows(out / "images.csv")[1:]
    assert len(imgs) == 15
    res = rows(out / "residuals.csv")[1:]
    assert len(res) == 819
    assert sum(r[4] == "1" for r in res) == 3


def test_summary_json(example_run):
    _, out = example_run
    s = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert SUMMARY_KEYS <= set(s)
    assert s["converged"] is True and s["datum"] == "inner-points"
    assert s["scale_defined"] is True and s["constraints"] == 6
    assert abs(s["sigma0"] - 1.0) < 0.15
    assert s["sigma0_px"] == pytest.approx(0.1 * s["sigma0"], rel=1e-9)
    assert s["epoch"] == "2026-10-01T10:00:00+09:00"
    assert s["observations"] == 2 * (819 - 3)
    assert 0.0002 < s["sigma_XYZ"] < 0.002


def test_demo_blunders_are_the_rejected_ones(example_run):
    _, out = example_run
    s = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    truth = {(r[0], r[1]) for r in rows(os.path.join(EX, "truth_blunders.csv"))[1:]}
    assert {(r["image"], r["target"]) for r in s["rejected"]} == truth
    flagged = {(r[0], r[1]) for r in rows(out / "residuals.csv")[1:] if r[4] == "1"}
    assert flagged == truth


def test_example_against_truth(example_run):
    """The example's points after a rigid fit onto the truth: error ≈ sigma."""
    import numpy as np
    from rockphoto_plugin.core.simulate import similarity_fit
    _, out = example_run
    pts = rows(out / "points.csv")[1:]
    truth = {r[0]: [float(v) for v in r[1:]] for r in rows(os.path.join(EX,
                                                                         "truth_points.csv"))[1:]}
    est = np.array([[float(v) for v in r[1:4]] for r in pts])
    sd = np.array([[float(v) for v in r[4:7]] for r in pts])
    tru = np.array([truth[r[0]] for r in pts])
    e = est - similarity_fit(tru, est, with_scale=False)
    ratio = float(np.sqrt(np.sum(e ** 2) / np.sum(sd ** 2)))
    assert 0.5 < ratio < 2.0, ratio


def test_no_scalebars_scale_arbitrary_and_no_reject(tmp_path):
    p = cli(*example_args(tmp_path / "o", "--no-reject", "--datum", "inner-all",
                          "--calib", "c,xp,yp,k1,k2,p1,p2"))
    assert p.returncode == 0, p.stderr
    assert "scale arbitrary" in p.stdout
    # no length of the printed summary claims a unit the run does not have (issue 17.3)
    precision = [ln for ln in p.stdout.splitlines() if "precision" in ln]
    assert len(precision) == 1 and "scale arbitrary" in precision[0], p.stdout
    assert " mm" not in p.stdout and "µm" not in p.stdout, p.stdout
    s = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert s["scale_defined"] is False and s["constraints"] == 7
    assert s["datum"] == "inner-all" and s["rejected"] == []
    assert s["sigma0"] > 1.5                       # the three blunders are still in
    cams = {r[1]: r for r in rows(tmp_path / "o" / "cameras.csv")[1:]}
    assert cams["k3"][3] == "" and cams["k2"][3] != ""


def _one_error_line(p):
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, p.stderr
    return lines[0]


def test_bad_input_one_line(tmp_path):
    obs = tmp_path / "observations.csv"
    with open(os.path.join(EX, "observations.csv"), encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    lines[6] = "IMG_001,T0006,12.5,abc"
    obs.write_text("\n".join(lines) + "\n", encoding="utf-8")
    p = cli(*example_args(tmp_path / "o", observations=str(obs)))
    assert p.returncode == 2
    line = _one_error_line(p)
    assert line == ("rockphoto: error: %s:7: field 'row_px': 'abc' is not a number" % obs)
    assert not (tmp_path / "o").exists()


def test_bad_calib_and_missing_file(tmp_path):
    p = cli(*example_args(tmp_path / "o", "--calib", "c,k9"))
    assert p.returncode == 2
    assert "--calib" in _one_error_line(p) and "k9" in p.stderr
    p = cli("adjust", "--cameras", str(tmp_path / "nope.csv"), "--images", "x", "--observations",
            "y", "--out", str(tmp_path / "o"))
    assert p.returncode == 2
    assert _one_error_line(p) == "rockphoto: error: %s: file not found" % (tmp_path / "nope.csv")


def test_control_datum_without_control(tmp_path):
    p = cli(*example_args(tmp_path / "o", "--datum", "control"))
    assert p.returncode != 0
    assert "control" in _one_error_line(p)


def test_plan(tmp_path):
    design = {"camera": {"name": "D7500", "c_mm": 18, "width_px": 6000, "height_px": 4000,
                         "pixel_size_mm": 0.0039},
              "targets": [{"target": "P%d" % k, "X": x, "Y": y, "Z": z}
                          for k, (x, y, z) in enumerate(
                              [(-25, -15, 0), (0, -15, 2), (25, -15, -1), (-25, 0, 1), (0, 0, -2),
                               (25, 0, 0), (-25, 15, 2), (0, 15, 0), (25, 15, 1), (-12, -7, 1),
                               (12, 8, -1), (12, -8, 2)])],
              "stations": [{"X": x, "Y": -20, "Z": 50, "aim": [0, 0, 0],
                            "rolls_deg": [0, 90, -90]} for x in (-30, -10, 10, 30)],
              "sigma_px": 0.1,
              "scalebars": [{"from": "P0", "to": "P8", "sigma_m": 0.001}]}
    path = tmp_path / "design.json"
    path.write_text(json.dumps(design), encoding="utf-8")
    p = cli("plan", "--design", str(path), "--out", str(tmp_path / "plan"))
    assert p.returncode == 0, p.stderr
    assert "predicted precision" in p.stdout
    s = json.loads((tmp_path / "plan" / "summary.json").read_text())
    assert s["photos"] == 12 and s["targets_seen"] == 12 and s["scale_defined"] is True
    assert 0 < s["sigma_XYZ"] < 0.01
    assert rows(tmp_path / "plan" / "points.csv")[0] == ["target", "X", "Y", "Z", "sX", "sY",
                                                         "sZ"]
    assert len(rows(tmp_path / "plan" / "points.csv")) == 13
    # a bad design: one line, non-zero exit
    design["camera"]["pixel_size_mm"] = -1
    path.write_text(json.dumps(design), encoding="utf-8")
    p = cli("plan", "--design", str(path), "--out", str(tmp_path / "plan2"))
    assert p.returncode == 2
    assert "pixel_size_mm" in _one_error_line(p)
