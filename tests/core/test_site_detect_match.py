"""The desktop's detect job on a site names the uncoded targets across the
photos, as the pipeline does (issue 9): the rendered two-station survey goes
from photos in a site to an adjustment of all its targets, with no files."""
import csv
import os

import numpy as np
import pytest

from rockphoto_plugin import demo
from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.site_store import Bar, Epoch, Photo, create_site, open_site
from rockphoto_plugin.app.site_workflow import DetectEpochRequest, detect_epoch
from rockphoto_plugin.core.project_files import read_cameras


@pytest.fixture(scope="module")
def survey(tmp_path_factory):
    folder = tmp_path_factory.mktemp("survey")
    s = demo.render_slope_set(str(folder))
    path = str(folder / "site.gpkg")
    with create_site(path, "slope") as site:
        cam = read_cameras(s["cameras"])[0]
        site.put_camera(cam)
        site.add_epoch(Epoch("2026-10"))
        with open(s["images"], newline="") as fh:
            for r in csv.DictReader(fh):
                site.add_photo(Photo("2026-10", r["image"], cam.name,
                                     os.path.join(folder, r["path"])))
        a, b, length = s["bar"]
        site.add_scalebar(Bar(a, b, length, 0.0002))
    return s, path


def test_detect_matches_uncoded_targets_and_adjusts(survey):
    s, path = survey
    res = detect_epoch(DetectEpochRequest(path, "2026-10"))
    assert res.matching["tracks"] >= 45, res.matching
    with open_site(path) as site:
        obs = site.observations("2026-10")
    rays = {}
    for o in obs:
        rays.setdefault(o.target, set()).add(o.photo)
    uncoded = [t for t in rays if not t.startswith("ring12_")]
    assert len(uncoded) >= 45 and all(len(rays[t]) >= 2 for t in uncoded)
    out = adjust_epoch(AdjustEpochRequest(path, "2026-10"))
    assert out.summary["converged"] and len(out.summary["datum_points"]) >= 55
    assert 0.7 < out.summary["sigma0"] < 1.4


def test_detect_without_matching_keeps_provisional_ids(survey):
    _, path = survey
    detect_epoch(DetectEpochRequest(path, "2026-10", photos=["IMG_01", "IMG_02"], match=False))
    with open_site(path) as site:
        names = {o.target for o in site.observations("2026-10", "IMG_01")}
    assert any(n.startswith("u_IMG_01_") for n in names)
    assert np.sum([n.startswith("ring12_") for n in names]) >= 6
