"""The whole chain on rendered photos: a two-station slope survey (10 photos
of 1200 × 800 px, 12 ring-coded and 48 uncoded targets, one scale bar
between two coded targets, flash-lit: the seed's case) through ``cli
pipeline``, with the perspective eccentricity of the targets corrected."""
import csv
import json

import numpy as np
import pytest
from scipy.spatial import cKDTree

from rockphoto_plugin import cli, demo
from rockphoto_plugin.core.simulate import similarity_fit


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("slope")
    s = demo.render_slope_set(str(folder))
    out = folder / "out"
    rc = cli.main(["pipeline", "--images", s["images"], "--cameras", s["cameras"],
                   "--bars-library", s["bars"], "--out", str(out)])
    assert rc == 0
    return s, out


def _truth_names(s, out):
    """Truth target of every observation (nearest true image point ≤ 1.5 px)."""
    truth = {}
    with open(s["truth"], newline="") as fh:
        for r in csv.DictReader(fh):
            truth.setdefault(r["image"], []).append(
                (r["target"], r["kind"], float(r["col_area_px"]), float(r["row_area_px"])))
    with open(out / "observations.csv", newline="") as fh:
        obs = list(csv.DictReader(fh))
    got = []
    for r in obs:
        t = truth[r["image"]]
        d, j = cKDTree([a[2:] for a in t]).query((float(r["col_px"]), float(r["row_px"])))
        got.append((r, t[j][0] if d < 1.5 else None))
    seen = {}
    for t in truth.values():
        for a in t:
            if a[1] == "uncoded":
                seen[a[0]] = seen.get(a[0], 0) + 1
    return got, {n for n, c in seen.items() if c >= 2}


def test_outputs(run):
    s, out = run
    for f in ("observations.csv", "points.csv", "points_cov.csv", "cameras.csv", "images.csv",
              "residuals.csv", "summary.json", "scalebars.csv", "matching.json"):
        assert (out / f).exists(), f
    summ = json.loads((out / "summary.json").read_text())
    assert summ["scale_defined"] and summ["converged"]
    assert "BAR1" in (out / "scalebars.csv").read_text() or \
        s["bar"][0] in (out / "scalebars.csv").read_text()
    mj = json.loads((out / "matching.json").read_text())
    m = mj["matching"]
    assert m["coded_targets"] == 12 and m["oriented_photos"] == 10
    # flash-lit: the dark rock does not bias the centres, no precision warning
    assert not [w for w in mj["warnings"] if "optimistic" in w]
    assert all(v["background_tilt"] < 0.003 for v in mj["detection"].values())


def test_matching_precision_recall(run):
    s, out = run
    got, seen2 = _truth_names(s, out)
    coded_wrong = sum(r["target"] != n for r, n in got if r["kind"] != "uncoded")
    tracks = {}
    for r, n in got:
        if r["kind"] == "uncoded":
            tracks.setdefault(r["target"], set()).add(n)
    wrong = [t for t, v in tracks.items() if len(v) != 1 or None in v]
    matched = {next(iter(v)) for v in tracks.values() if len(v) == 1} - {None}
    assert coded_wrong == 0
    assert wrong == []                                   # precision 100 %
    assert len(matched & seen2) >= 0.95 * len(seen2)    # recall


def test_coordinates_within_predicted_sigma(run):
    s, out = run
    got, _ = _truth_names(s, out)
    name = {}
    for r, n in got:
        name.setdefault(r["target"], n)
    truth = {}
    with open(s["truth_points"], newline="") as fh:
        for r in csv.DictReader(fh):
            truth[r["target"]] = [float(r[c]) for c in ("X", "Y", "Z")]
    est, sig, tru = [], [], []
    with open(out / "points.csv", newline="") as fh:
        for r in csv.DictReader(fh):
            if name.get(r["target"]) in truth:
                est.append([float(r[c]) for c in ("X", "Y", "Z")])
                sig.append([float(r[c]) for c in ("sX", "sY", "sZ")])
                tru.append(truth[name[r["target"]]])
    est, sig, tru = map(np.array, (est, sig, tru))
    assert len(est) >= 58
    err = est - similarity_fit(tru, est, with_scale=False)
    ratio = np.sqrt(np.mean((err / sig) ** 2))
    # measured 0.99 (sigma floor 0.01 px; 1.006 with 0.02); one
    # realisation of a correct model scatters 0.8–1.3 (the points share the
    # camera's and the datum's errors), so the bound is loose on purpose
    assert 0.7 < ratio < 1.25, ratio
    # the bar gives the scale: the distance between far targets is right to 1e-4
    d_est = np.linalg.norm(est[0] - est[-1])
    d_tru = np.linalg.norm(tru[0] - tru[-1])
    assert abs(d_est / d_tru - 1) < 1e-4


def test_photo_size_mismatch_names_the_photo(run, tmp_path, capsys):
    s, _ = run
    cams = tmp_path / "cameras.csv"
    cams.write_text("camera,width_px,height_px,pixel_size_mm,c_mm\nsim1200,1000,800,0.02,20\n")
    rc = cli.main(["pipeline", "--images", s["images"], "--cameras", str(cams),
                   "--out", str(tmp_path / "o")])
    assert rc == 2
    assert "IMG_01" in capsys.readouterr().err


def test_eccentricity_matches_the_renderers_truth(run):
    """The correction applied to each observation (from the targets' discs
    estimated out of the imaged ellipses) against the renderer's truth:
    centre of the imaged dot minus the image of the target's centre."""
    s, out = run
    ecc = json.loads((out / "matching.json").read_text())["eccentricity"]
    assert ecc["targets"] >= 58 and ecc["not_estimated"] <= 2
    truth = {}
    with open(s["truth"], newline="") as fh:
        for r in csv.DictReader(fh):
            truth.setdefault(r["image"], []).append(r)
    est, tru = [], []
    with open(out / "observations.csv", newline="") as fh:
        for r in csv.DictReader(fh):
            if not r["ecc_col_px"]:
                continue
            t = truth[r["image"]]
            d, j = cKDTree([(float(a["col_px"]), float(a["row_px"])) for a in t]).query(
                (float(r["col_px"]), float(r["row_px"])))
            a = t[j]
            est.append((float(r["ecc_col_px"]), float(r["ecc_row_px"])))
            tru.append((float(a["col_area_px"]) - float(a["col_px"]),
                        float(a["row_area_px"]) - float(a["row_px"])))
    est, tru = np.array(est), np.array(tru)
    assert len(est) >= 500
    assert np.sqrt(np.mean(tru ** 2)) > 0.004                     # worth correcting
    assert np.sqrt(np.mean((est - tru) ** 2)) < 0.0006            # measured 0.0002 px


def test_detect_and_pipeline_share_the_sigma_floor(run, tmp_path):
    """One floor of sigma_px (photo_targets.SIGMA_FLOOR_PX) for detect and
    pipeline: the same detections get the same sigma_px."""
    from rockphoto_plugin.core.targets.photo_targets import SIGMA_FLOOR_PX
    s, out = run
    assert cli.main(["detect", "--images", s["images"], "--out", str(tmp_path / "o.csv")]) == 0
    with open(tmp_path / "o.csv", newline="") as fh:
        det = list(csv.DictReader(fh))
    with open(out / "observations.csv", newline="") as fh:
        pip = list(csv.DictReader(fh))
    assert min(float(r["sigma_px"]) for r in det) == SIGMA_FLOOR_PX
    assert min(float(r["sigma_px"]) for r in pip) == SIGMA_FLOOR_PX
    for image in {r["image"] for r in pip}:
        a = [r for r in det if r["image"] == image]
        tree = cKDTree([(float(r["col_px"]), float(r["row_px"])) for r in a])
        for r in (r for r in pip if r["image"] == image):
            d, j = tree.query((float(r["col_px"]), float(r["row_px"])))
            assert d < 0.2 and a[j]["sigma_px"] == r["sigma_px"]
