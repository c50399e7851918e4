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


def _q_cc(fact):
    cf, d, binv, e_t, gc, scale = fact
    n = len(d)
    inv = sla.cho_solve(cf, np.eye(n), check_finite=False)
    return inv / d[:, None] / d[None, :]


def compute(bundle, sol, chunk_points=4000, sigma0_apriori=None):
    """Precision of a solved bundle; with ``sigma0_apriori`` the covariance is
    scaled by that value instead of the a-posteriori sigma0 (pre-analysis)."""
    lay = bundle.layout
    st = sol.state
    nrm = sol.normals
    cf, d, binv, e_t, gc, scale = sol.factor
    n_unknowns = bundle.n_unknowns
    redundancy = nrm.n_equations - n_unknowns + sol.defect
    sigma0 = np.sqrt(nrm.cost / redundancy) if redundancy > 0 else float("nan")
    q_cc = _q_cc(sol.factor)
    n_blk = lay.n_blocks
    fixed_blk = lay.fixed[lay.pt_block >= 0] if n_blk else np.zeros((0, 3), bool)

    # --- point blocks and redundancy numbers, chunk by chunk of points
    q_pp = np.zeros((n_blk, 3, 3))
    img, pt, cam = bundle._obs()
    f, jp, je, ji, _ = bundle.misclosures(st)
    jp = jp * (~lay.fixed[pt])[:, None, :]
    jc = np.concatenate([je, ji[:, :, lay.free_interior]], axis=2)
    cols = np.concatenate([lay.eo_cols[img], lay.cam_cols[cam]], axis=1)
    w = 1.0 / bundle.obs_sigma[bundle.active] ** 2
    aqa = np.zeros((len(f), 2, 2))
    blk = lay.pt_block[pt]
    e_mat = e_t.T.tocsr() if e_t is not None else None     # N_pp⁻¹ N_pc
    order = np.argsort(blk, kind="stable")
    sorted_blk = blk[order]
    for b0 in range(0, n_blk, chunk_points):
        b1 = min(n_blk, b0 + chunk_points)
        ez = e_mat[3 * b0:3 * b1].toarray()                 # (3nb, n_red)
        z = ez @ q_cc
        zz = z.reshape(b1 - b0, 3, -1)
        ee = ez.reshape(b1 - b0, 3, -1)
        q_pp[b0:b1] = binv[b0:b1] + np.einsum("nik,njk->nij", zz, ee)
        lo, hi = np.searchsorted(sorted_blk, [b0, b1])
        o = order[lo:hi]
        bl = blk[o] - b0
        zc = zz[bl[:, None, None], np.arange(3)[None, :, None], cols[o][:, None, :]]
        qcc = q_cc[cols[o][:, :, None], cols[o][:, None, :]]
        t1 = np.einsum("nai,nij,nbj->nab", jp[o], q_pp[b0 + bl], jp[o])
        t2 = np.einsum("nai,nik,nbk->nab", jp[o], -zc, jc[o])
        t3 = np.einsum("nak,nkl,nbl->nab", jc[o], qcc, jc[o])
        aqa[o] = t1 + t2 + np.transpose(t2, (0, 2, 1)) + t3
    red_obs = blk < 0
    if red_obs.any():
        pc = lay.pt_red_cols[pt[red_obs]]
        aa = np.concatenate([jc[red_obs], jp[red_obs]], axis=2)
        cc = np.concatenate([cols[red_obs], pc], axis=1)
        aqa[red_obs] = np.einsum("nak,nkl,nbl->nab", aa, q_cc[cc[:, :, None], cc[:, None, :]], aa)
    rnum = 1.0 - w[:, None] * np.einsum("naa->na", aqa)

    # --- S-transformation into the datum asked for
    q_red = q_cc
    if sol.defect:
        q_pp, q_red = _s_transform(bundle, st, q_pp, q_cc, binv, e_t, e_mat)
    if fixed_blk.any():
        bi, ci = np.nonzero(fixed_blk)
        q_pp[bi, ci, :] = 0.0
        q_pp[bi, :, ci] = 0.0

    s2 = (sigma0 if sigma0_apriori is None else sigma0_apriori) ** 2
    npt = len(st.points)
    point_cov = np.zeros((npt, 3, 3))
    elim = lay.pt_block >= 0
    point_cov[elim] = s2 * q_pp[lay.pt_block[elim]]
    for t in np.flatnonzero(~elim):
        c3 = lay.pt_red_cols[t]
        point_cov[t] = s2 * q_red[np.ix_(c3, c3)]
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
    used = _points_with_rays(bundle)
    var = np.einsum("nii->ni", point_cov[used])
    sx, sy, sz = np.sqrt(var.mean(axis=0)) if len(var) else (np.nan,) * 3
    sxyz = float(np.sqrt((sx ** 2 + sy ** 2 + sz ** 2) / 3.0))
    return Precision(float(sigma0), int(redundancy), point_cov, interior_cov, eo_sigma, rnum,
                     (float(sx), float(sy), float(sz), sxyz), corr)


def _points_with_rays(bundle):
    used = np.zeros(bundle.net.n_targets, bool)
    used[bundle.net.obs_target[bundle.active]] = True
    return used


def _s_transform(bundle, st, q_pp, q_cc, binv, e_t, e_mat):
    """Q_G = S Q Sᵀ, S = I − H (G H)⁻¹ G, for the point blocks and the reduced
    block (see module docstring)."""
    lay = bundle.layout
    d = bundle.defect
    hp, he = datum_mod.null_space_blocks(st.points, st.eo, d == 7)
    elim = lay.pt_block >= 0
    h_c = np.zeros((lay.n_red, d))
    h_c[lay.eo_cols.ravel()] = he.reshape(-1, d)
    red = ~elim
    if red.any():
        h_c[lay.pt_red_cols[red].ravel()] = hp[red].reshape(-1, d)
    h_p = np.zeros((lay.n_blocks, 3, d))
    h_p[lay.pt_block[elim]] = hp[elim]
    g_c = np.zeros_like(h_c)
    if red.any():
        g_c[lay.pt_red_cols[red].ravel()] = hp[red].reshape(-1, d)
    if bundle.opt.datum == datum_mod.DATUM_INNER_ALL:
        g_c[lay.eo_cols.ravel()] = he.reshape(-1, d)
    g_p = h_p.reshape(-1, d)
    k = np.linalg.inv(g_c.T @ h_c + g_p.T @ h_p.reshape(-1, d))
    if e_t is not None:
        u_c = q_cc @ (g_c - e_t @ g_p)
        u_p = np.einsum("nij,njd->nid", binv, h_p) - (e_mat @ u_c).reshape(-1, 3, d)
    else:
        u_c = q_cc @ g_c
        u_p = np.zeros((0, 3, d))
    gu = g_c.T @ u_c + g_p.T @ u_p.reshape(-1, d)
    c = k @ gu @ k.T
    hk = np.einsum("nid,de->nie", h_p, k)
    q_pp = (q_pp - np.einsum("nid,njd->nij", hk, u_p) - np.einsum("nid,njd->nij", u_p, hk)
            + np.einsum("nid,de,nje->nij", h_p, c, h_p))
    hkc = h_c @ k
    q_red = q_cc - hkc @ u_c.T - u_c @ hkc.T + h_c @ c @ h_c.T
    return q_pp, q_red
