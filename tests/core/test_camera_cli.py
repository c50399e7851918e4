"""The camera proposal from EXIF (``cli camera``), on tiny JPEGs whose EXIF
the tests write byte by byte."""
import csv

import pytest

from exif_jpeg import exif_jpeg
from rockphoto_plugin import cli
from rockphoto_plugin.core.photos import load_camera_table, lookup_camera, propose_camera, \
    read_exif, read_photo
from rockphoto_plugin.core.project_files import read_cameras


def rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_exif_read_back(tmp_path):
    p = exif_jpeg(tmp_path / "a.jpg", Make="Canon", Model="Canon EOS 5D Mark II",
                  FocalLength=24.0, FocalPlaneXResolution=1600.0, FocalPlaneResolutionUnit=3)
    assert read_exif(p) == {"Make": "Canon", "Model": "Canon EOS 5D Mark II",
                            "FocalLength": 24.0, "FocalPlaneXResolution": 1600.0,
                            "FocalPlaneResolutionUnit": 3}
    prop = propose_camera(read_photo(p))
    assert prop["source"] == "exif focal-plane resolution" and prop["missing"] == []
    assert prop["pixel_size_mm"] == pytest.approx(10.0 / 1600.0)      # whole sensor is 64 px
    assert prop["camera"] == "Canon EOS 5D Mark II"


def test_unique_camera_model_finds_the_table(tmp_path):
    """A DNG/TIFF-style photo with only UniqueCameraModel: the pixel size comes
    from the camera table, the unknown focal length is said."""
    table = load_camera_table()
    assert lookup_camera(table, unique="Sony ILCE-7RM2") == (35.9, 24.0)
    assert lookup_camera(table, "NIKON CORPORATION", "NIKON D800") == (35.9, 24.0)
    assert lookup_camera(table, unique="Olympus C4040Z") == (7.2503, 5.43764)
    assert lookup_camera(table, unique="Acme X1") is None
    p = exif_jpeg(tmp_path / "u.jpg", width=72, height=48, UniqueCameraModel="Sony ILCE-7RM2")
    prop = propose_camera(read_photo(p))
    assert prop["source"] == "camera table"
    assert prop["pixel_size_mm"] == pytest.approx(35.9 / 72)
    assert prop["c_mm"] is None and "focal length unknown" in prop["missing"][0]


def test_camera_command(tmp_path, capsys):
    exif_jpeg(tmp_path / "a.jpg", Make="Canon", Model="Canon EOS 5D Mark II", FocalLength=24.0)
    exif_jpeg(tmp_path / "b.jpg", Make="Canon", Model="Canon EOS 5D Mark II", FocalLength=35.0)
    exif_jpeg(tmp_path / "c.jpg", Make="Canon", Model="Canon EOS 5D Mark II", FocalLength=24.0)
    images = tmp_path / "images.csv"
    images.write_text("image,path\nA,a.jpg\nB,b.jpg\nC,c.jpg\n")
    out = tmp_path / "cameras.csv"
    assert cli.main(["camera", "--images", str(images), "--out", str(out),
                     "--images-out", str(tmp_path / "images_cam.csv")]) == 0
    cams = rows(out)
    assert [(r["camera"], r["c_mm"], r["pixel_size_mm"], r["source"]) for r in cams] == [
        ("Canon EOS 5D Mark II 24mm", "24", "0.5625", "camera table"),
        ("Canon EOS 5D Mark II 35mm", "35", "0.5625", "camera table")]
    assert [c.name for c in read_cameras(str(out))] == [r["camera"] for r in cams]
    assert [(r["image"], r["camera"], r["path"]) for r in rows(tmp_path / "images_cam.csv")] == [
        ("A", "Canon EOS 5D Mark II 24mm", "a.jpg"), ("B", "Canon EOS 5D Mark II 35mm", "b.jpg"),
        ("C", "Canon EOS 5D Mark II 24mm", "c.jpg")]
    capsys.readouterr()


def test_camera_command_names_what_it_cannot_propose(tmp_path, capsys):
    exif_jpeg(tmp_path / "u.jpg", UniqueCameraModel="Sony ILCE-7RM2")
    exif_jpeg(tmp_path / "x.jpg", Make="Acme", Model="X1", FocalLength=5.0)
    exif_jpeg(tmp_path / "z.jpg", Make="Acme", Model="X1", FocalLength=6.0)
    images = tmp_path / "images.csv"
    images.write_text("image,camera,path\nU,sony,u.jpg\nX,acme,x.jpg\nZ,acme,z.jpg\n")
    out = tmp_path / "cameras.csv"
    assert cli.main(["camera", "--images", str(images), "--out", str(out)]) == 1
    err = capsys.readouterr().err.splitlines()
    assert err[0] == ("rockphoto: warning: photo 'U' (camera 'sony'): focal length unknown: no "
                      "FocalLength in the EXIF; enter c_mm (the lens's focal length) by hand")
    assert err[1].startswith("rockphoto: warning: photo 'X' (camera 'acme'): pixel size "
                             "unknown: no focal-plane resolution in the EXIF and camera "
                             "'Acme X1' is not in the camera table")
    assert err[2] == ("rockphoto: warning: photo 'Z' has c_mm 6.0 mm but photo 'X' of the same "
                      "camera 'acme' has 5.0 mm (a zoom or crop changed?): give it a camera of "
                      "its own")
    cams = {r["camera"]: r for r in rows(out)}
    assert cams["sony"]["c_mm"] == "" and cams["sony"]["pixel_size_mm"] != ""
    assert cams["acme"]["pixel_size_mm"] == "" and cams["acme"]["c_mm"] == "5"
    # the proposal is refused by the engine until the empty values are filled in
    assert cli.main(["adjust", "--cameras", str(out), "--images", str(images),
                     "--observations", str(images), "--out", str(tmp_path / "o")]) == 2
    assert capsys.readouterr().err.strip() == (
        "rockphoto: error: %s:2: field 'c_mm': value missing" % out)


def test_bad_camera_table(tmp_path, capsys):
    p = exif_jpeg(tmp_path / "a.jpg", Make="Acme", Model="X1", FocalLength=5.0)
    table = tmp_path / "table.csv"
    table.write_text("make,model,sensor_width_mm,sensor_height_mm\nAcme,X1,-6.2,4.6\n")
    assert cli.main(["camera", "--images", p, "--table", str(table), "--out",
                     str(tmp_path / "c.csv")]) == 2
    assert capsys.readouterr().err.strip() == (
        "rockphoto: error: %s:2: field 'sensor_width_mm': must be positive, got -6.2" % table)
