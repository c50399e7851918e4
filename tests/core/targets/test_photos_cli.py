"""Photo import, EXIF, ArUco, scale bars and the detect command."""
import csv
from pathlib import Path

import cv2
import numpy as np
import pytest

from rockphoto_plugin import cli
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.photos import propose_camera, read_exif, read_photo
from rockphoto_plugin.core.targets import aruco, scalebars

DATA = Path(__file__).resolve().parents[3] / ".." / "shared" / "datasets"
CAM_JPG = DATA / "dbat" / "data" / "dbat" / "images" / "cam" / "P8250021.JPG"


def test_read_formats_and_corrupt(tmp_path):
    g16 = (np.arange(64 * 48, dtype=np.uint16).reshape(48, 64) * 20)
    cv2.imwrite(str(tmp_path / "a.png"), g16)
    col = np.dstack([np.full((48, 64), v, np.uint8) for v in (10, 100, 200)])
    cv2.imwrite(str(tmp_path / "b.jpg"), col)
    cv2.imwrite(str(tmp_path / "c.tif"), g16)
    a, b, c = (read_photo(str(tmp_path / n)) for n in ("a.png", "b.jpg", "c.tif"))
    assert a.bit_depth == 16 and a.gray.dtype == np.uint16 and a.gray[1, 0] == g16[1, 0]
    assert b.gray.ndim == 2 and b.bit_depth == 8
    assert 0 < b.as_float().mean() < 1
    assert c.bit_depth == 16
    (tmp_path / "bad.jpg").write_bytes(b"\xff\xd8 not really a jpeg")
    with pytest.raises(InputError, match="bad.jpg"):
        read_photo(str(tmp_path / "bad.jpg"))


def test_colour_band(tmp_path):
    """Colour photos are measured in one band: green unless told otherwise
    (16-bit colour kept at 16 bit); luma is the ITU-R 601 mix."""
    bgr = np.dstack([np.full((8, 8), v, np.uint16) for v in (1000, 20000, 50000)])
    cv2.imwrite(str(tmp_path / "c.png"), bgr)
    p = str(tmp_path / "c.png")
    assert read_photo(p).gray[0, 0] == 20000 and read_photo(p).bit_depth == 16
    assert read_photo(p, "red").gray[0, 0] == 50000
    assert read_photo(p, "blue").gray[0, 0] == 1000
    assert abs(int(read_photo(p, "luma").gray[0, 0])
               - (0.114 * 1000 + 0.587 * 20000 + 0.299 * 50000)) < 2
    with pytest.raises(InputError, match="infrared"):
        read_photo(p, "infrared")


@pytest.mark.skipif(not CAM_JPG.exists(), reason="shared datasets absent")
def test_exif_of_real_jpeg():
    ex = read_exif(str(CAM_JPG))
    assert ex["Make"].startswith("OLYMPUS") and ex["Model"] == "C4040Z"
    assert ex["FocalLength"] == pytest.approx(7.3)
    prop = propose_camera(read_photo(str(CAM_JPG)))
    assert prop["source"] == "camera table"
    assert prop["pixel_size_mm"] == pytest.approx(5.43764 / 1704, rel=1e-3)


def test_aruco_centre():
    img = np.full((300, 300), 255, np.uint8)
    img[100:200, 80:180] = aruco.marker_image(7, 100)
    (ident, c, r, _), = aruco.detect_markers(img)
    assert ident == 7 and abs(c - 129.5) < 0.05 and abs(r - 149.5) < 0.05


def test_scalebars(tmp_path):
    lib = tmp_path / "bars.csv"
    lib.write_text("bar,from_id,to_id,length_m,sigma_m\nB1,ring12_1,ring12_2,1.0,0.0001\n"
                   "B2,ring12_3,ring12_4,0.5,0.0001\n")
    bars = scalebars.read_bar_library(str(lib))
    obs = [("i1", "ring12_1"), ("i2", "ring12_1"), ("i1", "ring12_2"), ("i2", "ring12_2"),
           ("i1", "ring12_3")]
    found = scalebars.find_bars(bars, obs)
    assert [b["bar"] for b in found] == ["B1"]
    lib.write_text("bar,from_id,to_id,length_m,sigma_m\nB1,a,a,1.0,0.1\n")
    with pytest.raises(InputError, match="bars.csv:2"):
        scalebars.read_bar_library(str(lib))


def test_detect_command(tmp_path, camera, capsys):
    from rockphoto_plugin.core.targets import ringcodes as RC
    coded = [("ring12", RC.code_of_id(12, 5), 5), ("ring12", RC.code_of_id(12, 40), 40)]
    sc = R.flat_panel_scene(5, 4, 0.1, 0.012, coded=coded)
    (tmp_path / "photos").mkdir()
    truth = {}
    for k, pos in enumerate([(0, 0, 1.1), (0.3, 0.1, 1.0)]):
        img, tr = R.render_photo(sc, camera, R.look_at(pos, (0, 0, 0)), seed=k)
        cv2.imwrite(str(tmp_path / "photos" / ("p%d.png" % k)), img)
        truth["p%d" % k] = tr
    (tmp_path / "photos" / "broken.jpg").write_bytes(b"garbage")
    (tmp_path / "images.csv").write_text("image,camera,path\np0,c,photos/p0.png\n"
                                         "p1,c,photos/p1.png\nbad,c,photos/broken.jpg\n")
    out = tmp_path / "obs.csv"
    rc = cli.main(["detect", "--images", str(tmp_path / "images.csv"), "--out", str(out)])
    assert rc == 1                                       # one photo could not be read
    assert "broken.jpg" in capsys.readouterr().err
    rows = list(csv.DictReader(out.open()))
    assert set(rows[0]) == {"image", "target", "col_px", "row_px", "sigma_px", "diameter_px",
                            "minor_px", "angle_deg", "kind"}
    for img in ("p0", "p1"):
        mine = [r for r in rows if r["image"] == img]
        assert len(mine) == 20
        assert {r["target"] for r in mine if r["kind"] == "ring12"} == {"ring12_5", "ring12_40"}
        t = {d["name"]: d for d in truth[img]}
        for r in mine:
            if r["kind"] == "ring12":
                d = t[r["target"]]
                assert abs(float(r["col_px"]) - d["col_area_px"]) < 0.05
                assert float(r["minor_px"]) <= float(r["diameter_px"])
                assert -180 <= float(r["angle_deg"]) <= 180
    rc = cli.main(["detect", "--images", str(tmp_path / "images.csv"), "--codes", "ring99",
                   "--out", str(out)])
    assert rc == 2
