import argparse
import json
import os

import numpy as np
import pytest

from rockphoto_plugin.commands import compare, forecast, tscheck
from rockphoto_plugin.core.deformation import simulate
from rockphoto_plugin.core.deformation.epochs import read_epoch, write_epoch
from rockphoto_plugin.core.errors import InputError


def parser():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers()
    for m in (compare, forecast, tscheck):
        m.add_parser(sub)
    return ap


def run(argv):
    a = parser().parse_args(argv)
    return a.func(a)


@pytest.fixture
def folders(tmp_path):
    eps, _ = simulate.scenario(seed=1, days=(0, 15, 30), block=["T01", "T02", "T09", "T10"],
                               block_velocity=(0, -6e-4, 6e-4), moved_ref="T20",
                               moved_ref_shift=(0.03, 0, 0))
    return simulate.write_scenario(tmp_path, eps)


def test_compare_cli_outputs(folders, tmp_path):
    out = str(tmp_path / "out")
    assert run(["compare", "--reference", folders[0], "--epoch", folders[1], "--epoch",
                folders[2], "--out", out, "--lines", "T01-T05"]) == 0
    raw = open(os.path.join(out, "displacements.csv"), "rb").read()
    assert raw.startswith(b"\xef\xbb\xbf")             # a BOM: Excel reads it as UTF-8
    header = open(os.path.join(out, "displacements.csv"),
                  encoding="utf-8-sig").readline().strip().split(",")
    assert header[:12] == ["target", "epoch", "dX", "dY", "dZ", "d_m", "sigma_d_m",
                           "test_value", "significant", "trend_deg", "plunge_deg", "level"]
    sh = open(os.path.join(out, "strain.csv"), encoding="utf-8-sig").readline().strip().split(",")
    assert sh[:11] == ["triangle", "a", "b", "c", "epoch", "area_strain", "e1", "e2",
                       "gamma_max", "dilatation", "sigma_area_strain"]
    al = json.load(open(os.path.join(out, "alignment.json")))
    assert all("T20" in [r["target"] for r in e["rejected_unstable"]] for e in al["epochs"])
    alerts = json.load(open(os.path.join(out, "alerts.json")))
    assert alerts["overall"]["level"] in ("II", "III", "IV")
    assert alerts["targets"]["T01"]["level"] != "I"


def test_bad_inputs(folders, tmp_path):
    ep = read_epoch(folders[1])
    few = ep.subset(ep.targets[:3])
    write_epoch(str(tmp_path / "few"), few)
    with pytest.raises(InputError, match="too few common points"):
        run(["compare", "--reference", folders[0], "--epoch", str(tmp_path / "few"),
             "--out", str(tmp_path / "o")])
    with pytest.raises(InputError, match="out of order"):
        run(["compare", "--reference", folders[1], "--epoch", folders[0],
             "--out", str(tmp_path / "o")])
    os.remove(os.path.join(folders[2], "points_cov.csv"))
    with pytest.raises(InputError, match="covariance"):
        read_epoch(folders[2])
    p = os.path.join(folders[0], "points.csv")
    lines = open(p).read().splitlines()
    open(p, "w").write("\n".join(lines + [lines[1]]) + "\n")
    with pytest.raises(InputError, match="duplicate target") as e:
        read_epoch(folders[0])
    assert e.value.line == len(lines) + 1


def test_forecast_and_tscheck_cli(tmp_path):
    t = np.arange(0, 91, 3.0)
    d = np.where(t < 40, t / 6e3, 40 / 6e3 + (np.log(60) - np.log(100 - t)) / 100)
    f = tmp_path / "s.csv"
    f.write_text("time,displacement_m\n" + "".join(
        "2024-01-01T00:00:00Z" if False else "%s,%.6f\n" % (
            (np.datetime64("2024-01-01") + np.timedelta64(int(x), "D")).astype(str), y)
        for x, y in zip(t, d)))
    out = tmp_path / "f.json"
    assert run(["forecast", "--series", str(f), "--out", str(out), "--bootstrap", "100"]) == 0
    r = json.load(open(out))
    assert r["accelerating"] and r["failure_time"].startswith("2024-04-1")
    f.write_text("time,displacement_m\n0,0\n2,0.001\n1,0.002\n")
    with pytest.raises(InputError, match="out of order"):
        run(["forecast", "--series", str(f), "--out", str(out)])
    eps, _ = simulate.scenario(seed=2, days=(0,))
    write_epoch(str(tmp_path / "e"), eps[0])
    ts = tmp_path / "ts.csv"
    ts.write_text("target,X,Y,Z\n" + "".join(
        "%s,%.4f,%.4f,%.4f\n" % (n, *x) for n, x in zip(eps[0].targets[:6], eps[0].xyz[:6])))
    assert run(["tscheck", "--points", str(tmp_path / "e" / "points.csv"), "--ts", str(ts),
                "--out", str(tmp_path / "tso")]) == 0
    assert json.load(open(tmp_path / "tso" / "tscheck.json"))["distances"]["pairs"] == 15
