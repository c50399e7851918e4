"""Rotation of the seed, eq. 2.2.1–2.2.2 and 2.3.7.

Object system: X right, Y up, Z toward the viewer.  The camera system is
reached by rotating the object system by ω about Y, then φ about X, then κ
about Z:  ``M = Mκ · Mφ · Mω``, and a point is seen from the camera as
``q = M (X − X0)`` (eq. 2.2.3).
"""
import numpy as np


def _m_omega(om):
    c, s = np.cos(om), np.sin(om)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([c, z, -s], -1), np.stack([z, o, z], -1),
                     np.stack([s, z, c], -1)], -2)


def _m_phi(ph):
    c, s = np.cos(ph), np.sin(ph)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([o, z, z], -1), np.stack([z, c, -s], -1),
                     np.stack([z, s, c], -1)], -2)


def _m_kappa(ka):
    c, s = np.cos(ka), np.sin(ka)
    z, o = np.zeros_like(c), np.ones_like(c)
    return np.stack([np.stack([c, s, z], -1), np.stack([-s, c, z], -1),
                     np.stack([z, z, o], -1)], -2)


def _d_omega(om):
    c, s = np.cos(om), np.sin(om)
    z = np.zeros_like(c)
    return np.stack([np.stack([-s, z, -c], -1), np.stack([z, z, z], -1),
                     np.stack([c, z, -s], -1)], -2)


def _d_phi(ph):
    c, s = np.cos(ph), np.sin(ph)
    z = np.zeros_like(c)
    return np.stack([np.stack([z, z, z], -1), np.stack([z, -s, -c], -1),
                     np.stack([z, c, -s], -1)], -2)


def _d_kappa(ka):
    c, s = np.cos(ka), np.sin(ka)
    z = np.zeros_like(c)
    return np.stack([np.stack([-s, c, z], -1), np.stack([-c, -s, z], -1),
                     np.stack([z, z, z], -1)], -2)


def rotation_matrix(omega, phi, kappa):
    """M = Mκ Mφ Mω (eq. 2.2.2); scalars give 3×3, arrays give (..., 3, 3)."""
    om, ph, ka = (np.asarray(a, dtype=float) for a in (omega, phi, kappa))
    return _m_kappa(ka) @ _m_phi(ph) @ _m_omega(om)


def rotation_and_derivatives(omega, phi, kappa):
    """M and its partial derivatives dM/dω, dM/dφ, dM/dκ (eq. 2.5.x)."""
    om, ph, ka = (np.asarray(a, dtype=float) for a in (omega, phi, kappa))
    mo, mp, mk = _m_omega(om), _m_phi(ph), _m_kappa(ka)
    m = mk @ mp @ mo
    return m, mk @ mp @ _d_omega(om), mk @ _d_phi(ph) @ mo, _d_kappa(ka) @ mp @ mo


def angles_from_matrix(m):
    """(ω, φ, κ) of a rotation matrix in the seed's convention (eq. 2.3.7:
    m31 = cosφ sinω, m32 = sinφ, m33 = cosφ cosω, m12 = sinκ cosφ,
    m22 = cosκ cosφ).  At φ = ±90° (a camera looking straight along Y) only
    κ ± ω is defined: ω is set to 0 and κ taken from m11 and m13 (m11 =
    cos(κ ± ω), m13 = ∓sin(κ ± ω)), so the matrix is always reproduced."""
    m = np.asarray(m, dtype=float)
    phi = np.arcsin(np.clip(m[..., 2, 1], -1.0, 1.0))
    omega = np.arctan2(m[..., 2, 0], m[..., 2, 2])
    kappa = np.arctan2(m[..., 0, 1], m[..., 1, 1])
    # |cos φ| below 1e-8: the angles' own terms are lost in rounding there
    lock = np.hypot(m[..., 2, 0], m[..., 2, 2]) < 1e-8
    if np.any(lock):
        omega = np.where(lock, 0.0, omega)
        kappa = np.where(lock, np.arctan2(-np.sign(m[..., 2, 1]) * m[..., 0, 2], m[..., 0, 0]),
                         kappa)
    return omega, phi, kappa


def skew(v):
    """Cross-product matrix [v]×."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def small_rotation(theta):
    """Exact rotation matrix for the rotation vector ``theta`` (Rodrigues)."""
    theta = np.asarray(theta, dtype=float)
    ang = np.linalg.norm(theta)
    if ang < 1e-15:
        return np.eye(3) + skew(theta)
    k = skew(theta / ang)
    return np.eye(3) + np.sin(ang) * k + (1 - np.cos(ang)) * (k @ k)


def angle_rates_for_object_rotation(omega, phi, kappa):
    """d(ω, φ, κ)/dθ (…, 3, 3) when the object system turns by a small rotation
    vector θ (X' = (I + [θ]×) X, so M' = M (I − [θ]×)).  Used for the datum
    null space (seed 3.4.7).  Vectorised over photos."""
    m, dmo, dmp, dmk = rotation_and_derivatives(omega, phi, kappa)
    shape = m.shape[:-2]
    basis = np.stack([dmo.reshape(shape + (9,)), dmp.reshape(shape + (9,)),
                      dmk.reshape(shape + (9,))], axis=-1)                 # (…, 9, 3)
    target = np.stack([-(m @ skew(e)).reshape(shape + (9,)) for e in np.eye(3)], axis=-1)
    bt = np.swapaxes(basis, -1, -2)
    return np.linalg.solve(bt @ basis, bt @ target)
