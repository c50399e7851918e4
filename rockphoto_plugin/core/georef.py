"""Georeferencing: the engine's frame onto a projected CRS by a 3D similarity
(7 parameters) or a rigid transformation (6) from >= 3 targets with known
total-station coordinates.

Model (x the map coordinates east, north, height; y the engine's):

    x = s R (y - y_c) + x_0          (y_c the centroid of the source targets)

* Start: the seed's SVD solution, eqs. (5.3.1)-(5.3.11)
  (:func:`alignment.fit_similarity`).
* Refinement: weighted Gauss-Newton on the increments
  theta = (dx_0, d_omega, d ln s) with R <- exp([d_omega]x) R, so for
  p = s R (y - y_c) the design is J(y) = [I, -[p]x, p] (no scale column for
  the rigid case).  Each target's weight is the inverse of
  Sigma_i = C_TS,i + s^2 R C_y,i R^T (total-station sigma plus the rotated
  photogrammetric 3x3 covariance).
* Parameter covariance: C_theta = N^-1 (a priori), times max(1, sigma0^2)
  by default (an a-posteriori sigma0 above 1 says the stated sigmas are
  optimistic; below 1 it is not trusted with so little redundancy).
* Propagation: a point's covariance becomes s^2 R C R^T + J(y) C_theta
  J(y)^T; a displacement vector d becomes s R d with
  s^2 R C_d R^T + J_d C_theta J_d^T, J_d = [0, -[s R d]x, s R d].  The
  correlation between a target's own coordinates and the fitted parameters
  (when it is one of the georeferencing targets) is neglected.
* Residuals r_i = x_i - f(y_i) per target, their RMS, and leave-one-out:
  the target predicted by the fit of the others, T_i = r^T C^-1 r with
  C = Sigma_i + J C_theta(-i) J^T, ~ chi^2(3).  A target whose T_i fails at
  alpha/n (Bonferroni) and without which the others pass the global test
  (sigma0^2 ~ chi^2(f)/f) is the bad point, named.
* Mirror image: a rotation cannot turn a left-handed set of coordinates
  (e.g. X = north, Y = east, H = up read as east, north, up) into a
  right-handed one.  When the best fit that allows a reflection is far
  better than the best rotation (:func:`mirror_fit`), the fit is refused and
  the likely cause (X and Y swapped) is named.
"""
from dataclasses import dataclass, field

import numpy as np
from scipy import stats

from rockphoto_plugin.core.deformation.alignment import fit_similarity
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def _skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def _expm_so3(w):
    a = float(np.linalg.norm(w))
    if a < 1e-15:
        return np.eye(3)
    K = _skew(np.asarray(w) / a)
    return np.eye(3) + np.sin(a) * K + (1 - np.cos(a)) * K @ K


@dataclass
class GeorefTransform:
    """x = s R (y - y_c) + x_0, with the covariance of (dx_0, d_omega[, d ln s])."""
    s: float
    R: np.ndarray
    x0: np.ndarray
    yc: np.ndarray
    kind: str = "similarity"               # or "rigid"
    cov_params: np.ndarray = None          # (7,7) or (6,6); None = no transform uncertainty

    @property
    def t(self):
        """Translation of the equivalent x = s R y + t."""
        return self.x0 - self.s * self.R @ self.yc

    @classmethod
    def identity(cls):
        return cls(1.0, np.eye(3), np.zeros(3), np.zeros(3), "identity", None)

    def _jac(self, p, with_translation=True):
        cols = [np.eye(3) if with_translation else np.zeros((3, 3)), -_skew(p)]
        if self.kind == "similarity":
            cols.append(p.reshape(3, 1))
        return np.hstack(cols)

    def apply(self, y):
        """Map coordinates of points y (n,3) or (3,)."""
        y = np.asarray(y, float)
        return self.s * (y - self.yc) @ self.R.T + self.x0

    def apply_vector(self, d):
        """A difference vector (displacement) d (n,3) or (3,): s R d."""
        return self.s * np.asarray(d, float) @ self.R.T

    def apply_cov(self, cov, y=None):
        """Point covariances (n,3,3) -> map; with ``y`` (n,3) the
        transformation's own uncertainty is added at each point."""
        return self._map_cov(cov, None if y is None else np.asarray(y, float) - self.yc, True)

    def apply_vector_cov(self, cov, d=None):
        """Covariances (n,3,3) of difference vectors -> map; with ``d`` the
        rotation and scale uncertainty is added (the translation cancels)."""
        return self._map_cov(cov, d, False)

    def _map_cov(self, cov, v, with_translation):
        """s² R C Rᵀ for each covariance, plus J Σ_params Jᵀ at each vector of
        ``v`` (relative to the centroid; None: the parameters' part left out)."""
        cov = np.asarray(cov, float)
        single = cov.ndim == 2
        c = cov[None] if single else cov
        out = self.s ** 2 * np.einsum("ij,njk,lk->nil", self.R, c, self.R)
        if v is not None and self.cov_params is not None:
            for k, vk in enumerate(np.atleast_2d(np.asarray(v, float))):
                J = self._jac(self.s * self.R @ vk, with_translation=with_translation)
                out[k] += J @ self.cov_params @ J.T
        return out[0] if single else out

    def parameter_sigmas(self):
        """Sigmas: translation at the centroid (m), rotation angles (rad), scale (ppm)."""
        if self.cov_params is None:
            return {}
        sd = np.sqrt(np.maximum(np.diag(self.cov_params), 0.0))
        out = {"x0_m": sd[:3].tolist(), "rotation_rad": sd[3:6].tolist()}
        if self.kind == "similarity":
            out["scale_ppm"] = float(sd[6] * 1e6)
        return out

    def to_dict(self):
        return {"kind": self.kind, "scale": float(self.s), "rotation": self.R.tolist(),
                "translation_m": self.t.tolist(), "centroid_source": self.yc.tolist(),
                "centroid_map": self.x0.tolist(),
                "equation": "map = scale * rotation @ engine + translation "
                            "(map axes east, north, height)",
                "sigmas": self.parameter_sigmas(),
                "cov_params": None if self.cov_params is None else self.cov_params.tolist()}

    @classmethod
    def from_dict(cls, d):
        cp = d.get("cov_params")
        return cls(float(d["scale"]), np.array(d["rotation"], float),
                   np.array(d["centroid_map"], float), np.array(d["centroid_source"], float),
                   d.get("kind", "similarity"), None if cp is None else np.array(cp, float))


@dataclass
class GeorefFit:
    """The fitted transformation and what the surveyor checks."""
    transform: GeorefTransform
    targets: list                  # all targets given (used and excluded)
    used: list                     # targets in the final fit
    residuals: np.ndarray          # (n,3) x - f(y), m, for every target
    loo_residuals: np.ndarray      # (n,3) leave-one-out (NaN when n - 1 < 3)
    loo_test: np.ndarray           # (n,) chi^2(3) test values
    critical: float                # chi^2(3) at alpha / n
    rms_m: float                   # RMS of the 3D residuals of the used targets
    rms_axes_m: np.ndarray         # per axis
    sigma0: float
    dof: int
    global_passed: bool
    excluded: list = field(default_factory=list)   # [(target, reason)]
    suspect: str = None            # the bad point named, if identified
    warnings: list = field(default_factory=list)

    def rows(self):
        """Per-target rows (mm) for georef.json and the ts_points layer."""
        out = []
        used = set(self.used)
        for i, t in enumerate(self.targets):
            r, lr = self.residuals[i], self.loo_residuals[i]
            out.append({"target": t, "used": t in used,
                        "rE_mm": float(r[0] * 1e3), "rN_mm": float(r[1] * 1e3),
                        "rH_mm": float(r[2] * 1e3), "r_mm": float(np.linalg.norm(r) * 1e3),
                        "loo_r_mm": float(np.linalg.norm(lr) * 1e3),
                        "loo_test": float(self.loo_test[i]), "critical": self.critical,
                        "suspect": t == self.suspect})
        return out

    def to_dict(self):
        return {"transformation": self.transform.to_dict(), "targets_used": list(self.used),
                "excluded": [{"target": t, "reason": r} for t, r in self.excluded],
                "suspect": self.suspect, "rms_mm": self.rms_m * 1e3,
                "rms_axes_mm": (self.rms_axes_m * 1e3).tolist(), "sigma0": self.sigma0,
                "dof": self.dof, "global_test_passed": self.global_passed,
                "points": self.rows(), "warnings": list(self.warnings)}


def check_geometry(x, names, path=None):
    """Refuse targets on (nearly) one line or in one point: the rotation
    about that line is undetermined."""
    c = x - x.mean(axis=0)
    sv = np.linalg.svd(c, compute_uv=False)
    if len(x) < 3 or sv[0] < 1e-6 or sv[1] < max(1e-3 * sv[0], 1e-3):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the georeferencing targets {targets} lie (nearly) on one line: "
                                 "the rotation about it is not determined; give a target off "
                                 "that line"),
                                 targets=", ".join(names)), path=path, field="target")


def _procrustes_rms(x, y):
    """RMS (m) of the best similarity of y onto x: (with a rotation only,
    allowing a reflection) and whether the best orthogonal map is a reflection."""
    X = x - x.mean(axis=0)
    Y = y - y.mean(axis=0)
    ssx, ssy = float((X * X).sum()), float((Y * Y).sum())
    sv = np.linalg.svd(X.T @ Y, compute_uv=False)
    U, _l, Vt = np.linalg.svd(X.T @ Y)
    reflected = np.linalg.det(U @ Vt) < 0
    proper = sv[0] + sv[1] + (-sv[2] if reflected else sv[2])
    free = sv.sum()
    n = len(x)
    rms = [float(np.sqrt(max(ssx - t * t / ssy, 0.0) / n)) if ssy > 0 else np.inf
           for t in (proper, free)]
    return rms[0], rms[1], bool(reflected)


@dataclass
class MirrorFit:
    rms_m: float                 # best rotation
    rms_mirror_m: float          # best fit allowing a reflection
    rms_swapped_m: float         # best rotation with the map's first two axes swapped


def mirror_fit(x, y, tolerance_m=0.01):
    """A :class:`MirrorFit` when the map coordinates ``x`` fit the engine's
    ``y`` only as a mirror image (the rotation's RMS above ``tolerance_m``
    and more than 5 times the mirrored one); None otherwise.  Coplanar
    points fit a mirror as well as a rotation: never detected there."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if len(x) < 4:
        return None
    rms, rms_m, reflected = _procrustes_rms(x, y)
    if not reflected or rms <= tolerance_m or rms <= 5 * rms_m:
        return None
    swapped, _m, _r = _procrustes_rms(x[:, [1, 0, 2]], y)
    return MirrorFit(rms, rms_m, swapped)


def mirror_message(mf, columns=""):
    """One line explaining a :class:`MirrorFit` (``columns``: how the file's
    columns were read, as :class:`tsfile.TsPoints` says it)."""
    if mf.rms_swapped_m < 0.5 * mf.rms_m:
        if "X = north" in columns:
            other = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                              "X = east, Y = north (--ts-xy en)"))
        elif "X = east" in columns:
            other = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                              "X = north, Y = east (--ts-xy ne)"))
        else:
            other = Message(QT_TRANSLATE_NOOP("EngineMessages",
                                              "its east and north columns exchanged"))
        return Message(QT_TRANSLATE_NOOP("EngineMessages",
                          "the total-station points fit the photogrammetric ones only as a "
                          "mirror image (RMS {rms:.0f} mm; mirrored {mirror:.1f} mm): with "
                          "east and north exchanged the RMS is {swapped:.1f} mm; the columns "
                          "were read as {columns}: the file seems to have {other}"),
                       rms=mf.rms_m * 1e3, mirror=mf.rms_mirror_m * 1e3,
                       swapped=mf.rms_swapped_m * 1e3, columns=columns or "?", other=other)
    return Message(QT_TRANSLATE_NOOP("EngineMessages",
                      "the total-station points fit the photogrammetric ones only as a mirror "
                      "image (RMS {rms:.0f} mm; mirrored {mirror:.1f} mm): one of their axes "
                      "is reversed (the columns were read as {columns}); check the columns "
                      "and their signs"),
                   rms=mf.rms_m * 1e3, mirror=mf.rms_mirror_m * 1e3, columns=columns or "?")


def _gauss_newton(x, y, Sig, kind, s, R, iters=8):
    yc = y.mean(axis=0)
    x0 = x.mean(axis=0).copy()
    W = np.linalg.inv(Sig)
    u = 7 if kind == "similarity" else 6
    T = GeorefTransform(s, R, x0, yc, kind)
    for _ in range(iters):
        p = T.s * (y - yc) @ T.R.T
        r = x - (p + T.x0)
        N = np.zeros((u, u))
        b = np.zeros(u)
        for i in range(len(x)):
            J = T._jac(p[i])
            N += J.T @ W[i] @ J
            b += J.T @ W[i] @ r[i]
        dth = np.linalg.solve(N, b)
        T = GeorefTransform(T.s * (np.exp(dth[6]) if u == 7 else 1.0),
                            _expm_so3(dth[3:6]) @ T.R, T.x0 + dth[:3], yc, kind)
        if np.abs(dth).max() < 1e-12:
            break
    p = T.s * (y - yc) @ T.R.T
    r = x - (p + T.x0)
    N = np.zeros((u, u))
    chi2 = 0.0
    for i in range(len(x)):
        J = T._jac(p[i])
        N += J.T @ W[i] @ J
        chi2 += r[i] @ W[i] @ r[i]
    T.cov_params = np.linalg.inv(N)
    return T, r, float(chi2)


def fit_transform(x, y, kind="similarity", sigma_ts_m=0.003, cov_y=None, scale_cov=True):
    """Weighted fit of y (engine, (n,3)) onto x (map, (n,3)); n >= 3.

    Returns (GeorefTransform, residuals (n,3), chi^2 = sum r^T Sigma^-1 r)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if kind not in ("similarity", "rigid"):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the georeferencing transformation is similarity or rigid, not "
                                 "{kind!r}"),
                                 kind=kind), field="transform")
    n = len(x)
    T0 = fit_similarity(x - x.mean(axis=0), y - y.mean(axis=0), scale=(kind == "similarity"))
    cy = np.zeros((n, 3, 3)) if cov_y is None else np.asarray(cov_y, float)
    Cts = np.broadcast_to(np.asarray(sigma_ts_m, float) ** 2 * np.eye(3), (n, 3, 3)) \
        if np.ndim(sigma_ts_m) == 0 else np.asarray(sigma_ts_m, float)
    Sig = Cts + T0.s ** 2 * np.einsum("ij,njk,lk->nil", T0.R, cy, T0.R)
    T, r, chi2 = _gauss_newton(x, y, Sig, kind, T0.s, T0.R)
    dof = 3 * n - (7 if kind == "similarity" else 6)
    if scale_cov and dof > 0:
        T.cov_params = T.cov_params * max(1.0, chi2 / dof)
    return T, r, chi2, Sig


def fit_georef(names, x, y, kind="similarity", sigma_ts_m=0.003, cov_y=None, alpha=0.01,
               reject=True, path=None, gross_factor=10.0, columns=""):
    """Georeference from targets ``names`` with map coordinates x (east,
    north, height) and engine coordinates y (covariances cov_y).

    Checks: at least 3 targets, not on one line; per-target residuals and
    leave-one-out tests; the bad point is named (and with ``reject`` and
    >= 4 targets, left out of the fit).  With 3 targets a gross misfit
    (RMS > gross_factor x the expected sigma) is refused with the
    residuals named, since the bad one cannot be identified."""
    names = list(names)
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    n = len(names)
    if n < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "georeferencing needs at least 3 targets with total-station "
                                 "coordinates that the photogrammetry also has; found {n} "
                                 "({value})"),
                                 n=int(n), value=", ".join(names) or "none"), path=path,
                         field="target")
    check_geometry(x, names, path)
    check_geometry(y, names, path)
    mirrored = mirror_fit(x, y, max(10 * float(np.max(sigma_ts_m)), 0.01))
    if mirrored is not None:
        raise InputError(mirror_message(mirrored, columns), path=path, field="target")
    cy = np.zeros((n, 3, 3)) if cov_y is None else np.asarray(cov_y, float)
    u = 7 if kind == "similarity" else 6
    warnings, excluded = [], []
    used = list(range(n))

    def fit(idx):
        return fit_transform(x[idx], y[idx], kind, sigma_ts_m, cy[idx])

    T, _r, chi2, Sig_all = fit(used)
    # leave-one-out on all targets
    loo = np.full((n, 3), np.nan)
    test = np.full(n, np.nan)
    crit = float(stats.chi2.ppf(1 - alpha / n, 3))
    if n - 1 >= 3:
        for i in range(n):
            others = [k for k in range(n) if k != i]
            try:
                check_geometry(x[others], [names[k] for k in others])
            except InputError:
                continue
            Ti, _ri, _c, _s = fit_transform(x[others], y[others], kind, sigma_ts_m,
                                            cy[others], scale_cov=False)
            r = x[i] - Ti.apply(y[i])
            C = np.asarray(Sig_all[i]) + Ti.apply_cov(np.zeros((3, 3)), y[i])
            loo[i] = r
            test[i] = float(r @ np.linalg.solve(C, r))
    dof = 3 * n - u
    glob_crit = float(stats.chi2.ppf(1 - alpha, dof)) if dof > 0 else np.inf
    passed = chi2 <= glob_crit
    suspect = None
    if not passed and np.isfinite(test).any():
        k = int(np.nanargmax(test))
        if test[k] > crit:
            others = [j for j in range(n) if j != k]
            _T, _r2, chi2_o, _S = fit(others)
            dof_o = 3 * len(others) - u
            if dof_o <= 0 or chi2_o <= stats.chi2.ppf(1 - alpha, dof_o):
                suspect = names[k]
                msg = (Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "georeferencing target {names} does not fit the others: its "
                               "residual predicted from them is {x:.1f} mm (test {test:.1f} > "
                               "{crit:.1f})"),
                               names=names[k], x=np.linalg.norm(loo[k]) * 1e3, test=test[k],
                               crit=crit))
                if reject and len(others) >= 3:
                    used = others
                    excluded.append((names[k], "does not fit the others (%.1f mm)"
                                     % (np.linalg.norm(loo[k]) * 1e3)))
                    msg = Message(QT_TRANSLATE_NOOP(
                        "EngineMessages", "{msg}; it is left out of the transformation"),
                        msg=msg)
                warnings.append(msg)
    if used != list(range(n)):
        T, _r, chi2, _S = fit(used)
    res = x - T.apply(y)
    ru = res[used]
    rms = float(np.sqrt((ru ** 2).sum() / len(used)))
    dof = 3 * len(used) - u
    sigma0 = float(np.sqrt(chi2 / dof)) if dof > 0 else float("nan")
    passed = dof <= 0 or chi2 <= stats.chi2.ppf(1 - alpha, dof)
    expected = float(np.sqrt(np.mean([np.trace(S) for S in Sig_all[used]])))
    if not passed and suspect is None:
        detail = ", ".join("%s %.1f mm" % (names[i], np.linalg.norm(res[i]) * 1e3)
                           for i in used)
        if rms > gross_factor * expected and n == 3:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "the 3 georeferencing targets do not fit one {kind} "
                                     "transformation (RMS {x:.1f} mm against an expected "
                                     "{x2:.1f} mm; residuals {detail}), and with 3 targets the "
                                     "wrong one cannot be identified: check the coordinates, or "
                                     "give a fourth target"),
                                     kind=kind, x=rms * 1e3, x2=expected * 1e3, detail=detail),
                             path=path, field="target")
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the georeferencing targets fit {sigma0:.1f} times worse than "
                                "their stated sigmas (RMS {x:.1f} mm; residuals {detail})"),
                                sigma0=sigma0, x=rms * 1e3, detail=detail))
    return GeorefFit(T, names, [names[i] for i in used], res, loo, test, crit, rms,
                     np.sqrt((ru ** 2).mean(axis=0)), sigma0, dof, bool(passed), excluded,
                     suspect, warnings)
