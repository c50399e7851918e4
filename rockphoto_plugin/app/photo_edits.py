"""What the photo view shows and the edits it makes (issue 9), without Qt.

* The one place where pixel coordinates meet map coordinates: rows grow
  downwards, the map's y upwards (:func:`pixel_to_map`, :func:`map_to_pixel`).
* The marks of one photo: its observations with their status (coded,
  uncoded, clicked/edited, rejected in the latest run) and the residuals of
  the latest run (:func:`photo_marks`).
* Undoable edits of a site: each ``redo(store)`` / ``undo(store)`` is one
  transaction of the store, so a failed edit leaves the site as it was.
"""
import math
import re
from dataclasses import dataclass, replace
from typing import List, Optional

from .site_store import Observation, SiteError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

# --- pixel space ---------------------------------------------------------------------------
# rockphoto's pixel coordinates: (0, 0) at the centre of the top-left pixel, column to the
# right, row downwards.  QGIS shows a raster without georeferencing with its top-left
# corner at map (0, 0), one map unit a pixel and map y = -(row of the pixel edge).


def pixel_to_map(col, row):
    """Map (x, y) of a pixel position (col, row)."""
    return col + 0.5, -(row + 0.5)


def map_to_pixel(x, y):
    """Pixel (col, row) of a map position (x, y)."""
    return x - 0.5, -y - 0.5


def photo_map_extent(width_px, height_px):
    """(xmin, ymin, xmax, ymax) of a whole photo on the map."""
    return 0.0, -float(height_px), float(width_px), 0.0


# --- marks -------------------------------------------------------------------------------
STATUSES = ("coded", "uncoded", "manual", "rejected")


@dataclass
class Mark:
    target: str
    col: float
    row: float
    source: str
    kind: str
    status: str
    v_col: Optional[float] = None        # residual of the latest run (pixels)
    v_row: Optional[float] = None
    rejected: bool = False


def mark_status(obs, rejected=False):
    """rejected (in the latest run) > clicked/edited by hand > coded > uncoded."""
    if rejected:
        return "rejected"
    if obs.source in ("clicked", "edited"):
        return "manual"
    if obs.kind and obs.kind != "uncoded":
        return "coded"
    return "uncoded"


def latest_run(store, epoch):
    """The id of the epoch's latest adjustment run, or None."""
    runs = store.runs(epoch)
    return runs[-1]["id"] if runs else None


def photo_marks(store, epoch, photo, run=None):
    """[Mark] of one photo; ``run`` None takes the epoch's latest run."""
    if run is None:
        run = latest_run(store, epoch)
    res = {}
    if run is not None:
        res = {r["target"]: r for r in store.residuals(run, photo)}
    out = []
    for o in store.observations(epoch, photo):
        r = res.get(o.target)
        rejected = bool(r and r["rejected"])
        out.append(Mark(o.target, o.col_px, o.row_px, o.source, o.kind,
                        mark_status(o, rejected), r["v_col_px"] if r else None,
                        r["v_row_px"] if r else None, rejected))
    return out


def predicted_targets(store, epoch, photo, run=None):
    """{target: (col, row)}: where the run's adjusted targets that are not
    measured in ``photo`` fall in it (eq. 2.3.6 with the run's orientation of
    the photo and its camera's adjusted interior); empty without a run that
    oriented the photo.  A click there measures that target, not a new one."""
    import numpy as np

    from rockphoto_plugin.core.camera_model import INTERIOR_PARAMS
    from rockphoto_plugin.core.collinearity import pixels_of

    if run is None:
        run = latest_run(store, epoch)
    if run is None:
        return {}
    eo = store.result_orientation(run, photo)
    ph = next((p for p in store.photos(epoch) if p.name == photo), None)
    cam = next((c for c in store.cameras() if ph is not None and c.name == ph.camera), None)
    if eo is None or cam is None:
        return {}
    params = np.array(cam.params, float)
    for r in store.result_cameras(run):
        if r["camera"] == cam.name and r["param"] in INTERIOR_PARAMS:
            params[INTERIOR_PARAMS.index(r["param"])] = r["value"]
    seen = {o.target for o in store.observations(epoch, photo)}
    points = {t: xyz for t, (xyz, _) in store.result_points(run).items() if t not in seen}
    if not points:
        return {}
    names = sorted(points)
    col, row, depth = pixels_of(cam, params, np.array([points[t] for t in names]), eo)
    return {t: (float(c), float(r)) for t, c, r, q in zip(names, col, row, depth)
            if q < 0 and 0 <= c < cam.width_px and 0 <= r < cam.height_px}


def residual_segment(mark, factor):
    """The residual vector drawn from the observation, ``factor`` times
    longer: ((col0, row0), (col1, row1)), or None without a residual."""
    if mark.v_col is None or mark.v_row is None:
        return None
    return ((mark.col, mark.row),
            (mark.col + factor * mark.v_col, mark.row + factor * mark.v_row))


def nearest_mark(marks, col, row, max_px):
    """The mark nearest (col, row) within ``max_px``, or None."""
    best, dist = None, max_px
    for m in marks:
        d = math.hypot(m.col - col, m.row - row)
        if d <= dist:
            best, dist = m, d
    return best


def next_rejected(store, epoch, photo, current=None, run=None):
    """The rejected observation (of the latest run) after target ``current``
    of ``photo``, in photo then target order over the whole epoch, wrapping
    round: (photo, target), or None when there is none.  Observations
    deleted since the run are passed over."""
    if run is None:
        run = latest_run(store, epoch)
    if run is None:
        return None
    existing = {(o.photo, o.target) for o in store.observations(epoch)}
    rej = sorted((r["photo"], r["target"]) for r in store.residuals(run)
                 if r["rejected"] and (r["photo"], r["target"]) in existing)
    for key in rej:
        if (current is None and key >= (photo, "")) or (current is not None
                                                        and key > (photo, current)):
            return key
    return rej[0] if rej else None


def next_free_id(store, epoch, prefix="P"):
    """A target id not used in any photo of the epoch: P001, P002, …"""
    used = {o.target for o in store.observations(epoch)}
    pat = re.compile(r"^%s(\d+)$" % re.escape(prefix))
    n = max([int(m.group(1)) for m in map(pat.match, used) if m] + [0]) + 1
    while "%s%03d" % (prefix, n) in used:
        n += 1
    return "%s%03d" % (prefix, n)


# --- edits -------------------------------------------------------------------------------
def _get(store, epoch, photo, target):
    for o in store.observations(epoch, photo):
        if o.target == target:
            return o
    raise SiteError(Message(QT_TRANSLATE_NOOP(
                            "EngineMessages",
                            "photo '{photo}' has no observation of '{target}'"),
                            photo=photo, target=target),
                    field="target")


class AddObservation:
    """A new observation (a target clicked in a photo)."""

    def __init__(self, obs):
        self.obs = obs
        self.text = "add %s" % obs.target

    def redo(self, store):
        with store.transaction():
            if any(o.target == self.obs.target
                   for o in store.observations(self.obs.epoch, self.obs.photo)):
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "photo '{photo}' has '{target}' already"),
                                        photo=self.obs.photo, target=self.obs.target),
                                field="target")
            store.set_observation(self.obs)

    def undo(self, store):
        with store.transaction():
            store.delete_observation(self.obs.epoch, self.obs.photo, self.obs.target)


class MoveObservation:
    """An observation moved by hand: its source becomes ``edited``."""

    def __init__(self, store, epoch, photo, target, col, row, sigma_px=None):
        self.old = _get(store, epoch, photo, target)
        self.new = replace(self.old, col_px=float(col), row_px=float(row), source="edited",
                           sigma_px=sigma_px if sigma_px is not None else self.old.sigma_px)
        self.text = "move %s" % target

    def redo(self, store):
        with store.transaction():
            store.set_observation(self.new)

    def undo(self, store):
        with store.transaction():
            store.set_observation(self.old)


class DeleteObservation:
    def __init__(self, store, epoch, photo, target):
        self.old = _get(store, epoch, photo, target)
        self.text = "delete %s" % target

    def redo(self, store):
        with store.transaction():
            store.delete_observation(self.old.epoch, self.old.photo, self.old.target)

    def undo(self, store):
        with store.transaction():
            store.set_observation(self.old)


class RenameObservation:
    """Give one photo's observation another target id (source ``edited``)."""

    def __init__(self, store, epoch, photo, target, new_target):
        new_target = (new_target or "").strip()
        if not new_target:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "a target id cannot be empty")), field="target")
        if new_target == target:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the new id is the old one")), field="target")
        if any(o.target == new_target for o in store.observations(epoch, photo)):
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "photo '{photo}' has '{new_target}' already"),
                                    photo=photo, new_target=new_target),
                            field="target")
        self.old = _get(store, epoch, photo, target)
        self.new = replace(self.old, target=new_target, source="edited")
        self.text = "rename %s to %s" % (target, new_target)

    def redo(self, store):
        with store.transaction():
            store.delete_observation(self.old.epoch, self.old.photo, self.old.target)
            store.set_observation(self.new)

    def undo(self, store):
        with store.transaction():
            store.delete_observation(self.new.epoch, self.new.photo, self.new.target)
            store.set_observation(self.old)


class AddScaleBar:
    """A scale bar between two targets (length and sigma in metres)."""

    def __init__(self, bar):
        if bar.start == bar.end:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "a scale bar needs two different targets")), field="end")
        self.bar = bar
        self.text = "scale bar %s-%s" % (bar.start, bar.end)
        self._before: List = []

    def redo(self, store):
        with store.transaction():
            self._before = [b for b in store.scalebars()
                            if (b.start, b.end) == (self.bar.start, self.bar.end)]
            store.add_scalebar(self.bar)

    def undo(self, store):
        # the store deletes bars by their two targets: put back those there were before
        with store.transaction():
            store.delete_scalebar(self.bar.start, self.bar.end)
            for b in self._before:
                store.add_scalebar(b)


def clicked_observation(epoch, photo, target, refined):
    """The observation of a click refined by :func:`jobs.refine_click`."""
    return Observation(epoch, photo, target, refined.col_px, refined.row_px,
                       refined.sigma_px if refined.sigma_px > 0 else None, "clicked",
                       "uncoded", {"diameter_px": refined.diameter_px,
                                   "polarity": refined.polarity})
