"""Issue 20: additional lens parameters chosen by the data, the residual-pattern
test and the split check, on simulated two-body panels with known lens errors."""
import numpy as np
import pytest

from rockphoto_plugin.core import adjustment, camera_model as cm, simulate as sim, split_check
from rockphoto_plugin.core.deformation.alignment import fit_similarity
from rockphoto_plugin.core.errors import AdjustmentError

AFFINITY = ((-8e-5, -4e-5), (-4e-5, 3e-5))          # b1, b2 of the two bodies (issue 20)
SMOOTH = {"x40": 3e-7, "y04": -3e-7, "x31": 2e-7}   # ~0.05 px at the corners, not Brown


def two_body(seed=0, b=((0, 0), (0, 0)), poly=None, n_photos=40, sigma_px=0.02):
    """A coded panel photographed by two bodies of one model (alternating
    photos); the start values are the nominal lens (no b, no polynomial)."""
    s = sim.panel(seed=seed, n_photos=n_photos, sigma_px=sigma_px)
    ref = s.network.cameras[0]
    cams = []
    for k in range(2):
        p = ref.params.copy()
        p[8], p[9] = b[k]
        for name, value in (poly or {}).items():
            p[cm.INTERIOR_PARAMS.index(name)] = value
        cams.append(cm.Camera("body%d" % (k + 1), ref.width_px, ref.height_px,
                              ref.pixel_size_mm, p))
    truth_params = [c.params.copy() for c in cams]
    net, used = sim.observe(cams, np.arange(n_photos) % 2, s.true_eo, s.true_points, sigma_px,
                            np.random.default_rng(seed + 100))
    for c in net.cameras:
        c.params[8:] = 0.0
    return net, s.true_points[used], truth_params


def truth_ratio(result, truth):
    """The true error over the stated σ (after a similarity: a free network)."""
    u = result.well_determined & result.point_used
    x = result.state.points[u]
    tr = fit_similarity(x, truth[u])
    return split_check.error_ratio(x, tr.apply(truth[u]), result.precision.point_cov[u])[0]


def by_camera(net, result):
    calib = ",".join(result.free_params)
    return split_check.split_check(net, "camera",
                                   lambda part: adjustment.adjust(part, calib=calib), result)


def _pattern_warnings(result):
    return [w for w in result.warnings if "systematic pattern" in w]


@pytest.fixture(scope="module")
def clean():
    return two_body()


@pytest.fixture(scope="module")
def smooth():
    return two_body(b=AFFINITY, poly=SMOOTH)


def test_clean_network_adds_nothing_and_warns_nothing(clean):
    net, truth, _ = clean
    for model in ("default", "extended"):
        r = adjustment.adjust(net, calib=model)
        assert not any(p in r.free_params for p in ("b1", "b2") + cm.POLY_PARAMS), model
        assert [g["kept"] for g in r.lens_model["groups"]] == [False] * len(
            cm.CALIB_MODELS[model][1])
        assert not _pattern_warnings(r)
        assert 0.85 <= truth_ratio(r, truth) <= 1.15
    check = by_camera(net, r)
    assert 0.85 <= check.ratio <= 1.2
    assert check.groups == [["body1"], ["body2"]] and check.n_common > 100


def test_affinity_found_by_default_and_missed_by_brown():
    net, truth, _ = two_body(b=AFFINITY)
    brown = adjustment.adjust(net, calib="brown")
    assert by_camera(net, brown).ratio > 1.5          # a lens term missing: the split check says so
    assert truth_ratio(brown, truth) > 1.3
    r = adjustment.adjust(net)                         # the default model
    assert {"b1", "b2"} <= set(r.free_params)
    assert r.lens_model["groups"][0]["kept"] and r.lens_model["groups"][0]["p"] < 1e-3
    assert any("lens model: b estimated" in w for w in r.warnings)
    assert 0.85 <= truth_ratio(r, truth) <= 1.15
    assert 0.8 <= by_camera(net, r).ratio <= 1.2
    assert r.summary()["lens_model"]["estimated"] == list(r.free_params)


def test_extended_model_recovers_a_smooth_deformation(smooth):
    net, truth, truth_params = smooth
    default = adjustment.adjust(net)
    warned = _pattern_warnings(default)
    assert warned and "body1" in warned[0] and "extended" in warned[0]
    assert truth_ratio(default, truth) > 1.3
    r = adjustment.adjust(net, calib="extended")
    assert set(cm.PARAM_GROUPS["poly4"]) <= set(r.free_params)
    assert not _pattern_warnings(r)
    assert 0.85 <= truth_ratio(r, truth) <= 1.15
    assert 0.8 <= by_camera(net, r).ratio <= 1.2
    # the true coefficients within 4σ of the estimates (body 1)
    free = list(r.free_params)
    for name, value in SMOOTH.items():
        i, k = cm.INTERIOR_PARAMS.index(name), free.index(name)
        sigma = np.sqrt(r.precision.interior_cov[0][k, k])
        assert abs(r.state.interior[0, i] - value) < 4 * sigma, name
    summary = r.summary()
    assert {g["group"]: g["kept"] for g in summary["lens_model"]["groups"]}["poly4"]
    assert summary["residual_pattern"][0]["flagged_cells"] == 0


def test_pattern_test_names_the_camera_and_region(smooth):
    net, _, _ = smooth
    r = adjustment.adjust(net, calib="brown")
    pats = {p.camera: p for p in r.residual_pattern}
    assert pats["body1"].flagged.sum() >= 3
    assert pats["body1"].largest_px > 0.02
    text = _pattern_warnings(r)[0]
    assert "camera 'body1'" in text and "b1,b2" in text


def test_split_check_refuses_one_group(clean):
    net, _, _ = clean
    one = net.subset(net.image_camera[net.obs_image] == 0)
    r = adjustment.adjust(one, calib="brown")
    with pytest.raises(AdjustmentError, match="at least two groups"):
        split_check.split_check(one, "camera", lambda n: adjustment.adjust(n), r)
    with pytest.raises(AdjustmentError, match="unknown split-check key"):
        split_check.photo_groups(one, "colour")


def test_split_by_station_alternates_stations(clean):
    net, _, _ = clean
    r = adjustment.adjust(net, calib="brown")
    parts, groups = split_check.split(net, "station", r)
    assert len(groups[0]) >= 2 and len(groups[1]) >= 2
    assert not set(parts[0]) & set(parts[1])


def test_cli_split_check_and_lens_model(tmp_path):
    import json
    import os
    import subprocess
    import sys
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    ex = os.path.join(root, "examples", "slope")

    def cli(out, *extra):
        return subprocess.run(
            [sys.executable, "-m", "rockphoto_plugin.cli", "adjust",
             "--cameras", os.path.join(ex, "cameras.csv"),
             "--images", os.path.join(ex, "images.csv"),
             "--observations", os.path.join(ex, "observations.csv"), *extra,
             "--out", str(out)], cwd=root, env=dict(os.environ, PYTHONPATH=root),
            capture_output=True, text=True, timeout=300)
    p = cli(tmp_path / "st", "--split-check", "station")
    assert p.returncode == 0, p.stderr
    s = json.load(open(tmp_path / "st" / "summary.json"))
    assert s["lens_model"]["model"] == "default"
    assert s["split_check"]["key"] == "station" and s["split_check"]["common_targets"] > 20
    assert "split check by station" in p.stdout and "lens model default" in p.stdout
    p = cli(tmp_path / "cam", "--split-check", "camera")    # one camera: refused, nothing written
    assert p.returncode != 0 and "at least two groups" in p.stderr
    assert len(p.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "cam").exists()
