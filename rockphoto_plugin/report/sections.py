"""The report's sections, each filled from the numbers of a
:class:`app.report_content.ReportContent` (issue 18): the cover with the
title block and the summary in plain words, the maps, the tables (seed
Tables 5.2.1, 5.2.2, displacements, alerts), the plots, the method and
quality notes, the appendix.  Every fixed text is a ``QT_TRANSLATE_NOOP``
of the context ``RockPhotoReport``; ``rep.t`` translates it."""
import os
import statistics

from qgis.core import QgsLayoutSize
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP

from rockphoto_plugin.app.run_report import format_model_length

from . import layout as L
from . import plots as plot_files

DATUMS = {
    "inner-points": QT_TRANSLATE_NOOP("RockPhotoReport",
                                      "free network, inner constraints on the datum targets"),
    "inner-all": QT_TRANSLATE_NOOP("RockPhotoReport",
                                   "free network, inner constraints on all targets"),
    "control": QT_TRANSLATE_NOOP("RockPhotoReport", "control points"),
}


def _datum(rep, run):
    text = rep.t(DATUMS[run.datum]) if run.datum in DATUMS else run.datum or "—"
    if run.datum_count:
        text += rep.t(QT_TRANSLATE_NOOP("RockPhotoReport", " ({n} targets)")).format(
            n=run.datum_count)
    return text


def _scale(rep, run):
    if run.scalebars:
        return rep.t(QT_TRANSLATE_NOOP("RockPhotoReport", "{n} scale bar(s)")).format(
            n=len(run.scalebars))
    if run.datum == "control":
        return rep.t(QT_TRANSLATE_NOOP("RockPhotoReport", "control points"))
    if run.scale_defined:
        return rep.t(QT_TRANSLATE_NOOP("RockPhotoReport", "defined"))
    return rep.t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                   "scale arbitrary (no scale bar or control point)"))


def _level_text(rep, level):
    row = rep.content.level_row(level)
    state = row.get("state_ja" if rep.tr.lang == "ja" else "state_en", "")
    return "%s（%s）" % (level, state) if rep.tr.lang == "ja" and state else \
        ("%s (%s)" % (level, state) if state else str(level))


def _action(rep, level):
    row = rep.content.level_row(level)
    return row.get("action_ja" if rep.tr.lang == "ja" else "action_en", "")


def _epoch_name(run):
    return run.name or run.label


# --- cover -------------------------------------------------------------------------------
def cover(rep):
    c, t, tr = rep.content, rep.t, rep.tr
    title = rep.item("title")
    title.setText(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Rock slope monitoring report")))
    ref, latest = c.reference, c.latest
    dates = tr.date(latest.date) if ref is latest else "%s – %s" % (tr.date(ref.date),
                                                                    tr.date(latest.date))
    epochs = _epoch_name(latest) if ref is latest else "%s → %s" % (_epoch_name(ref),
                                                                   _epoch_name(latest))
    cams = sorted({cam for r in c.epochs for cam in r.cameras})
    weather = [("%s: %s" % (_epoch_name(r), r.weather)) for r in c.epochs if r.weather]
    rows = [
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Site")), c.site),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Client")), c.client or "—"),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Surveyor / operator")), c.surveyor or "—"),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Epochs")), "%s (%s)" % (epochs, dates)),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Weather")), "; ".join(weather) or "—"),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Camera(s) and lens")),
         tr.join(cams) if cams else "—"),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Software")), c.software),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Coordinate reference system")),
         "%s (%s)" % (c.crs_name, c.crs) if c.crs and c.georef_rms_mm is not None else
         t(QT_TRANSLATE_NOOP("RockPhotoReport", "face view only (not georeferenced)"))),
        (t(QT_TRANSLATE_NOOP("RockPhotoReport", "Date of issue")), tr.date_time(c.issued)),
    ]
    L.fill_table(rep.layout, "title_block", None, rows, size=9.0, widths=[45.0, 0])
    L.fill_table(rep.layout, "signatures",
                  [t(QT_TRANSLATE_NOOP("RockPhotoReport", "Prepared")),
                   t(QT_TRANSLATE_NOOP("RockPhotoReport", "Checked"))], [["\u00a0", "\u00a0"]],
                  heights=[18.0], size=9.0, widths=[32.0, 32.0])
    summary = rep.item("summary")
    if summary is not None:
        head = t(QT_TRANSLATE_NOOP("RockPhotoReport", "Summary"))
        text = head + "\n" + "\n".join("・" + s if tr.lang == "ja" else "• " + s
                                       for s in summary_sentences(rep))
        fnt = L.font(9.5)
        summary.setFont(fnt)
        width = summary.sizeWithUnits().width()
        lines = L.wrap_text(text, fnt, width - 2.0)
        summary.setText("\n".join(lines))
        summary.setMarginX(0)
        summary.setMarginY(0)
        needed = L.QgsLayoutUtils.fontHeightMM(fnt) * 1.25 * len(lines) + 2.0
        page_h = rep.layout.pageCollection().page(0).pageSize().height()
        top = summary.pagePositionWithUnits().y()
        room = page_h - L.MARGIN_MM - 10.0 - top
        summary.attemptResize(QgsLayoutSize(width, min(max(needed, 10.0), room)))


def _no_scale_sentence(rep, run):
    """What a run without scale means for the reader, in plain words."""
    return rep.t(QT_TRANSLATE_NOOP(
        "RockPhotoReport", "Scale arbitrary: epoch {epoch} had no scale bar and no control "
                           "point, so its lengths and σ are in the network's own arbitrary "
                           "unit, not in mm, and no displacement in mm can be derived from "
                           "it. Measure a scale bar or control points and adjust again.")).format(
        epoch=_epoch_name(run))


def summary_sentences(rep):
    """The summary in plain words (level, actions, moved targets, the largest
    displacement, the forecast, what the survey can detect)."""
    c, t, tr = rep.content, rep.t, rep.tr
    out = []
    if not c.compared:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "One epoch only: this report gives its precision; "
                               "displacements need a second epoch.")))
        run = c.latest
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "Epoch {epoch}: {targets} targets, σ0 = {s0}.")).format(
            epoch=_epoch_name(run), targets=run.targets, s0=tr.number(run.sigma0, 3)))
        if not run.scale_defined:
            out.append(_no_scale_sentence(rep, run))
        return out
    out.append(t(QT_TRANSLATE_NOOP(
        "RockPhotoReport", "Management level of the latest epoch ({epoch}): {level}.")).format(
        epoch=_epoch_name(c.latest), level=_level_text(rep, c.level)))
    action = _action(rep, c.level)
    if action:
        out.append(t(QT_TRANSLATE_NOOP("RockPhotoReport", "What it asks for: {action}"))
                   .format(action=action))
    moved = c.moved
    if moved:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "{n} of {m} targets moved significantly: {targets}.")).format(
            n=len(moved), m=len(c.displacements), targets=tr.join(r.target for r in moved)))
    else:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "No target moved significantly ({m} targets tested).")).format(
            m=len(c.displacements)))
    big = c.largest
    if big is not None:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "Largest displacement: {target}, {d} (σ {sigma}).")).format(
            target=big.target, d=tr.mm(big.d_mm), sigma=tr.mm(big.sigma_mm)))
    fc = c.forecast
    if fc and fc.get("accelerating"):
        import datetime as _dt
        at = lambda days: tr.date(fc["origin"] + _dt.timedelta(days=float(days)))  # noqa
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "Failure-time forecast (inverse velocity, target {target}): "
                               "{date} (interval {lower} – {upper}).")).format(
            target=c.forecast_target, date=at(fc["failure_time"]), lower=at(fc["lower"]),
            upper=at(fc["upper"])))
    elif moved:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "No failure-time forecast: the inverse velocity needs at least "
                               "six epochs and a decreasing trend.")))
    mdd = [r.mdd_mm for r in c.displacements]
    if mdd:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "What the survey can detect: with the {test} test at α = "
                               "{alpha} ({familywise} over the targets), displacements "
                               "smaller than the minimal detectable displacement (MDD, "
                               "{low} – {high}, median {median}) cannot be told from "
                               "measurement noise: a target that did not move significantly "
                               "may still have moved by up to its MDD.")).format(
            test=c.test or "F", alpha="%g" % (c.alpha or 0.05), familywise=c.familywise or "—",
            low=tr.mm(min(mdd)), high=tr.mm(max(mdd)), median=tr.mm(statistics.median(mdd))))
    if c.cannot_support:
        out.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "The survey cannot support these alarm rules for some targets "
                               "(their thresholds are below its MDD): {rules}.")).format(
            rules=tr.join(c.cannot_support)))
    return out


# --- maps --------------------------------------------------------------------------------
def maps(rep):
    c, t = rep.content, rep.t
    exag = "%g" % c.layers.exaggeration
    for item_id, text in (("heading_maps", QT_TRANSLATE_NOOP("RockPhotoReport",
                                                             "Map: face view")),
                          ("heading_plan", QT_TRANSLATE_NOOP("RockPhotoReport",
                                                             "Map: plan view"))):
        if rep.item(item_id) is not None:
            rep.item(item_id).setText(t(text))
    arrows = t(QT_TRANSLATE_NOOP("RockPhotoReport", "Displacement (arrows ×{factor})")).format(
        factor=exag)
    strain = t(QT_TRANSLATE_NOOP("RockPhotoReport", "Area strain of the triangles"))
    targets = t(QT_TRANSLATE_NOOP("RockPhotoReport", "Targets"))
    face = rep.item("map_face")
    if face is not None:
        lyrs = [rep.vector_layer("face_displacements", arrows),
                rep.vector_layer("face_targets", targets),
                rep.vector_layer("face_strain", strain)]
        L.set_map(face, lyrs)
        leg = rep.item("legend_face")
        if leg is not None:
            L.set_legend(leg, face, lyrs, t(QT_TRANSLATE_NOOP(
                "RockPhotoReport", "Face view (m; arrows ×{factor})")).format(factor=exag))
    plan = rep.item("map_plan")
    georef = c.crs is not None and c.layers.layer("displacements") is not None
    if plan is not None and georef:
        lyrs = [rep.vector_layer("displacements", arrows),
                rep.vector_layer("targets", targets),
                rep.vector_layer("ts_points", t(QT_TRANSLATE_NOOP(
                    "RockPhotoReport", "Total-station points"))),
                rep.vector_layer("stations", t(QT_TRANSLATE_NOOP(
                    "RockPhotoReport", "Camera stations"))),
                rep.vector_layer("strain", strain)]
        from qgis.core import QgsCoordinateReferenceSystem
        L.set_map(plan, lyrs, QgsCoordinateReferenceSystem(c.crs))
        leg = rep.item("legend_plan")
        if leg is not None:
            L.set_legend(leg, plan, lyrs, t(QT_TRANSLATE_NOOP(
                "RockPhotoReport", "Plan view, {crs} (arrows ×{factor})")).format(
                crs=c.crs, factor=exag))
        if rep.item("north_arrow") is not None:
            L.set_north_arrow(rep.item("north_arrow"), plan)
        if rep.item("scalebar_plan") is not None:
            L.set_scalebar(rep.item("scalebar_plan"), plan)
    else:
        rep.drop("map_plan", "legend_plan", "north_arrow", "scalebar_plan")


# --- tables ------------------------------------------------------------------------------
def tables(rep, flow):
    c, t, tr = rep.content, rep.t, rep.tr
    flow.heading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Tables")), "heading_tables")
    flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                        "Precision of each epoch (cf. seed Table 5.2.1)")))
    rows = []
    for r in c.epochs:
        sx, sy, sz = (format_model_length(v, r.scale_defined) for v in r.sigma_xyz_m)
        rows.append([_epoch_name(r), tr.date(r.date), r.photos if r.photos else "—", r.targets,
                     tr.number(r.sigma0, 3), tr.px(r.image_error_px), sx, sy, sz,
                     _datum(rep, r), _scale(rep, r)])
    flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Epoch")),
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Date")),
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Photos")),
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Targets")), "σ0",
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Image error")), "σX", "σY", "σZ",
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Datum")),
                t(QT_TRANSLATE_NOOP("RockPhotoReport", "Scale"))], rows,
               ["l", "l", "r", "r", "r", "r", "r", "r", "r", "l", "l"], "table_precision",
               widths=[0, 0, 0, 0, 0, 0, 0, 0, 0, 38, 20], wrap=True)
    if any(not r.scale_defined for r in c.epochs):
        flow.label(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "σX σY σZ of an epoch without scale (scale arbitrary) are in its "
                               "network's own unit, not in mm.")), 8.0, gap=0.5)
    if c.ts_check:
        flow.subheading(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "Check against the total station (cf. seed Table 5.2.2)")))
        rows = [[r.target, tr.number(r.dE_mm, 1), tr.number(r.dN_mm, 1), tr.number(r.dH_mm, 1),
                 tr.number(r.d_mm, 1), tr.yes_no(r.outlier)] for r in c.ts_check]
        rows.append([t(QT_TRANSLATE_NOOP("RockPhotoReport", "RMS")), "", "", "",
                     tr.number(c.ts_rms_mm, 1), ""])
        flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Target")), "ΔE (mm)", "ΔN (mm)",
                    "ΔH (mm)", t(QT_TRANSLATE_NOOP("RockPhotoReport", "Distance (mm)")),
                    t(QT_TRANSLATE_NOOP("RockPhotoReport", "Outlier"))], rows,
                   ["l", "r", "r", "r", "r", "l"], "table_ts")
    if c.compared:
        flow.subheading(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "Displacements {reference} → {epoch} (moved targets first)"))
            .format(reference=_epoch_name(c.reference), epoch=_epoch_name(c.latest)))
        sig = t(QT_TRANSLATE_NOOP("RockPhotoReport", "significant"))
        not_sig = t(QT_TRANSLATE_NOOP("RockPhotoReport", "not significant"))
        rows = [[r.target, tr.number(r.d_mm, 1), tr.number(r.sigma_mm, 1),
                 tr.number(r.mdd_mm, 1), "%.2f / %.2f" % (r.test_value, r.critical),
                 sig if r.significant else not_sig, r.level] for r in c.displacements]
        flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Target")), "d (mm)", "σ (mm)",
                    "MDD (mm)", t(QT_TRANSLATE_NOOP("RockPhotoReport", "Test value / critical")),
                    t(QT_TRANSLATE_NOOP("RockPhotoReport", "Test")),
                    t(QT_TRANSLATE_NOOP("RockPhotoReport", "Level"))], rows,
                   ["l", "r", "r", "r", "r", "l", "l"], "table_displacements")
        flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                            "Alerts (seed Tables 5.1.1 and 5.1.2)")))
        if c.alerts:
            rows = [[a.target, a.rule, a.level, _action(rep, a.level)] for a in c.alerts]
            flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Target")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Rule")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Level")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Action"))],
                       rows, ["l", "l", "l", "l"], "table_alerts",
                       widths=[14, 34, 10, flow.width - 68], wrap=True)
        else:
            flow.label(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                           "No alarm rule fired: level I for every target.")))


# --- plots -------------------------------------------------------------------------------
def plots(rep):
    c, t = rep.content, rep.t
    heading = rep.item("heading_plots")
    if heading is not None:
        heading.setText(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Plots")))
    makers = (("plot_series", plot_files.series_plot, bool(c.series)),
              ("plot_inverse_velocity", plot_files.inverse_velocity_plot,
               len(c.inverse_velocity) >= 2),
              ("plot_vectors", plot_files.vector_plot,
               c.layers is not None and c.layers.layer("face_displacements") is not None))
    gone = []
    for item_id, make, has_data in makers:
        item = rep.item(item_id)
        if item is None:
            continue
        if not has_data:
            gone.append(item)
            continue
        size = item.sizeWithUnits()
        path = os.path.join(rep.layer_dir, item_id + ".svg")
        make(c, t, (size.width(), size.height()), path)
        item.setPicturePath(path)
        item.setResizeMode(item.Zoom)
    _close_gaps(rep, gone)


def _close_gaps(rep, gone):
    """Drop the plots without data and move the plots below each one up
    into its place (same page, overlapping columns)."""
    from qgis.core import QgsLayoutItemPicture, QgsLayoutPoint
    for item in sorted(gone, key=lambda i: -i.pagePositionWithUnits().y()):
        page, pos, size = item.page(), item.pagePositionWithUnits(), item.sizeWithUnits()
        x0, x1, bottom = pos.x(), pos.x() + size.width(), pos.y() + size.height()
        rep.layout.removeLayoutItem(item)
        below = [o for o in rep.layout.items() if isinstance(o, QgsLayoutItemPicture)
                 and o.page() == page and o.pagePositionWithUnits().y() >= bottom - 0.1
                 and o.pagePositionWithUnits().x() < x1
                 and o.pagePositionWithUnits().x() + o.sizeWithUnits().width() > x0]
        if not below:
            continue
        shift = min(o.pagePositionWithUnits().y() for o in below) - pos.y()
        for o in below:
            p = o.pagePositionWithUnits()
            o.attemptMove(QgsLayoutPoint(p.x(), p.y() - shift), page=page)


# --- method and quality ------------------------------------------------------------------
def method(rep, flow):
    c, t, tr = rep.content, rep.t, rep.tr
    flow.heading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Method and quality")), "heading_method")
    flow.label(t(QT_TRANSLATE_NOOP(
        "RockPhotoReport", "Each epoch was adjusted as a self-calibrating bundle adjustment of "
                           "its photos (collinearity equations, seed ch. 3); blunders were "
                           "rejected by data snooping. Epochs are compared after a "
                           "transformation onto the reference epoch's stable targets "
                           "(seed 5.3), each displacement tested against its own covariance.")))
    for run in c.epochs:
        flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Epoch {epoch} ({date})")).format(
            epoch=_epoch_name(run), date=tr.date(run.date)))
        parts = [t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "{photos} photos, {targets} targets, {observations} image "
                               "observations, redundancy {redundancy}.")).format(
            photos=run.photos or "—", targets=run.targets, observations=run.observations or "—",
            redundancy=run.redundancy if run.redundancy is not None else "—")]
        parts.append(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Datum: {datum}; scale: {scale}."))
                     .format(datum=_datum(rep, run), scale=_scale(rep, run)))
        parts.append(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                         "Self-calibration parameters: {params}.")).format(
            params=", ".join(run.free_params) if run.free_params else
            t(QT_TRANSLATE_NOOP("RockPhotoReport", "none (interior orientation held fixed)"))))
        parts.append(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "σ0 = {s0} (image error {px}); rejected observations: "
                               "{rejected}.")).format(
            s0=tr.number(run.sigma0, 3), px=tr.px(run.image_error_px),
            rejected=len(run.rejected)))
        if run.iterations is not None:
            parts.append(t(QT_TRANSLATE_NOOP(
                "RockPhotoReport", "{iterations} iterations, converged: {converged}.")).format(
                iterations=run.iterations, converged=tr.yes_no(run.converged)))
        if run.lens_model:
            parts.append(t(QT_TRANSLATE_NOOP(
                "RockPhotoReport", "Lens model '{model}': added parameter groups kept "
                                   "(significant in the data): {kept}.")).format(
                model=run.lens_model.get("model", ""),
                kept=", ".join(run.lens_model.get("kept") or []) or t(QT_TRANSLATE_NOOP(
                    "RockPhotoReport", "none"))))
        sc = run.split_check
        if sc:
            parts.append(t(QT_TRANSLATE_NOOP(
                "RockPhotoReport", "External precision check: two independent photo sets "
                                   "(split by {key}) adjusted alone agree on {n} targets to "
                                   "{ratio} times their stated σ; about 1 means the stated "
                                   "precision holds, above it the stated σ is optimistic by "
                                   "about that factor.")).format(
                key=sc.get("key", ""), n=sc.get("common_targets", "—"),
                ratio="%.2f" % float(sc.get("ratio"))))
        flow.label(" ".join(parts))
        if run.scalebars:
            rows = [[b.get("from", ""), b.get("to", ""), "%.4f" % float(b.get("length_m", 0)),
                     "%.4f" % float(b.get("adjusted_m", 0) or 0),
                     tr.number(1e3 * float(b.get("v_m", 0) or 0), 2)] for b in run.scalebars]
            flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Scale bar from")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "to")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Length (m)")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Adjusted (m)")), "v (mm)"],
                       rows, ["l", "l", "r", "r", "r"])
        if run.control_check:
            rows = [[str(k.get("target", "")), tr.number(1e3 * float(k.get("d_m", 0) or 0), 1)]
                    for k in run.control_check if isinstance(k, dict)]
            if rows:
                flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Control point")),
                            t(QT_TRANSLATE_NOOP("RockPhotoReport", "Difference (mm)"))],
                           rows, ["l", "r"])
        if run.warnings:
            flow.label(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Warnings of the run:")), 8.5,
                       True, 0.5)
            for w in run.warnings:
                flow.label("– " + tr.engine(w), 8.0, gap=0.5)
    if c.georef_rms_mm is not None:
        flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Georeferencing")))
        flow.label(t(QT_TRANSLATE_NOOP(
            "RockPhotoReport", "3D similarity onto {n} total-station targets ({targets}), "
                               "residual RMS {rms}; heights as given (no geoid model).")).format(
            n=len(c.georef_targets), targets=", ".join(c.georef_targets),
            rms=tr.mm(c.georef_rms_mm)))
    if c.warnings:
        flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Warnings of the comparison")))
        for w in c.warnings:
            flow.label("– " + tr.engine(w), 8.0, gap=0.5)


# --- appendix ----------------------------------------------------------------------------
def appendix(rep, flow):
    c, t, tr = rep.content, rep.t, rep.tr
    if not any(r.photo_rms or r.rejected or r.interior for r in c.epochs):
        return
    flow.heading(t(QT_TRANSLATE_NOOP("RockPhotoReport", "Appendix")), "heading_appendix")
    for run in c.epochs:
        name = _epoch_name(run)
        if run.photo_rms:
            flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                                "RMS of the residuals per photo, {epoch}"))
                            .format(epoch=name))
            flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Photo")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Observations")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Rejected")), "RMS (px)"],
                       [[p.photo, p.observations, p.rejected,
                         tr.number(p.rms_px, 4)] for p in run.photo_rms],
                       ["l", "r", "r", "r"])
        if run.rejected:
            flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                                "Rejected observations, {epoch}"))
                            .format(epoch=name))
            flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Photo")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Target")), "|v| (px)", "w"],
                       [[r.photo, r.target, tr.number(r.residual_px, 3),
                         tr.number(r.w, 2)] for r in run.rejected], ["l", "l", "r", "r"])
        if run.interior:
            flow.subheading(t(QT_TRANSLATE_NOOP("RockPhotoReport",
                                                "Camera parameters with σ, {epoch}"))
                            .format(epoch=name))
            fixed = t(QT_TRANSLATE_NOOP("RockPhotoReport", "fixed"))
            flow.table([t(QT_TRANSLATE_NOOP("RockPhotoReport", "Camera")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Parameter")),
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Value")), "σ",
                        t(QT_TRANSLATE_NOOP("RockPhotoReport", "Unit"))],
                       [[p.camera, p.param, "%.6g" % p.value,
                         "%.2g" % p.sigma if p.sigma is not None else fixed, p.unit]
                        for p in run.interior], ["l", "l", "r", "r", "l"])
