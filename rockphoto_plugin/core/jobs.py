"""File-level jobs shared by the command line and the Processing
algorithms: read the input files, run the engine, write the output folder."""
import math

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


def run_adjust(cameras, images, observations, out_dir, scalebars=None, control=None,
               datum=None, calib=DEFAULT_CALIB, sigma_px=0.1, feedback=None, reject=True,
               critical_value=4.0, split_by=None):
    """``adjust``: returns the summary (the content of summary.json)."""
    check_options(calib, sigma_px)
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
    files, summary = plan_from_design(d, design)
    files["summary.json"] = json_text(summary)
    write_folder(out_dir, files)
    if feedback is not None:
        feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    return summary
