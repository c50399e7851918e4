"""Collinearity equations (seed eq. 2.3.6 with the correction of 2.4.8) and
their analytic linearisation (section 2.5).

For an observation of point X in a photo with exterior orientation
(X0, Y0, Z0, ω, φ, κ) the misclosure is (eq. 2.5.1)::

    F = corrected(x_measured) − (−c q1/q3, −c q2/q3),   q = M (X − X0)

All functions are vectorised over observations.
"""
import numpy as np

from .camera_model import N_INTERIOR, corrected_and_derivatives, correct, correction_rows, distort
from .rotation import rotation_and_derivatives, rotation_matrix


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
    (n_cam, N_INTERIOR)."""
    out = np.full((len(points), 2), np.nan)
    for k, cam in enumerate(cameras):
        sel = np.flatnonzero(obs_cam == k)
        if len(sel):
            out[sel, 0], out[sel, 1], _ = pixels_of(cam, interior[k], points[sel], eo[sel])
    return out


def _photo_table(eo):
    """Per photo, as rows (21, n_img): M (9, row-major), the axial vectors
    b_α of dM/dα Mᵀ for α = ω, φ, κ (9), and X0 (3).  dM/dα · d = (dM/dα Mᵀ) q
    = b_α × q since dM/dα Mᵀ is skew (M orthogonal)."""
    m, dmo, dmp, dmk = rotation_and_derivatives(eo[:, 3], eo[:, 4], eo[:, 5])
    b = np.empty((len(eo), 3, 3))                     # (photo, angle, axis)
    mt = np.swapaxes(m, 1, 2)
    for a, dm in enumerate((dmo, dmp, dmk)):
        s = dm @ mt
        b[:, a] = 0.5 * np.stack([s[:, 2, 1] - s[:, 1, 2], s[:, 0, 2] - s[:, 2, 0],
                                  s[:, 1, 0] - s[:, 0, 1]], axis=1)
    return np.concatenate([m.reshape(-1, 9), b.reshape(-1, 9), eo[:, :3]], axis=1).T.copy()


def misclosures_and_jacobians(obs_xy, obs_img, obs_pt, obs_cam, points, eo, interior):
    """Misclosures F (n, 2) and the Jacobians of F with respect to the point
    (n, 2, 3), the exterior orientation (n, 2, 6) and the interior parameters
    (n, 2, N_INTERIOR) — the coefficients of eq. 2.5.5–2.5.8.

    Also returns q3 (n,), the depth along the camera axis: a point in front of
    the camera has q3 < 0.
    """
    f, jp, jc, q3 = misclosures_and_reduced_jacobians(obs_xy, obs_img, obs_pt, obs_cam, points,
                                                      eo, interior, range(N_INTERIOR))
    return f, jp, np.ascontiguousarray(jc[:, :, :6]), np.ascontiguousarray(jc[:, :, 6:]), q3


def _camera_rows(obs_img, obs_pt, points, eo):
    """Per observation, as rows: M (9, n), the axial vectors b (9, n) of its
    photo (see :func:`_photo_table`) and q = M (X − X0) (eq. 2.2.3)."""
    t = np.take(_photo_table(eo), obs_img, axis=1)           # (21, n)
    m, b = t[:9], t[9:18]
    d = np.take(points.T, obs_pt, axis=1) - t[18:21]        # X − X0, (3, n)
    q0 = m[0] * d[0] + m[1] * d[1] + m[2] * d[2]
    q1 = m[3] * d[0] + m[4] * d[1] + m[5] * d[2]
    q2 = m[6] * d[0] + m[7] * d[1] + m[8] * d[2]
    return m, b, q0, q1, q2


def _projection(obs_img, obs_pt, points, eo, c):
    """q = M (X − X0) per observation as rows, u = q1/q3, v = q2/q3, c/q3,
    and the point Jacobian as rows (2, 3, n): dp/dq = c/q3 · [[-1, 0, u],
    [0, -1, v]] applied to the rows of M.  Also the rows b (9, n) of the
    photos' axial vectors (see :func:`_photo_table`)."""
    n = len(obs_img)
    m, b, q0, q1, q2 = _camera_rows(obs_img, obs_pt, points, eo)
    inv3 = 1.0 / q2
    u = q0 * inv3
    v = q1 * inv3
    ci = c * inv3
    jp = np.empty((2, 3, n))
    for k in range(3):
        np.multiply(ci, m[k] - u * m[6 + k], out=jp[0, k])
        np.multiply(ci, m[3 + k] - v * m[6 + k], out=jp[1, k])
    return b, q0, q1, q2, u, v, ci, jp


def point_jacobians(obs_img, obs_pt, obs_cam, points, eo, interior):
    """The Jacobian of the misclosures with respect to the point alone,
    (n, 2, 3) (eq. 2.5.5), without the rest of the linearisation."""
    c = interior[obs_cam, 0]
    jp = _projection(obs_img, obs_pt, points, eo, c)[-1]
    return np.ascontiguousarray(jp.transpose(2, 0, 1))


def misclosures_and_reduced_jacobians(obs_xy, obs_img, obs_pt, obs_cam, points, eo, interior,
                                      free, scale=None):
    """Misclosures F (n, 2), the point Jacobian (n, 2, 3), and the Jacobian of
    the reduced block (n, 2, 6 + len(free)): the exterior orientation, then
    the interior parameters ``free`` (indices into INTERIOR_PARAMS), each
    multiplied by ``scale`` (n_cam, N_INTERIOR) when given — what the bundle's normal
    equations use.  Returns (F, J_p, J_c, q3).

    Every quantity is computed as contiguous rows over the observations
    (component by component) and the Jacobians are transposed into place
    once at the end.
    """
    n = len(obs_img)
    free = list(free)
    width = 6 + len(free)
    cams = np.unique(obs_cam)
    c = interior[cams[0], 0] if len(cams) == 1 else interior[obs_cam, 0]
    b, q0, q1, q2, u, v, ci, jp = _projection(obs_img, obs_pt, points, eo, c)
    # the angles: dp/dq applied to b_α × q; the projection centre enters as −point
    jc = np.empty((2, width, n))
    np.negative(jp, out=jc[:, :3])
    for a in range(3):
        b0, b1, b2 = b[3 * a], b[3 * a + 1], b[3 * a + 2]
        dq2 = b0 * q1 - b1 * q0                              # third row of b × q
        np.multiply(ci, b1 * q2 - b2 * q1 - u * dq2, out=jc[0, 3 + a])
        np.multiply(ci, b2 * q0 - b0 * q2 - v * dq2, out=jc[1, 3 + a])
    xc, yc = np.empty(n), np.empty(n)
    for cam in cams:
        sel = slice(None) if len(cams) == 1 else obs_cam == cam
        terms = corrected_and_derivatives(obs_xy[sel, 0], obs_xy[sel, 1], interior[cam])
        xc[sel], yc[sel] = terms[4], terms[5]
        if free:
            if len(cams) == 1:
                correction_rows(*terms[:4], *terms[6:], free, jc[:, 6:])
            else:
                rows = np.empty((2, len(free), len(terms[0])))
                correction_rows(*terms[:4], *terms[6:], free, rows)
                jc[:, 6:, sel] = rows
    if 0 in free:                                            # c: the collinearity side
        jc[0, 6 + free.index(0)] = u
        jc[1, 6 + free.index(0)] = v
    if scale is not None and free:
        sc = scale[:, free]
        if len(cams) == 1:
            jc[:, 6:] *= sc[cams[0]][None, :, None]
        else:
            jc[:, 6:] *= sc[obs_cam].T[None]
    f = np.empty((n, 2))
    f[:, 0] = xc + c * u
    f[:, 1] = yc + c * v
    return (f, np.ascontiguousarray(jp.transpose(2, 0, 1)),
            np.ascontiguousarray(jc.transpose(2, 0, 1)), q2)


def misclosures(obs_xy, obs_img, obs_pt, obs_cam, points, eo, interior):
    """Misclosures F (n, 2) alone (eq. 2.5.1), without the Jacobians."""
    n = len(obs_img)
    _, _, q0, q1, q2 = _camera_rows(obs_img, obs_pt, points, eo)
    f = np.empty((n, 2))
    for cam in np.unique(obs_cam):
        sel = obs_cam == cam
        xc, yc = correct(obs_xy[sel, 0], obs_xy[sel, 1], interior[cam])
        cq = interior[cam, 0] / q2[sel]
        f[sel, 0] = xc + cq * q0[sel]
        f[sel, 1] = yc + cq * q1[sel]
    return f
