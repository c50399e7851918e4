"""The engine's messages shown translated (issues 9, 16.9): every message
the engine really produces in these runs carries its template, and with the
Japanese translation it comes out in Japanese with its names and numbers;
so does a run's warning stored in the site and read back."""
import os

import numpy as np
import pytest

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "slope")


def _engine_messages():
    """Warnings and errors of real runs: the slope example with a one-ray
    target, a weak photo, one scale bar, a wrong bar, control (wrong,
    weak, with an inner datum), a far point; contradicting bars, collinear
    control."""
    from rockphoto_plugin.core import simulate
    from rockphoto_plugin.core.adjustment import adjust
    from rockphoto_plugin.core.control import check_geometry
    from rockphoto_plugin.core.errors import AdjustmentError
    from rockphoto_plugin.core.messages import message_of
    from rockphoto_plugin.core.network import ScaleBar
    from rockphoto_plugin.core.project_files import read_network

    out = []
    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
    net = read_network(*files)
    j = net.image_names.index("IMG_007")
    keep = np.ones(net.n_obs, bool)
    keep[np.flatnonzero(net.obs_image == j)[4:]] = False
    net = net.subset(keep)
    net.target_names = list(net.target_names) + ["TLONE"]          # seen once
    net.obs_image = np.r_[net.obs_image, 0]
    net.obs_target = np.r_[net.obs_target, net.n_targets - 1]
    net.obs_px = np.vstack([net.obs_px, [3000.0, 2000.0]])
    net.obs_sigma_px = np.r_[net.obs_sigma_px, 0.1]
    res = adjust(net)
    out += res.warnings

    sim = simulate.slope(seed=11, n_targets=50, n_stations=4, n_scalebars=0)
    p = sim.true_points
    order = np.argsort(p[:, 0])
    pairs = [(int(order[k]), int(order[-1 - k])) for k in range(3)]

    def bars(lengths):
        n2 = sim.network.subset(np.ones(sim.network.n_obs, bool))
        n2.scalebars = [ScaleBar(a, b, float(np.linalg.norm(p[a] - p[b])) if L is None else L,
                                 0.001) for (a, b), L in zip(pairs, lengths)]
        return n2
    out += adjust(bars([None])).warnings
    out += adjust(bars([None, None, 30.0])).warnings
    n2 = bars([None, None])
    n2.scalebars.append(ScaleBar(pairs[0][0], pairs[0][1], 50.0, 0.001))
    n2.scalebars = n2.scalebars[:1] + n2.scalebars[2:]
    try:
        adjust(n2)
    except AdjustmentError as exc:
        out.append(message_of(exc))

    def control(idx, offsets=None, datum=None):
        n3 = sim.network.subset(np.ones(sim.network.n_obs, bool))
        n3.control_target = np.asarray(idx)
        n3.control_xyz = p[idx] + np.asarray(offsets if offsets is not None else 0.0)
        n3.control_sigma = np.full((len(idx), 3), 0.001)
        return adjust(n3, datum=datum).warnings
    corners = [int(np.argmin(p[:, 0] + p[:, 1])), int(np.argmax(p[:, 0] + p[:, 1])),
               int(np.argmin(p[:, 0] - p[:, 1])), int(np.argmax(p[:, 0] - p[:, 1])),
               int(np.argmin(np.linalg.norm(p - p.mean(0), axis=1)))]
    out += control(corners, [[0, 0, 0], [0, 0, 0], [1.0, 0, 0], [0, 0, 0], [0, 0, 0]])
    out += control(corners, datum="inner-points")
    a, b = int(order[0]), int(order[-1])
    u = (p[b] - p[a]) / np.linalg.norm(p[b] - p[a])
    lat = np.linalg.norm(np.cross(p - p[a], u), axis=1)
    lat[[a, b]] = np.inf
    out += control([a, b, int(np.argmin(lat))])
    try:
        check_geometry(["A", "B", "C"], np.array([[0, 0, 0], [20, 0.001, 0], [40, 0, 0.0]]))
    except AdjustmentError as exc:
        out.append(message_of(exc))
    c = sim.true_eo[[3, 4, 6], :3].mean(0)
    far = simulate.with_target(sim.network, sim.true_eo, c + 60 * (p.mean(0) - c), [3, 4, 6],
                               "FAR")
    out += adjust(far).warnings

    from rockphoto_plugin.core import adjustment as adjustment_mod
    from rockphoto_plugin.core.rotation import rotation_matrix
    panel = simulate.panel(seed=0, n_scalebars=0)
    eo = panel.true_eo
    for photos in ([5, 6], [0, 1]):      # parallel rays; no approximation at all
        view = -rotation_matrix(*eo[photos, 3:].T)[:, 2, :].mean(axis=0)
        inf = simulate.with_target(panel.network, eo, eo[photos, :3].mean(0) + 1e7 * view,
                                   photos, "INF", 0.02, np.random.default_rng(1))
        out += adjust(inf).warnings
    options = adjustment_mod.Options
    adjustment_mod.Options = lambda **kw: options(max_iterations=1, **kw)
    try:
        out += adjust(panel.network).warnings
    finally:
        adjustment_mod.Options = options
    return out


@pytest.fixture(scope="module")
def messages():
    return _engine_messages()


@pytest.fixture
def japanese(qgis_app):
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.translation import translation_file

    tr = QTranslator()
    assert tr.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(tr)
    yield
    QCoreApplication.removeTranslator(tr)


def test_every_real_message_carries_its_template(messages):
    from rockphoto_plugin.core.messages import Message, MessageList
    assert len(messages) > 15
    plain = [m for m in messages if not isinstance(m, (Message, MessageList))]
    assert not plain, plain


def _japanese(text):
    return any(ord(ch) > 0x3000 for ch in text)


def test_messages_come_out_in_japanese(japanese, messages):
    from rockphoto_plugin.gui.engine_messages import localize
    for m in messages:
        text = localize(m)
        assert text != m and _japanese(text), (m, text)
        # names and numbers carried over
        for quoted in [q for q in m.split("'")[1::2] if q and " " not in q]:
            assert quoted in text, (quoted, text)


def test_without_a_translator_the_engine_words_stay(qgis_app, messages):
    from rockphoto_plugin.gui.engine_messages import localize
    assert [localize(m) for m in messages] == [str(m) for m in messages]


def test_a_stored_runs_warnings_come_back_in_japanese(japanese, tmp_path):
    """A run's warnings stored in the site keep their templates: read back
    (the results panel's report) they are translated too."""
    from rockphoto_plugin.app.run_report import load_report
    from rockphoto_plugin.app.site_store import create_site, import_project_files, open_site
    from rockphoto_plugin.core.adjustment import adjust
    from rockphoto_plugin.gui.engine_messages import localize

    files = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations")]
    site = create_site(tmp_path / "site.gpkg", "A")
    try:
        import_project_files(site, "2026-10", *files)
        net = site.network("2026-10")
        net.target_names = list(net.target_names) + ["TLONE"]          # seen once
        net.obs_image = np.r_[net.obs_image, 0]
        net.obs_target = np.r_[net.obs_target, net.n_targets - 1]
        net.obs_px = np.vstack([net.obs_px, [3000.0, 2000.0]])
        net.obs_sigma_px = np.r_[net.obs_sigma_px, 0.1]
        res = adjust(net)
        assert any("TLONE" in w for w in res.warnings)
        site.save_adjustment("2026-10", res)
    finally:
        site.close()
    store = open_site(tmp_path / "site.gpkg")
    try:
        report = load_report(store, "2026-10")
    finally:
        store.close()
    lone = [w for w in report.warnings if "TLONE" in w]
    assert lone and hasattr(lone[0], "template"), report.warnings
    text = localize(lone[0])
    assert _japanese(text) and "TLONE" in text, text


def test_bad_input_keeps_its_place_and_is_translated(qgis_app, tmp_path):
    """An InputError keeps its file and line; its field and problem come out
    in Japanese (issue 9: error messages translated)."""
    from qgis.PyQt.QtCore import QCoreApplication, QTranslator

    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.project_files import read_cameras
    from rockphoto_plugin.gui.engine_messages import localize
    from rockphoto_plugin.translation import translation_file

    bad = tmp_path / "cameras.csv"
    bad.write_text("camera,width_px,height_px,pixel_size_mm,c_mm\nC,6000,4000,abc,18\n")
    with pytest.raises(InputError) as e:
        read_cameras(str(bad))
    assert localize(e.value) == str(e.value)          # no translator: the engine's words
    tr = QTranslator()
    assert tr.load(translation_file("ja_JP"))
    QCoreApplication.installTranslator(tr)
    try:
        text = localize(e.value)
        assert text.startswith("%s:2: " % bad)
        assert "項目 'pixel_size_mm'" in text and "'abc' は数値ではありません" in text, text
        assert localize("something the patterns do not know") == \
            "something the patterns do not know"
    finally:
        QCoreApplication.removeTranslator(tr)
