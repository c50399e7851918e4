"""A run shaped for the results panel (issue 9), without Qt: numbers as a
surveyor reads them, per-photo RMS, worst and rejected residuals with w,
interior parameters with sigmas, correlations, residual plot data."""
import os
from datetime import timedelta, timezone

import numpy as np
import pytest

from rockphoto_plugin.app import run_report as RR
from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.site_store import SiteError, create_site, import_project_files, \
    open_site

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                     "scalebars")]
EPOCH = "2026-10"


@pytest.fixture(scope="module")
def adjusted(tmp_path_factory):
    path = tmp_path_factory.mktemp("site") / "site.gpkg"
    with create_site(path, "slope") as site:
        import_project_files(site, EPOCH, *FILES[:3], scalebars=FILES[3])
    out = adjust_epoch(AdjustEpochRequest(str(path), EPOCH))
    with open_site(path) as site:
        return out, RR.load_report(site, EPOCH), str(path)


@pytest.mark.parametrize("metres, text", [
    (0.000685, "0.685 mm"), (0.00123, "1.23 mm"), (0.0123, "12.3 mm"), (0.1234, "123 mm"),
    (0.0001, "0.100 mm"), (0.0000999, "99.9 µm"), (0.0000457, "45.7 µm"),
    (0.00000123, "1.23 µm"), (0.0, "0 µm"), (None, "—"), (float("nan"), "—"),
    (-0.00025, "-0.250 mm"), (0.00009996, "0.100 mm"), (1.2345, "1.23 m"), (35.0, "35.0 m")])
def test_format_length(metres, text):
    assert RR.format_length(metres) == text


def test_format_number():
    assert RR.format_number(0.9725) == "0.973"
    assert RR.format_number(1362) == "1362"
    assert RR.format_number(-4.74e-11) == "-4.74e-11"
    assert RR.format_number(0.0999) == "0.0999"


def test_value_sigma_px_created():
    assert RR.format_value_sigma(18.001954, 0.00147) == ("18.0020", "0.0015")
    assert RR.format_value_sigma(0.0489096, 0.000747) == ("0.04891", "0.00075")
    assert RR.format_value_sigma(-2.5027e-4, 9.68e-7) == ("-2.5027e-04", "9.7e-07")
    assert RR.format_value_sigma(-4.74e-11, 5.74e-11) == ("-4.7e-11", "5.7e-11")
    assert RR.format_value_sigma(0.0, None) == ("0", "—")
    assert RR.format_px(-0.0761) == "-0.076" and RR.format_px(None) == "—"
    jst = timezone(timedelta(hours=9))
    # run times are kept in UTC and shown in the user's time zone (issue 17.10)
    assert RR.format_created("2026-12-16T15:03:04+00:00", jst) == "2026-12-17 00:03"
    assert RR.format_created("2026-10-01T10:00:00+09:00", jst) == "2026-10-01 10:00"
    assert RR.format_created("2026-10-01T10:00:00+09:00", timezone.utc) == "2026-10-01 01:00"
    assert RR.format_created("2026-10-01T10:00:00") == "2026-10-01 10:00"
    assert RR.format_created("whenever") == "whenever"


def test_lengths_of_a_run_without_scale_carry_no_unit():
    """A free network without scale bar: no mm or µm (issue 17.3)."""
    assert RR.format_model_length(5.77e-5, True) == "57.7 µm"
    assert RR.format_model_length(5.77e-5, False) == "5.77e-05"
    assert RR.format_model_length(0.0123, False) == "0.0123"
    rep = RR.RunReport("e", 1, "", {"sigma_X": 5.77e-5, "scale_defined": False})
    assert not rep.scale_defined and rep.sigma_text("X") == "5.77e-05"
    assert RR.RunReport("e", 1, "", {"sigma_X": 5.77e-5}).sigma_text("X") == "57.7 µm"


def test_run_rows_newest_first():
    runs = [{"id": 1, "created": "2026-10-01T01:00:00+00:00",
             "summary": {"sigma0": 0.9, "datum": "inner-points", "scale_defined": False,
                         "rejected": [{"image": "a", "target": "T1"}], "converged": True}},
            {"id": 2, "created": "2026-10-02T01:00:00+00:00",
             "summary": {"sigma0": 1.1, "datum": "control", "rejected": []}}]
    rows = RR.run_rows(runs)
    assert [r.run_id for r in rows] == [2, 1]
    assert (rows[1].sigma0, rows[1].datum, rows[1].scale_defined, rows[1].rejected) == \
        (0.9, "inner-points", False, 1)
    assert rows[0].scale_defined and rows[0].rejected == 0


def test_nice_step():
    assert [RR.nice_step(x) for x in (0.13, 0.27, 0.7, 1.0, 34)] == [0.1, 0.2, 0.5, 1.0, 20]


def test_report_of_the_latest_run(adjusted):
    out, rep, _ = adjusted
    assert rep.run_id == out.run_id and rep.epoch == EPOCH
    assert rep.sigma0 == pytest.approx(out.summary["sigma0"])
    assert rep.sigma_text("XYZ") == RR.format_length(out.summary["sigma_XYZ"])
    assert rep.datum == "inner-points" and rep.datum_count == 60
    assert len(rep.photos) == 15
    total = sum(p.observations for p in rep.photos)
    assert total == 819 and sum(p.rejected for p in rep.photos) == 3
    for p in rep.photos:
        assert p.rms_px == pytest.approx(rep.summary["rms_px_per_photo"][p.photo])


def test_rejected_and_worst(adjusted):
    out, rep, _ = adjusted
    rej = rep.rejected
    assert [(r.photo, r.target) for r in rej] == [(d["image"], d["target"])
                                                 for d in out.summary["rejected"]]
    assert [r.w for r in rej] == [d["w"] for d in out.summary["rejected"]]
    # the run keeps no residual of a rejected observation (only its w)
    assert all(r.norm is None and r.col is not None for r in rej)
    worst = rep.worst(5)
    assert len(worst) == 5 and not any(r.rejected for r in worst)
    assert [r.norm for r in worst] == sorted((r.norm for r in worst), reverse=True)
    kept = [r.norm for r in rep.residuals if not r.rejected]
    assert worst[0].norm == max(kept)
    assert all(r.col is not None and r.row is not None for r in rep.residuals)
    assert all(r.w is None for r in rep.residuals if not r.rejected)


def test_interior_correlations_scalebars(adjusted):
    out, rep, _ = adjusted
    by = {r.param: r for r in rep.interior}
    assert list(by)[:3] == ["c", "xp", "yp"]
    assert by["c"].free and by["c"].unit == "mm" and by["c"].significance > 100
    assert not by["b1"].free and by["b1"].significance is None
    assert ("D7500_18mm", "k2", "k3", -0.976) in rep.correlations
    assert len(rep.scalebars) == 2 and rep.control_check == []
    assert rep.warnings == out.warnings


def test_residual_plot(adjusted):
    _, rep, _ = adjusted
    plot = RR.residual_plot(rep, "IMG_014")
    assert (plot.width, plot.height) == (6000, 4000)
    n = len(plot.col)
    assert n == next(p.observations for p in rep.photos if p.photo == "IMG_014")
    assert plot.rejected.sum() == 1
    assert np.isnan(plot.v_col[plot.rejected]).all()
    kept = np.hypot(plot.v_col, plot.v_row)[~plot.rejected]
    assert np.percentile(kept, 95) * plot.scale == pytest.approx(0.08 * 6000)
    assert 0 < plot.arrow_px <= np.percentile(kept, 95)


def test_runs_and_missing_runs(adjusted):
    out, _, path = adjusted
    with open_site(path) as site:
        assert RR.load_report(site, EPOCH, out.run_id).run_id == out.run_id
        with pytest.raises(SiteError, match="no run 99"):
            RR.load_report(site, EPOCH, 99)
        with pytest.raises(SiteError, match="no epoch"):
            RR.load_report(site, "nope")


def test_run_sigmas_from_the_summary_a_list_or_the_targets():
    """The dock's last-run line takes σX σY σZ from the summary, from an
    imported folder's sigma_XYZ list, or from the targets' covariances."""
    from rockphoto_plugin.app.run_report import run_sigmas
    assert run_sigmas({"sigma_X": 1e-3, "sigma_Y": 2e-3, "sigma_Z": 3e-3}) == (1e-3, 2e-3, 3e-3)
    assert run_sigmas({"sigma_XYZ": [1e-3, 2e-3, 4e-3]}) == (1e-3, 2e-3, 4e-3)
    pts = {"A": ((0, 0, 0), np.diag([1e-6, 4e-6, 9e-6])),
           "B": ((1, 0, 0), np.diag([3e-6, 4e-6, 7e-6]))}
    assert np.allclose(run_sigmas({"sigma_XYZ": 2e-3}, pts),
                       np.sqrt([2e-6, 4e-6, 8e-6]), rtol=1e-12)
    assert run_sigmas({}) == (None, None, None)
