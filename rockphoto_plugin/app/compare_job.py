"""Displacements, strain and alert levels between epochs of a site (seed
ch. 5): each epoch's latest adjustment run, compared with a reference epoch
by the deformation engine (``core.deformation.analysis.compare``, the code of
the ``compare`` command), as a typed job the desktop runs in a task."""
from dataclasses import dataclass, field
from typing import List, Optional, Sequence

import numpy as np

from rockphoto_plugin.core.deformation import analysis, rules as rules_mod
from rockphoto_plugin.core.deformation.epochs import Epoch, parse_time
from rockphoto_plugin.core.errors import InputError

from .jobs import Cancelled, NoFeedback
from .site_store import SiteError, open_site
from .target_names import names_not_carried_over
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class CompareEpochsRequest:
    site: str
    reference: str                      # the reference epoch
    epochs: Sequence[str]               # the epochs compared with it, oldest first
    out: Optional[str] = None           # also write the compare command's output folder
    stable: object = "auto"             # "auto" or target names
    alpha: float = 0.05
    familywise: str = "holm"
    rules: Optional[str] = None         # rules JSON (None: the seed's Tables 5.1.1/5.1.2)


@dataclass
class CompareEpochsResult:
    overall_level: str
    significant: List[str]              # targets moved significantly in the latest epoch
    displacements: list                 # rows as in displacements.csv
    alerts: dict
    report: dict = field(default_factory=dict)
    warnings: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)


def epoch_from_site(site, name):
    """The latest adjustment run of an epoch as the deformation engine's
    :class:`Epoch` (coordinates and 3×3 covariances of every target)."""
    runs = site.runs(name)
    if not runs:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epoch '{name}' has no adjustment run yet: adjust it first"),
                                name=name),
                        field="epoch")
    run = runs[-1]
    s = run["summary"]
    pts = site.result_points(run["id"])
    if not pts:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "the run of epoch '{name}' holds no target"),
                                name=name), field="epoch")
    names = sorted(pts)
    xyz = np.array([pts[t][0] for t in names])
    cov = np.array([pts[t][1] for t in names])
    date = next((e.date for e in site.epochs() if e.name == name), None) or s.get("epoch")
    return Epoch(names, xyz, cov, float(s.get("sigma0") or 1.0), int(s.get("redundancy") or 0),
                 s.get("datum", "inner-all"), bool(s.get("scale_defined", True)),
                 parse_time(date) if date else None, name, None, s)


def compare_epochs(request, feedback=None):
    """Compare the epochs' latest runs with the reference's; nothing is
    written to the site (``request.out`` gets the compare command's files).
    Targets are paired by name: an epoch whose auto-named (U0001…) targets
    were not named after the reference's (:func:`target_names.
    names_not_carried_over`) is refused with a SiteError asking for
    :func:`target_names.name_targets_after` (not run here: the comparison
    writes nothing to the site)."""
    feedback = feedback or NoFeedback()
    if not request.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "choose at least one epoch to compare with the reference")),
                         field="epochs")
    if request.reference in request.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the reference epoch '{reference}' is also among the compared "
                                 "ones"),
                                 reference=request.reference), field="epochs")
    warnings = []
    with open_site(request.site) as site:
        ref = epoch_from_site(site, request.reference)
        eps = [epoch_from_site(site, e) for e in request.epochs]
        for e in request.epochs:
            warnings += _check_names(site, request.reference, e)
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    feedback.progress(0.2, Message(QT_TRANSLATE_NOOP("EngineMessages", "comparing")))
    res = analysis.compare(ref, eps, request.stable, rules_mod.load_rules(request.rules),
                           request.alpha, familywise=request.familywise)
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    if request.out:
        analysis.write_outputs(request.out, res)
    alerts = res["alerts"]
    latest = eps[-1].label
    sig = [r["target"] for r in res["displacements"]
           if r["epoch"] == latest and r["significant"]]
    level = alerts["overall"].get("level", "I")
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    msg = Message(QT_TRANSLATE_NOOP(
                  "EngineMessages",
                  "compare: {latest} against {label}: {n} target(s) moved significantly; "
                  "management level {level}"),
                  latest=latest, label=ref.label, n=len(sig), level=level)
    return CompareEpochsResult(level, sig, res["displacements"], alerts, res,
                               warnings + list(alerts.get("warnings", [])), [msg])


def _check_names(site, reference, epoch):
    """Refuse to pair targets by name when an epoch's auto-named (U0001…)
    targets were not named after the reference's: the same name on two
    different targets would be reported as a huge displacement.  Returns the
    warnings (when the check cannot be made)."""
    checked, bad, limit = names_not_carried_over(site, reference, epoch)
    if bad:
        bad.sort(key=lambda b: -b[1])
        raise SiteError(
            Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "the uncoded targets of epoch '{epoch}' are not named after those of "
                    "'{reference}': {n} target(s) of the same name lie more than {limit:.3f} m "
                    "apart after the alignment on the coded targets ({targets}); name them after "
                    "the reference first (Name targets after the reference)"),
                    epoch=epoch, reference=reference, n=len(bad), limit=limit,
                    targets=", ".join("%s %.2f m" % b for b in bad[:5])), field="epochs")
    warnings = []
    if not checked:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "epochs '{reference}' and '{epoch}' have fewer than 3 coded "
                                "targets in common: whether their uncoded targets carry the same "
                                "names could not be checked"),
                                reference=reference, epoch=epoch))
    return warnings
