"""Weighted normal equations of the bundle (seed 3.1.x) with the object
points eliminated by the Schur complement.

Unknowns are split in two blocks:
  * the reduced block ``c``: the free interior parameters of every camera,
    the exterior orientation of every photo and the points tied to other
    points by scale bars (seed 3.4.1–3.4.5);
  * the eliminated block ``p``: every other object point, 3×3 blocks.

    [N_cc  N_cp] [dc]   [b_c]
    [N_pc  N_pp] [dp] = [b_p]

``S = N_cc − N_cp N_pp⁻¹ N_pc`` is the reduced camera system.
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .camera_model import INTERIOR_PARAMS


@dataclass
class Layout:
    """Where each unknown sits in the reduced or the eliminated block."""
    free_interior: np.ndarray        # indices into INTERIOR_PARAMS
    cam_cols: np.ndarray             # (n_cam, n_free) reduced columns
    eo_cols: np.ndarray              # (n_img, 6) reduced columns
    pt_red_cols: np.ndarray          # (n_pt, 3) reduced columns or -1
    pt_block: np.ndarray             # (n_pt,) eliminated block or -1
    fixed: np.ndarray                # (n_pt, 3) coordinates held fixed
    n_red: int
    n_blocks: int

    @classmethod
    def build(cls, n_cam, n_img, n_pt, free_interior, reduced_points, fixed):
        free = np.asarray(free_interior, int)
        nf = len(free)
        cam_cols = np.arange(n_cam * nf).reshape(n_cam, nf)
        start = n_cam * nf
        eo_cols = start + np.arange(n_img * 6).reshape(n_img, 6)
        start += n_img * 6
        red = np.zeros(n_pt, bool)
        red[list(reduced_points)] = True
        pt_red_cols = -np.ones((n_pt, 3), int)
        pt_red_cols[red] = start + np.arange(3 * red.sum()).reshape(-1, 3)
        start += 3 * red.sum()
        pt_block = -np.ones(n_pt, int)
        pt_block[~red] = np.arange((~red).sum())
        return cls(free, cam_cols, eo_cols, pt_red_cols, pt_block, np.asarray(fixed, bool),
                   int(start), int((~red).sum()))

    @property
    def n_unknowns(self):
        return self.n_red + 3 * self.n_blocks - int(self.fixed.sum())

    def free_names(self):
        return [INTERIOR_PARAMS[k] for k in self.free_interior]


@dataclass
class Normals:
    n_cc: np.ndarray                 # dense (n_red, n_red)
    n_cp: sp.csr_matrix              # (n_red, 3 n_blocks)
    n_pp: np.ndarray                 # (n_blocks, 3, 3)
    b_c: np.ndarray
    b_p: np.ndarray                  # (n_blocks, 3)
    cost: float                      # Σ w F²
    n_equations: int


def assemble(layout, obs, f, j_pt, j_eo, j_int, w, extra):
    """Normal equations from image misclosures ``f`` (n, 2) with weights
    ``w`` (n,) and Jacobians, plus ``extra`` pseudo-observations: a list of
    (rows (k,), cols(k, q) reduced-or-point columns, values (k, q), weights
    (k,), misclosures (k,)) in the "full index" of :func:`full_index`."""
    nf = len(layout.free_interior)
    n_red, n_blk = layout.n_red, layout.n_blocks
    img, pt, cam = obs
    jp = j_pt * (~layout.fixed[pt])[:, None, :]
    # reduced Jacobian per observation: EO (6) then free interior (nf)
    jc = np.concatenate([j_eo, j_int[:, :, layout.free_interior]], axis=2)
    cols = np.concatenate([layout.eo_cols[img], layout.cam_cols[cam]], axis=1)
    wjc = jc * w[:, None, None]
    width = jc.shape[2]

    n_cc = np.zeros((n_red, n_red))
    # observations of one photo share their columns: sum per photo first
    order_breaks = np.flatnonzero(np.diff(img)) + 1
    starts = np.concatenate([[0], order_breaks])
    blocks = np.add.reduceat(np.einsum("nai,naj->nij", wjc, jc), starts, axis=0)
    bcols = cols[starts]
    np.add.at(n_cc, (bcols[:, :, None], bcols[:, None, :]), blocks)
    b_c = np.zeros(n_red)
    np.add.at(b_c, cols, -np.einsum("nai,na->ni", wjc, f))

    blk = layout.pt_block[pt]
    elim = blk >= 0
    red = ~elim
    n_pp = np.zeros((n_blk, 3, 3))
    np.add.at(n_pp, blk[elim], np.einsum("nai,naj->nij", jp[elim] * w[elim, None, None],
                                         jp[elim]))
    b_p = np.zeros((n_blk, 3))
    np.add.at(b_p, blk[elim], -np.einsum("nai,na->ni", jp[elim] * w[elim, None, None],
                                         f[elim]))
    ncp_vals = np.einsum("nai,naj->nij", wjc[elim], jp[elim])      # (n, width, 3)
    rows = np.repeat(cols[elim], 3, axis=1).reshape(-1, width, 3)
    ccols = (3 * blk[elim])[:, None, None] + np.arange(3)[None, None, :]
    ccols = np.broadcast_to(ccols, ncp_vals.shape)
    n_cp = sp.csr_matrix((ncp_vals.ravel(), (rows.ravel(), ccols.ravel())),
                         shape=(n_red, 3 * n_blk))
    if red.any():
        # points in the reduced block (scale-bar ends): their columns join jc
        pcols = layout.pt_red_cols[pt[red]]
        jr = np.concatenate([jc[red], jp[red]], axis=2)
        cr = np.concatenate([cols[red], pcols], axis=1)
        wr = jr * w[red, None, None]
        full = np.einsum("nai,naj->nij", wr, jr)
        full[:, :width, :width] = 0.0        # already counted above
        np.add.at(n_cc, (cr[:, :, None], cr[:, None, :]), full)
        np.add.at(b_c, pcols, -np.einsum("nai,na->ni", wr[:, :, width:], f[red]))
    cost = float(np.sum(w[:, None] * f * f))
    n_eq = 2 * len(f)
    for kind, idx, vals, wx, fx in extra:
        cost += float(np.sum(wx * fx * fx))
        n_eq += len(fx)
        if kind == "red":
            # idx (k, q) reduced columns, vals (k, q)
            wv = vals * wx[:, None]
            np.add.at(n_cc, (idx[:, :, None], idx[:, None, :]), wv[:, :, None] * vals[:, None, :])
            np.add.at(b_c, idx, -wv * fx[:, None])
        else:  # "blk": idx (k,) block, vals (k, 3) one row on a point block
            wv = vals * wx[:, None]
            np.add.at(n_pp, idx, wv[:, :, None] * vals[:, None, :])
            np.add.at(b_p, idx, -wv * fx[:, None])
    fixed_blk = layout.fixed[layout.pt_block >= 0]
    if fixed_blk.any():
        bi, ci = np.nonzero(fixed_blk)
        n_pp[bi, ci, :] = 0.0
        n_pp[bi, :, ci] = 0.0
        n_pp[bi, ci, ci] = 1.0
        b_p[bi, ci] = 0.0
    return Normals(n_cc, n_cp, n_pp, b_c, b_p, cost, n_eq)


def invert_blocks(n_pp):
    """Inverse of the 3×3 point blocks; a singular block means a point whose
    rays do not intersect (returned in ``bad``)."""
    det = np.linalg.det(n_pp)
    scale = np.einsum("nii->n", n_pp) ** 3 + 1e-300
    bad = np.abs(det) <= 1e-14 * scale
    safe = n_pp.copy()
    safe[bad] = np.eye(3)
    return np.linalg.inv(safe), bad


def block_diag_csr(blocks):
    n = len(blocks)
    rows = (3 * np.arange(n))[:, None, None] + np.arange(3)[None, :, None]
    cols = (3 * np.arange(n))[:, None, None] + np.arange(3)[None, None, :]
    rows = np.broadcast_to(rows, blocks.shape)
    cols = np.broadcast_to(cols, blocks.shape)
    return sp.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * n, 3 * n))


def schur(normals, binv):
    """Reduced camera system S = N_cc − N_cp N_pp⁻¹ N_pc and the right-hand
    side b_c − N_cp N_pp⁻¹ b_p."""
    n_cp = normals.n_cp
    if n_cp.shape[1] == 0:
        return normals.n_cc.copy(), normals.b_c.copy(), None
    e_t = n_cp @ block_diag_csr(binv)                     # N_cp N_pp⁻¹
    density = n_cp.nnz / max(1, n_cp.shape[0] * n_cp.shape[1])
    if density > 0.05:
        s = normals.n_cc - _dense_product(e_t, n_cp)
    else:
        s = normals.n_cc - (e_t @ n_cp.T).toarray()
    rhs = normals.b_c - e_t @ normals.b_p.ravel()
    return s, rhs, e_t


def _dense_product(a, b, chunk=6000):
    """a @ b.T for sparse a, b with many columns, by dense BLAS in chunks."""
    out = np.zeros((a.shape[0], b.shape[0]))
    a = a.tocsc()
    b = b.tocsc()
    for s in range(0, a.shape[1], chunk):
        ad = a[:, s:s + chunk].toarray()
        bd = b[:, s:s + chunk].toarray()
        out += ad @ bd.T
    return out
