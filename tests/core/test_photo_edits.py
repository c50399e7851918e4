"""The photo view's logic without Qt: pixel/map sign, marks and their status,
undoable edits of a site (each one transaction)."""
import pytest

from rockphoto_plugin.app import photo_edits as E
from rockphoto_plugin.app.site_store import Bar, Epoch, Observation, Photo, SiteError, \
    create_site
from rockphoto_plugin.core.camera_model import Camera


@pytest.fixture
def site(tmp_path):
    s = create_site(tmp_path / "site.gpkg", "s")
    s.put_camera(Camera("cam", 800, 600, 0.01, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0]))
    s.add_epoch(Epoch("e1", "2026-10-01"))
    s.add_photo(Photo("e1", "a", "cam"))
    s.add_photo(Photo("e1", "b", "cam"))
    s.set_observation(Observation("e1", "a", "T1", 10.0, 20.0, source="detected",
                                  kind="uncoded"))
    s.set_observation(Observation("e1", "a", "C5", 50.0, 60.0, source="detected",
                                  kind="ring12"))
    s.set_observation(Observation("e1", "b", "P004", 1.0, 2.0, source="clicked"))
    yield s
    s.close()


def test_pixel_and_map_round_trip_with_rows_downwards():
    assert E.pixel_to_map(0, 0) == (0.5, -0.5)
    assert E.pixel_to_map(10, 30)[1] < E.pixel_to_map(10, 20)[1]
    assert E.map_to_pixel(*E.pixel_to_map(12.25, 7.75)) == (12.25, 7.75)
    assert E.photo_map_extent(6000, 4000) == (0, -4000, 6000, 0)


def test_marks_and_status(site):
    marks = {m.target: m for m in E.photo_marks(site, "e1", "a")}
    assert marks["T1"].status == "uncoded" and marks["C5"].status == "coded"
    assert marks["T1"].v_col is None and E.residual_segment(marks["T1"], 500) is None
    m = E.Mark("T", 10, 20, "edited", "", "manual", 0.01, -0.02, True)
    assert E.residual_segment(m, 500) == ((10, 20), (15, 10))
    assert E.mark_status(Observation("e1", "a", "x", 0, 0, source="edited")) == "manual"
    assert E.nearest_mark(list(marks.values()), 12, 22, 5).target == "T1"
    assert E.nearest_mark(list(marks.values()), 30, 40, 5) is None


def test_next_free_id_looks_at_the_whole_epoch(site):
    assert E.next_free_id(site, "e1") == "P005"


def test_edits_undo_and_redo(site):
    def obs():
        return {o.target: o for o in site.observations("e1", "a")}

    add = E.AddObservation(Observation("e1", "a", "P005", 5.5, 6.5, 0.02, "clicked"))
    add.redo(site)
    assert obs()["P005"].source == "clicked"
    with pytest.raises(SiteError, match="already"):
        add.redo(site)
    add.undo(site)
    assert "P005" not in obs()

    mv = E.MoveObservation(site, "e1", "a", "T1", 11.0, 21.0)
    mv.redo(site)
    assert (obs()["T1"].col_px, obs()["T1"].source) == (11.0, "edited")
    mv.undo(site)
    assert (obs()["T1"].col_px, obs()["T1"].source) == (10.0, "detected")

    rn = E.RenameObservation(site, "e1", "a", "T1", " T9 ")
    rn.redo(site)
    assert "T9" in obs() and "T1" not in obs() and obs()["T9"].source == "edited"
    rn.undo(site)
    assert obs()["T1"].source == "detected" and "T9" not in obs()
    with pytest.raises(SiteError, match="already"):
        E.RenameObservation(site, "e1", "a", "T1", "C5")

    dl = E.DeleteObservation(site, "e1", "a", "C5")
    dl.redo(site)
    assert "C5" not in obs()
    dl.undo(site)
    assert obs()["C5"].kind == "ring12"


def test_scalebar_edit_keeps_earlier_bars_on_undo(site):
    site.add_scalebar(Bar("T1", "C5", 1.0, 0.001))
    sb = E.AddScaleBar(Bar("T1", "C5", 1.5, 0.0002))
    sb.redo(site)
    assert len(site.scalebars()) == 2
    sb.undo(site)
    assert [(b.length_m, b.sigma_m) for b in site.scalebars()] == [(1.0, 0.001)]
    with pytest.raises(SiteError):
        E.AddScaleBar(Bar("T1", "T1", 1.0, 0.001))


def _fake_run(site, rows):
    with site.transaction():
        run = site._db.execute(
            "INSERT INTO rockphoto_runs (epoch_id, created, kind, summary) VALUES "
            "(?, '2026-10-02T00:00:00+00:00', 'adjust', '{}')",
            (site._epoch_id("e1"),)).lastrowid
        site._db.executemany("INSERT INTO rockphoto_result_residuals VALUES (?, ?, ?, ?, ?, ?)",
                             [(run, *r) for r in rows])
    return run


def test_next_rejected_goes_through_the_epoch_and_wraps_round(site):
    assert E.next_rejected(site, "e1", "a") is None           # no run yet
    _fake_run(site, [("a", "T1", 0.01, 0.0, 0), ("a", "C5", 0.5, 0.1, 1),
                     ("b", "P004", -0.4, 0.0, 1), ("b", "GONE", 0.3, 0.0, 1)])
    marks = {m.target: m for m in E.photo_marks(site, "e1", "a")}
    assert marks["C5"].status == "rejected" and marks["C5"].v_col == 0.5
    assert marks["T1"].status == "uncoded" and not marks["T1"].rejected
    assert E.next_rejected(site, "e1", "a") == ("a", "C5")
    assert E.next_rejected(site, "e1", "a", "C5") == ("b", "P004")
    # b/GONE was deleted since the run: passed over
    assert E.next_rejected(site, "e1", "b", "P004") == ("a", "C5")
    assert E.next_rejected(site, "e1", "b") == ("b", "P004")
