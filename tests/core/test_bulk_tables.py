"""Issue 16.7: the input tables are read a column at a time and the result
tables written a column at a time.  Those fast paths must give exactly what
the row-by-row reading and csv.writer give: the same values, the same
refusal (file, line, field, words) of every bad row, the same bytes."""
import csv
import gc
import io
import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from rockphoto_plugin.core import project_files as pf
from rockphoto_plugin.core import results_files as rf
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.gc_pause import gc_paused

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")


def example(name):
    return os.path.join(EXAMPLE, name + ".csv")


def photos():
    cams = pf.read_cameras(example("cameras"))
    names, cam_idx, _, _ = pf.read_images(example("images"), cams)
    return names, cams, cam_idx


def row_by_row(path, default_sigma_px=0.1):
    """The observations read one row at a time (the reference reading)."""
    names, cams, cam_idx = photos()
    rows = pf.read_table(path, pf.OBSERVATION_COLUMNS, ["sigma_px"])
    return pf._observations_row_by_row(path, rows, names, cams, cam_idx, default_sigma_px)


def fast(path, default_sigma_px=0.1):
    names, cams, cam_idx = photos()
    return pf.read_observations(path, names, cams, cam_idx, default_sigma_px)


def same_observations(a, b):
    assert a[0] == b[0]
    for x, y in zip(a[1:], b[1:]):
        assert x.dtype == y.dtype and x.shape == y.shape
        assert np.array_equal(x, y, equal_nan=True)


def outcome(read, path, *args):
    """The result, or the InputError's text, line and field."""
    try:
        return read(path, *args)
    except InputError as exc:
        return ("error", str(exc), exc.line, exc.field)


def example_lines():
    with open(example("observations"), encoding="utf-8") as fh:
        return fh.read().splitlines()


def write_lines(tmp_path, lines, name="observations.csv"):
    p = tmp_path / name
    p.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return str(p)


# --- reading ----------------------------------------------------------------------------

def test_example_read_at_once_equals_row_by_row():
    same_observations(fast(example("observations")), row_by_row(example("observations")))


@pytest.mark.parametrize("change", [
    "comments and blank lines", "short rows", "quoted names", "some sigmas", "all sigmas",
    "columns reordered", "blank-led line"])
def test_irregular_files_read_as_row_by_row(tmp_path, change):
    lines = example_lines()
    header, rows = lines[0], lines[1:]
    if change == "comments and blank lines":
        rows = rows[:5] + ["# a comment", "", "  ", ",,,"] + rows[5:]
    elif change == "short rows":
        header += ",sigma_px"
        rows = [r + (",0.2" if k % 2 else "") for k, r in enumerate(rows)]
    elif change == "quoted names":
        rows = ['"%s",%s' % tuple(r.split(",", 1)) for r in rows]
    elif change == "some sigmas":
        header += ",sigma_px"
        rows = [r + (",0.2" if k % 3 else ",") for k, r in enumerate(rows)]
    elif change == "all sigmas":
        header += ",sigma_px"
        rows = [r + ",%.2f" % (0.1 + k % 5 / 10) for k, r in enumerate(rows)]
    elif change == "columns reordered":
        header = "row_px,col_px,extra,target,image"
        rows = [",".join([f[3], f[2], "x", f[1], f[0]]) for f in (r.split(",") for r in rows)]
    elif change == "blank-led line":
        rows[7] = " " + rows[7]
    path = write_lines(tmp_path, [header] + rows)
    for default in (0.1, float("nan")):
        same_observations(fast(path, default), row_by_row(path, default))


BAD_VALUES = {
    "image": ["", "IMG_999"],
    "target": [""],
    "col_px": ["", "abc", "nan", "inf", "1e9", "-0.6", "6000"],
    "row_px": ["", "x1", "-inf", "3999.6"],
    "sigma_px": ["0", "-1", "abc", "nan"],
}


@pytest.mark.parametrize("field,value", [(f, v) for f, vs in BAD_VALUES.items() for v in vs])
def test_a_bad_value_late_in_the_file_is_refused_as_row_by_row(tmp_path, field, value):
    lines = example_lines()
    header = lines[0] + ",sigma_px"
    rows = [r + ",0.1" for r in lines[1:]]
    k = len(rows) - 3                         # late: the fast path has read most of it
    f = rows[k].split(",")
    f[["image", "target", "col_px", "row_px", "sigma_px"].index(field)] = value
    rows[k] = ",".join(f)
    path = write_lines(tmp_path, [header] + rows)
    got, want = outcome(fast, path), outcome(row_by_row, path)
    assert got[0] == "error" and got == want
    assert got[2] == k + 2                    # the file's line, named


def test_a_repeated_observation_is_refused_as_row_by_row(tmp_path):
    lines = example_lines()
    path = write_lines(tmp_path, lines + [lines[40]])
    got = outcome(fast, path)
    assert got == outcome(row_by_row, path)
    assert "measured twice" in got[1] and "first on line 41" in got[1]


def test_header_only_and_empty_files(tmp_path):
    for text in ("image,target,col_px,row_px\n", "", "# nothing\n\n"):
        p = tmp_path / "o.csv"
        p.write_text(text, encoding="utf-8")
        assert outcome(fast, str(p))[0] == "error"
        assert outcome(fast, str(p)) == outcome(row_by_row, str(p))


FIELD = st.sampled_from(["a", "b1", " c ", "", "#x", '"q,r"', '"s""t"', "1.5", " ", "\t"])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.lists(FIELD, min_size=0, max_size=5), min_size=0, max_size=8),
       st.sampled_from(["x,y", "x,y,z", " #h,x,y", "x"]))
def test_columns_are_the_table_by_column(tmp_path_factory, rows, header):
    p = tmp_path_factory.mktemp("t") / "t.csv"
    p.write_text(header + "\n" + "\n".join(",".join(r) for r in rows) + "\n", encoding="utf-8")
    required, optional = ["x"], ["y", "z"]
    try:
        table = pf.read_table(str(p), required, optional)
    except InputError as exc:
        with pytest.raises(InputError) as again:
            pf.read_columns(str(p), required, optional)
        assert str(again.value) == str(exc)
        return
    lines, columns = pf.read_columns(str(p), required, optional)
    assert lines == [line for line, _ in table]
    for name in columns:
        assert columns[name] == [rec[name] for _, rec in table]
    assert set(columns) == (set(table[0][1]) if table else set(columns))


# --- writing ----------------------------------------------------------------------------

NAMES = ["T1", "a,b", 'say "x"', "two\nlines", "日本語", " lead", "=SUM(A1)", "tab\tin", "cr\r\nlf"]


@pytest.mark.parametrize("names", [["T1", "T2", "p-3.5", "Q_9"], NAMES,
                                   [n for n in NAMES if "\n" not in n and "\r" not in n]])
def test_tables_are_written_as_csv_writer_writes_them(names):
    rng = np.random.default_rng(3)
    values = rng.normal(0, 1e3, (len(names), 4))
    values[1, 2] = np.nan
    values[-1, 0] = np.inf
    flags = ["0" if k % 2 else "1" for k in range(len(names))]
    fmts = ["%.6f", "%.6f", "%.9f", "%.10g"]
    got = rf._table_text(["name", "a", "b", "c", "d", "flag"], [names, (values, fmts), flags])
    want = rf._csv_text(["name", "a", "b", "c", "d", "flag"], [
        [n, *("" if not math.isfinite(v) else f % v for f, v in zip(fmts, row)), fl]
        for n, row, fl in zip(names, values.tolist(), flags)])
    assert got == want
    back = list(csv.reader(io.StringIO(got, newline="")))
    # a name a spreadsheet would run as a formula carries an apostrophe, which
    # rockphoto's readers take off again (issue 16.8)
    from rockphoto_plugin.core.csv_cells import unescape
    assert [unescape(r[0]) for r in back[1:]] == names
    assert not any(r[0].startswith("=") for r in back[1:])


def test_point_tables_equal_point_rows():
    rng = np.random.default_rng(1)
    n = 50
    a = rng.normal(size=(n, 3, 3))
    cov = a @ a.transpose(0, 2, 1) * 1e-6
    cov[4] = np.nan
    pts = rng.normal(0, 30, (n, 3))
    used = rng.random(n) > 0.2
    names = ["T%03d" % k for k in range(n)]
    rows, covs = rf.point_rows(names, pts, cov, used)
    pts_text, cov_text = rf.point_tables(names, pts, cov, used)
    assert pts_text == rf._csv_text(["target", "X", "Y", "Z", "sX", "sY", "sZ"], rows)
    assert cov_text == rf._csv_text(["target", "cXX", "cXY", "cXZ", "cYY", "cYZ", "cZZ"], covs)


def test_gc_paused_restores_the_collector():
    assert gc.isenabled()
    with gc_paused():
        assert not gc.isenabled()
        with gc_paused():
            assert not gc.isenabled()
        assert not gc.isenabled()
    assert gc.isenabled()
    with pytest.raises(ValueError):
        with gc_paused():
            raise ValueError
    assert gc.isenabled()
