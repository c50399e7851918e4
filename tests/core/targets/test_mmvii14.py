"""The ``mmvii14`` family: MicMac MMVII's 14-bit circular code table generated
by rule, every code read by the decoder, sheets and rendered scenes."""
import math
import os
import re

import cv2
import numpy as np
import pytest

from rockphoto_plugin import cli
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.targets import ringcodes as RC
from rockphoto_plugin.core.targets.detection import FIELDS, TargetSet, detect_targets
from rockphoto_plugin.core.targets.photo_targets import check_codes, detect_photo

SHARED = os.path.join(os.path.dirname(__file__), "..", "..", "..", "..", "shared", "datasets",
                      "codes", "mmvii_14bit_lookup.txt")


def _symmetric(table):
    return [i + 1 for i, w in enumerate(table) if len(set(RC.rotations(w, 14))) < 14]


def test_table_equals_mmvii_lookup_file():
    if not os.path.exists(SHARED):
        pytest.skip("MMVII lookup table not available (../shared)")
    with open(SHARED, encoding="utf-8") as fh:
        rows = [tuple(int(v) for v in line.split()) for line in fh if line.strip()]
    assert rows == [(i + 1, w) for i, w in enumerate(RC.code_table("mmvii14"))]


def test_table_rule():
    table = RC.code_table("mmvii14")
    assert len(table) == 516 and len(_symmetric(table)) == 18
    valid = set()
    for w in table:
        assert bin(w).count("1") % 2 == 0 and w == RC.canonical(w, 14)
        valid.update(RC.rotations(w, 14))
    for w in table:                           # one misread sector is never a code
        assert not any((w ^ (1 << b)) in valid for b in range(14))
    assert RC.id_of_code("mmvii14", RC.rotations(RC.code_of_id("mmvii14", 49), 14)[5]) == 49
    assert RC.code_of_id("mmvii14", 49) == 387                # MMVII's own example
    # ring14 reads 498 of the words, under other numbers, and none of the 18
    # rotation-symmetric ones
    ring = [RC.id_of_code("ring14", w) for w in table]
    assert sum(i is not None for i in ring) == 498
    assert sum(i == k + 1 for k, i in enumerate(ring)) < 10


def _mosaic(ids, radius_px=7.0, cell=72, seed=0):
    """Frontal synthetic image of targets (the renderer's design at random
    rolls), blurred and noisy; returns the image and the centres."""
    rng = np.random.default_rng(seed)
    ncol = int(math.ceil(math.sqrt(len(ids))))
    nrow = int(math.ceil(len(ids) / ncol))
    img = np.full((nrow * cell, ncol * cell), 0.3, np.float32)
    ss = 4
    off = (np.arange(cell * ss) + 0.5) / ss - cell / 2
    u, v = np.meshgrid(off / radius_px, -off / radius_px)      # v up on the target
    centres = {}
    for k, ident in enumerate(ids):
        t = R.Target("x", (0, 0, 0), (0, 0, 1), 1.0, "mmvii14", RC.code_of_id("mmvii14", ident),
                     rng.uniform(0, 2 * np.pi))
        inside, bright, _ = R._target_values(t, u.ravel(), v.ravel())
        val = 0.3 * (1 - inside) + 0.05 * (inside - bright) + 0.95 * bright
        val = val.reshape(cell, ss, cell, ss).mean((1, 3))
        r0, c0 = (k // ncol) * cell, (k % ncol) * cell
        img[r0:r0 + cell, c0:c0 + cell] = val
        centres[ident] = (c0 + cell / 2 - 0.5, r0 + cell / 2 - 0.5)
    img = cv2.GaussianBlur(img, (0, 0), 0.8)
    img += rng.normal(scale=0.01, size=img.shape).astype(np.float32)
    return np.clip(img * 255, 0, 255).astype(np.uint8), centres


def test_every_code_decodes_with_its_id():
    """All 516 codes, the 18 rotation-symmetric ones included, read with
    their own id at a random roll, around dots placed at their true centre
    and size (the decoder alone) and around the detector's dots."""
    ids = list(range(1, 517))
    img, centres = _mosaic(ids)
    xy = np.array([centres[i] for i in ids])
    n = len(ids)
    one = np.ones(n)
    fields = dict(col=xy[:, 0], row=xy[:, 1], sigma=0.01 * one, diameter=14 * one,
                  minor=14 * one, angle=0 * one, amplitude=0.9 * 255 * one,
                  background=0.05 * 255 * one, noise=2.5 * one, snr=90 * one, fill=one,
                  size_ok=one, col_ellipse=xy[:, 0], row_ellipse=xy[:, 1],
                  background_tilt=0 * one)
    truth = TargetSet.from_rows(np.stack([fields[f] for f in FIELDS], 1).tolist(), "bright")
    got = {(i, ident) for i, _, ident, _ in RC.decode(img, truth, kinds=("mmvii14",))}
    assert got == {(k, i) for k, i in enumerate(ids)}
    # through the detector: dots inside a nearly closed bright ring (ids with
    # 11-12 bright sectors) are the misses
    ts = detect_targets(img)
    col = np.where(np.isfinite(ts.col_ellipse), ts.col_ellipse, ts.col)
    row = np.where(np.isfinite(ts.row_ellipse), ts.row_ellipse, ts.row)
    found = []
    for i, _, ident, _ in RC.decode(img, ts, kinds=("mmvii14",)):
        c = centres[ident]
        assert math.hypot(col[i] - c[0], row[i] - c[1]) < 0.5, ident
        found.append(ident)
    assert len(found) == len(set(found)) >= 0.9 * n


def test_rendered_scene_with_symmetric_codes(camera):
    """A tilted rendered panel of mmvii14 targets (black squares) with four
    rotation-symmetric codes: every code read, nothing uncoded on a target."""
    table = RC.code_table("mmvii14")
    ids = _symmetric(table)[:4] + [2, 49, 300, 515]
    coded = [("mmvii14", RC.code_of_id("mmvii14", i), i) for i in ids]
    sc = R.flat_panel_scene(4, 3, 0.12, 0.011, coded=coded, seed=4)
    eo = R.look_at((0.25, -0.2, 1.1), (0, 0, 0), roll=0.4)
    img, truth = R.render_photo(sc, camera, eo, blur_px=0.7, noise=0.01, seed=4)
    rows, _, _ = detect_photo(img, "p", codes=("mmvii14",))
    coded_rows = {r[1] for r in rows if r[6] == "mmvii14"}
    assert coded_rows == {"mmvii14_%d" % i for i in ids}
    pos = {t["name"]: (t["col_px"], t["row_px"]) for t in truth}
    unc = [r for r in rows if r[6] == "uncoded"]
    assert len(unc) == 4                                      # the four plain dots
    for r in unc:
        near = min(pos.values(), key=lambda p: math.hypot(p[0] - r[2], p[1] - r[3]))
        assert math.hypot(near[0] - r[2], near[1] - r[3]) < 1.0


def test_families_sharing_a_ring_are_refused():
    assert check_codes(["mmvii14", "ring12"]) == ("mmvii14", "ring12")
    with pytest.raises(InputError, match="same 14-sector ring"):
        check_codes(["ring14", "mmvii14"])
    with pytest.raises(InputError, match="mmvii14"):
        check_codes(["mmvii15"])


def test_sheet_mmvii14(tmp_path):
    out = tmp_path / "m.svg"
    assert cli.main(["sheet", "--kind", "mmvii14", "--ids", "1,49,516", "--out", str(out)]) == 0
    text = out.read_text()
    assert re.findall(r">mmvii14 (\d+)</text>", text) == ["1", "49", "516"]
    assert text.count('fill="#000"/>') == 3                  # one black square each
    # MMVII's name: 3 digits, split between two corners
    assert ">04</text>" in text and ">9</text>" in text
    assert cli.main(["sheet", "--kind", "mmvii14", "--ids", "517", "--out", str(out)]) == 2
    assert cli.main(["sheet", "--kind", "ring13", "--ids", "1", "--out", str(out)]) == 2
