"""Rotation of the seed, eq. 2.2.1–2.2.2 (ω about Y, φ about X, κ about Z,
M = Mκ·Mφ·Mω) and its derivatives."""
import numpy as np
import pytest

from rockphoto_plugin.core import rotation as R

ANGLES = [(0.0, 0.0, 0.0), (0.3, -0.2, 1.1), (-1.2, 0.7, -2.9), (2.5, -1.3, 0.4),
          (0.01, 1.45, -1.57), (-3.0, -0.05, 3.1)]


def seed_matrix(om, ph, ka):
    """The composite matrix exactly as printed in the seed (eq. 2.2.2)."""
    so, co, sp, cp, sk, ck = (np.sin(om), np.cos(om), np.sin(ph), np.cos(ph),
                              np.sin(ka), np.cos(ka))
    return np.array([
        [ck * co - sk * sp * so, sk * cp, -ck * so - sk * sp * co],
        [-sk * co - ck * sp * so, ck * cp, sk * so - ck * sp * co],
        [cp * so, sp, cp * co]])


@pytest.mark.parametrize("ang", ANGLES)
def test_matrix_is_the_seed_composite(ang):
    np.testing.assert_allclose(R.rotation_matrix(*ang), seed_matrix(*ang), atol=1e-14)


def test_elementary_rotations_axes():
    a = 0.4
    mo = R.rotation_matrix(a, 0, 0)
    mp = R.rotation_matrix(0, a, 0)
    mk = R.rotation_matrix(0, 0, a)
    # ω about Y, φ about X, κ about Z: each leaves its axis unchanged
    np.testing.assert_allclose(mo @ [0, 1, 0], [0, 1, 0], atol=1e-15)
    np.testing.assert_allclose(mp @ [1, 0, 0], [1, 0, 0], atol=1e-15)
    np.testing.assert_allclose(mk @ [0, 0, 1], [0, 0, 1], atol=1e-15)
    # the printed elementary matrices of eq. 2.2.1
    c, s = np.cos(a), np.sin(a)
    np.testing.assert_allclose(mo, [[c, 0, -s], [0, 1, 0], [s, 0, c]], atol=1e-15)
    np.testing.assert_allclose(mp, [[1, 0, 0], [0, c, -s], [0, s, c]], atol=1e-15)
    np.testing.assert_allclose(mk, [[c, s, 0], [-s, c, 0], [0, 0, 1]], atol=1e-15)
    # order: M = Mκ Mφ Mω
    np.testing.assert_allclose(R.rotation_matrix(0.3, 0.5, 0.7),
                               R.rotation_matrix(0, 0, 0.7) @ R.rotation_matrix(0, 0.5, 0)
                               @ R.rotation_matrix(0.3, 0, 0), atol=1e-15)


@pytest.mark.parametrize("ang", ANGLES)
def test_orthonormal_and_proper(ang):
    m = R.rotation_matrix(*ang)
    np.testing.assert_allclose(m @ m.T, np.eye(3), atol=1e-14)
    assert np.linalg.det(m) == pytest.approx(1.0, abs=1e-14)


def test_vectorised_matches_scalar():
    a = np.array(ANGLES)
    ms = R.rotation_matrix(a[:, 0], a[:, 1], a[:, 2])
    assert ms.shape == (len(a), 3, 3)
    for k, ang in enumerate(ANGLES):
        np.testing.assert_allclose(ms[k], R.rotation_matrix(*ang), atol=1e-15)


@pytest.mark.parametrize("ang", ANGLES)
def test_angles_round_trip(ang):
    m = R.rotation_matrix(*ang)
    back = R.angles_from_matrix(m)
    np.testing.assert_allclose(R.rotation_matrix(*back), m, atol=1e-12)
    if abs(ang[1]) < np.pi / 2 - 1e-3:
        # φ in (−π/2, π/2): the angles themselves come back (ω, κ modulo 2π)
        d = (np.array(back) - np.array(ang) + np.pi) % (2 * np.pi) - np.pi
        np.testing.assert_allclose(d, 0.0, atol=1e-10)


@pytest.mark.parametrize("ang", ANGLES)
def test_derivatives_against_finite_differences(ang):
    m, dmo, dmp, dmk = R.rotation_and_derivatives(*ang)
    np.testing.assert_allclose(m, R.rotation_matrix(*ang), atol=1e-15)
    h = 1e-6
    for k, d in enumerate((dmo, dmp, dmk)):
        e = np.zeros(3)
        e[k] = h
        num = (R.rotation_matrix(*(np.array(ang) + e)) -
               R.rotation_matrix(*(np.array(ang) - e))) / (2 * h)
        np.testing.assert_allclose(d, num, atol=1e-9)


def test_small_rotation_is_exact_rodrigues():
    theta = np.array([0.3, -0.4, 0.2])
    r = R.small_rotation(theta)
    np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-14)
    # axis is invariant, angle is |θ|
    np.testing.assert_allclose(r @ theta, theta, atol=1e-14)
    ang = np.arccos((np.trace(r) - 1) / 2)
    assert ang == pytest.approx(np.linalg.norm(theta), rel=1e-12)
    # first order: I + [θ]×
    t = 1e-7 * theta
    np.testing.assert_allclose(R.small_rotation(t), np.eye(3) + R.skew(t), atol=1e-13)
    v = np.array([1.0, 2.0, -0.5])
    np.testing.assert_allclose(R.skew(theta) @ v, np.cross(theta, v), atol=1e-15)


@pytest.mark.parametrize("ang", ANGLES[1:5])
def test_angle_rates_for_object_rotation(ang):
    """Turning the object by θ changes M to M(I − [θ]×); the rates predict the
    new angles to first order."""
    rates = R.angle_rates_for_object_rotation(*ang)
    m = R.rotation_matrix(*ang)
    theta = np.array([2e-6, -1e-6, 1.5e-6])
    new = R.rotation_matrix(*(np.array(ang) + rates @ theta))
    np.testing.assert_allclose(new, m @ (np.eye(3) - R.skew(theta)), atol=1e-10)


@pytest.mark.parametrize("phi", [np.pi / 2, -np.pi / 2])
@pytest.mark.parametrize("roll", [0.0, 0.7, np.pi / 2, -2.5])
def test_vertical_views_keep_their_roll(phi, roll):
    """At φ = ±90° only κ ± ω is defined: the angles read back must still
    give the same matrix (they once lost the roll of a vertical photo)."""
    m = R.rotation_matrix(0.4, phi, 0.4 + roll)
    back = R.angles_from_matrix(m)
    np.testing.assert_allclose(R.rotation_matrix(*back), m, atol=1e-12)
