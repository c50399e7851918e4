"""Perspective eccentricity of circular targets: the disc fit from imaged
ellipses and the predicted offset, against exact projections of discs."""
import math

import numpy as np

from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.targets import eccentricity as E


def _discs(n=12, seed=0):
    """Discs of radius 5 cm on a 2 m panel at 0.8–1.2 m depth, normals up to
    40° off the panel normal."""
    rng = np.random.default_rng(seed)
    centres = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-0.7, 0.7, n),
                               rng.uniform(-0.2, 0.2, n)])
    normals = np.column_stack([rng.uniform(-0.6, 0.6, n), rng.uniform(-0.6, 0.6, n),
                               np.ones(n)])
    return centres, normals / np.linalg.norm(normals, axis=1, keepdims=True), 0.05


def _views():
    return [R.look_at((x, y, 3.0), (0, 0, 0), roll=roll)
            for x, y, roll in ((-1.5, 0.3, 0), (1.5, -0.2, 0), (0, 1.2, math.pi / 2),
                               (0.2, -1.0, -math.pi / 2))]


def _observations(camera, centres, normals, radius, views):
    """Per observation: image, target, exact shape matrix of the imaged disc
    (conic through its projected rim) and the exact eccentricity (polygon
    centroid of the projected rim minus the projection of the centre)."""
    rows = []
    for i, eo in enumerate(views):
        for t, (c, n) in enumerate(zip(centres, normals)):
            tgt = R.Target("t", c, n, radius)
            cc, rr, _ = R.project_pixels(camera, eo, c)
            ca, ra = R._dot_centroid(tgt, camera, eo)
            e1, e2 = R._plane_basis(tgt.normal)
            a = np.linspace(0, 2 * np.pi, 64, endpoint=False)
            rim = c + radius * (np.cos(a)[:, None] * e1 + np.sin(a)[:, None] * e2)
            x, y, _ = R.project_pixels(camera, eo, rim)
            ev, evec = np.linalg.eigh(np.cov(np.stack([x, y])) * 2)   # semi-axes² of a rim
            angle = math.atan2(evec[1, 1], evec[0, 1])
            shape = E.shape_matrix(np.array([2 * math.sqrt(ev[1])]),
                                   np.array([2 * math.sqrt(ev[0])]), np.array([angle]))[0]
            rows.append((i, t, shape, (ca - cc[0], ra - rr[0])))
    return rows


def _arrays(camera, views, centres, rows):
    oi = np.array([r[0] for r in rows])
    ot = np.array([r[1] for r in rows])
    return (np.array([camera.params]), np.array(views, float), oi, ot,
            np.zeros(len(views), int), np.array([r[2] for r in rows]),
            np.array([r[3] for r in rows]))


def test_offsets_of_a_known_disc_are_exact(camera):
    centres, normals, radius = _discs()
    views = _views()
    rows = _observations(camera, centres, normals, radius, views)
    interior, eo, oi, ot, img_cam, _, truth = _arrays(camera, views, centres, rows)
    got = E.offsets([camera], interior, img_cam[oi], eo[oi], centres[ot], normals[ot],
                    np.full(len(ot), radius))
    assert np.sqrt(np.mean(truth ** 2)) > 0.01               # 0.01–0.1 px at this scale
    assert np.abs(got - truth).max() < 2e-4


def test_discs_from_imaged_ellipses(camera):
    centres, normals, radius = _discs(seed=1)
    views = _views()
    rows = _observations(camera, centres, normals, radius, views)
    interior, eo, oi, ot, img_cam, shapes, truth = _arrays(camera, views, centres, rows)
    ecc, n_est, r_est = E.eccentricities([camera], interior, eo, centres, oi, ot, img_cam,
                                         shapes)
    angle = np.degrees(np.arccos(np.clip(np.abs(np.sum(n_est * normals, axis=1)), 0, 1)))
    assert angle.max() < 1.0, angle
    assert np.abs(r_est / radius - 1).max() < 0.01
    # the offset grows with R², so the radius's 1 % gives ≤ 3 % of it
    assert np.all(np.abs(ecc - truth) < 0.03 * np.abs(truth).max(1, keepdims=True) + 2e-4)
    # the normal faces the cameras
    assert np.all(np.sum(n_est * (eo[:, :3].mean(0) - centres), axis=1) > 0)


def test_too_few_photos_or_no_disc_left_uncorrected(camera):
    centres, normals, radius = _discs(seed=2)
    views = _views()
    rows = _observations(camera, centres, normals, radius, views)
    interior, eo, oi, ot, img_cam, shapes, _ = _arrays(camera, views, centres, rows)
    keep = ~((ot == 0) & (oi >= 2))                           # target 0 in two photos only
    shapes = shapes.copy()
    rng = np.random.default_rng(0)
    bad = ot == 1                                             # target 1: shapes of no disc
    shapes[bad] = E.shape_matrix(rng.uniform(5, 30, bad.sum()), rng.uniform(5, 30, bad.sum()),
                                 rng.uniform(0, np.pi, bad.sum()))
    ecc, n_est, r_est = E.eccentricities([camera], interior, eo, centres, oi[keep], ot[keep],
                                         img_cam, shapes[keep])
    assert np.isnan(r_est[0]) and np.isnan(r_est[1])
    assert np.all(np.isnan(ecc[ot[keep] <= 1]))
    assert np.all(np.isfinite(ecc[ot[keep] > 1]))
