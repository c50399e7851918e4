"""Approximate values with no prior information (seed 2.7).

From scratch, with no control at all: relative orientation of the best
conditioned photo pair (essential matrix on normalised coordinates, OpenCV),
then, photo by photo, resection of the photo that sees most known points and
forward intersection (eq. 2.7.11) of the points it adds.  When control points
exist the result is moved onto them by a similarity transformation; when
scale bars exist, it is scaled to them.
"""
import contextlib

import numpy as np
import cv2

from .camera_model import correct
from .dlt import dlt_resection, intersect_many, planar_resection
from .datum import fit_similarity, transform_state
from .errors import AdjustmentError
from .rotation import angles_from_matrix, rotation_matrix

_D = np.diag([1.0, -1.0, -1.0])   # OpenCV camera (y down, z forward) ↔ seed camera


def normalised_coordinates(net, interior=None):
    """Corrected image coordinates divided by c, in OpenCV's convention."""
    xy, _ = net.obs_image_mm()
    cams = net.obs_camera()
    out = np.empty_like(xy)
    for k, cam in enumerate(net.cameras):
        p = cam.params if interior is None else interior[k]
        sel = cams == k
        xc, yc = correct(xy[sel, 0], xy[sel, 1], p)
        out[sel, 0] = xc / p[0]
        out[sel, 1] = -yc / p[0]
    return out


def _eo_from_cv(rvec, tvec):
    """Seed EO of a camera whose OpenCV pose maps X_cv = D X to p = R X_cv + t."""
    r, _ = cv2.Rodrigues(np.asarray(rvec, float))
    m = _D @ r @ _D
    x0 = -m.T @ (_D @ np.asarray(tvec, float).ravel())
    return np.array([*x0, *angles_from_matrix(m)])


def _cv_from_eo(eo):
    m = rotation_matrix(*eo[3:])
    r = _D @ m @ _D
    t = -_D @ m @ eo[:3]
    return cv2.Rodrigues(r)[0], t


def _pair_scores(net, nxy, max_pairs=15):
    n = net.n_images
    vis = np.zeros((n, net.n_targets), bool)
    vis[net.obs_image, net.obs_target] = True
    common = vis.astype(np.int32) @ vis.T.astype(np.int32)
    np.fill_diagonal(common, 0)
    iu = np.triu_indices(n, 1)
    order = np.argsort(-common[iu])[:max_pairs]
    return [(iu[0][k], iu[1][k], common[iu][k]) for k in order if common[iu][k] >= 8], vis


def _obs_lookup(net):
    lut = -np.ones((net.n_images, net.n_targets), int)
    lut[net.obs_image, net.obs_target] = np.arange(net.n_obs)
    return lut


@contextlib.contextmanager
def repeatable_ransac(seed=20030401):
    """OpenCV's RANSAC with a fixed random seed in one thread, so that the
    same data give the same start values every time (its multi-threaded
    RANSAC drew differently from run to run; the inner-constraint datum of a
    free network follows the start values)."""
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    cv2.setRNGSeed(seed)
    try:
        yield
    finally:
        cv2.setNumThreads(threads)


def relative_orientation(p1, p2, threshold=4e-3):
    """Relative orientation of two photos from normalised coordinates:
    R, t (unit baseline), inlier mask and the median parallax angle (deg).
    The threshold (normalised units) tolerates the lens distortion that is
    not yet known."""
    with repeatable_ransac():
        e, mask = cv2.findEssentialMat(p1, p2, np.eye(3), method=cv2.RANSAC, prob=0.999,
                                       threshold=threshold)
    if e is None or e.shape != (3, 3):
        return None
    _, r, t, mask2 = cv2.recoverPose(e, p1, p2, np.eye(3), mask=mask)
    inl = mask2.ravel() > 0
    if inl.sum() < 6:
        return None
    # parallax: angle between the two rays of each point
    d1 = np.c_[p1, np.ones(len(p1))]
    d2 = (r.T @ np.c_[p2, np.ones(len(p2))].T).T
    cosang = np.sum(d1 * d2, axis=1) / np.linalg.norm(d1, axis=1) / np.linalg.norm(d2, axis=1)
    ang = np.degrees(np.arccos(np.clip(cosang[inl], -1, 1)))
    return r, t.ravel(), inl, float(np.median(ang))


def resect(nxy_obs, xyz, eo_guess=None):
    """Exterior orientation of one photo from ≥ 6 known points (normalised
    coordinates): OpenCV's RANSAC PnP, with the DLT of eq. 2.7.2 as fallback."""
    obj = (_D @ xyz.T).T.astype(np.float64)
    img = nxy_obs.astype(np.float64)
    with repeatable_ransac():
        ok, rvec, tvec, inl = cv2.solvePnPRansac(obj, img, np.eye(3), None,
                                                 reprojectionError=8e-3, iterationsCount=200,
                                                 flags=cv2.SOLVEPNP_EPNP)
    if ok and inl is not None and len(inl) >= 6:
        inl = inl.ravel()
        rvec, tvec = cv2.solvePnPRefineLM(obj[inl], img[inl], np.eye(3), None, rvec, tvec)
        return _eo_from_cv(rvec, tvec), inl
    xy = np.c_[nxy_obs[:, 0], -nxy_obs[:, 1]]     # seed image coords for c = 1
    try:
        c, xp, yp, eo = dlt_resection(xy, xyz)
    except ValueError:
        eo = planar_resection(xy, xyz, 1.0)
    return eo, np.arange(len(xyz))


def initial_state(net, max_reprojection=1.5e-2):
    """Approximate interior, EO and points for every photo and target.

    Returns (interior, eo, points, warnings).  Photos that cannot be oriented
    and points with fewer than two usable rays are reported in warnings and
    left as NaN (the caller drops them)."""
    warnings = []
    interior = np.array([c.params for c in net.cameras])
    nxy = normalised_coordinates(net, interior)
    lut = _obs_lookup(net)
    vis = lut >= 0
    eo, points, oriented = _start_from_control(net, nxy, interior, vis, lut)
    if oriented:
        triangulate(net, nxy, eo, points, vis, max_reprojection)
        points[net.control_target] = net.control_xyz
    else:
        eo, points, oriented = _start_from_pair(net, nxy, vis, lut, warnings)
        triangulate(net, nxy, eo, points, vis, max_reprojection)
    while len(oriented) < net.n_images:
        known = ~np.isnan(points[:, 0])
        counts = (vis & known[None]).sum(axis=1)
        counts[list(oriented)] = -1
        k = int(np.argmax(counts))
        if counts[k] < 6:
            break
        tg = np.flatnonzero(vis[k] & known)
        try:
            eo_k, inl = resect(nxy[lut[k, tg]], points[tg])
        except (cv2.error, ValueError, np.linalg.LinAlgError):
            eo_k = None
        oriented.add(k)
        if eo_k is None or not np.all(np.isfinite(eo_k)):
            warnings.append("photo '%s' could not be resected" % net.image_names[k])
            continue
        eo[k] = eo_k
        triangulate(net, nxy, eo, points, vis, max_reprojection, targets=vis[k])
    # last pass: points seen under small angles are weak but still usable
    triangulate(net, nxy, eo, points, vis, max_reprojection, targets=np.isnan(points[:, 0]),
                 min_angle_deg=0.05)
    for k in range(net.n_images):
        if np.isnan(eo[k, 0]):
            warnings.append("photo '%s' sees too few oriented targets and was left out"
                            % net.image_names[k])
    # remove the arbitrary scale of the relative orientation
    _fit_datum(net, eo, points, warnings)
    if len(net.control_target):
        points[net.control_target] = net.control_xyz
    return interior, eo, points, warnings


def _start_from_pair(net, nxy, vis, lut, warnings):
    """Relative orientation of the best conditioned photo pair: the first
    photo defines the frame (its camera axes), the baseline the unit."""
    pairs, _ = _pair_scores(net, nxy)
    if not pairs:
        raise AdjustmentError("no two photos share 8 or more targets: the network cannot be "
                              "oriented from scratch")
    best = None
    for i, j, n in pairs:
        common = np.flatnonzero(vis[i] & vis[j])
        ro = relative_orientation(nxy[lut[i, common]], nxy[lut[j, common]])
        if ro is None:
            continue
        r, t, inl, ang = ro
        score = inl.sum() * min(ang, 8.0)
        if best is None or score > best[0]:
            best = (score, i, j, r, t, ang)
    if best is None:
        raise AdjustmentError("relative orientation failed for every photo pair")
    _, i, j, r, t, ang = best
    if ang < 1.0:
        warnings.append("the best photo pair ('%s', '%s') has a small parallax (%.1f°); "
                        "the approximate values may be poor"
                        % (net.image_names[i], net.image_names[j], ang))
    eo = np.full((net.n_images, 6), np.nan)
    eo[i] = 0.0
    eo[j] = _eo_from_cv(cv2.Rodrigues(r)[0], t)
    return eo, np.full((net.n_targets, 3), np.nan), {i, j}


def _start_from_control(net, nxy, interior, vis, lut):
    """DLT resection (eq. 2.7.2–2.7.6, 2.7.10) of every photo that sees ≥ 6
    non-coplanar control points, or the planar form (2.7.7) for ≥ 4 control
    points on a plane.  Returns the oriented photos (an empty set when fewer
    than two photos can be resected this way)."""
    eo = np.full((net.n_images, 6), np.nan)
    points = np.full((net.n_targets, 3), np.nan)
    if len(net.control_target) < 4:
        return eo, points, set()
    ctrl = np.full((net.n_targets, 3), np.nan)
    ctrl[net.control_target] = net.control_xyz
    has = ~np.isnan(ctrl[:, 0])
    oriented = set()
    for k in range(net.n_images):
        tg = np.flatnonzero(vis[k] & has)
        if len(tg) < 5:                 # one point more than the minimum, as a check
            continue
        xyz = ctrl[tg]
        sv = np.linalg.svd(xyz - xyz.mean(axis=0), compute_uv=False)
        c = interior[net.image_camera[k], 0]
        xy = np.c_[nxy[lut[k, tg], 0], -nxy[lut[k, tg], 1]] * c       # corrected mm
        try:
            if sv[1] < 1e-3 * sv[0]:
                continue                         # collinear control: no resection
            if sv[2] < 0.02 * sv[0]:
                e = planar_resection(xy, xyz, c)
            elif len(tg) >= 7:
                e = dlt_resection(xy, xyz)[3]
            else:
                continue
        except (ValueError, np.linalg.LinAlgError):
            continue
        if np.all(np.isfinite(e)) and _reprojection_rms(nxy[lut[k, tg]], xyz, e) < 1e-2:
            eo[k] = e
            oriented.add(k)
    if len(oriented) < 2:
        return np.full((net.n_images, 6), np.nan), points, set()
    return eo, points, oriented


def _reprojection_rms(nxy, xyz, eo):
    """RMS misfit (normalised units) of known points in a resected photo."""
    m = rotation_matrix(*eo[3:])
    q = (xyz - eo[:3]) @ m.T
    if not np.all(q[:, 2] < 0):
        return np.inf
    pr = np.c_[-q[:, 0] / q[:, 2], q[:, 1] / q[:, 2]]      # OpenCV's y down
    return float(np.sqrt(np.mean(np.sum((pr - nxy) ** 2, axis=1))))


def triangulate(net, nxy, eo, points, vis, max_reprojection, targets=None,
                 min_angle_deg=1.0):
    """Intersect the targets (all, or those flagged in ``targets``) with ≥ 2
    rays from oriented photos (2.7.11), rejecting rays that miss the point by
    more than ``max_reprojection`` (normalised units)."""
    ok_img = ~np.isnan(eo[:, 0])
    sel = ok_img[net.obs_image]
    if targets is not None:
        sel &= targets[net.obs_target]
    if not sel.any():
        return
    oi, ot = net.obs_image[sel], net.obs_target[sel]
    # the targets concerned, numbered 0 … ng−1: arrays of their size only
    tg, ot = np.unique(ot, return_inverse=True)
    ng = len(tg)
    xy = np.c_[nxy[sel, 0], -nxy[sel, 1]]
    m_img = np.full((len(eo), 3, 3), np.nan)
    m_img[ok_img] = rotation_matrix(eo[ok_img, 3], eo[ok_img, 4], eo[ok_img, 5])
    for _ in range(2):
        m = m_img[oi]
        x, amax, n = intersect_many(ot, xy, eo[oi], np.ones(len(oi)), m)
        if len(x) < ng:
            x = np.vstack([x, np.full((ng - len(x), 3), np.nan)])
            amax = np.r_[amax, np.zeros(ng - len(amax))]
        # reprojection check
        q = np.einsum("nij,nj->ni", m, x[ot] - eo[oi, :3])
        pr = np.c_[-q[:, 0] / q[:, 2], -q[:, 1] / q[:, 2]]
        err = np.linalg.norm(pr - xy, axis=1)
        bad = ~(err < max_reprojection) | ~(q[:, 2] < 0)
        if not bad.any():
            break
        keep = ~bad
        oi, ot, xy = oi[keep], ot[keep], xy[keep]
    good = (amax[:ng] > min_angle_deg) & np.isfinite(x[:ng, 0])
    cnt = np.bincount(ot, minlength=ng) if len(ot) else np.zeros(ng, int)
    good &= cnt >= 2
    points[tg[good]] = x[good]


def _fit_datum(net, eo, points, warnings):
    """Move the approximate solution onto the control points (similarity) or
    scale it to the scale bars; otherwise scale it so that the mean distance
    from the photos to the targets is about 10 units."""
    ok_p = ~np.isnan(points[:, 0])
    ctrl = [(t, xyz) for t, xyz in zip(net.control_target, net.control_xyz) if ok_p[t]]
    if len(ctrl) >= 3:
        idx = np.array([t for t, _ in ctrl])
        dst = np.array([x for _, x in ctrl])
        _apply_similarity_from(points[idx], dst, eo, points)
        return
    if net.scalebars:
        ratios = [b.length_m / np.linalg.norm(points[b.start] - points[b.end])
                  for b in net.scalebars if ok_p[b.start] and ok_p[b.end]]
        s = float(np.median(ratios)) if ratios else None
    else:
        s = None
    if s is None:
        okc = ~np.isnan(eo[:, 0])
        dist = np.linalg.norm(points[ok_p].mean(axis=0) - eo[okc, :3], axis=1).mean()
        s = 10.0 / dist
    centre = points[ok_p].mean(axis=0)
    points[ok_p] = (points[ok_p] - centre) * s
    okc = ~np.isnan(eo[:, 0])
    eo[okc, :3] = (eo[okc, :3] - centre) * s


def _apply_similarity_from(src, dst, eo, points):
    """Apply to all points and photos the similarity that maps src onto dst."""
    points[:], eo[:] = transform_state(fit_similarity(src, dst), points, eo)
