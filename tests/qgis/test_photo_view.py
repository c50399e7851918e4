"""The photo view in a real, headless QGIS (issue 9): a rendered photo with
known target centres, its targets drawn from the site, clicks and drags on
the canvas turned into undoable edits of the site, keyboard navigation, and
a clear message for a photo that cannot be read."""
import os

import numpy as np
import pytest

from rockphoto_plugin.app.site_store import Epoch, Observation, Photo, create_site, open_site
from rockphoto_plugin.core import render as R
from rockphoto_plugin.core.camera_model import Camera

from rockphoto_qgis_helpers import REPO_ROOT, process_deferred_deletes

EPOCH = "2026-10"
CAMERA = Camera("sim", 800, 600, 0.01, [8.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])


def _render(path, eye, seed):
    return R.write_panel_photo(path, CAMERA, eye, 5, 4, seed)


def _fake_run(site, rows):
    """A run with residuals (photo, target, v_col, v_row, rejected), as an
    adjustment would have left it."""
    with site.transaction():
        run = site._db.execute(
            "INSERT INTO rockphoto_runs (epoch_id, created, kind, summary) VALUES "
            "(?, '2026-10-02T00:00:00+00:00', 'adjust', '{}')",
            (site._epoch_id(EPOCH),)).lastrowid
        site._db.executemany("INSERT INTO rockphoto_result_residuals VALUES (?, ?, ?, ?, ?, ?)",
                             [(run, *r) for r in rows])
    return run


@pytest.fixture
def site(tmp_path):
    return make_site(tmp_path)


def make_site(tmp_path):
    """Photos a and b of a 5×4 panel; a lacks T007 (to be clicked) and has T008
    imported 4 px off; the latest run rejects a/T003 and b/T010."""
    truths = {"a": _render(tmp_path / "a.png", (0.1, 0.05, 1.2), 3),
              "b": _render(tmp_path / "b.png", (-0.15, 0.0, 1.25), 4)}
    with create_site(tmp_path / "site.gpkg", "panel") as s:
        s.put_camera(CAMERA)
        s.add_epoch(Epoch(EPOCH, "2026-10-01"))
        rows = []
        for name, truth in truths.items():
            s.add_photo(Photo(EPOCH, name, "sim", str(tmp_path / (name + ".png"))))
            for t in truth.values():
                if name == "a" and t["name"] == "T007":
                    continue
                dc = 4.0 if (name, t["name"]) == ("a", "T008") else 0.0
                s.set_observation(Observation(EPOCH, name, t["name"], t["col_area_px"] + dc,
                                              t["row_area_px"], 0.05, "detected", "uncoded"))
                rej = (name, t["name"]) in (("a", "T003"), ("b", "T010"))
                rows.append((name, t["name"], 0.3 if rej else 0.02, -0.01, int(rej)))
        _fake_run(s, rows)
        path = s.path
    return path, truths, tmp_path


@pytest.fixture
def view(qgis_app, qtbot, site, tmp_path):
    from rockphoto_plugin.gui.photo_view import PhotoView

    v = PhotoView(site[0], EPOCH, cache_dir=str(tmp_path / "cache"))
    qtbot.addWidget(v)
    v.resize(1000, 760)
    v.show()
    qtbot.waitExposed(v)
    v.zoom_full()
    v.canvas.waitWhileRendering()
    yield v
    v.close_store()
    process_deferred_deletes()


def _screen(view, col, row):
    from qgis.core import QgsPointXY
    from qgis.PyQt.QtCore import QPoint

    from rockphoto_plugin.app.photo_edits import pixel_to_map

    p = view.canvas.getCoordinateTransform().transform(QgsPointXY(*pixel_to_map(col, row)))
    return QPoint(int(round(p.x())), int(round(p.y())))


def _click(qtbot, view, col, row):
    from qgis.PyQt.QtCore import Qt
    qtbot.mouseClick(view.canvas.viewport(), Qt.LeftButton, pos=_screen(view, col, row))


def _obs(path, photo):
    with open_site(path) as s:
        return {o.target: o for o in s.observations(EPOCH, photo)}


def test_targets_layer_holds_the_observations_in_pixel_space(view, site):
    from rockphoto_plugin.app.photo_edits import map_to_pixel

    assert view.photo == "a" and view.raster is not None and not view.message.isVisible()
    feats = {f["target"]: f for f in view.targets_layer.getFeatures()}
    obs = _obs(site[0], "a")
    assert set(feats) == set(obs) and len(feats) == 19
    p = feats["T001"].geometry().asPoint()
    assert map_to_pixel(p.x(), p.y()) == pytest.approx((obs["T001"].col_px, obs["T001"].row_px))
    assert feats["T003"]["status"] == "rejected" and feats["T001"]["status"] == "uncoded"
    # the raster's top row is at the top of the map (rows down, y up)
    ext = view.raster.extent()
    assert (ext.xMinimum(), ext.yMinimum(), ext.xMaximum(), ext.yMaximum()) == \
        (0, -600, 800, 0)
    # residual vectors: one per observation, 500× longer
    lines = {f["target"]: f.geometry().asPolyline() for f in view.residuals_layer.getFeatures()}
    assert len(lines) == 19
    a, b = lines["T003"]
    assert (b.x() - a.x(), b.y() - a.y()) == pytest.approx((150.0, 5.0))
    view.exaggeration.setValue(100)
    a, b = next(f.geometry().asPolyline() for f in view.residuals_layer.getFeatures()
                if f["target"] == "T003")
    assert b.x() - a.x() == pytest.approx(30.0)


def test_click_adds_the_sub_pixel_centre_undo_redo(view, site, qtbot):
    path, truths, _ = site
    t = truths["a"]["T007"]
    view.set_tool("add")
    edited = []
    view.observationsEdited.connect(lambda: edited.append(1))
    _click(qtbot, view, t["col_area_px"] + 2.6, t["row_area_px"] - 1.9)
    obs = _obs(path, "a")
    new = [o for o in obs.values() if o.source == "clicked"]
    assert len(new) == 1, view.status.text()
    o = new[0]
    assert np.hypot(o.col_px - t["col_area_px"], o.row_px - t["row_area_px"]) < 0.05
    assert o.target == "P001" and edited == [1]
    assert "P001" in {f["target"] for f in view.targets_layer.getFeatures()}
    qtbot.keyClick(view.canvas, "z", modifier=_ctrl())
    assert "P001" not in _obs(path, "a")
    assert "P001" not in {f["target"] for f in view.targets_layer.getFeatures()}
    qtbot.keyClick(view.canvas, "z", modifier=_ctrl() | _shift())
    assert _obs(path, "a")["P001"].col_px == pytest.approx(o.col_px)
    # a click between targets adds nothing and says so
    _click(qtbot, view, t["col_area_px"] + 60, t["row_area_px"] + 45)
    assert len(_obs(path, "a")) == 20
    assert "No target found" in view.status.text()


def _ctrl():
    from qgis.PyQt.QtCore import Qt
    return Qt.ControlModifier


def _shift():
    from qgis.PyQt.QtCore import Qt
    return Qt.ShiftModifier


def test_drag_moves_a_target_and_marks_it_edited(view, site, qtbot):
    from qgis.PyQt.QtCore import Qt

    path, truths, _ = site
    t = truths["a"]["T008"]                  # imported 4 px right of its centre
    before = _obs(path, "a")["T008"]
    view.set_tool("move")
    vp = view.canvas.viewport()
    qtbot.mousePress(vp, Qt.LeftButton, pos=_screen(view, before.col_px, before.row_px))
    qtbot.mouseMove(vp, pos=_screen(view, t["col_area_px"] + 1, t["row_area_px"]))
    qtbot.mouseRelease(vp, Qt.LeftButton, pos=_screen(view, t["col_area_px"] + 1,
                                                      t["row_area_px"]))
    got = _obs(path, "a")["T008"]
    assert got.source == "edited"
    # snapped to the target's centre
    assert np.hypot(got.col_px - t["col_area_px"], got.row_px - t["row_area_px"]) < 0.05
    view.undo()
    assert _obs(path, "a")["T008"].source == "detected"
    # without snapping the target goes where it is dropped
    view.snap.setChecked(False)
    assert view.move_target("T008", 300.25, 200.75, snap=view.snap.isChecked())
    got = _obs(path, "a")["T008"]
    assert (got.col_px, got.row_px, got.source) == (300.25, 200.75, "edited")


def test_delete_key_and_rename_dialog(view, site, qtbot):
    from qgis.PyQt.QtCore import Qt

    path, truths, _ = site
    t = truths["a"]["T001"]
    view.set_tool("rename")
    _click(qtbot, view, t["col_area_px"], t["row_area_px"])
    dlg = view.dialog
    assert dlg is not None and dlg.isVisible()
    qtbot.waitExposed(dlg)
    assert dlg.edit.text() == "T001"                 # the current id, ready to be typed over
    dlg.edit.selectAll()
    qtbot.keyClicks(dlg.edit, "A1")
    qtbot.keyClick(dlg.edit, Qt.Key_Return)          # Enter accepts
    assert view.dialog is None and not dlg.isVisible()
    obs = _obs(path, "a")
    assert "A1" in obs and "T001" not in obs and obs["A1"].source == "edited"
    assert view.selected == "A1"
    _click(qtbot, view, t["col_area_px"], t["row_area_px"])      # again, then Escape
    qtbot.waitExposed(view.dialog)
    qtbot.keyClicks(view.dialog.edit, "ZZ")
    qtbot.keyClick(view.dialog.edit, Qt.Key_Escape)
    assert view.dialog is None and "A1" in _obs(path, "a") and "A1ZZ" not in _obs(path, "a")
    qtbot.keyClick(view.canvas, Qt.Key_Delete)
    assert "A1" not in _obs(path, "a")
    view.undo()
    view.undo()
    assert _obs(path, "a")["T001"].source == "detected"


def test_two_clicks_in_scale_bar_mode_and_the_dialog_make_a_bar(view, site, qtbot):
    from qgis.PyQt.QtCore import Qt

    path, truths, _ = site
    a, b = truths["a"]["T000"], truths["a"]["T004"]
    view.set_tool("scalebar")
    _click(qtbot, view, a["col_area_px"], a["row_area_px"])
    assert view.dialog is None and view.bar_marker.isVisible()
    _click(qtbot, view, b["col_area_px"], b["row_area_px"])
    dlg = view.dialog
    assert dlg is not None and (dlg.start, dlg.end) == ("T000", "T004")
    qtbot.waitExposed(dlg)
    for box, text in ((dlg.length, "0.4"), (dlg.sigma, "0.05")):
        box.setFocus()
        box.selectAll()
        qtbot.keyClicks(box, text)
    qtbot.keyClick(dlg.sigma, Qt.Key_Return)
    assert view.dialog is None
    with open_site(path) as s:
        bars = s.scalebars()
    assert [(x.start, x.end) for x in bars] == [("T000", "T004")]
    assert bars[0].length_m == pytest.approx(0.4) and bars[0].sigma_m == pytest.approx(5e-5)
    qtbot.keyClick(view.canvas, Qt.Key_Escape)
    assert view.mode == "pan"
    view.undo()
    with open_site(path) as s:
        assert s.scalebars() == []


def test_page_down_and_n_navigate(view, qtbot):
    from qgis.PyQt.QtCore import Qt

    changed = []
    view.photoChanged.connect(changed.append)
    qtbot.keyClick(view.canvas, Qt.Key_N)
    assert (view.photo, view.selected) == ("a", "T003") and view.highlight.isVisible()
    c = view.canvas.center()
    m = view.mark("T003")
    assert (c.x(), c.y()) == pytest.approx((m.col + 0.5, -m.row - 0.5), abs=1.0)
    qtbot.keyClick(view.canvas, Qt.Key_N)          # the next one is in photo b
    assert (view.photo, view.selected) == ("b", "T010") and changed == ["b"]
    qtbot.keyClick(view.canvas, Qt.Key_PageUp)
    assert view.photo == "a" and changed == ["b", "a"]
    qtbot.keyClick(view.canvas, Qt.Key_PageDown)
    assert view.photo == "b"
    qtbot.keyClick(view.canvas, Qt.Key_PageDown)
    assert view.photo == "b" and "last photo" in view.status.text()
    scale = view.canvas.scale()
    qtbot.keyClick(view.canvas, Qt.Key_Plus)
    assert view.canvas.scale() == pytest.approx(scale / 2)
    qtbot.keyClick(view.canvas, Qt.Key_Minus)
    assert view.canvas.scale() == pytest.approx(scale)


@pytest.mark.parametrize("kind", ["missing", "corrupt"])
def test_an_unreadable_photo_gives_a_message(qgis_app, qtbot, site, kind):
    from rockphoto_plugin.gui.photo_view import PhotoView

    path, _, folder = site
    if kind == "missing":
        os.remove(folder / "a.png")
    else:
        (folder / "a.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"not really" * 50)
    v = PhotoView(path, EPOCH, cache_dir=str(folder / "cache"))
    qtbot.addWidget(v)
    v.show()
    assert v.photo == "a" and v.raster is None and v.message.isVisible()
    text = v.message.text()
    assert ("not found" if kind == "missing" else "corrupt") in text and "a.png" in text
    assert v.targets_layer.featureCount() == 19       # the targets are still shown
    v.set_tool("add")
    assert not v.add_target_at(100, 100)
    assert "Cannot measure" in v.status.text()
    v.close_store()


def test_open_photo_view_docks_it(qgis_iface, site, tmp_path):
    from rockphoto_plugin.gui.photo_view import PhotoView, open_photo_view

    view = open_photo_view(qgis_iface, site[0], EPOCH, "b")
    assert isinstance(view, PhotoView) and view.photo == "b"
    assert view.parent().windowTitle() == view.windowTitle()
    view.parent().close()
    process_deferred_deletes()


def test_screenshot(view, site, qtbot):
    """build/screenshots/photo_view.png, to look at."""
    view.resize(1100, 800)
    qtbot.keyClick(view.canvas, "n")
    view.zoom_full()
    view.select_target("T003")
    view.canvas.waitWhileRendering()
    qtbot.wait(50)
    out = REPO_ROOT / "build" / "screenshots"
    out.mkdir(parents=True, exist_ok=True)
    assert view.grab().save(str(out / "photo_view.png"))
    view.zoom_full()
    view.canvas.zoomScale(view.canvas.scale() / 4)
    view.canvas.setCenter(view.canvas.center())
    view.select_target("T003", centre=True)
    view.canvas.waitWhileRendering()
    qtbot.wait(50)
    assert view.grab().save(str(out / "photo_view_zoom.png"))


def test_japanese_translation(qgis_app, site, tmp_path):
    """The view's strings come out in Japanese with the plugin's .qm, and every
    translation takes the same format arguments as its source."""
    import string
    import xml.etree.ElementTree as ET

    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.gui.photo_view import PhotoView

    ts = REPO_ROOT / "i18n" / "rockphoto_ja.ts"
    for ctx in ET.parse(ts).getroot():
        if ctx.find("name").text not in ("PhotoView", "RenameDialog", "ScaleBarDialog"):
            continue
        for m in ctx.findall("message"):
            src, tra = m.find("source").text, m.find("translation").text
            assert tra, src
            n = sum(1 for _, f, _, _ in string.Formatter().parse(src) if f is not None)
            args = [1.5] * n if "{:" in src else ["x"] * n
            tra.format(*args)
    qm = REPO_ROOT / "i18n" / "rockphoto_ja.qm"
    tr = QTranslator()
    assert tr.load(str(qm))
    QCoreApplication.installTranslator(tr)
    try:
        v = PhotoView(site[0], EPOCH, cache_dir=str(tmp_path / "cache"))
        assert v.tool_actions["add"].text() == "ターゲットを追加"
        assert v.tool_actions["scalebar"].text() == "スケールバー"
        assert "棄却" in v.summary.text()
        v.close_store()
        v.deleteLater()
    finally:
        QCoreApplication.removeTranslator(tr)
    process_deferred_deletes()


def test_a_large_photo_is_shown_through_cached_overviews(qgis_app, site, tmp_path):
    from qgis.core import QgsRasterLayer

    from rockphoto_plugin.gui.photo_raster import display_source

    photo = str(site[2] / "a.png")
    cache = str(tmp_path / "ovr")
    src = display_source(photo, cache, min_pixels=1000)
    assert src.endswith(".vrt") and os.path.isfile(src + ".ovr")
    assert display_source(photo, cache, min_pixels=1000) == src          # cached
    assert display_source(photo, cache) == photo                         # small: as it is
    layer = QgsRasterLayer(src, "a", "gdal")
    assert layer.isValid() and layer.dataProvider().hasPyramids()
    ext = layer.extent()
    assert (ext.xMinimum(), ext.yMinimum(), ext.xMaximum(), ext.yMaximum()) == \
        (0, -600, 800, 0)
    os.utime(photo, ns=(1, 1))                       # the photo changed: new overviews
    assert display_source(photo, cache, min_pixels=1000) != src


def test_overviews_are_built_in_the_background_and_swapped_in(view, site, qtbot):
    """A large photo opens at once as it is; its overviews come from a task
    and replace it on screen, the zoom kept; the next opening uses the cache."""
    view.overview_min_pixels = 1000                   # the 800×600 test photos count as large
    names = view.photo_names()
    with qtbot.waitSignal(view.overviewsSwapped, timeout=30000) as sig:
        assert view.show_photo(names[1])
        assert view.raster.source() == view.path      # shown at once, as it is
        view.canvas.zoomByFactor(0.5)
        extent = view.canvas.extent()
    assert sig.args == [view.path]
    assert view.raster.source().endswith(".vrt") and view.raster.dataProvider().hasPyramids()
    assert view.raster in view.canvas.layers()
    assert view.canvas.extent() == extent
    assert not view._overview_tasks
    with qtbot.waitSignal(view.overviewsSwapped, timeout=30000):
        view.show_photo(names[0])
    view.show_photo(names[1])                          # cached now: no task
    assert view.raster.source().endswith(".vrt") and not view._overview_tasks


def test_overview_cache_is_pruned_oldest_first(qgis_app, site, tmp_path):
    from rockphoto_plugin.gui.photo_raster import build_overviews, prune_cache

    cache = str(tmp_path / "ovr")
    srcs = []
    for k, name in enumerate(("a.png", "b.png")):
        src = build_overviews(str(site[2] / name), cache, min_pixels=1000)
        for f in (src, src + ".ovr"):
            os.utime(f, (1000 + k, 1000 + k))            # a used before b
        srcs.append(src)
    size = sum(os.path.getsize(f) for s in srcs for f in (s, s + ".ovr"))
    assert prune_cache(cache, limit_bytes=size) == 0
    assert prune_cache(cache, limit_bytes=size - 1) == 1
    assert not os.path.exists(srcs[0]) and not os.path.exists(srcs[0] + ".ovr")
    assert os.path.isfile(srcs[1]) and os.path.isfile(srcs[1] + ".ovr")
    assert prune_cache(cache, limit_bytes=0, keep=[srcs[1]]) == 0


def test_closing_the_view_while_its_overviews_are_built(qgis_app, qtbot, site, tmp_path):
    """The view goes away before its background overviews are ready: the task
    ends on its own and the finished overviews touch nothing of the view."""
    from rockphoto_plugin.gui import tasks
    from rockphoto_plugin.gui.photo_view import PhotoView

    v = PhotoView(site[0], EPOCH, cache_dir=str(tmp_path / "cache2"))
    v.overview_min_pixels = 1000
    assert v.show_photo(v.photo_names()[1]) and v._overview_tasks
    task = next(iter(v._overview_tasks.values()))
    v.close_store()
    v.deleteLater()
    process_deferred_deletes()
    qtbot.waitUntil(lambda: task not in tasks.running_tasks(), timeout=30000)
    assert task.outcome == "done"
