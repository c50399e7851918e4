"""The report's plots as SVG files (matplotlib, text drawn as outlines in a
Japanese-capable font, so that no viewer needs the font): the displacement
time series of the moved targets with the thresholds and ±2σ, the inverse
velocity with the forecast and its interval (Fukuzono), and the face-view
displacement vectors."""
import glob
import os

import numpy as np

from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP

_FONT_FILES = ("/usr/share/fonts/opentype/noto/NotoSansCJK-Regular.ttc",
               "/usr/share/fonts/opentype/noto/NotoSansCJKjp-Regular.otf")
_FONT = None


def _pyplot():
    """matplotlib without a display, with Noto Sans CJK JP when installed."""
    global _FONT
    import matplotlib
    matplotlib.use("Agg", force=False)
    from matplotlib import font_manager, pyplot
    if _FONT is None:
        _FONT = "DejaVu Sans"
        files = [f for f in _FONT_FILES if os.path.isfile(f)] or sorted(
            glob.glob("/usr/share/fonts/**/NotoSansCJK*Regular*", recursive=True))
        for f in files:
            try:
                font_manager.fontManager.addfont(f)
                _FONT = "Noto Sans CJK JP"
                break
            except (OSError, RuntimeError, ValueError):
                continue
    matplotlib.rcParams.update({"font.family": [_FONT, "DejaVu Sans"], "font.size": 8,
                                "svg.fonttype": "path", "axes.unicode_minus": False})
    return pyplot


def _figure(size_mm):
    plt = _pyplot()
    w, h = size_mm
    fig = plt.figure(figsize=(w / 25.4, h / 25.4))
    return plt, fig


def _save(plt, fig, path):
    fig.tight_layout()
    fig.savefig(path, format="svg")
    plt.close(fig)
    return path


def _days(dates):
    t0 = dates[0]
    return np.array([(d - t0).total_seconds() / 86400.0 for d in dates])


def series_plot(content, tr, size_mm, path):
    """Displacement of every moved target against time, ±2σ bars, the rules'
    displacement thresholds as dashed lines."""
    plt, fig = _figure(size_mm)
    ax = fig.add_subplot(111)
    for t, pts in content.series.items():
        pts = [p for p in pts if p[0] is not None]
        if not pts:
            continue
        dates = [p[0].astimezone() for p in pts]
        d = np.array([p[1] for p in pts])
        s = np.array([p[2] for p in pts])
        ax.errorbar(dates, d, yerr=2 * s, marker="o", ms=3, capsize=2, lw=1, label=t)
    for thr in content.thresholds_mm:
        ax.axhline(thr, ls="--", lw=0.8, color="0.4")
        ax.annotate(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "threshold {value} mm")).format(
            value="%g" % thr), (0.01, thr), xycoords=("axes fraction", "data"),
            fontsize=6, color="0.3", va="bottom")
    ax.set_ylabel(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "displacement (mm)")))
    ax.set_xlabel(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "date")))
    ax.set_title(tr(QT_TRANSLATE_NOOP("RockPhotoReport",
                                      "Displacement of the moved targets (bars: ±2σ)")),
                 fontsize=8)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6, ncol=4, loc="upper left")
    fig.autofmt_xdate()
    return _save(plt, fig, path)


def inverse_velocity_plot(content, tr, size_mm, path):
    """1/v of the fastest moved target; the forecast line and its interval
    when the series accelerates."""
    plt, fig = _figure(size_mm)
    ax = fig.add_subplot(111)
    dates = [p[0].astimezone() for p in content.inverse_velocity]
    iv = [p[1] for p in content.inverse_velocity]
    ax.plot(dates, iv, "o-", ms=3, lw=1, label=content.forecast_target)
    fc = content.forecast or {}
    if fc.get("accelerating") and fc.get("origin") is not None:
        import datetime as _dt
        t0 = fc["origin"]

        def at(days):
            return (t0 + _dt.timedelta(days=float(days))).astimezone()
        ax.plot([dates[0], at(fc["failure_time"])], [iv[0], 0.0], "--", lw=0.8, color="C3",
                label=tr(QT_TRANSLATE_NOOP("RockPhotoReport", "forecast")))
        if fc.get("lower") is not None and fc.get("upper") is not None:
            ax.axvspan(at(fc["lower"]), at(fc["upper"]), color="C3", alpha=0.15,
                       label=tr(QT_TRANSLATE_NOOP("RockPhotoReport", "forecast interval")))
    ax.set_ylim(bottom=0)
    ax.set_ylabel(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "inverse velocity (day/mm)")))
    ax.set_title(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "Inverse velocity")), fontsize=8)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=6)
    fig.autofmt_xdate()
    return _save(plt, fig, path)


def vector_plot(content, tr, size_mm, path):
    """The latest epoch's displacement vectors in the face view (along the
    face, up the dip), the moved targets in red, with a key arrow."""
    build = content.layers
    lyr = build.layer("face_displacements") if build is not None else None
    tl = build.layer("face_targets") if build is not None else None
    latest = content.latest.label
    plt, fig = _figure(size_mm)
    ax = fig.add_subplot(111)
    pos, vec, sig, names = [], [], [], []
    for g, a in lyr.features:
        if a.get("epoch_to") != latest:
            continue
        start = np.asarray(g[0], float)
        pos.append(start[:2])
        vec.append([1e3 * a["dx_m"], 1e3 * a["dy_m"]])
        sig.append(bool(a.get("significant")))
        names.append(a["target"])
    pos, vec, sig = np.array(pos), np.array(vec), np.array(sig, bool)
    if tl is not None:
        xy = np.array([np.asarray(g, float)[:2] for g, a in tl.features
                       if a.get("epoch") == content.reference.label])
        if len(xy):
            ax.plot(xy[:, 0], xy[:, 1], ".", ms=2, color="0.6")
    largest = float(np.max(np.hypot(vec[:, 0], vec[:, 1]))) if len(vec) else 1.0
    key = float("%.1g" % max(largest, 1e-3))
    extent = np.ptp(pos, axis=0).max() if len(pos) else 1.0
    scale = key / (0.12 * extent)                      # mm per metre of the plot
    if len(pos):
        q = ax.quiver(pos[:, 0], pos[:, 1], vec[:, 0], vec[:, 1], angles="xy",
                      scale_units="xy", scale=scale, width=0.004,
                      color=["C3" if s else "0.45" for s in sig])
        ax.quiverkey(q, 0.80, 1.02, key, "%g mm" % key, labelpos="E", coordinates="axes",
                     color="C3", fontproperties={"size": 7})
        ax.update_datalim(np.vstack([pos, pos + vec / scale]))   # the arrows' tips too
        ax.autoscale_view()
    for p, n, s in zip(pos, names, sig):
        if s:
            ax.annotate(n, p, fontsize=6, xytext=(2, 2), textcoords="offset points")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "along the face (m)")))
    ax.set_ylabel(tr(QT_TRANSLATE_NOOP("RockPhotoReport", "up the face (m)")))
    ax.set_title(tr(QT_TRANSLATE_NOOP("RockPhotoReport",
                                      "Displacement vectors, face view (red: significant)")),
                 fontsize=8, loc="left")
    ax.grid(True, lw=0.3)
    return _save(plt, fig, path)
