"""Automatic correspondence of uncoded targets across photos.

1. *Orientation from the coded targets*: a network of the coded targets
   only (their ids are known) is oriented by the engine itself
   (:func:`approximations.initial_state` inside :func:`adjustment.adjust`:
   relative orientation, resections, forward intersection, bundle), which
   gives every photo's exterior orientation and the camera's interior
   parameters.
2. *Hypotheses from epipolar geometry*: for every pair of oriented photos
   with a usable baseline, each uncoded detection's ray in one photo is
   compared with the rays of the other: candidates lie within ``tol_px`` of
   its epipolar line and intersect it in front of both photos within the
   depth range of the coded targets.  Each candidate pair is intersected.
3. *Confirmation by reprojection*: the point is projected into every
   oriented photo; a photo supports it when exactly one detection lies
   within ``tol_px``.  Two or more detections within the tolerance make that
   ray *ambiguous*: it is flagged and left out, not guessed.  The point is
   re-intersected from its supporting rays and checked again (three times).
4. *Selection*: hypotheses are ranked by their number of rays (then by
   RMS misfit).  A hypothesis is accepted when it shares no detection with
   a better accepted one; a hypothesis whose detections belong to two
   accepted points is explained by them (each detection images one target);
   when two different points claim the same detections, with the same
   number of stations and fits not significantly different (F test), both
   are flagged and left out.  A point needs
   ≥ 3 rays, or 2 rays when it projects into no other oriented photo (a
   2-ray point that another photo should see but does not is rejected).

The engine's data snooping in the final bundle is the last guard.
"""
import functools
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree
from scipy.stats import f as f_dist

from ..adjustment import adjust
from ..camera_model import Camera, correct, distort
from ..errors import AdjustmentError
from ..network import Network
from ..parallel import ordered_map
from ..rotation import rotation_matrix
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class Orientation:
    """Exterior orientation (n_images, 6; NaN when not oriented), interior
    parameters per camera, coded target coordinates and the fit's RMS."""
    eo: np.ndarray
    interior: np.ndarray
    points: dict
    rms_px: float
    calib: str
    warnings: list = field(default_factory=list)

    def oriented(self):
        return ~np.isnan(self.eo[:, 0])


@dataclass
class MatchResult:
    """``tracks``: list of (name, xyz, [(image index, detection index)]);
    ``flagged``: ambiguous cases (dicts); ``stats``: counts for reports."""
    tracks: list
    flagged: list
    stats: dict
    labels: dict                     # (image index, detection index) -> new target name


def orient_from_coded(cameras, image_names, image_camera, coded_obs, calib="c,xp,yp,k1,k2",
                      sigma_px=0.2):
    """Orient the photos from the coded targets alone.

    ``coded_obs``: iterable of (image index, target name, col, row).  The
    engine's own approximations and bundle (free network, data snooping)
    are used; when the self-calibration ``calib`` fails it falls back to
    the cameras' given interior (``none``).  Raises AdjustmentError when
    fewer than two photos can be oriented."""
    obs = list(coded_obs)
    names = sorted({o[1] for o in obs})
    tix = {n: k for k, n in enumerate(names)}
    if len(names) < 6:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "only {n} coded target(s) found in the photos: at least 6 "
                                      "(8 shared by two photos) are needed to orient them"),
                                      n=len(names)))
    net = Network([Camera(c.name, c.width_px, c.height_px, c.pixel_size_mm, c.params)
                   for c in cameras], list(image_names), np.asarray(image_camera, int), names,
                  np.array([o[0] for o in obs], int), np.array([tix[o[1]] for o in obs], int),
                  np.array([[o[2], o[3]] for o in obs], float), np.full(len(obs), sigma_px))
    last = None
    for cal in dict.fromkeys([calib, "none"]):
        try:
            res = adjust(net, calib=cal, reject=True)
        except (AdjustmentError, np.linalg.LinAlgError) as exc:
            last = exc
            continue
        r = res.residual_px[res.active]
        rms = float(np.sqrt(np.mean(r ** 2))) if len(r) else np.inf
        if res.converged and rms < 3.0 and res.image_used.sum() >= 2:
            break
        last = AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                       "EngineMessages",
                                       "orientation from the coded targets did not converge (RMS "
                                       "{rms:.2f} px)"),
                                       rms=rms))
    else:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "the photos cannot be oriented from the coded targets: "
                                      "{last}"),
                                      last=last))
    eo = res.state.eo.copy()
    eo[~res.image_used] = np.nan
    pts = {names[t]: res.state.points[t].copy() for t in np.flatnonzero(res.point_used)}
    warn = list(res.warnings)
    for j in np.flatnonzero(~res.image_used):
        warn.append(Message(QT_TRANSLATE_NOOP(
                            "EngineMessages",
                            "photo '{image_names}' could not be oriented from the coded targets; "
                            "its uncoded targets are not matched"),
                            image_names=image_names[j]))
    return Orientation(eo, res.state.interior.copy(), pts, rms, cal, warn)


def _rays(cam, interior, eo, col, row):
    """Unit world directions of the rays through pixels (col, row)."""
    x, y = cam.pixel_to_image(col, row)
    xc, yc = correct(np.asarray(x, float), np.asarray(y, float), interior)
    m = rotation_matrix(eo[3], eo[4], eo[5])
    d = np.stack([xc, yc, np.full(len(xc), -interior[0])], 1) @ m
    return d / np.linalg.norm(d, axis=1)[:, None]


def _project(cam, interior, eo, pts):
    """Pixel positions of points (n, 3) and a mask of those in front: as
    :func:`collinearity.pixels_of` with one EO, its rotation computed once."""
    pts = np.atleast_2d(pts)
    m = _rotation(float(eo[3]), float(eo[4]), float(eo[5]))
    q = np.einsum("nij,nj->ni", np.broadcast_to(m, (len(pts), 3, 3)), pts - eo[:3])
    c = np.full(len(pts), interior[0])
    x, y = -c * q[:, 0] / q[:, 2], -c * q[:, 1] / q[:, 2]
    col, row = cam.image_to_pixel(*distort(x, y, interior))
    return np.stack([col, row], 1), q[:, 2] < 0


@functools.lru_cache(maxsize=256)
def _rotation(omega, phi, kappa):
    """:func:`rotation_matrix` of one photo, kept for its next projection."""
    m = rotation_matrix(omega, phi, kappa)
    m.flags.writeable = False
    return m


def _intersect(centres, dirs, chunk=2048):
    """Least-squares intersection of rays: centres, dirs (m, k, 3) with
    zero dirs for unused rays.  Returns (m, 3); ``chunk`` points at a time
    (the normal matrices of all rays of all points need not be held)."""
    if len(centres) > chunk:
        return np.concatenate([_intersect(centres[i:i + chunk], dirs[i:i + chunk], chunk)
                               for i in range(0, len(centres), chunk)]).reshape(-1, 3)
    p = np.eye(3)[None, None] - dirs[..., :, None] * dirs[..., None, :]
    use = (np.abs(dirs).sum(-1) > 0)[..., None, None]
    p = np.where(use, p, 0.0)
    a = p.sum(1)
    b = np.einsum("mkij,mkj->mi", p, centres)
    det = np.linalg.det(a)
    x = np.full((len(a), 3), np.nan)
    ok = np.abs(det) > 1e-12
    if ok.any():
        x[ok] = np.linalg.solve(a[ok], b[ok][:, :, None])[:, :, 0]
    return x


def match_uncoded(cameras, image_camera, orientation, detections, tol_px=None,
                  min_baseline_ratio=0.05, depth_margin=2.0, max_hypotheses=200000,
                  noise_floor_px=0.02, alpha=1e-3, name_format="U%04d", workers=1):
    """Match uncoded detections across oriented photos.

    ``detections``: list (per image) of (n_k, 2) arrays of pixel positions
    (col, row) of the uncoded targets.  ``tol_px``: matching tolerance in
    pixels (default: 5 × the orientation's RMS, at least 1 px, at most 6 px).
    Returns a :class:`MatchResult`; track members are (image, detection)
    index pairs, track names follow ``name_format``.  ``workers``: threads
    projecting into the photos (the same result for any number)."""
    eo, interior = orientation.eo, orientation.interior
    n_img = len(detections)
    ok_img = orientation.oriented()
    if tol_px is None:
        tol_px = float(np.clip(5.0 * orientation.rms_px, 1.0, 6.0))
    cams = [cameras[image_camera[k]] for k in range(n_img)]
    intr = [interior[image_camera[k]] for k in range(n_img)]
    dets = [np.asarray(d, float).reshape(-1, 2) for d in detections]
    rays = [(_rays(cams[k], intr[k], eo[k], dets[k][:, 0], dets[k][:, 1])
             if ok_img[k] and len(dets[k]) else np.zeros((0, 3))) for k in range(n_img)]
    trees = [cKDTree(d) if len(d) else None for d in dets]
    # depth range of the scene per photo, from the coded targets
    cp = np.array(list(orientation.points.values())) if orientation.points else np.zeros((0, 3))
    depth = np.full((n_img, 2), np.nan)
    for k in np.flatnonzero(ok_img):
        if len(cp):
            dd = np.linalg.norm(cp - eo[k, :3], axis=1)
            depth[k] = dd.min() / depth_margin, dd.max() * depth_margin
    ang_tol = np.array([tol_px * cams[k].pixel_size_mm / intr[k][0] for k in range(n_img)])

    # camera stations: photos taken from (nearly) the same place add no
    # epipolar geometry and count once as independent confirmation
    dscene = np.nanmedian(depth[:, 1]) / depth_margin if len(cp) else 1.0
    station = -np.ones(n_img, int)
    for k in np.flatnonzero(ok_img):
        for s_ in range(k):
            if station[s_] >= 0 and np.linalg.norm(eo[k, :3] - eo[s_, :3]) < \
                    min_baseline_ratio * dscene:
                station[k] = station[s_]
                break
        else:
            station[k] = k
    # ---- 2. hypotheses from epipolar candidates of photo pairs
    seeds = []
    oriented = np.flatnonzero(ok_img)
    for ii, i in enumerate(oriented):
        for j in oriented[ii + 1:]:
            if not len(rays[i]) or not len(rays[j]):
                continue
            if station[i] == station[j] or not np.isfinite(depth[i, 0]):
                continue                       # same station: no epipolar geometry
            base = eo[j, :3] - eo[i, :3]
            bl = np.linalg.norm(base)
            nrm = np.cross(rays[i], base / bl)
            nn = np.linalg.norm(nrm, axis=1)
            nrm /= np.maximum(nn, 1e-12)[:, None]
            dist = np.abs(nrm @ rays[j].T)                 # sine of angle to epipolar plane
            a_idx, b_idx = np.nonzero(dist < max(ang_tol[i], ang_tol[j]))
            if not len(a_idx):
                continue
            # two-ray intersection: C_i + s d_a ≈ C_j + t d_b
            da, db = rays[i][a_idx], rays[j][b_idx]
            w = eo[i, :3] - eo[j, :3]
            aa, bb, cc = 1.0, np.sum(da * db, 1), 1.0
            dd_, ee = np.sum(da * w, 1), np.sum(db * w, 1)
            den = aa * cc - bb * bb
            good = den > 1e-9
            s = np.where(good, (bb * ee - cc * dd_) / np.where(good, den, 1), np.nan)
            t = np.where(good, (aa * ee - bb * dd_) / np.where(good, den, 1), np.nan)
            good &= (s > depth[i, 0]) & (s < depth[i, 1]) & (t > depth[j, 0]) & (t < depth[j, 1])
            x = 0.5 * (eo[i, :3] + s[:, None] * da + eo[j, :3] + t[:, None] * db)
            for a, b, xx in zip(a_idx[good], b_idx[good], x[good]):
                seeds.append((i, a, j, b, xx))
            if len(seeds) > max_hypotheses:
                raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                              "EngineMessages",
                                              "more than {max_hypotheses} candidate matches: the "
                                              "orientation is too poor or the tolerance "
                                              "({tol_px:.1f} px) too wide"),
                                              max_hypotheses=int(max_hypotheses), tol_px=tol_px))
    stats = dict(tol_px=tol_px, uncoded_detections=int(sum(len(d) for d in dets)),
                 oriented_photos=int(ok_img.sum()), candidate_pairs=len(seeds))
    if not seeds:
        stats.update(tracks=0, matched_detections=0, ambiguous_rays=0, ambiguous_points=0,
                     rays_per_track={})
        return MatchResult([], [], stats, {})

    # ---- 3. confirmation by reprojection into every oriented photo
    x = np.array([s[4] for s in seeds])
    seed_members = [((s[0], s[1]), (s[2], s[3])) for s in seeds]
    # (the hypotheses of one target soon share their rays, and so their
    # point, bit for bit: each distinct point is projected and each distinct
    # set of rays intersected once)
    for _ in range(3):
        first, inv = _distinct_rows(x)
        member = _verify(x[first], oriented, cams, intr, eo, dets, trees, tol_px, n_img,
                         workers)[0][inv]
        # re-intersect from the supporting rays
        nray = (member >= 0).sum(1)
        first_m, inv_m = _distinct_rows(member)
        x2 = _reintersect(member[first_m], oriented, eo, rays, n_img)[inv_m]
        upd = (nray >= 2) & np.isfinite(x2[:, 0])
        x = np.where(upd[:, None], x2, x)
    first, inv = _distinct_rows(x)
    member = _verify(x[first], oriented, cams, intr, eo, dets, trees, tol_px, n_img,
                     workers)[0][inv]
    nray = (member >= 0).sum(1)
    expected = _expected(x[first], oriented, cams, intr, eo, n_img, workers=workers)[inv]
    first_c, inv_c = _distinct_rows(np.concatenate([x.view(np.int64), member], 1))
    rms = _misfit(x[first_c], member[first_c], oriented, cams, intr, eo, dets, workers)[inv_c]

    # ---- 4. selection
    keep = (nray >= 2) & np.isfinite(rms)
    # every seed pair must itself be confirmed (its two detections support the point)
    seed_ok = np.array([member[m, a[0]] == a[1] and member[m, b[0]] == b[1]
                        for m, (a, b) in enumerate(seed_members)])
    keep &= seed_ok
    uniq = {}
    for m in np.flatnonzero(keep):
        key = tuple(member[m])
        if key not in uniq or rms[m] < rms[uniq[key]]:
            uniq[key] = m
    floor = max(orientation.rms_px, noise_floor_px)
    nsta = _stations(member, station)
    fit = np.maximum(rms, floor)
    cand = sorted(uniq.values(), key=lambda m: (-nsta[m], fit[m], -nray[m]))
    claimed = {}                  # (k, det) -> accepted index
    accepted, ambiguous = [], set()
    flagged = []
    for m in cand:
        mem = [(k, int(member[m, k])) for k in oriented if member[m, k] >= 0]
        if nsta[m] < 2:
            continue
        if nray[m] < 3 and expected[m] > nray[m]:
            continue              # a 2-ray point that another photo should see: not trusted
        rivals = {claimed[d] for d in mem if d in claimed}
        if not rivals:
            accepted.append(m)
            for d in mem:
                claimed[d] = m
            continue
        same = {r for r in rivals if np.linalg.norm(x[m] - x[r])
                < 2 * tol_px * _gsd(x[r], oriented, cams, intr, eo)}
        if same or len(rivals) > 1:
            continue              # a variant of an accepted point, or explained by two
        for r in rivals:
            if nsta[m] < nsta[r]:
                continue          # a weaker one
            # significantly worse fit (F test on the misfit variances)?
            f_crit = f_dist.ppf(1 - alpha, 2 * nray[m] - 3, 2 * nray[r] - 3)
            if (fit[m] / fit[r]) ** 2 > f_crit:
                continue
            if r not in ambiguous:
                ambiguous.add(r)
                flagged.append(dict(kind="point", rays=int(nray[r]),
                                    members=[(int(k), int(d)) for k, d in
                                             enumerate(member[r]) if d >= 0],
                                    rival=[(int(k), int(d)) for k, d in mem]))
    tracks, labels = [], {}
    rays_hist = {}
    for m in accepted:
        if m in ambiguous:
            continue
        name = name_format % (len(tracks) + 1)
        mem = [(int(k), int(member[m, k])) for k in oriented if member[m, k] >= 0]
        tracks.append((name, x[m].copy(), mem))
        rays_hist[len(mem)] = rays_hist.get(len(mem), 0) + 1
        for d in mem:
            labels[d] = name
    # ambiguous rays of the accepted points: two detections within tolerance
    n_amb_rays = 0
    xt = np.array([t[1] for t in tracks]).reshape(-1, 3)
    _, am_all = _verify(xt, oriented, cams, intr, eo, dets, trees, tol_px, n_img, workers)
    for (name, xx, mem), am in zip(tracks, am_all):
        for k in np.flatnonzero(am):
            n_amb_rays += 1
            flagged.append(dict(kind="ray", target=name, image=int(k)))
    stats.update(tracks=len(tracks), matched_detections=len(labels), ambiguous_rays=n_amb_rays,
                 ambiguous_points=len(ambiguous),
                 rays_per_track={int(k): v for k, v in sorted(rays_hist.items())})
    return MatchResult(tracks, flagged, stats, labels)


def _reintersect(member, oriented, eo, rays, n_img, chunk=2048):
    """Points (m, 3) intersected from the rays of their members (m, n_img;
    -1 none), ``chunk`` points at a time."""
    out = []
    for i in range(0, len(member), chunk):
        mem = member[i:i + chunk]
        cen = np.zeros((len(mem), n_img, 3))
        dirs = np.zeros((len(mem), n_img, 3))
        for k in oriented:
            sel = mem[:, k] >= 0
            cen[sel, k] = eo[k, :3]
            dirs[sel, k] = rays[k][mem[sel, k]]
        out.append(_intersect(cen, dirs, chunk))
    return np.concatenate(out).reshape(-1, 3) if out else np.zeros((0, 3))


def _distinct_rows(a):
    """Indices of the first of each distinct row of ``a`` (bit for bit) and,
    for every row, the index of its distinct row: ``a[first][inverse]`` is
    ``a``."""
    a = np.ascontiguousarray(a)
    v = a.view(np.dtype((np.void, a.dtype.itemsize * a.shape[1]))).ravel()
    _, first, inverse = np.unique(v, return_index=True, return_inverse=True)
    return first, inverse.ravel()


def _stations(member, station):
    """Number of distinct camera stations among each point's members."""
    st = np.sort(np.where(member >= 0, station[None, :], -1), axis=1)
    new = np.ones(st.shape, bool)
    new[:, 1:] = st[:, 1:] != st[:, :-1]
    return ((st >= 0) & new).sum(1)


def _gsd(x, oriented, cams, intr, eo):
    """Object size of one pixel at point x (the nearest photo's scale)."""
    d = min(np.linalg.norm(x - eo[k, :3]) for k in oriented)
    k = oriented[0]
    return d * cams[k].pixel_size_mm / intr[k][0]


def _verify(x, oriented, cams, intr, eo, dets, trees, tol_px, n_img, workers=1):
    """Members (m, n_img): detection index supporting each point in each
    photo (-1 none), and the ambiguity mask (two detections within tol)."""
    member = -np.ones((len(x), n_img), int)
    amb = np.zeros((len(x), n_img), bool)
    fin = np.isfinite(x[:, 0])

    def photo(k):
        if trees[k] is None:
            return None
        px, front = _project(cams[k], intr[k], eo[k], np.where(fin[:, None], x, 0.0))
        ok = front & fin & np.all(np.isfinite(px), 1)
        if not ok.any():
            return None
        nk = min(2, len(dets[k]))
        d, j = trees[k].query(px[ok], k=nk, distance_upper_bound=tol_px)
        d = d.reshape(len(d), -1)
        j = j.reshape(len(j), -1)
        one = np.isfinite(d[:, 0]) & (~np.isfinite(d[:, 1]) if nk == 2 else True)
        two = np.isfinite(d[:, 1]) if nk == 2 else np.zeros(len(d), bool)
        idx = np.flatnonzero(ok)
        return idx[one], j[one, 0], idx[two]
    for k, r in zip(oriented, _per_photo(photo, oriented, workers)):
        if r is not None:
            member[r[0], k] = r[1]
            amb[r[2], k] = True
    return member, amb


def _per_photo(fn, photos, workers):
    """``fn(k)`` for each photo k, in order, in ``workers`` threads."""
    if workers <= 1 or len(photos) < 2:
        return [fn(k) for k in photos]
    return list(ordered_map(fn, photos, workers, mode="thread"))


def _expected(x, oriented, cams, intr, eo, n_img, margin_px=10, workers=1):
    """Number of oriented photos into whose frame each point projects."""
    cnt = np.zeros(len(x), int)
    fin = np.isfinite(x[:, 0])

    def photo(k):
        px, front = _project(cams[k], intr[k], eo[k], np.where(fin[:, None], x, 0.0))
        c = cams[k]
        return (front & fin & (px[:, 0] > margin_px) & (px[:, 1] > margin_px)
                & (px[:, 0] < c.width_px - margin_px) & (px[:, 1] < c.height_px - margin_px))
    for inside in _per_photo(photo, oriented, workers):
        cnt += inside
    return cnt


def _misfit(x, member, oriented, cams, intr, eo, dets, workers=1):
    """RMS reprojection misfit (px) of each point over its members."""
    s2 = np.zeros(len(x))
    n = np.zeros(len(x))
    fin = np.isfinite(x[:, 0])

    def photo(k):
        sel = (member[:, k] >= 0) & fin
        if not sel.any():
            return None
        px, _ = _project(cams[k], intr[k], eo[k], x[sel])
        return sel, np.sum((px - dets[k][member[sel, k]]) ** 2, 1)
    for r in _per_photo(photo, oriented, workers):
        if r is not None:
            s2[r[0]] += r[1]
            n[r[0]] += 1
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, np.sqrt(s2 / np.maximum(n, 1)), np.nan)
