"""Georeferencing math (core.georef), the face frame, the total-station file
reader and the CRS helper; no QGIS."""
import numpy as np
import pytest

from rockphoto_plugin.core.crs import JAPAN_PLANE_CRS, crs_info
from rockphoto_plugin.core.deformation.simulate import map_transform, rotation_about
from rockphoto_plugin.core.deformation.tsfile import read_ts_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.faceframe import face_frame
from rockphoto_plugin.core.georef import GeorefTransform, fit_georef, fit_transform

RNG = np.random.default_rng(5)
Y = np.array([[0, 0, 0.3], [30, 0, -0.2], [30, 20, 0.1], [0, 20, 0.4], [15, 10, -0.5],
              [8, 16, 0.2]], float)


def truth(scale=1.0004):
    s, R, t = map_transform(scale=scale)
    return s, R, t, s * Y @ R.T + t


@pytest.mark.parametrize("kind", ["similarity", "rigid"])
def test_recovers_known_transform(kind):
    s, R, t, X = truth(1.0004 if kind == "similarity" else 1.0)
    T, r, chi2, _S = fit_transform(X, Y, kind)
    assert abs(T.s - s) < 1e-12
    assert np.allclose(T.R, R, atol=1e-12)
    assert np.allclose(T.t, t, atol=1e-7)
    assert np.abs(r).max() < 1e-7
    # rigid on a scaled network: the scale shows in the residuals
    if kind == "rigid":
        _s, _R, _t, Xs = truth(1.001)
        _T, r2, _c, _S = fit_transform(Xs, Y, "rigid")
        assert np.abs(r2).max() > 5e-3


def test_covariance_propagation_matches_monte_carlo():
    """Point covariance through the fitted transform = rotated covariance +
    the transform's own uncertainty (test point off the georef targets)."""
    s, R, t, X = truth()
    Cy = np.array([np.diag([1e-3, 1e-3, 3e-3]) ** 2 for _ in Y])
    sig_ts = 0.003
    y_test = np.array([45.0, 35.0, 2.0])           # extrapolated: transform error dominates
    C_test = np.diag([1e-3, 2e-3, 1.5e-3]) ** 2
    Ly = np.linalg.cholesky(Cy[0])
    Lt = np.linalg.cholesky(C_test)
    out = []
    for _ in range(1500):
        y = Y + RNG.normal(size=Y.shape) @ Ly.T
        x = X + RNG.normal(0, sig_ts, X.shape)
        T, _r, _c, _S = fit_transform(x, y, "similarity", sig_ts, Cy, scale_cov=False)
        out.append(T.apply(y_test + Lt @ RNG.normal(size=3)))
    emp = np.cov(np.array(out).T)
    T0, _r, _c, _S = fit_transform(X, Y, "similarity", sig_ts, Cy, scale_cov=False)
    prop = T0.apply_cov(C_test, y_test)
    rotated_only = T0.apply_cov(C_test)
    ratio = np.diag(emp) / np.diag(prop)
    assert np.all(np.abs(ratio - 1) < 0.12), ratio
    # without the transform's uncertainty the sigmas would be far too small
    assert np.all(np.diag(emp) > 2 * np.diag(rotated_only))
    # a displacement vector: the translation cancels
    d = np.array([0.01, -0.02, 0.005])
    assert np.allclose(T0.apply_vector(d), s * R @ d, atol=1e-9)
    Cd = T0.apply_vector_cov(np.eye(3) * 1e-6, d)
    assert np.allclose(Cd, T0.apply_vector_cov(np.eye(3) * 1e-6), rtol=1e-3)


def test_bad_point_named_and_left_out():
    s, R, t, X = truth()
    X = X + RNG.normal(0, 0.002, X.shape)
    X[2] += [0.05, -0.03, 0.0]                      # T3 is 58 mm off
    names = ["T1", "T2", "T3", "T4", "T5", "T6"]
    fit = fit_georef(names, X, Y, sigma_ts_m=0.003)
    assert fit.suspect == "T3"
    assert "T3" not in fit.used and [t for t, _ in fit.excluded] == ["T3"]
    assert fit.rms_m < 0.006
    assert "T3" in fit.warnings[0]
    row = {r["target"]: r for r in fit.rows()}
    assert row["T3"]["loo_r_mm"] > 40 and row["T3"]["suspect"]
    # kept when asked
    kept = fit_georef(names, X, Y, sigma_ts_m=0.003, reject=False)
    assert kept.suspect == "T3" and "T3" in kept.used


def test_three_points_gross_misfit_and_collinear_refused():
    _s, _R, _t, X = truth()
    X3 = X[:3].copy()
    X3[1] += [0.4, 0, 0]
    with pytest.raises(InputError, match="cannot be identified") as e:
        fit_georef(["A", "B", "C"], X3, Y[:3], path="ts.csv")
    assert "ts.csv" in str(e.value) and "B" in str(e.value)
    line = np.array([[0, 0, 0], [10, 0, 0], [20, 0.0001, 0], [30, 0, 0]], float)
    with pytest.raises(InputError, match="one line"):
        fit_georef(list("ABCD"), line + 100, line)
    with pytest.raises(InputError, match="at least 3"):
        fit_georef(["A", "B"], X[:2], Y[:2])


def test_transform_roundtrip_dict():
    _s, _R, _t, X = truth()
    T, _r, _c, _S = fit_transform(X, Y)
    T2 = GeorefTransform.from_dict(T.to_dict())
    assert np.allclose(T2.apply(Y), T.apply(Y))
    assert T.to_dict()["sigmas"]["scale_ppm"] >= 0


def test_face_frame_engine_and_map():
    # engine frame: the face plane Z = 0, viewer at +Z -> the frame itself, moved
    xyz = np.column_stack([RNG.uniform(0, 30, 20), RNG.uniform(0, 20, 20), np.zeros(20)])
    F = face_frame(xyz, up=(0, 1, 0))
    assert np.allclose(F.axes, np.eye(3), atol=1e-9)
    assert np.allclose(F.origin, xyz.mean(axis=0))
    # map: the face of map_transform (normal azimuth 135°, dip 60°)
    s, R, t = map_transform()
    m = s * xyz @ R.T + t
    G = face_frame(m, up=(0, 0, 1), toward=R @ [0, 0, 1.0])
    assert abs(G.axes[2, 0]) < 1e-9                     # X horizontal
    assert G.axes[2, 1] > 0                             # Y goes up the dip
    assert abs(G.dip_deg(np.array([0, 0, 1.0])) - 60) < 1e-6
    az = np.degrees(np.arctan2(G.axes[0, 2], G.axes[1, 2])) % 360
    assert abs(az - 135) < 1e-6                         # Z out of the face
    assert np.allclose(G.to_face(m)[:, 2], 0, atol=1e-9)
    # face coordinates = engine coordinates about the centroid (times the scale)
    assert np.allclose(G.to_face(m), s * (xyz - xyz.mean(axis=0)), atol=1e-8)
    c = np.diag([1.0, 2.0, 3.0])
    assert np.allclose(np.linalg.eigvalsh(G.cov_to_face(c)), [1, 2, 3])


def _write(tmp_path, text, name="ts.csv"):
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return str(p)


def test_ts_reader_axis_conventions(tmp_path):
    p = _write(tmp_path, "target,X,Y,H\nT1,-35100.5,-5200.25,152.1\n")
    ts = read_ts_points(p, first_axis_north=True)
    assert np.allclose(ts.enh[0], [-5200.25, -35100.5, 152.1])    # X = north
    assert "X = north" in ts.columns
    ts = read_ts_points(p, first_axis_north=True, xy_order="en")
    assert np.allclose(ts.enh[0], [-35100.5, -5200.25, 152.1])
    ts = read_ts_points(p, first_axis_north=False)
    assert np.allclose(ts.enh[0], [-35100.5, -5200.25, 152.1])
    p = _write(tmp_path, "点名,N,E,H\nT1,-35100.5,-5200.25,152.1\n", "ne.csv")
    assert np.allclose(read_ts_points(p).enh[0], [-5200.25, -35100.5, 152.1])
    p = _write(tmp_path, "id,E,N,Z\nT1,-5200.25,-35100.5,152.1\n", "en.csv")
    assert np.allclose(read_ts_points(p).enh[0], [-5200.25, -35100.5, 152.1])


def test_ts_reader_errors(tmp_path):
    p = _write(tmp_path, "target,X,Y,H\nT1,1,2,3\nT1,4,5,6\n")
    with pytest.raises(InputError, match="listed twice") as e:
        read_ts_points(p)
    assert e.value.line == 3 and e.value.path == p
    p = _write(tmp_path, "target,X,Y\nT1,1,2\n", "noh.csv")
    with pytest.raises(InputError, match="height"):
        read_ts_points(p)
    p = _write(tmp_path, "target,X,Y,H\nT1,1,abc,3\n", "num.csv")
    with pytest.raises(InputError) as e:
        read_ts_points(p)
    assert e.value.line == 2 and e.value.field == "y"


def test_crs_info():
    assert JAPAN_PLANE_CRS[0][0] == 6669 and JAPAN_PLANE_CRS[-1][0] == 6687
    assert JAPAN_PLANE_CRS[8][1].endswith(" IX")
    info = crs_info("EPSG:6677")
    assert info.code == 6677 and info.first_axis_north and "Japan" in info.name
    assert "PROJCS" in info.wkt
    assert not crs_info("EPSG:32654").first_axis_north            # UTM: east first
    with pytest.raises(InputError, match="not a projected"):
        crs_info("EPSG:4326")
    with pytest.raises(InputError):
        crs_info("EPSG:99999999")


def test_rotation_helper_is_proper():
    R = rotation_about([1, 2, 3], 0.3)
    assert np.allclose(R @ R.T, np.eye(3)) and abs(np.linalg.det(R) - 1) < 1e-12
