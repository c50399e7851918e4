"""Uncoded targets named after a reference epoch (issue 9: the names carried
over from survey to survey).

Coded targets get their id from their code, the same in every epoch; the
uncoded ones are numbered U0001, U0002… by each detection on its own, so the
same physical target has different names in different epochs and one name
(U0007) can be two targets.  :func:`name_targets_after` aligns an epoch onto
a reference epoch by a 3D similarity on their common coded (and hand-named)
targets, pairs each auto-named target with the reference target it lies on
(mutual nearest neighbours within a tolerance, the second nearest at least
``ratio`` times farther) and renames it in the site — its observations and
its latest run, so no re-adjustment is needed.  A target that pairs with none
(new, moved too far, or ambiguous) gets a name no other target of the site
uses.  :func:`names_not_carried_over` is the check the comparison of epochs
makes before pairing targets by name.  No Qt.
"""
import re
from dataclasses import dataclass, field
from datetime import datetime, timezone
from typing import Dict, List, Optional

import numpy as np

from rockphoto_plugin.core.deformation.alignment import fit_similarity

from .jobs import Cancelled, NoFeedback
from .site_store import SiteError, open_site
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

#: the names the detection gives uncoded targets (``match_uncoded(name_format="U%04d")``)
AUTO_NAME = re.compile(r"^U(\d+)$")
NAME_FORMAT = "U%04d"


def is_auto_name(name):
    """True for a name the detection numbered (U0001…), not a code's id or a
    name given by hand."""
    return AUTO_NAME.match(str(name)) is not None


@dataclass
class NameTargetsRequest:
    site: str
    epoch: str                            # the epoch whose uncoded targets are renamed
    reference: Optional[str] = None       # None: the site's first adjusted epoch but ``epoch``
    tolerance_m: Optional[float] = None   # None: a third of the reference's median spacing
    ratio: float = 2.0                    # the second nearest at least this many times farther


@dataclass
class NameTargetsResult:
    epoch: str
    reference: str
    mapping: Dict[str, str]               # every auto-named target of the epoch, old -> new
    matched: int                          # paired with a target of the reference
    new_names: List[str]                  # names of the unpaired targets (no other target's)
    ambiguous: List[str]                  # old names of the targets paired ambiguously
    alignment_rms_mm: float
    tolerance_m: float
    anchors: List[str]                    # the coded targets the alignment used
    renamed: Dict[str, str] = field(default_factory=dict)   # the changes only
    warnings: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)


def latest_points(site, epoch):
    """(run, {target: xyz}) of an epoch's latest adjustment run."""
    runs = site.runs(epoch)
    if not runs:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epoch '{epoch}' has no adjustment run yet: adjust it first"),
                                epoch=epoch),
                        field="epoch")
    run = runs[-1]
    return run, {t: np.asarray(p[0], float) for t, p in site.result_points(run["id"]).items()}


def median_spacing(xyz):
    """The median distance from a point to its nearest neighbour."""
    xyz = np.asarray(xyz, float)
    if len(xyz) < 2:
        return float("inf")
    from scipy.spatial import cKDTree
    d, _ = cKDTree(xyz).query(xyz, k=2)
    return float(np.median(d[:, 1]))


def default_tolerance(ref_pts):
    """A third of the reference's median nearest-neighbour spacing: far more
    than a slope block moves between surveys (a few cm), far less than the
    distance to the next target."""
    return median_spacing(list(ref_pts.values())) / 3.0


def align_epochs(ref_pts, ep_pts, reference, epoch, reject_m=None):
    """The similarity moving ``epoch`` onto ``reference`` on their common
    targets that are not auto-named (at least 3, not on one line).  An anchor
    farther than ``reject_m`` from the others' fit is left out (while more
    than 3 remain).  Returns (transform, anchors used, left out, RMS m)."""
    anchors = sorted(t for t in set(ref_pts) & set(ep_pts) if not is_auto_name(t))
    if len(anchors) < 3:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epochs '{reference}' and '{epoch}' have {n} coded (or "
                                "hand-named) target(s) in common; at least 3, not on one line, "
                                "are needed to align them: give the epochs coded targets in "
                                "common"),
                                reference=reference, epoch=epoch, n=len(anchors)),
                        field="epoch")
    used, dropped = list(anchors), []
    while True:
        x = np.array([ref_pts[t] for t in used])
        y = np.array([ep_pts[t] for t in used])
        c = x - x.mean(axis=0)
        sv = np.linalg.svd(c, compute_uv=False)
        if sv[0] < 1e-6 or sv[1] < max(1e-3 * sv[0], 1e-4):
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "the coded targets common to epochs '{reference}' and "
                                    "'{epoch}' ({epoch2}) lie (nearly) on one line: they cannot "
                                    "align the epochs"),
                                    reference=reference, epoch=epoch, epoch2=", ".join(used)),
                            field="epoch")
        T = fit_similarity(x, y, scale=True)
        r = np.linalg.norm(T.apply(y) - x, axis=1)
        k = int(np.argmax(r))
        if reject_m is None or r[k] <= reject_m or len(used) <= 3:
            return T, used, dropped, float(np.sqrt(np.mean(r * r)))
        dropped.append((used[k], float(r[k])))
        del used[k]


def _nearest_two(d):
    """(index of the nearest, its distance, distance of the second) per row."""
    order = np.argsort(d, axis=1)[:, :2]
    rows = np.arange(len(d))
    d1 = d[rows, order[:, 0]]
    d2 = d[rows, order[:, 1]] if d.shape[1] > 1 else np.full(len(d), np.inf)
    return order[:, 0], d1, d2


def pair_targets(ref_pts, ep_aligned, candidates, tol, ratio=2.0, taken=()):
    """Pair the epoch's ``candidates`` (names in ``ep_aligned``, already in
    the reference frame) with reference targets: mutual nearest neighbours
    within ``tol``, the second nearest at least ``ratio`` times farther on
    both sides, the reference name not in ``taken``.  Returns ({epoch name:
    reference name}, ambiguous epoch names, unpaired epoch names)."""
    rn = sorted(ref_pts)
    en = sorted(ep_aligned)
    if not candidates:
        return {}, [], []
    R = np.array([ref_pts[t] for t in rn])
    E = np.array([ep_aligned[t] for t in en])
    d = np.linalg.norm(E[:, None, :] - R[None, :, :], axis=2)      # (epoch, reference)
    e_near, e_d1, e_d2 = _nearest_two(d)
    r_near, _r_d1, r_d2 = _nearest_two(d.T)
    ei = {t: k for k, t in enumerate(en)}
    pairs, ambiguous, unpaired = {}, [], []
    for name in sorted(candidates):
        k = ei[name]
        j = e_near[k]
        if e_d1[k] > tol:
            unpaired.append(name)
        elif (r_near[j] == k and e_d2[k] >= ratio * e_d1[k] and r_d2[j] >= ratio * e_d1[k]
              and rn[j] not in taken):
            pairs[name] = rn[j]
        else:
            ambiguous.append(name)
    return pairs, ambiguous, unpaired


def _default_reference(site, epoch):
    for e in site.epochs():
        if e.name != epoch and site.runs(e.name):
            return e.name
    raise SiteError(Message(QT_TRANSLATE_NOOP(
                            "EngineMessages",
                            "no other epoch of the site has an adjustment run to name the "
                            "targets of '{epoch}' after"),
                            epoch=epoch), field="reference")


def name_targets_after(request, feedback=None):
    """Rename the auto-named (uncoded) targets of ``request.epoch`` after the
    reference epoch's, from both epochs' latest runs, in one transaction (the
    epoch's observations and its latest run; a cancelled or failed job
    writes nothing)."""
    feedback = feedback or NoFeedback()
    if not request.ratio >= 1.0:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the ratio of the second nearest target must be at least 1")),
                        field="ratio")
    if request.tolerance_m is not None and not request.tolerance_m > 0:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the tolerance must be a positive distance (m)")),
                        field="tolerance_m")
    with open_site(request.site) as site:
        epoch = request.epoch
        reference = request.reference or _default_reference(site, epoch)
        if reference == epoch:
            raise SiteError(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "epoch '{epoch}' cannot be named after itself"),
                                    epoch=epoch),
                            field="reference")
        ref_run, ref_pts = latest_points(site, reference)
        run, ep_pts = latest_points(site, epoch)
        _cancel(feedback)
        feedback.progress(0.2, Message(QT_TRANSLATE_NOOP("EngineMessages", "aligning")))
        tol = request.tolerance_m or default_tolerance(ref_pts)
        T, anchors, dropped, rms = align_epochs(ref_pts, ep_pts, reference, epoch,
                                                reject_m=tol / 2.0)
        warnings = []
        for t, r in dropped:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "coded target '{t}' does not fit the others after the "
                                    "alignment ({x:.1f} mm): it was left out of the alignment"),
                                    t=t, x=1000.0 * r))
        names = sorted(ep_pts)
        aligned = dict(zip(names, T.apply(np.array([ep_pts[t] for t in names]))))
        _cancel(feedback)
        feedback.progress(0.4, Message(QT_TRANSLATE_NOOP("EngineMessages", "matching")))
        observed = {o.target for o in site.observations(epoch)}
        fixed = {t for t in observed | set(ep_pts) if not is_auto_name(t)}
        auto = sorted(t for t in observed | set(ep_pts) if is_auto_name(t))
        pairs, ambiguous, unpaired = pair_targets(
            ref_pts, aligned, [t for t in auto if t in ep_pts], tol, request.ratio, fixed)
        unpaired += [t for t in auto if t not in ep_pts]        # observed, not in the run
        used_elsewhere = site.target_names_in_use(exclude_epoch=epoch)
        taken = used_elsewhere | fixed | set(pairs.values())
        nums = [int(m.group(1)) for m in map(AUTO_NAME.match, used_elsewhere | set(auto))
                if m]
        nxt = max(nums, default=0) + 1
        mapping, new_names = dict(pairs), []
        for t in sorted(ambiguous + unpaired):
            if t in taken:
                while NAME_FORMAT % nxt in taken:
                    nxt += 1
                mapping[t] = NAME_FORMAT % nxt
                nxt += 1
            else:
                mapping[t] = t          # a name no other target uses: kept
            taken.add(mapping[t])
            new_names.append(mapping[t])
        renamed = {o: n for o, n in mapping.items() if o != n}
        if ambiguous:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{n} target(s) of epoch '{epoch}' are near more than one "
                                    "target of '{reference}', or not each other's nearest "
                                    "({value}): they got names no other target uses"),
                                    n=len(ambiguous), epoch=epoch, reference=reference,
                                    value=", ".join(ambiguous)))
        lonely = [t for t in unpaired if t in ep_pts]
        if lonely:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{n} target(s) of epoch '{epoch}' have no target of "
                                    "'{reference}' within {tol:.3f} m ({value}): they got names "
                                    "no other target uses"),
                                    n=len(lonely), epoch=epoch, reference=reference, tol=tol,
                                    value=", ".join(lonely)))
        shared = sorted(set(renamed) & {n for b in site.scalebars() for n in (b.start, b.end)}
                        | set(renamed) & {c.target for c in site.control()})
        for t in shared:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "target '{t}' was renamed in epoch '{epoch}', but the site's "
                                    "scale bars or control points name it too: they were left as "
                                    "they are"),
                                    t=t, epoch=epoch))
        record = {"reference": reference, "reference_run": ref_run["id"],
                  "renamed": renamed, "new": new_names, "ambiguous": ambiguous,
                  "alignment_rms_mm": 1000.0 * rms, "anchors": anchors,
                  "tolerance_m": tol,
                  "when": datetime.now(timezone.utc).replace(microsecond=0).isoformat()}
        _cancel(feedback)
        feedback.progress(0.7, Message(QT_TRANSLATE_NOOP("EngineMessages", "renaming")))
        with site.transaction():
            site.rename_targets(epoch, renamed, run["id"], record)
            _cancel(feedback)       # inside: a cancel now rolls the renaming back
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    msg = (Message(QT_TRANSLATE_NOOP(
                   "EngineMessages",
                   "named the targets of {epoch} after {reference}: {n} matched, {n2} new "
                   "name(s), {n3} ambiguous; alignment RMS {x:.1f} mm on {n4} coded target(s)"),
                   epoch=epoch, reference=reference, n=len(pairs), n2=len(new_names),
                   n3=len(ambiguous), x=1000.0 * rms, n4=len(anchors)))
    return NameTargetsResult(epoch, reference, mapping, len(pairs), new_names, ambiguous,
                             1000.0 * rms, tol, anchors, renamed, warnings, [msg])


def _cancel(feedback):
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")


def names_not_carried_over(site, reference, epoch):
    """The check of the comparison: the auto-named targets common to both
    epochs (by name) that, after the alignment on the coded targets, lie
    farther apart than half the reference's median target spacing — the same
    name on two different targets.  Returns (checked, [(name, distance m)],
    limit m); ``checked`` is False when the epochs have no 3 coded targets in
    common to align on (nothing can be said)."""
    _, ref_pts = latest_points(site, reference)
    _, ep_pts = latest_points(site, epoch)
    common = sorted(t for t in set(ref_pts) & set(ep_pts) if is_auto_name(t))
    limit = 1.5 * default_tolerance(ref_pts)
    if not common:
        return True, [], limit
    try:
        T, _, _, _ = align_epochs(ref_pts, ep_pts, reference, epoch, reject_m=limit / 3.0)
    except SiteError:
        return False, [], limit
    d = np.linalg.norm(T.apply(np.array([ep_pts[t] for t in common])) -
                       np.array([ref_pts[t] for t in common]), axis=1)
    return True, [(t, float(x)) for t, x in zip(common, d) if x > limit], limit
