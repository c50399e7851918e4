"""Detection accuracy on rendered photos with known truth (seed 4.1.2)."""
import numpy as np
import pytest

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.targets.detection import detect_targets
from rockphoto_plugin.core.targets.evaluation import score, simple_blob_detect

from target_views import view


def _truth(tr):
    return (np.array([t["col_area_px"] for t in tr]), np.array([t["row_area_px"] for t in tr]))


def test_renderer_truth_is_the_image_centroid(camera):
    """The truth is the continuous area centroid of the imaged dot; the
    rendered image's own centroid follows it to a few thousandths of a pixel
    (the blur is applied after the pixel integration, so the sharp edge
    aliases a little)."""
    sc = R.flat_panel_scene(5, 4, 0.1, 0.015)
    sc.surface.texture = 0
    img, tr = R.render_photo(sc, camera, view(3), noise=0, blur_px=1.0, vignetting=0,
                             bit_depth=0, exposure=1)
    d = []
    for t in tr:
        c, r = int(round(t["col_area_px"])), int(round(t["row_area_px"]))
        h = int(t["diameter_px"]) + 5
        w = img[r - h:r + h + 1, c - h:c + h + 1] - sc.surface.albedo_mean
        cc, rr = np.meshgrid(np.arange(c - h, c + h + 1), np.arange(r - h, r + h + 1))
        d.append(((w * cc).sum() / w.sum() - t["col_area_px"],
                  (w * rr).sum() / w.sum() - t["row_area_px"]))
    d = np.array(d)
    assert np.sqrt(np.mean(d ** 2)) < 0.003 and np.abs(d).max() < 0.006, d


@pytest.mark.parametrize("radius,polarity", [(0.006, "bright"), (0.012, "bright"),
                                             (0.02, "bright"), (0.012, "dark")])
def test_accuracy_recall_false(camera, radius, polarity):
    errs, errs_e, found, ntrue, false = [], [], 0, 0, 0
    for k in range(2):
        sc = R.flat_panel_scene(9, 7, 0.08, radius, polarity=polarity, seed=k)
        img, tr = R.render_photo(sc, camera, view(k, 1.0 if radius > 0.015 else 1.2),
                                 noise=0.01, blur_px=0.8, seed=k, polarity=polarity)
        tc, trw = _truth(tr)
        ts = detect_targets(img, polarity)
        s = score(ts.col, ts.row, tc, trw)
        se = score(ts.col_ellipse, ts.row_ellipse, tc, trw)
        errs.append(s["errors"])
        errs_e.append(se["errors"])
        found += s["found"]
        ntrue += s["n_true"]
        false += s["false"]
        # the per-target sigma is of the right size (noise propagation of eq. 4.1.1)
        assert 0.002 < np.median(ts.sigma) < 0.05
        assert np.all(ts.size_ok)
    rms = np.sqrt(np.mean(np.concatenate(errs) ** 2))
    rms_e = np.sqrt(np.mean(np.concatenate(errs_e) ** 2))
    assert found / ntrue >= 0.99
    assert false <= 0.01 * ntrue
    assert rms <= 0.025, rms          # 2-D RMS; noise-limited at 7 px (σ ≈ 0.013 px/axis)
    assert rms_e <= 0.018, rms_e


def test_peer_simple_blob_detector_is_less_accurate_on_large_targets(camera):
    sc = R.flat_panel_scene(9, 7, 0.08, 0.02, seed=0)
    img, tr = R.render_photo(sc, camera, view(0, 1.0), noise=0.01, blur_px=0.8, seed=0)
    tc, trw = _truth(tr)
    ts = detect_targets(img)
    bc, br = simple_blob_detect(img)
    ours, peer = score(ts.col_ellipse, ts.row_ellipse, tc, trw), score(bc, br, tc, trw)
    assert peer["recall"] > 0.9
    assert ours["rms_px"] < peer["rms_px"]


def test_size_rule_flags_small_targets(camera):
    sc = R.flat_panel_scene(9, 7, 0.08, 0.003, seed=1)
    img, tr = R.render_photo(sc, camera, view(1, 1.2), noise=0.003, blur_px=0.6, seed=1)
    ts = detect_targets(img, min_diameter_px=5.0)
    assert np.median([t["diameter_px"] for t in tr]) < 5
    assert len(ts) > 0 and not np.any(ts.size_ok)


def test_hotspot_and_textured_slope(camera):
    sc = R.slope_scene(width=6.0, height=4.0, n_targets=40, radius=0.05, seed=2)
    eo = R.look_at((0.5, 0.3, 6.0), (0, 0, 0))
    img, tr = R.render_photo(sc, camera, eo, noise=0.01, blur_px=0.8, hotspot=1.5,
                             hotspot_sigma=0.2, seed=2)
    tc, trw = _truth(tr)
    ts = detect_targets(img, "bright")
    s = score(ts.col_ellipse, ts.row_ellipse, tc, trw)
    assert s["recall"] >= 0.97
    assert s["false"] <= 1
    assert s["rms_px"] < 0.05


def test_auto_polarity_and_bad_input(camera):
    sc = R.flat_panel_scene(6, 4, 0.1, 0.012, polarity="dark")
    img, tr = R.render_photo(sc, camera, view(4), polarity="dark", seed=4)
    assert detect_targets(img, "auto").polarity == "dark"
    with pytest.raises(ValueError):
        detect_targets(img, "sideways")


def test_ellipse_axes_and_amplitude(camera):
    """The reported axes come from the edge fit at the true half level and the
    amplitude is above the local background."""
    sc = R.flat_panel_scene(9, 7, 0.08, 0.02, seed=0)
    img, tr = R.render_photo(sc, camera, view(0, 1.0), noise=0.01, blur_px=0.8, seed=0)
    ts = detect_targets(img)
    tc, trw = _truth(tr)
    s = score(ts.col_ellipse, ts.row_ellipse, tc, trw)
    d_true = np.array([t["diameter_px"] for t in tr])[s["truth_index"]]
    m_true = np.array([t["minor_px"] for t in tr])[s["truth_index"]]
    assert np.all(np.abs(ts.diameter[s["det_index"]] / d_true - 1) < 0.05)
    assert np.all(np.abs(ts.minor[s["det_index"]] / m_true - 1) < 0.05)
    # bright albedo 1 on 0.12, exposure 0.8, vignetting ≤ 0.3: 150–225 DN
    assert np.all((ts.amplitude > 140) & (ts.amplitude < 230))


def test_small_targets_on_texture_and_no_texture_blobs():
    """5–8 px retro targets on a strongly textured slope with a hot-spot: all
    found, texture bumps (smooth, low fill) rejected at the default contrast."""
    from rockphoto_plugin.core.camera_model import Camera
    cam = Camera("s", 2000, 1500, 0.0039, [12.0, 0.02, -0.01, 1e-4, 0, 0, 0, 0, 0, 0])
    sc = R.slope_scene(width=40.0, height=28.0, n_targets=150, radius=0.05, seed=2)
    rng = np.random.default_rng(2)
    for t in sc.targets:
        t.radius_m = rng.uniform(0.045, 0.07)
    img, tr = R.render_photo(sc, cam, R.look_at((2.0, 1.0, 60.0), (0, 0, 0)), noise=0.01,
                             blur_px=0.8, hotspot=0.6, hotspot_sigma=0.3, seed=2)
    tc, trw = _truth(tr)
    d = np.array([t["diameter_px"] for t in tr])
    assert np.median(d) < 6.5
    for mc, max_false in ((0.03, 0.02), (0.15, 0.0)):
        ts = detect_targets(img, "bright", min_diameter_px=5, max_diameter_px=40,
                            min_contrast=mc)
        s = score(ts.col_ellipse, ts.row_ellipse, tc, trw)
        found = np.zeros(len(tc), bool)
        found[s["truth_index"]] = True
        assert found[(d >= 5) & (d < 6)].mean() >= 0.98
        assert s["recall"] >= 0.98
        assert s["false"] <= max_false * len(tc)
        assert s["rms_px"] < 0.04


def test_detect_command_min_contrast(tmp_path, camera):
    import csv
    import cv2
    from rockphoto_plugin import cli
    sc = R.flat_panel_scene(5, 4, 0.1, 0.012)
    img, tr = R.render_photo(sc, camera, view(2), seed=2)
    cv2.imwrite(str(tmp_path / "p.png"), img)
    out = tmp_path / "obs.csv"
    rc = cli.main(["detect", "--images", str(tmp_path / "p.png"), "--min-contrast", "0.15",
                   "--codes", "none", "--out", str(out)])
    assert rc == 0
    rows = list(csv.DictReader(out.open()))
    assert len(rows) == len(tr) == 20
    assert cli.main(["detect", "--images", str(tmp_path / "p.png"), "--min-contrast", "1.5",
                     "--out", str(out)]) == 2


def test_background_tilt_flags_uneven_bright_surfaces(camera):
    """Targets on a bright surface whose brightness varies at the targets'
    scale carry a centring bias common to every photo; the detector
    measures the background's change across each target and
    ``background_warning`` flags it.  A dark (flash-lit) surface is quiet."""
    from rockphoto_plugin.core.targets.photo_targets import background_warning, detect_photo
    tilts = {}
    for albedo in (0.3, 0.03):
        sc = R.flat_panel_scene(10, 8, 0.07, 0.012, seed=1)
        sc.surface.texture, sc.surface.albedo_mean = 0.6, albedo
        sc.surface.waves = [(k * 8, ph, a) for k, ph, a in sc.surface.waves[:2]]
        img, _ = R.render_photo(sc, camera, R.look_at((0.1, 0.1, 1.1), (0, 0, 0)), seed=1,
                                noise=0.01, blur_px=0.8, vignetting=0)
        rows, _, tilts[albedo] = detect_photo(img, "p", codes=())
        assert len(rows) == 80
    assert tilts[0.3] > 0.005 > 0.002 > tilts[0.03], tilts
    assert "optimistic" in background_warning([tilts[0.3]] * 3)
    assert background_warning([tilts[0.03]] * 3) is None
    assert background_warning([float("nan")]) is None            # dark targets: no measure
