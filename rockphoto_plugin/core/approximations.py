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
from .dlt import dlt_resection, intersect_rays, planar_resection, ray_terms
from .datum import fit_similarity, transform_state
from .errors import AdjustmentError
from .rotation import angles_from_matrix, rotation_matrix
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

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


def _pair_scores(vis, max_pairs=15):
    """The photo pairs sharing most targets (at least 8), most first:
    (i, j, number shared)."""
    n = len(vis)
    v = vis.astype(np.float64)                  # a BLAS product: exact for these counts
    common = (v @ v.T).astype(np.int32)
    np.fill_diagonal(common, 0)
    iu = np.triu_indices(n, 1)
    order = np.argsort(-common[iu])[:max_pairs]
    return [(iu[0][k], iu[1][k], common[iu][k]) for k in order if common[iu][k] >= 8]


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
    rays = _Rays(net, nxy)
    eo, points, oriented = _start_from_control(net, nxy, interior, vis, lut)
    from_control = bool(oriented)
    if not from_control:
        eo, points, oriented = _start_from_pair(net, nxy, vis, lut, warnings)
    rays.add(eo)
    rays.intersect(np.arange(net.n_targets), points, max_reprojection)
    if from_control:
        points[net.control_target] = net.control_xyz
    known = ~np.isnan(points[:, 0])
    vis_t = np.ascontiguousarray(vis.T)
    counts = vis_t[known].sum(axis=0)           # known targets per photo, kept up to date
    while len(oriented) < net.n_images:
        c = counts.copy()
        c[list(oriented)] = -1
        k = int(np.argmax(c))
        if c[k] < 6:
            break
        tg = np.flatnonzero(vis[k] & known)
        try:
            eo_k, inl = resect(nxy[lut[k, tg]], points[tg])
        except (cv2.error, ValueError, np.linalg.LinAlgError):
            eo_k = None
        oriented.add(k)
        if eo_k is None or not np.all(np.isfinite(eo_k)):
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "photo '{image_names}' could not be resected"),
                                    image_names=net.image_names[k]))
            continue
        eo[k] = eo_k
        rays.add(eo)
        # the targets photo k sees, intersected again with its ray (those
        # with this one ray only wait for a second)
        tk = np.flatnonzero(vis[k])
        rays.intersect(tk, points, max_reprojection)
        new = tk[~known[tk] & ~np.isnan(points[tk, 0])]
        known[new] = True
        counts += vis_t[new].sum(axis=0)
    _refuse_separate_blocks(net, vis, eo)
    # last pass: points seen under small angles are weak but still usable
    rays.intersect(np.flatnonzero(~known), points, max_reprojection, min_angle_deg=0.05)
    for k in range(net.n_images):
        if np.isnan(eo[k, 0]):
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "photo '{image_names}' sees too few oriented targets and was "
                                    "left out"),
                                    image_names=net.image_names[k]))
    # remove the arbitrary scale of the relative orientation
    _fit_datum(net, eo, points, warnings)
    if len(net.control_target):
        points[net.control_target] = net.control_xyz
    return interior, eo, points, warnings


#: targets two photos must share for a relative orientation of their own (see _pair_scores)
MIN_PAIR_TARGETS = 8


def _photo_list(names, most=6):
    shown = ", ".join(names[:most])
    return shown if len(names) <= most else "%s … (%d photos)" % (shown, len(names))


def _refuse_separate_blocks(net, vis, eo):
    """AdjustmentError when photos left unoriented form a block of their own
    (pairs sharing :data:`MIN_PAIR_TARGETS` targets) that shares too few
    targets with the oriented photos to be joined: the network falls apart,
    and dropping one part photo by photo ("sees too few oriented targets")
    would hide it.  Single photos that cannot be joined stay warnings."""
    from scipy.sparse.csgraph import connected_components

    left = np.flatnonzero(np.isnan(eo[:, 0]))
    if len(left) < 2:
        return
    v = vis[left].astype(np.float64)
    linked = (v @ v.T) >= MIN_PAIR_TARGETS
    n_parts, part = connected_components(linked, directed=False)
    blocks = [left[part == k] for k in range(n_parts) if (part == k).sum() >= 2]
    if not blocks:
        return
    oriented = np.flatnonzero(~np.isnan(eo[:, 0]))
    parts = [oriented] + blocks
    names = [_photo_list([net.image_names[k] for k in p]) for p in parts]
    shared = int((vis[oriented].any(axis=0) & vis[blocks[0]].any(axis=0)).sum())
    raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
        "EngineMessages", "the network falls apart into {n} parts that cannot be joined "
        "(the first two share {shared} target(s)): {parts}; adjust each part on its own, or "
        "add photos that see targets of both"),
        n=len(parts), shared=shared, parts="; ".join("[%s]" % n for n in names)))


#: rays of two photos that a rotation alone maps onto each other within this (radians,
#: the tolerance of the relative orientation) come from one camera position
ONE_POSITION_RAD = 4e-3


def _rotation_only_misfit(p1, p2):
    """Median angle (radians) between the rays of photo 2 and those of photo 1
    turned by the best rotation (Kabsch): about 0 when both photos were taken
    from the same point, the parallax otherwise."""
    d1 = np.c_[p1, np.ones(len(p1))]
    d2 = np.c_[p2, np.ones(len(p2))]
    d1 /= np.linalg.norm(d1, axis=1)[:, None]
    d2 /= np.linalg.norm(d2, axis=1)[:, None]
    u, _, vt = np.linalg.svd(d1.T @ d2)
    r = vt.T @ np.diag([1.0, 1.0, np.sign(np.linalg.det(vt.T @ u.T))]) @ u.T
    cos = np.clip(np.sum(d2 * (d1 @ r.T), axis=1), -1.0, 1.0)
    return float(np.median(np.arccos(cos)))


def _refuse_one_position(net, nxy, vis, lut, pairs):
    """AdjustmentError naming the geometry when every well-linked photo pair
    differs by a rotation only: all photos from one camera position give no
    intersection (seed 4.1.4) and the bundle ends "NOT converged"."""
    misfits = []
    for i, j, _n in pairs:
        common = np.flatnonzero(vis[i] & vis[j])
        misfits.append(_rotation_only_misfit(nxy[lut[i, common]], nxy[lut[j, common]]))
    if misfits and max(misfits) < ONE_POSITION_RAD:
        i, j, _n = pairs[int(np.argmax(misfits))]
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "all photos seem taken from one camera position (photos "
            "'{a}' and '{b}' differ by a turn of the camera only, their rays by "
            "{mrad:.1f} mrad at most): the targets cannot be intersected; take the photos "
            "from two or more positions some distance apart"),
            a=net.image_names[i], b=net.image_names[j], mrad=1e3 * max(misfits)))


def _start_from_pair(net, nxy, vis, lut, warnings):
    """Relative orientation of the best conditioned photo pair: the first
    photo defines the frame (its camera axes), the baseline the unit."""
    pairs = _pair_scores(vis)
    if not pairs:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "no two photos share 8 or more targets: the network cannot "
                                      "be oriented from scratch")))
    best = None
    for i, j, n in pairs:
        if best is not None and best[0] >= 8.0 * n:
            break               # score ≤ n · 8°: no pair further down can do better
        common = np.flatnonzero(vis[i] & vis[j])
        ro = relative_orientation(nxy[lut[i, common]], nxy[lut[j, common]])
        if ro is None:
            continue
        r, t, inl, ang = ro
        score = inl.sum() * min(ang, 8.0)
        if best is None or score > best[0]:
            best = (score, i, j, r, t, ang)
    _refuse_one_position(net, nxy, vis, lut, pairs)
    if best is None:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "relative orientation failed for every photo pair")))
    _, i, j, r, t, ang = best
    if ang < 1.0:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the best photo pair ('{image_names}', '{image_names2}') has a "
                                "small parallax ({ang:.1f}°); the approximate values may be poor"),
                                image_names=net.image_names[i], image_names2=net.image_names[j],
                                ang=ang))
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
    rays = _Rays(net, nxy)
    rays.add(eo)
    rays.intersect(np.arange(net.n_targets) if targets is None else np.flatnonzero(targets),
                   points, max_reprojection, min_angle_deg)


class _Rays:
    """The rays of the oriented photos, grouped by target, for repeated
    forward intersections (2.7.11): each ray's terms (dlt.ray_terms) are
    computed once, when a target it sees is first intersected."""

    def __init__(self, net, nxy):
        self.obs_image, self.obs_target = net.obs_image, net.obs_target
        self.xy = np.c_[nxy[:, 0], -nxy[:, 1]]              # seed image coordinates, c = 1
        self.by_target, self.first = _grouped(net.obs_target, net.n_targets)
        self.by_image, self.first_obs = _grouped(net.obs_image, net.n_images)
        self.terms = np.empty((net.n_obs, 12))
        self.have = np.zeros(net.n_obs, bool)                # terms computed
        self.eo = np.full((net.n_images, 6), np.nan)
        self.m = np.full((net.n_images, 3, 3), np.nan)
        self.on = np.zeros(net.n_images, bool)               # photos whose rays count
        self.n_rays = np.zeros(net.n_targets, int)           # their rays per target

    def add(self, eo):
        """Take in the photos of ``eo`` oriented since the last call."""
        new = ~np.isnan(eo[:, 0]) & ~self.on
        if not new.any():
            return
        self.eo[new] = eo[new]
        self.m[new] = rotation_matrix(eo[new, 3], eo[new, 4], eo[new, 5])
        self.on |= new
        obs = np.concatenate([self.by_image[self.first_obs[k]:self.first_obs[k + 1]]
                              for k in np.flatnonzero(new)])
        self.n_rays += np.bincount(self.obs_target[obs], minlength=len(self.n_rays))

    def intersect(self, targets, points, max_reprojection, min_angle_deg=1.0):
        """Intersect ``targets`` (ascending indices) that have ≥ 2 rays, rays
        missing the point by more than ``max_reprojection`` left out (one
        more intersection for the points that lost rays); the points found
        (ray angle above ``min_angle_deg``, ≥ 2 rays left) are written into
        ``points``, the others left as they were."""
        t = targets[self.n_rays[targets] >= 2]
        if not len(t):
            return
        lo, cnt = self.first[t], self.first[t + 1] - self.first[t]
        obs = self.by_target[np.repeat(lo - np.cumsum(cnt) + cnt, cnt) + np.arange(cnt.sum())]
        obs = obs[self.on[self.obs_image[obs]]]
        groups = np.repeat(np.arange(len(t)), self.n_rays[t])
        todo = obs[~self.have[obs]]
        if len(todo):
            oi = self.obs_image[todo]
            self.terms[todo] = ray_terms(self.xy[todo], self.eo[oi], np.ones(len(todo)),
                                         self.m[oi])
            self.have[todo] = True
        x, amax, n = intersect_rays(groups, self.terms[obs], len(t))
        bad = self._misses(obs, x[groups], max_reprojection)
        if bad.any():
            # the points that lost rays, intersected once more from the rest
            redo = np.unique(groups[bad])
            sel = np.isin(groups, redo) & ~bad
            obs2 = obs[sel]
            g2 = np.searchsorted(redo, groups[sel])
            x2, amax2, _ = intersect_rays(g2, self.terms[obs2], len(redo))
            x[redo], amax[redo] = x2, amax2
            bad2 = self._misses(obs2, x2[g2], max_reprojection)
            n[redo] = np.bincount(g2[~bad2], minlength=len(redo))
        good = (amax > min_angle_deg) & np.isfinite(x[:, 0]) & (n >= 2)
        points[t[good]] = x[good]

    def _misses(self, obs, x, max_reprojection):
        """The rays whose reprojection misses x by more than the tolerance,
        or which see x behind the photo."""
        oi = self.obs_image[obs]
        q = np.einsum("nij,nj->ni", self.m[oi], x - self.eo[oi, :3])
        xy = self.xy[obs]
        dx = -q[:, 0] / q[:, 2] - xy[:, 0]
        dy = -q[:, 1] / q[:, 2] - xy[:, 1]
        return ~(np.sqrt(dx * dx + dy * dy) < max_reprojection) | ~(q[:, 2] < 0)


def _grouped(index, n):
    """The observations ordered by ``index`` (stable) and where each of the
    n groups starts in that order (n + 1 offsets)."""
    return (np.argsort(index, kind="stable"),
            np.r_[0, np.cumsum(np.bincount(index, minlength=n))])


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
