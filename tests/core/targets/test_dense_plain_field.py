"""A dense field of plain targets (issue 16.3): 120 round dots 6-30 px
across, at least 6 px apart, under a flash hot-spot, on a 1600×1200 photo.
Every dot is a target, with and without code families asked for: a round
dot near a larger one is not a piece of an unread code ring (the pieces
are: tests/core/targets/test_ring_fragments.py)."""
import math

import numpy as np
import pytest

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera
from rockphoto_plugin.core.targets.photo_targets import detect_photo


def dense_field(seed, n=120, gap_px=6.0, tilt_deg=0.0):
    """(photo, truth) of ``n`` plain dots of 6-30 px with edges at least
    ``gap_px`` apart on a textured plane seen from 1 m (8 mm lens, 5 µm
    pixels), turned by ``tilt_deg`` about the vertical."""
    cam = Camera("dense", 1600, 1200, 0.005, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    m_per_px = 0.005e-3 / 8e-3                      # at 1 m
    rng = np.random.default_rng(seed)
    scene = R.Scene(R.Plane((0, 0, 0), (0, 0, 1), albedo=0.2, texture=0.3, seed=seed))
    placed = []
    while len(placed) < n:
        d = rng.uniform(6, 30)
        c, r = rng.uniform(40, 1560), rng.uniform(40, 1160)
        if all(math.hypot(c - c2, r - r2) >= (d + d2) / 2 + gap_px for c2, r2, d2 in placed):
            placed.append((c, r, d))
    for k, (c, r, d) in enumerate(placed):
        scene.targets.append(R.Target("T%03d" % k, ((c - 799.5) * m_per_px,
                                                    -(r - 599.5) * m_per_px, 0), (0, 0, 1),
                                      d / 2 * m_per_px))
    t = math.radians(tilt_deg)
    eo = R.look_at((math.sin(t), 0, math.cos(t)), (0, 0, 0))
    return R.render_photo(scene, cam, eo, noise=0.01, blur_px=0.8, hotspot=0.8,
                          hotspot_sigma=0.25, seed=seed)


def _found(rows, truth):
    pts = np.array([(r[2], r[3]) for r in rows])
    hit = [np.hypot(pts[:, 0] - t["col_px"], pts[:, 1] - t["row_px"]).min() < 1.0
           for t in truth]
    return sum(hit)


@pytest.mark.parametrize("seed,tilt", [(0, 0.0), (1, 0.0), (3, 40.0)])
@pytest.mark.parametrize("codes", [(), ("ring12",), ("ring14",), ("ring12", "aruco")])
def test_every_plain_dot_of_a_dense_field_is_a_target(seed, tilt, codes):
    img, truth = dense_field(seed, tilt_deg=tilt)
    assert len(truth) >= 115                      # (a tilted view loses a few off the edge)
    rows, _, _ = detect_photo(img, "p", codes=codes)
    assert _found(rows, truth) == len(truth)
    assert len(rows) == len(truth)
    assert all(r[6] == "uncoded" for r in rows)
