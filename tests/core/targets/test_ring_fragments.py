"""Pieces of a code ring that cannot be read (another family than asked
for, a ring in shadow) are not uncoded targets; the plain dots all are."""
import math

import numpy as np
import pytest

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.targets import ringcodes as RC
from rockphoto_plugin.core.targets.photo_targets import detect_photo

from target_views import tilted_view


def _scene_rows(camera, family, asked, view, shadow=False):
    rng = np.random.default_rng(view)
    ids = rng.choice(np.arange(1, len(RC.code_table(family)) + 1), 12, replace=False)
    coded = [(family, RC.code_of_id(family, int(i)), int(i)) for i in ids]
    sc = R.flat_panel_scene(5, 4, 0.12, 0.012, coded=coded, seed=view)
    eo = tilted_view(rng, 50)
    img, truth = R.render_photo(sc, camera, eo, noise=0.01, blur_px=0.8, seed=view)
    if shadow:                  # the lower half of every code ring at a third of its light
        img = img.astype(np.float32)
        for t in truth:
            if t["kind"] != "uncoded":
                r = 3.2 * t["diameter_px"] / 2
                c0, r0 = int(t["col_px"] - r), int(t["row_px"] + 0.3 * r)
                img[r0:int(t["row_px"] + r), max(c0, 0):int(t["col_px"] + r)] *= 0.35
        img = img.astype(np.uint8)
    rows, _, _ = detect_photo(img, "p", codes=asked)
    return rows, truth


@pytest.mark.parametrize("family,asked,shadow", [("ring14", ("ring12",), False),
                                                 ("mmvii14", ("ring12",), False),
                                                 ("ring12", ("ring12",), True)])
def test_no_uncoded_target_on_a_ring(camera, family, asked, shadow):
    on_ring = plain = plain_found = 0
    for view in range(3):
        rows, truth = _scene_rows(camera, family, asked, view, shadow)
        unc = [r for r in rows if r[6] == "uncoded"]
        for t in truth:
            d = sorted(math.hypot(r[2] - t["col_px"], r[3] - t["row_px"]) / (t["diameter_px"] / 2)
                       for r in unc)
            found = bool(d) and d[0] < 0.3
            if t["kind"] == "uncoded":
                plain += 1
                plain_found += found
            elif found:                       # the dot of an unread coded target
                on_ring += sum(1.2 < x < RC.outer_radius(family) for x in d)
    assert on_ring == 0
    assert plain_found == plain
