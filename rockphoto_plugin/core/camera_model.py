"""Camera model of the seed (Brown 1966, eq. 2.4.6 and 2.4.8), plus Fraser's
affinity terms b1, b2.

Image coordinates (x, y) are in millimetres, origin at the image centre,
x to the right and y upward.  The correction is applied to the measured
coordinates ("backward" model, as in eq. 2.4.8)::

    u = x − xp,  v = y − yp,  r² = u² + v²
    x + Δx = u + u(k1 r² + k2 r⁴ + k3 r⁶) + p1(r² + 2u²) + 2 p2 u v + b1 u + b2 v
    y + Δy = v + v(k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 u v + p2(r² + 2v²)

and the corrected coordinates satisfy the collinearity equations (2.3.6).
"""
from dataclasses import dataclass, field

import numpy as np
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

#: interior parameters, in the order used everywhere (cameras.csv, --calib)
INTERIOR_PARAMS = ("c", "xp", "yp", "k1", "k2", "k3", "p1", "p2", "b1", "b2")
#: column names of the parameters in cameras.csv
PARAM_COLUMNS = ("c_mm", "xp_mm", "yp_mm", "k1", "k2", "k3", "p1", "p2", "b1", "b2")
DEFAULT_CALIB = "c,xp,yp,k1,k2,k3,p1,p2"


@dataclass
class Camera:
    """One camera body/lens combination, shared by its photos."""
    name: str
    width_px: int
    height_px: int
    pixel_size_mm: float
    params: np.ndarray = field(default_factory=lambda: np.zeros(10))

    def __post_init__(self):
        self.params = np.asarray(self.params, dtype=float).copy()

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


def correct(x, y, params):
    """Corrected coordinates (eq. 2.4.8 left-hand side) of measured (x, y)."""
    c, xp, yp, k1, k2, k3, p1, p2, b1, b2 = params
    u = x - xp
    v = y - yp
    r2 = u * u + v * v
    radial = r2 * (k1 + r2 * (k2 + r2 * k3))
    xc = u + u * radial + p1 * (r2 + 2 * u * u) + 2 * p2 * u * v + b1 * u + b2 * v
    yc = v + v * radial + 2 * p1 * u * v + p2 * (r2 + 2 * v * v)
    return xc, yc


def corrected_and_derivatives(x, y, params):
    """u, v, r², corrected coordinates and their derivatives with respect to
    the measured coordinates (of :func:`correction_jacobians`)."""
    c, xp, yp, k1, k2, k3, p1, p2, b1, b2 = params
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
    rows = np.empty((2, 10, u.shape[0]))
    correction_rows(u, v, r2, r4, dxc_du, dxc_dv, dyc_du, dyc_dv, range(10), rows)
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
        else:
            ox[:] = u if k == 8 else v
            oy[:] = 0.0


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
    ``none`` for a calibrated camera.  Returns {name: sigma or None}."""
    text = (text or "").strip()
    if text.lower() in ("", "none"):
        return {}
    out = {}
    for item in text.split(","):
        item = item.strip()
        if not item:
            continue
        name, _, sigma = item.partition("=")
        name = name.strip().lower()
        if name.endswith("_mm"):
            name = name[:-3]
        if name not in INTERIOR_PARAMS:
            raise ValueError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "unknown interior parameter '{name}' (known: {value})"),
                                     name=name, value=",".join(INTERIOR_PARAMS)))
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
