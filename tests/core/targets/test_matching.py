"""Correspondence of uncoded targets from the coded targets' orientation
(synthetic image coordinates of the rendered slope design: fast, exact truth)."""
import numpy as np
import pytest

from rockphoto_plugin import demo
from rockphoto_plugin.core.camera_model import Camera
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.core.targets.matching import _project, match_uncoded, orient_from_coded


def _views(noise=0.02, seed=0, n_coded=12):
    """Coded observations, uncoded detections per photo and their truth names."""
    scene, cam, poses = demo.slope_design(n_coded=n_coded)
    nominal = Camera(cam.name, cam.width_px, cam.height_px, cam.pixel_size_mm, [20.0] + [0] * 9)
    rng = np.random.default_rng(seed)
    pts = np.array([t.centre for t in scene.targets])
    nrm = np.array([t.normal for t in scene.targets])
    coded, dets, names = [], [], []
    for k, eo in enumerate(poses):
        px, front = _project(cam, cam.params, eo, pts)
        px = px + rng.normal(0, noise, px.shape)
        vis = (front & (np.sum((eo[:3] - pts) * nrm, 1) > 0) & (px[:, 0] > 20)
               & (px[:, 1] > 20) & (px[:, 0] < cam.width_px - 20) & (px[:, 1] < cam.height_px - 20))
        d, n = [], []
        for i in np.flatnonzero(vis):
            t = scene.targets[i]
            if t.kind == "uncoded":
                d.append(px[i])
                n.append(t.name)
            else:
                coded.append((k, t.name, px[i, 0], px[i, 1]))
        dets.append(np.array(d).reshape(-1, 2))
        names.append(n)
    return dict(scene=scene, cam=cam, nominal=nominal, poses=poses, coded=coded, dets=dets,
                names=names, image_names=["P%02d" % k for k in range(len(poses))],
                image_camera=np.zeros(len(poses), int))


def _orient(v):
    return orient_from_coded([v["nominal"]], v["image_names"], v["image_camera"], v["coded"])


def _score(res, names):
    """(wrong tracks, truth names matched, truth names seen in ≥ 2 photos)."""
    wrong, good = 0, set()
    for _, _, mem in res.tracks:
        truth = {names[k][d] if d < len(names[k]) else None for k, d in mem}
        if len(truth) == 1 and None not in truth:
            good.add(truth.pop())
        else:
            wrong += 1
    seen = {}
    for n in names:
        for t in n:
            seen[t] = seen.get(t, 0) + 1
    return wrong, good, {t for t, c in seen.items() if c >= 2}


@pytest.fixture(scope="module")
def views():
    v = _views()
    v["orientation"] = _orient(v)
    return v


def test_orientation_from_coded_targets(views):
    ori = views["orientation"]
    assert ori.oriented().all()
    assert len(ori.points) == 12
    assert ori.rms_px < 0.1


def test_matching_precision_and_recall(views):
    res = match_uncoded([views["nominal"]], views["image_camera"], views["orientation"],
                        views["dets"])
    wrong, good, seen2 = _score(res, views["names"])
    assert wrong == 0
    assert len(good & seen2) >= 0.95 * len(seen2)
    assert res.stats["ambiguous_points"] == 0
    # every track is confirmed by at least three rays from two stations
    assert min(len(m) for _, _, m in res.tracks) >= 3
    # each detection is used once
    used = [d for _, _, m in res.tracks for d in m]
    assert len(used) == len(set(used)) == res.stats["matched_detections"]


def test_two_detections_within_tolerance_flag_the_ray(views):
    dets = [d.copy() for d in views["dets"]]
    names = [list(n) for n in views["names"]]
    k, i = 3, 5
    dets[k] = np.vstack([dets[k], dets[k][i] + [0.4, -0.3]])   # a second blob 0.5 px away
    names[k].append("spurious")
    res = match_uncoded([views["nominal"]], views["image_camera"], views["orientation"], dets)
    wrong, good, _ = _score(res, names)
    assert wrong == 0
    rays = [f for f in res.flagged if f["kind"] == "ray"]
    assert len(rays) == 1 and rays[0]["image"] == k
    track = [m for n, _, m in res.tracks if n == rays[0]["target"]][0]
    assert all(kk != k for kk, _ in track)          # neither blob of photo k was guessed
    assert views["names"][k][i] in good              # the point itself is still matched


def test_ghost_on_the_epipolar_ray_is_flagged_not_guessed(views):
    """A second point on the rays of station 1 (same detections there) imaged
    by station 2: two points fit equally well, both are left out."""
    v = views
    dets = [d.copy() for d in v["dets"]]
    names = [list(n) for n in v["names"]]
    scene = v["scene"]
    target = [t for t in scene.targets if t.kind == "uncoded"][10]
    c1 = v["poses"][0][:3]
    ghost = c1 + 0.9 * (target.centre - c1)          # 2.5 m in front of the face
    for k, eo in enumerate(v["poses"]):
        if np.linalg.norm(eo[:3] - c1) < 1:
            continue
        px, _ = _project(v["cam"], v["cam"].params, eo, ghost[None])
        dets[k] = np.vstack([dets[k], px + np.random.default_rng(k).normal(0, 0.02, 2)])
        names[k].append("ghost")
    res = match_uncoded([v["nominal"]], v["image_camera"], v["orientation"], dets)
    wrong, good, _ = _score(res, names)
    assert wrong == 0
    assert res.stats["ambiguous_points"] >= 1
    assert target.name not in good
    flagged = [f for f in res.flagged if f["kind"] == "point"]
    ghost_dets = {(k, len(dets[k]) - 1) for k in range(len(dets)) if names[k][-1] == "ghost"}
    assert any(ghost_dets & set(map(tuple, f["members"] + f["rival"])) for f in flagged)
    assert not any(d in ghost_dets for _, _, m in res.tracks for d in m)


def test_too_few_coded_targets():
    v = _views(n_coded=4)
    with pytest.raises(AdjustmentError, match="coded target"):
        _orient(v)
