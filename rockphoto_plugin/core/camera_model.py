"""Camera model of the seed (Brown 1966, eq. 2.4.6 and 2.4.8), plus Fraser's
affinity terms b1, b2.

Image coordinates (x, y) are in millimetres, origin at the image centre,
x to the right and y upward.  The correction is applied to the measured
coordinates ("backward" model, as in eq. 2.4.8)::

    u = x − xp,  v = y − yp,  r² = u² + v²
    x + Δx = u + u(k1 r² + k2 r⁴ + k3 r⁶) + p1(r² + 2u²) + 2 p2 u v + b1 u + b2 v
    y + Δy = v + v(k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 u v + p2(r² + 2v²)

and the corrected coordinates satisfy the collinearity equations (2.3.6).

The extended model (for high-precision work, issue 20) adds polynomial image
corrections of degree 3 to 6 beyond Brown + b1, b2, in the spirit of MMVII's
polynomial distortion models: ``x<i><j>`` adds ``a·uⁱ·vʲ`` to the corrected x,
``y<i><j>`` to the corrected y.  The monomials that k1 (degree 3) and k2
(degree 5) already span are left out (y21, y41), so the extended parameters
and Brown's are linearly independent.  Groups of them (``poly3`` … ``poly6``)
are added only when the data show them significant (see
:mod:`.lens_selection`).
"""
from dataclasses import dataclass, field

import numpy as np
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

#: Brown's parameters and Fraser's affinity (the cameras table's columns)
BASE_PARAMS = ("c", "xp", "yp", "k1", "k2", "k3", "p1", "p2", "b1", "b2")
#: degrees of the extended model's polynomial groups
POLY_DEGREES = (3, 4, 5, 6)
#: monomials spanned by Brown's radial terms: (axis, i, j) left out
_SPANNED = {("y", 2, 1), ("y", 4, 1)}


def _poly_terms():
    out = []
    for d in POLY_DEGREES:
        for axis in "xy":
            for i in range(d, -1, -1):
                if (axis, i, d - i) not in _SPANNED:
                    out.append((axis, i, d - i))
    return tuple(out)


#: (axis, i, j) of each extended parameter: the correction a·uⁱ·vʲ of that axis
POLY_TERMS = _poly_terms()
POLY_PARAMS = tuple("%s%d%d" % t for t in POLY_TERMS)
#: interior parameters, in the order used everywhere (cameras.csv, --calib)
INTERIOR_PARAMS = BASE_PARAMS + POLY_PARAMS
N_INTERIOR = len(INTERIOR_PARAMS)
N_BASE = len(BASE_PARAMS)
#: column names of the parameters in cameras.csv
PARAM_COLUMNS = ("c_mm", "xp_mm", "yp_mm", "k1", "k2", "k3", "p1", "p2", "b1", "b2") + POLY_PARAMS
#: named groups of parameters that --calib takes
PARAM_GROUPS = {"b": ("b1", "b2"),
                **{"poly%d" % d: tuple("%s%d%d" % t for t in POLY_TERMS if t[1] + t[2] == d)
                   for d in POLY_DEGREES}}
#: the default: Brown's parameters, and b1, b2 when the data show them
DEFAULT_CALIB = "default"
#: --calib models by name: the base, and the groups tested for addition
CALIB_MODELS = {"brown": ("c,xp,yp,k1,k2,k3,p1,p2", ()),
                "default": ("c,xp,yp,k1,k2,k3,p1,p2", ("b",)),
                "extended": ("c,xp,yp,k1,k2,k3,p1,p2",
                             ("b",) + tuple("poly%d" % d for d in POLY_DEGREES))}


def poly_degree(name):
    """The degree of an extended parameter (0 for Brown's)."""
    return int(name[1]) + int(name[2]) if name in POLY_PARAMS else 0


@dataclass
class Camera:
    """One camera body/lens combination, shared by its photos."""
    name: str
    width_px: int
    height_px: int
    pixel_size_mm: float
    params: np.ndarray = field(default_factory=lambda: np.zeros(N_INTERIOR))

    def __post_init__(self):
        p = np.asarray(self.params, dtype=float)
        self.params = np.zeros(N_INTERIOR)
        self.params[:len(p)] = p          # Brown's ten alone: the extended terms are 0

    @property
    def c(self):
        return self.params[0]

    def pixel_to_image(self, col, row):
        """Pixel (col right, row down, (0,0) = centre of the top-left pixel)
        to image millimetres (origin at the image centre, y up)."""
        s = self.pixel_size_mm
        x = (np.asarray(col, float) - (self.width_px - 1) / 2.0) * s
        y = ((self.height_px - 1) / 2.0 - np.asarray(row, float)) * s
        return x, y

    def image_to_pixel(self, x, y):
        s = self.pixel_size_mm
        col = np.asarray(x, float) / s + (self.width_px - 1) / 2.0
        row = (self.height_px - 1) / 2.0 - np.asarray(y, float) / s
        return col, row

    def half_diagonal_mm(self):
        return 0.5 * self.pixel_size_mm * np.hypot(self.width_px, self.height_px)


def _powers(u, v, degree):
    """u⁰…u^degree and v⁰…v^degree."""
    up, vp = [np.ones_like(u), u], [np.ones_like(v), v]
    for _ in range(2, degree + 1):
        up.append(up[-1] * u)
        vp.append(vp[-1] * v)
    return up, vp


def _poly_used(params):
    """Indices into POLY_TERMS of the extended terms that are not zero."""
    if len(params) <= N_BASE:
        return ()
    return np.flatnonzero(np.asarray(params[N_BASE:]) != 0)


def _add_poly(u, v, params, xc, yc, derivs=None):
    """Add the extended model's polynomial corrections (and, with
    ``derivs`` = [dxc_du, dxc_dv, dyc_du, dyc_dv], their derivatives)."""
    used = _poly_used(params)
    if not len(used):
        return xc, yc, derivs
    up, vp = _powers(u, v, max(POLY_DEGREES))
    for t in used:
        axis, i, j = POLY_TERMS[t]
        a = params[N_BASE + t]
        k = 0 if axis == "x" else 1
        if k == 0:
            xc = xc + a * up[i] * vp[j]
        else:
            yc = yc + a * up[i] * vp[j]
        if derivs is not None:
            if i:
                derivs[2 * k] = derivs[2 * k] + a * i * up[i - 1] * vp[j]
            if j:
                derivs[2 * k + 1] = derivs[2 * k + 1] + a * j * up[i] * vp[j - 1]
    return xc, yc, derivs


def correct(x, y, params):
    """Corrected coordinates (eq. 2.4.8 left-hand side) of measured (x, y)."""
    c, xp, yp, k1, k2, k3, p1, p2, b1, b2 = params[:N_BASE]
    u = x - xp
    v = y - yp
    r2 = u * u + v * v
    radial = r2 * (k1 + r2 * (k2 + r2 * k3))
    xc = u + u * radial + p1 * (r2 + 2 * u * u) + 2 * p2 * u * v + b1 * u + b2 * v
    yc = v + v * radial + 2 * p1 * u * v + p2 * (r2 + 2 * v * v)
    xc, yc, _ = _add_poly(u, v, params, xc, yc)
    return xc, yc


def corrected_and_derivatives(x, y, params):
    """u, v, r², corrected coordinates and their derivatives with respect to
    the measured coordinates (of :func:`correction_jacobians`)."""
    c, xp, yp, k1, k2, k3, p1, p2, b1, b2 = params[:N_BASE]
    u = np.asarray(x, float) - xp
    v = np.asarray(y, float) - yp
    r2 = u * u + v * v
    r4 = r2 * r2
    radial = r2 * (k1 + r2 * (k2 + r2 * k3))
    drad_dr2 = k1 + 2 * k2 * r2 + 3 * k3 * r4
    xc = u + u * radial + p1 * (r2 + 2 * u * u) + 2 * p2 * u * v + b1 * u + b2 * v
    yc = v + v * radial + 2 * p1 * u * v + p2 * (r2 + 2 * v * v)
    dxc_du = 1 + radial + u * drad_dr2 * 2 * u + p1 * 6 * u + 2 * p2 * v + b1
    dxc_dv = u * drad_dr2 * 2 * v + p1 * 2 * v + 2 * p2 * u + b2
    dyc_du = v * drad_dr2 * 2 * u + 2 * p1 * v + p2 * 2 * u
    dyc_dv = 1 + radial + v * drad_dr2 * 2 * v + 2 * p1 * u + p2 * 6 * v
    xc, yc, d = _add_poly(u, v, params, xc, yc, [dxc_du, dxc_dv, dyc_du, dyc_dv])
    dxc_du, dxc_dv, dyc_du, dyc_dv = d
    return u, v, r2, r4, xc, yc, dxc_du, dxc_dv, dyc_du, dyc_dv


def correction_jacobians(x, y, params):
    """Corrected coordinates and their derivatives.

    Returns ``xc, yc, d_int, d_meas`` where ``d_int`` is (n, 2, 10): the
    derivatives with respect to the interior parameters in
    :data:`INTERIOR_PARAMS` order (the c column is zero: c enters through
    the collinearity side), and ``d_meas`` is (n, 2, 2), the derivatives
    with respect to the measured x, y.
    """
    u, v, r2, r4, xc, yc, dxc_du, dxc_dv, dyc_du, dyc_dv = corrected_and_derivatives(
        x, y, params)
    rows = np.empty((2, N_INTERIOR, u.shape[0]))
    correction_rows(u, v, r2, r4, dxc_du, dxc_dv, dyc_du, dyc_dv, range(N_INTERIOR), rows)
    d_meas = np.empty((u.shape[0], 2, 2))
    d_meas[:, 0, 0], d_meas[:, 0, 1] = dxc_du, dxc_dv
    d_meas[:, 1, 0], d_meas[:, 1, 1] = dyc_du, dyc_dv
    return xc, yc, np.ascontiguousarray(rows.transpose(2, 0, 1)), d_meas


def correction_rows(u, v, r2, r4, dxc_du, dxc_dv, dyc_du, dyc_dv, params, out):
    """The derivatives of the corrected coordinates (eq. 2.4.8) with respect
    to the interior parameters ``params`` (indices into INTERIOR_PARAMS),
    written as contiguous rows ``out[i, j]`` (coordinate i, j-th parameter)
    from the terms of :func:`corrected_and_derivatives`.  The c rows are
    zero: c enters through the collinearity side."""
    for j, k in enumerate(params):
        ox, oy = out[0, j], out[1, j]
        if k == 0:
            ox[:] = 0.0
            oy[:] = 0.0
        elif k == 1:
            np.negative(dxc_du, out=ox)
            np.negative(dyc_du, out=oy)
        elif k == 2:
            np.negative(dxc_dv, out=ox)
            np.negative(dyc_dv, out=oy)
        elif k in (3, 4, 5):
            rk = r2 if k == 3 else (r4 if k == 4 else r4 * r2)
            np.multiply(u, rk, out=ox)
            np.multiply(v, rk, out=oy)
        elif k == 6:
            np.add(r2, 2 * u * u, out=ox)
            np.multiply(2 * u, v, out=oy)
        elif k == 7:
            np.multiply(2 * u, v, out=ox)
            np.add(r2, 2 * v * v, out=oy)
        elif k < N_BASE:
            ox[:] = u if k == 8 else v
            oy[:] = 0.0
        else:
            axis, i, jj = POLY_TERMS[k - N_BASE]
            term = u ** i * v ** jj
            ox[:], oy[:] = (term, 0.0) if axis == "x" else (0.0, term)


def distort(xc, yc, params, iterations=20):
    """Inverse of :func:`correct`: the measured coordinates whose correction
    gives (xc, yc).  Newton iteration; used by the simulator and to draw
    predicted points on photos."""
    xc = np.asarray(xc, float)
    yc = np.asarray(yc, float)
    x = np.atleast_1d(xc + params[1])
    y = np.atleast_1d(yc + params[2])
    xc1, yc1 = np.atleast_1d(xc), np.atleast_1d(yc)
    for _ in range(iterations):
        _, _, _, _, fx, fy, m00, m01, m10, m11 = corrected_and_derivatives(x, y, params)
        ex = xc1 - fx
        ey = yc1 - fy
        det = m00 * m11 - m01 * m10
        dx = (m11 * ex - m01 * ey) / det
        dy = (-m10 * ex + m00 * ey) / det
        x = x + dx
        y = y + dy
        if np.max(np.abs(dx), initial=0) < 1e-12 and np.max(np.abs(dy), initial=0) < 1e-12:
            break
    return x.reshape(xc.shape), y.reshape(yc.shape)


def parse_calib(text):
    """Parse ``--calib``: free parameters, ``name=sigma`` for a weighted one,
    a group name (``b``, ``poly3`` …), ``none`` for a calibrated camera.
    Returns {name: sigma or None}.  A model name (``default``, ``extended``,
    ``brown``) gives its base set; the adjustment adds the model's groups the
    data show significant (:mod:`.lens_selection`)."""
    text = (text or "").strip()
    if text.lower() in ("", "none"):
        return {}
    if text.lower() in CALIB_MODELS:          # a named model: its base (the groups are tested)
        return parse_calib(CALIB_MODELS[text.lower()][0])
    out = {}
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        name, _, sigma = item.partition("=")
        name = name.strip().lower()
        if name.endswith("_mm"):
            name = name[:-3]
        if name in PARAM_GROUPS and not sigma:
            out.update({p: None for p in PARAM_GROUPS[name]})
            continue
        if name not in INTERIOR_PARAMS:
            raise ValueError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "unknown interior parameter '{name}' (known: {value}, or the groups {groups})"),
                name=name, value=",".join(BASE_PARAMS), groups=",".join(PARAM_GROUPS)))
        if sigma:
            s = float(sigma)
            if not s > 0:
                raise ValueError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "sigma of '{name}' must be positive"),
                                         name=name))
            out[name] = s
        else:
            out[name] = None
    return out
