"""Regenerate the bundled example ``examples/slope`` (a simulated rock face,
15 photos from 5 stations, 60 targets, two scale bars, three blunders)."""
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
from rockphoto_plugin.core import simulate  # noqa: E402


def main(out=os.path.join(os.path.dirname(__file__), "slope")):
    sim = simulate.slope(seed=7)
    net = sim.network
    rng = np.random.default_rng(7)
    blunders = rng.choice(net.n_obs, 3, replace=False)
    net.obs_px[blunders] += rng.choice([-1, 1], (3, 2)) * rng.uniform(1.5, 4.0, (3, 2))
    os.makedirs(out, exist_ok=True)
    cam = net.cameras[0]
    with open(os.path.join(out, "cameras.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["camera", "width_px", "height_px", "pixel_size_mm", "c_mm"])
        w.writerow(["D7500_18mm", cam.width_px, cam.height_px, cam.pixel_size_mm, 18.0])
    with open(os.path.join(out, "images.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["image", "camera", "epoch"])
        for name in net.image_names:
            w.writerow([name, "D7500_18mm", "2026-10-01T10:00:00+09:00"])
    with open(os.path.join(out, "observations.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["image", "target", "col_px", "row_px"])
        for j, t, (c, r) in zip(net.obs_image, net.obs_target, net.obs_px):
            w.writerow([net.image_names[j], net.target_names[t], "%.3f" % c, "%.3f" % r])
    with open(os.path.join(out, "scalebars.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["from", "to", "length_m", "sigma_m"])
        for b in net.scalebars:
            w.writerow([net.target_names[b.start], net.target_names[b.end],
                        "%.4f" % b.length_m, b.sigma_m])
    with open(os.path.join(out, "truth_points.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["target", "X", "Y", "Z"])
        for name, p in zip(net.target_names, sim.true_points):
            w.writerow([name, *("%.6f" % v for v in p)])
    with open(os.path.join(out, "truth_blunders.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["image", "target"])
        for o in blunders:
            w.writerow([net.image_names[net.obs_image[o]], net.target_names[net.obs_target[o]]])


if __name__ == "__main__":
    main()
