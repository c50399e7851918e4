"""Simulated networks with known truth: the seed's slope, a room, a tunnel.

Used by the tests, the benchmark, the demo and the pre-analysis
(seed 4.1.2, 4.1.4, Table 4.1.3)."""
from dataclasses import dataclass

import numpy as np

from .camera_model import Camera
from .collinearity import pixels_of
from .datum import fit_similarity
from .network import Network, ScaleBar
from .rotation import angles_from_matrix
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def look_at(centre, target, up=(0.0, 1.0, 0.0), roll=0.0):
    """EO (X0, Y0, Z0, ω, φ, κ) of a camera at ``centre`` looking at
    ``target``.  The camera's z axis points backwards (seed 2.2)."""
    centre = np.asarray(centre, float)
    zc = centre - np.asarray(target, float)
    zc /= np.linalg.norm(zc)
    xc = np.cross(np.asarray(up, float), zc)
    if np.linalg.norm(xc) < 1e-9:       # looking along ``up`` (a vertical photo): top to -Z
        xc = np.cross((0.0, 0.0, -1.0), zc)
    xc /= np.linalg.norm(xc)
    yc = np.cross(zc, xc)
    m = np.stack([xc, yc, zc])          # rows: camera axes in object space
    if roll:
        c, s = np.cos(roll), np.sin(roll)
        m = np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]]) @ m
    om, ph, ka = angles_from_matrix(m)
    return np.array([*centre, om, ph, ka])


@dataclass
class Simulation:
    network: Network
    true_points: np.ndarray
    true_eo: np.ndarray
    true_interior: np.ndarray


def observe(cameras, image_camera, eo, points, sigma_px, rng, image_names=None,
            target_names=None, min_rays=2, scalebars=(), epoch=None):
    """Project every point into every photo, distort, add noise and keep what
    falls inside the frame in front of the camera."""
    n_img = len(eo)
    oi, ot, px = [], [], []
    for j in range(n_img):
        cam = cameras[image_camera[j]]
        col, row, q3 = pixels_of(cam, cam.params, points, eo[j])
        col = col + rng.normal(0, sigma_px, len(col))
        row = row + rng.normal(0, sigma_px, len(row))
        ok = (q3 < 0) & (col > 5) & (col < cam.width_px - 6) & (row > 5) & (row < cam.height_px - 6)
        idx = np.flatnonzero(ok)
        oi.append(np.full(len(idx), j))
        ot.append(idx)
        px.append(np.stack([col[idx], row[idx]], axis=1))
    oi = np.concatenate(oi)
    ot = np.concatenate(ot)
    px = np.concatenate(px)
    counts = np.bincount(ot, minlength=len(points))
    keep = counts[ot] >= min_rays
    oi, ot, px = oi[keep], ot[keep], px[keep]
    # renumber targets densely, keep the names
    used = np.unique(ot)
    remap = -np.ones(len(points), int)
    remap[used] = np.arange(len(used))
    tnames = target_names or ["T%04d" % (i + 1) for i in range(len(points))]
    inames = image_names or ["IMG_%03d" % (j + 1) for j in range(n_img)]
    net = Network(list(cameras), inames, np.asarray(image_camera, int),
                  [tnames[i] for i in used], oi, remap[ot], px, np.full(len(oi), sigma_px),
                  [epoch] * n_img, [None] * n_img)
    if scalebars:
        n_bars, sigma = scalebars
        for a, b in _bar_pairs(points[used], n_bars):
            true_length = float(np.linalg.norm(points[used[a]] - points[used[b]]))
            net.scalebars.append(ScaleBar(a, b, true_length + rng.normal(0, sigma), sigma))
    return net, used


def _camera(name="sim", width=6000, height=4000, pixel=0.0039, c=18.0, distortion=True):
    params = np.zeros(10)
    params[0] = c
    if distortion:
        params[1:3] = (0.05, -0.03)
        params[3:8] = (-2.5e-4, 6e-7, 0.0, 1.5e-5, -1.0e-5)
    return Camera(name, width, height, pixel, params)


def slope(seed=0, n_targets=60, distance=50.0, n_stations=5, photos_per_station=3,
          sigma_px=0.1, c=18.0, distortion=True, scalebar_sigma=0.001, n_scalebars=2,
          width=60.0, height=40.0):
    """A rock face ~60 m wide, 40 m high, photographed from ``n_stations``
    stations 45–60 m away along a road (seed 5.2–5.3), with rolled photos at
    each station (needed for self-calibration)."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(-width / 2, width / 2, n_targets)
    y = rng.uniform(-height / 2, height / 2, n_targets)
    z = 3.0 * np.sin(x / 9.0) * np.cos(y / 7.0) + rng.normal(0, 1.0, n_targets)
    pts = np.stack([x, y, z], axis=1)
    cam = _camera(c=c, distortion=distortion)
    eo = []
    xs = np.linspace(-0.6 * width, 0.6 * width, n_stations)
    for k, xs_k in enumerate(xs):
        for r in range(photos_per_station):
            centre = (xs_k + rng.normal(0, 1.0), -height / 2 - 2 + rng.normal(0, 0.5),
                      distance + rng.uniform(-5, 10))
            aim = (xs_k * 0.3 + rng.normal(0, 3), rng.normal(0, 3), 0.0)
            roll = (0.0, np.pi / 2, -np.pi / 2, np.pi)[r % 4]
            eo.append(look_at(centre, aim, roll=roll))
    eo = np.array(eo)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px, rng,
                       scalebars=(n_scalebars, scalebar_sigma) if n_scalebars else ())
    return Simulation(net, pts[used], eo, np.array([cam.params]))


def room(seed=0, n_targets=80, sigma_px=0.1, n_photos=16, c=5.0, distortion=True,
         scalebar_sigma=0.0002, n_scalebars=2):
    """Targets on three walls of a 3 m room, photographed convergently from
    near the fourth: strong geometry (seed 4.2, laboratory test)."""
    rng = np.random.default_rng(seed)
    pts = []
    for _ in range(n_targets):
        wall = rng.integers(0, 3)
        u, v = rng.uniform(-1.4, 1.4), rng.uniform(-1.2, 1.2)
        pts.append([(u, v, -1.5), (-1.5, v, u), (1.5, v, u)][wall])
    pts = np.array(pts) + rng.normal(0, 0.01, (n_targets, 3))
    cam = _camera(width=4000, height=3000, pixel=0.0015, c=c, distortion=distortion)
    eo = []
    for k in range(n_photos):
        a = 2 * np.pi * k / n_photos
        centre = (1.1 * np.cos(a), 0.5 * np.sin(a), 1.3 + 0.1 * np.sin(2 * a))
        aim = (-0.3 * np.cos(a), -0.2 * np.sin(a), -0.6)
        eo.append(look_at(centre, aim, roll=(k % 4) * np.pi / 2))
    eo = np.array(eo)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px, rng,
                       scalebars=(n_scalebars, scalebar_sigma) if n_scalebars else ())
    return Simulation(net, pts[used], eo, np.array([cam.params]))


def tunnel(seed=0, n_targets=60, radius=5.0, length=12.0, sigma_px=0.1, n_photos=14, c=18.0,
           distortion=True, scalebar_sigma=0.0005, n_scalebars=2):
    """Targets on the lining of a horseshoe tunnel section (radius ~5 m),
    photographed from the invert along the axis (seed 4.3, tunnel survey).
    Tunnel axis along −Z (the viewer looks into the tunnel)."""
    rng = np.random.default_rng(seed)
    ang = rng.uniform(np.radians(-80), np.radians(260), n_targets)
    zz = rng.uniform(-length, 0.0, n_targets)
    pts = np.stack([radius * np.cos(ang), radius * np.sin(ang) + 1.0, zz], axis=1)
    cam = _camera(c=c, distortion=distortion)
    eo = []
    for k in range(n_photos):
        centre = (rng.uniform(-2.5, 2.5), rng.uniform(0.0, 2.0), 6.0 + rng.uniform(-1.5, 1.5))
        aim = (rng.uniform(-1.5, 1.5), 1.0 + rng.uniform(-1, 1), -length * 0.55)
        eo.append(look_at(centre, aim, roll=(k % 4) * np.pi / 2))
    eo = np.array(eo)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px, rng,
                       scalebars=(n_scalebars, scalebar_sigma) if n_scalebars else ())
    return Simulation(net, pts[used], eo, np.array([cam.params]))


def panel(seed=0, n_cols=16, n_rows=12, size=0.8, relief=0.0, distance=1.0, n_photos=39,
          sigma_px=0.02, n_scalebars=1, scalebar_sigma=2e-5, width=2000, height=1333,
          pixel=0.0118, c=16.0, distortion=True):
    """A close-range coded panel (issue 8's real case): a ``size`` m grid of
    targets (with ``relief`` m of depth), photographed ~``distance`` m away
    from a ring of convergent, rolled stations by a 2000×1333 camera; about
    50 rays per target at σ 0.02 px."""
    rng = np.random.default_rng(seed)
    u, v = np.meshgrid(np.linspace(-size / 2, size / 2, n_cols),
                       np.linspace(-size * 0.375, size * 0.375, n_rows))
    pts = np.stack([u.ravel(), v.ravel(), np.zeros(u.size)], axis=1)
    pts[:, 2] = relief * np.sin(3 * pts[:, 0] / size) * np.cos(2 * pts[:, 1] / size)
    pts += rng.normal(0, 0.002, pts.shape)
    cam = _camera(width=width, height=height, pixel=pixel, c=c, distortion=distortion)
    eo = []
    for k in range(n_photos):
        a = 2 * np.pi * k / n_photos
        tilt = np.radians(35 + 10 * (k % 2))
        centre = (distance * np.sin(tilt) * np.cos(a), distance * np.sin(tilt) * np.sin(a),
                  distance * np.cos(tilt))
        aim = rng.normal(0, 0.03, 3) * (1, 1, 0)
        eo.append(look_at(centre, aim, roll=(k % 4) * np.pi / 2))
    eo = np.array(eo)
    net, used = observe([cam], np.zeros(len(eo), int), eo, pts, sigma_px, rng,
                       scalebars=(n_scalebars, scalebar_sigma) if n_scalebars else ())
    return Simulation(net, pts[used], eo, np.array([cam.params]))


def with_target(net, eo, xyz, photos, name, sigma_px=0.1, rng=None):
    """A copy of ``net`` with one more target at ``xyz`` observed (with
    noise) in ``photos``, whose true orientations are ``eo``."""
    rng = rng or np.random.default_rng(1)
    px = []
    for j in photos:
        cam = net.cameras[net.image_camera[j]]
        col, row, q3 = pixels_of(cam, cam.params, np.asarray([xyz], float), eo[j])
        if not (q3[0] < 0 and 0 <= col[0] < cam.width_px and 0 <= row[0] < cam.height_px):
            raise ValueError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target {name} is not in photo {j}"),
                                     name=name, j=int(j)))
        px.append([col[0] + rng.normal(0, sigma_px), row[0] + rng.normal(0, sigma_px)])
    fields = {k: getattr(net, k) for k in net.__dataclass_fields__}
    fields.update(
        target_names=list(net.target_names) + [name],
        obs_image=np.r_[net.obs_image, photos].astype(int),
        obs_target=np.r_[net.obs_target, [net.n_targets] * len(photos)].astype(int),
        obs_px=np.vstack([net.obs_px, px]),
        obs_sigma_px=np.r_[net.obs_sigma_px, [sigma_px] * len(photos)])
    return Network(**fields)


def _bar_pairs(pts, n):
    """Pairs of targets spanning the field in X, as scale bars would."""
    order = np.argsort(pts[:, 0])
    return [(order[k * len(order) // (2 * n)], order[-1 - k * len(order) // (2 * n)])
            for k in range(n)]


def similarity_fit(src, dst, with_scale=True):
    """src moved onto dst by the least-squares similarity (rigid without
    scale) of :func:`datum.fit_similarity`."""
    s, r, cs, cd = fit_similarity(src, dst, with_scale)
    return s * (src - cs) @ r.T + cd
