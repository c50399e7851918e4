"""Photos looking straight up or down the Y axis (a tunnel crown, a floor):
φ = ±90°, where only κ ± ω is defined.  Rolled vertical photos keep their
roll (angles_from_matrix), approximations start them off the exact
vertical, and they adjust like any other."""
import numpy as np
import pytest

from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust


def _crown(seed, looking="up"):
    """Targets on a tunnel crown 4–5 m above the cameras, photographed
    straight up (and some photos inclined), with rolled photos."""
    rng = np.random.default_rng(seed)
    n = 50
    pts = np.stack([rng.uniform(-3, 3, n), 4.5 + rng.normal(0, 0.3, n), rng.uniform(-6, 0, n)],
                   axis=1)
    sign = 1.0 if looking == "up" else -1.0
    pts[:, 1] *= sign
    cam = simulate._camera(c=18.0)
    eo = []
    for k in range(12):
        centre = np.array([rng.uniform(-1.5, 1.5), 0.0, -3.0 + rng.uniform(-2, 2)])
        aim = centre + [0.0, sign * 4.5, 0.0] if k % 3 else centre + [1.0, sign * 4.5, -1.0]
        eo.append(simulate.look_at(centre, aim, roll=(k % 4) * np.pi / 2))
    eo = np.array(eo)
    net, used = simulate.observe([cam], np.zeros(len(eo), int), eo, pts, 0.1, rng,
                                 scalebars=(2, 0.0005))
    return simulate.Simulation(net, pts[used], eo, np.array([cam.params])), eo


@pytest.mark.parametrize("looking", ["up", "down"])
def test_vertical_photos_adjust(looking):
    sim, eo = _crown(3, looking)
    vertical = np.abs(np.abs(eo[:, 4]) - np.pi / 2) < 1e-9
    assert vertical.sum() >= 6                      # φ = ±90° exactly
    res = adjust(sim.network, calib="c,xp,yp,k1,k2,p1,p2")
    assert res.converged
    assert 0.85 < res.precision.sigma0 < 1.15
    err = simulate.similarity_fit(res.state.points, sim.true_points, with_scale=False) \
        - sim.true_points
    sig = np.sqrt(np.einsum("nii->ni", res.precision.point_cov))
    assert 0.7 < np.sqrt(np.mean(err ** 2)) / np.sqrt(np.mean(sig ** 2)) < 1.4


def test_plan_names_targets_seen_from_one_station(tmp_path):
    """A design of photos looking (nearly) straight up at a crown: the
    targets only one station sees (three rolled photos from one point: one
    ray) are named undetermined and get no sigma, and they do not spoil the
    others (they once made the normal equations singular)."""
    import json

    from rockphoto_plugin.core.jobs import run_plan
    rng = np.random.default_rng(1)
    design = {"camera": {"name": "c", "width_px": 6000, "height_px": 4000,
                         "pixel_size_mm": 0.0039, "c_mm": 18.0},
              "sigma_px": 0.1, "calib": "c,k1,k2,p1,p2",
              "targets": [{"target": "T%d" % i, "X": float(rng.uniform(-3, 3)),
                           "Y": float(4.5 + rng.normal(0, 0.3)), "Z": float(rng.uniform(-6, 0))}
                          for i in range(40)],
              "stations": [{"X": x, "Y": 0.0, "Z": z, "aim": [x + 0.05, 4.5, z],
                            "rolls_deg": [0, 90, -90]}
                           for x, z in [(-1, -2), (1, -2), (0, -4), (-1, -5), (1, -5)]]}
    path = tmp_path / "design.json"
    path.write_text(json.dumps(design), encoding="utf-8")
    s = run_plan(str(path), str(tmp_path / "out"))
    assert 0 < s["sigma_XYZ"] < 1e-3
    assert s["targets_undetermined"]
    rows = (tmp_path / "out" / "points.csv").read_text(encoding="utf-8").splitlines()
    for line in rows[1:]:
        name, *_, sx, sy, sz = line.split(",")
        assert (sx == "") == (name in s["targets_undetermined"])
