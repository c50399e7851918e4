"""The run log of the adjustment algorithms: a summary as a few readable,
translated lines (not raw dicts and lists)."""
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.app.run_report import sigma_columns
from rockphoto_plugin.core.messages import stored_warnings
from rockphoto_plugin.gui.engine_messages import localize


def summary_lines(s):
    """(information lines, warning lines) of an adjustment summary."""
    translate = QCoreApplication.translate
    nan = float("nan")
    info = []
    line = translate("RockPhotoReport",
                     "σ0 {0:.3f} ({1:.4f} px), RMS {2:.4f} px, {3} iterations").format(
        s.get("sigma0", nan), s.get("sigma0_px", nan), s.get("rms_px", nan),
        s.get("iterations", 0))
    if not s.get("converged", True):
        line += " " + translate("RockPhotoReport", "(not converged)")
    info.append(line)
    values, unit = sigma_columns([s.get(k, nan)
                                  for k in ("sigma_X", "sigma_Y", "sigma_Z", "sigma_XYZ")],
                                 s.get("scale_defined", True))
    if unit is None:            # no scale: the network's own units, no mm or µm
        unit = translate("RockPhotoReport", "(scale arbitrary: no scale bar or control)")
    line = translate("RockPhotoReport",
                     "Internal precision σX {0}  σY {1}  σZ {2}  σXYZ {3} {4}").format(
        *values, unit)
    info.append(line)
    info.append(translate("RockPhotoReport", "Datum {0}; redundancy {1}; {2} observations").format(
        s.get("datum", ""), s.get("redundancy", ""), s.get("observations", "")))
    if s.get("datum_points") is not None:
        info.append(translate("RockPhotoReport",
                              "{0} well-determined targets define the datum").format(
            len(s["datum_points"])))
    for r in s.get("rejected") or []:
        info.append(translate("RockPhotoReport",
                              "Rejected: photo {0}, target {1} (w = {2:.1f})").format(
            r["image"], r["target"], r["w"]))
    return info, [localize(w) for w in stored_warnings(s)]


def push_summary(feedback, summary):
    info, warnings = summary_lines(summary)
    for line in info:
        feedback.pushInfo(line)
    for line in warnings:
        feedback.pushWarning(line)
