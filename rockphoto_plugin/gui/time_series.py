"""A target's displacement over the epochs, and a triangle's strain, as small
matplotlib windows (issue 10): opened when the surveyor clicks a target or a
triangle of the monitoring map.  They draw what they are given (rows read
from the site's layers by :mod:`rockphoto_plugin.app.monitoring_series`);
no computation here."""
from datetime import datetime

from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtWidgets import QDialog, QLabel, QVBoxLayout

from .results_panel import PLOT_FONTS

LEVEL_COLOURS = {"I": "#2e7d32", "II": "#f9a825", "III": "#ef6c00", "IV": "#c62828"}


def _when(row, k):
    date = row.get("date")
    if date:
        try:
            return datetime.fromisoformat(str(date)[:19])
        except ValueError:
            pass
    return k


class _PlotDialog(QDialog):
    def __init__(self, title, parent=None):
        super().__init__(parent)
        from matplotlib.backends.backend_qt5agg import FigureCanvasQTAgg
        from matplotlib.figure import Figure
        self.setWindowTitle(title)
        self.resize(660, 500)
        self.figure = Figure(figsize=(6.6, 4.4), dpi=100)
        self.canvas = FigureCanvasQTAgg(self.figure)
        self.caption = QLabel()
        self.caption.setWordWrap(True)
        lay = QVBoxLayout(self)
        lay.addWidget(self.canvas, 1)
        lay.addWidget(self.caption)


class TimeSeriesDialog(_PlotDialog):
    """``rows``: the target's displacement from the reference per epoch,
    oldest first, each with ``epoch``, ``date`` (ISO or None), ``d_mm``,
    ``sigma_mm``, ``mdd_mm``, ``significant``, ``level`` and the components
    ``de_mm``, ``dn_mm``, ``du_mm`` (map axes) when known."""

    def __init__(self, target, rows, reference="", parent=None):
        super().__init__(QCoreApplication.translate(
            "TimeSeriesDialog", "Target {} — displacement over time").format(target), parent)
        self.target, self.rows = target, list(rows)
        ax = self.figure.add_subplot(111)
        # the series starts at the reference epoch, where the displacement is 0 by definition
        x0 = _when({"date": self.rows[0].get("reference_date")}, 0) if self.rows else 0
        xs = [_when(r, k + 1) for k, r in enumerate(self.rows)]
        if isinstance(x0, int) != all(isinstance(x, int) for x in xs):
            x0, xs = 0, list(range(1, len(self.rows) + 1))       # dates missing: epoch order
        allx = [x0] + xs
        d = [0.0] + [r["d_mm"] for r in self.rows]
        s = [0.0] + [r.get("sigma_mm") or 0.0 for r in self.rows]
        ax.axhline(0.0, color="#9e9e9e", lw=0.8)
        # the MDD of the decision (family-wise when the targets were tested as a family)
        # as a band, one target's own MDD as a line: both named, so a significant point
        # below an MDD reads as what it is (detected, though not sure to be detected)
        mdd = [r.get("mdd_mm") for r in self.rows]
        single = [r.get("mdd_single_mm") for r in self.rows]
        self.mdd_labels = []
        if self.rows and all(m is not None for m in mdd):
            label = self.tr("MDD of the decision (all targets tested together)")
            ax.fill_between(allx, 0, [mdd[0]] + mdd, color="#bdbdbd", alpha=0.35, label=label)
            self.mdd_labels.append(label)
        if self.rows and all(m is not None for m in single) and \
                any(abs(a - b) > 1e-6 for a, b in zip(single, mdd) if b is not None):
            label = self.tr("MDD of this target tested alone")
            ax.plot(allx, [single[0]] + single, ":", color="#757575", lw=1.2, label=label)
            self.mdd_labels.append(label)
        ax.errorbar(allx, d, yerr=[2 * v for v in s], fmt="-", color="#37474f", lw=1.4,
                    capsize=4, label=self.tr("|d| ± 2σ"), zorder=3)
        ax.plot([x0], [0.0], "s", color="#616161", ms=6, zorder=4)
        for x, r in zip(xs, self.rows):
            colour = LEVEL_COLOURS.get(r.get("level"), "#37474f")
            ax.plot([x], [r["d_mm"]], "o", ms=8, mfc=colour if r.get("significant") else "white",
                    mec=colour, mew=1.8, zorder=5)
        for key, label, colour in (("de_mm", self.tr("east"), "#1565c0"),
                                   ("dn_mm", self.tr("north"), "#6a1b9a"),
                                   ("du_mm", self.tr("up"), "#00838f")):
            vals = [r.get(key) for r in self.rows]
            if self.rows and all(v is not None for v in vals):
                ax.plot(allx, [0.0] + vals, "--", lw=1.0, color=colour, label=label)
        if not isinstance(x0, int):
            self._date_axis(ax, allx)
        else:
            ax.set_xticks(allx)
            ax.set_xticklabels([self.rows[0].get("reference", "")] +
                               [r["epoch"] for r in self.rows])
        ax.set_ylabel(self.tr("displacement (mm)"), fontfamily=PLOT_FONTS)
        ax.set_title(self.tr("{t}: from reference epoch {r}").format(t=target, r=reference)
                     if reference else target, fontsize=10, fontfamily=PLOT_FONTS)
        ax.grid(True, alpha=0.3)
        # the legend below the plot: it never hides a line
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=3,
                  prop={"family": PLOT_FONTS, "size": 8}, frameon=False)
        self.figure.tight_layout()
        if self.rows:
            last = self.rows[-1]
            self.caption.setText(self.tr(
                "Latest ({e}): |d| = {d:.2f} mm, σ = {s:.2f} mm, {sig}; management level "
                "{lvl}. Filled markers: significant.").format(
                e=last["epoch"], d=last["d_mm"], s=last.get("sigma_mm") or 0.0,
                sig=self.tr("significant") if last.get("significant")
                else self.tr("not significant"), lvl=last.get("level") or "–"))
            if self.mdd_labels:
                self.caption.setText(self.caption.text() + " " + self.tr(
                    "MDD: the displacement the test detects with 80 % certainty in the "
                    "least favourable direction; a smaller one can still be significant."))
        self.canvas.draw()

    def _date_axis(self, ax, dates):
        """Ticks at the epochs (a few) or at months (many), labelled in the
        user's language ("1 Nov 2026" / "2026年11月1日")."""
        import matplotlib.dates as mdates
        if len(dates) <= 8:
            ticks = list(dates)
            pattern = self.tr("d MMM yyyy")
        else:
            nums = mdates.AutoDateLocator(minticks=3, maxticks=7).tick_values(
                min(dates), max(dates))
            ticks = [mdates.num2date(x).replace(tzinfo=None) for x in nums]
            pattern = self.tr("MMM yyyy")
        ax.set_xticks(ticks)
        ax.set_xticklabels([date_label(t, pattern) for t in ticks], fontfamily=PLOT_FONTS)
        if len(ticks) > 4:
            self.figure.autofmt_xdate()
        self.date_pattern = pattern


def _user_locale():
    from qgis.core import QgsSettings
    from qgis.PyQt.QtCore import QLocale
    return QLocale(str(QgsSettings().value("locale/userLocale", QLocale().name()) or "C"))


def date_label(when, pattern):
    """``when`` (datetime) as text in the user's locale, by a Qt date pattern
    ("d MMM yyyy"; translated, e.g. "yyyy年M月d日")."""
    from qgis.PyQt.QtCore import QDate
    return _user_locale().toString(QDate(when.year, when.month, when.day), pattern)


class StrainDialog(_PlotDialog):
    """``rows``: one triangle's strain per epoch, oldest first, each with
    ``epoch``, ``date``, ``area_strain``, ``sigma_area_strain``, ``e1``,
    ``e2``, ``gamma_max`` (dimensionless) and ``significant``; plotted in
    µstrain (10⁻⁶)."""

    def __init__(self, triangle, corners, rows, parent=None):
        super().__init__(QCoreApplication.translate(
            "StrainDialog", "Triangle {0} ({1}) — strain").format(triangle, "–".join(corners)),
            parent)
        self.rows = list(rows)
        ax = self.figure.add_subplot(111)
        xs = [_when(r, k + 1) for k, r in enumerate(self.rows)]
        u = 1e6
        ax.axhline(0.0, color="#9e9e9e", lw=0.8)
        ax.errorbar(xs, [u * r["area_strain"] for r in self.rows],
                    yerr=[2 * u * (r.get("sigma_area_strain") or 0) for r in self.rows],
                    fmt="o-", capsize=4, color="#37474f", label=self.tr("area strain ± 2σ"))
        for key, label, colour in (("e1", "ε1", "#c62828"), ("e2", "ε2", "#1565c0"),
                                   ("gamma_max", "γmax", "#6a1b9a")):
            vals = [r.get(key) for r in self.rows]
            if self.rows and all(v is not None for v in vals):
                ax.plot(xs, [u * v for v in vals], "--", lw=0.9, color=colour, label=label)
        ax.set_ylabel(self.tr("strain (10⁻⁶)"), fontfamily=PLOT_FONTS)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", prop={"family": PLOT_FONTS, "size": 8})
        self.figure.autofmt_xdate()
        self.figure.tight_layout()
        if self.rows:
            last = self.rows[-1]
            self.caption.setText(self.tr(
                "Latest ({e}): area strain {a:.0f} × 10⁻⁶ (σ {s:.0f}), {sig}.").format(
                e=last["epoch"], a=u * last["area_strain"],
                s=u * (last.get("sigma_area_strain") or 0),
                sig=self.tr("significant") if last.get("significant")
                else self.tr("not significant")))
        self.canvas.draw()
