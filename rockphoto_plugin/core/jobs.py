"""File-level jobs shared by the command line and the Processing
algorithms: read the input files, run the engine, write the output folder."""
import math
import os

from .adjustment import adjust
from .camera_model import DEFAULT_CALIB, parse_calib
from .errors import InputError
from .project_files import read_network
from .outputs import json_text, write_folder
from .results_files import adjustment_files
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of


def check_options(calib=DEFAULT_CALIB, sigma_px=0.1):
    """InputError naming ``--calib`` or ``--sigma-px`` when it is bad."""
    try:
        parse_calib(calib)
    except ValueError as exc:
        raise InputError(message_of(exc), field="--calib") from None
    if not (sigma_px > 0 and math.isfinite(sigma_px)):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be a positive number")), field="--sigma-px")


#: files of a ``pipeline`` result that ``adjust`` does not write (matching.json marks one)
PIPELINE_ONLY_FILES = ("observations.csv", "scalebars.csv", "matching.json")


def _same_file(a, b):
    return b is not None and os.path.exists(b) and os.path.samefile(a, b)


def check_not_a_pipeline_result(out_dir, observations, scalebars=None):
    """InputError when ``out_dir`` holds an earlier pipeline's result whose
    observations, scale bars or matching report this adjustment would leave
    beside its own results (the folder would then mix two runs).  Adjusting
    that folder's own ``observations.csv`` (and ``scalebars.csv``) into it
    again is allowed: the files then belong together."""
    present = [n for n in PIPELINE_ONLY_FILES if os.path.isfile(os.path.join(out_dir, n))]
    if "matching.json" not in present:
        return
    own = {"observations.csv": observations, "scalebars.csv": scalebars}
    if _same_file(os.path.join(out_dir, "observations.csv"), observations):
        own["matching.json"] = os.path.join(out_dir, "matching.json")
    foreign = [n for n in present if not _same_file(os.path.join(out_dir, n), own.get(n))]
    if foreign:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "holds an earlier pipeline's result ({files}) that this "
            "adjustment would not replace, so the folder would mix two runs: give another "
            "--out, or that folder's observations.csv as --observations"),
            files=", ".join(foreign)), path=out_dir, field="--out")


#: files of an ``adjust`` result that ``plan`` does not write
ADJUSTMENT_ONLY_FILES = ("cameras.csv", "images.csv", "residuals.csv")


def check_not_an_adjustment_result(out_dir):
    """InputError when ``out_dir`` holds an adjustment's result (its
    residuals.csv marks one): a pre-analysis written there would replace its
    points and summary and leave its cameras, photos and residuals beside
    them, a folder that reads as one run but holds two."""
    if not os.path.isfile(os.path.join(out_dir, "residuals.csv")):
        return
    present = [n for n in ADJUSTMENT_ONLY_FILES if os.path.isfile(os.path.join(out_dir, n))]
    raise InputError(Message(QT_TRANSLATE_NOOP(
        "EngineMessages", "holds an adjustment's result ({files}) that this pre-analysis "
        "would not replace, so the folder would mix two runs: give another --out"),
        files=", ".join(present)), path=out_dir, field="--out")


def run_adjust(cameras, images, observations, out_dir, scalebars=None, control=None,
               datum=None, calib=DEFAULT_CALIB, sigma_px=0.1, feedback=None, reject=True,
               critical_value=4.0, split_by=None):
    """``adjust``: returns the summary (the content of summary.json)."""
    check_options(calib, sigma_px)
    check_not_a_pipeline_result(out_dir, observations, scalebars)
    net = read_network(cameras, images, observations, scalebars, control, sigma_px)
    result = adjust(net, datum=datum, calib=calib, reject=reject,
                    critical_value=critical_value, feedback=feedback, split_by=split_by)
    write_folder(out_dir, adjustment_files(result))
    if feedback is not None:
        feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    return result.summary()


def run_plan(design, out_dir, feedback=None):
    """``plan``: network pre-analysis of a design file (JSON)."""
    from .preanalysis import plan_from_design, read_design
    d = read_design(design)
    check_not_an_adjustment_result(out_dir)
    files, summary = plan_from_design(d, design)
    files["summary.json"] = json_text(summary)
    write_folder(out_dir, files)
    if feedback is not None:
        feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    return summary
