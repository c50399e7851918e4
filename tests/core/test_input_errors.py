"""Every bad input gives its own clear message naming file, line and field;
weak networks give warnings naming the photo/target; an unsolvable network
an AdjustmentError; a failed run never spoils an earlier result."""
import os

import numpy as np
import pytest

from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.errors import AdjustmentError, InputError
from rockphoto_plugin.core.jobs import run_adjust
from rockphoto_plugin.core.project_files import read_network
from rockphoto_plugin.core.results_files import adjustment_files

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = ("cameras", "images", "observations", "scalebars")


@pytest.fixture(scope="module")
def texts():
    out = {}
    for name in FILES:
        with open(os.path.join(EXAMPLE, name + ".csv"), encoding="utf-8") as fh:
            out[name] = fh.read()
    return out


def write(tmp_path, texts, **changes):
    """Write the example with some files replaced; returns {name: path}."""
    paths = {}
    for name in FILES + ("control",):
        text = changes.get(name, texts.get(name))
        if text is None:
            continue
        p = tmp_path / (name + ".csv")
        if isinstance(text, bytes):
            p.write_bytes(text)
        else:
            p.write_text(text, encoding="utf-8")
        paths[name] = str(p)
    return paths


def read(paths, sigma_px=0.1):
    return read_network(paths["cameras"], paths["images"], paths["observations"],
                        paths.get("scalebars"), paths.get("control"), sigma_px)


def replace_line(text, lineno, new):
    lines = text.splitlines()
    lines[lineno - 1] = new
    return "\n".join(lines) + "\n"


def check(exc, path, line, field, words):
    e = exc.value
    assert os.path.basename(str(e.path)) == os.path.basename(path)
    assert e.line == line
    assert e.field == field
    msg = str(e)
    assert "\n" not in msg
    assert msg.startswith(str(e.path) + (":%d" % line if line else ""))
    if field:
        assert "field '%s'" % field in msg
    for w in words:
        assert w in msg, msg


def test_example_reads(tmp_path, texts):
    net = read(write(tmp_path, texts))
    assert net.n_images == 15 and net.n_targets == 60 and len(net.scalebars) == 2
    assert net.epoch() == "2026-10-01T10:00:00+09:00"


def test_missing_file(tmp_path, texts):
    paths = write(tmp_path, texts)
    os.remove(paths["images"])
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["images"], None, None, ["file not found"])


def test_missing_column(tmp_path, texts):
    cams = texts["cameras"].replace("pixel_size_mm", "pixel_mm")
    paths = write(tmp_path, texts, cameras=cams)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["cameras"], 1, "pixel_size_mm", ["missing column"])


def test_non_numeric_value(tmp_path, texts):
    lines = texts["observations"].splitlines()
    f = lines[4].split(",")
    f[3] = "abc"
    obs = replace_line(texts["observations"], 5, ",".join(f))
    paths = write(tmp_path, texts, observations=obs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], 5, "row_px", ["'abc' is not a number"])


@pytest.mark.parametrize("value", ["0", "-0.0039"])
def test_nonpositive_pixel_size(tmp_path, texts, value):
    cams = replace_line(texts["cameras"], 2, "D7500_18mm,6000,4000,%s,18.0" % value)
    paths = write(tmp_path, texts, cameras=cams)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["cameras"], 2, "pixel_size_mm", ["must be positive"])


def test_unknown_camera_in_images(tmp_path, texts):
    imgs = replace_line(texts["images"], 4, "IMG_003,Canon_R5,2026-10-01T10:00:00+09:00")
    paths = write(tmp_path, texts, images=imgs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["images"], 4, "camera", ["'Canon_R5'", "not in the cameras file"])


def test_unknown_image_in_observations(tmp_path, texts):
    obs = texts["observations"] + "IMG_999,T0001,100.0,200.0\n"
    n = len(obs.splitlines())
    paths = write(tmp_path, texts, observations=obs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], n, "image", ["'IMG_999'", "not in the images file"])


def test_duplicate_observation(tmp_path, texts):
    second = texts["observations"].splitlines()[1]
    obs = texts["observations"] + second + "\n"
    n = len(obs.splitlines())
    paths = write(tmp_path, texts, observations=obs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], n, "target", ["measured twice", "first on line 2"])


@pytest.mark.parametrize("col,row,field", [("6000.2", "100", "col_px"), ("-1", "100", "col_px"),
                                           ("100", "4000", "row_px")])
def test_pixel_outside_photo(tmp_path, texts, col, row, field):
    obs = replace_line(texts["observations"], 3, "IMG_001,T0002,%s,%s" % (col, row))
    paths = write(tmp_path, texts, observations=obs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], 3, field, ["outside photo 'IMG_001'"])


def test_unknown_target_in_scalebars(tmp_path, texts):
    bars = texts["scalebars"] + "T0001,T9999,10.0,0.001\n"
    paths = write(tmp_path, texts, scalebars=bars)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["scalebars"], 4, "to", ["'T9999'", "no image observation"])


def test_unseen_control_point_warns_and_is_left_out(tmp_path, texts):
    """A control point no photo sees is not fatal (issue 8): it is named,
    with its file and line, and the others are used."""
    ctrl = "target,X,Y,Z,sX,sY,sZ\nT0001,1,2,3,0,0,0\nTX,1,2,3,0,0,0\n"
    paths = write(tmp_path, texts, control=ctrl)
    net = read(paths)
    assert [net.target_names[t] for t in net.control_target] == ["T0001"]
    assert any("line 3" in w and "'TX'" in w and "in no photo" in w for w in net.read_warnings)
    only = write(tmp_path, texts, control="target,X,Y,Z\nTX,1,2,3\n")
    with pytest.raises(InputError, match="none of the control points is in a photo"):
        read(only)


def test_negative_control_sigma(tmp_path, texts):
    ctrl = "target,X,Y,Z,sX,sY,sZ\nT0001,1,2,3,0,-1,0\n"
    paths = write(tmp_path, texts, control=ctrl)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["control"], 2, "sy", ["negative"])


def test_bad_iso_date(tmp_path, texts):
    imgs = replace_line(texts["images"], 3, "IMG_002,D7500_18mm,2026-13-45")
    paths = write(tmp_path, texts, images=imgs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["images"], 3, "epoch", ["'2026-13-45'", "ISO 8601"])


def test_bad_calib_name(tmp_path, texts):
    paths = write(tmp_path, texts)
    with pytest.raises(InputError) as e:
        run_adjust(paths["cameras"], paths["images"], paths["observations"],
                   str(tmp_path / "out"), calib="c,xp,k7")
    assert e.value.field == "--calib"
    assert "unknown interior parameter 'k7'" in str(e.value)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("content", ["", "\n\n", "# only a comment\n"])
def test_empty_file(tmp_path, texts, content):
    paths = write(tmp_path, texts, observations=content)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], None, None, ["empty"])


def test_header_only_file(tmp_path, texts):
    paths = write(tmp_path, texts, observations="image,target,col_px,row_px\n")
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["observations"], None, None, ["no observation"])


def test_non_utf8_file(tmp_path, texts):
    imgs = texts["images"].replace("IMG_005", "IMG_\u00e9t\u00e9").encode("latin-1")
    paths = write(tmp_path, texts, images=imgs)
    with pytest.raises(InputError) as e:
        read(paths)
    check(e, paths["images"], None, None, ["neither UTF-8 nor Shift_JIS"])


def test_utf8_bom_and_extra_columns_accepted(tmp_path, texts):
    cams = "\ufeff" + texts["cameras"].replace("c_mm", "c_mm,comment").rstrip("\n") + ",hello\n"
    paths = write(tmp_path, texts, cameras=cams)
    assert read(paths).cameras[0].c == 18.0


def test_control_datum_without_control_file(tmp_path, texts):
    paths = write(tmp_path, texts)
    with pytest.raises(AdjustmentError, match="control datum needs control points"):
        run_adjust(paths["cameras"], paths["images"], paths["observations"],
                   str(tmp_path / "out"), datum="control")


# --- weak and unsolvable networks --------------------------------------------------

@pytest.fixture(scope="module")
def example_net():
    return read_network(*(os.path.join(EXAMPLE, n + ".csv") for n in FILES))


def test_photo_with_too_few_points_warns(example_net):
    net = example_net
    j = net.image_names.index("IMG_007")
    keep = np.ones(net.n_obs, bool)
    keep[np.flatnonzero(net.obs_image == j)[4:]] = False        # 4 targets left
    r = adjust(net.subset(keep))
    assert any("photo 'IMG_007'" in w and "only 4 target" in w for w in r.warnings), r.warnings
    assert not r.image_used[j]
    images_csv = adjustment_files(r)["images.csv"].splitlines()
    assert "IMG_007" not in [row.split(",")[0] for row in images_csv]


def test_point_with_one_ray_warns(example_net):
    net = example_net
    t = net.target_names.index("T0033")
    obs = np.flatnonzero(net.obs_target == t)
    keep = np.ones(net.n_obs, bool)
    keep[obs[1:]] = False
    r = adjust(net.subset(keep))
    assert any("target 'T0033'" in w and "one photo" in w for w in r.warnings), r.warnings
    assert not r.point_used[t]


def test_unsolvable_network_raises(example_net):
    net = example_net
    # two photos only, sharing fewer than 8 targets: nothing can be oriented
    keep = np.isin(net.obs_image, [0, 14])
    common = np.intersect1d(net.obs_target[net.obs_image == 0], net.obs_target[net.obs_image == 14])
    keep &= ~((net.obs_image == 14) & np.isin(net.obs_target, common[5:]))
    with pytest.raises(AdjustmentError) as e:
        adjust(net.subset(keep))
    assert "photo" in str(e.value)
    # every photo has fewer than 6 targets
    keep = np.zeros(net.n_obs, bool)
    for j in range(net.n_images):
        keep[np.flatnonzero(net.obs_image == j)[:4]] = True
    with pytest.raises(AdjustmentError, match="no usable observation"):
        adjust(net.subset(keep))


def test_unknown_datum_raises(example_net):
    with pytest.raises(AdjustmentError, match="unknown datum 'G2'"):
        adjust(example_net, datum="G2")


# --- a failed run does not spoil the output folder ---------------------------------

def test_failed_run_leaves_earlier_results_intact(tmp_path, texts):
    good = write(tmp_path, texts)
    out = tmp_path / "out"
    run_adjust(good["cameras"], good["images"], good["observations"], str(out),
               scalebars=good["scalebars"])
    before = {p: (out / p).read_bytes() for p in sorted(os.listdir(out))}
    assert set(before) == {"points.csv", "points_cov.csv", "cameras.csv", "images.csv",
                           "residuals.csv", "summary.json"}
    bad_dir = tmp_path / "bad"
    bad_dir.mkdir()
    bad = write(bad_dir, texts, observations=texts["observations"] + "IMG_001,T0100,1e9,2\n")
    with pytest.raises(InputError):
        run_adjust(bad["cameras"], bad["images"], bad["observations"], str(out))
    with pytest.raises(AdjustmentError):
        run_adjust(good["cameras"], good["images"], good["observations"], str(out),
                   datum="control")
    after = {p: (out / p).read_bytes() for p in sorted(os.listdir(out))}
    assert after == before                      # same names (no temp files) and bytes


def test_scale_bar_file_checks(tmp_path, texts):
    """A bar listed twice (either way round) is refused; a header-only file
    is refused; semicolon-separated columns get a hint."""
    twice = "from,to,length_m,sigma_m\nT0038,T0017,63.8291,0.001\nT0017,T0038,63.8291,0.001\n"
    with pytest.raises(InputError, match="listed twice") as e:
        read(write(tmp_path, texts, scalebars=twice))
    assert e.value.line == 3
    with pytest.raises(InputError, match="no scale bar listed"):
        read(write(tmp_path, texts, scalebars="from,to,length_m,sigma_m\n"))
    with pytest.raises(InputError, match="separated by commas"):
        read(write(tmp_path, texts, scalebars="from;to;length_m;sigma_m\nT0038;T0017;63.8;0.001\n"))
    # two lengths between the same targets are kept for the adjustment to test
    two = "from,to,length_m,sigma_m\nT0038,T0017,63.8291,0.001\nT0038,T0017,50,0.001\n"
    assert len(read(write(tmp_path, texts, scalebars=two)).scalebars) == 2
