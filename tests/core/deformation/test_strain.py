import numpy as np

from rockphoto_plugin.core.deformation import alignment, displacement, simulate, strain

E = np.array([[4e-5, 1e-5, 0], [1e-5, -2e-5, 0], [0, 0, 0]])   # per day, in X-Y


def test_noise_free_homogeneous_strain_exact():
    names, xyz = simulate.face_targets(rng=np.random.default_rng(3), roughness=0.0)
    tris, _ex = strain.triangulate(xyz)
    d = (xyz - xyz.mean(0)) @ E.T
    w = np.linalg.eigvalsh(E[:2, :2])
    for r in strain.strain_field(xyz, d, np.eye(3 * len(xyz)) * 1e-8, tris):
        assert np.isclose(r["e1"], w[1], atol=1e-9) and np.isclose(r["e2"], w[0], atol=1e-9)
        area = np.linalg.det(np.eye(2) + E[:2, :2]) - 1
        assert np.isclose(r["area_strain"], area, atol=1e-9)


def test_strain_recovered_within_sigma():
    w = np.linalg.eigvalsh(E[:2, :2]) * 10
    z = []
    for seed in range(15):
        eps, tr = simulate.scenario(seed=seed, geometry_seed=0, days=(0, 10), strain=E,
                                    s_xy=0.3e-3, s_z=1e-3, scale_defined=True)
        al = alignment.align(eps[0], eps[1], transform="rigid")
        D = displacement.displacements(eps[0], al.epoch, al.stable, al.u)
        tris, _ = strain.triangulate(eps[0].xyz)
        for r in strain.strain_field(eps[0].xyz, D.d, D.C, tris):
            z.append([(r["e1"] - w[1]) / r["sigma_e1"], (r["e2"] - w[0]) / r["sigma_e2"],
                      (r["area_strain"] - (w[0] + w[1])) / r["sigma_area_strain"]])
    z = np.abs(np.array(z))
    assert np.mean(z < 2.0) > 0.9
    assert np.mean(z < 3.0) > 0.97


def test_slivers_excluded_and_line_strain():
    xyz = np.array([[0, 0, 0], [10, 0, 0], [5, 8, 0], [5, 0.2, 0]], float)
    tris, ex = strain.triangulate(xyz, min_angle_deg=15)
    assert ex and all("sliver" in r or "long" in r for _t, r in ex)
    r = strain.line_strain([0, 0, 0], [10, 0, 0], [0, 0, 0], [0.001, 0, 0],
                           np.eye(6) * 1e-6)
    assert np.isclose(r["line_strain"], 1e-4) and np.isclose(r["sigma_line_strain"],
                                                             np.sqrt(2e-6) / 10)
