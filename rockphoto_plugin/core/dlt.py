"""Direct linear transformation (seed 2.7.2–2.7.11): approximate values
without prior information.

* 3D DLT (2.7.2, 2.7.4–2.7.5) from ≥ 6 known, non-coplanar points, and its
  decomposition into c, xp, yp and the exterior orientation (2.7.6, 2.7.10);
* planar DLT (2.7.7) from ≥ 4 known points on a plane, with a known c;
* forward intersection (2.7.11) of rays from oriented photos.

Image coordinates are in mm (origin at the image centre, y up).
"""
import numpy as np

from .rotation import angles_from_matrix, rotation_matrix
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def _normaliser(pts):
    c = pts.mean(axis=0)
    s = np.sqrt(2 if pts.shape[1] == 2 else 3) / max(np.mean(np.linalg.norm(pts - c, axis=1)),
                                                     1e-12)
    t = np.eye(pts.shape[1] + 1)
    t[:-1, :-1] *= s
    t[:-1, -1] = -s * c
    return t


def dlt_3d(xy, xyz):
    """The 11 DLT coefficients b1…b11 of eq. 2.7.2 (least squares of 2.7.4 on
    normalised coordinates), as a 3×4 projective matrix P with P[2, 3] = 1."""
    xy = np.asarray(xy, float)
    xyz = np.asarray(xyz, float)
    if len(xy) < 6:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the 3D DLT needs at least 6 known points, got {n}"),
                                 n=len(xy)))
    t2, t3 = _normaliser(xy), _normaliser(xyz)
    u = (t2 @ np.c_[xy, np.ones(len(xy))].T).T
    X = (t3 @ np.c_[xyz, np.ones(len(xyz))].T).T
    rows = []
    for (x, y, _), p in zip(u, X):
        rows.append(np.r_[p, np.zeros(4), -x * p])
        rows.append(np.r_[np.zeros(4), p, -y * p])
    a = np.array(rows)
    _, sv, vt = np.linalg.svd(a)
    if sv[-2] < 1e-9 * sv[0]:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the known points are coplanar or collinear: use the planar DLT")))
    p = vt[-1].reshape(3, 4)
    p = np.linalg.inv(t2) @ p @ t3
    return p / p[2, 3]


def decompose_dlt(p):
    """c, xp, yp and the EO (X0, Y0, Z0, ω, φ, κ) of a DLT matrix (eq. 2.7.6,
    2.7.10).  The seed's projection is x − xp = −c q1/q3 with q = M(X − X0),
    i.e. P ~ K M [I | −X0] with K = [[−c, 0, xp], [0, −c, yp], [0, 0, 1]]."""
    a = p[:, :3]
    x0 = -np.linalg.solve(a, p[:, 3])
    # RQ decomposition of a = K' R
    q, r = np.linalg.qr(np.flipud(a).T)
    r = np.flipud(r.T)[:, ::-1]
    q = np.flipud(q.T)
    k, m = r, q
    # make K = scale * [[-c, 0, xp], [0, -c, yp], [0, 0, 1]] with c > 0
    sign = np.diag(np.sign(-np.diag(k) * np.array([1, 1, -1])))
    k = k @ sign
    m = sign @ m
    k = k / k[2, 2]
    if np.linalg.det(m) < 0:
        m = -m
    c = -0.5 * (k[0, 0] + k[1, 1])
    om, ph, ka = angles_from_matrix(m)
    return c, k[0, 2], k[1, 2], np.array([*x0, om, ph, ka])


def dlt_resection(xy, xyz):
    """Approximate interior (c, xp, yp) and exterior orientation of one photo
    from ≥ 6 non-coplanar known points."""
    return decompose_dlt(dlt_3d(xy, xyz))


def planar_dlt(xy, xy_plane):
    """The 8 coefficients of eq. 2.7.7 as a 3×3 homography H (H[2, 2] = 1)."""
    xy = np.asarray(xy, float)
    pl = np.asarray(xy_plane, float)
    if len(xy) < 4:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the planar DLT needs at least 4 known points, got {n}"),
                                 n=len(xy)))
    t1, t2 = _normaliser(xy), _normaliser(pl)
    u = (t1 @ np.c_[xy, np.ones(len(xy))].T).T
    X = (t2 @ np.c_[pl, np.ones(len(pl))].T).T
    rows = []
    for (x, y, _), p in zip(u, X):
        rows.append(np.r_[p, np.zeros(3), -x * p])
        rows.append(np.r_[np.zeros(3), p, -y * p])
    _, _, vt = np.linalg.svd(np.array(rows))
    h = np.linalg.inv(t1) @ vt[-1].reshape(3, 3) @ t2
    return h / h[2, 2]


def planar_resection(xy, xyz, c, xp=0.0, yp=0.0):
    """EO of a photo of ≥ 4 known points lying on a plane (eq. 2.7.7), with a
    known camera constant.  The plane may be any plane: the points are
    expressed in a frame of their own first."""
    xyz = np.asarray(xyz, float)
    centre = xyz.mean(axis=0)
    _, _, vt = np.linalg.svd(xyz - centre)
    frame = vt.copy()                            # rows: e1, e2, normal
    if np.linalg.det(frame) < 0:
        frame[2] *= -1.0
    pl = (xyz - centre) @ frame[:2].T
    h = planar_dlt(np.asarray(xy) - [xp, yp], pl)
    kinv = np.diag([-1.0 / c, -1.0 / c, 1.0])
    b = kinv @ h
    lam = 2.0 / (np.linalg.norm(b[:, 0]) + np.linalg.norm(b[:, 1]))
    best = None
    for sgn in (1.0, -1.0):
        r1, r2, t = sgn * lam * b[:, 0], sgn * lam * b[:, 1], sgn * lam * b[:, 2]
        r = np.stack([r1, r2, np.cross(r1, r2)], axis=1)
        u, _, vt2 = np.linalg.svd(r)
        r = u @ np.diag([1, 1, np.linalg.det(u @ vt2)]) @ vt2
        # q = r (p_plane) + t with q3 < 0 for points in front
        q = (r[:, :2] @ pl.T).T + t
        if np.median(q[:, 2]) < 0:
            best = (r, t)
            break
    if best is None:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "planar resection failed: the points are behind the camera")))
    r, t = best
    m = r @ frame                                # object → camera
    x0 = centre - m.T @ t
    om, ph, ka = angles_from_matrix(m)
    return np.array([*x0, om, ph, ka])


def intersect(xy, eo, c, min_angle_deg=0.0):
    """Forward intersection (eq. 2.7.11) of one point from n ≥ 2 rays:
    the point nearest to all rays in the least-squares sense.  Returns the
    point and the largest angle between rays (degrees)."""
    m = rotation_matrix(eo[:, 3], eo[:, 4], eo[:, 5])
    d = np.einsum("nji,nj->ni", m, np.c_[xy, -np.asarray(c, float) * np.ones(len(xy))])
    d /= np.linalg.norm(d, axis=1)[:, None]
    a = np.zeros((3, 3))
    b = np.zeros(3)
    for di, ci in zip(d, eo[:, :3]):
        p = np.eye(3) - np.outer(di, di)
        a += p
        b += p @ ci
    x = np.linalg.lstsq(a, b, rcond=None)[0]
    cosang = np.clip(d @ d.T, -1, 1)
    return x, float(np.degrees(np.arccos(cosang.min())))


def intersect_many(groups, xy, eo_per_obs, c_per_obs, m_per_obs=None):
    """Vectorised forward intersection for many points.  ``groups`` (n_obs,)
    gives the point of each ray; ``m_per_obs`` optionally the rotation
    matrices of the rays' photos (computed from ``eo_per_obs`` otherwise).
    Returns points (n_groups, 3), the largest ray angle (deg) per point and
    the number of rays."""
    return intersect_rays(groups, ray_terms(xy, eo_per_obs, c_per_obs, m_per_obs))


def ray_terms(xy, eo_per_obs, c_per_obs, m_per_obs=None):
    """The terms one ray adds to the normal equations of eq. 2.7.11, per ray
    (n_obs, 12): the six distinct elements of P = I − ddᵀ (d its unit
    direction), P·X0, and d."""
    m = (rotation_matrix(eo_per_obs[:, 3], eo_per_obs[:, 4], eo_per_obs[:, 5])
         if m_per_obs is None else m_per_obs)
    d = np.einsum("nji,nj->ni", m, np.c_[xy, -c_per_obs])
    d /= np.linalg.norm(d, axis=1)[:, None]
    p = np.eye(3)[None] - d[:, :, None] * d[:, None, :]
    pc = np.einsum("nij,nj->ni", p, eo_per_obs[:, :3])
    return np.concatenate([p.reshape(-1, 9)[:, _UPPER], pc, d], axis=1)


_UPPER = [0, 1, 2, 4, 5, 8]                  # P's upper triangle in the flattened 3×3
_FULL = [0, 1, 2, 1, 3, 4, 2, 4, 5]          # and back


def intersect_rays(groups, terms, ng=None):
    """Forward intersection (eq. 2.7.11) of the points ``groups`` from the
    rays' :func:`ray_terms`: points (ng, 3), NaN with fewer than two rays or
    a singular system, the largest ray angle (deg) per point and the number
    of rays.  ``ng`` defaults to ``groups.max() + 1``."""
    if ng is None:
        ng = int(groups.max()) + 1 if len(groups) else 0
    # one pass for all twelve sums per point, each summed in the order of the rays
    s = np.bincount((groups[:, None] * 12 + np.arange(12)).ravel(), weights=terms.ravel(),
                    minlength=12 * ng).astype(float, copy=False).reshape(ng, 12)
    a = s[:, _FULL].reshape(ng, 3, 3)
    b = s[:, 6:9].copy()
    n = np.bincount(groups, minlength=ng)
    ok = n >= 2
    x = np.full((ng, 3), np.nan)
    if ok.any():
        det = np.linalg.det(a[ok])
        good = np.abs(det) > 1e-12
        idx = np.flatnonzero(ok)[good]
        x[idx] = np.linalg.solve(a[idx], b[idx][:, :, None])[:, :, 0]
    # largest angle to the mean direction, a cheap proxy of the intersection angle
    mean = s[:, 9:12].copy()
    mean /= np.maximum(np.linalg.norm(mean, axis=1), 1e-12)[:, None]
    d = np.ascontiguousarray(terms[:, 9:12])
    ang = np.degrees(np.arccos(np.clip(np.einsum("ni,ni->n", d, mean[groups]), -1, 1)))
    amax = np.zeros(ng)
    if len(groups):
        if np.all(groups[1:] >= groups[:-1]):
            gs, ang_s = groups, ang
        else:
            order = np.argsort(groups, kind="stable")
            gs, ang_s = groups[order], ang[order]
        start = np.flatnonzero(np.r_[True, gs[1:] != gs[:-1]])
        amax[gs[start]] = np.maximum(np.maximum.reduceat(ang_s, start), 0.0)
    return x, 2 * amax, n
