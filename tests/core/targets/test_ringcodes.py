"""Ring codes: table properties, sheet generator, decoding rendered views."""
import math

import numpy as np
import pytest

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.targets import ringcodes as RC
from rockphoto_plugin.core.targets.detection import detect_targets

from target_views import tilted_view


@pytest.mark.parametrize("n", [12, 14])
def test_table_rotation_invariant_and_single_errors_detected(n):
    table = RC.code_table(n)
    assert len(table) > 100
    valid = set()
    for w in table:
        assert bin(w).count("1") % 2 == 0
        assert len(set(RC.rotations(w, n))) == n
        valid.update(RC.rotations(w, n))
    for ident in (1, len(table) // 2, len(table)):
        w = RC.code_of_id(n, ident)
        for r in RC.rotations(w, n):
            assert RC.id_of_code(n, r) == ident
    # one misread sector never gives a valid code
    for w in table[:: max(1, len(table) // 40)]:
        for bit in range(n):
            assert (w ^ (1 << bit)) not in valid
    with pytest.raises(ValueError):
        RC.code_of_id(n, len(table) + 1)


def test_sheet_svg(tmp_path):
    out = tmp_path / "sheet.svg"
    assert RC.sheet_svg(out, "ring12", range(1, 13), dot_diameter_mm=8.0) == 12
    text = out.read_text()
    assert 'width="210mm"' in text and 'viewBox="0 0 210 297"' in text
    assert text.count("ring12 ") >= 12
    with pytest.raises(ValueError):
        RC.sheet_svg(out, "ring12", range(1, 500), dot_diameter_mm=20.0)


@pytest.mark.parametrize("kind", ["ring12", "ring14"])
def test_decode_rendered_views_no_wrong_ids(camera, kind):
    n = RC.KINDS[kind]
    rng = np.random.default_rng(7 if kind == "ring12" else 8)
    decoded = wrong = visible = 0
    for v in range(4):
        ids = rng.choice(np.arange(1, len(RC.code_table(n)) + 1), 12, replace=False)
        coded = [(kind, RC.code_of_id(n, int(i)), int(i)) for i in ids]
        sc = R.flat_panel_scene(4, 3, 0.12, 0.012, coded=coded, seed=v)
        eo = tilted_view(rng)
        img, tr = R.render_photo(sc, camera, eo, noise=0.01, blur_px=rng.uniform(0.5, 1.3),
                                 seed=v)
        pos = {t.name: [float(x[0]) for x in R.project_pixels(camera, eo, t.centre)[:2]]
               for t in sc.targets}
        visible += len(tr)
        ts = detect_targets(img)
        fit = np.isfinite(ts.col_ellipse)
        col = np.where(fit, ts.col_ellipse, ts.col)          # the detect command's centre
        row = np.where(fit, ts.row_ellipse, ts.row)
        for i, k, ident, _ in RC.decode(img, ts, kinds=(kind,)):
            name = "%s_%d" % (k, ident)
            if name in pos and math.hypot(col[i] - pos[name][0], row[i] - pos[name][1]) < 1:
                decoded += 1
            else:
                wrong += 1
    assert wrong == 0
    assert decoded >= 0.9 * visible, (decoded, visible)


def test_decode_both_families_hard_views_no_wrong_ids(camera):
    """Both families read at once, tilts to 65°, blur to 1.8 px, dots 5–16 px:
    misses are allowed, wrong ids (including the other family's) are not."""
    decoded = wrong = visible = 0
    for v in range(12):
        rng = np.random.default_rng(100 + v)
        kind = ("ring12", "ring14")[v % 2]
        n = RC.KINDS[kind]
        ids = rng.choice(np.arange(1, len(RC.code_table(n)) + 1), 12, replace=False)
        coded = [(kind, RC.code_of_id(n, int(i)), int(i)) for i in ids]
        sc = R.flat_panel_scene(5, 4, 0.12, rng.uniform(0.006, 0.016), coded=coded, seed=v)
        eo = tilted_view(rng, 65)
        img, tr = R.render_photo(sc, camera, eo, noise=rng.uniform(0.005, 0.03),
                                 blur_px=rng.uniform(0.4, 1.8), seed=v)
        pos = {t.name: [float(x[0]) for x in R.project_pixels(camera, eo, t.centre)[:2]]
               for t in sc.targets}
        visible += sum(t["kind"] != "uncoded" for t in tr)
        ts = detect_targets(img)
        for i, k, ident, _ in RC.decode(img, ts):
            name = "%s_%d" % (k, ident)
            c = ts.col_ellipse[i] if np.isfinite(ts.col_ellipse[i]) else ts.col[i]
            r = ts.row_ellipse[i] if np.isfinite(ts.row_ellipse[i]) else ts.row[i]
            if name in pos and math.hypot(c - pos[name][0], r - pos[name][1]) < 1:
                decoded += 1
            else:
                wrong += 1
    assert wrong == 0
    assert decoded >= 0.55 * visible, (decoded, visible)


def test_uncoded_dot_is_not_decoded(camera):
    sc = R.flat_panel_scene(4, 3, 0.1, 0.012)
    img, _ = R.render_photo(sc, camera, R.look_at((0, 0, 1.0), (0, 0, 0)))
    ts = detect_targets(img)
    assert len(ts) == 12
    assert RC.decode(img, ts) == []
