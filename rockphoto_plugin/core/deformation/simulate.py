"""Synthetic survey epochs with known truth (tests and demo).

A planar rock face (X right, Y up, Z out of the face, seed convention) with a
grid of targets; per-target covariance with the seed's typical anisotropy
(depth worse than in-plane, Table 5.2.1); each epoch observed with
N(0, Q) noise, an estimated sigma0 drawn from chi^2(r)/r, and (free-network
datum) its own arbitrary frame x_epoch = s R x_true + t.  The reference
epoch (index 0) is in the true frame unless ``frame0_random``.

Motions (cumulative, per epoch index k with time t_k in days):
``block``: targets translated by ``block_velocity * t_k`` (m/day vector);
``topple``: rotation about a horizontal axis (along X) at the block's base
by ``topple_rate * t_k`` rad, top moving out of the face (+Z);
``moved_ref``: one (would-be reference) target shifted by a fixed vector
from epoch 1 on; ``strain``: homogeneous gradient E, d = E (x - centroid)*t_k.
"""
import datetime as _dt
import os

import numpy as np

from rockphoto_plugin.core.deformation.epochs import Epoch, write_epoch


def face_targets(n_cols=8, n_rows=5, width=30.0, height=20.0, roughness=0.3, rng=None):
    rng = np.random.default_rng(0) if rng is None else rng
    xs = np.linspace(0, width, n_cols)
    ys = np.linspace(0, height, n_rows)
    X, Y = np.meshgrid(xs, ys)
    xyz = np.column_stack([X.ravel(), Y.ravel(), np.zeros(X.size)])
    xyz[:, :2] += rng.uniform(-0.15, 0.15, (len(xyz), 2)) * width / n_cols
    xyz[:, 2] = rng.normal(0, roughness, len(xyz))
    names = ["T%02d" % (i + 1) for i in range(len(xyz))]
    return names, xyz


def target_covariances(n, s_xy=1.0e-3, s_z=3.0e-3, rng=None):
    """Random per-target 3x3 covariances, depth (Z) worse than in-plane."""
    rng = np.random.default_rng(1) if rng is None else rng
    cov = np.empty((n, 3, 3))
    for i in range(n):
        sd = np.array([s_xy, s_xy, s_z]) * rng.uniform(0.8, 1.25, 3)
        corr = np.eye(3)
        corr[0, 1] = corr[1, 0] = rng.uniform(-0.3, 0.3)
        corr[0, 2] = corr[2, 0] = rng.uniform(-0.3, 0.3)
        corr[1, 2] = corr[2, 1] = rng.uniform(-0.3, 0.3)
        cov[i] = corr * np.outer(sd, sd)
    return cov


def random_rotation(rng, max_angle=0.3):
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    return rotation_about(axis, rng.uniform(-max_angle, max_angle))


def rotation_about(axis, angle):
    """Rodrigues rotation matrix about a unit axis."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def observe(names, xyz_true, Q, rng, redundancy=400, random_frame=True,
            scale_defined=False, time=None, label="", sigma0_true=1.0):
    """One epoch: truth + N(0, sigma0_true^2 Q) noise, in an arbitrary frame."""
    L = np.linalg.cholesky(Q)
    noise = np.einsum("nij,nj->ni", L, rng.normal(size=xyz_true.shape)) * sigma0_true
    x = xyz_true + noise
    s0 = sigma0_true * np.sqrt(rng.chisquare(redundancy) / redundancy)
    C = s0 ** 2 * Q
    if random_frame:
        R = random_rotation(rng)
        s = 1.0 if scale_defined else float(rng.uniform(0.98, 1.02))
        t = rng.uniform(-100, 100, 3)
        x = s * x @ R.T + t
        C = s ** 2 * np.einsum("ij,njk,lk->nil", R, C, R)
    return Epoch(list(names), x, C, float(s0), int(redundancy),
                 "inner-points" if random_frame else "control",
                 bool(scale_defined or not random_frame), time, label)


def scenario(seed=0, days=(0, 30, 60), block=None, block_velocity=(0.0, -1e-4, 1e-4),
             topple=None, topple_rate=0.0, topple_base=None, moved_ref=None,
             moved_ref_shift=(0.0, 0.0, 0.0), strain=None, n_cols=8, n_rows=5,
             s_xy=1.0e-3, s_z=3.0e-3, redundancy=400, scale_defined=False,
             frame0_random=False, start=_dt.datetime(2024, 4, 1), geometry_seed=None):
    """Epochs and truth.  Returns (epochs, truth) where truth has ``targets``,
    ``xyz0`` (true positions, reference frame) and ``disp`` (list of (n,3)
    true displacements per epoch, reference frame)."""
    rng = np.random.default_rng(seed)
    gs = seed if geometry_seed is None else geometry_seed
    names, xyz0 = face_targets(n_cols, n_rows, rng=np.random.default_rng(1000 + gs))
    Q = target_covariances(len(names), s_xy, s_z, rng=np.random.default_rng(2000 + gs))
    idx = {t: i for i, t in enumerate(names)}
    block = list(block or [])
    topple = list(topple or [])
    c = xyz0.mean(axis=0)
    epochs, disp = [], []
    if topple:
        ti = [idx[t] for t in topple]
        base_y = xyz0[ti, 1].min() if topple_base is None else topple_base
    for k, day in enumerate(days):
        d = np.zeros_like(xyz0)
        for t in block:
            d[idx[t]] += np.asarray(block_velocity) * day
        if topple:
            ang = topple_rate * day
            # rotation about +X by +ang maps +Y towards +Z (top moves out of the face)
            R = rotation_about([1.0, 0, 0], ang)
            piv = np.array([0.0, base_y, xyz0[ti, 2].mean()])
            for i in ti:
                p = xyz0[i] - piv
                d[i] += R @ p - p
        if moved_ref and k > 0:
            d[idx[moved_ref]] += np.asarray(moved_ref_shift)
        if strain is not None:
            d += (xyz0 - c) @ np.asarray(strain).T * day
        ep = observe(names, xyz0 + d, Q, rng, redundancy,
                     random_frame=(k > 0 or frame0_random), scale_defined=scale_defined,
                     time=start + _dt.timedelta(days=float(day)),
                     label="epoch_%02d" % k)
        epochs.append(ep)
        disp.append(d)
    return epochs, {"targets": names, "xyz0": xyz0, "disp": disp, "Q": Q}


def write_scenario(out_dir, epochs):
    """Write each epoch as an ``adjust`` output folder ``out_dir/epoch_KK``."""
    paths = []
    for k, ep in enumerate(epochs):
        p = os.path.join(str(out_dir), "epoch_%02d" % k)
        write_epoch(p, ep)
        paths.append(p)
    return paths


def map_transform(azimuth_deg=135.0, dip_deg=60.0, scale=1.0004,
                  origin=(-5200.0, -35100.0, 152.0)):
    """A true engine -> map (east, north, height) similarity for a face whose
    outward normal has the given azimuth and which dips ``dip_deg``: returns
    (s, R, t) with map = s R y + t."""
    a = np.radians(azimuth_deg)
    n = np.array([np.sin(a), np.cos(a), 0.0])            # horizontal outward normal
    up = np.array([0.0, 0.0, 1.0])
    x = np.cross(up, n)
    R_az = np.column_stack([x, up, n])                   # engine X, Y, Z -> map (vertical face)
    # tilt: the face leans back, its normal turns upward by 90 - dip
    R_tilt = rotation_about([1.0, 0, 0], -np.radians(90.0 - dip_deg))
    return float(scale), R_az @ R_tilt, np.asarray(origin, float)


def site_scenario(out_dir, seed=3, block=("T01", "T02", "T09", "T10"),
                  block_shift=(0.0, -0.010, 0.015), georef_targets=("T03", "T06", "T19",
                                                                   "T22", "T35", "T38",
                                                                   "T40"),
                  check_targets=("T12", "T28", "T33"), ts_sigma=0.002, days=(0, 30)):
    """Two dated epochs of a slope with a sliding block, written as adjust
    folders, their ``compare`` folder, and total-station files in a JGD2011
    plane CS written X = north, Y = east (``ts_georef.csv``,
    ``ts_check.csv``).  Returns a dict with the paths and the truth: map
    positions of the reference targets and the block's map displacement."""
    from rockphoto_plugin.core.deformation import analysis

    velocity = np.asarray(block_shift, float) / float(days[-1])
    epochs, truth = scenario(seed=seed, days=days, block=list(block),
                             block_velocity=tuple(velocity), n_cols=8, n_rows=5)
    paths = write_scenario(os.path.join(str(out_dir), "epochs"), epochs)
    # camera stations of the reference epoch (its frame is the true one)
    stations = np.array([[5.0, 10.0, 25.0], [15.0, 10.0, 28.0], [25.0, 10.0, 25.0]])
    with open(os.path.join(paths[0], "images.csv"), "w", encoding="utf-8") as fh:
        fh.write("image,X0,Y0,Z0,omega,phi,kappa\n")
        for k, c in enumerate(stations):
            fh.write("IMG_%03d,%.4f,%.4f,%.4f,0,0,0\n" % ((k + 1,) + tuple(c)))
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    eps = [read_epoch(p) for p in paths]
    res = analysis.compare(eps[0], eps[1:])
    cmp_dir = os.path.join(str(out_dir), "compare")
    analysis.write_outputs(cmp_dir, res)
    s, R, t = map_transform()
    names = truth["targets"]
    xyz_map = s * truth["xyz0"] @ R.T + t
    rng = np.random.default_rng(seed + 77)
    files = {}
    for kind, sel in (("georef", georef_targets), ("check", check_targets)):
        lines = ["target,X,Y,H"]
        for name in sel:
            e, n, h = xyz_map[names.index(name)] + rng.normal(0, ts_sigma, 3)
            lines.append("%s,%.4f,%.4f,%.4f" % (name, n, e, h))
        p = os.path.join(str(out_dir), "ts_%s.csv" % kind)
        with open(p, "w", encoding="utf-8") as fh:
            fh.write("\n".join(lines) + "\n")
        files[kind] = p
    disp_map = [s * d @ R.T for d in truth["disp"]]
    return {"epochs": paths, "compare": cmp_dir, "ts_georef": files["georef"],
            "ts_check": files["check"], "targets": names, "xyz_map": xyz_map,
            "disp_map": disp_map[-1], "block": list(block), "transform": (s, R, t),
            "crs": "EPSG:6677", "truth": truth, "result": res,
            "stations_map": s * stations @ R.T + t}
