"""Collinearity equations (seed eq. 2.3.6 with the correction of 2.4.8) and
their analytic linearisation (section 2.5).

For an observation of point X in a photo with exterior orientation
(X0, Y0, Z0, ω, φ, κ) the misclosure is (eq. 2.5.1)::

    F = corrected(x_measured) − (−c q1/q3, −c q2/q3),   q = M (X − X0)

All functions are vectorised over observations.
"""
import numpy as np

from .camera_model import correction_jacobians, distort
from .rotation import rotation_and_derivatives, rotation_matrix


def _mv(m, v):
    """Matrix–vector products of stacks (n, 3, 3) · (n, 3)."""
    return np.matmul(m, v[:, :, None])[:, :, 0]


def camera_coordinates(points, eo):
    """q = M (X − X0) (eq. 2.2.3) for points (n, 3) and per-point EO (n, 6)."""
    m = rotation_matrix(eo[:, 3], eo[:, 4], eo[:, 5])
    return np.einsum("nij,nj->ni", m, points - eo[:, :3])


def project(points, eo, c):
    """Ideal (corrected) image coordinates of points (n, 3) seen with per-point
    EO (n, 6) and camera constants c (n,) — eq. 2.3.6."""
    q = camera_coordinates(points, eo)
    return -c * q[:, 0] / q[:, 2], -c * q[:, 1] / q[:, 2], q[:, 2]


def pixels_of(camera, params, points, eo):
    """Pixel (col, row) and depth q3 of points (n, 3) seen by ``camera``
    with interior ``params`` and EO (n, 6), or one EO (6,) for all:
    eq. 2.3.6, then the inverse of the correction of eq. 2.4.8."""
    points = np.atleast_2d(points)
    eo = np.broadcast_to(np.asarray(eo, float), (len(points), 6))
    x, y, q3 = project(points, eo, np.full(len(points), params[0]))
    col, row = camera.image_to_pixel(*distort(x, y, params))
    return col, row, q3


def pixels_of_observations(cameras, interior, obs_cam, eo, points):
    """Pixel (col, row) (n, 2) of points (n, 3) seen with per-point EO (n, 6)
    by camera indices ``obs_cam`` (n,) with interior parameters ``interior``
    (n_cam, 10)."""
    out = np.full((len(points), 2), np.nan)
    for k, cam in enumerate(cameras):
        sel = np.flatnonzero(obs_cam == k)
        if len(sel):
            out[sel, 0], out[sel, 1], _ = pixels_of(cam, interior[k], points[sel], eo[sel])
    return out


def misclosures_and_jacobians(obs_xy, obs_img, obs_pt, obs_cam, points, eo, interior):
    """Misclosures F (n, 2) and the Jacobians of F with respect to the point
    (n, 2, 3), the exterior orientation (n, 2, 6) and the interior parameters
    (n, 2, 10) — the coefficients of eq. 2.5.5–2.5.8.

    Also returns q3 (n,), the depth along the camera axis: a point in front of
    the camera has q3 < 0.
    """
    m, dmo, dmp, dmk = rotation_and_derivatives(eo[:, 3], eo[:, 4], eo[:, 5])
    # dM/dα · d = (dM/dα Mᵀ) q = b_α × q: dM/dα Mᵀ is skew (M orthogonal),
    # b_α its axial vector, one per photo and angle
    b = np.empty((len(eo), 3, 3))                     # (photo, angle, axis)
    for a, dm in enumerate((dmo, dmp, dmk)):
        s = dm @ np.swapaxes(m, 1, 2)
        b[:, a] = 0.5 * np.stack([s[:, 2, 1] - s[:, 1, 2], s[:, 0, 2] - s[:, 2, 0],
                                  s[:, 1, 0] - s[:, 0, 1]], axis=1)
    mi = m[obs_img]
    d = points[obs_pt] - eo[obs_img, :3]
    q = _mv(mi, d)
    par = interior[obs_cam]
    c = par[:, 0]
    inv3 = 1.0 / q[:, 2]
    px = -c * q[:, 0] * inv3
    py = -c * q[:, 1] * inv3
    # derivatives of the projection with respect to q, dp/dq = c/q3 ·
    # [[-1, 0, u], [0, -1, v]] (u = q1/q3, v = q2/q3), applied row by row
    ci = (c * inv3)[:, None]
    u = (q[:, 0] * inv3)[:, None]
    v = (q[:, 1] * inv3)[:, None]
    n = len(c)
    j_pt = np.empty((n, 2, 3))
    j_pt[:, 0] = ci * (mi[:, 0] - u * mi[:, 2])
    j_pt[:, 1] = ci * (mi[:, 1] - v * mi[:, 2])
    j_eo = np.empty((n, 2, 6))
    j_eo[:, :, :3] = -j_pt
    bi = b[obs_img]                                   # (n, angle, axis)
    q0, q1, q2 = q[:, 0:1], q[:, 1:2], q[:, 2:3]
    dq2 = bi[:, :, 0] * q1 - bi[:, :, 1] * q0          # third row of b × q, (n, angle)
    j_eo[:, 0, 3:] = ci * (bi[:, :, 1] * q2 - bi[:, :, 2] * q1 - u * dq2)
    j_eo[:, 1, 3:] = ci * (bi[:, :, 2] * q0 - bi[:, :, 0] * q2 - v * dq2)

    xc = np.empty(len(c))
    yc = np.empty(len(c))
    j_int = np.empty((len(c), 2, 10))
    cams = np.unique(obs_cam)
    if len(cams) == 1:                  # one camera: no selection to copy
        xc, yc, j_int, _ = correction_jacobians(obs_xy[:, 0], obs_xy[:, 1], interior[cams[0]])
        j_int = np.asarray(j_int, dtype=float)
    for cam in cams if len(cams) > 1 else ():
        sel = obs_cam == cam
        xc[sel], yc[sel], j_int[sel], _ = correction_jacobians(
            obs_xy[sel, 0], obs_xy[sel, 1], interior[cam])
    j_int[:, 0, 0] = q[:, 0] * inv3
    j_int[:, 1, 0] = q[:, 1] * inv3
    f = np.stack([xc - px, yc - py], axis=1)
    return f, j_pt, j_eo, j_int, q[:, 2]
