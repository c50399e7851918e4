"""Misread codes that pass the decoder's checks, caught after orientation
(core/targets/coded_check.py through the pipeline's identify step), on the
rendered two-station slope survey of the demo."""
import pytest

from rockphoto_plugin import demo
from rockphoto_plugin.core.pipeline import detect_all, identify
from rockphoto_plugin.core.project_files import read_cameras


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    s = demo.render_slope_set(str(tmp_path_factory.mktemp("slope")))
    cams = read_cameras(s["cameras"])
    names, cam_idx, rows, _, _ = detect_all(s["images"], cams)
    clean = identify(names, cam_idx, cams, rows)
    return names, cam_idx, cams, rows, clean


def _most_seen(rows):
    seen = {}
    for r in rows:
        if r[6] != "uncoded":
            seen.setdefault(r[1], []).append(r[0])
    return max(seen, key=lambda t: len(seen[t])), seen


def _rename(rows, target, images, new):
    return [(r[0], new) + tuple(r[2:]) if r[1] == target and r[0] in images else r
            for r in rows]


def test_clean_survey_has_nothing_to_report(survey):
    *_, clean = survey
    check = clean[1]["coded_check"]
    assert check["inconsistent_rays"] == [] and check["duplicates"] == []


@pytest.mark.parametrize("photos", ["both stations", "one station"])
def test_misread_duplicate_is_merged_back(survey, photos):
    """One target read as a code that is not in the scene in 5 of its 10
    photos: those rays make a point of their own on the target (a
    duplicate); it is named, dropped and its observations go back to the
    target, so the observations — hence coordinates and sigmas — equal the
    clean run's.  With the 5 photos of one station each id's own point is
    poor (rays of one station); the rays of both ids still meet in one."""
    names, cam_idx, cams, rows, clean = survey
    target, seen = _most_seen(rows)
    five = seen[target][::2] if photos == "both stations" else seen[target][:5]
    bad = _rename(rows, target, set(five), "ring12_99")
    obs, stats, _, warnings = identify(names, cam_idx, cams, bad)
    dup = stats["coded_check"]["duplicates"]
    assert [(d["kept"], d["dropped"], d["rays_dropped"], d["observations_now"])
            for d in dup] == [(target, "ring12_99", 5, [target])]
    if photos == "both stations":
        assert dup[0]["distance_m"] < 0.01              # the point on the target
    assert any("ring12_99" in w for w in warnings)
    assert sorted(obs) == sorted(clean[0])


def test_wrong_existing_code_is_given_back(survey):
    """In one photo a target is read as another coded target seen in the
    same photo: that ray disagrees with the other target's rays by the
    distance between them and goes back to the target it images."""
    names, cam_idx, cams, rows, clean = survey
    target, seen = _most_seen(rows)
    image = seen[target][3]
    other = sorted(t for t in seen if t != target and image in seen[t])[0]
    bad = _rename(rows, target, {image}, other)
    obs, stats, _, _ = identify(names, cam_idx, cams, bad)
    rays = stats["coded_check"]["inconsistent_rays"]
    assert [(r["image"], r["read_as"], r["now"]) for r in rays] == [(image, other, target)]
    assert rays[0]["residual_px"] > 10 * rays[0]["tol_px"]
    assert stats["coded_check"]["duplicates"] == []
    assert sorted(obs) == sorted(clean[0])


def test_two_misreads_of_one_target(survey):
    names, cam_idx, cams, rows, clean = survey
    target, seen = _most_seen(rows)
    bad = _rename(_rename(rows, target, set(seen[target][0:6:2]), "ring12_98"), target,
                  set(seen[target][5:9:2]), "ring12_99")
    obs, stats, _, _ = identify(names, cam_idx, cams, bad)
    assert sorted(d["dropped"] for d in stats["coded_check"]["duplicates"]) == \
        ["ring12_98", "ring12_99"]
    assert sorted(obs) == sorted(clean[0])
