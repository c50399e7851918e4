"""Strain of the face between two epochs (seed 5.2.2).

* Triangulation: Delaunay of the reference targets projected into the face
  plane (least-squares plane; in-plane axes: horizontal h = Y x n and
  up-dip v = n x h, n the face normal oriented toward +Z).  Sliver triangles
  (smallest angle < ``min_angle_deg``) and long ones (an edge longer than
  ``max_edge`` m, default 2.5 x the median Delaunay edge) are excluded.
* Area strain (seed 5.2.2, fig. 5.2.9: "the change of the area of a
  triangle of three targets converted to strain"):
  eps_A = (A_1 - A_0) / A_0 with the 3D triangle areas.
* 2D small-strain tensor in the triangle's plane: displacement gradient
  G = D P^-1 from the in-plane components of the vertex displacements,
  eps = (G + G^T)/2; principal strains e1 >= e2, maximum engineering shear
  gamma_max = e1 - e2, dilatation e1 + e2 (= eps_A to first order),
  theta = direction of e1 from the triangle's horizontal axis toward
  up-dip (deg, -90..90), normal displacement = mean of d . n.
* Uncertainty: first-order propagation of the 9x9 covariance of the three
  vertex displacements (full, including the correlations the
  S-transformation induces) through a numerical Jacobian; the error of the
  reference geometry itself is second order and ignored.
* Line strain: eps_L = (L_1 - L_0) / L_0 between chosen target pairs.
"""
import numpy as np
from scipy.spatial import Delaunay

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

UP = np.array([0.0, 1.0, 0.0])


def plane_axes(normal):
    n = np.asarray(normal, float)
    n = n / np.linalg.norm(n)
    h = np.cross(UP, n)
    if np.linalg.norm(h) < 1e-9:         # horizontal triangle: use X
        h = np.array([1.0, 0, 0]) - n * n[0]
    h /= np.linalg.norm(h)
    return h, np.cross(n, h), n


def face_plane(xyz):
    """Least-squares plane: (centroid, h, v, n) with n toward +Z."""
    c = xyz.mean(axis=0)
    _u, _s, Vt = np.linalg.svd(xyz - c)
    n = Vt[2]
    if n[2] < 0:
        n = -n
    h, v, n = plane_axes(n)
    return c, h, v, n


def _angles(p2):
    out = []
    for k in range(3):
        a, b, c = p2[k], p2[(k + 1) % 3], p2[(k + 2) % 3]
        u, w = b - a, c - a
        cosang = u @ w / (np.linalg.norm(u) * np.linalg.norm(w))
        out.append(np.degrees(np.arccos(np.clip(cosang, -1, 1))))
    return out


def triangulate(xyz, min_angle_deg=15.0, max_edge=None):
    """Delaunay triangles (index triples) in the face plane, and the excluded
    ones with reasons."""
    xyz = np.asarray(xyz, float)
    if len(xyz) < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "strain needs at least 3 common targets, got {n}"),
                                 n=len(xyz)))
    c, h, v, _n = face_plane(xyz)
    p2 = np.column_stack([(xyz - c) @ h, (xyz - c) @ v])
    tri = Delaunay(p2).simplices
    edges = np.array([[np.linalg.norm(p2[t[i]] - p2[t[(i + 1) % 3]]) for i in range(3)]
                      for t in tri])
    if max_edge is None:
        max_edge = 2.5 * float(np.median(edges))
    keep, excluded = [], []
    for t, e in zip(tri, edges):
        ang = min(_angles(p2[t]))
        if ang < min_angle_deg:
            excluded.append((tuple(int(i) for i in t), "sliver: smallest angle %.1f deg" % ang))
        elif e.max() > max_edge:
            excluded.append((tuple(int(i) for i in t), "long edge %.2f m" % e.max()))
        else:
            keep.append(tuple(int(i) for i in t))
    return keep, excluded


def _area(p):
    return 0.5 * np.linalg.norm(np.cross(p[1] - p[0], p[2] - p[0]))


def _quantities(p0, d, face_n):
    """[area_strain, e1, e2, gamma_max, dilatation, normal_disp, theta_deg]."""
    p1 = p0 + d
    a0 = _area(p0)
    area_strain = (_area(p1) - a0) / a0
    n = np.cross(p0[1] - p0[0], p0[2] - p0[0])
    if n @ face_n < 0:
        n = -n
    h, v, n = plane_axes(n)
    B = np.column_stack([h, v])                        # 3x2
    P = ((p0[1:] - p0[0]) @ B).T                       # 2x2 edge vectors
    Dm = ((d[1:] - d[0]) @ B).T
    G = Dm @ np.linalg.inv(P)
    E = 0.5 * (G + G.T)
    w, V = np.linalg.eigh(E)
    e2, e1 = w
    theta = np.degrees(np.arctan2(V[1, 1], V[0, 1]))
    theta = (theta + 90.0) % 180.0 - 90.0
    return np.array([area_strain, e1, e2, e1 - e2, e1 + e2, float(np.mean(d @ n)), theta])


NAMES = ["area_strain", "e1", "e2", "gamma_max", "dilatation", "normal_disp_m", "theta_deg"]


def triangle_strain(p0, d, C9, face_n=(0, 0, 1.0), step=1e-6):
    """Strain quantities of one triangle and their sigmas.

    p0 (3,3) reference vertex coordinates, d (3,3) vertex displacements,
    C9 (9,9) their covariance.  Returns (values, sigmas) dicts (theta's sigma
    is omitted: undefined for isotropic strain)."""
    p0 = np.asarray(p0, float)
    d = np.asarray(d, float)
    fn = np.asarray(face_n, float)
    q = _quantities(p0, d, fn)
    J = np.empty((6, 9))
    flat = d.reshape(-1)
    for k in range(9):
        dp = flat.copy()
        dm = flat.copy()
        dp[k] += step
        dm[k] -= step
        J[:, k] = (_quantities(p0, dp.reshape(3, 3), fn)[:6]
                   - _quantities(p0, dm.reshape(3, 3), fn)[:6]) / (2 * step)
    sig = np.sqrt(np.maximum(np.einsum("ik,kl,il->i", J, C9, J), 0.0))
    vals = dict(zip(NAMES, (float(x) for x in q)))
    sigmas = {"sigma_" + k: float(s) for k, s in zip(NAMES[:6], sig)}
    return vals, sigmas


def strain_field(xyz0, disp, cov_full, triangles, face_n=None):
    """Per-triangle strain; disp (n,3), cov_full (3n,3n). Returns a list of dicts."""
    if face_n is None:
        face_n = face_plane(xyz0)[3]
    out = []
    for (a, b, c) in triangles:
        ix = np.concatenate([np.arange(3 * i, 3 * i + 3) for i in (a, b, c)])
        vals, sig = triangle_strain(xyz0[[a, b, c]], disp[[a, b, c]],
                                    cov_full[np.ix_(ix, ix)], face_n)
        vals.update(sig)
        vals["vertices"] = (a, b, c)
        out.append(vals)
    return out


def line_strain(xa, xb, da, db, C6):
    """eps_L = (L1 - L0)/L0 and its sigma; C6 the covariance of (da, db)."""
    xa, xb, da, db = (np.asarray(v, float) for v in (xa, xb, da, db))
    L0 = np.linalg.norm(xb - xa)
    L1 = np.linalg.norm(xb + db - xa - da)
    u = (xb + db - xa - da) / L1
    g = np.concatenate([-u, u]) / L0
    return {"L0_m": float(L0), "L1_m": float(L1), "line_strain": float((L1 - L0) / L0),
            "dL_m": float(L1 - L0), "sigma_line_strain": float(np.sqrt(g @ C6 @ g))}
