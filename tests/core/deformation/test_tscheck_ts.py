"""The total-station check (seed Table 5.2.2) on a simulated slope with known
coordinates (issue 16.2): the bad point named and left out, a line or two
points refused with the reason, a Japanese X,Y,H file read by the CRS's axis
order, a swapped-axes file detected as a mirror image."""
import json

import numpy as np
import pytest

from rockphoto_plugin.app.tscheck_job import TsCheckRequest, run_tscheck
from rockphoto_plugin.cli import main as run
from rockphoto_plugin.core.deformation import simulate
from rockphoto_plugin.core.deformation.epochs import write_epoch

#: engine frame (X right, Y up, Z out of the face) -> map (east, north, height):
#: a face looking south-south-east, placed in JGD2011 zone IX (EPSG:6677)
_A = np.radians(20.0)
ROT = np.array([[np.cos(_A), 0.0, np.sin(_A)],
                [np.sin(_A), 0.0, -np.cos(_A)],
                [0.0, 1.0, 0.0]])
OFFSET = np.array([-5200.0, -35100.0, 150.0])


@pytest.fixture(scope="module")
def epoch(tmp_path_factory):
    eps, _ = simulate.scenario(seed=2, days=(0,))
    folder = tmp_path_factory.mktemp("tsc") / "e"
    write_epoch(str(folder), eps[0])
    return eps[0], str(folder / "points.csv")


def _enh(ep, names, noise_m=0.001, seed=3):
    rng = np.random.default_rng(seed)
    idx = [ep.targets.index(t) for t in names]
    return ep.xyz[idx] @ ROT.T + OFFSET + rng.normal(0, noise_m, (len(idx), 3))


def _write_xyh(path, names, enh, header="target,X,Y,H", north_first=True):
    lines = [header]
    for t, (e, n, h) in zip(names, enh):
        lines.append("%s,%.4f,%.4f,%.4f" % ((t, n, e, h) if north_first else (t, e, n, h)))
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return str(path)


NAMES = ["T01", "T05", "T12", "T18", "T23", "T30", "T36"]


def test_japanese_xyh_file_under_jgd2011_is_fitted_right(epoch, tmp_path):
    ep, points = epoch
    ts = _write_xyh(tmp_path / "ts.csv", NAMES, _enh(ep, NAMES))
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts, crs="EPSG:6677"))
    assert res.similarity_rms_mm < 5 and res.rms_mm < 5
    assert not res.outliers and not res.suspects and not res.warnings
    rep = json.loads((tmp_path / "o" / "tscheck.json").read_text(encoding="utf-8"))
    assert rep["ts_file"]["columns"].startswith("X = north, Y = east")
    assert rep["similarity"]["fitted"] and rep["similarity"]["n_used"] == 7


def test_one_point_half_a_metre_off_is_named_and_left_out(epoch, tmp_path):
    ep, points = epoch
    enh = _enh(ep, NAMES)
    enh[3] += [0.3, -0.4, 0.0]                       # T18: 0.5 m off
    ts = _write_xyh(tmp_path / "ts.csv", NAMES, enh)
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts, crs="EPSG:6677"))
    assert res.suspects == ["T18"]
    assert len(res.outliers) == 6 and all("T18" in o for o in res.outliers)
    sim = res.report["similarity"]
    assert sim["targets_used"] == [t for t in NAMES if t != "T18"]
    assert [e["target"] for e in sim["excluded"]] == ["T18"]
    good = [p["r_mm"] for p in sim["points"] if p["target"] != "T18"]
    assert max(good) < 8 and res.similarity_rms_mm < 5       # were 45-100 mm
    bad = next(p for p in sim["points"] if p["target"] == "T18")
    assert bad["loo_r_mm"] == pytest.approx(500, abs=15) and bad["suspect"]
    text = "\n".join(res.messages)
    assert "involve T18" in text and "T18 left out" in text
    assert any("T18 does not fit the others" in w for w in res.warnings)
    assert res.report["distances"]["rms_mm_without_suspects"] < 5


def test_collinear_points_are_refused_with_the_reason(epoch, tmp_path, capsys):
    ep, points = epoch
    names = NAMES[:4]
    start, step = np.array([-5200.0, -35100.0, 150.0]), np.array([3.0, 1.0, 0.5])
    enh = [start + k * step for k in range(4)]
    ts = _write_xyh(tmp_path / "ts.csv", names, enh)
    assert run(["tscheck", "--points", points, "--ts", ts, "--crs", "EPSG:6677",
                "--out", str(tmp_path / "o")]) == 0
    out = capsys.readouterr().out
    assert "warning: no similarity to the total-station frame: the georeferencing targets " \
        "T01, T05, T12, T18 lie (nearly) on one line" in out
    assert not (tmp_path / "o" / "residuals.csv").exists()
    rep = json.loads((tmp_path / "o" / "tscheck.json").read_text(encoding="utf-8"))
    assert rep["similarity"]["fitted"] is False and "one line" in rep["similarity"]["reason"]


def test_two_points_say_why_there_is_no_similarity(epoch, tmp_path):
    ep, points = epoch
    ts = _write_xyh(tmp_path / "ts.csv", NAMES[:2], _enh(ep, NAMES[:2]))
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts, crs="EPSG:6677"))
    assert res.pairs == 1 and res.similarity_rms_mm is None
    assert res.warnings == ["no similarity to the total-station frame: it needs at least 3 "
                            "targets not on one line, and only 2 (T01, T05) are in both; "
                            "the distances alone are checked"]


def test_swapped_axes_are_detected_as_a_mirror_and_explained(epoch, tmp_path):
    ep, points = epoch
    ts = _write_xyh(tmp_path / "ts.csv", NAMES, _enh(ep, NAMES))
    # no CRS: X is read as east, so north and east are exchanged
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts))
    assert res.similarity_rms_mm is None and res.rms_mm < 5       # distances fine
    (w,) = res.warnings
    assert "only as a mirror image" in w and "X = north, Y = east (--ts-xy ne)" in w
    # the same file told its order is fitted
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts, ts_xy="ne"))
    assert res.similarity_rms_mm < 5 and not res.warnings
    # X,Y,Z renamed from a Japanese X,Y,H file: the same mirror
    renamed = _write_xyh(tmp_path / "ts_z.csv", NAMES, _enh(ep, NAMES), "target,X,Y,Z")
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o2"), renamed))
    assert "mirror image" in res.warnings[0]


def test_east_north_labels_need_no_crs(epoch, tmp_path):
    ep, points = epoch
    ts = _write_xyh(tmp_path / "ts.csv", NAMES, _enh(ep, NAMES), "point,E,N,Z",
                    north_first=False)
    res = run_tscheck(TsCheckRequest(points, str(tmp_path / "o"), ts))
    assert res.similarity_rms_mm < 5 and not res.warnings


def test_cp932_sima_through_the_command_line_says_its_encoding(epoch, tmp_path, capsys):
    ep, points = epoch
    enh = _enh(ep, NAMES)
    lines = ["G00,01,北斜面,", "Z00,座標データ,", "A00,"] + [
        "A01,%d,%s,%.4f,%.4f,%.4f," % (k, t, n, e, h)
        for k, (t, (e, n, h)) in enumerate(zip(NAMES, enh), start=1)] + ["A99,"]
    sim = tmp_path / "ts.sim"
    sim.write_bytes(("\r\n".join(lines) + "\r\n").encode("cp932"))
    assert run(["tscheck", "--points", points, "--ts", str(sim), "--out",
                str(tmp_path / "o")]) == 0
    cap = capsys.readouterr()
    assert "note: %s: read as Shift_JIS (CP932)" % sim in cap.err
    assert "similarity RMS" in cap.out and "warning" not in cap.out     # SIMA: X = north
