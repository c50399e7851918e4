"""Photos to coordinates: detect → identify codes → scale bars from the bar
library → orient from the coded targets → check the coded targets' rays
(misreads, duplicates) → match the uncoded targets →
observations.csv (+ scalebars.csv) → the engine's bundle adjustment.

Used by ``rockphoto pipeline`` and the demo."""
import os
from collections import Counter

import numpy as np

from .camera_model import DEFAULT_CALIB
from .errors import AdjustmentError, InputError
from .jobs import check_options, run_adjust
from .outputs import json_text, staged_folder, write_file
from .parallel import check_workers, ordered_map
from .project_files import _name, _number, read_cameras, read_images, read_table
from .targets import scalebars as bars_mod
from .targets.coded_check import check_coded
from .targets.matching import match_uncoded, orient_from_coded
from .targets.photo_targets import (SIGMA_FLOOR_PX, background_warning, check_codes,
                                    detect_file, write_observations)
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of


def _say(feedback, text):
    if feedback is not None and hasattr(feedback, "pushInfo"):
        feedback.pushInfo(text)
    elif feedback is not None and callable(feedback):
        feedback(text)


def detect_all(images_csv, cameras, polarity="bright", codes=("ring12",), min_diameter_px=5.0,
               max_diameter_px=60.0, centre="ellipse", feedback=None, channel="green",
               workers=None, processes=False):
    """Detect and decode targets in every photo of ``images_csv`` (paths
    relative to its folder).  Returns (image names, camera index per image,
    rows (image, target, col, row, sigma, diameter, kind), per-photo report,
    warnings).  An unreadable photo is reported and skipped; a photo whose
    size differs from its camera's raises InputError naming it.  The photos
    are detected by ``workers`` (None: :func:`.parallel.default_workers`;
    1: one by one), threads or, with ``processes``, worker processes
    (:func:`.parallel.ordered_map`): the same rows in the same order
    whatever the number and kind."""
    from .photos import min_photo_side
    names, cam_idx, _, paths = read_images(images_csv, cameras)
    base = os.path.dirname(os.path.abspath(images_csv))
    rows, report, warnings, tilts, unread = [], {}, [], [], []
    jobs = []
    for k, name in enumerate(names):
        p = paths[k] or name
        p = p if os.path.isabs(p) else os.path.join(base, p)
        cam = cameras[cam_idx[k]]
        jobs.append((p, name, channel, min_photo_side(max_diameter_px),
                     (cam.width_px, cam.height_px), polarity, tuple(codes), min_diameter_px,
                     max_diameter_px, centre))
    mode = "process" if processes else "thread"
    for k, res in enumerate(ordered_map(detect_file, jobs, workers, mode)):
        name, p, cam = names[k], jobs[k][0], cameras[cam_idx[k]]
        if res[0] == "error":
            exc = InputError(*res[1:])
            unread.append(exc)
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{msg} (photo '{name}' skipped)"),
                                    msg=message_of(exc), name=name))
            report[name] = dict(read=False)
            continue
        if res[0] == "size":
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "photo '{name}' is {res}×{res2} px but camera '{name2}' is "
                                     "{width_px}×{height_px} px"),
                                     name=name, res=int(res[1]), res2=int(res[2]),
                                     name2=cam.name, width_px=int(cam.width_px),
                                     height_px=int(cam.height_px)),
                             path=p)
        _, r, small, tilt = res
        rows += r
        tilts.append(tilt)
        report[name] = dict(read=True, targets=len(r), coded=sum(x[6] != "uncoded" for x in r),
                            below_size_rule=small,
                            background_tilt=tilt if np.isfinite(tilt) else None)
        _say(feedback, Message(QT_TRANSLATE_NOOP(
                               "EngineMessages",
                               "{name}: {n} targets ({coded} coded)"),
                               name=name, n=len(r), coded=int(report[name]["coded"])))
    if len(unread) == len(names):
        if len(names) == 1:
            raise unread[0]
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "none of the {n} photos could be read (first: {unread})"),
                                 n=len(names), unread=unread[0]), path=images_csv)
    if not rows:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "no target was detected in any photo")), path=images_csv)
    w = background_warning(tilts)
    if w:
        warnings.append(w)
    return names, cam_idx, rows, report, warnings


def identify(names, cam_idx, cameras, rows, tol_px=None, orient_calib="c,xp,yp,k1,k2",
             feedback=None, workers=1):
    """Orient from the coded targets and name the uncoded ones.  Returns
    (observation rows with final target names, matching statistics, the
    flagged ambiguous cases, warnings).  ``workers``: threads of the
    matching (the same result for any number)."""
    index = {n: k for k, n in enumerate(names)}
    coded = [r for r in rows if r[6] != "uncoded"]
    unc = [[] for _ in names]
    for r in rows:
        if r[6] == "uncoded":
            unc[index[r[0]]].append(r)

    def orient(obs):
        return orient_from_coded(cameras, names, cam_idx,
                                 [(index[r[0]], r[1], r[2], r[3]) for r in obs],
                                 calib=orient_calib)
    reads = Counter((r[0], r[1]) for r in coded)     # an id read twice in a photo waits
    ori = orient([r for r in coded if reads[(r[0], r[1])] == 1])
    coded, back, check, check_warnings = check_coded(cameras, cam_idx, ori, index, coded)
    if back or check["reassigned"]:
        ori = orient(coded)                # again, without the misreads
    for r in back:
        unc[index[r[0]]].append(r)
    _say(feedback, Message(QT_TRANSLATE_NOOP(
                           "EngineMessages",
                           "oriented {n} of {n2} photos from {n3} coded targets (RMS "
                           "{rms_px:.2f} px, calib {calib})"),
                           n=int(ori.oriented().sum()), n2=len(names), n3=len(ori.points),
                           rms_px=ori.rms_px, calib=ori.calib))
    for w in check_warnings:
        _say(feedback, w)
    det = [np.array([[r[2], r[3]] for r in u]).reshape(-1, 2) for u in unc]
    m = match_uncoded(cameras, cam_idx, ori, det, tol_px=tol_px, workers=workers)
    out = list(coded)
    for (k, d), name in sorted(m.labels.items()):
        r = unc[k][d]
        out.append((r[0], name) + tuple(r[2:]))
    stats = dict(m.stats, coded_targets=len(ori.points), orientation_rms_px=ori.rms_px,
                 orientation_calib=ori.calib,
                 unmatched_detections=m.stats["uncoded_detections"] - len(m.labels),
                 coded_check=check)
    flagged = []
    for f in m.flagged:
        if f["kind"] == "ray":
            flagged.append(dict(kind="ray", target=f["target"], image=names[f["image"]]))
        else:
            flagged.append(dict(kind="point", rays=f["rays"],
                                detections=[[names[k], unc[k][d][1]] for k, d in f["members"]]))
    _say(feedback, Message(QT_TRANSLATE_NOOP(
                           "EngineMessages",
                           "matched {tracks} uncoded targets ({matched_detections} detections); "
                           "{ambiguous_points} ambiguous point(s) and {ambiguous_rays} ambiguous "
                           "ray(s) left out"),
                           tracks=int(stats["tracks"]),
                           matched_detections=int(stats["matched_detections"]),
                           ambiguous_points=int(stats["ambiguous_points"]),
                           ambiguous_rays=int(stats["ambiguous_rays"])))
    return out, stats, flagged, check_warnings + ori.warnings


def _engine_bars(path):
    """Rows of an engine scalebars.csv as bar dicts."""
    return [dict(bar="%s:%d" % (os.path.basename(path), line),
                 from_id=_name(rec, "from", path, line), to_id=_name(rec, "to", path, line),
                 length_m=_number(rec, "length_m", path, line, positive=True),
                 sigma_m=_number(rec, "sigma_m", path, line, positive=True))
            for line, rec in read_table(path, ["from", "to", "length_m", "sigma_m"])]


def run_pipeline(images, cameras, out_dir, scalebars=None, bars_library=None, control=None,
                 polarity="bright", codes=("ring12",), min_diameter_px=5.0,
                 max_diameter_px=60.0, centre="ellipse", datum=None, calib=DEFAULT_CALIB,
                 sigma_px=0.1, sigma_floor_px=SIGMA_FLOOR_PX, tol_px=None, reject=True,
                 feedback=None, channel="green", eccentricity=True, workers=None,
                 processes=False):
    """The whole chain; writes the engine's output folder plus
    observations.csv, scalebars.csv (when bars are found) and matching.json.
    With ``eccentricity`` the observations are corrected for the perspective
    eccentricity of the circular targets (:mod:`.targets.eccentricity`)
    estimated from a first adjustment, and adjusted again.  Returns the
    engine's summary with ``matching``, ``detection`` and ``eccentricity``
    added.  The output folder is written whole at the end, or not at all
    (an earlier result in it is kept when the run fails).  ``workers``:
    photos detected at once (None: one per core, at most
    :data:`.parallel.MAX_DEFAULT_WORKERS`; 1: one by one), in threads or,
    with ``processes``, in worker processes where they can be spawned (see
    :mod:`.parallel`); the result does not depend on either."""
    check_options(calib, sigma_px)
    codes = check_codes(codes)
    workers = check_workers(workers)
    with staged_folder(out_dir, stale=("scalebars.csv",)) as stage:
        return _pipeline(images, cameras, stage, scalebars, bars_library, control, polarity,
                         codes, min_diameter_px, max_diameter_px, centre, datum, calib, sigma_px,
                         sigma_floor_px, tol_px, reject, feedback, channel, eccentricity,
                         workers, processes)


def _pipeline(images, cameras, out_dir, scalebars, bars_library, control, polarity, codes,
              min_diameter_px, max_diameter_px, centre, datum, calib, sigma_px, sigma_floor_px,
              tol_px, reject, feedback, channel, eccentricity, workers, processes):
    """:func:`run_pipeline` writing into ``out_dir`` file by file."""
    cams = read_cameras(cameras)
    lib = bars_mod.read_bar_library(bars_library) if bars_library else []
    if bars_library and not lib:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no bar listed")),
                         path=bars_library)
    engine_bars = _engine_bars(scalebars) if scalebars else []
    names, cam_idx, rows, report, warnings = detect_all(
        images, cams, polarity, codes, min_diameter_px, max_diameter_px, centre, feedback,
        channel, workers, processes)
    obs, stats, flagged, w2 = identify(names, cam_idx, cams, rows, tol_px, feedback=feedback,
                                       workers=workers)
    warnings += w2
    obs_path = os.path.join(out_dir, "observations.csv")
    write_observations(obs_path, obs, sigma_floor_px)
    bars = bars_mod.find_bars(lib, [(r[0], r[1]) for r in obs])
    missing = [b["bar"] for b in lib if b not in bars]
    if missing:
        warnings.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "scale bar(s) {value} of the library not seen in two photos"),
                                value=", ".join(missing)))
    bars += bars_mod.find_bars(engine_bars, [(r[0], r[1]) for r in obs])
    bar_path = None
    if bars:
        bar_path = os.path.join(out_dir, "scalebars.csv")
        bars_mod.write_scalebars(bar_path, bars)
    stats["scalebars"] = [b.get("bar", "") for b in bars]
    ecc_stats = None
    try:
        if eccentricity:
            ecc_stats = _correct_eccentricity(obs, obs_path, cameras, images, bar_path, control,
                                              datum, calib, sigma_px, sigma_floor_px, reject)
            _say(feedback, Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "perspective eccentricity: {observations} observations of {targets} targets "
                "corrected, RMS {rms_px:.4f} px, max {max_px:.4f} px"),
                observations=int(ecc_stats["observations"]),
                targets=int(ecc_stats["targets"]), rms_px=ecc_stats["rms_px"],
                max_px=ecc_stats["max_px"]))
        summary = run_adjust(cameras, images, obs_path, out_dir, scalebars=bar_path,
                             control=control, datum=datum, calib=calib, sigma_px=sigma_px,
                             reject=reject)
    except AdjustmentError as exc:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                                      "EngineMessages",
                                      "bundle adjustment of the matched observations failed: "
                                      "{msg}"),
                                      msg=message_of(exc))) from None
    summary["warnings"] = warnings + summary["warnings"]
    summary["matching"] = stats
    summary["detection"] = report
    summary["eccentricity"] = ecc_stats
    write_file(os.path.join(out_dir, "matching.json"),
               json_text(dict(matching=stats, detection=report, eccentricity=ecc_stats,
                              flagged=flagged, warnings=warnings)))
    summary["flagged"] = flagged
    return summary


def _correct_eccentricity(obs, obs_path, cameras, images, bars, control, datum, calib, sigma_px,
                          sigma_floor_px, reject):
    """Adjust once in memory, estimate every target's disc and the
    eccentricity of each observation, and rewrite ``obs_path`` with the
    corrected centres (the applied correction in ``ecc_col_px``/``ecc_row_px``).
    Returns the statistics of the correction."""
    from .adjustment import adjust
    from .project_files import read_network
    from .targets.eccentricity import eccentricities, shape_matrix
    net = read_network(cameras, images, obs_path, bars, control, sigma_px)
    res = adjust(net, datum=datum, calib=calib, reject=reject)
    img = {n: k for k, n in enumerate(net.image_names)}
    tgt = {n: k for k, n in enumerate(net.target_names)}
    oi = np.array([img[r[0]] for r in obs])
    ot = np.array([tgt[r[1]] for r in obs])
    points = res.state.points.copy()
    points[~res.point_used] = np.nan
    shapes = shape_matrix(*np.array([(r[5], r[7], r[8]) for r in obs], float).T)
    ecc, _, radii = eccentricities(net.cameras, res.state.interior, res.state.eo, points, oi, ot,
                                   net.image_camera, shapes)
    done = np.all(np.isfinite(ecc), axis=1)
    fix = np.where(done[:, None], ecc, 0.0)
    corrected = [(r[0], r[1], r[2] - d[0], r[3] - d[1]) + tuple(r[4:]) for r, d in zip(obs, fix)]
    write_observations(obs_path, corrected, sigma_floor_px,
                       extra=dict(ecc_col_px=ecc[:, 0], ecc_row_px=ecc[:, 1]))
    size = np.hypot(*ecc[done].T) if done.any() else np.zeros(1)
    return dict(observations=int(done.sum()), targets=int(np.isfinite(radii).sum()),
                not_estimated=int(len(set(ot[~done]))),
                rms_px=float(np.sqrt(np.mean(size ** 2))), max_px=float(size.max()))
