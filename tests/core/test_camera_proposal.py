"""Cameras proposed for a set of photos (issue 16.10): bodies told apart by
their serial numbers (EXIF BodySerialNumber, a Nikon maker note), else one
camera per photo series or folder, said in one line; photos whose EXIF has
only UniqueCameraModel (no focal length, no serial: the real set of 39
photos from two Nikon D5600 bodies) ask for the lens's focal length in one
line, and take it when given."""
import csv

import pytest

from exif_jpeg import exif_jpeg, nikon_maker_note
from rockphoto_plugin import cli
from rockphoto_plugin.app.site_store import Epoch, create_site
from rockphoto_plugin.app.site_workflow import add_photos
from rockphoto_plugin.core.photos import body_serial, read_exif

EPOCH = "2026-10"
BODY = dict(UniqueCameraModel="Nikon D5600")


@pytest.fixture
def site(tmp_path):
    s = create_site(tmp_path / "site.gpkg", "d5600")
    s.add_epoch(Epoch(EPOCH, "2026-10-01"))
    yield s
    s.close()


def _photos(folder, names, **tags):
    folder.mkdir(parents=True, exist_ok=True)
    return [exif_jpeg(folder / ("%s.jpg" % n), 60, 40, **tags) for n in names]


def test_serial_numbers_read_from_exif_and_nikon_maker_note(tmp_path):
    a = exif_jpeg(tmp_path / "a.jpg", 60, 40, BodySerialNumber="6012345", **BODY)
    b = exif_jpeg(tmp_path / "b.jpg", 60, 40, MakerNote=nikon_maker_note("6054321"), **BODY)
    c = exif_jpeg(tmp_path / "c.jpg", 60, 40, BodySerialNumber="0000000", **BODY)
    assert body_serial(read_exif(a)) == "6012345"
    assert body_serial(read_exif(b)) == "6054321"
    assert body_serial(read_exif(c)) is None                 # a placeholder, not a serial


def test_one_camera_per_body_serial_number(site, tmp_path):
    tags = dict(BODY, FocalLength=18.0)
    paths = (_photos(tmp_path / "all", ["DSC_0001", "DSC_0002"], BodySerialNumber="6012345",
                     **tags)
             + _photos(tmp_path / "all", ["DSC_0003", "DSC_0004"],
                       MakerNote=nikon_maker_note("6054321"), **tags))
    out = add_photos(site, EPOCH, paths)
    assert sorted(out.new_cameras) == ["Nikon D5600 #6012345 18mm", "Nikon D5600 #6054321 18mm"]
    assert out.camera_of["DSC_0001"] == out.camera_of["DSC_0002"] != out.camera_of["DSC_0003"]
    assert out.notes == [] and out.warnings == []
    details = site.camera_details()
    assert {d["serial"] for d in details.values()} == {"6012345", "6054321"}
    cam = site.cameras()[0]
    assert cam.params[0] == 18.0 and cam.pixel_size_mm == pytest.approx(23.5 / 60)
    # the next epoch's photos of the same body find its camera by the serial
    site.add_epoch(Epoch("2026-11", "2026-11-01"))
    again = add_photos(site, "2026-11", _photos(tmp_path / "nov", ["DSC_0100"],
                                                BodySerialNumber="6054321", **tags))
    assert again.new_cameras == [] and again.camera_of["DSC_0100"] == "Nikon D5600 #6054321 18mm"


def test_without_serial_numbers_one_camera_per_folder_and_it_is_said(site, tmp_path):
    tags = dict(BODY, FocalLength=18.0)
    site.add_epoch(Epoch("2026-11", "2026-11-01"))
    b = _photos(tmp_path / "card_B2", ["DSC_0501", "DSC_0502"], **tags)
    a = _photos(tmp_path / "card_A2", ["DSC_0101", "DSC_0102", "DSC_0103"], **tags)
    out = add_photos(site, "2026-11", a + b)
    assert sorted(out.new_cameras) == ["Nikon D5600 (card_A2) 18mm", "Nikon D5600 (card_B2) 18mm"]
    assert out.camera_of["DSC_0101"] == "Nikon D5600 (card_A2) 18mm"
    assert out.camera_of["DSC_0502"] == "Nikon D5600 (card_B2) 18mm"
    assert len(out.notes) == 1 and out.warnings == []
    note = out.notes[0]
    assert "no body serial number" in note and "one camera is proposed per photo series" in note
    assert "card_A2: 3 photo(s)" in note and "card_B2: 2 photo(s)" in note


def test_one_folder_one_series_one_camera(site, tmp_path):
    paths = _photos(tmp_path / "one", ["DSC_0001", "DSC_0002", "DSC_0003"], FocalLength=18.0,
                    **BODY)
    out = add_photos(site, EPOCH, paths)
    assert out.new_cameras == ["Nikon D5600 18mm"] and out.notes == []


def test_only_unique_camera_model_asks_for_the_focal_length_in_one_line(site, tmp_path):
    paths = (_photos(tmp_path / "body1", ["DSC_%04d" % k for k in range(1, 21)], **BODY)
             + _photos(tmp_path / "body2", ["DSC_%04d" % k for k in range(101, 120)], **BODY))
    out = add_photos(site, EPOCH, paths)
    assert out.added == [] and out.new_cameras == []
    assert out.need_focal == paths
    assert len(out.warnings) == 1, out.warnings
    assert out.warnings[0] == ("39 photo(s) of camera 'Nikon D5600' (DSC_0001…) have no focal "
                               "length in their EXIF: enter the focal length of the lens (mm)")
    assert out.warnings[0].template.startswith("{n} photo(s) of camera")
    # given the focal length: one camera per folder (no serial numbers), said
    out = add_photos(site, EPOCH, out.need_focal, focal_mm=18.0)
    assert len(out.added) == 39 and out.warnings == [] and out.need_focal == []
    assert sorted(out.new_cameras) == ["Nikon D5600 (body1) 18mm", "Nikon D5600 (body2) 18mm"]
    assert "body1: 20 photo(s), body2: 19 photo(s)" in out.notes[0]
    cams = {c.name: c for c in site.cameras()}
    assert cams["Nikon D5600 (body1) 18mm"].params[0] == 18.0
    assert cams["Nikon D5600 (body2) 18mm"].pixel_size_mm == pytest.approx(23.5 / 60)


def test_camera_command_by_folder_and_focal_length(tmp_path, capsys):
    paths = (_photos(tmp_path / "body1", ["DSC_0001", "DSC_0002"], **BODY)
             + _photos(tmp_path / "body2", ["DSC_0101"], **BODY))
    images = tmp_path / "images.csv"
    images.write_text("image,path\n" + "".join("%s,%s\n" % (p.split("/")[-1][:-4],
                                                               "/".join(p.split("/")[-2:]))
                                               for p in paths), encoding="utf-8")
    out = tmp_path / "cameras.csv"
    assert cli.main(["camera", "--images", str(images), "--out", str(out)]) == 1
    err = capsys.readouterr().err
    focal = [line for line in err.splitlines() if "focal length" in line]
    assert len(focal) == 1 and "3 photo(s) of camera 'Nikon D5600'" in focal[0]
    assert cli.main(["camera", "--images", str(images), "--focal-mm", "18", "--out", str(out),
                     "--images-out", str(tmp_path / "of.csv")]) == 0
    err = capsys.readouterr().err
    assert "one camera is proposed per photo series (body1: 2 photo(s), body2: 1 photo(s))" \
        in err
    with open(out, newline="", encoding="utf-8") as fh:
        rows = {r["camera"]: r for r in csv.DictReader(fh)}
    assert set(rows) == {"Nikon D5600 (body1) 18mm", "Nikon D5600 (body2) 18mm"}
    assert float(rows["Nikon D5600 (body1) 18mm"]["c_mm"]) == 18.0
    assert cli.main(["camera", "--images", str(images), "--focal-mm", "-3", "--out",
                     str(out)]) == 2
    assert "--focal-mm" in capsys.readouterr().err


def test_two_file_name_series_in_one_folder(site, tmp_path):
    paths = (_photos(tmp_path / "f", ["DSC_0001", "DSC_0002"], FocalLength=18.0, **BODY)
             + _photos(tmp_path / "f", ["DSCN0007"], FocalLength=18.0, **BODY))
    out = add_photos(site, EPOCH, paths)
    assert out.camera_of == {"DSC_0001": "Nikon D5600 (DSC_*) 18mm",
                             "DSC_0002": "Nikon D5600 (DSC_*) 18mm",
                             "DSCN0007": "Nikon D5600 (DSCN*) 18mm"}
    assert "DSCN*: 1 photo(s), DSC_*: 2 photo(s)" in out.notes[0]


def test_two_bodies_counting_the_same_file_names_keep_every_photo(site, tmp_path):
    """Two bodies both write DSC_0001…: the second card's photos were left
    out as "a photo named 'DSC_0001' already"; they are added under their
    folder's name, said once per photo, and adding the same files again
    leaves every one out (nothing doubled)."""
    tags = dict(BODY, FocalLength=18.0)
    a = _photos(tmp_path / "card_A", ["DSC_0001", "DSC_0002"], **tags)
    b = _photos(tmp_path / "card_B", ["DSC_0001", "DSC_0002", "DSC_0003"], **tags)
    out = add_photos(site, EPOCH, a + b)
    assert sorted(out.added) == ["DSC_0001", "DSC_0002", "DSC_0003", "card_B_DSC_0001",
                                 "card_B_DSC_0002"], out.warnings
    assert out.warnings == []
    renamed = [n for n in out.notes if n.template.startswith("{path}: named")]
    assert [n.values["name"] for n in renamed] == ["card_B_DSC_0001", "card_B_DSC_0002"]
    assert str(renamed[0]) == ("%s: named 'card_B_DSC_0001' (another photo of epoch '%s' has "
                               "the file name 'DSC_0001.jpg')" % (b[0], EPOCH))
    assert out.camera_of["card_B_DSC_0001"] == out.camera_of["DSC_0003"] != \
        out.camera_of["DSC_0001"]
    stored = {p.name: site.photo_path(p) for p in site.photos(EPOCH)}
    assert stored["card_B_DSC_0001"] == str(b[0]) and stored["DSC_0001"] == str(a[0])
    again = add_photos(site, EPOCH, a + b)
    assert again.added == [] and len(again.warnings) == 5
    assert len(site.photos(EPOCH)) == 5
