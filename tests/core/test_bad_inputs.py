"""Issue 8: every bad input answered in one line.  Each case runs the command
line as a user does (``cli.main``; a few in a subprocess): the exit status is
non-zero, stderr is one line naming the file, line, field or photo at fault,
no traceback, and an earlier result is left as it was."""
import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

from rockphoto_plugin import cli
from rockphoto_plugin.core.deformation import simulate as dsim
from rockphoto_plugin.core.deformation.epochs import write_epoch

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EX = os.path.join(ROOT, "examples", "slope")


def run(capsys, *argv):
    """(exit status, stdout, non-empty stderr lines) of ``cli.main``."""
    rc = cli.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, [ln for ln in err.splitlines() if ln.strip()]


def error(capsys, *argv, status=2):
    """The one stderr line of a refused run, without 'rockphoto: error: '."""
    rc, _, err = run(capsys, *argv)
    assert rc == status and len(err) == 1, (rc, err)
    assert err[0].startswith("rockphoto: error: "), err
    return err[0][len("rockphoto: error: "):]


def digest(folder):
    """{file: sha1} of a folder (hidden temporary files included)."""
    return {n: hashlib.sha1(open(os.path.join(folder, n), "rb").read()).hexdigest()
            for n in sorted(os.listdir(folder))}


def disc_photo(path, size=(240, 320), discs=((80, 60), (160, 200), (60, 250), (180, 100))):
    """A dark photo with bright targets of 16 px (JPEG or PNG by the name)."""
    img = np.full(size, 20, np.uint8)
    for r, c in discs:
        cv2.circle(img, (c, r), 8, 230, -1, lineType=cv2.LINE_AA)
    cv2.imwrite(str(path), cv2.GaussianBlur(img, (3, 3), 0.8))
    return str(path)


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """Small valid inputs of every command."""
    d = tmp_path_factory.mktemp("inputs")
    eps, _ = dsim.scenario(seed=1, days=(0, 15))
    for k, ep in enumerate(eps):
        write_epoch(str(d / ("e%d" % k)), ep)
    pts = (d / "e0" / "points.csv").read_text().splitlines()
    (d / "ts.csv").write_text("\n".join(["target,X,Y,Z"] + [",".join(r.split(",")[:4])
                                                            for r in pts[1:6]]) + "\n")
    t = np.arange(0, 20.0)
    (d / "series.csv").write_text("time,displacement_m\n" + "".join(
        "%g,%.6f\n" % (a, -0.01 * np.log(1 - a / 25.0)) for a in t))
    design = {"camera": {"c_mm": 18, "width_px": 6000, "height_px": 4000,
                         "pixel_size_mm": 0.0039},
              "targets": [{"target": "P%d" % k, "X": x, "Y": y, "Z": z}
                          for k, (x, y, z) in enumerate(
                              [(-25, -15, 0), (0, -15, 2), (25, -15, -1), (-25, 0, 1),
                               (0, 0, -2), (25, 0, 0), (-25, 15, 2), (0, 15, 0), (25, 15, 1)])],
              "stations": [{"X": x, "Y": -20, "Z": 50, "aim": [0, 0, 0],
                            "rolls_deg": [0, 90]} for x in (-30, -10, 10, 30)]}
    (d / "design.json").write_text(json.dumps(design))
    disc_photo(d / "good.jpg")
    return d, design


def command_args(d):
    """Valid arguments (without --out) of every command with --out."""
    return {
        "adjust": ["adjust", "--cameras", os.path.join(EX, "cameras.csv"),
                   "--images", os.path.join(EX, "images.csv"),
                   "--observations", os.path.join(EX, "observations.csv")],
        "plan": ["plan", "--design", d / "design.json"],
        "detect": ["detect", "--images", d / "good.jpg"],
        "pipeline": ["pipeline", "--images", d / "nope.csv", "--cameras", d / "nope.csv"],
        "sheet": ["sheet", "--ids", "1-3"],
        "compare": ["compare", "--reference", d / "e0", "--epoch", d / "e1"],
        "forecast": ["forecast", "--series", d / "series.csv", "--bootstrap", "20"],
        "tscheck": ["tscheck", "--points", d / "e0" / "points.csv", "--ts", d / "ts.csv"],
        "camera": ["camera", "--images", d / "good.jpg"],
    }


FILE_OUT = ("detect", "sheet", "forecast", "camera")


# --- 1. --out: a file in the way, no permission, missing parents ---------------------------

@pytest.mark.parametrize("command", sorted(command_args(Path("."))))
def test_out_is_the_wrong_kind(capsys, inputs, tmp_path, command):
    """A file where the output folder goes (or a folder where the output file
    goes) is refused before any work, and is left as it was."""
    args = command_args(inputs[0])[command]
    if command in FILE_OUT:
        out = tmp_path / "adir"
        out.mkdir()
        (out / "keep.txt").write_text("keep")
        assert error(capsys, *args, "--out", out) == "%s: field '--out': is a folder, not a file" \
            % out
        assert os.listdir(out) == ["keep.txt"]
    else:
        out = tmp_path / "afile"
        out.write_text("keep")
        assert error(capsys, *args, "--out", out) == "%s: field '--out': is a file, not a folder" \
            % out
        assert out.read_text() == "keep"
    under = tmp_path / "plain"
    under.write_text("keep")
    assert error(capsys, *args, "--out", under / "sub" / "x.csv") == (
        "%s: field '--out': '%s' is a file, so no folder can be made under it"
        % (under / "sub" / "x.csv", under))


@pytest.mark.parametrize("command", sorted(command_args(Path("."))))
def test_out_not_writable(capsys, inputs, tmp_path, command):
    """A read-only folder (skipped where root writes anyway) and a folder no
    one may write in (/sys) are named."""
    args = command_args(inputs[0])[command]
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        try:
            (ro / "probe").write_text("")
            root_writes = True
        except OSError:
            root_writes = False
        if not root_writes:
            line = error(capsys, *args, "--out", ro / "result")
            assert line.startswith("%s: field '--out': cannot write in the folder '%s' ("
                                   % (ro / "result", ro)), line
    finally:
        ro.chmod(0o755)
    if os.path.isdir("/sys"):
        line = error(capsys, *args, "--out", "/sys/rockphoto_test/out")
        assert line.startswith("/sys/rockphoto_test/out: field '--out': cannot write in the "
                               "folder '/sys' ("), line


def test_missing_parents_are_created(capsys, inputs, tmp_path):
    d = inputs[0]
    args = command_args(d)
    assert run(capsys, *args["sheet"], "--out", tmp_path / "a" / "b" / "t.svg")[0] == 0
    assert (tmp_path / "a" / "b" / "t.svg").exists()
    assert run(capsys, *args["tscheck"], "--out", tmp_path / "c" / "d")[0] == 0
    assert (tmp_path / "c" / "d" / "tscheck.json").exists()
    assert run(capsys, *args["forecast"], "--out", tmp_path / "e" / "f.json")[0] == 0
    # the output files are readable by others, as with a plain open()
    assert os.stat(tmp_path / "c" / "d" / "distances.csv").st_mode & 0o044


def test_usage_error_is_one_line_in_a_real_process(tmp_path):
    env = dict(os.environ, PYTHONPATH=ROOT)
    p = subprocess.run([sys.executable, "-m", "rockphoto_plugin.cli", "forecast", "--series",
                        "s.csv", "--level", "1.5", "--out", str(tmp_path / "f.json")],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 2
    assert p.stderr.strip() == ("rockphoto forecast: error: argument "
                                "--level: must lie between 0 and 1 (exclusive), not 1.5 "
                                "(see --help)")


# --- 2. outputs whole or not at all ---------------------------------------------------------

@pytest.fixture(scope="module")
def rendered(tmp_path_factory):
    from rockphoto_plugin import demo
    folder = tmp_path_factory.mktemp("slope")
    s = demo.render_slope_set(str(folder))
    return s, folder


def test_failed_pipeline_keeps_the_earlier_result(capsys, rendered, tmp_path):
    """A bad bar library (read before any work) or a failure at the end (no
    control target in any photo, found in the adjustment) leave an earlier result
    folder exactly as it was, with no temporary files."""
    s, folder = rendered
    out = tmp_path / "result"
    out.mkdir()
    for name in ("observations.csv", "points.csv", "summary.json", "scalebars.csv"):
        (out / name).write_text("earlier result\n")
    before = digest(out)
    bad = tmp_path / "bars.csv"
    bad.write_text("bar,from_id,to_id,length_m,sigma_m\nB1,ring12_3,ring12_4,1.2,0.001\n"
                   "B2,ring12_5,ring12_6,abc,0.001\n")
    args = ["pipeline", "--images", s["images"], "--cameras", s["cameras"]]
    assert error(capsys, *args, "--bars-library", bad, "--out", out) == \
        "%s:3: field 'length_m': 'abc' is not a number" % bad
    control = tmp_path / "control.csv"
    control.write_text("target,X,Y,Z\nnot_there,0,0,0\n")
    assert error(capsys, *args, "--bars-library", s["bars"], "--control", control,
                 "--out", out) == \
        "%s: none of the control points is in a photo" % control
    assert digest(out) == before
    assert sorted(os.listdir(tmp_path)) == ["bars.csv", "control.csv", "result"]


def test_failed_detect_and_compare_keep_the_earlier_file(capsys, inputs, tmp_path):
    d = inputs[0]
    out = tmp_path / "observations.csv"
    out.write_text("earlier\n")
    (tmp_path / "tiny.png").write_bytes(cv2.imencode(".png", np.zeros((8, 8), np.uint8))[1])
    error(capsys, "detect", "--images", tmp_path / "tiny.png", "--out", out)
    assert out.read_text() == "earlier\n"
    res = tmp_path / "cmp"
    assert run(capsys, *command_args(d)["compare"], "--out", res)[0] == 0
    before = digest(res)
    bad = tmp_path / "rules.json"
    bad.write_text("{")
    assert "rules.json" in error(capsys, *command_args(d)["compare"], "--rules", bad,
                                 "--out", res)
    assert digest(res) == before


# --- 3. plan, and no NaN in any JSON --------------------------------------------------------

def _strict_json(path):
    def refuse(name):
        raise AssertionError("%s in %s" % (name, path))
    return json.loads(open(path, encoding="utf-8").read(), parse_constant=refuse)


def test_plan_bad_designs(capsys, inputs, tmp_path):
    d, design = inputs
    cases = [
        (dict(stations=[]), "field 'stations': must be a non-empty list [...]"),
        (dict(stations=[dict(design["stations"][0], aim=[-30, -20, 50])]),
         "field 'aim': stations[0] aims at its own position (no viewing direction)"),
        (dict(calib="c,k9"), "field 'calib': unknown interior parameter 'k9' (known: "
                             "c,xp,yp,k1,k2,k3,p1,p2,b1,b2, or the groups "
                             "b,poly3,poly4,poly5,poly6)"),
        (dict(datum="free"), "field 'datum': unknown datum 'free' (inner-points or inner-all)"),
        (dict(sigma_px=float("nan")), "field 'sigma_px': 'nan' is not a finite number (design)"),
        (dict(stations=[dict(design["stations"][0], rolls_deg="0")]),
         "field 'rolls_deg': must be a non-empty list of angles (stations[0])"),
        (dict(targets=design["targets"] + [design["targets"][0]]),
         "field 'target': target 'P0' listed twice (first at targets[0])"),
        (dict(camera=dict(design["camera"], width_px=6000.5)),
         "field 'width_px': '6000.5' is not a whole number (camera)"),
    ]
    for change, message in cases:
        path = tmp_path / "design.json"
        path.write_text(json.dumps(dict(design, **change)))
        assert error(capsys, "plan", "--design", path, "--out", tmp_path / "p") == \
            "%s: %s" % (path, message)
    assert not (tmp_path / "p").exists()


def test_json_outputs_hold_no_nan(capsys, inputs, tmp_path):
    """summary.json of plan, the forecast, the tscheck report and the compare
    JSONs are strict JSON (an undefined value is null)."""
    d = inputs[0]
    args = command_args(d)
    for name, kind in (("plan", "folder"), ("compare", "folder"), ("tscheck", "folder"),
                       ("forecast", "file")):
        out = tmp_path / name
        assert run(capsys, *args[name], "--out", out)[0] == 0
        for path in ([out] if kind == "file" else
                     [out / f for f in os.listdir(out) if f.endswith(".json")]):
            _strict_json(path)
    from rockphoto_plugin.core.outputs import json_text
    assert json.loads(json_text({"a": float("nan"), "b": [np.inf, np.float32(1.5)]})) == \
        {"a": None, "b": [None, 1.5]}


# --- 4. tscheck, 5. forecast ----------------------------------------------------------------

def test_tscheck_bad_inputs(capsys, inputs, tmp_path):
    d = inputs[0]
    points = d / "e0" / "points.csv"
    names = [r.split(",")[0] for r in points.read_text().splitlines()[1:3]]
    ts = (d / "ts.csv").read_text().splitlines()

    bad = list(ts)
    bad[2] = ",".join([bad[2].split(",")[0], "nan", "1", "2"])
    (tmp_path / "ts.csv").write_text("\n".join(bad) + "\n")
    assert error(capsys, "tscheck", "--points", points, "--ts", tmp_path / "ts.csv",
                 "--out", tmp_path / "o") == \
        "%s:3: field 'x': 'nan' is not a finite number" % (tmp_path / "ts.csv")
    pts = points.read_text().splitlines()
    pts[1] = ",".join(pts[1].split(",")[:1] + ["nan"] + pts[1].split(",")[2:])
    (tmp_path / "bad_points.csv").write_text("\n".join(pts) + "\n")
    assert error(capsys, "tscheck", "--points", tmp_path / "bad_points.csv", "--ts",
                 d / "ts.csv", "--out", tmp_path / "o") == \
        "%s:2: field 'x': 'nan' is not a finite number" % (tmp_path / "bad_points.csv")
    a, b = names
    pairs = tmp_path / "pairs.csv"
    for text, message in (
            ("a,b,distance_m\n%s,%s,1.0\n" % (a, a), "2: field 'b': a pair needs two different "
                                                      "targets"),
            ("a,b,distance_m\n%s,%s,0\n" % (a, b), "2: field 'distance_m': must be positive, "
                                                    "got 0"),
            ("a,b,distance_m\n%s,%s,-2.5\n" % (a, b), "2: field 'distance_m': must be positive, "
                                                       "got -2.5"),
            ("a,b,distance_m\n%s,nowhere,1\n" % a, "2: field 'b': target 'nowhere' is not in "
                                                    "the photogrammetric points")):
        pairs.write_text(text)
        assert error(capsys, "tscheck", "--points", points, "--pairs", pairs, "--out",
                     tmp_path / "o") == "%s:%s" % (pairs, message)
    (tmp_path / "ts_other.csv").write_text("target,X,Y,Z\nQ1,0,0,0\nQ2,1,0,0\n")
    assert error(capsys, "tscheck", "--points", points, "--ts", tmp_path / "ts_other.csv",
                 "--out", tmp_path / "o") == (
        "%s: field 'target': only 0 of its targets are in the photogrammetric points %s (at "
        "least 2 are needed)" % (tmp_path / "ts_other.csv", points))
    assert not (tmp_path / "o").exists()


def test_forecast_bad_series(capsys, tmp_path):
    s = tmp_path / "s.csv"
    rows = ["%d,%.4f" % (k, 0.001 * k * k) for k in range(10)]
    for bad, message in (
            ({4: "4,nan"}, "6: field 'displacement_m': 'nan' is not a finite number"),
            ({4: "4,inf"}, "6: field 'displacement_m': 'inf' is not a finite number"),
            ({4: "inf,0.1"}, "6: field 'time': 'inf' is not a finite number"),
            ({4: "2,0.1"}, "6: field 'time': times out of order or repeated"),
            ({4: "3,0.1"}, "6: field 'time': times out of order or repeated"),
            ({4: "2026-01-05,0.1"}, "6: field 'time': mixed time formats (ISO and days)")):
        lines = [bad.get(k, r) for k, r in enumerate(rows)]
        s.write_text("time,displacement_m\n" + "\n".join(lines) + "\n")
        assert error(capsys, "forecast", "--series", s, "--out", tmp_path / "f.json") == \
            "%s:%s" % (s, message)
    s.write_text("time,displacement_m\n0,0\n1,0.001\n2,0.003\n")
    assert error(capsys, "forecast", "--series", s, "--out", tmp_path / "f.json") == (
        "%s: 3 epoch(s): a forecast needs at least 6 (--min-points 4 velocities, each over "
        "--smooth 2 intervals)" % s)
    assert not (tmp_path / "f.json").exists()


# --- 6. tiny photos, 7. truncated photos ----------------------------------------------------

def test_tiny_photos(capsys, tmp_path):
    for n in (1, 8):
        p = tmp_path / ("tiny%d.png" % n)
        p.write_bytes(cv2.imencode(".png", np.zeros((n, n), np.uint8))[1])
        assert error(capsys, "detect", "--images", p, "--out", tmp_path / "o.csv") == (
            "%s: the photo is %d×%d px: too small to hold a target (at least 32 px a side)"
            % (p, n, n))
    (tmp_path / "cameras.csv").write_text("camera,width_px,height_px,pixel_size_mm,c_mm\n"
                                          "c,8,8,0.01,10\n")
    (tmp_path / "images.csv").write_text("image,camera,path\nA,c,tiny8.png\nB,c,tiny1.png\n")
    assert error(capsys, "pipeline", "--images", tmp_path / "images.csv", "--cameras",
                 tmp_path / "cameras.csv", "--out", tmp_path / "out") == (
        "%s: none of the 2 photos could be read (first: %s: the photo is 8×8 px: too small to "
        "hold a target (at least 32 px a side))" % (tmp_path / "images.csv",
                                                    tmp_path / "tiny8.png"))


def test_truncated_jpeg_is_skipped_by_name(capsys, tmp_path):
    """A truncated JPEG (an interrupted copy) decodes as grey below the cut
    without a word from OpenCV; it is refused, and skipped with a warning
    naming it in a list of photos."""
    good = disc_photo(tmp_path / "good.jpg")
    data = open(good, "rb").read()
    (tmp_path / "cut.jpg").write_bytes(data[:len(data) * 2 // 3])
    assert error(capsys, "detect", "--images", tmp_path / "cut.jpg", "--out",
                 tmp_path / "o.csv") == ("%s: truncated or corrupt JPEG (the data end before "
                                         "the end-of-image marker)" % (tmp_path / "cut.jpg"))
    (tmp_path / "images.csv").write_text("image,path\ngood,good.jpg\ncut,cut.jpg\n")
    rc, out, err = run(capsys, "detect", "--images", tmp_path / "images.csv", "--out",
                       tmp_path / "o.csv")
    assert rc == 1 and err == [
        "rockphoto: warning: %s: truncated or corrupt JPEG (the data end before the "
        "end-of-image marker) (photo 'cut' skipped)" % (tmp_path / "cut.jpg")]
    rows = (tmp_path / "o.csv").read_text().splitlines()[1:]
    assert len(rows) == 4 and all(r.startswith("good,") for r in rows)
    # complete JPEGs pass, with data after the end-of-image marker too
    from rockphoto_plugin.core.photos import _jpeg_complete
    img = np.random.default_rng(0).integers(0, 255, (64, 80), np.uint8)
    for params in ([], [cv2.IMWRITE_JPEG_PROGRESSIVE, 1], [cv2.IMWRITE_JPEG_RST_INTERVAL, 2]):
        b = cv2.imencode(".jpg", img, params)[1].tobytes()
        assert _jpeg_complete(b) and _jpeg_complete(b + b"trailer")
        assert not _jpeg_complete(b[:-2]) and not _jpeg_complete(b[:len(b) // 2])


# --- 9. more hostile input ------------------------------------------------------------------

def test_hostile_options_and_files(capsys, inputs, tmp_path):
    d = inputs[0]
    args = command_args(d)
    (tmp_path / "latin1.csv").write_bytes("time,displacement_m\n1,0\xe9\n".encode("latin-1"))
    (tmp_path / "semi.csv").write_text("time;displacement_m\n1;0\n")
    (tmp_path / "empty.csv").write_text("")
    (tmp_path / "joints.csv").write_text("name,dip,dip_direction\nJ1,95,20\n")
    (tmp_path / "dup.csv").write_text("image,path\na,good.jpg\na,good.jpg\n")
    (tmp_path / "rules1.json").write_text('{"rules": [1]}')
    (tmp_path / "rules2.json").write_text('{"rules": [{"level": "II", "all": [{"quantity": '
                                          '"displacement", "threshold_mm": NaN, '
                                          '"window_days": 5}]}]}')
    o = tmp_path / "o"
    cases = [
        (args["compare"] + ["--rules", tmp_path / "rules1.json", "--out", o],
         "%s: field 'rules[0]': a rule must be an object {...}" % (tmp_path / "rules1.json")),
        (args["compare"] + ["--rules", tmp_path / "rules2.json", "--out", o],
         "%s: field 'rules[0].all[0].threshold': threshold must be a positive number (mm)"
         % (tmp_path / "rules2.json")),
        (["sheet", "--ids", "0-3", "--out", o], "field '--ids': '0-3': ids start at 1"),
        (["forecast", "--series", tmp_path / "latin1.csv", "--out", o],
         "%s: neither UTF-8 nor Shift_JIS (CP932) text (byte 23: invalid continuation byte)"
         % (tmp_path / "latin1.csv")),
        (["forecast", "--series", tmp_path / "semi.csv", "--out", o],
         "%s:1: field 'time': missing column(s) time, displacement_m in the header (found: "
         "time;displacement_m); the columns must be separated by commas" % (tmp_path / "semi.csv")),
        (["tscheck", "--points", tmp_path / "empty.csv", "--ts", d / "ts.csv", "--out", o],
         "%s: the file is empty (no header row)" % (tmp_path / "empty.csv")),
        (args["compare"] + ["--joints", tmp_path / "joints.csv", "--out", o],
         "%s:2: field 'dip': dip must be 0..90, got 95" % (tmp_path / "joints.csv")),
        (args["compare"] + ["--lines", "T01-T01", "--out", o],
         "field 'lines': line T01-T01 needs two different targets"),
        (args["compare"] + ["--slope", "120,40", "--out", o],
         "field 'slope': --slope is DIP,DIPDIR in degrees, dip 0..90 (got '120,40')"),
        (["detect", "--images", d / "good.jpg", "--codes", "aruco:DICT_NOPE", "--out", o],
         "field '--codes': unknown ArUco dictionary 'DICT_NOPE'"),
        (["detect", "--images", d / "good.jpg", "--min-diameter-px", "30",
          "--max-diameter-px", "20", "--out", o],
         "field '--max-diameter-px': must be larger than --min-diameter-px (30)"),
        (["sheet", "--ids", "1-3", "--page", "0x0", "--out", o],
         "field '--page': '0x0': the page sides must be positive millimetres"),
        (["pipeline", "--images", d / "x.csv", "--cameras", d / "x.csv", "--calib", "c,k9",
          "--out", o],
         "field '--calib': unknown interior parameter 'k9' (known: c,xp,yp,k1,k2,k3,p1,p2,b1,b2, "
         "or the groups b,poly3,poly4,poly5,poly6)"),
    ]
    for argv, message in cases:
        assert error(capsys, *argv) == message
    (d / "dup.csv").write_text((tmp_path / "dup.csv").read_text())
    assert error(capsys, "detect", "--images", d / "dup.csv", "--out", o) == \
        "%s: field 'image': image 'a' listed twice" % (d / "dup.csv")
    for argv in (["compare", "--reference", "a", "--epoch", "b", "--alpha", "0"],
                 ["tscheck", "--points", "p", "--ts", "t", "--k", "-1"],
                 ["adjust", "--cameras", "c", "--images", "i", "--observations", "o",
                  "--sigma-px", "nan"],
                 ["sheet", "--ids", "1", "--dot-mm", "inf"]):
        with pytest.raises(SystemExit) as exc:
            cli.main(argv + ["--out", str(o)])
        assert exc.value.code == 2
        err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
        assert len(err) == 1 and ": error: argument " in err[0], err


def test_results_never_replace_the_inputs(capsys, tmp_path):
    """``--out .`` beside the input files: adjust's cameras.csv and images.csv
    would replace the inputs of the same name; refused, the inputs kept."""
    import shutil
    for name in ("cameras", "images", "observations"):
        shutil.copy(os.path.join(EX, name + ".csv"), tmp_path)
    before = digest(tmp_path)
    assert error(capsys, "adjust", "--cameras", tmp_path / "cameras.csv", "--images",
                 tmp_path / "images.csv", "--observations", tmp_path / "observations.csv",
                 "--out", tmp_path) == ("%s: the result would overwrite this input file: give "
                                        "another output" % (tmp_path / "cameras.csv"))
    assert digest(tmp_path) == before
    photo = disc_photo(tmp_path / "p.png")
    assert error(capsys, "detect", "--images", photo, "--out", photo) == \
        "%s: the result would overwrite this input file: give another output" % photo
