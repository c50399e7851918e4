"""DLT (seed 2.7): 3D DLT resection recovers c, xp, yp and the EO of simulated
photos, planar DLT the EO of photos of a flat target field, and forward
intersection gives the points."""
import numpy as np
import pytest

from rockphoto_plugin.core.collinearity import project
from rockphoto_plugin.core.dlt import (dlt_3d, dlt_resection, intersect, intersect_many,
                                       planar_resection)
from rockphoto_plugin.core.rotation import rotation_matrix
from rockphoto_plugin.core.simulate import look_at

POSES = [((-20, -3, 45), (0, 0, 0), 0.0), ((15, 8, 40), (2, -1, 1), np.pi / 2),
         ((3, -25, 35), (0, 2, 0), -np.pi / 2), ((-5, 5, 50), (1, 1, 0), np.pi),
         ((30, 0, 20), (0, 0, 0), 0.4)]


def photo(pts, eo, c, xp, yp, sigma_mm=0.0, rng=None):
    x, y, q3 = project(pts, np.repeat(eo[None], len(pts), 0), np.full(len(pts), c))
    assert np.all(q3 < 0)
    xy = np.c_[x + xp, y + yp]
    if sigma_mm:
        xy = xy + rng.normal(0, sigma_mm, xy.shape)
    return xy


def rot_angle(m1, m2):
    """Angle (degrees) of the rotation between m1 and m2, accurate near 0."""
    return np.degrees(np.linalg.norm(m1 @ m2.T - np.eye(3)) / np.sqrt(2.0))


@pytest.fixture(scope="module")
def field3d():
    rng = np.random.default_rng(11)
    return rng.uniform([-12, -8, -4], [12, 8, 4], (25, 3))


@pytest.mark.parametrize("pose", POSES)
def test_3d_dlt_exact(field3d, pose):
    eo = look_at(*pose[:2], roll=pose[2])
    c, xp, yp = 18.0, 0.12, -0.07
    xy = photo(field3d, eo, c, xp, yp)
    c2, xp2, yp2, eo2 = dlt_resection(xy, field3d)
    assert c2 == pytest.approx(c, rel=1e-7)
    assert xp2 == pytest.approx(xp, abs=1e-6)
    assert yp2 == pytest.approx(yp, abs=1e-6)
    np.testing.assert_allclose(eo2[:3], eo[:3], atol=1e-6)
    assert rot_angle(rotation_matrix(*eo2[3:]), rotation_matrix(*eo[3:])) < 1e-6
    p = dlt_3d(xy, field3d)
    assert p[2, 3] == pytest.approx(1.0)
    h = p @ np.c_[field3d, np.ones(len(field3d))].T
    np.testing.assert_allclose((h[:2] / h[2]).T, xy, atol=1e-9)


@pytest.mark.parametrize("pose", POSES[:3])
def test_3d_dlt_noisy_is_a_good_approximation(field3d, pose):
    rng = np.random.default_rng(12)
    eo = look_at(*pose[:2], roll=pose[2])
    xy = photo(field3d, eo, 18.0, 0.05, 0.02, sigma_mm=0.0039 * 0.3, rng=rng)
    c2, xp2, yp2, eo2 = dlt_resection(xy, field3d)
    assert abs(c2 - 18.0) < 0.1
    assert abs(xp2 - 0.05) < 0.1 and abs(yp2 - 0.02) < 0.1
    assert np.linalg.norm(eo2[:3] - eo[:3]) < 0.3
    assert rot_angle(rotation_matrix(*eo2[3:]), rotation_matrix(*eo[3:])) < 0.3


def test_3d_dlt_needs_six_noncoplanar_points(field3d):
    eo = look_at(*POSES[0][:2])
    xy = photo(field3d, eo, 18.0, 0.0, 0.0)
    with pytest.raises(ValueError, match="at least 6"):
        dlt_3d(xy[:5], field3d[:5])
    flat = field3d.copy()
    flat[:, 2] = 0.0
    with pytest.raises(ValueError, match="coplanar"):
        dlt_3d(photo(flat, eo, 18.0, 0.0, 0.0), flat)


@pytest.mark.parametrize("pose", POSES)
@pytest.mark.parametrize("tilt", [0.0, 0.5])
def test_planar_resection(pose, tilt):
    rng = np.random.default_rng(13)
    uv = rng.uniform(-10, 10, (12, 2))
    # a plane through the origin, tilted about X by `tilt`
    plane = np.c_[uv[:, 0], uv[:, 1] * np.cos(tilt), uv[:, 1] * np.sin(tilt)] + [0.5, -0.3, 1.0]
    eo = look_at(*pose[:2], roll=pose[2])
    c, xp, yp = 18.0, 0.1, -0.05
    xy = photo(plane, eo, c, xp, yp)
    eo2 = planar_resection(xy, plane, c, xp, yp)
    np.testing.assert_allclose(eo2[:3], eo[:3], atol=1e-6)
    assert rot_angle(rotation_matrix(*eo2[3:]), rotation_matrix(*eo[3:])) < 1e-6
    # with noise it is still a good approximation
    xy_n = xy + rng.normal(0, 0.0039 * 0.3, xy.shape)
    eo3 = planar_resection(xy_n, plane, c, xp, yp)
    assert np.linalg.norm(eo3[:3] - eo[:3]) < 0.3
    assert rot_angle(rotation_matrix(*eo3[3:]), rotation_matrix(*eo[3:])) < 0.3


def test_intersection(field3d):
    eos = np.array([look_at(p, t, roll=r) for p, t, r in POSES])
    c = 18.0
    xys = np.stack([photo(field3d, e, c, 0.0, 0.0) for e in eos])    # (n_img, n_pt, 2)
    for k in range(0, len(field3d), 5):
        x, ang = intersect(xys[:, k], eos, np.full(len(eos), c))
        np.testing.assert_allclose(x, field3d[k], atol=1e-8)
        assert ang > 10.0
        x2, _ = intersect(xys[:2, k], eos[:2], np.full(2, c))       # two rays suffice
        np.testing.assert_allclose(x2, field3d[k], atol=1e-8)
    n_img, n_pt = xys.shape[:2]
    groups = np.tile(np.arange(n_pt), n_img)
    eo_obs = np.repeat(eos, n_pt, axis=0)
    xs, amax, n = intersect_many(groups, xys.reshape(-1, 2), eo_obs, np.full(len(groups), c))
    np.testing.assert_allclose(xs, field3d, atol=1e-8)
    assert np.all(n == n_img) and np.all(amax > 10)
    # one ray is not enough: NaN, not a silent answer
    xs1, _, n1 = intersect_many(np.arange(3), xys[0, :3], eos[:1].repeat(3, 0), np.full(3, c))
    assert np.all(np.isnan(xs1)) and np.all(n1 == 1)
