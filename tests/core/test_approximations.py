"""Approximate values (seed 2.7): from control by DLT (3D and planar) and
from scratch by relative orientation."""
import numpy as np

from rockphoto_plugin.core import approximations as ap
from rockphoto_plugin.core import simulate
from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.camera_model import Camera


def _panel(seed=0, relief=0.0):
    """A 2 m × 1.5 m target panel (flat, or with relief) seen by 8 photos."""
    rng = np.random.default_rng(seed)
    gx, gy = np.meshgrid(np.linspace(-1, 1, 9), np.linspace(-0.75, 0.75, 7))
    pts = np.c_[gx.ravel(), gy.ravel(), relief * rng.uniform(-1, 1, gx.size)]
    params = np.zeros(10)
    params[0] = 8.0
    cam = Camera("panel", 3000, 2000, 0.002, params)
    eo = np.array([simulate.look_at((2.0 * np.cos(a), 1.2 * np.sin(a), 3.0), (0, 0, 0),
                                    roll=(k % 2) * np.pi / 2)
                   for k, a in enumerate(np.linspace(0, 2 * np.pi, 8, endpoint=False))])
    net, used = simulate.observe([cam], np.zeros(8, int), eo, pts, 0.1, rng)
    return net, pts[used], eo


def _with_control(net, truth, idx):
    net.control_target = np.array(idx)
    net.control_xyz = truth[idx]
    net.control_sigma = np.zeros((len(idx), 3))
    return net


def test_planar_control_orients_every_photo_by_the_planar_dlt():
    net, truth, eo_true = _panel()
    idx = [0, 4, 8, 20, 24, 30, 31, 32, 38, 42, 54, 58, 62]
    _with_control(net, truth, idx)
    interior = np.array([c.params for c in net.cameras])
    nxy = ap.normalised_coordinates(net, interior)
    lut = ap._obs_lookup(net)
    eo, _, oriented = ap._start_from_control(net, nxy, interior, lut >= 0, lut)
    seen = (lut[:, idx] >= 0).sum(axis=1)
    assert oriented == set(np.flatnonzero(seen >= 5)) and len(oriented) >= 6
    o = sorted(oriented)
    np.testing.assert_allclose(eo[o, :3], eo_true[o, :3], atol=0.02)


def test_3d_control_orients_by_the_3d_dlt_and_the_bundle_converges():
    net, truth, eo_true = _panel(relief=0.3)
    idx = [0, 2, 4, 6, 8, 20, 22, 24, 27, 29, 31, 33, 35, 38, 40, 42, 54, 56, 58, 60, 62]
    _with_control(net, truth, idx)
    interior = np.array([c.params for c in net.cameras])
    nxy = ap.normalised_coordinates(net, interior)
    lut = ap._obs_lookup(net)
    eo, _, oriented = ap._start_from_control(net, nxy, interior, lut >= 0, lut)
    assert len(oriented) >= 6
    o = sorted(oriented)
    np.testing.assert_allclose(eo[o, :3], eo_true[o, :3], atol=0.02)
    r = adjust(net, calib="none")
    assert r.converged and r.datum == "control"
    np.testing.assert_allclose(r.state.points[idx], truth[idx], atol=1e-12)
    err = r.state.points - truth
    assert np.sqrt(np.mean(err ** 2)) < 5 * np.sqrt(np.mean(np.einsum("nii->ni",
                                                                      r.precision.point_cov)))


def test_four_planar_control_points_fall_back_to_relative_orientation():
    """Four points fit a homography exactly (no check): not trusted."""
    net, truth, _ = _panel()
    _with_control(net, truth, [0, 8, 54, 62])
    interior = np.array([c.params for c in net.cameras])
    nxy = ap.normalised_coordinates(net, interior)
    lut = ap._obs_lookup(net)
    assert ap._start_from_control(net, nxy, interior, lut >= 0, lut)[2] == set()
    r = adjust(net, calib="none")
    assert r.converged
    np.testing.assert_allclose(r.state.points, truth, atol=2e-3)


def test_a_point_on_parallel_rays_is_flagged_and_not_inverted():
    from rockphoto_plugin.core.normal_equations import invert_blocks
    d = np.array([0.3, -0.2, 0.93])
    d /= np.linalg.norm(d)
    p = np.eye(3) - np.outer(d, d)                 # two identical rays: rank 2
    good = np.diag([2.0, 3.0, 4.0])
    inv, bad = invert_blocks(np.stack([2 * p, good]))
    assert list(bad) == [True, False]
    np.testing.assert_allclose(inv[1], np.linalg.inv(good))
    np.testing.assert_allclose(inv[0], 0.0)          # out of the Schur complement


def test_start_values_repeat_exactly():
    """The same data give the same start values every time (OpenCV's RANSAC
    runs seeded in one thread): a free network's datum follows them."""
    sim = simulate.slope(seed=4, n_targets=60, n_stations=5, n_scalebars=0)
    net = sim.network
    # a few gross observations, so that RANSAC has outliers to draw around
    net.obs_px[::37] += 25.0
    import cv2
    threads = cv2.getNumThreads()
    states = [ap.initial_state(net) for _ in range(3)]
    assert cv2.getNumThreads() == threads               # OpenCV's thread count given back
    for s in states[1:]:
        for a, b in zip(s[:3], states[0][:3]):          # interior, EO, points
            np.testing.assert_array_equal(np.nan_to_num(a), np.nan_to_num(b))


def _triangulate_reference(net, nxy, eo, points, max_reprojection, targets, min_angle_deg):
    """The intersection as it was before the rays were kept (every flagged
    target's rays intersected afresh, twice at most): the reference."""
    from rockphoto_plugin.core.dlt import intersect_many
    from rockphoto_plugin.core.rotation import rotation_matrix
    sel = ~np.isnan(eo[net.obs_image, 0]) & targets[net.obs_target]
    oi = net.obs_image[sel]
    tg, ot = np.unique(net.obs_target[sel], return_inverse=True)
    xy = np.c_[nxy[sel, 0], -nxy[sel, 1]]
    for _ in range(2):
        m = rotation_matrix(eo[oi, 3], eo[oi, 4], eo[oi, 5])
        x, amax, _ = intersect_many(ot, xy, eo[oi], np.ones(len(oi)), m)
        x = np.vstack([x, np.full((len(tg) - len(x), 3), np.nan)])
        amax = np.r_[amax, np.zeros(len(tg) - len(amax))]
        q = np.einsum("nij,nj->ni", m, x[ot] - eo[oi, :3])
        err = np.linalg.norm(np.c_[-q[:, 0] / q[:, 2], -q[:, 1] / q[:, 2]] - xy, axis=1)
        bad = ~(err < max_reprojection) | ~(q[:, 2] < 0)
        if not bad.any():
            break
        oi, ot, xy = oi[~bad], ot[~bad], xy[~bad]
    good = ((amax > min_angle_deg) & np.isfinite(x[:, 0])
            & (np.bincount(ot, minlength=len(tg)) >= 2))
    points[tg[good]] = x[good]


def test_kept_rays_intersect_as_intersecting_afresh():
    """Photos oriented one by one, the targets each one sees intersected
    with the rays kept so far (approximations._Rays) give the points that
    intersecting all their rays afresh gives, gross rays rejected alike."""
    sim = simulate.slope(seed=7, n_targets=150, n_stations=5, n_scalebars=0)
    net = sim.network
    net.obs_px[::19] += 150.0                    # rays that miss their point
    nxy = ap.normalised_coordinates(net, sim.true_interior)
    vis = ap._obs_lookup(net) >= 0
    eo = np.full_like(sim.true_eo, np.nan)
    rays = ap._Rays(net, nxy)
    kept, fresh = (np.full((net.n_targets, 3), np.nan) for _ in range(2))
    order = np.random.default_rng(1).permutation(net.n_images)
    for k in order:
        eo[k] = sim.true_eo[k]
        rays.add(eo)
        rays.intersect(np.flatnonzero(vis[k]), kept, 1.5e-2)
        _triangulate_reference(net, nxy, eo, fresh, 1.5e-2, vis[k], 1.0)
        np.testing.assert_array_equal(np.isnan(kept), np.isnan(fresh))
        np.testing.assert_allclose(kept, fresh, rtol=0, atol=1e-9)
    assert np.isfinite(kept[:, 0]).mean() > 0.9
    # the gross rays were there to reject, and were rejected
    resid = np.linalg.norm(kept[net.obs_target] - sim.true_points[net.obs_target], axis=1)
    assert np.nanmax(resid) < 0.1
