"""Datum of a free network (seed 3.4.6–3.4.9, 4.3.3, 4.3.4).

Without control the normal matrix has a rank defect of 7 (3 translations,
3 rotations, scale) or 6 when scale bars fix the scale.  ``null_space``
builds H, the motions of every unknown under an infinitesimal similarity
transformation, so that ``N H = 0``.  The inner constraints are ``G = Hᵀ``
restricted to the object points ("G3", eq. 4.3.3) or to the photos and the
points ("G1G3", eq. 4.3.4).  Any solution is brought into the datum of G by
the S-transformation ``S = I − H (G H)⁻¹ G``, and so is its covariance:
``Q_G = S Q Sᵀ`` for any generalised inverse Q of N — the covariance of the
constrained solution, eq. 3.6.15.
"""
import numpy as np

from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP
from .rotation import (angle_rates_for_object_rotation, angles_from_matrix,
                       rotation_matrix, small_rotation)

DATUM_INNER_POINTS = "inner-points"
DATUM_INNER_ALL = "inner-all"
DATUM_CONTROL = "control"
DATUMS = (DATUM_INNER_POINTS, DATUM_INNER_ALL, DATUM_CONTROL)


def null_space_blocks(points, eo, with_scale, centre=None):
    """The similarity motions (7 or 6 columns) of points (n, 3, d) and of the
    exterior orientations (m, 6, d).  Coordinates are taken relative to
    ``centre`` (default: the centroid of the points), which keeps H well
    conditioned; any centre spans the same null space."""
    d = 7 if with_scale else 6
    if centre is None:
        centre = points.mean(axis=0)
    p = points - centre
    c = eo[:, :3] - centre
    hp = np.zeros((len(points), 3, d))
    he = np.zeros((len(eo), 6, d))
    for k in range(3):
        e = np.zeros(3)
        e[k] = 1.0
        hp[:, k, k] = 1.0
        he[:, k, k] = 1.0
        hp[:, :, 3 + k] = np.cross(e, p)
        he[:, :3, 3 + k] = np.cross(e, c)
    if len(eo):
        he[:, 3:, 3:6] = angle_rates_for_object_rotation(eo[:, 3], eo[:, 4], eo[:, 5])
    if with_scale:
        hp[:, :, 6] = p
        he[:, :3, 6] = c
    return hp, he


def fit_similarity(src, dst, with_scale=True):
    """Least-squares similarity dst ≈ s R (src − c_src) + c_dst (seed
    5.3.1–5.3.11: centroids, SVD R = U D Vᵀ with the reflection guard D).
    Returns (s, R, c_src, c_dst)."""
    cs, cd = src.mean(axis=0), dst.mean(axis=0)
    a, b = src - cs, dst - cd
    u, sv, vt = np.linalg.svd(b.T @ a)
    dd = np.diag([1.0, 1.0, np.sign(np.linalg.det(u @ vt))])
    r = u @ dd @ vt
    s = np.trace(np.diag(sv) @ dd) / np.sum(a * a) if with_scale else 1.0
    return s, r, cs, cd


def transform_state(transform, points, eo):
    """Points and exterior orientations moved by a similarity
    (s, R, c_src, c_dst) of :func:`fit_similarity` (NaN rows stay NaN)."""
    s, r, cs, cd = transform
    new_pts = s * (points - cs) @ r.T + cd
    new_eo = eo.copy()
    ok = ~np.isnan(eo[:, 0])
    new_eo[ok, :3] = s * (eo[ok, :3] - cs) @ r.T + cd
    m = rotation_matrix(eo[ok, 3], eo[ok, 4], eo[ok, 5]) @ r.T
    new_eo[ok, 3], new_eo[ok, 4], new_eo[ok, 5] = angles_from_matrix(m)
    return new_pts, new_eo


def apply_similarity(params7, points, eo, centre):
    """Apply X' = s R (X − centre) + centre + t with params7 =
    (tx, ty, tz, θx, θy, θz, ln s) (the last may be absent) to points and to
    the exterior orientations (M' = M Rᵀ)."""
    t = params7[:3]
    r = small_rotation(params7[3:6])
    s = np.exp(params7[6]) if len(params7) > 6 else 1.0
    new_pts = s * (points - centre) @ r.T + centre + t
    new_eo = eo.copy()
    new_eo[:, :3] = s * (eo[:, :3] - centre) @ r.T + centre + t
    m = rotation_matrix(eo[:, 3], eo[:, 4], eo[:, 5]) @ r.T
    new_eo[:, 3], new_eo[:, 4], new_eo[:, 5] = angles_from_matrix(m)
    return new_pts, new_eo


def restore_inner_datum(points, eo, points_ref, eo_ref, datum, with_scale, point_mask=None):
    """Move a converged solution by a similarity transformation until its
    departure from the approximate values (points_ref, eo_ref) satisfies the
    inner constraints G·Δ = 0 — the non-linear counterpart of solving with
    (AᵀWA + GᵀG) at every iteration (eq. 3.5.6).  The iterations move the
    datum points (and the photos) only; the similarity they add up to is then
    applied to everything once."""
    if point_mask is None:
        point_mask = np.ones(len(points), bool)
    pts, ref = points[point_mask], points_ref[point_mask]
    cur_eo = eo
    # the composite X' = a R X + b, M' = M Rᵀ
    a, rot, b = 1.0, np.eye(3), np.zeros(3)
    for _ in range(6):
        # H's columns are motions about the centroid of the datum points
        cur_centre = pts.mean(axis=0)
        hp, he = null_space_blocks(pts, cur_eo, with_scale, cur_centre)
        dp = pts - ref
        gh = np.einsum("nkd,nke->de", hp, hp)
        gd = np.einsum("nkd,nk->d", hp, dp)
        if datum == DATUM_INNER_ALL:
            de = cur_eo - eo_ref
            de[:, 3:] = (de[:, 3:] + np.pi) % (2 * np.pi) - np.pi
            gh += np.einsum("nkd,nke->de", he, he)
            gd += np.einsum("nkd,nk->d", he, de)
        step = -np.linalg.solve(gh, gd)
        pts, cur_eo = apply_similarity(step, pts, cur_eo, cur_centre)
        s_k = np.exp(step[6]) if len(step) > 6 else 1.0
        r_k = small_rotation(step[3:6])
        a, rot = s_k * a, r_k @ rot
        b = s_k * (b - cur_centre) @ r_k.T + cur_centre + step[:3]
        if np.max(np.abs(step)) < 1e-13:
            break
    new_pts = a * points @ rot.T + b
    new_eo = eo.copy()
    new_eo[:, :3] = a * eo[:, :3] @ rot.T + b
    m = rotation_matrix(eo[:, 3], eo[:, 4], eo[:, 5]) @ rot.T
    new_eo[:, 3], new_eo[:, 4], new_eo[:, 5] = angles_from_matrix(m)
    return new_pts, new_eo


#: datum points: at least this many rays ...
DATUM_MIN_RAYS = 3
#: ... and an intersection precision no worse than this many times the median
DATUM_MAX_SIGMA_RATIO = 4.0


def select_datum_points(intersection_cov, rays, min_rays=DATUM_MIN_RAYS,
                        max_ratio=DATUM_MAX_SIGMA_RATIO):
    """The points that define an inner-constraint datum (G3, G1G3): seen in
    at least ``min_rays`` photos and intersected (photos held, so the measure
    does not depend on the datum) with √trace σ no worse than ``max_ratio``
    times the median of such points.  Weak and undetermined points then leave
    the datum, and so the σ of the others, untouched: inner constraints
    minimise the trace over their points (seed 3.4.6–3.4.9), and one weak
    point in that sum would pull the whole datum towards itself.

    ``intersection_cov``: (n, 3, 3), NaN where a point is not intersected
    (parallel rays included);
    ``rays``: (n,) number of active observations.  Returns (mask, rule) where
    rule is a short description for reports; when fewer than three points
    qualify every intersected point with two or more rays is used."""
    rays = np.asarray(rays)
    tr = np.einsum("nii->n", intersection_cov)
    ok = np.isfinite(tr) & (tr > 0) & (rays >= 2)
    cand = ok & (rays >= min_rays)
    if cand.sum() >= 3:
        s = np.sqrt(tr[cand])
        limit = max_ratio * np.median(s)
        mask = cand & (np.sqrt(np.where(ok, tr, np.inf)) <= limit)
        if mask.sum() >= 3:
            return mask, Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "targets with >= {min_rays} rays and an intersection sigma "
                "within {max_ratio:g} x the median"), min_rays=min_rays, max_ratio=max_ratio)
    return ok, Message(QT_TRANSLATE_NOOP(
        "EngineMessages", "every intersected target (too few with >= {min_rays} rays)"),
        min_rays=min_rays)
