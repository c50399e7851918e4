"""The survey files a Japanese surveyor already has (issue 17): SIMA common
format read and written, Shift_JIS (CP932) CSV with a 点名 header, UTF-8 with
or without a BOM, the encoding said on the log."""
import logging

import numpy as np
import pytest

from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers
from rockphoto_plugin.app.gpkg_layers import read_features
from rockphoto_plugin.cli import main as cli
from rockphoto_plugin.core import sima
from rockphoto_plugin.core.deformation.tsfile import read_ts_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.project_files import read_control, read_table
from rockphoto_plugin.core.textfile import CP932, UTF8, UTF8_BOM, read_text
from tests.site_fixtures import exported_scenario

SIMA_TEXT = ("G00,01,北斜面 観測,\r\n"
             "Z00,座標データ,\r\n"
             "A00,\r\n"
             "A01,   1, T01   ,  -35100.500 ,  -5200.250 , 152.100 ,\r\n"
             "A01,2,基準点1,-35101.000,-5201.000,153.000,\r\n"
             "A01,3,T03,-35102.000,-5203.000,,\r\n"
             "A99,\r\n")


def _write(path, text, encoding):
    path.write_bytes(text.encode(encoding))
    return str(path)


def test_sima_read_cp932_crlf_padded_fields_and_empty_height(tmp_path, caplog):
    p = _write(tmp_path / "ts.sim", SIMA_TEXT, "cp932")
    with caplog.at_level(logging.INFO, logger="rockphoto"):
        f = sima.read_sima(p)
    assert f.encoding == CP932 and "read as Shift_JIS (CP932)" in caplog.text
    assert [(q.line, q.number, q.name) for q in f.points] == [
        (4, "1", "T01"), (5, "2", "基準点1"), (6, "3", "T03")]
    assert (f.points[0].north, f.points[0].east, f.points[0].height) == (-35100.5, -5200.25,
                                                                        152.1)
    assert np.isnan(f.points[2].height)
    # as total-station points: east, north, height; the point without H left out, named
    ts = read_ts_points(p)
    assert ts.targets == ["T01", "基準点1"] and ts.encoding == CP932
    assert np.allclose(ts.enh[0], [-5200.25, -35100.5, 152.1])
    assert ts.warnings == ["%s:6: point 'T03' has no height (H); it is left out" % p]
    assert ts.lines == {"T01": 4, "基準点1": 5}
    # recognised by its first record whatever its name
    q = _write(tmp_path / "ts.txt", SIMA_TEXT, "utf-8")
    assert read_ts_points(q).targets == ["T01", "基準点1"]


@pytest.mark.parametrize("record, line, field, words", [
    ("A01,4,T04,-35100.5,abc,150,", 4, "Y", "'abc' is not a number"),
    ("A01,4,T04,,-5200,150,", 4, "X", "A01 record without X"),
    ("A01,4,T04,-35100.5", 4, "Y", "A01 record without Y"),
    ("A01,,,-35100.5,-5200,150,", 4, "point name", "without point number or name"),
    ("A01,4,T04,inf,-5200,150,", 4, "X", "not a finite number"),
])
def test_sima_bad_record_named_by_line_and_field(tmp_path, record, line, field, words):
    text = "G00,01,x,\r\nZ00,座標,\r\nA00,\r\n%s\r\nA99,\r\n" % record
    p = _write(tmp_path / "bad.sim", text, "cp932")
    with pytest.raises(InputError) as e:
        read_ts_points(p)
    assert (e.value.path, e.value.line, e.value.field) == (p, line, field)
    assert words in str(e.value) and str(e.value).startswith("%s:%d: field '%s': "
                                                              % (p, line, field))


def test_sima_without_points_and_duplicates(tmp_path):
    p = _write(tmp_path / "none.sim", "G00,01,x,\r\nA00,\r\nA99,\r\n", "cp932")
    with pytest.raises(InputError, match="no coordinate record"):
        read_ts_points(p)
    p = _write(tmp_path / "dup.sim", "A00,\nA01,1,T1,1,2,3,\nA01,2,T1,1,2,3,\nA99,\n", "utf-8")
    with pytest.raises(InputError, match="listed twice") as e:
        read_ts_points(p)
    assert e.value.line == 3


def test_sima_written_then_read_back():
    names = ["T01", "基準点", "A,B"]
    enh = np.array([[-5200.2504, -35100.5, 152.1], [-5201.0, -35101.0, 153.0],
                    [-5202.0, -35102.0, np.nan]])
    data = sima.sima_bytes(names, enh, "北斜面")
    assert data.decode("cp932").startswith("G00,01,北斜面,\r\nZ00,座標データ,\r\nA00,\r\n")
    assert b"\r\nA01,1,T01,-35100.500,-5200.250,152.100,\r\n" in data
    assert data.endswith(b"A99,\r\n")
    back = sima.parse_sima(data.decode("cp932"))
    assert [p.name for p in back.points] == ["T01", "基準点", "A B"]
    assert np.allclose([[p.east, p.north, p.height] for p in back.points[:2]],
                       np.round(enh[:2], 3))
    assert np.isnan(back.points[2].height)
    with pytest.raises(InputError, match="Shift_JIS"):
        sima.sima_bytes(["T\u00e9\u0301\U0001F600"], enh[:1])


def test_cp932_csv_with_japanese_header(tmp_path, caplog):
    text = "点名,X,Y,標高\r\nT01,-35100.5,-5200.25,152.1\r\n基準1,-35101,-5201,153\r\n"
    p = _write(tmp_path / "ts.csv", text, "cp932")
    with caplog.at_level(logging.INFO, logger="rockphoto"):
        ts = read_ts_points(p)
    assert ts.targets == ["T01", "基準1"] and ts.encoding == CP932
    assert np.allclose(ts.enh[1], [-5201, -35101, 153])
    assert "%s: read as Shift_JIS (CP932)" % p in caplog.text


def test_every_reader_takes_utf8_bom_and_cp932(tmp_path):
    text = "target,x,y,z\r\n基準1,1,2,3\r\n"
    for enc, name in (("utf-8", UTF8), ("utf-8-sig", UTF8_BOM), ("cp932", CP932)):
        p = _write(tmp_path / ("c_%s.csv" % enc), text, enc)
        assert read_text(p).encoding == name
        assert read_table(p, ["target"]) == [(2, {"target": "基準1"})]
        idx, xyz, _s = read_control(p, ["基準1"])
        assert list(idx) == [0] and np.allclose(xyz, [[1, 2, 3]])
    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"target\n\x81\x20\n")
    with pytest.raises(InputError, match="neither UTF-8 nor Shift_JIS"):
        read_table(str(bad), ["target"])


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    return exported_scenario(tmp_path_factory.mktemp("sima"))


def test_export_writes_the_targets_as_sima(scenario, tmp_path, capsys):
    sc, _out, _res = scenario
    out, sim_path = tmp_path / "m.gpkg", tmp_path / "targets.sim"
    res = export_layers(ExportLayersRequest(sc["epochs"], str(out), sc["crs"], sc["compare"],
                                            sc["ts_georef"], sima=str(sim_path)))
    assert res.sima_path == str(sim_path)
    back = sima.read_sima(str(sim_path))
    assert back.encoding in (UTF8, CP932)           # ASCII names: both read it
    assert sim_path.read_bytes().count(b"\r\n") == len(sc["targets"]) + 4
    last = [a["epoch"] for _g, a in read_features(str(out), "targets")][-1]
    feats = {a["target"]: g for g, a in read_features(str(out), "targets")
             if a["epoch"] == last}
    assert [p.name for p in back.points] == list(feats)
    for p in back.points:
        assert np.allclose([p.east, p.north, p.height], feats[p.name][0], atol=6e-4)
    assert any("written as SIMA" in m and last in m for m in res.messages)
    # a SIMA file as the georeferencing input gives the same transformation
    ts = read_ts_points(sc["ts_georef"])
    georef_sim = tmp_path / "georef.sim"
    georef_sim.write_bytes(sima.sima_bytes(ts.targets, ts.enh))
    res2 = export_layers(ExportLayersRequest(sc["epochs"], str(tmp_path / "n.gpkg"), sc["crs"],
                                             sc["compare"], str(georef_sim)))
    assert res2.georef_rms_mm == pytest.approx(res.georef_rms_mm, abs=0.5)   # 1 mm rounding
    # through the command line; without georeferencing it is refused before writing
    assert cli(["export", "--epochs", *sc["epochs"], "--out", str(tmp_path / "c.gpkg"),
                "--sima", str(tmp_path / "c.sim")]) == 2
    assert "a SIMA file holds map coordinates" in capsys.readouterr().err
    assert not (tmp_path / "c.gpkg").exists() and not (tmp_path / "c.sim").exists()
