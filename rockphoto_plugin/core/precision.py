"""Precision of the adjusted unknowns (seed 3.6).

* sigma0² = vᵀWv / r with r = equations − unknowns + datum constraints
  (eq. 3.6.14);
* covariance of the constrained solution: Q_G = S Q Sᵀ with the
  S-transformation S = I − H (G H)⁻¹ G of :mod:`datum` applied to the
  generalised inverse Q = (N + G_cᵀG_c)⁻¹ used by the solver.  This equals
  (N + GᵀG)⁻¹ N (N + GᵀG)⁻¹ of eq. 3.6.15 for the datum G; the shortcut of
  3.6.16 is not used because G3 does not span the whole null space;
* σX, σY, σZ as the root mean square of the point variances (eq. 3.6.7) and
  σXYZ as their mean (eq. 3.6.8: root mean square of the three);
* redundancy numbers r_i = 1 − (W A Q Aᵀ)_ii for data snooping.
"""
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from . import datum as datum_mod
from .camera_model import INTERIOR_PARAMS
from .collinearity import point_jacobians
from .normal_equations import _segments, _sum_by, invert_blocks


@dataclass
class Precision:
    sigma0: float
    redundancy: int
    point_cov: np.ndarray        # (n_pt, 3, 3), m², scaled by sigma0²
    interior_cov: np.ndarray     # (n_cam, n_free, n_free)
    eo_sigma: np.ndarray         # (n_img, 6)
    redundancy_numbers: np.ndarray   # (n_active, 2)
    sigma_xyz: tuple             # (σX, σY, σZ, σXYZ)
    correlations: list           # [(camera, p, q, rho)]
    scalebar_tests: list = None  # [ScaleBarTest] (scale bars as observations)


def _q_cc(fact):
    cf, d, binv, gc, scale = fact
    n = len(d)
    inv = sla.cho_solve(cf, np.eye(n), check_finite=False)
    return inv / d[:, None] / d[None, :]


def redundancy_and_sigma0(bundle, sol):
    """(redundancy, sigma0) of a solution: r = n − u + d and sigma0 = √(vᵀPv / r)
    (3.6.14); NaN without redundancy."""
    redundancy = sol.normals.n_equations - bundle.n_unknowns + sol.defect
    sigma0 = np.sqrt(sol.normals.cost / redundancy) if redundancy > 0 else float("nan")
    return redundancy, sigma0


def compute(bundle, sol, sigma0_apriori=None):
    """Precision of a solved bundle; with ``sigma0_apriori`` the covariance is
    scaled by that value instead of the a-posteriori sigma0 (pre-analysis)."""
    if sol.factor is None:
        raise sol.singular
    lay = bundle.layout
    st = sol.state
    nrm = sol.normals
    binv = sol.factor[2]
    redundancy, sigma0 = redundancy_and_sigma0(bundle, sol)
    q_cc = _q_cc(sol.factor)
    n_blk = lay.n_blocks
    fixed_blk = lay.fixed[lay.pt_block >= 0] if n_blk else np.zeros((0, 3), bool)

    g, q_pp, rnum = _point_terms(bundle, sol, q_cc)

    # --- S-transformation into the datum asked for
    q_red = q_cc
    if sol.defect:
        q_pp, q_red = _s_transform(bundle, st, q_pp, q_cc, binv, g, nrm)
    if fixed_blk.any():
        bi, ci = np.nonzero(fixed_blk)
        q_pp[bi, ci, :] = 0.0
        q_pp[bi, :, ci] = 0.0
    # fixed coordinates of points kept in the reduced block (scale-bar ends)
    fixed_red = lay.pt_red_cols[lay.fixed & (lay.pt_red_cols >= 0)]
    if len(fixed_red):
        q_red = q_red.copy()
        q_red[fixed_red, :] = 0.0
        q_red[:, fixed_red] = 0.0

    s2 = (sigma0 if sigma0_apriori is None else sigma0_apriori) ** 2
    npt = len(st.points)
    point_cov = np.zeros((npt, 3, 3))
    elim = lay.pt_block >= 0
    point_cov[elim] = s2 * q_pp[lay.pt_block[elim]]
    for t in np.flatnonzero(~elim):
        c3 = lay.pt_red_cols[t]
        point_cov[t] = s2 * q_red[np.ix_(c3, c3)]
    if sol.undetermined is not None and len(sol.undetermined):
        point_cov[sol.undetermined] = np.nan       # no precision: rays do not intersect
    ncam = len(bundle.net.cameras)
    nf = len(lay.free_interior)
    interior_cov = np.zeros((ncam, nf, nf))
    corr = []
    for k in range(ncam):
        cc = lay.cam_cols[k]
        sc = bundle.int_scale[k, lay.free_interior]
        interior_cov[k] = s2 * q_red[np.ix_(cc, cc)] * sc[:, None] * sc[None, :]
        sd = np.sqrt(np.maximum(np.diag(interior_cov[k]), 1e-300))
        rho = interior_cov[k] / sd[:, None] / sd[None, :]
        for a in range(nf):
            for b in range(a + 1, nf):
                if abs(rho[a, b]) > 0.95:
                    corr.append((bundle.net.cameras[k].name, INTERIOR_PARAMS[lay.free_interior[a]],
                                 INTERIOR_PARAMS[lay.free_interior[b]], float(rho[a, b])))
    eo_sigma = np.sqrt(np.maximum(s2 * np.diag(q_red)[lay.eo_cols], 0.0))
    return Precision(float(sigma0), int(redundancy), point_cov, interior_cov, eo_sigma, rnum,
                     sigma_summary(point_cov, _points_with_rays(bundle)), corr,
                     scalebar_tests(bundle, st, q_red, sigma0))


@dataclass
class ScaleBarTest:
    """One scale bar tested as an observation (seed 3.4.1–3.4.5): residual
    v = given − adjusted length, redundancy number r = 1 − q/σ², normalised
    residual w = |v| / (σ0 σ √r) (None where r is too small to test)."""
    index: int
    adjusted_m: float
    v_m: float
    r: float
    w: object


def scalebar_tests(bundle, st, q_red, sigma0, min_r=1e-3):
    """The data-snooping statistics of every scale bar, from the cofactor of
    the reduced block (the bars' end points are kept there)."""
    lay = bundle.layout
    out = []
    for i, b in enumerate(bundle.net.scalebars):
        d = st.points[b.start] - st.points[b.end]
        dist = float(np.linalg.norm(d))
        u = d / dist
        cols = np.concatenate([lay.pt_red_cols[b.start], lay.pt_red_cols[b.end]])
        a = np.concatenate([u * ~bundle.fixed[b.start], -u * ~bundle.fixed[b.end]])
        q = float(a @ q_red[np.ix_(cols, cols)] @ a)
        r = 1.0 - q / b.sigma_m ** 2
        v = b.length_m - dist
        w = abs(v) / (max(sigma0, 1e-12) * b.sigma_m * np.sqrt(r)) if r > min_r else None
        out.append(ScaleBarTest(i, dist, v, float(r), None if w is None else float(w)))
    return out


def sigma_summary(point_cov, mask):
    """(σX, σY, σZ, σXYZ) over the points of ``mask``: root mean square of
    the variances (eq. 3.6.7) and of the three (eq. 3.6.8)."""
    var = np.einsum("nii->ni", point_cov[mask])
    var = var[np.all(np.isfinite(var), axis=1)]
    sx, sy, sz = np.sqrt(var.mean(axis=0)) if len(var) else (np.nan,) * 3
    sxyz = float(np.sqrt((sx ** 2 + sy ** 2 + sz ** 2) / 3.0))
    return float(sx), float(sy), float(sz), sxyz


def intersection_covariance(bundle, st):
    """Cofactor (n_pt, 3, 3) of each point intersected from its active rays
    with the photos and the camera held (N_pp⁻¹ of the point alone): a
    measure of how well a point is determined that does not depend on the
    datum.  NaN for points with fewer than two rays or parallel rays."""
    img, pt, cam = bundle._obs()
    jp = point_jacobians(img, pt, cam, st.points, st.eo, st.interior)
    w = 1.0 / bundle.obs_sigma[bundle.active] ** 2
    n = _sum_by(pt, np.matmul(np.swapaxes(jp * w[:, None, None], 1, 2), jp),
                bundle.net.n_targets)
    inv, bad = invert_blocks(n)
    rays = np.bincount(pt, minlength=bundle.net.n_targets)
    inv[bad | (rays < 2)] = np.nan
    return inv, rays


def _dense_is_cheaper(stc, lay):
    """Pairs of observations cost ~3·W·(W + 4) multiply-adds each in small
    BLAS products, gathers and sums (~4e-10 s each here); the dense product
    E·Q_cc costs 3·n_points·n_red² at full BLAS speed (~2.5e10 per second
    here).  Networks where every target is in many photos are faster dense
    (measured: ROMA, 3.4 rays per target, pairs 0.1 s; 200 photos × 2,000
    targets, 36 rays, dense 0.44 s against 0.55 s; 300 × 3,000, 55 rays,
    dense 0.92 s against 1.68 s)."""
    w = stc.width
    pairs = stc.n_ordered_pairs * 3 * w * (w + 4) * 4e-10
    dense = 3.0 * lay.n_blocks * lay.n_red ** 2 / 2.5e10
    return dense < pairs


def _point_terms(bundle, sol, q_cc, blocks=None):
    """The point part of the precision for the eliminated observations of
    ``blocks`` (bool per point block; None: all): E = N_pp⁻¹ N_pc per
    observation (n_e, 3, W), Q_pp = N_pp⁻¹ + E Q_cc Eᵀ of those blocks (with
    Q_pc = −E Q_cc accumulated over pairs of observations of a point), and the
    redundancy numbers r = 1 − w (A Q Aᵀ)_ii of the active observations, NaN
    for the eliminated observations outside ``blocks``."""
    lay, stc, nrm = bundle.layout, bundle.struct, sol.normals
    binv = sol.factor[2]
    jp, jc = _jacobians(bundle, sol)
    w = 1.0 / bundle.obs_sigma[bundle.active] ** 2
    rnum = np.full((len(jp), 2), np.nan)
    sub = None if blocks is None else _Sub(stc, lay, blocks)
    sel = None if sub is None or len(sub.sel) == len(stc.elim) else sub.sel
    e = stc.elim if sel is None else stc.elim[sel]
    g = _e_blocks(stc, nrm, binv, sel)
    if sel is None:
        q_pp = binv.copy()
        if len(e):
            r_o = (_e_q_dense(stc, lay, g, q_cc) if _dense_is_cheaper(stc, lay)
                   else _e_q_photo_pairs(stc, g, q_cc))
            q_pp += stc.sum_by_block(np.matmul(r_o, np.swapaxes(g, 1, 2)))
            q_pp_o = q_pp[stc.e_blk]
    else:
        q_pp = binv[sub.blocks]
        if len(e):
            r_o = _e_q_dense(sub, sub, g, q_cc)
            q_pp += _sum_by(sub.e_blk, np.matmul(r_o, np.swapaxes(g, 1, 2)), sub.n_blocks)
            q_pp_o = q_pp[sub.e_blk]
    if len(e):
        rnum[e] = 1.0 - w[e, None] * _aqa_diagonal(stc, jp, jc, q_pp_o, r_o, q_cc, sel)
    if len(stc.red_obs):
        rnum[stc.red_obs] = 1.0 - w[stc.red_obs, None] * _aqa_reduced(stc, jp, jc, q_cc)
    return g, q_pp, rnum


def _jacobians(bundle, sol):
    """J_p (masked by the fixed coordinates) and J_c (exterior, then the free
    interior columns) of the active observations at the solution: those of
    its final factorisation when kept there, else evaluated again."""
    lay = bundle.layout
    ev = getattr(sol, "jacobians", None)
    f, jp, jc = ev if ev is not None else bundle.misclosures(sol.state)[:3]
    if lay.fixed.any():
        jp = jp * (~lay.fixed[bundle.struct.pt])[:, None, :]
    return jp, jc


def _e_blocks(stc, nrm, binv, sel=None):
    """E = N_pp⁻¹ N_pc per eliminated observation, (n_e, 3, W) (or of the
    observations ``sel``)."""
    blk = stc.e_blk if sel is None else stc.e_blk[sel]
    bi = binv[blk]
    w_pe = nrm.w_pe if sel is None else nrm.w_pe[sel]
    w_pi = nrm.w_pi if sel is None else nrm.w_pi[sel]
    return np.concatenate([np.matmul(bi, w_pe), np.matmul(bi, w_pi)], axis=2)


def _photo_blocks(stc, q_cc, gi, gj):
    """Q_cc[cols of photo i, cols of photo j] for the photo pairs (gi, gj)."""
    cols = stc.photo_cols
    return q_cc[cols[gi][:, :, None], cols[gj][:, None, :]]


def _aqa_diagonal(stc, jp, jc, q_pp_o, r_o, q_cc, sel=None):
    """Diagonal of A Q Aᵀ (n, 2) for eliminated observations (all, or the
    positions ``sel`` among them): J_p Q_pp J_pᵀ + 2 J_p Q_pc J_cᵀ + J_c Q_cc J_cᵀ,
    the last per photo as one product with its block of Q_cc."""
    e = stc.elim if sel is None else stc.elim[sel]
    jpe, jce = jp[e], jc[e]
    out = np.einsum("nai,nai->na", np.matmul(jpe, q_pp_o), jpe)
    out -= 2.0 * np.einsum("nai,nai->na", np.matmul(jpe, r_o), jce)
    img = stc.e_img if sel is None else stc.e_img[sel]
    photos = np.unique(img)
    qb = _photo_blocks(stc, q_cc, photos, photos)
    order = np.argsort(img, kind="stable")
    starts = _segments(img[order])
    bounds = np.r_[starts, len(order)]
    width = jce.shape[2]
    for k in range(len(photos)):
        o = order[bounds[k]:bounds[k + 1]]
        jk = jce[o].reshape(-1, width)
        out[o] += np.einsum("ni,ni->n", jk @ qb[k], jk).reshape(-1, 2)
    return out


def _aqa_reduced(stc, jp, jc, q_cc):
    """Diagonal of A Q Aᵀ (n_r, 2) for the observations of points kept in the
    reduced block (scale-bar ends): their columns are all in Q_cc."""
    r = stc.red_obs
    aa = np.concatenate([jc[r], jp[r]], axis=2)
    cc = np.concatenate([stc.cols[r], stc.layout.pt_red_cols[stc.pt[r]]], axis=1)
    return np.einsum("naa->na", _abat(aa, q_cc[cc[:, :, None], cc[:, None, :]]))


def _e_q_photo_pairs(stc, g, q_cc):
    """(E Q_cc)[point of o, cols of o] = Σ_s g_s Q_cc[cols s, cols o] for every
    eliminated observation o, over the observations s of the same point.
    Every pair (s, o) in photos (i, j) uses the same block Q_cc[cols i, cols j]:
    the g_s of all such pairs side by side times that block give their terms
    at once; within one photo pair each o has one s (unless a target was
    measured twice in one photo), so the terms are added into their rows of
    the result directly."""
    n, width = len(g), g.shape[2]
    sa, so, starts, gi, gj = stc.precision_pairs()
    qb = _photo_blocks(stc, q_cc, gi, gj)
    out = np.zeros((n, 3 * width))
    bounds = np.r_[starts, len(sa)]
    for k in range(len(starts)):
        p0, p1 = bounds[k], bounds[k + 1]
        h = (g[sa[p0:p1]].reshape(-1, width) @ qb[k]).reshape(p1 - p0, 3 * width)
        if stc.has_twins:
            np.add.at(out, so[p0:p1], h)
        else:
            out[so[p0:p1]] += h
    return out.reshape(n, 3, width)


def _e_q_dense(stc, lay, g, q_cc, chunk_blocks=500):
    """The same as :func:`_e_q_photo_pairs` through the dense product E·Q_cc,
    block chunk by block chunk (500 points: 3·500 × n_red numbers, ~21 MB
    for 300 photos, as fast as larger chunks)."""
    r_o = np.zeros_like(g)
    n_red = lay.n_red
    by_blk = np.argsort(stc.e_blk, kind="stable")
    blk_sorted = stc.e_blk[by_blk]
    starts = np.searchsorted(blk_sorted, np.arange(0, lay.n_blocks + chunk_blocks, chunk_blocks))
    for c, b0 in enumerate(range(0, lay.n_blocks, chunk_blocks)):
        nb = min(chunk_blocks, lay.n_blocks - b0)
        o = by_blk[starts[c]:starts[c + 1]]
        if len(o) == 0:
            continue
        loc = blk_sorted[starts[c]:starts[c + 1]] - b0
        cols = stc.e_cols[o]
        rows = (3 * loc)[:, None, None] + np.arange(3)[None, :, None]
        flat = (rows * n_red + cols[:, None, :]).ravel()
        e = np.bincount(flat, weights=g[o].ravel(), minlength=3 * nb * n_red)
        z = (e.reshape(3 * nb, n_red) @ q_cc).reshape(nb, 3, n_red)
        r_o[o] = z[loc[:, None, None], np.arange(3)[None, :, None], cols[:, None, :]]
    return r_o


def _abat(a, b):
    """a b aᵀ for stacks of small matrices."""
    return np.matmul(np.matmul(a, b), np.swapaxes(a, 1, 2))


def _points_with_rays(bundle):
    used = np.zeros(bundle.net.n_targets, bool)
    used[bundle.net.obs_target[bundle.active]] = True
    return used


def _blocks_in_datum(h_p, lay, in_datum):
    """H of the eliminated point blocks, zero for points outside the datum."""
    keep = np.zeros(lay.n_blocks, bool)
    elim = lay.pt_block >= 0
    keep[lay.pt_block[elim]] = in_datum[elim]
    return h_p * keep[:, None, None]


def _s_transform(bundle, st, q_pp, q_cc, binv, g, nrm):
    """Q_G = S Q Sᵀ, S = I − H (G H)⁻¹ G, for the point blocks and the reduced
    block (see module docstring)."""
    lay = bundle.layout
    stc = bundle.struct
    d = bundle.defect
    in_datum = bundle.datum_point_mask()
    hp, he = datum_mod.null_space_blocks(st.points, st.eo, d == 7,
                                         st.points[in_datum].mean(axis=0))
    elim = lay.pt_block >= 0
    h_c = np.zeros((lay.n_red, d))
    h_c[lay.eo_cols.ravel()] = he.reshape(-1, d)
    red = ~elim
    if red.any():
        h_c[lay.pt_red_cols[red].ravel()] = hp[red].reshape(-1, d)
    h_p = np.zeros((lay.n_blocks, 3, d))
    h_p[lay.pt_block[elim]] = hp[elim]
    h_p[lay.fixed[elim]] = 0.0
    # G: the inner constraints on the datum points only (and the photos, G1G3)
    g_c = np.zeros_like(h_c)
    red_d = red & in_datum
    if red_d.any():
        g_c[lay.pt_red_cols[red_d].ravel()] = hp[red_d].reshape(-1, d)
    if bundle.opt.datum == datum_mod.DATUM_INNER_ALL:
        g_c[lay.eo_cols.ravel()] = he.reshape(-1, d)
    g_p = _blocks_in_datum(h_p, lay, in_datum)
    k = np.linalg.inv(g_c.T @ h_c + np.einsum("nid,nie->de", g_p, h_p))
    # E_tᵀ G_p = N_cp N_pp⁻¹ G_p, one W×d block per observation
    # the observations of one photo share their columns: per photo, its
    # observations' blocks side by side make each sum one matrix product
    g_o = stc.by_photo(g).reshape(-1, g.shape[2])                         # (3n, W)
    bounds = stc.e_photo_bounds
    cols = stc.e_photo_cols
    et_gp = np.zeros((lay.n_red, d))
    if len(g):
        gp_o = g_p[stc.by_photo(stc.e_blk)].reshape(-1, d)                 # (3n, d)
        for j in range(len(cols)):
            et_gp[cols[j]] += g_o[bounds[j]:bounds[j + 1]].T @ gp_o[bounds[j]:bounds[j + 1]]
    u_c = q_cc @ (g_c - et_gp)
    u_p = np.matmul(binv, g_p)
    if len(g):
        eu = np.empty((len(g_o), d))
        for j in range(len(cols)):
            eu[bounds[j]:bounds[j + 1]] = g_o[bounds[j]:bounds[j + 1]] @ u_c[cols[j]]
        u_p -= stc.sum_by_block(stc.from_photo_order(eu.reshape(-1, 3, d)))
    gu = g_c.T @ u_c + np.einsum("nid,nie->de", g_p, u_p)
    c = k @ gu @ k.T
    hk = h_p @ k
    hku = np.matmul(hk, np.swapaxes(u_p, 1, 2))
    c_n = np.broadcast_to(c, (len(h_p),) + c.shape)
    q_pp = q_pp - hku - np.swapaxes(hku, 1, 2) + _abat(h_p, c_n)
    hkc = h_c @ k
    q_red = q_cc - hkc @ u_c.T - u_c @ hkc.T + h_c @ c @ h_c.T
    return q_pp, q_red


class _Sub:
    """The eliminated observations of a subset of the point blocks, with the
    blocks renumbered 0…nb−1 (what :func:`_e_q_dense` needs)."""

    def __init__(self, stc, lay, keep_blocks):
        sel = np.flatnonzero(keep_blocks[stc.e_blk])
        blocks = np.flatnonzero(keep_blocks)
        renum = -np.ones(lay.n_blocks, int)
        renum[blocks] = np.arange(len(blocks))
        self.sel = sel
        self.blocks = blocks
        self.e_blk = renum[stc.e_blk[sel]]
        self.e_cols = stc.e_cols[sel]
        self.n_blocks = len(blocks)
        self.n_red = lay.n_red


def redundancy_numbers(bundle, sol, blocks=None):
    """sigma0 (3.6.14) and the redundancy numbers r = 1 − w (A Q Aᵀ)_ii of the
    active observations (n_active, 2) — the part of :func:`compute` that data
    snooping needs.  With ``blocks`` (bool per eliminated point block) only the
    observations of those points (and of the points in the reduced block) are
    computed, the others are NaN: after a few rejections only the numbers near
    the rejected observations change."""
    if sol.factor is None:
        raise sol.singular
    redundancy, sigma0 = redundancy_and_sigma0(bundle, sol)
    rnum = _point_terms(bundle, sol, _q_cc(sol.factor), blocks)[2]
    return float(sigma0), int(redundancy), rnum
