"""Network pre-analysis (seed 4.1.2, 4.1.4, Table 4.1.3): predicted σ
proportional to the image sigma, ≈ 1/√(number of photos), and equal to the
empirical scatter of Monte-Carlo adjustments."""
import copy
import json

import numpy as np
import pytest

from rockphoto_plugin.core import preanalysis as P
from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.errors import InputError

KEYS = ("sigma_X", "sigma_Y", "sigma_Z", "sigma_XYZ")


def slope_design(sigma_px=0.1, repeat=1, bars=True, seed=4):
    """A design like the seed's slope: 60 targets on a 60 × 40 m face, five
    stations 52–55 m away, three rolled photos each; ``repeat`` copies of
    every station 1 cm apart."""
    sim = simulate.slope(seed=seed, n_scalebars=0)
    tp, names = sim.true_points, sim.network.target_names
    stations = []
    for k, x in enumerate(np.linspace(-36, 36, 5)):
        for r in range(repeat):
            stations.append({"X": x + 0.01 * r, "Y": -22 + 0.005 * r, "Z": 52 + 3 * (k % 2),
                             "aim": [0.3 * x, 0, 0], "rolls_deg": [0, 90, -90]})
    d = {"camera": {"c_mm": 18, "width_px": 6000, "height_px": 4000, "pixel_size_mm": 0.0039},
         "targets": [{"target": n, "X": p[0], "Y": p[1], "Z": p[2]} for n, p in zip(names, tp)],
         "stations": stations, "sigma_px": sigma_px}
    if bars:
        ends = [(int(np.argmin(tp[:, a])), int(np.argmax(tp[:, a]))) for a in (0, 1)]
        d["scalebars"] = [{"from": names[a], "to": names[b], "sigma_m": 0.001} for a, b in ends]
    return d


@pytest.fixture(scope="module")
def base():
    return P.plan_from_design(slope_design(bars=False))


def test_plan_summary_and_files(base):
    files, s = base
    assert s["photos"] == 15 and s["targets"] == 60
    assert s["targets_seen"] + len(s["targets_not_seen_twice"]) == 60
    assert s["scale_defined"] is False and s["datum"] == "inner-points"
    assert 0.0002 < s["sigma_XYZ"] < 0.003           # sub-millimetre to mm, as in the seed
    assert files["points.csv"].splitlines()[0] == "target,X,Y,Z,sX,sY,sZ"
    assert files["points_cov.csv"].splitlines()[0] == "target,cXX,cXY,cXZ,cYY,cYZ,cZZ"
    assert len(files["points.csv"].splitlines()) == 1 + s["targets_seen"]


@pytest.mark.parametrize("factor", [0.5, 3.0])
def test_sigma_proportional_to_image_sigma(base, factor):
    _, s1 = base
    _, s2 = P.plan_from_design(slope_design(sigma_px=0.1 * factor, bars=False))
    for k in KEYS:
        assert s2[k] / s1[k] == pytest.approx(factor, rel=1e-6), k


def test_sigma_falls_as_one_over_sqrt_photos(base):
    _, s1 = base
    _, s2 = P.plan_from_design(slope_design(repeat=2, bars=False))
    assert s2["photos"] == 2 * s1["photos"]
    for k in KEYS:
        assert s1[k] / s2[k] == pytest.approx(np.sqrt(2), rel=0.10), k
    _, s4 = P.plan_from_design(slope_design(repeat=4, bars=False))
    assert s1["sigma_XYZ"] / s4["sigma_XYZ"] == pytest.approx(2.0, rel=0.10)


def test_predicted_sigma_matches_monte_carlo():
    """Eight noisy surveys of the design, adjusted from scratch: the RMS true
    error (rigid fit, the scale comes from the bars) agrees with the predicted
    sigma within 25 %."""
    d = slope_design(bars=True)
    net, eo, pts, used, names = P.design_network(d)
    _, _, pr = P.predict(net, eo, pts)
    tr = np.einsum("nii->", pr.point_cov)
    ratios = []
    for k in range(8):
        rng = np.random.default_rng(100 + k)
        n2 = copy.copy(net)
        n2.obs_px = net.obs_px + rng.normal(0, 0.1, net.obs_px.shape)
        n2.scalebars = [copy.copy(b) for b in net.scalebars]
        for b in n2.scalebars:
            b.length_m += rng.normal(0, b.sigma_m)
        r = adjust(n2, reject=False)
        assert r.converged
        fit = simulate.similarity_fit(pts, r.state.points, with_scale=False)
        ratios.append(np.sum((r.state.points - fit) ** 2) / tr)
    ratio = float(np.sqrt(np.mean(ratios)))
    assert ratio == pytest.approx(1.0, abs=0.25), np.sqrt(ratios)


def test_plan_job_writes_folder(tmp_path):
    from rockphoto_plugin.core.jobs import run_plan
    design = tmp_path / "design.json"
    design.write_text(json.dumps(slope_design()), encoding="utf-8")
    s = run_plan(str(design), str(tmp_path / "out"))
    assert s["scale_defined"] is True
    got = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert got["sigma_XYZ"] == pytest.approx(s["sigma_XYZ"])
    assert (tmp_path / "out" / "points.csv").exists()


def test_plan_into_an_adjustment_result_is_refused(tmp_path):
    """plan into an adjust folder replaced its points and summary and left
    its cameras, photos and residuals beside them (issue 16.8); refused,
    the folder unchanged; into a plan's own folder it writes again."""
    from rockphoto_plugin.core.jobs import run_plan
    design = tmp_path / "design.json"
    design.write_text(json.dumps(slope_design()), encoding="utf-8")
    out = tmp_path / "adjusted"
    out.mkdir()
    for name in ("cameras.csv", "images.csv", "residuals.csv", "points.csv", "summary.json"):
        (out / name).write_text("earlier " + name + "\n", encoding="utf-8")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    with pytest.raises(InputError) as e:
        run_plan(str(design), str(out))
    assert str(e.value) == (
        "%s: field '--out': holds an adjustment's result (cameras.csv, images.csv, "
        "residuals.csv) that this pre-analysis would not replace, so the folder would mix two "
        "runs: give another --out" % out)
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    again = tmp_path / "planned"
    run_plan(str(design), str(again))
    run_plan(str(design), str(again))
    assert sorted(p.name for p in again.iterdir()) == ["points.csv", "points_cov.csv",
                                                        "summary.json"]


def test_design_errors(tmp_path):
    p = tmp_path / "d.json"
    p.write_text("{not json", encoding="utf-8")
    with pytest.raises(InputError, match="not valid JSON") as e:
        P.read_design(str(p))
    assert e.value.path == str(p) and e.value.line == 1
    d = slope_design()
    del d["stations"]
    p.write_text(json.dumps(d))
    with pytest.raises(InputError) as e:
        P.read_design(str(p))
    assert e.value.field == "stations"
    d = slope_design()
    d["camera"]["pixel_size_mm"] = 0
    with pytest.raises(InputError, match="must be positive") as e:
        P.plan_from_design(d, "d.json")
    assert e.value.field == "pixel_size_mm"
    with pytest.raises(InputError, match="file not found"):
        P.read_design(str(tmp_path / "missing.json"))
