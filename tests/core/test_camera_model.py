"""Camera model (eq. 2.4.6/2.4.8 plus affinity), pixel ↔ image millimetres,
--calib parsing."""
import numpy as np
import pytest

from rockphoto_plugin.core import camera_model as cm

PARAMS = np.array([18.0, 0.05, -0.03, -2.5e-4, 6e-7, -1e-9, 1.5e-5, -1.0e-5, 2e-4, -1e-4])


def cam():
    return cm.Camera("cam", 6000, 4000, 0.0039, PARAMS)


def test_pixel_convention():
    c = cam()
    # (0,0) is the centre of the top-left pixel: x negative, y positive (y up)
    x, y = c.pixel_to_image(0.0, 0.0)
    assert x == pytest.approx(-2999.5 * 0.0039)
    assert y == pytest.approx(1999.5 * 0.0039)
    x, y = c.pixel_to_image(2999.5, 1999.5)
    assert (x, y) == (pytest.approx(0.0), pytest.approx(0.0))
    # column to the right = +x, row downwards = −y
    x1, y1 = c.pixel_to_image(3100.0, 2100.0)
    assert x1 == pytest.approx(100.5 * 0.0039) and y1 == pytest.approx(-100.5 * 0.0039)


def test_pixel_round_trip():
    c = cam()
    rng = np.random.default_rng(1)
    col, row = rng.uniform(0, 5999, 50), rng.uniform(0, 3999, 50)
    cc, rr = c.image_to_pixel(*c.pixel_to_image(col, row))
    np.testing.assert_allclose(cc, col, atol=1e-9)
    np.testing.assert_allclose(rr, row, atol=1e-9)
    assert c.half_diagonal_mm() == pytest.approx(0.5 * 0.0039 * np.hypot(6000, 4000))


def test_correct_formula_by_hand():
    x, y = np.array([5.0]), np.array([-3.0])
    c, xp, yp, k1, k2, k3, p1, p2, b1, b2 = PARAMS
    u, v = 5.0 - xp, -3.0 - yp
    r2 = u * u + v * v
    rad = k1 * r2 + k2 * r2 ** 2 + k3 * r2 ** 3
    ex = u + u * rad + p1 * (r2 + 2 * u * u) + 2 * p2 * u * v + b1 * u + b2 * v
    ey = v + v * rad + 2 * p1 * u * v + p2 * (r2 + 2 * v * v)
    xc, yc = cm.correct(x, y, PARAMS)
    assert xc[0] == pytest.approx(ex, rel=1e-14)
    assert yc[0] == pytest.approx(ey, rel=1e-14)


def test_zero_distortion_is_identity_shift():
    p = np.zeros(10)
    p[:3] = (18.0, 0.1, -0.2)
    xc, yc = cm.correct(np.array([1.0, -4.0]), np.array([2.0, 3.0]), p)
    np.testing.assert_allclose(xc, [0.9, -4.1])
    np.testing.assert_allclose(yc, [2.2, 3.2])


def test_distort_inverts_correct():
    rng = np.random.default_rng(2)
    xc, yc = rng.uniform(-11, 11, 200), rng.uniform(-7.5, 7.5, 200)
    x, y = cm.distort(xc, yc, PARAMS)
    bx, by = cm.correct(x, y, PARAMS)
    np.testing.assert_allclose(bx, xc, atol=1e-11)
    np.testing.assert_allclose(by, yc, atol=1e-11)
    # distortion is not negligible here (so the test means something)
    assert np.max(np.hypot(x - xc, y - yc)) > 0.05


def test_correction_jacobians_numeric():
    rng = np.random.default_rng(3)
    x, y = rng.uniform(-11, 11, 20), rng.uniform(-7.5, 7.5, 20)
    xc, yc, d_int, d_meas = cm.correction_jacobians(x, y, PARAMS)
    ex, ey = cm.correct(x, y, PARAMS)
    np.testing.assert_allclose(xc, ex, atol=1e-13)
    np.testing.assert_allclose(yc, ey, atol=1e-13)
    assert np.all(d_int[:, :, 0] == 0)          # c enters through collinearity
    scale = [1, 1e-4, 1e-4, 1e-6, 1e-9, 1e-12, 1e-7, 1e-7, 1e-5, 1e-5]
    _check_jacobians(x, y, PARAMS, d_int, d_meas, {k: scale[k] for k in range(1, 10)})


def _check_jacobians(x, y, params, d_int, d_meas, steps):
    """d_int[:, :, k] (for each k of ``steps``, with its step) and d_meas
    against central differences of :func:`camera_model.correct`."""
    for k, h in steps.items():
        pp, pm = params.copy(), params.copy()
        pp[k] += h
        pm[k] -= h
        num = (np.stack(cm.correct(x, y, pp), 1) - np.stack(cm.correct(x, y, pm), 1)) / (2 * h)
        np.testing.assert_allclose(d_int[:, :, k], num, rtol=1e-6, atol=1e-9 * np.abs(num).max())
    h = 1e-5
    for k, (dx, dy) in enumerate(((h, 0), (0, h))):
        num = (np.stack(cm.correct(x + dx, y + dy, params), 1) -
               np.stack(cm.correct(x - dx, y - dy, params), 1)) / (2 * h)
        np.testing.assert_allclose(d_meas[:, :, k], num, rtol=1e-7, atol=1e-9)


def test_parse_calib():
    assert cm.parse_calib("none") == {}
    assert cm.parse_calib("") == {}
    d = cm.parse_calib(cm.DEFAULT_CALIB)
    assert list(d) == ["c", "xp", "yp", "k1", "k2", "k3", "p1", "p2"]
    assert all(v is None for v in d.values())
    d = cm.parse_calib("c_mm, xp_mm ,yp,k1=0.001,b1,b2")
    assert d == {"c": None, "xp": None, "yp": None, "k1": 0.001, "b1": None, "b2": None}
    with pytest.raises(ValueError, match="unknown interior parameter 'k4'"):
        cm.parse_calib("c,k4")
    with pytest.raises(ValueError, match="positive"):
        cm.parse_calib("c=0")


def test_param_names_agree():
    assert cm.BASE_PARAMS == ("c", "xp", "yp", "k1", "k2", "k3", "p1", "p2", "b1", "b2")
    assert cm.PARAM_COLUMNS[:10] == ("c_mm", "xp_mm", "yp_mm", "k1", "k2", "k3", "p1", "p2",
                                     "b1", "b2")
    assert cm.INTERIOR_PARAMS == cm.BASE_PARAMS + cm.POLY_PARAMS
    assert cm.PARAM_COLUMNS[10:] == cm.POLY_PARAMS
    # degree 3: 8 monomials less the one k1 spans; 4: 10; 5: 12 less k2's; 6: 14
    assert [len(cm.PARAM_GROUPS["poly%d" % d]) for d in (3, 4, 5, 6)] == [7, 10, 11, 14]


def test_calib_groups():
    d = cm.parse_calib("c,b,poly3")
    assert list(d) == ["c", "b1", "b2"] + list(cm.PARAM_GROUPS["poly3"])


def _extended_params(rng):
    p = np.zeros(cm.N_INTERIOR)
    p[:10] = PARAMS
    r0 = 13.0
    for k, (axis, i, j) in enumerate(cm.POLY_TERMS):
        p[10 + k] = rng.normal(0, 2e-4) * r0 ** (1 - i - j)   # ~0.2 µm at the corner
    return p


def test_extended_terms_are_independent_of_brown():
    """Over the image, the columns of every free parameter but c (the
    correction's derivatives) are linearly independent: Brown + b + poly3..6
    can all be estimated (given the geometry)."""
    rng = np.random.default_rng(7)
    x, y = rng.uniform(-11, 11, 3000), rng.uniform(-7.5, 7.5, 3000)
    _, _, d_int, _ = cm.correction_jacobians(x, y, _extended_params(rng))
    a = d_int[:, :, 1:].reshape(-1, cm.N_INTERIOR - 1)
    a = a / np.linalg.norm(a, axis=0)
    assert np.linalg.matrix_rank(a, tol=1e-9) == cm.N_INTERIOR - 1


def test_extended_model_jacobians_and_inverse():
    rng = np.random.default_rng(8)
    p = _extended_params(rng)
    x, y = rng.uniform(-11, 11, 30), rng.uniform(-7.5, 7.5, 30)
    xc, yc, d_int, d_meas = cm.correction_jacobians(x, y, p)
    _check_jacobians(x, y, p, d_int, d_meas,
                     {k: 1e-3 * 13.0 ** (1 - cm.poly_degree(cm.INTERIOR_PARAMS[k]))
                      for k in range(10, cm.N_INTERIOR)})
    bx, by = cm.correct(*cm.distort(x, y, p), p)
    np.testing.assert_allclose(bx, x, atol=1e-11)
    np.testing.assert_allclose(by, y, atol=1e-11)
    # the extended terms change the correction (so the test means something)
    assert np.max(np.abs(xc - cm.correct(x, y, np.r_[p[:10], np.zeros(42)])[0])) > 1e-4
