"""Collinearity (eq. 2.3.6 with the correction of 2.4.8): analytic Jacobians
of section 2.5 against central finite differences."""
import numpy as np
import pytest

from rockphoto_plugin.core.collinearity import (camera_coordinates,
                                                misclosures_and_jacobians, project)
from rockphoto_plugin.core.rotation import rotation_matrix
from rockphoto_plugin.core.simulate import look_at

INTERIOR = np.array([[18.0, 0.05, -0.03, -2.5e-4, 6e-7, -1e-9, 1.5e-5, -1.0e-5, 2e-4, -1e-4],
                     [24.0, -0.1, 0.08, 1e-4, -3e-7, 0.0, -2e-5, 3e-5, 0.0, 0.0]])


@pytest.fixture(scope="module")
def problem():
    rng = np.random.default_rng(5)
    pts = rng.uniform([-10, -8, -3], [10, 8, 3], (12, 3))
    eo = np.array([look_at((-15, -2, 30), (0, 0, 0), roll=0.3),
                   look_at((12, 5, 28), (1, -1, 0), roll=np.pi / 2),
                   look_at((0, -20, 25), (0, 0, 0), roll=-2.0)])
    img = np.repeat(np.arange(3), len(pts))
    pt = np.tile(np.arange(len(pts)), 3)
    cam = np.array([0, 1, 0])[img]
    xy = rng.uniform(-10, 10, (len(img), 2))       # measured coordinates (arbitrary)
    return xy, img, pt, cam, pts, eo


def f_of(problem, pts=None, eo=None, interior=None):
    xy, img, pt, cam, p0, e0 = problem
    return misclosures_and_jacobians(xy, img, pt, cam, p0 if pts is None else pts,
                                     e0 if eo is None else eo,
                                     INTERIOR if interior is None else interior)[0]


def test_misclosure_definition(problem):
    xy, img, pt, cam, pts, eo = problem
    f, _, _, _, q3 = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    assert np.all(q3 < 0)                         # in front of the cameras
    m = rotation_matrix(*eo[img, 3:].T)
    q = np.einsum("nij,nj->ni", m, pts[pt] - eo[img, :3])
    np.testing.assert_allclose(q, camera_coordinates(pts[pt], eo[img]), atol=1e-12)
    c = INTERIOR[cam, 0]
    px, py, q3b = project(pts[pt], eo[img], c)
    np.testing.assert_allclose(px, -c * q[:, 0] / q[:, 2], rtol=1e-13)
    from rockphoto_plugin.core.camera_model import correct
    for k in range(2):
        s = cam == k
        xc, yc = correct(xy[s, 0], xy[s, 1], INTERIOR[k])
        np.testing.assert_allclose(f[s, 0], xc - px[s], atol=1e-12)
        np.testing.assert_allclose(f[s, 1], yc - py[s], atol=1e-12)


def test_point_jacobian(problem):
    xy, img, pt, cam, pts, eo = problem
    _, j_pt, _, _, _ = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    h = 1e-5
    for k in range(3):
        pp, pm = pts.copy(), pts.copy()
        pp[:, k] += h
        pm[:, k] -= h
        num = (f_of(problem, pts=pp) - f_of(problem, pts=pm)) / (2 * h)
        np.testing.assert_allclose(j_pt[:, :, k], num, rtol=1e-6, atol=1e-10)


def test_exterior_jacobian(problem):
    xy, img, pt, cam, pts, eo = problem
    _, _, j_eo, _, _ = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    for k in range(6):
        h = 1e-5 if k < 3 else 1e-7
        ep, em = eo.copy(), eo.copy()
        ep[:, k] += h
        em[:, k] -= h
        num = (f_of(problem, eo=ep) - f_of(problem, eo=em)) / (2 * h)
        np.testing.assert_allclose(j_eo[:, :, k], num, rtol=1e-5, atol=1e-8 * np.abs(num).max())


def test_interior_jacobian(problem):
    xy, img, pt, cam, pts, eo = problem
    _, _, _, j_int, _ = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    steps = [1e-5, 1e-6, 1e-6, 1e-8, 1e-11, 1e-14, 1e-8, 1e-8, 1e-7, 1e-7]
    for k in range(10):
        num = np.zeros_like(j_int[:, :, k])
        for c in range(2):
            ip, im = INTERIOR.copy(), INTERIOR.copy()
            ip[c, k] += steps[k]
            im[c, k] -= steps[k]
            d = (f_of(problem, interior=ip) - f_of(problem, interior=im)) / (2 * steps[k])
            num[cam == c] = d[cam == c]
        np.testing.assert_allclose(j_int[:, :, k], num, rtol=1e-5,
                                   atol=1e-7 * max(np.abs(num).max(), 1e-12))
        assert np.abs(num).max() > 0           # every parameter matters


def test_perfect_observation_has_zero_misclosure(problem):
    from rockphoto_plugin.core.camera_model import distort
    _, img, pt, cam, pts, eo = problem
    xy = np.empty((len(img), 2))
    for c in range(2):
        s = cam == c
        x, y, _ = project(pts[pt[s]], eo[img[s]], np.full(s.sum(), INTERIOR[c, 0]))
        xy[s, 0], xy[s, 1] = distort(x, y, INTERIOR[c])
    f, *_ = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    np.testing.assert_allclose(f, 0.0, atol=1e-11)


def test_reduced_jacobians_and_misclosures_alone_agree(problem):
    """The bundle's layout (exterior, then the free interior columns times
    their scale) and the misclosures without Jacobians are the same numbers
    as the full Jacobians, for two cameras and any order of free columns."""
    from rockphoto_plugin.core.collinearity import (misclosures,
                                                    misclosures_and_reduced_jacobians)
    xy, img, pt, cam, pts, eo = problem
    f, jp, je, ji, q3 = misclosures_and_jacobians(xy, img, pt, cam, pts, eo, INTERIOR)
    free = [4, 0, 1, 7, 9]
    scale = np.random.default_rng(2).uniform(0.5, 2.0, (2, 10))
    f2, jp2, jc, q32 = misclosures_and_reduced_jacobians(xy, img, pt, cam, pts, eo, INTERIOR,
                                                         free, scale)
    np.testing.assert_array_equal(f2, f)
    np.testing.assert_array_equal(jp2, jp)
    np.testing.assert_array_equal(q32, q3)
    np.testing.assert_array_equal(jc[:, :, :6], je)
    np.testing.assert_allclose(jc[:, :, 6:], ji[:, :, free] * scale[cam][:, None, free],
                               rtol=1e-15)
    np.testing.assert_allclose(misclosures(xy, img, pt, cam, pts, eo, INTERIOR), f,
                               rtol=1e-12, atol=1e-15)
