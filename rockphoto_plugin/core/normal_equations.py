"""Weighted normal equations of the bundle (seed 3.1.x) with the object
points eliminated by the Schur complement.

Unknowns are split in two blocks:
  * the reduced block ``c``: the free interior parameters of every camera,
    the exterior orientation of every photo and the points tied to other
    points by scale bars (seed 3.4.1–3.4.5);
  * the eliminated block ``p``: every other object point, 3×3 blocks.

    [N_cc  N_cp] [dc]   [b_c]
    [N_pc  N_pp] [dp] = [b_p]

``S = N_cc − N_cp N_pp⁻¹ N_pc`` is the reduced camera system.  N_pc is
never formed as a matrix: it is kept as one 3×W block per observation
(W = 6 exterior + the free interior parameters, stored as its 3×6 and 3×nf
parts), and S is accumulated from those blocks — photo pairs for the
exterior part, per-point sums for the interior part — which is what keeps a
90,000-observation network fast.  Everything per observation is a product
of contiguous stacks (BLAS or one numpy loop), sums over the observations
of a point are sparse products, and the sums over the observations of a
photo are one matrix product of its observations' rows side by side.
"""
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sparse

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


def _segments(keys):
    """Start of each run of equal values in a sorted key array."""
    if len(keys) == 0:
        return np.zeros(0, int)
    return np.concatenate([[0], np.flatnonzero(np.diff(keys)) + 1])


class Structure:
    """Index arrays of one set of active observations, computed once and
    reused by every iteration and by the precision."""

    def __init__(self, layout, img, pt, cam, n_img, n_cam):
        self.layout = layout
        self.n_img, self.n_cam = n_img, n_cam
        self.img, self.pt, self.cam = img, pt, cam
        self.cols = np.concatenate([layout.eo_cols[img], layout.cam_cols[cam]], axis=1)
        self.width = self.cols.shape[1]
        blk = layout.pt_block[pt]
        self.img_order = np.argsort(img, kind="stable")
        self.img_starts = _segments(img[self.img_order])
        self.img_ids = img[self.img_order][self.img_starts]
        # eliminated observations in the observations' own order (so that
        # without scale bars the per-observation arrays need no reordering)
        self.elim = np.flatnonzero(blk >= 0)
        self.elim_all = len(self.elim) == len(pt)
        self.red_obs = np.flatnonzero(blk < 0)
        self.e_blk = blk[self.elim]
        self.e_img = img[self.elim]
        self.e_cam = cam[self.elim]
        self.e_cols = self.cols[self.elim]
        self.e_img_order = np.argsort(self.e_img, kind="stable")
        self.e_img_sorted = bool(np.all(np.diff(self.e_img) >= 0))
        self.e_img_starts = _segments(self.e_img[self.e_img_order])
        self.e_img_ids = self.e_img[self.e_img_order][self.e_img_starts]
        # the eliminated observations photo by photo: the bounds of each photo's
        # run in rows of 3, and the reduced columns every photo's observations share
        self.e_photo_bounds = 3 * np.r_[self.e_img_starts, len(self.elim)]
        self.photo_cols = np.zeros((n_img, self.width), int)
        self.photo_cols[img] = self.cols
        self.e_photo_cols = self.photo_cols[self.e_img_ids]
        # the pairs (a, b) of eliminated observations of the same point with
        # img(a) ≤ img(b) (S is symmetric: its exterior blocks need no more),
        # both orders for two observations of one point in one photo
        by_blk = np.argsort(self.e_blk, kind="stable")
        starts = _segments(self.e_blk[by_blk])
        ends = np.repeat(np.r_[starts[1:], len(by_blk)], np.diff(np.r_[starts, len(by_blk)]))
        count = ends - np.arange(len(by_blk))                 # partners at or after i
        a = np.repeat(np.arange(len(by_blk)), count)
        b = a + (np.arange(len(a)) - np.repeat(np.cumsum(count) - count, count))
        a, b = by_blk[a], by_blk[b]
        swap = self.e_img[a] > self.e_img[b]
        a, b = np.where(swap, b, a), np.where(swap, a, b)
        twin = (self.e_img[a] == self.e_img[b]) & (a != b)
        ua, ub = np.r_[a, b[twin]], np.r_[b, a[twin]]
        self.has_twins = bool(twin.any())
        key = self.e_img[ua].astype(np.int64) * n_img + self.e_img[ub]
        order = np.argsort(key, kind="stable")
        self.pair_a, self.pair_b = ua[order], ub[order]
        key = key[order]
        gs = _segments(key)
        self.pair_starts = gs
        self.pair_img_a = self.e_img[self.pair_a[gs]]
        self.pair_img_b = self.e_img[self.pair_b[gs]]
        sizes = np.diff(np.r_[gs, len(key)])
        self._strict = np.repeat(self.pair_img_a < self.pair_img_b, sizes)
        self.n_ordered_pairs = len(key) + int(self._strict.sum())
        # sums over observations as sparse products (one C loop for all columns)
        self.img_sorted = bool(np.all(np.diff(img) >= 0))
        self.e_sum = _summation(self.e_blk, layout.n_blocks)
        self.e_blkcam_sum = (self.e_sum if n_cam == 1 else
                             _summation(self.e_blk * n_cam + self.e_cam, layout.n_blocks * n_cam))

    def precision_pairs(self):
        """Every ordered pair (s, o) of eliminated observations of one point
        (s = o included), grouped by photo pair: (s, o, group starts, photo of
        s, photo of o per group) — the pairs of the Schur complement and,
        reversed, those between two different photos."""
        strict = self._strict
        gs = self.pair_starts
        g_strict = self.pair_img_a < self.pair_img_b
        sizes = np.diff(np.r_[gs, len(self.pair_a)])[g_strict]
        sa = np.r_[self.pair_a, self.pair_b[strict]]
        so = np.r_[self.pair_b, self.pair_a[strict]]
        starts = np.r_[gs, len(self.pair_a) + np.cumsum(np.r_[0, sizes])[:-1]].astype(int)
        gi = np.r_[self.pair_img_a, self.pair_img_b[g_strict]]
        gj = np.r_[self.pair_img_b, self.pair_img_a[g_strict]]
        return sa, so, starts, gi, gj

    def by_photo(self, values):
        """Per-eliminated-observation ``values`` (n_elim, ...) in photo order
        (the runs of :attr:`e_photo_bounds`)."""
        return values if self.e_img_sorted else values[self.e_img_order]

    def from_photo_order(self, values):
        """The inverse of :meth:`by_photo`."""
        if self.e_img_sorted:
            return values
        out = np.empty_like(values)
        out[self.e_img_order] = values
        return out

    def sum_by_block(self, values):
        """Σ of per-eliminated-observation ``values`` (n_elim, ...) over each
        point block → (n_blocks, ...)."""
        out = self.e_sum @ values.reshape(len(values), -1)
        return out.reshape((self.layout.n_blocks,) + values.shape[1:])


def _summation(index, n):
    """Sparse (n × len(index)) matrix of ones: ``m @ values`` sums the rows of
    ``values`` with equal ``index``."""
    k = len(index)
    return sparse.csr_matrix((np.ones(k), (np.asarray(index, np.int64), np.arange(k))),
                             shape=(n, k))


@dataclass
class Normals:
    n_cc: np.ndarray                 # dense (n_red, n_red)
    w_pe: np.ndarray                 # (n_elim, 3, 6): N_pc block of each eliminated obs, EO part
    w_pi: np.ndarray                 # (n_elim, 3, n_free): its interior part
    n_pp: np.ndarray                 # (n_blocks, 3, 3)
    b_c: np.ndarray
    b_p: np.ndarray                  # (n_blocks, 3)
    cost: float                      # Σ w F²
    n_equations: int

    @property
    def w_pc(self):
        """(n_elim, 3, W): the N_pc block of each eliminated observation."""
        return np.concatenate([self.w_pe, self.w_pi], axis=2)


def _sum_by(index, values, n):
    """Σ of rows of ``values`` (k, ...) grouped by ``index`` into n rows."""
    flat = values.reshape(len(values), -1)
    out = np.empty((n, flat.shape[1]))
    for j in range(flat.shape[1]):
        out[:, j] = np.bincount(index, weights=flat[:, j], minlength=n)
    return out.reshape((n,) + values.shape[1:])


def _scatter_add_vec(target, cols, values):
    target += np.bincount(cols.ravel(), weights=values.ravel(), minlength=len(target))


def assemble(st, f, j_pt, jc, w, extra):
    """Normal equations from image misclosures ``f`` (n, 2) with weights
    ``w`` (n,) and the Jacobians of the point ``j_pt`` (n, 2, 3) and of the
    reduced block's columns ``jc`` (n, 2, W: exterior, free interior), plus
    ``extra`` pseudo-observations: tuples
    ("red", cols (k, q), values (k, q), weights (k,), misclosures (k,)) on
    reduced columns or ("blk", block (k,), values (k, 3), weights, misclosures)
    on one point block."""
    lay = st.layout
    n_red = lay.n_red
    jp = j_pt * (~lay.fixed[st.pt])[:, None, :] if lay.fixed.any() else j_pt
    width = st.width
    n = len(f)
    wjc = jc * w[:, None, None]

    # the observations of one photo share their columns: one product per photo
    # (rows of observations side by side), for N_cc and for b_c
    if st.img_sorted:
        a, b, fr = wjc.reshape(-1, width), jc.reshape(-1, width), f.reshape(-1)
    else:
        o = st.img_order
        a, b, fr = wjc[o].reshape(-1, width), jc[o].reshape(-1, width), f[o].reshape(-1)
    bounds = 2 * np.r_[st.img_starts, n]
    n_ph = len(st.img_starts)
    blocks = np.empty((n_ph, width, width))
    bvec = np.empty((n_ph, width))
    for k in range(n_ph):
        ak = a[bounds[k]:bounds[k + 1]]
        blocks[k] = ak.T @ b[bounds[k]:bounds[k + 1]]
        bvec[k] = ak.T @ fr[bounds[k]:bounds[k + 1]]
    bcols = st.cols[st.img_order[st.img_starts]]
    n_cc = np.zeros((n_red, n_red))
    np.add.at(n_cc, (bcols[:, :, None], bcols[:, None, :]), blocks)   # interior cols repeat
    b_c = np.zeros(n_red)
    np.add.at(b_c, bcols, -bvec)

    e = st.elim
    if st.elim_all:
        jpe, fe, we, jce = jp, f, w, jc
    else:
        jpe, fe, we, jce = jp[e], f[e], w[e], jc[e]
    wjpt = np.ascontiguousarray(np.swapaxes(jpe * we[:, None, None], 1, 2))   # (n_e, 3, 2)
    n_pp = st.sum_by_block(np.matmul(wjpt, jpe))
    b_p = -st.sum_by_block(wjpt[:, :, 0] * fe[:, 0, None] + wjpt[:, :, 1] * fe[:, 1, None])
    w_pe = np.matmul(wjpt, jce[:, :, :6])
    w_pi = np.matmul(wjpt, jce[:, :, 6:])
    r = st.red_obs
    if len(r):
        # points in the reduced block (scale-bar ends): their columns join jc
        pcols = lay.pt_red_cols[st.pt[r]]
        jr = np.concatenate([jc[r], jp[r]], axis=2)
        cr = np.concatenate([st.cols[r], pcols], axis=1)
        wr = jr * w[r, None, None]
        full = np.einsum("nai,naj->nij", wr, jr)
        full[:, :width, :width] = 0.0        # already counted above
        np.add.at(n_cc, (cr[:, :, None], cr[:, None, :]), full)
        _scatter_add_vec(b_c, pcols, -np.einsum("nai,na->ni", wr[:, :, width:], f[r]))
    cost = float(np.sum(w[:, None] * f * f))
    n_eq = 2 * len(f)
    for kind, idx, vals, wx, fx in extra:
        cost += float(np.sum(wx * fx * fx))
        n_eq += len(fx)
        wv = vals * wx[:, None]
        if kind == "red":
            np.add.at(n_cc, (idx[:, :, None], idx[:, None, :]), wv[:, :, None] * vals[:, None, :])
            np.add.at(b_c, idx, -wv * fx[:, None])
        else:
            np.add.at(n_pp, idx, wv[:, :, None] * vals[:, None, :])
            np.add.at(b_p, idx, -wv * fx[:, None])
    fixed_blk = lay.fixed[lay.pt_block >= 0]
    if fixed_blk.any():
        bi, ci = np.nonzero(fixed_blk)
        n_pp[bi, ci, :] = 0.0
        n_pp[bi, :, ci] = 0.0
        n_pp[bi, ci, ci] = 1.0
        b_p[bi, ci] = 0.0
        keep = (~lay.fixed[st.pt[e]])[:, :, None]
        w_pe, w_pi = w_pe * keep, w_pi * keep
    return Normals(n_cc, w_pe, w_pi, n_pp, b_c, b_p, cost, n_eq)


def _mv(a, x):
    """a x for stacks (n, i, j), (n, j) → (n, i)."""
    return np.matmul(a, x[:, :, None])[:, :, 0]


def invert_blocks(n_pp):
    """Inverse of the 3×3 point blocks by cofactors (vectorised); a singular
    block means a point whose rays do not intersect (returned in ``bad``,
    its inverse set to 0)."""
    a = n_pp
    cof = np.empty_like(a)
    cof[:, 0, 0] = a[:, 1, 1] * a[:, 2, 2] - a[:, 1, 2] * a[:, 2, 1]
    cof[:, 0, 1] = a[:, 0, 2] * a[:, 2, 1] - a[:, 0, 1] * a[:, 2, 2]
    cof[:, 0, 2] = a[:, 0, 1] * a[:, 1, 2] - a[:, 0, 2] * a[:, 1, 1]
    cof[:, 1, 0] = a[:, 1, 2] * a[:, 2, 0] - a[:, 1, 0] * a[:, 2, 2]
    cof[:, 1, 1] = a[:, 0, 0] * a[:, 2, 2] - a[:, 0, 2] * a[:, 2, 0]
    cof[:, 1, 2] = a[:, 0, 2] * a[:, 1, 0] - a[:, 0, 0] * a[:, 1, 2]
    cof[:, 2, 0] = a[:, 1, 0] * a[:, 2, 1] - a[:, 1, 1] * a[:, 2, 0]
    cof[:, 2, 1] = a[:, 0, 1] * a[:, 2, 0] - a[:, 0, 0] * a[:, 2, 1]
    cof[:, 2, 2] = a[:, 0, 0] * a[:, 1, 1] - a[:, 0, 1] * a[:, 1, 0]
    det = a[:, 0, 0] * cof[:, 0, 0] + a[:, 0, 1] * cof[:, 1, 0] + a[:, 0, 2] * cof[:, 2, 0]
    # det / (a00 a11 a22) is the determinant of the unit-diagonal block: for a point
    # seen along nearly parallel rays it is ~ (intersection angle)²; below 1e-10
    # the rays meet at less than ~0.001° and the depth is undetermined
    scale = np.abs(a[:, 0, 0] * a[:, 1, 1] * a[:, 2, 2]) + 1e-300
    bad = np.abs(det) <= 1e-10 * scale
    det[bad] = 1.0
    inv = cof / det[:, None, None]
    # an undetermined point must not steer the photos: it drops out of the
    # Schur complement (and stays where it is) until it is left out
    inv[bad] = 0.0
    return inv, bad


def schur(st, nrm, n_cc, binv, chunk=5000):
    """Reduced camera system S = N_cc − N_cp N_pp⁻¹ N_pc and its right-hand
    side b_c − N_cp N_pp⁻¹ b_p.

    Every block of S is a sum of small products over observations; each is
    formed as one matrix product (BLAS) of the observations' blocks laid
    side by side: photo i × photo j over the pairs of observations of the
    same point, photo i × camera c over the observations of photo i, and
    camera × camera over the points.  The pairs are gathered ``chunk`` at a
    time into buffers that stay in the cache."""
    lay = st.layout
    s = n_cc.copy()
    if len(st.elim) == 0:
        return s, nrm.b_c.copy()
    # per observation, 3 × 6 (rows of the point, columns of the photo):
    # vt = N_pp⁻¹ W_pe and wt = W_pe, so that a run of observations read as
    # (3k, 6) gives the block of S as one product vtᵀ wt
    wt = nrm.w_pe
    vt = np.matmul(binv[st.e_blk], wt)
    # exterior–exterior: sum over pairs of observations of the same point
    starts = st.pair_starts
    eo0 = lay.eo_cols[:, 0]
    buf_a = buf_b = np.empty((0, 3, 6))
    for g0, g1 in _chunk_bounds(starts, len(st.pair_a), chunk):
        p0 = starts[g0]
        p1 = starts[g1] if g1 < len(starts) else len(st.pair_a)
        if p1 - p0 > len(buf_a):
            buf_a, buf_b = np.empty((p1 - p0, 3, 6)), np.empty((p1 - p0, 3, 6))
        a = np.take(vt, st.pair_a[p0:p1], axis=0, out=buf_a[:p1 - p0]).reshape(-1, 6)
        b = np.take(wt, st.pair_b[p0:p1], axis=0, out=buf_b[:p1 - p0]).reshape(-1, 6)
        bounds = 3 * (np.r_[starts[g0:g1], p1] - p0)
        for k, g in enumerate(range(g0, g1)):
            q0, q1 = bounds[k], bounds[k + 1]
            blk = a[q0:q1].T @ b[q0:q1]
            ra, rb = eo0[st.pair_img_a[g]], eo0[st.pair_img_b[g]]
            s[ra:ra + 6, rb:rb + 6] -= blk
            if ra != rb:
                s[rb:rb + 6, ra:ra + 6] -= blk.T
    bounds = st.e_photo_bounds
    nf = len(lay.free_interior)
    if nf:
        # per point and camera: Σ of the interior rows of N_pc, as 3 × (nc·nf)
        nc = st.n_cam
        z = st.e_blkcam_sum @ nrm.w_pi.reshape(len(st.elim), 3 * nf)
        zt = np.ascontiguousarray(z.reshape(lay.n_blocks, nc, 3, nf).transpose(0, 2, 1, 3)
                                  ).reshape(lay.n_blocks, 3, nc * nf)   # (n_blk, 3, nc·nf)
        zbt = np.matmul(binv, zt)
        cc = lay.cam_cols.ravel()
        s[cc[:, None], cc[None, :]] -= zbt.reshape(-1, nc * nf).T @ zt.reshape(-1, nc * nf)
        # exterior–interior: per photo, its observations side by side
        ve = st.by_photo(vt).reshape(-1, 6)
        zo = zt[st.by_photo(st.e_blk)].reshape(-1, nc * nf)
        for k, j in enumerate(st.e_img_ids):
            blk = ve[bounds[k]:bounds[k + 1]].T @ zo[bounds[k]:bounds[k + 1]]
            r0 = eo0[j]
            s[r0:r0 + 6, cc] -= blk
            s[cc, r0:r0 + 6] -= blk.T
    # right-hand side − N_cp N_pp⁻¹ b_p: per photo, u of its observations
    # side by side times their blocks
    u = np.matmul(binv, nrm.b_p[:, :, None])[st.e_blk, :, 0]
    rhs = nrm.b_c.copy()
    uo = st.by_photo(u).reshape(-1)
    wo = st.by_photo(nrm.w_pe).reshape(-1, 6)
    io = st.by_photo(nrm.w_pi).reshape(len(uo), nf)
    cols = st.e_photo_cols
    for k in range(len(cols)):
        uk = uo[bounds[k]:bounds[k + 1]]
        rhs[cols[k, :6]] -= uk @ wo[bounds[k]:bounds[k + 1]]
        if nf:
            rhs[cols[k, 6:]] -= uk @ io[bounds[k]:bounds[k + 1]]
    return s, rhs


def _chunk_bounds(starts, total, chunk):
    """Group index ranges [g0, g1) whose pairs add up to about ``chunk``."""
    if len(starts) == 0:
        return []
    ends = np.r_[starts[1:], total]
    out = []
    g0 = 0
    while g0 < len(starts):
        limit = starts[g0] + chunk
        g1 = int(np.searchsorted(ends, limit, side="right"))
        g1 = max(g1, g0 + 1)
        out.append((g0, g1))
        g0 = g1
    return out


def back_substitute(st, nrm, binv, dc):
    """dp = N_pp⁻¹ (b_p − N_pc dc): N_pc dc per photo, its observations'
    blocks side by side times its columns of dc."""
    if len(st.elim) == 0:
        return np.zeros((st.layout.n_blocks, 3))
    bounds = st.e_photo_bounds
    nf = nrm.w_pi.shape[2]
    wo = st.by_photo(nrm.w_pe).reshape(-1, 6)
    io = st.by_photo(nrm.w_pi).reshape(len(wo), nf)
    cols = st.e_photo_cols
    v = np.empty(len(wo))
    for k in range(len(cols)):
        v[bounds[k]:bounds[k + 1]] = wo[bounds[k]:bounds[k + 1]] @ dc[cols[k, :6]]
        if nf:
            v[bounds[k]:bounds[k + 1]] += io[bounds[k]:bounds[k + 1]] @ dc[cols[k, 6:]]
    rhs = nrm.b_p - st.sum_by_block(st.from_photo_order(v.reshape(-1, 3)))
    return _mv(binv, rhs)
