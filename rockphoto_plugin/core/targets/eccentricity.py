"""Perspective eccentricity of circular targets.

The centre of the ellipse in which a circular target is imaged is not the
image of the circle's centre: perspective magnifies the near half of a
tilted disc, so the measured centre (edge-ellipse centre or area centroid,
eq. 4.1.1) is shifted toward it by roughly c·(R/Z)²·sin 2t / 2 (radius R,
depth Z, tilt t of the disc against the image plane).  On a 1200-px camera
and 10-cm targets at 10-25 m this is up to 0.03 px per photo and, being the
same for the photos of one station, it does not average out in the bundle
adjustment (the seed's collinearity, eq. 2.3.6, models points, not discs).

Given the oriented photos, each target's disc is estimated from the imaged
ellipses and the offset is predicted per observation:

* shape: the imaged ellipse of a disc with radius R and unit normal n is,
  to first order, S = R²·P(I − n nᵀ)Pᵀ with P = ∂(col,row)/∂(X,Y,Z); every
  photo gives three equations, so n and R follow by least squares from
  ≥ 3 photos (the minor axis shows the direction of the tilt, the axis
  ratio its size);
* offset: the disc's rim is projected through the full camera model
  (collinearity and the distortion of eq. 2.4.8), a conic is fitted to it
  and its centre compared with the projection of the disc's centre.
"""
import numpy as np

from ..collinearity import pixels_of_observations

RIM_SAMPLES = 32


def shape_matrix(major_px, minor_px, angle_rad):
    """Second-moment-type matrix (n, 2, 2) of ellipses given by their full
    axes and the major axis direction: R(θ)·diag(a², b²)·R(θ)ᵀ with the
    semi-axes a, b."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    a2, b2 = (0.5 * np.asarray(major_px)) ** 2, (0.5 * np.asarray(minor_px)) ** 2
    m = np.empty((len(c), 2, 2))
    m[:, 0, 0] = a2 * c * c + b2 * s * s
    m[:, 1, 1] = a2 * s * s + b2 * c * c
    m[:, 0, 1] = m[:, 1, 0] = (a2 - b2) * c * s
    return m


def _point_jacobians(cameras, interior, obs_cam, eo, points):
    """∂(col, row)/∂(X, Y, Z) per observation (n, 2, 3), central differences."""
    depth = np.linalg.norm(points - eo[:, :3], axis=1)
    h = 1e-4 * depth
    jac = np.empty((len(points), 2, 3))

    def px(x):
        return pixels_of_observations(cameras, interior, obs_cam, eo, x)
    for k in range(3):
        d = np.zeros_like(points)
        d[:, k] = h
        jac[:, :, k] = (px(points + d) - px(points - d)) / (2 * h[:, None])
    return jac


def _plane_bases(normals):
    """Two unit vectors (n, 3) each spanning with the other the plane
    orthogonal to each normal (n, 3)."""
    helper = np.where(np.abs(normals[:, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
    e1 = np.cross(normals, helper)
    e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
    return e1, np.cross(normals, e1)


def _sym3(a, b):
    """(a bᵀ + b aᵀ) of 2-vectors (n, 2) as (n, 3): elements 00, 01, 11."""
    return np.stack([2 * a[:, 0] * b[:, 0], a[:, 0] * b[:, 1] + a[:, 1] * b[:, 0],
                     2 * a[:, 1] * b[:, 1]], axis=1)


def fit_discs(jac, shapes, obs_pt, n_points, camera_pos, points, min_photos=3,
              max_misfit=0.15, iterations=12):
    """Disc normal and radius of every target from its imaged ellipses.

    ``jac`` (n, 2, 3) point Jacobians, ``shapes`` (n, 2, 2) observed shape
    matrices (:func:`shape_matrix`), ``obs_pt`` (n,) target index,
    ``camera_pos``/``points`` (n, 3) per observation.  Gauss–Newton for all
    targets at once on S = R²·P(I − n nᵀ)Pᵀ (unknowns: n on the unit sphere,
    R²), each photo's three equations scaled by its shape's size, started
    facing the cameras.  Returns (normals (n_points, 3), radii (n_points,)):
    NaN where fewer than ``min_photos`` shapes are given or where the shapes
    do not fit one disc (RMS relative misfit above ``max_misfit``) -- such
    targets are left uncorrected, not guessed."""
    count = np.bincount(obs_pt, minlength=n_points)
    view = np.zeros((n_points, 3))
    np.add.at(view, obs_pt, (camera_pos - points)
              / np.linalg.norm(camera_pos - points, axis=1, keepdims=True))
    n = view / np.maximum(np.linalg.norm(view, axis=1, keepdims=True), 1e-12)
    obs = np.stack([shapes[:, 0, 0], shapes[:, 0, 1], shapes[:, 1, 1]], axis=1)
    w = 1.0 / np.maximum(np.trace(shapes, axis1=1, axis2=2), 1e-12)[:, None]
    pp = np.einsum("nij,nkj->nik", jac, jac)
    pp3 = np.stack([pp[:, 0, 0], pp[:, 0, 1], pp[:, 1, 1]], axis=1)
    # starting radius² from the traces with the disc facing the cameras
    pn = np.einsum("nij,nj->ni", jac, n[obs_pt])
    base = pp3 - 0.5 * _sym3(pn, pn)
    r2 = np.bincount(obs_pt, obs[:, 0] + obs[:, 2], n_points) / np.maximum(
        np.bincount(obs_pt, base[:, 0] + base[:, 2], n_points), 1e-30)
    for _ in range(iterations):
        e1, e2 = _plane_bases(n)
        pn = np.einsum("nij,nj->ni", jac, n[obs_pt])
        model = pp3 - 0.5 * _sym3(pn, pn)                 # P(I − n nᵀ)Pᵀ
        rho = r2[obs_pt, None]
        res = (obs - rho * model) * w
        j = np.empty((len(obs), 3, 3))
        j[:, :, 0] = model * w
        for k, e in enumerate((e1, e2), 1):
            pe = np.einsum("nij,nj->ni", jac, e[obs_pt])
            j[:, :, k] = -rho * _sym3(pe, pn) * w
        normal = np.zeros((n_points, 3, 3))
        rhs = np.zeros((n_points, 3))
        np.add.at(normal, obs_pt, np.einsum("nki,nkj->nij", j, j))
        np.add.at(rhs, obs_pt, np.einsum("nki,nk->ni", j, res))
        # (relative damping; the absolute term keeps targets without shapes solvable)
        normal += np.eye(3) * (1e-9 * np.trace(normal, axis1=1, axis2=2) + 1e-30)[:, None, None]
        step = np.linalg.solve(normal, rhs[:, :, None])[:, :, 0]
        r2 = r2 + step[:, 0]
        n = n + step[:, 1:2] * e1 + step[:, 2:3] * e2
        n /= np.linalg.norm(n, axis=1, keepdims=True)
    pn = np.einsum("nij,nj->ni", jac, n[obs_pt])
    res = (obs - r2[obs_pt, None] * (pp3 - 0.5 * _sym3(pn, pn))) * w
    misfit = np.sqrt(np.bincount(obs_pt, np.sum(res * res, axis=1), n_points)
                     / np.maximum(count, 1))
    n *= np.where(np.sum(n * view, axis=1) < 0, -1.0, 1.0)[:, None]   # facing the cameras
    good = (count >= min_photos) & (r2 > 0) & (misfit < max_misfit)
    normals = np.where(good[:, None], n, np.nan)
    radii = np.where(good, np.sqrt(np.abs(r2)), np.nan)
    return normals, radii


def _conic_centres(xy):
    """Centres of conics fitted to rim points xy (n, k, 2) given relative to
    a point inside each rim: a x² + b xy + c y² + d x + e y = 1."""
    x, y = xy[..., 0], xy[..., 1]
    a = np.stack([x * x, x * y, y * y, x, y], axis=-1)
    coef = np.linalg.solve(np.einsum("nki,nkj->nij", a, a),
                           np.einsum("nki,nk->ni", a, np.ones(x.shape))[:, :, None])[:, :, 0]
    qa, qb, qc, qd, qe = coef.T
    det = 4 * qa * qc - qb * qb
    return np.stack([(qb * qe - 2 * qc * qd) / det, (qb * qd - 2 * qa * qe) / det], axis=1)


def offsets(cameras, interior, obs_cam, eo, centres, normals, radii):
    """Eccentricity per observation (n, 2) in pixels: centre of the imaged
    disc minus the image of the disc's centre (subtract it from a measured
    centre to get the image of the target's centre)."""
    n = len(centres)
    u, v = _plane_bases(normals)
    t = 2 * np.pi * np.arange(RIM_SAMPLES) / RIM_SAMPLES
    rim = (centres[:, None, :] + radii[:, None, None]
           * (np.cos(t)[None, :, None] * u[:, None, :] + np.sin(t)[None, :, None] * v[:, None, :]))
    rep = np.repeat(np.arange(n), RIM_SAMPLES)
    rim_px = pixels_of_observations(cameras, interior, obs_cam[rep], eo[rep],
                                    rim.reshape(-1, 3))
    centre_px = pixels_of_observations(cameras, interior, obs_cam, eo, centres)
    rel = rim_px.reshape(n, RIM_SAMPLES, 2) - centre_px[:, None, :]
    size = np.sqrt(np.mean(np.sum(rel * rel, axis=2), axis=1))
    return _conic_centres(rel / size[:, None, None]) * size[:, None]


def eccentricities(cameras, interior, eo, points, obs_img, obs_pt, image_camera, shapes,
                   min_photos=3):
    """Eccentricity (n_obs, 2) in pixels for every observation whose target's
    disc could be estimated from its shapes (NaN elsewhere), with the
    targets' normals and radii.  ``interior``/``eo``/``points`` are the
    adjusted state; ``shapes`` (n_obs, 2, 2) the observed ellipses."""
    cam = image_camera[obs_img]
    e, c = eo[obs_img], points[obs_pt]
    ok = np.all(np.isfinite(c), axis=1) & np.all(np.isfinite(shapes), axis=(1, 2))
    jac = _point_jacobians(cameras, interior, cam[ok], e[ok], c[ok])
    normals, radii = fit_discs(jac, shapes[ok], obs_pt[ok], len(points), e[ok, :3], c[ok],
                               min_photos)
    out = np.full((len(obs_img), 2), np.nan)
    has = ok & np.isfinite(radii[obs_pt])
    if has.any():
        out[has] = offsets(cameras, interior, cam[has], e[has], c[has], normals[obs_pt[has]],
                           radii[obs_pt[has]])
    return out, normals, radii
