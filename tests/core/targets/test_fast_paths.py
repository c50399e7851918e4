"""The fast paths of issue 11 give the reference results exactly: the batched
ring reader against the scalar one (rendered photos, fixed seeds, both
families, hard views and noise), the matcher's de-duplicated hypotheses
against projecting every one, and the photos detected by several workers
(threads, processes) against one by one."""
import concurrent.futures as cf
import os
import sys
import types

import cv2
import numpy as np
import pytest

from rockphoto_plugin.core import parallel
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.pipeline import detect_all
from rockphoto_plugin.core.project_files import read_cameras
from rockphoto_plugin.core.targets import matching as M
from rockphoto_plugin.core.targets import ringcodes as RC
from rockphoto_plugin.core.targets.detection import detect_targets

from target_views import tilted_view


def test_float32_sums_are_numpys():
    rng = np.random.default_rng(0)
    for n in range(1, 16):
        a = (rng.normal(0, 1, (500, n)) * 10.0 ** rng.integers(-3, 4, (500, 1))).astype(
            np.float32)
        ref = np.array([r.mean() for r in a], np.float32)
        assert np.array_equal(RC._mean_f32(a), ref)
        length = rng.integers(1, n + 1, 500)
        ref = np.array([r[:k].mean() for r, k in zip(a, length)], np.float32)
        assert np.array_equal(RC._mean_f32(a, length), ref)


def _views(camera, n_views=8):
    """Rendered coded panels (both families, tilts to 60°, blur, noise),
    with their detections."""
    for v in range(n_views):
        rng = np.random.default_rng(500 + v)
        kind = ("ring12", "ring14")[v % 2]
        n = RC.KINDS[kind]
        ids = rng.choice(np.arange(1, len(RC.code_table(n)) + 1), 12, replace=False)
        coded = [(kind, RC.code_of_id(n, int(i)), int(i)) for i in ids]
        sc = R.flat_panel_scene(5, 4, 0.12, rng.uniform(0.007, 0.016), coded=coded, seed=v)
        img, _ = R.render_photo(sc, camera, tilted_view(rng, 60),
                                noise=rng.uniform(0.005, 0.03), blur_px=rng.uniform(0.4, 1.6),
                                seed=v)
        yield img, detect_targets(img)


def test_batched_decoding_reads_what_the_reference_reads(camera):
    found = 0
    for img, ts in _views(camera):
        for kinds in (("ring12",), ("ring14",), ("ring12", "ring14")):
            fast = RC.decode(img, ts, kinds=kinds)
            assert fast == RC.decode(img, ts, kinds=kinds, batched=False)
            found += len(fast)
    assert found > 100


def test_batched_reader_word_for_word_on_noisy_rings(camera):
    """Every ring sampled at several scales, also with extra noise (near
    ties of the thresholds): the same word or the same refusal."""
    rng = np.random.default_rng(3)
    reads = words = 0
    for img, ts in _views(camera, 4):
        fit = np.isfinite(ts.col_ellipse)
        col = np.where(fit, ts.col_ellipse, ts.col)
        row = np.where(fit, ts.row_ellipse, ts.row)
        dot = ts.background + ts.amplitude
        radii = (1.5, 2.2, 2.35, 2.5, 2.65, 2.8, 3.3)
        for n in (12, 14):
            for scale in (0.92, 1.0, 1.2):
                s = RC._sample_ring(np.asarray(img, np.float32), col, row,
                                    scale * ts.diameter / 2, scale * ts.minor / 2, ts.angle,
                                    radii, n * RC.SAMPLES_PER_SECTOR)
                for noise in (0.0, 1.0, 4.0):
                    ss = (s + rng.normal(0, noise, s.shape)).astype(np.float32)
                    got = RC._read_batch(ss, dot, n, 0.2)
                    ref = [RC._read_one(ss[i], dot[i], n, 0.2) for i in range(len(ss))]
                    assert got == ref
                    reads += len(ref)
                    words += sum(w is not None for w in ref)
    assert words > 50 and reads > 1000


def test_distinct_hypotheses_verify_as_all():
    """Projecting each distinct point once gives every point's members."""
    rng = np.random.default_rng(1)
    from rockphoto_plugin.core import simulate
    sim = simulate.panel(seed=1, n_photos=8)
    cam = sim.network.cameras[0]
    interior = sim.true_interior[0]
    eo = sim.true_eo
    pts = sim.true_points[rng.integers(0, len(sim.true_points), 3000)]
    pts[::7] += rng.normal(0, 1e-3, pts[::7].shape)
    pts[5] = np.nan
    n_img = len(eo)
    dets = []
    for k in range(n_img):
        px, _ = M._project(cam, interior, eo[k], sim.true_points)
        dets.append(px + rng.normal(0, 0.05, px.shape))
    trees = [M.cKDTree(d) for d in dets]
    args = (np.arange(n_img), [cam] * n_img, [interior] * n_img, eo, dets, trees, 1.0, n_img)
    member, amb = M._verify(pts, *args)
    first, inv = M._distinct_rows(pts)
    assert len(first) < len(pts)
    m2, a2 = M._verify(pts[first], *args, workers=2)
    assert np.array_equal(m2[inv], member) and np.array_equal(a2[inv], amb)
    assert (member >= 0).sum() > 1000


@pytest.fixture(scope="module")
def coded_photos(tmp_path_factory, camera):
    """Four rendered photos of a ring14 panel, images.csv and cameras.csv."""
    folder = tmp_path_factory.mktemp("photos")
    rng = np.random.default_rng(11)
    coded = [("ring14", RC.code_of_id(14, i), i) for i in range(5, 17)]
    sc = R.flat_panel_scene(5, 4, 0.12, 0.012, coded=coded, seed=2)
    lines = ["image,camera,path"]
    for k in range(4):
        img, _ = R.render_photo(sc, camera, tilted_view(rng, 35), noise=0.01, blur_px=0.8,
                                seed=k)
        cv2.imwrite(str(folder / ("P%d.png" % k)), img)
        lines.append("P%d,%s,P%d.png" % (k, camera.name, k))
    lines.append("MISSING,%s,none.png" % camera.name)
    (folder / "images.csv").write_text("\n".join(lines) + "\n")
    (folder / "cameras.csv").write_text(
        "camera,width_px,height_px,pixel_size_mm,c_mm\n%s,%d,%d,%g,%g\n"
        % (camera.name, camera.width_px, camera.height_px, camera.pixel_size_mm, camera.c))
    return folder


@pytest.mark.parametrize("workers,processes", [(2, False), (3, True)])
def test_photos_in_parallel_give_the_same_rows(coded_photos, workers, processes):
    cams = read_cameras(str(coded_photos / "cameras.csv"))
    images = str(coded_photos / "images.csv")
    ref = detect_all(images, cams, codes=("ring14",), workers=1)
    got = detect_all(images, cams, codes=("ring14",), workers=workers, processes=processes)
    assert got[0] == ref[0] and np.array_equal(got[1], ref[1])
    assert got[2] == ref[2] and got[3] == ref[3] and got[4] == ref[4]
    assert sum(r[6] == "ring14" for r in ref[2]) >= 30
    assert ref[3]["MISSING"] == dict(read=False) and "MISSING" in " ".join(ref[4])


def _square(x):
    if x < 0:
        raise KeyError("negative")
    return x * x


@pytest.mark.parametrize("mode", parallel.MODES)
def test_ordered_map_order_errors_and_fallback(mode):
    assert list(parallel.ordered_map(_square, range(9), 3, mode)) == [x * x for x in range(9)]
    out = []
    with pytest.raises(KeyError):
        for v in parallel.ordered_map(_square, [0, 1, 2, -1, 4, 5, 6], 2, mode):
            out.append(v)
    assert out == [0, 1, 4]                      # the results before the failing item
    assert list(parallel.ordered_map(_square, [], 2, mode)) == []
    with pytest.raises(ValueError):
        list(parallel.ordered_map(_square, [1], 2, "fork"))


def test_processes_not_spawned_inside_qgis(monkeypatch):
    monkeypatch.setitem(sys.modules, "qgis", types.ModuleType("qgis"))
    assert not parallel.processes_allowed()
    pool = parallel._pool("process", 2)
    assert isinstance(pool, cf.ThreadPoolExecutor)       # threads instead
    pool.shutdown()
    assert list(parallel.ordered_map(_square, [0, 1, 2, 4], 2, "process")) == [0, 1, 4, 16]
    monkeypatch.delitem(sys.modules, "qgis")
    monkeypatch.setattr(sys, "frozen", True, raising=False)
    assert not parallel.processes_allowed()


def test_worker_counts():
    assert parallel.check_workers(None) == parallel.default_workers() >= 1
    assert parallel.check_workers(0) == parallel.default_workers()
    assert parallel.check_workers(3) == 3
    assert parallel.default_workers() <= min(os.cpu_count() or 1, parallel.MAX_DEFAULT_WORKERS)
    with pytest.raises(ValueError):
        parallel.check_workers(-1)


def test_cli_workers_option(capsys):
    from rockphoto_plugin import cli
    with pytest.raises(SystemExit) as e:
        cli.main(["pipeline", "--images", "i.csv", "--cameras", "c.csv", "--out", "o",
                  "--workers", "-1"])
    assert e.value.code == 2 and "--workers" in capsys.readouterr().err
