"""Issue 16 item 8: bad input that still ended in a traceback (or a wrong
result without a word).  Each case runs the command line as a user does
(``cli.main``, some in a real process): non-zero exit, one stderr line
naming the file, line, field or photo, and nothing saved before lost."""
import json
import os
import subprocess
import sys

import cv2
import numpy as np
import pytest

from rockphoto_plugin.core.deformation import simulate as dsim
from rockphoto_plugin.core.deformation.epochs import write_epoch

from test_bad_inputs import EX, ROOT, digest, disc_photo, error, run  # noqa: F401

ENV = dict(os.environ, PYTHONPATH=ROOT)


# --- photos that are not photos -------------------------------------------------------------

def test_photo_that_is_empty_a_fifo_or_a_device(capsys, tmp_path):
    """A 0-byte PNG (OpenCV's assertion), a FIFO (reading it blocks for
    ever), /dev/zero (reading it fills the memory) and a FIFO as the images
    list: each refused in one line naming it; in a list of photos the bad one
    is skipped by name."""
    empty = tmp_path / "empty.png"
    empty.write_bytes(b"")
    assert error(capsys, "detect", "--images", empty, "--out", tmp_path / "o.csv") == \
        "%s: the photo file is empty (0 bytes)" % empty
    fifo = tmp_path / "photo.jpg"
    os.mkfifo(fifo)
    assert error(capsys, "detect", "--images", fifo, "--out", tmp_path / "o.csv") == \
        "%s: is a named pipe (FIFO), not a file: give a file" % fifo
    listed = tmp_path / "images_fifo"
    os.mkfifo(listed)
    assert error(capsys, "detect", "--images", listed, "--out", tmp_path / "o.csv") == \
        "%s: is a named pipe (FIFO), not a file: give a file" % listed
    if os.path.exists("/dev/zero"):
        assert error(capsys, "detect", "--images", "/dev/zero", "--out",
                     tmp_path / "o.csv") == "/dev/zero: is a device, not a file: give a file"
    disc_photo(tmp_path / "good.png")
    (tmp_path / "images.csv").write_text("image,path\ngood,good.png\nfifo,photo.jpg\n"
                                         "zero,/dev/zero\n")
    rc, _, err = run(capsys, "detect", "--images", tmp_path / "images.csv", "--out",
                     tmp_path / "o.csv")
    assert rc == 1 and err == [
        "rockphoto: warning: %s: is a named pipe (FIFO), not a file: give a file (photo "
        "'fifo' skipped)" % fifo,
        "rockphoto: warning: /dev/zero: is a device, not a file: give a file (photo 'zero' "
        "skipped)"]
    assert len((tmp_path / "o.csv").read_text().splitlines()) == 5


def test_fifo_photo_does_not_block_a_real_process(tmp_path):
    fifo = tmp_path / "photo.png"
    os.mkfifo(fifo)
    p = subprocess.run([sys.executable, "-m", "rockphoto_plugin.cli", "detect", "--images",
                        str(fifo), "--out", str(tmp_path / "o.csv")],
                       capture_output=True, text=True, env=ENV, timeout=60)
    assert p.returncode == 2 and p.stderr.splitlines() == [
        "rockphoto: error: %s: is a named pipe (FIFO), not a file: give a file" % fifo]


def test_float_tiff_with_nan_pixels_is_named(capsys, tmp_path):
    """A float TIFF with NaN pixels gave 0 targets without a word."""
    img = np.full((200, 240), 0.1, np.float32)
    cv2.circle(img, (120, 100), 8, 0.9, -1)
    img[:50] = np.nan
    path = tmp_path / "nan.tif"
    assert cv2.imwrite(str(path), img)
    assert error(capsys, "detect", "--images", path, "--out", tmp_path / "o.csv") == (
        "%s: 12000 of the photo's 48000 pixel values are not numbers (NaN or infinite): fill "
        "them or export the photo again" % path)
    img[:50] = 0.1
    assert cv2.imwrite(str(path), img)
    assert run(capsys, "detect", "--images", path, "--out", tmp_path / "o.csv")[0] == 0


# --- CSV and JSON files ---------------------------------------------------------------------

def test_a_20_mb_csv_line_is_named(capsys, tmp_path):
    cams = tmp_path / "cameras.csv"
    cams.write_text("camera,width_px,height_px,pixel_size_mm,c_mm\nc,6000,4000,0.0039,18\n"
                    + "x" * 20_000_000 + ",1,1,1,1\n")
    assert error(capsys, "adjust", "--cameras", cams, "--images", os.path.join(EX, "images.csv"),
                 "--observations", os.path.join(EX, "observations.csv"),
                 "--out", tmp_path / "o") == (
        "%s:3: cannot be read as CSV (field larger than field limit (131072)): not a rockphoto "
        "table?" % cams)
    assert not (tmp_path / "o").exists()


def test_epoch_summary_with_infinite_sigma0(capsys, tmp_path):
    eps, _ = dsim.scenario(seed=1, days=(0, 15))
    for k, ep in enumerate(eps):
        write_epoch(str(tmp_path / ("e%d" % k)), ep)
    summary = tmp_path / "e1" / "summary.json"
    data = json.loads(summary.read_text())
    summary.write_text(summary.read_text().replace('"sigma0": %s' % json.dumps(data["sigma0"]),
                                                   '"sigma0": Infinity'))
    assert error(capsys, "compare", "--reference", tmp_path / "e0", "--epoch", tmp_path / "e1",
                 "--out", tmp_path / "c") == \
        "%s: field 'sigma0': sigma0 must be a positive number, got inf" % summary
    assert not (tmp_path / "c").exists()


# --- cameras ------------------------------------------------------------------------------

CAMERA_HEADER = "camera,width_px,height_px,pixel_size_mm,c_mm\n"


@pytest.mark.parametrize("row, message", [
    ("D7500_18mm,6000,4000,0.0039,1e300",
     "field 'c_mm': camera 'D7500_18mm': 1e+300 mm is not plausible (0.5 to 10000 mm)"),
    ("D7500_18mm,6000,4000,1e-300,18",
     "field 'pixel_size_mm': camera 'D7500_18mm': 1e-300 mm is not plausible (0.0003 to 1 mm)"),
    ("D7500_18mm,1000000000000000,4000,0.0039,18",
     "field 'width_px': camera 'D7500_18mm': 1e+15 px is not a plausible photo side (1 to "
     "100000 px)"),
    ("D7500_18mm,6000,4000,3.9,18",
     "field 'pixel_size_mm': camera 'D7500_18mm': 3.9 mm looks 1000× too large (typed in "
     "micrometres? that is 0.0039 mm)"),
    ("D7500_18mm,6000,4000,0.0039,0.018",
     "field 'c_mm': camera 'D7500_18mm': 0.018 mm looks 1000× too small (typed in metres? that "
     "is 18 mm)"),
    ("D7500_18mm,6000,4000,0.0039,0.6",
     "field 'c_mm': camera 'D7500_18mm': 0.6 mm looks 1000× too small (typed in metres? that "
     "is 600 mm)"),
    ("D7500_18mm,600,400,0.0039,9000",
     "camera 'D7500_18mm': a sensor 2.34 mm wide behind c = 9000 mm sees 0.0149°, which no "
     "frame camera does: check pixel_size_mm and c_mm"),
])
def test_implausible_camera_is_named_in_one_line(capsys, tmp_path, row, message):
    """c = 1e300, a pixel of 1e-300 mm or a width of 10¹⁵ px (LinAlgError or a
    broadcast error), a pixel size typed in µm or c in metres (60 warning
    lines about photos and targets): one line naming the value and, where
    one exists, the factor that makes it plausible."""
    cams = tmp_path / "cameras.csv"
    cams.write_text(CAMERA_HEADER + row + "\n")
    assert error(capsys, "adjust", "--cameras", cams, "--images", os.path.join(EX, "images.csv"),
                 "--observations", os.path.join(EX, "observations.csv"),
                 "--out", tmp_path / "o") == "%s:2: %s" % (cams, message)
    assert not (tmp_path / "o").exists()


def test_implausible_camera_refused_by_the_engine_itself():
    """A network from the site (no cameras file) is checked by ``adjust``."""
    from rockphoto_plugin.core.adjustment import adjust
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.project_files import read_network

    net = read_network(*[os.path.join(EX, n + ".csv")
                         for n in ("cameras", "images", "observations")])
    net.cameras[0].pixel_size_mm = 3.9
    with pytest.raises(InputError) as err:
        adjust(net)
    assert str(err.value) == ("field 'pixel_size_mm': camera 'D7500_18mm': 3.9 mm looks 1000× "
                              "too large (typed in micrometres? that is 0.0039 mm)")


# --- cancelled and killed runs ----------------------------------------------------------------

STOPPED_IN_ADJUST = """
import sys, time
import rockphoto_plugin.core.jobs as jobs

def adjust(*args, **kwargs):
    print("adjusting", flush=True)
    time.sleep(120)

jobs.adjust = adjust
from rockphoto_plugin import cli
sys.exit(cli.main(sys.argv[1:]))
"""


@pytest.mark.parametrize("signum", ["SIGINT", "SIGTERM"])
def test_ctrl_c_is_one_line_and_nothing_is_written(tmp_path, signum):
    """Ctrl-C gave a 37-line KeyboardInterrupt traceback: now one line, status
    130, the earlier result in --out as it was and no temporary file left."""
    import signal
    out = tmp_path / "result"
    out.mkdir()
    (out / "points.csv").write_text("earlier\n")
    p = subprocess.Popen([sys.executable, "-c", STOPPED_IN_ADJUST, "adjust", "--cameras",
                          os.path.join(EX, "cameras.csv"), "--images",
                          os.path.join(EX, "images.csv"), "--observations",
                          os.path.join(EX, "observations.csv"), "--out", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
    try:
        assert p.stdout.readline().strip() == "adjusting"
        p.send_signal(getattr(signal, signum))
        _, err = p.communicate(timeout=60)
    finally:
        p.kill()
    assert p.returncode == 130
    assert err.splitlines() == ["rockphoto: cancelled, nothing written"]
    assert sorted(os.listdir(tmp_path)) == ["result"]
    assert os.listdir(out) == ["points.csv"] and (out / "points.csv").read_text() == "earlier\n"


KILLED_IN_STAGE = """
import sys, time
from rockphoto_plugin.core.outputs import staged_folder
with staged_folder(sys.argv[1]) as stage:
    open(stage + "/points.csv", "w").write("half")
    print("staged", flush=True)
    time.sleep(120)
"""


def test_killed_pipeline_stage_is_removed_by_the_next_run(capsys, tmp_path):
    """A pipeline killed (SIGKILL: no clean-up possible) left its hidden
    staging folder beside --out for ever; the next run into the same --out
    removes it (a stage of a run still going is kept)."""
    from rockphoto_plugin.core.outputs import staged_folder
    out = tmp_path / "result"
    runs = []
    for _ in range(2):
        runs.append(subprocess.Popen([sys.executable, "-c", KILLED_IN_STAGE, str(out)],
                                     stdout=subprocess.PIPE, text=True, env=ENV))
        assert runs[-1].stdout.readline().strip() == "staged"
    try:
        runs[0].kill()
        runs[0].wait(timeout=60)
        assert len([n for n in os.listdir(tmp_path) if n.startswith(".result.")]) == 2
        with staged_folder(str(out)) as stage:
            open(os.path.join(stage, "points.csv"), "w").write("whole")
        left = [n for n in os.listdir(tmp_path) if n.startswith(".result.")]
        assert left == [n for n in left if ("stage-%d." % runs[1].pid) in n] and len(left) == 1
        assert (out / "points.csv").read_text() == "whole"
    finally:
        for p in runs:
            p.kill()
            p.wait(timeout=60)


# --- outputs onto what is not a file -----------------------------------------------------------

def test_out_onto_a_fifo_or_a_device_is_refused(capsys, tmp_path):
    """--out onto a FIFO (or /dev/null, for root) replaced it by a file."""
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    series = tmp_path / "series.csv"
    series.write_text("time,displacement_m\n" + "".join("%d,%.4f\n" % (k, 0.001 * k)
                                                        for k in range(10)))
    for out, kind in ((fifo, "a named pipe (FIFO)"), ("/dev/null", "a device")):
        if not os.path.exists(out):
            continue
        assert error(capsys, "forecast", "--series", series, "--out", out) == \
            "%s: field '--out': is %s: a result would replace it; give the path of a file or " \
            "folder" % (out, kind)
        assert error(capsys, "plan", "--design", tmp_path / "none.json", "--out", out) == \
            "%s: field '--out': is %s: a result would replace it; give the path of a file or " \
            "folder" % (out, kind)
    import stat
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    if os.path.exists("/dev/null"):
        assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.outputs import write_file
    with pytest.raises(InputError):                 # the writers refuse it too (GUI, Processing)
        write_file(str(fifo), "x")
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def test_forecast_bootstrap_too_large(capsys, tmp_path):
    """--bootstrap 10**12 tried an 87 TiB allocation."""
    series = tmp_path / "series.csv"
    series.write_text("time,displacement_m\n" + "".join("%d,%.4f\n" % (k, 0.001 * k)
                                                        for k in range(10)))
    assert error(capsys, "forecast", "--series", series, "--bootstrap", 10 ** 12, "--out",
                 tmp_path / "f.json") == ("field '--bootstrap': at most 100000 replicates, not "
                                          "1000000000000 (they would not fit in the memory)")
    assert not (tmp_path / "f.json").exists()


def test_adjust_into_an_earlier_pipeline_result(capsys, tmp_path):
    """adjust into a pipeline's folder left that pipeline's observations,
    scale bars and matching report beside the new results (a folder mixing
    two runs); refused, unless the folder's own observations are adjusted."""
    import shutil
    out = tmp_path / "pipeline_result"
    out.mkdir()
    shutil.copy(os.path.join(EX, "observations.csv"), out)
    shutil.copy(os.path.join(EX, "scalebars.csv"), out)
    (out / "matching.json").write_text("{}\n")
    (out / "points.csv").write_text("earlier\n")
    before = digest(out)
    args = ["adjust", "--cameras", os.path.join(EX, "cameras.csv"), "--images",
            os.path.join(EX, "images.csv")]
    assert error(capsys, *args, "--observations", os.path.join(EX, "observations.csv"),
                 "--out", out) == (
        "%s: field '--out': holds an earlier pipeline's result (observations.csv, "
        "scalebars.csv, matching.json) that this adjustment would not replace, so the folder "
        "would mix two runs: give another --out, or that folder's observations.csv as "
        "--observations" % out)
    assert digest(out) == before
    assert "(scalebars.csv)" in error(capsys, *args, "--observations", out / "observations.csv",
                                      "--out", out)
    assert digest(out) == before
    rc, _, _ = run(capsys, *args, "--observations", out / "observations.csv", "--scalebars",
                   out / "scalebars.csv", "--out", out)
    assert rc == 0 and (out / "points.csv").read_text() != "earlier\n"


# --- names that are formulas ----------------------------------------------------------------

def test_target_name_starting_with_equals_is_not_a_formula(capsys, tmp_path):
    """A target named ``=HYPERLINK(...)`` was written as it is into the CSV
    results (a spreadsheet runs it); it is written with a leading apostrophe,
    read back by rockphoto as the same name, and numbers keep their sign."""
    import csv
    formula = '=HYPERLINK("http://x.invalid","T0001")'
    obs = (tmp_path / "observations.csv")
    text = open(os.path.join(EX, "observations.csv"), encoding="utf-8").read()
    obs.write_text(text.replace(",T0001,", ",\"%s\"," % formula.replace('"', '""')).replace(
        ",T0002,", ",@T0002,"), encoding="utf-8")
    out = tmp_path / "o"
    rc, _, _ = run(capsys, "adjust", "--cameras", os.path.join(EX, "cameras.csv"), "--images",
                   os.path.join(EX, "images.csv"), "--observations", obs, "--out", out)
    assert rc == 0
    rows = list(csv.reader(open(out / "points.csv", encoding="utf-8")))
    names = [r[0] for r in rows[1:]]
    assert "'" + formula in names and "'@T0002" in names
    assert not any(c.startswith(("=", "+", "@")) for r in rows for c in r)
    assert any(c.startswith("-") for r in rows[1:] for c in r[1:4])     # negative numbers stay
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    assert {formula, "@T0002"} <= set(read_epoch(str(out)).targets)


# --- export with a comparison of other epochs -----------------------------------------------

def test_export_with_a_comparison_of_other_epochs(capsys, tmp_path):
    """A comparison made from other epochs than --epochs was written into the
    map without a word (its arrows beside epochs they do not belong to)."""
    eps, _ = dsim.scenario(seed=1, days=(0, 15, 30))
    for k, ep in enumerate(eps):
        write_epoch(str(tmp_path / ("e%d" % k)), ep)
    e0, e1, e2 = (tmp_path / ("e%d" % k) for k in range(3))
    assert run(capsys, "compare", "--reference", e0, "--epoch", e1, "--out",
               tmp_path / "cmp")[0] == 0
    out = tmp_path / "map.gpkg"
    assert error(capsys, "export", "--epochs", e0, e2, "--compare", tmp_path / "cmp",
                 "--out", out) == (
        "%s: field '--compare': the comparison was made from other epochs than --epochs "
        "(compared, not exported: %s; exported, not compared: %s): give the comparison's "
        "epochs or compare these" % (tmp_path / "cmp", e1, e2))
    assert not out.exists()
    assert run(capsys, "export", "--epochs", e0, e1, "--compare", tmp_path / "cmp",
               "--out", out)[0] == 0


# --- geometry that cannot make a network -----------------------------------------------------

def _write_network(folder, net):
    """cameras.csv, images.csv and observations.csv of a simulated network."""
    folder.mkdir()
    cam = net.cameras[0]
    (folder / "cameras.csv").write_text(
        "camera,width_px,height_px,pixel_size_mm,c_mm\n%s,%d,%d,%r,%r\n"
        % (cam.name, cam.width_px, cam.height_px, cam.pixel_size_mm, cam.c))
    (folder / "images.csv").write_text("image,camera\n" + "".join(
        "%s,%s\n" % (n, cam.name) for n in net.image_names))
    (folder / "observations.csv").write_text("image,target,col_px,row_px\n" + "".join(
        "%s,%s,%.4f,%.4f\n" % (net.image_names[i], net.target_names[t], c, r)
        for i, t, (c, r) in zip(net.obs_image, net.obs_target, net.obs_px)))
    return [folder / (n + ".csv") for n in ("cameras", "images", "observations")]


def _adjust_error(capsys, files, tmp_path):
    """The one line of an adjustment that cannot be made (exit status 3)."""
    cams, images, obs = files
    rc, _, err = run(capsys, "adjust", "--cameras", cams, "--images", images, "--observations",
                     obs, "--out", tmp_path / "o")
    assert rc == 3 and len(err) == 1 and err[0].startswith("rockphoto: adjustment failed: "), \
        (rc, err)
    return err[0][len("rockphoto: adjustment failed: "):]


def test_two_disconnected_photo_blocks_are_named(capsys, tmp_path):
    """Two blocks of 15 photos sharing no target: one block was dropped photo
    by photo ("sees too few oriented targets") although each photo sees ~55
    targets; now the network is said to fall apart, with each part's photos."""
    from rockphoto_plugin.core import simulate as sim
    from rockphoto_plugin.core.network import Network
    a = sim.slope(seed=1, n_scalebars=0).network
    b = sim.slope(seed=2, n_scalebars=0).network
    n = a.n_images
    net = Network(a.cameras, a.image_names + ["B_" + k for k in b.image_names],
                  np.r_[a.image_camera, b.image_camera],
                  a.target_names + ["B" + k for k in b.target_names],
                  np.r_[a.obs_image, b.obs_image + n], np.r_[a.obs_target, b.obs_target
                                                             + a.n_targets],
                  np.r_[a.obs_px, b.obs_px], np.r_[a.obs_sigma_px, b.obs_sigma_px])
    assert np.bincount(net.obs_image).min() >= 40
    line = _adjust_error(capsys, _write_network(tmp_path / "in", net), tmp_path)
    assert line.startswith("the network falls apart into 2 parts that cannot be joined (the "
                           "first two share 0 target(s)): ["), line
    assert "B_IMG_001, B_IMG_002, B_IMG_003, B_IMG_004, B_IMG_005, B_IMG_006 … (15 photos)" \
        in line and "[IMG_001, IMG_002, IMG_003, IMG_004, IMG_005, IMG_006 … (15 photos)]" \
        in line, line
    assert line.endswith("; adjust each part on its own, or add photos that see targets of "
                         "both")
    assert not (tmp_path / "o").exists()


def test_all_photos_from_one_camera_position_are_refused(capsys, tmp_path):
    """Twelve photos turned about one tripod position (the lens not yet
    calibrated): the bundle ran 60 iterations to "NOT converged"; now the
    geometry is named."""
    from rockphoto_plugin.core import simulate as sim
    rng = np.random.default_rng(1)
    pts = np.c_[rng.uniform(-30, 30, 60), rng.uniform(-20, 20, 60), rng.normal(0, 1, 60)]
    cam = sim._camera()
    eo = np.array([sim.look_at((0, -22, 50), (ax, ay, 0), roll=roll) for ax in (-10, 0, 10)
                   for ay in (-5, 5) for roll in (0, np.pi / 2)])
    net, _ = sim.observe([cam], np.zeros(len(eo), int), eo, pts, 0.1, rng)
    line = _adjust_error(capsys, _write_network(tmp_path / "in", net), tmp_path)
    assert line.startswith("all photos seem taken from one camera position (photos 'IMG_0"), line
    assert line.endswith("the targets cannot be intersected; take the photos from two or more "
                         "positions some distance apart"), line
    # a few metres between the positions: adjusted as before
    eo[::2, 0] += 3.0
    net, _ = sim.observe([cam], np.zeros(len(eo), int), eo, pts, 0.1, rng)
    cams, images, obs = _write_network(tmp_path / "moved", net)
    rc, _, _ = run(capsys, "adjust", "--cameras", cams, "--images", images, "--observations",
                   obs, "--out", tmp_path / "o2")
    assert rc == 0
