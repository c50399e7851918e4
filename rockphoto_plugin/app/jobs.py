"""Typed jobs on a site (issue 9): a request in, a result object out,
progress and cancel through a callback — what the QGIS desktop runs in its
tasks and what the command line and Processing can share.  No Qt, no QGIS.

A ``feedback`` is any object with ``progress(fraction, text)`` and
``is_canceled()`` (see :class:`NoFeedback`).  A cancelled job raises
:class:`Cancelled` and writes nothing.
"""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from rockphoto_plugin.core.adjustment import adjust
from rockphoto_plugin.core.camera_model import DEFAULT_CALIB
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.core.jobs import check_options

from .site_store import open_site
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


class Cancelled(Exception):
    """The user cancelled the job; nothing was written."""


class NoFeedback:
    def progress(self, fraction, text=None):
        pass

    def is_canceled(self):
        return False


def _check_cancel(feedback):
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")


# --- adjustment of one epoch ---------------------------------------------------------------

@dataclass
class AdjustEpochRequest:
    site: str                              # site file
    epoch: str
    datum: Optional[str] = None            # inner-points, inner-all, control (None: auto)
    calib: str = DEFAULT_CALIB
    sigma_px: float = 0.1                  # where an observation has no sigma of its own
    reject: bool = True
    critical_value: float = 4.0
    split_by: Optional[str] = None         # camera, series, station: the split check


@dataclass
class AdjustEpochResult:
    run_id: int
    summary: dict
    result: object = None                  # the engine's AdjustmentResult
    warnings: List[str] = field(default_factory=list)


def adjust_epoch(request, feedback=None):
    """Adjust an epoch of a site and keep the result as a new run (one
    transaction, after the adjustment: a failed or cancelled run leaves the
    site as it was)."""
    feedback = feedback or NoFeedback()
    check_options(request.calib, request.sigma_px)
    with open_site(request.site) as site:
        net = site.network(request.epoch, request.sigma_px)
        _check_cancel(feedback)
        try:
            result = adjust(net, datum=request.datum, calib=request.calib,
                            reject=request.reject, critical_value=request.critical_value,
                            feedback=feedback, split_by=request.split_by)
        except AdjustmentError as exc:
            if feedback.is_canceled():
                raise Cancelled(str(exc)) from None
            raise
        _check_cancel(feedback)
        run = site.save_adjustment(request.epoch, result)
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    summary = result.summary()
    return AdjustEpochResult(run, summary, result, list(summary["warnings"]))


# --- a target clicked in a photo -----------------------------------------------------------

@dataclass
class ClickedTarget:
    col_px: float
    row_px: float
    sigma_px: float
    diameter_px: float
    polarity: str


def refine_click(gray, col, row, search_px=30.0, polarity="auto", max_diameter_px=60.0):
    """The sub-pixel centre of the target nearest a click: the engine's
    detector (seed 4.1.1) run on a window around (col, row); the target
    whose centre lies within ``search_px`` of the click, nearest first.
    None when there is none (the caller may then keep the click itself)."""
    from rockphoto_plugin.core.targets.detection import detect_targets
    h, w = gray.shape[:2]
    half = int(np.ceil(search_px + max_diameter_px))
    c0, r0 = int(max(0, np.floor(col) - half)), int(max(0, np.floor(row) - half))
    c1, r1 = int(min(w, np.floor(col) + half + 1)), int(min(h, np.floor(row) + half + 1))
    if c1 - c0 < 16 or r1 - r0 < 16:
        return None
    window = np.ascontiguousarray(gray[r0:r1, c0:c1])
    best = None
    for pol in (("bright", "dark") if polarity == "auto" else (polarity,)):
        ts = detect_targets(window, pol, max_diameter_px=max_diameter_px)
        if not len(ts):
            continue
        cc = np.where(np.isfinite(ts.col_ellipse), ts.col_ellipse, ts.col) + c0
        rr = np.where(np.isfinite(ts.row_ellipse), ts.row_ellipse, ts.row) + r0
        d = np.hypot(cc - col, rr - row)
        k = int(np.argmin(d))
        if d[k] <= search_px and (best is None or d[k] < best[0]):
            best = (d[k], ClickedTarget(float(cc[k]), float(rr[k]), float(ts.sigma[k]),
                                        float(ts.diameter[k]), pol))
    return None if best is None else best[1]
