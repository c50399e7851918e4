"""The site workflow behind the dock (issue 9): photos into an epoch with
their cameras from EXIF, detection of an epoch's targets (clicked and edited
ones kept, a cancel writes nothing), control and scale bars imported."""

import pytest

from rockphoto_plugin.app.jobs import Cancelled
from rockphoto_plugin.app.site_store import Epoch, Observation, SiteError, create_site, open_site
from rockphoto_plugin.app.site_workflow import (DetectEpochRequest, add_photos, detect_epoch,
                                                import_bar_library, import_control,
                                                import_scalebars)
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera
from rockphoto_plugin.core.errors import InputError

from exif_jpeg import exif_jpeg
from job_feedback import Feedback

EPOCH = "2026-10"
CAMERA = Camera("sim", 400, 300, 0.02, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])


def _render(path, eye, seed):
    return R.write_panel_photo(path, CAMERA, eye, 4, 3, seed)


def _truncated(path, src):
    data = open(src, "rb").read()
    with open(path, "wb") as fh:
        fh.write(data[:len(data) // 2])
    return str(path)


@pytest.fixture
def site(tmp_path):
    s = create_site(tmp_path / "現場.gpkg", "panel")
    s.add_epoch(Epoch(EPOCH, "2026-10-01"))
    yield s
    s.close()


@pytest.fixture
def photos(tmp_path):
    truths = {}
    for k, eye in enumerate([(0.1, 0.05, 1.0), (-0.12, 0.0, 1.05), (0.0, -0.1, 1.0)]):
        path = tmp_path / ("p%d.jpg" % k)
        truths[str(path)] = _render(path, eye, k)
    return truths


def test_exif_cameras_are_proposed_once_per_body_and_focal_length(site, tmp_path):
    tags = dict(Make="NIKON CORPORATION", Model="NIKON D800", FocalLength=24.0)
    a = exif_jpeg(tmp_path / "a.jpg", 64, 48, **tags)
    b = exif_jpeg(tmp_path / "b.jpg", 64, 48, **tags)
    c = exif_jpeg(tmp_path / "c.jpg", 64, 48, **dict(tags, FocalLength=50.0))
    out = add_photos(site, EPOCH, [a, b])
    assert out.added == ["a", "b"] and out.new_cameras == ["NIKON D800 24mm"]
    assert set(out.camera_of.values()) == {"NIKON D800 24mm"}
    cam = site.cameras()[0]
    assert cam.params[0] == 24.0 and cam.pixel_size_mm == pytest.approx(35.9 / 64)
    assert site.camera_details()[cam.name]["model"] == "NIKON D800"
    # a second import finds the stored camera; another focal length is another camera
    out = add_photos(site, "2026-10", [c])
    assert out.new_cameras == ["NIKON D800 50mm"]
    site.put_camera(Camera("renamed", 64, 48, 0.56, [24.1] + [0] * 9), "NIKON CORPORATION",
                    "NIKON D800", "24mm")
    d = exif_jpeg(tmp_path / "d.jpg", 64, 48, **tags)
    assert add_photos(site, EPOCH, [d]).camera_of["d"] in ("NIKON D800 24mm", "renamed")
    p = site.photos(EPOCH)[0]
    assert p.exif["Model"] == "NIKON D800" and p.exif["width_px"] == 64


def test_bad_photos_are_named_and_the_rest_go_on(site, photos, tmp_path):
    site.put_camera(CAMERA)
    good = list(photos)
    bad = _truncated(tmp_path / "切れた.jpg", good[0])
    out = add_photos(site, EPOCH, [good[0], bad, str(tmp_path / "missing.jpg"), good[1]])
    assert out.added == ["p0", "p1"] and out.camera_of == {"p0": "sim", "p1": "sim"}
    assert len(out.warnings) == 2
    assert "切れた.jpg" in out.warnings[0] and "truncated" in out.warnings[0]
    assert "missing.jpg" in out.warnings[1]
    # the same name again is refused; without a camera of that size, no camera is guessed
    out = add_photos(site, EPOCH, [good[0]])
    assert out.added == [] and "already" in out.warnings[0]
    e = exif_jpeg(tmp_path / "noexif.jpg", 64, 48)
    out = add_photos(site, EPOCH, [e])
    assert out.added == [] and "no camera" in out.warnings[0]
    with pytest.raises(SiteError, match="camera 'nope'"):
        add_photos(site, EPOCH, [e], camera="nope")
    assert add_photos(site, EPOCH, [e], camera="sim").added == ["noexif"]
    with pytest.raises(Cancelled):
        add_photos(site, EPOCH, [good[2]], feedback=Feedback(cancel_after=1))
    assert [p.name for p in site.photos(EPOCH)] == ["noexif", "p0", "p1"]


def test_detect_replaces_detected_keeps_clicked_and_cancel_writes_nothing(site, photos,
                                                                          tmp_path):
    site.put_camera(CAMERA)
    paths = list(photos)
    bad = _truncated(tmp_path / "bad.jpg", paths[0])
    add_photos(site, EPOCH, paths)
    with site.transaction():        # a photo that went bad after it was added
        site._db.execute("UPDATE rockphoto_photos SET path = ? WHERE name = 'p2'", (bad,))
    truth = photos[paths[0]]
    t5 = truth["T005"]
    site.set_observation(Observation(EPOCH, "p0", "T005", t5["col_area_px"] + 0.3,
                                     t5["row_area_px"], 0.05, "clicked"))
    site.set_observation(Observation(EPOCH, "p0", "old", 5.0, 5.0, 0.5, "detected"))
    req = DetectEpochRequest(site.path, EPOCH, codes=())
    with pytest.raises(Cancelled):
        detect_epoch(req, Feedback(cancel_after=2))
    assert len(site.observations(EPOCH)) == 2
    fb = Feedback()
    out = detect_epoch(req, fb)
    assert fb.steps[-1] == (1.0, "done")
    assert out.failed == ["p2"] and "bad.jpg" in out.warnings[0]
    assert out.counts == {"p0": 11, "p1": 12} and out.kept == {"p0": 1, "p1": 0}
    with open_site(site.path) as s:
        obs = {o.target: o for o in s.observations(EPOCH, "p0")}
    assert "old" not in obs and obs["T005"].source == "clicked"
    det = [o for o in obs.values() if o.source == "detected"]
    assert len(det) == 11 and min(o.sigma_px for o in det) >= 0.01
    assert all(o.extra["diameter_px"] > 5 for o in det)
    # a second run replaces the detections (same count), the clicked one stays
    detect_epoch(DetectEpochRequest(site.path, EPOCH, photos=["p0"], codes=()))
    assert len(site.observations(EPOCH, "p0")) == 12
    with pytest.raises(SiteError, match="no photo zz"):
        detect_epoch(DetectEpochRequest(site.path, EPOCH, photos=["zz"]))
    with pytest.raises(InputError, match="code family"):
        detect_epoch(DetectEpochRequest(site.path, EPOCH, codes=("ring99",)))


def test_control_bars_and_bar_library_are_imported(site, tmp_path):
    ctrl = tmp_path / "基準点.csv"
    ctrl.write_text("target,X,Y,Z,sX,sY,sZ\nT1,0,0,0,0,0,0\nT2,1,0,0,0.001,0.001,0.001\n",
                    encoding="utf-8")
    assert import_control(site, str(ctrl)) == 2
    assert [c.target for c in site.control()] == ["T1", "T2"]
    bars = tmp_path / "bars.csv"
    bars.write_text("from,to,length_m,sigma_m\nT1,T2,1.0,0.0001\n", encoding="utf-8")
    assert import_scalebars(site, str(bars)) == 1
    assert import_scalebars(site, str(bars)) == 0          # not twice
    lib = tmp_path / "lib.csv"
    lib.write_text("bar,from_id,to_id,length_m,sigma_m\nB1,ring12_3,ring12_4,1.2,0.001\n",
                   encoding="utf-8")
    assert import_bar_library(site, str(lib)) == 1
    assert [(b.name, b.start) for b in site.scalebars()] == [("", "T1"), ("B1", "ring12_3")]
    bad = tmp_path / "bad.csv"
    bad.write_text("target,X,Y,Z\nT3,0,abc,0\n", encoding="utf-8")
    with pytest.raises(InputError, match="bad.csv:2: field 'y'"):
        import_control(site, str(bad))
    assert len(site.control()) == 2
