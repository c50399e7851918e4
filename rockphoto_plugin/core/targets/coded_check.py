"""Consistency of the coded targets once the photos are oriented.

A code ring read as another valid code (two sectors in shadow) passes the
decoder's checks.  After the orientation from the coded targets every
coded observation's ray must agree with the rest of that id's rays:

1. *Rays*: for each id seen in ≥ 3 oriented photos, each ray's residual
   (px) is the reprojection of the point intersected from the id's other
   rays.  A ray whose residual exceeds its tolerance — the larger of
   ``TOL_SIGMAS`` × its sigma (detector's, combined with the orientation's
   RMS) and the radius of its imaged dot: beyond that it does not image that
   dot — is dropped from the id, worst first, until the rest agree.
2. *Duplicates*: an id whose rays all pass within their tolerance of
   another id's point, or whose point lies within a target diameter (the
   printed target's, from the imaged dot sizes) of it, is the same target
   read as two codes; the id with more consistent rays is kept, the other
   is named and dropped.  (Rays of one station alone intersect poorly, so
   the rays are tested, not only the points.)
3. *Re-identification*: each dropped observation is given to the kept id
   whose point projects within its tolerance when exactly one does and that
   id has no observation in that photo (the misread target itself);
   otherwise it becomes an uncoded detection, for the matcher to use or
   leave.
"""
from collections import defaultdict

import numpy as np

from . import ringcodes
from .matching import _intersect, _project, _rays
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

#: a ray disagrees beyond this many of its sigmas (or its dot's radius)
TOL_SIGMAS = 5.0


def _tolerance(sigma, diameter, rms):
    d = np.where(np.isfinite(diameter), diameter, 0.0)
    return np.maximum(TOL_SIGMAS * np.hypot(sigma, rms), 0.5 * d)


def _target_size(cameras, image_camera, orientation, rows, k_of, members, x):
    """Diameter (m) of the printed target from its imaged dot sizes."""
    if not len(members) or not np.isfinite(x[0]):
        return 0.0
    s = []
    for j in members:
        k = k_of[j]
        cam = cameras[image_camera[k]]
        dist = np.linalg.norm(x - orientation.eo[k, :3])
        s.append(rows[j][5] * cam.pixel_size_mm / orientation.interior[image_camera[k]][0] * dist)
    kind = rows[members[0]][6]
    outer = ringcodes.outer_radius(kind) if kind in ringcodes.KINDS else 1.0
    return outer * float(np.nanmedian(s))


def check_coded(cameras, image_camera, orientation, image_index, coded):
    """Check the coded rows (image, target, col, row, sigma, diameter, kind,
    minor, angle) against the orientation.  Returns (kept rows — misreads
    given to their target —, rows that became uncoded, report dict,
    warnings)."""
    eo, intr = orientation.eo, orientation.interior
    ok_img = orientation.oriented()
    n_img = len(eo)
    rows = [list(r) for r in coded]
    k_of = np.array([image_index[r[0]] for r in rows], int)
    xy = np.array([r[2:4] for r in rows], float).reshape(-1, 2)
    tol = _tolerance(np.array([r[4] for r in rows], float),
                     np.array([r[5] for r in rows], float), orientation.rms_px)
    dirs = np.zeros((len(rows), 3))
    for k in np.flatnonzero(ok_img):
        sel = k_of == k
        if sel.any():
            ci = image_camera[k]
            dirs[sel] = _rays(cameras[ci], intr[ci], eo[k], xy[sel, 0], xy[sel, 1])

    def points(members):
        """Points (m, 3) intersected from rows ``members`` (m, n_img; -1 none)."""
        use = members >= 0
        cen = np.where(use[..., None], eo[None, :, :3], 0.0)
        return _intersect(cen, np.where(use[..., None], dirs[np.maximum(members, 0)], 0.0))

    def residuals(members, x):
        """Reprojection residual (px) of each member ray (inf if behind, nan
        where no ray)."""
        out = np.full(members.shape, np.nan)
        fin = np.isfinite(x[:, 0])
        for k in np.flatnonzero(ok_img):
            sel = (members[:, k] >= 0) & fin
            if sel.any():
                ci = image_camera[k]
                px, front = _project(cameras[ci], intr[ci], eo[k], x[sel])
                r = np.hypot(*(px - xy[members[sel, k]]).T)
                out[np.flatnonzero(sel), k] = np.where(front, r, np.inf)
        out[(members >= 0) & ~fin[:, None]] = np.inf
        return out

    def within_tol(members, x):
        res = residuals(members, x)
        t = tol[np.maximum(members, 0)]
        return np.all(np.where(members >= 0, res <= t, True), 1), res

    by_id = defaultdict(lambda: -np.ones(n_img, int))
    twice = defaultdict(list)            # (id, photo) read twice in one photo
    for j, r in enumerate(rows):
        k = k_of[j]
        if ok_img[k]:
            prev = int(by_id[r[1]][k])
            if (r[1], k) in twice or prev >= 0:
                twice[(r[1], k)] += [j] + ([prev] if prev >= 0 else [])
                by_id[r[1]][k] = -1
            else:
                by_id[r[1]][k] = j
    dropped, report_rays = [], []

    def drop_ray(j, ident, res):
        dropped.append(j)
        report_rays.append(dict(j=j, image=rows[j][0], read_as=ident,
                                residual_px=round(float(res), 3), tol_px=round(float(tol[j]), 3)))
    # 1. rays that disagree with the rest of their id, worst first
    for ident, mem in by_id.items():
        while (mem >= 0).sum() >= 3:
            ks = np.flatnonzero(mem >= 0)
            loo = np.repeat(mem[None], len(ks), 0)
            loo[np.arange(len(ks)), ks] = -1                  # each ray left out in turn
            one = -np.ones_like(loo)
            one[np.arange(len(ks)), ks] = mem[ks]
            res = residuals(one, points(loo))[np.arange(len(ks)), ks]
            worst = int(np.argmax(res / tol[mem[ks]]))
            j = mem[ks[worst]]
            if res[worst] <= tol[j]:
                break
            mem[ks[worst]] = -1
            drop_ray(j, ident, res[worst])
    # an id read twice in one photo: the read that fits its other rays stays
    for (ident, k), js in twice.items():
        mem = by_id[ident]
        x = points(mem[None])
        one = -np.ones((len(js), n_img), int)
        one[:, k] = js
        res = residuals(one, np.repeat(x, len(js), 0))[:, k]
        best = int(np.argmin(res))
        if (mem >= 0).sum() >= 2 and res[best] <= tol[js[best]]:
            mem[k] = js[best]
        for n, j in enumerate(js):
            if mem[k] != j:
                drop_ray(j, ident, res[n])
    # 2. duplicates: two ids whose rays are one target's
    ids = sorted(by_id, key=lambda i: (-(by_id[i] >= 0).sum(), i))
    mem = np.array([by_id[i] for i in ids]).reshape(-1, n_img)
    own = points(mem)
    size = np.array([_target_size(cameras, image_camera, orientation, rows, k_of,
                                  mem[n][mem[n] >= 0], own[n]) for n in range(len(ids))])
    report_dup, gone, moved = [], set(), {}
    merged = True
    while merged:                     # again after each pass: a target may have several
        merged, taken = False, set()
        nray = (mem >= 0).sum(1)
        pa, pb = np.triu_indices(len(ids), 1)
        live = np.array([n not in gone for n in range(len(ids))], bool)
        apart = (~np.any((mem[pa] >= 0) & (mem[pb] >= 0), 1) & (nray[pa] > 0) & (nray[pb] > 0)
                 & live[pa] & live[pb])
        pa, pb = pa[apart], pb[apart]
        union = np.where(mem[pa] >= 0, mem[pa], mem[pb])
        x = points(union)
        one_target, _ = within_tol(union, x)
        dist = np.linalg.norm(own[pa] - own[pb], axis=1)
        near = np.isfinite(dist) & (nray[pa] >= 2) & (nray[pb] >= 2) & (dist < size[pa])
        for p_ in np.flatnonzero(one_target | near):
            a, b = pa[p_], pb[p_]
            if a in taken or b in taken:
                continue                          # one merge per target and pass
            taken.update((a, b))
            gone.add(b)
            merged = True
            report_dup.append(dict(kept=ids[a], dropped=ids[b],
                                   distance_m=round(float(dist[p_]), 6)
                                   if np.isfinite(dist[p_]) else None,
                                   rays_kept=int(nray[a]), rays_dropped=int(nray[b]),
                                   by="rays" if one_target[p_] else "distance"))
            members = [int(j) for j in mem[b][mem[b] >= 0]]
            dropped += members
            if one_target[p_]:                    # one target: its rays are a's
                moved.update({j: ids[a] for j in members})
                mem[a], own[a] = union[p_], x[p_]
    keep = [n for n in range(len(ids)) if n not in gone and (mem[n] >= 0).sum() >= 2
            and np.isfinite(own[n, 0])]
    # 3. re-identification of the other dropped observations
    seen = {(k, ids[n]) for n in keep for k in np.flatnonzero(mem[n] >= 0)}
    xyz = own[keep].reshape(-1, 3)
    unc = []
    for j in dropped:
        if j in moved:
            continue
        k = k_of[j]
        ci = image_camera[k]
        px, front = _project(cameras[ci], intr[ci], eo[k], xyz)
        near_j = np.flatnonzero(front & (np.hypot(*(px - xy[j]).T) <= tol[j]))
        cand = [ids[keep[n]] for n in near_j if (k, ids[keep[n]]) not in seen]
        if len(near_j) == 1 and len(cand) == 1:
            moved[j] = cand[0]
            seen.add((k, cand[0]))
        else:
            unc.append(j)
    kept = []
    drop = set(dropped)
    for j, r in enumerate(rows):
        if j in moved:
            r = [r[0], moved[j]] + r[2:]
        elif j in drop:
            continue
        kept.append(tuple(r))
    uncoded = [tuple([rows[j][0], "u_%s_c%04d" % (rows[j][0], n + 1)] + rows[j][2:6]
                     + ["uncoded"] + rows[j][7:]) for n, j in enumerate(unc)]
    fate = {j: moved.get(j, "uncoded") for j in dropped}
    for rec in report_rays:
        rec["now"] = fate[rec.pop("j")]
    for rec in report_dup:
        rec["observations_now"] = sorted({fate[j] for j in dropped
                                          if rows[j][1] == rec["dropped"]})
    warnings = []
    for rec in report_dup:
        where = (Message(QT_TRANSLATE_NOOP("EngineMessages",
                                           "its rays meet that target's in one point"))
                 if rec["by"] == "rays" else
                 Message(QT_TRANSLATE_NOOP("EngineMessages",
                                           "its point lies {distance:.1f} mm from it"),
                         distance=1e3 * rec["distance_m"]))
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "coded target {dropped} is a misread of {kept} in {rays_dropped} "
                                "photo(s) ({where}): {dropped} dropped, its observations given "
                                "to {value}"),
                                dropped=rec["dropped"], kept=rec["kept"],
                                rays_dropped=int(rec["rays_dropped"]), where=where,
                                value=", ".join(rec["observations_now"])))
    for rec in report_rays:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "photo '{image}': the target read as {read_as} is "
                                "{residual_px:.1f} px from that target's other rays (tolerance "
                                "{tol_px:.2f} px): {detail}"),
                                image=rec["image"], read_as=rec["read_as"],
                                residual_px=rec["residual_px"], tol_px=rec["tol_px"],
                                detail=Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                                 "given to {now}"),
                                               now=rec["now"])
                                if rec["now"] != "uncoded" else
                                Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                          "left to the uncoded targets"))))
    report = dict(inconsistent_rays=report_rays, duplicates=report_dup,
                  reassigned=len(moved), to_uncoded=len(unc))
    return kept, uncoded, report, warnings
