"""Damped Gauss–Newton (Levenberg–Marquardt) bundle adjustment with
self-calibration (seed 2.5–2.6, 3.1, 3.5).

Each iteration linearises the collinearity equations (2.5.x), forms the
weighted normal equations (3.1.x), eliminates the points by the Schur
complement and solves the reduced system with the datum held by inner
constraints on the photos (a constraint that never changes the shape);
at the end the solution is moved into the datum the user asked for
(:mod:`datum`).  Damping follows Marquardt (λ·diag N), so that weak points or
poor starts do not diverge.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np
import scipy.linalg as sla

from . import datum as datum_mod
from .camera_model import INTERIOR_PARAMS, N_BASE, N_INTERIOR, POLY_TERMS, correct
from .collinearity import misclosures_and_reduced_jacobians
from .dlt import intersect_many
from .errors import AdjustmentError
from .normal_equations import Layout, Structure, assemble, back_substitute, invert_blocks, schur
from rockphoto_plugin.core.messages import Message, MessageList, QT_TRANSLATE_NOOP


#: the degree i + j of each extended term (its unit in the solver: see interior_scale)
POLY_ORDER = np.array([i + j for _, i, j in POLY_TERMS], float)


@dataclass
class Options:
    datum: str = datum_mod.DATUM_INNER_POINTS
    calib: dict = field(default_factory=dict)       # {param: sigma or None}
    max_iterations: int = 60
    tolerance: float = 1e-8                         # relative change of the cost
    lambda0: float = 1e-4


@dataclass
class State:
    interior: np.ndarray      # (n_cam, N_INTERIOR)
    eo: np.ndarray            # (n_img, 6)
    points: np.ndarray        # (n_pt, 3)

    def copy(self):
        return State(self.interior.copy(), self.eo.copy(), self.points.copy())


@dataclass
class Solution:
    state: State
    layout: Layout
    iterations: int
    converged: bool
    cost: float
    n_equations: int
    defect: int
    f: np.ndarray             # final misclosures (n_obs, 2), mm
    normals: object = None
    factor: object = None          # (cho_factor, scaling, N_pp⁻¹, Gc, Gc weight)
    undetermined: object = None    # targets whose rays do not intersect (singular 3×3 block)
    singular: object = None        # AdjustmentError of the final factorisation, if it failed
    jacobians: object = None       # (F, J_p, J_c) at ``state`` (kept for the precision)
    warnings: List[str] = field(default_factory=list)


def _predicted_decrease(nrm, dc, dp, lam, fact):
    """Decrease of Σ w F² that the linearised model predicts for the damped
    step (N + λD + s GᵀG) dx = b: dxᵀb + λ dxᵀD dx + s |G dx|² (D = diag N,
    the datum constraints G on the reduced block)."""
    gc, scale = fact[3], fact[4]
    out = float(dc @ nrm.b_c + np.sum(dp * nrm.b_p))
    if lam > 0:
        out += lam * float(np.sum(np.diag(nrm.n_cc) * dc * dc) +
                           np.sum(np.einsum("nii->ni", nrm.n_pp) * dp * dp))
    if gc is not None:
        out += scale * float(np.sum((gc @ dc) ** 2))
    return out


class Bundle:
    """One bundle problem: the network, what is free, the datum."""

    def __init__(self, net, options, active=None):
        self.net = net
        self.opt = options
        self.active = np.ones(net.n_obs, bool) if active is None else active
        self.obs_xy, self.obs_sigma = net.obs_image_mm()
        nt = net.n_targets
        self.fixed = np.zeros((nt, 3), bool)
        self.fixed_value = np.zeros((nt, 3))
        self.ctrl_weighted = []
        if options.datum == datum_mod.DATUM_CONTROL:
            for t, xyz, s in zip(net.control_target, net.control_xyz, net.control_sigma):
                for k in range(3):
                    if s[k] == 0:
                        self.fixed[t, k] = True
                        self.fixed_value[t, k] = xyz[k]
                    else:
                        self.ctrl_weighted.append((t, k, xyz[k], s[k]))
        bar_pts = sorted({b.start for b in net.scalebars} | {b.end for b in net.scalebars})
        free = [INTERIOR_PARAMS.index(p) for p in INTERIOR_PARAMS if p in options.calib]
        self.layout = Layout.build(len(net.cameras), net.n_images, nt, free, bar_pts,
                                   self.fixed)
        if options.datum == datum_mod.DATUM_CONTROL:
            self.defect = 0
        else:
            self.defect = 6 if net.scalebars else 7
        self.datum_points = None        # inner datum: the points of G (default: all seen)
        #: weights (n_obs,) multiplying 1/σ² of each observation (robust
        #: reweighting, robust_start); None: least squares
        self.obs_weight = None
        self.prior_interior = np.array([c.params for c in net.cameras])
        self.int_scale = self.interior_scale()
        img, pt, cam = self._obs()
        self.struct = Structure(self.layout, img, pt, cam, net.n_images, len(net.cameras))

    # ------------------------------------------------------------------
    def _obs(self):
        a = self.active
        img = self.net.obs_image[a]
        return img, self.net.obs_target[a], self.net.image_camera[img]

    def misclosures(self, st, sel=None):
        """Misclosures F, the point Jacobian J_p and the Jacobian J_c of the
        reduced block's columns of each observation — exterior, then the free
        interior parameters in the scaled units of :meth:`interior_scale` —
        and q3, of the active observations (or of their positions ``sel``)."""
        a = np.flatnonzero(self.active)
        if sel is not None:
            a = a[sel]
        img = self.net.obs_image[a]
        return misclosures_and_reduced_jacobians(
            self.obs_xy[a], img, self.net.obs_target[a], self.net.image_camera[img], st.points,
            st.eo, st.interior, self.layout.free_interior, self.int_scale)

    def interior_scale(self):
        """Unit of each interior parameter in the solver: k1 in r0⁻², k2 in r0⁻⁴,
        k3 in r0⁻⁶, p1 p2 in r0⁻¹ with r0 the half diagonal of the sensor, so that
        every column of the normal equations has a like magnitude (the
        extended model's a·uⁱvʲ in r0^(1−i−j)) and the Schur
        complement loses no digits."""
        out = np.ones((len(self.net.cameras), N_INTERIOR))
        for k, cam in enumerate(self.net.cameras):
            r0 = cam.half_diagonal_mm()
            out[k, 3:8] = (r0 ** -2, r0 ** -4, r0 ** -6, r0 ** -1, r0 ** -1)
            out[k, N_BASE:] = r0 ** (1.0 - POLY_ORDER)   # a·uⁱvʲ in mm at the corner
        return out

    def _extra(self, st):
        """Pseudo-observations: weighted interior parameters, weighted control,
        scale bars (seed 3.4.1–3.4.5)."""
        lay = self.layout
        extra = []
        rows_i, vals_i, w_i, f_i = [], [], [], []
        for name, sigma in self.opt.calib.items():
            if sigma is None:
                continue
            k = INTERIOR_PARAMS.index(name)
            kk = list(lay.free_interior).index(k)
            for cam in range(len(self.net.cameras)):
                rows_i.append([lay.cam_cols[cam, kk]])
                vals_i.append([self.int_scale[cam, k]])
                w_i.append(1.0 / sigma ** 2)
                f_i.append(st.interior[cam, k] - self.prior_interior[cam, k])
        for t, k, value, sigma in self.ctrl_weighted:
            e = np.zeros(3)
            e[k] = 1.0
            if lay.pt_block[t] >= 0:
                extra.append(("blk", np.array([lay.pt_block[t]]), e[None, :],
                              np.array([sigma ** -2.0]), np.array([st.points[t, k] - value])))
            else:
                rows_i.append([lay.pt_red_cols[t, k]])
                vals_i.append([1.0])
                w_i.append(sigma ** -2.0)
                f_i.append(st.points[t, k] - value)
        if rows_i:
            extra.append(("red", np.array(rows_i), np.array(vals_i), np.array(w_i),
                          np.array(f_i)))
        if self.net.scalebars:
            idx, vals, w, f = [], [], [], []
            for b in self.net.scalebars:
                d = st.points[b.start] - st.points[b.end]
                dist = np.linalg.norm(d)
                u = d / dist
                mask_a = ~self.fixed[b.start]
                mask_b = ~self.fixed[b.end]
                idx.append(np.concatenate([lay.pt_red_cols[b.start], lay.pt_red_cols[b.end]]))
                vals.append(np.concatenate([u * mask_a, -u * mask_b]))
                w.append(b.sigma_m ** -2.0)
                f.append(dist - b.length_m)
            extra.append(("red", np.array(idx), np.array(vals), np.array(w), np.array(f)))
        return extra

    def evaluate(self, st):
        """Misclosures, Jacobians, pseudo-observations and the cost Σ w F² at
        ``st`` — everything but the normal equations."""
        f, jp, jc, q3 = self.misclosures(st)
        w = 1.0 / self.obs_sigma[self.active] ** 2
        if self.obs_weight is not None:
            w = w * self.obs_weight[self.active]
        extra = self._extra(st)
        cost = float(np.sum(w[:, None] * f * f)) + sum(float(np.sum(e[3] * e[4] ** 2))
                                                        for e in extra)
        return f, jp, jc, q3, w, extra, cost

    def keep_points(self, st, trial, ev, f_prev, q3_prev):
        """A trial step with the eliminated points that it moved badly —
        their own Σ w F² more than doubled, or moved behind a photo that sees
        them — placed better: intersected again from their rays (eq. 2.7.11)
        with the moved photos and lens, or left where they were, whichever
        fits them best in front of their photos.  A point seen along nearly
        parallel rays moves far along its linearisation and can alone
        outweigh the gain of the whole step, or run off to infinity behind its
        photos and bend them (on ROMA from the nominal lens five such points
        raised the cost 40-fold).  Returns (state, evaluation) or None."""
        lay = self.layout
        f, jp, jc, q3, w, extra, cost = ev
        pt = self.struct.pt
        nt = self.net.n_targets
        c_new = np.bincount(pt, weights=w * np.sum(f * f, axis=1), minlength=nt)
        c_old = np.bincount(pt, weights=w * np.sum(f_prev * f_prev, axis=1), minlength=nt)
        flipped = np.bincount(pt, weights=(q3 >= 0) & (q3_prev < 0), minlength=nt) > 0
        # control coordinates held fixed are never moved
        worse = (((c_new > 2.0 * c_old + 1.0) | flipped) & (lay.pt_block >= 0) &
                 ~self.fixed.any(axis=1))
        for kind, idx, *_ in extra:
            if kind == "blk":                       # weighted control: part of extra
                worse[np.flatnonzero(lay.pt_block >= 0)[idx]] = False
        if not worse.any():
            return None
        sel = np.flatnonzero(worse[pt])
        a = np.flatnonzero(self.active)[sel]
        img, cam = self.net.obs_image[a], self.net.image_camera[self.net.obs_image[a]]
        xy = np.empty((len(a), 2))
        for k in np.unique(cam):
            m = cam == k
            xy[m, 0], xy[m, 1] = correct(self.obs_xy[a[m], 0], self.obs_xy[a[m], 1],
                                         trial.interior[k])
        targets, groups = np.unique(pt[sel], return_inverse=True)
        x, _, _ = intersect_many(groups, xy, trial.eo[img], trial.interior[cam, 0])
        x = np.where(np.isfinite(x), x, st.points[targets])
        # candidates per point: 0 the trial, 1 intersected again, 2 where it was
        cands = [trial.points[targets], x, st.points[targets]]
        evs, costs = [], []
        for k, pts in enumerate(cands):
            if k == 0:
                sub = (f[sel], jp[sel], jc[sel], q3[sel])
            else:
                full = trial.points.copy()
                full[targets] = pts
                sub = self.misclosures(State(trial.interior, trial.eo, full), sel)
            c = np.bincount(groups, weights=w[sel] * np.sum(sub[0] ** 2, axis=1),
                            minlength=len(targets))
            behind = np.bincount(groups, weights=sub[3] >= 0, minlength=len(targets)) > 0
            c[behind & (flipped[targets] if k == 0 else True)] = np.inf
            evs.append(sub)
            costs.append(c)
        best = np.argmin(np.stack(costs), axis=0)
        if not (best > 0).any():
            return None
        out = trial.copy()
        # the trial's own evaluation, updated in place (nothing else holds it)
        for k in (1, 2):
            m = best == k
            if not m.any():
                continue
            out.points[targets[m]] = cands[k][m]
            take = m[groups]
            o = sel[take]
            f[o], jp[o], jc[o], q3[o] = (e[take] for e in evs[k])
        cost = float(np.sum(w[:, None] * f * f)) + sum(float(np.sum(e[3] * e[4] ** 2))
                                                        for e in extra)
        return out, (f, jp, jc, q3, w, extra, cost)

    def normals(self, st, ev=None):
        f, jp, jc, q3, w, extra, _ = ev if ev is not None else self.evaluate(st)
        nrm = assemble(self.struct, f, jp, jc, w, extra)
        # unknowns of photos/cameras without any active observation stay put
        idle = np.flatnonzero(np.diag(nrm.n_cc) == 0.0)
        nrm.n_cc[idle, idle] = 1.0
        lay = self.layout
        fixed_red = set(lay.pt_red_cols[self.fixed & (lay.pt_red_cols >= 0)].tolist())
        unseen = ~self._points_seen() & (lay.pt_block >= 0)
        self.n_idle = (len(set(idle.tolist()) - fixed_red) +
                       int(np.sum(~self.fixed[unseen])))
        return nrm, f, q3

    def datum_point_mask(self):
        """The points whose inner constraints define the datum (G3, G1G3):
        ``datum_points`` when set, else every point with an active ray."""
        if self.datum_points is not None:
            return np.asarray(self.datum_points, bool)
        return self._points_seen()

    def _points_seen(self):
        seen = np.zeros(self.net.n_targets, bool)
        seen[self.net.obs_target[self.active]] = True
        return seen

    @property
    def n_unknowns(self):
        """Unknowns that the active observations actually involve."""
        return self.layout.n_unknowns - getattr(self, "n_idle", 0)

    def datum_constraints(self, st):
        """Gc: inner constraints on the reduced block (photos and scale-bar
        points), used while iterating; None for a control datum."""
        if self.defect == 0:
            return None
        lay = self.layout
        red = lay.pt_red_cols[:, 0] >= 0
        # only the photos and the reduced points enter Gc: the motions of those
        hp, he = datum_mod.null_space_blocks(st.points[red], st.eo, self.defect == 7,
                                             st.points[self._points_seen()].mean(axis=0))
        g = np.zeros((self.defect, lay.n_red))
        g[:, lay.eo_cols.ravel()] = he.reshape(-1, self.defect).T
        if red.any():
            g[:, lay.pt_red_cols[red].ravel()] = hp.reshape(-1, self.defect).T
        return g

    # ------------------------------------------------------------------
    def solve_step(self, nrm, st, lam):
        n_pp = nrm.n_pp
        n_cc = nrm.n_cc
        if lam > 0:
            n_pp = n_pp + lam * np.einsum("nii->ni", n_pp)[:, :, None] * np.eye(3)[None]
            n_cc = n_cc.copy()
            n_cc[np.diag_indices_from(n_cc)] *= (1 + lam)
        binv, bad = invert_blocks(n_pp)
        s, rhs = schur(self.struct, nrm, n_cc, binv)
        gc = self.datum_constraints(st)
        scale = 0.0
        if gc is not None:
            scale = np.mean(np.abs(np.diag(s))) / max(np.mean(np.sum(gc * gc, axis=0)), 1e-300)
            s += scale * gc.T @ gc
        d = np.sqrt(np.maximum(np.diag(s), 1e-300))
        try:
            cf = sla.cho_factor(s / d[:, None] / d[None, :], lower=False, check_finite=False)
        except np.linalg.LinAlgError:
            raise AdjustmentError(self.describe_singular(s)) from None
        dc = sla.cho_solve(cf, rhs / d, check_finite=False) / d
        dp = back_substitute(self.struct, nrm, binv, dc)
        return dc, dp, bad, (cf, d, binv, gc, scale)

    def apply(self, st, dc, dp):
        lay = self.layout
        new = st.copy()
        if len(lay.free_interior):
            new.interior[:, lay.free_interior] += (dc[lay.cam_cols] *
                                                   self.int_scale[:, lay.free_interior])
        new.eo += dc[lay.eo_cols]
        red = lay.pt_red_cols[:, 0] >= 0
        new.points[red] += dc[lay.pt_red_cols[red]]
        elim = ~red
        new.points[elim] += dp[lay.pt_block[elim]] * (~self.fixed[elim])
        return new

    def describe_singular(self, s):
        """Name what makes the reduced system singular."""
        lay = self.layout
        diag = np.diag(s)
        names = []
        for cam, c in enumerate(self.net.cameras):
            for kk, k in enumerate(lay.free_interior):
                names.append(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                       "camera '{camera}' parameter {parameter}"),
                                     camera=c.name, parameter=INTERIOR_PARAMS[k]))
        for j, n in enumerate(self.net.image_names):
            for p in ("X0", "Y0", "Z0", "omega", "phi", "kappa"):
                names.append(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                       "photo '{photo}' {unknown}"),
                                     photo=n, unknown=p))
        for t in np.flatnonzero(lay.pt_red_cols[:, 0] >= 0):
            for p in "XYZ":
                names.append(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                       "target '{target}' {coordinate}"),
                                     target=self.net.target_names[t], coordinate=p))
        try:
            w, v = np.linalg.eigh(s / np.sqrt(np.outer(diag, diag) + 1e-300))
            k = np.argsort(-np.abs(v[:, 0]))[:3]
            worst = MessageList([names[i] for i in k], ", ")
        except np.linalg.LinAlgError:
            worst = Message(QT_TRANSLATE_NOOP("EngineMessages", "unknown"))
        return Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "the normal equations are singular (the network does not determine every unknown); "
            "weakest: {weakest}. Check the datum (control points or scale bars), fix camera "
            "parameters the photos cannot determine, or add photos"), weakest=worst)

    # ------------------------------------------------------------------
    def run(self, st, feedback=None, finalize=None, lambda0=None, factor=True, tolerance=None):
        """Iterate to convergence.  ``finalize`` ((bundle, state) → state) may
        move the converged solution (e.g. into the inner datum) before the final,
        undamped factorisation that the precision uses.  ``lambda0``: the first
        damping when not ``Options.lambda0`` (small for a warm start, near the
        solution).  ``factor=False`` skips the final factorisation (a run that
        another follows).  ``tolerance``: the relative change of the cost that
        ends the run, when not ``Options.tolerance`` (looser for a run that only
        prepares another)."""
        # fixed control coordinates are never updated: start them at their values
        st = st.copy()
        st.points[self.fixed] = self.fixed_value[self.fixed]
        lam = self.opt.lambda0 if lambda0 is None else lambda0
        tol = self.opt.tolerance if tolerance is None else tolerance
        # the normal equations of the converged state are formed again after
        # finalize, or not at all without the final factorisation
        last_normals = factor and finalize is None
        ev_st = self.evaluate(st)                     # the evaluation at st
        nrm, f, q3 = self.normals(st, ev_st)
        cost, n_eq = nrm.cost, nrm.n_equations
        converged = False
        it = 0
        for it in range(1, self.opt.max_iterations + 1):
            if feedback is not None and feedback.is_canceled():
                raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                              "EngineMessages",
                                              "cancelled by the user")))
            accepted = False
            failure = None
            final_step = False
            for _ in range(12):
                try:
                    dc, dp, bad, fact = self.solve_step(nrm, st, lam)
                except AdjustmentError as exc:
                    # numerically indefinite at this damping (a poor start): damp more
                    failure = exc
                    lam *= 10.0
                    continue
                trial = self.apply(st, dc, dp)
                if not last_normals and _predicted_decrease(nrm, dc, dp, lam, fact) < tol * cost:
                    # the step's own linear model says it changes the cost by less
                    # than the tolerance: taken unevaluated (what follows evaluates
                    # the state again: finalize, or the final factorisation)
                    final_step = True
                    break
                ev = self.evaluate(trial)
                kept = self.keep_points(st, trial, ev, f, q3) if np.isfinite(ev[-1]) else None
                if kept is not None:
                    trial, ev = kept
                if np.isfinite(ev[-1]) and ev[-1] <= cost * (1 + 1e-12):
                    accepted = True
                    break
                lam *= 10.0
            if final_step:
                st, ev_st, converged = trial, None, True
                break
            if not accepted:
                if failure is not None and it == 1:
                    raise failure
                break
            rel = (cost - ev[-1]) / max(cost, 1e-300)
            converged = rel < tol
            if converged and not last_normals:
                nrm, f, q3 = None, ev[0], ev[3]
            else:
                nrm, f, q3 = self.normals(trial, ev)
                n_eq = nrm.n_equations
            st, cost, ev_st = trial, ev[-1], ev
            lam = max(lam / 10.0, 1e-12)
            if feedback is not None:
                feedback.progress(min(0.9, it / 15.0), Message(QT_TRANSLATE_NOOP(
                                                               "EngineMessages",
                                                               "iteration {it}"),
                                                               it=int(it)))
            if converged:
                break
        sol = Solution(st, self.layout, it, converged, cost, n_eq, self.defect, f)
        sol.jacobians = None if ev_st is None else ev_st[:3]
        if (q3 >= 0).any():
            a = np.flatnonzero(self.active)[q3 >= 0]
            k = a[0]
            sol.warnings.append(
                Message(QT_TRANSLATE_NOOP(
                        "EngineMessages",
                        "{n} observation(s) lie behind their photo, e.g. target '{target_names}' "
                        "in photo '{image_names}'"),
                        n=len(a), target_names=self.net.target_names[self.net.obs_target[k]],
                        image_names=self.net.image_names[self.net.obs_image[k]]))
        if factor:
            self._final_factor(sol, nrm, finalize)
        elif finalize is not None:
            sol.state = finalize(self, st)
        return sol

    def finish(self, sol, finalize):
        """Move a solution run without ``finalize`` (see :meth:`run`) and
        factorise it again: data snooping tests its rounds in the iteration
        datum (residuals and redundancy numbers do not depend on it) and moves
        only the last one."""
        self._final_factor(sol, sol.normals, finalize)

    def factorise(self, sol):
        """The final factorisation of a run made with ``factor=False``."""
        ev = self.evaluate(sol.state)
        nrm, f, q3 = self.normals(sol.state, ev)
        sol.f, sol.cost, sol.jacobians = f, nrm.cost, ev[:3]
        self._final_factor(sol, nrm, None)

    def _final_factor(self, sol, nrm, finalize):
        st = sol.state
        if finalize is not None:
            st = finalize(self, st)
            ev = self.evaluate(st)
            nrm, f, q3 = self.normals(st, ev)
            sol.state, sol.f, sol.cost, sol.jacobians = st, f, nrm.cost, ev[:3]
        # final undamped factorisation, kept for the precision; a network
        # singular at this stage (e.g. before its last targets are
        # intersected) fails only if its precision is asked for
        sol.singular = None
        try:
            dc, dp, bad, fact = self.solve_step(nrm, st, 0.0)
        except AdjustmentError as exc:
            fact, sol.singular = None, exc
            bad = invert_blocks(nrm.n_pp)[1]
        sol.normals = nrm
        sol.factor = fact
        seen = self._points_seen() & (self.layout.pt_block >= 0)
        sol.undetermined = np.flatnonzero(seen & bad[np.maximum(self.layout.pt_block, 0)])
