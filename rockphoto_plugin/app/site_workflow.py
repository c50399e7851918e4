"""The site workflow behind the RockPhoto dock (issue 9): photos into an
epoch (with their cameras from EXIF), targets detected in an epoch's photos,
control points, scale bars and a bar library imported into the site.  No Qt,
no QGIS: the dock collects a request and shows the result; the command line
and tests call the same functions.

Every function writes in one transaction: a failure or a cancel leaves the
site as it was.  A photo that cannot be used is named in the result's
``warnings`` and the others go on.
"""
import math
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from rockphoto_plugin.core.camera_model import Camera
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.photos import (min_photo_side, propose_camera, propose_cameras,
                                          read_photo)

from .jobs import Cancelled, NoFeedback, _check_cancel
from .site_store import (Bar, ControlPoint, Observation, Photo, SiteError, add_new_scalebars,
                         open_site)
from rockphoto_plugin.core.messages import QT_TRANSLATE_NOOP, Message, message_of

#: relative difference of focal lengths below which two photos share a camera
FOCAL_TOLERANCE = 0.005


def _json_value(v):
    if isinstance(v, (bool, int, str)):
        return v
    if isinstance(v, float):
        return v if math.isfinite(v) else None
    return None


def _exif_record(photo):
    """The EXIF tags worth keeping (JSON values only) and the decoded size."""
    out = {k: _json_value(v) for k, v in photo.exif.items()}
    out = {k: v for k, v in out.items() if v is not None and v != ""}
    h, w = photo.gray.shape[:2]
    out["width_px"], out["height_px"] = int(w), int(h)
    return out


def _norm(text):
    return " ".join(str(text or "").lower().split())


def camera_name(proposal, series=""):
    """The name a proposed camera gets: body, serial number (or photo
    series) and focal length, as the ``camera`` command names it
    ('NIKON D800 24mm', 'NIKON D5600 #6012345 18mm')."""
    from rockphoto_plugin.core.photos import proposed_camera_name
    return proposed_camera_name(proposal, series)


# --- photos --------------------------------------------------------------------------------

@dataclass
class AddPhotosResult:
    added: List[str] = field(default_factory=list)           # photo names
    camera_of: Dict[str, str] = field(default_factory=dict)  # photo name: camera
    new_cameras: List[str] = field(default_factory=list)
    warnings: List[str] = field(default_factory=list)
    #: photo files left out because no camera could be found or proposed from their
    #: EXIF: the desktop lets the user choose or create one and adds them with it
    no_camera: List[str] = field(default_factory=list)
    #: the earliest EXIF DateTimeOriginal of the photos added (ISO 8601), or None
    taken: Optional[str] = None
    #: photos left out for want of a focal length (their EXIF has none): add
    #: them again with ``focal_mm`` (the dock asks for it in one line)
    need_focal: List[str] = field(default_factory=list)      # photo paths
    #: how the cameras were proposed (one per serial number, per series, ...)
    notes: List[str] = field(default_factory=list)


def exif_time(exif):
    """EXIF DateTimeOriginal ('YYYY:MM:DD HH:MM:SS') as ISO 8601
    ('YYYY-MM-DDTHH:MM:SS', the camera's clock, no zone), or None."""
    import re
    m = re.match(r"\s*(\d{4}):(\d{2}):(\d{2})[ T](\d{2}):(\d{2}):(\d{2})",
                 str(exif.get("DateTimeOriginal") or ""))
    if not m or m.group(1) == "0000":
        return None
    return "%s-%s-%sT%s:%s:%s" % m.groups()


def _match_camera(cameras, details, proposal, exif, series=""):
    """The site camera a photo belongs to: the camera of the same name; the
    one of the same body serial number and focal length; for a body without
    serial numbers and not split into series, the one of the same body (EXIF
    Make/Model) and focal length; for a photo without EXIF body and focal
    length, the one site camera of its size.  Always of the photo's size.
    None when there is none."""
    w, h = proposal["width_px"], proposal["height_px"]
    same_size = [c for c in cameras if (c.width_px, c.height_px) == (w, h)]
    if proposal["camera"] and proposal["c_mm"]:
        name = camera_name(proposal, series)
        for c in same_size:
            if c.name == name:
                return c.name
        lens = _norm("%gmm" % proposal["c_mm"])
        serial = proposal.get("serial") or ""
        if serial:
            for c in same_size:
                d = details.get(c.name, {})
                if d.get("serial") == serial and _norm(d.get("lens")) == lens:
                    return c.name
            return None
        if series:
            return None
        make = _norm(exif.get("Make"))
        model = _norm(exif.get("Model") or exif.get("UniqueCameraModel"))
        for c in same_size:
            d = details.get(c.name, {})
            if (_norm(d.get("make")), _norm(d.get("model"))) == (make, model) and \
                    _norm(d.get("lens")) == lens and not d.get("serial"):
                return c.name
        return None
    if not proposal["camera"] and not proposal["c_mm"] and len(same_size) == 1:
        return same_size[0].name
    return None


def _same_file(a, b):
    try:
        return os.path.samefile(a, b)
    except OSError:
        return os.path.abspath(a) == os.path.abspath(b)


def _photo_name(path, taken):
    """The name of the photo file ``path`` in an epoch whose photos are
    ``taken`` ({name: path}): its file name without extension; when another
    file of the epoch has that name (two bodies both counting DSC_0001), its
    folder's name in front ("B_DSC_0001"); None when the file itself is in
    the epoch already or both names are taken."""
    stem = os.path.splitext(os.path.basename(path))[0]
    if stem not in taken:
        return stem
    if _same_file(path, taken[stem]):
        return None
    folder = os.path.basename(os.path.dirname(os.path.abspath(path)))
    name = "%s_%s" % (folder, stem) if folder else None
    if name is None or name in taken:
        return None
    return name


def add_photos(store, epoch, paths, camera=None, feedback=None, focal_mm=None):
    """Add photo files to an epoch of an open site: each is read (a corrupt,
    truncated or unreadable one is named in ``warnings`` and left out), its
    camera is ``camera`` when given, else the site camera of the same body,
    focal length and size, else a new camera proposed from its EXIF
    (:func:`core.photos.propose_cameras`: bodies told apart by serial
    number, else one camera per photo series when one body's photos come in
    several, said in ``notes``; stored with the body, serial and focal
    length).  Photos whose EXIF gives no focal length (only a
    ``UniqueCameraModel``) take ``focal_mm``; without it they are left out,
    named in ``need_focal`` and in one line of ``warnings`` per body.  A photo
    whose camera cannot be found or proposed otherwise is named and left out.
    The photo's name is its file name without extension (with its folder's
    name in front when another photo of the epoch has that file name, said
    in ``notes``; the same file twice is left out).  One transaction,
    at the end (a cancel writes nothing)."""
    feedback = feedback or NoFeedback()
    out = AddPhotosResult()
    cameras = list(store.cameras())
    if camera is not None and camera not in {c.name for c in cameras}:
        raise SiteError(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "camera '{camera}' is not in this site"),
                                camera=camera), field="camera")
    if focal_mm is not None and not (math.isfinite(focal_mm) and 0 < focal_mm < 10000):
        raise SiteError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the focal length must be a positive number of millimetres")),
            field="focal_mm")
    details = store.camera_details()
    taken = {p.name: store.photo_path(p) for p in store.photos(epoch)}
    read = []                                   # (name, path, photo, proposal)
    paths = [os.fspath(p) for p in paths]
    for k, path in enumerate(paths):
        _check_cancel(feedback)
        feedback.progress(k / max(len(paths), 1), os.path.basename(path))
        name = _photo_name(path, taken)
        if name is None:
            stem = os.path.splitext(os.path.basename(path))[0]
            out.warnings.append(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "{path}: epoch '{epoch}' has a photo named '{name}' "
                                        "already; it was left out"),
                                        path=path, epoch=epoch, name=stem))
            continue
        try:
            photo = read_photo(path)
        except InputError as exc:
            out.warnings.append(message_of(exc))
            continue
        if name != os.path.splitext(os.path.basename(path))[0]:
            out.notes.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{path}: named '{name}' (another photo of epoch '{epoch}' "
                "has the file name '{file}')"), path=path, name=name, epoch=epoch,
                file=os.path.basename(path)))
        taken[name] = path
        read.append((name, path, photo, propose_camera(photo)))
    _check_cancel(feedback)
    plan = {"camera_of": {}, "series": {}, "no_focal": []}
    if camera is None:
        # the cameras of the whole import (photos with an EXIF body): serial
        # numbers, series, the focal length asked for
        plan = propose_cameras([(n, path, prop) for n, path, _ph, prop in read
                                if prop["camera"]], focal_mm)
        out.notes.extend(m for m in plan["notes"] if m.values.get("series"))
        out.warnings.extend(m for m in plan["notes"] if not m.values.get("series"))
        no_focal = set(plan["no_focal"])
        out.need_focal = [path for n, path, _ph, _pr in read if n in no_focal]
    pending_cams, pending_photos = [], []
    for name, path, photo, proposal in read:
        cam = camera
        if cam is None:
            series = plan["series"].get(plan["camera_of"].get(name), "")
            cam = _match_camera(cameras, details, proposal, photo.exif, series)
        if cam is None:
            if name in plan["no_focal"]:
                continue                        # (one line per body: plan's notes)
            if proposal["missing"]:
                # one line naming no internal file; the desktop offers a camera for these
                out.warnings.append(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "{photo}: the photo's EXIF gives no camera (no "
                                            "focal length or pixel size): choose or create its "
                                            "camera"),
                                            photo=os.path.basename(path)))
                out.no_camera.append(path)
                continue
            cam = plan["camera_of"].get(name) or camera_name(proposal)
            known = {c.name: c for c in cameras}
            if cam in known:          # same name, another size: a crop or a rotated photo
                cam = "%s %dx%d" % (cam, proposal["width_px"], proposal["height_px"])
            if cam not in known:
                new = Camera(cam, proposal["width_px"], proposal["height_px"],
                             proposal["pixel_size_mm"], [proposal["c_mm"]] + [0.0] * 9)
                cameras.append(new)
                details[cam] = {"make": str(photo.exif.get("Make", "")),
                                "model": str(photo.exif.get("Model", "")
                                             or photo.exif.get("UniqueCameraModel", "")),
                                "lens": "%gmm" % proposal["c_mm"],
                                "serial": proposal.get("serial") or ""}
                pending_cams.append((new, details[cam]))
                out.new_cameras.append(cam)
        when = exif_time(photo.exif)
        if when and (out.taken is None or when < out.taken):
            out.taken = when
        pending_photos.append(Photo(epoch, name, cam, path, _exif_record(photo)))
    _check_cancel(feedback)
    with store.transaction():
        for cam, d in pending_cams:
            store.put_camera(cam, d["make"], d["model"], d["lens"], d["serial"])
        for p in pending_photos:
            store.add_photo(p)
            out.added.append(p.name)
            out.camera_of[p.name] = p.camera
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    return out


@dataclass
class AddPhotosRequest:
    site: str
    epoch: str
    paths: Sequence[str]
    camera: Optional[str] = None
    focal_mm: Optional[float] = None        # for photos whose EXIF has no focal length


def add_photos_job(request, feedback=None):
    """:func:`add_photos` as a job (opens the site itself: a task's thread
    cannot share the dock's connection)."""
    with open_site(request.site) as site:
        return add_photos(site, request.epoch, request.paths, request.camera, feedback,
                          request.focal_mm)


# --- detection -----------------------------------------------------------------------------

@dataclass
class DetectEpochRequest:
    site: str                               # site file
    epoch: str
    photos: Optional[Sequence[str]] = None  # None: every photo of the epoch
    polarity: str = "bright"                # bright (retro-reflective) or dark (printed)
    codes: Sequence[str] = ("ring12",)
    channel: str = "green"
    min_diameter_px: float = 5.0
    max_diameter_px: float = 60.0
    min_contrast: float = 0.03
    sigma_floor_px: Optional[float] = None  # None: SIGMA_FLOOR_PX
    match: bool = True                      # orient from the coded targets, match the others
    workers: Optional[int] = None           # photos detected side by side (None: one per core)


@dataclass
class DetectEpochResult:
    counts: Dict[str, int] = field(default_factory=dict)   # photo: targets stored
    kept: Dict[str, int] = field(default_factory=dict)     # photo: clicked/edited kept
    failed: List[str] = field(default_factory=list)        # photos that could not be read
    warnings: List[str] = field(default_factory=list)
    matching: Dict = field(default_factory=dict)           # statistics of the matching


def _match(site, epoch, found, out, feedback):
    """Uncoded targets named across the photos (as the pipeline does):
    orient from the coded targets, then match; rows of unmatched uncoded
    targets are dropped (a target seen once is no observation).  When the
    coded targets cannot orient the photos the provisional ids are kept and
    the reason is a warning."""
    from rockphoto_plugin.core.errors import AdjustmentError
    from rockphoto_plugin.core.pipeline import identify
    photos = {p.name: p for p in site.photos(epoch)}
    cams = site.cameras()
    cam_index = {c.name: k for k, c in enumerate(cams)}
    names = sorted(found)
    rows = [r for n in names for r in found[n]]
    try:
        named, stats, _flagged, warnings = identify(
            names, np.array([cam_index[photos[n].camera] for n in names], int), cams, rows)
    except (AdjustmentError, InputError, ValueError, np.linalg.LinAlgError) as exc:
        out.warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "uncoded targets not matched across the photos ({msg}); they "
                                    "keep their provisional ids"),
                                    msg=message_of(exc)))
        return found
    out.warnings.extend(warnings)
    out.matching = {k: v for k, v in stats.items() if isinstance(v, (int, float, str))}
    by_photo = {n: [] for n in names}
    for r in named:
        by_photo[r[0]].append(r)
    return by_photo


def detect_epoch(request, feedback=None):
    """Detect the targets in the photos of an epoch (seed 4.1.1, with the
    coded families asked for) and store them with source ``detected``,
    sigma at least :data:`SIGMA_FLOOR_PX`.  A photo's earlier *detected*
    observations are replaced; clicked, edited and imported ones are kept,
    and a detection within half a target diameter of one of them is left out.
    With ``match`` the photos are oriented from the coded targets and the
    uncoded ones get one name across the photos (:func:`core.pipeline.identify`).
    Everything is written in one transaction at the end: a cancel
    (:class:`Cancelled`) writes nothing.  A photo that cannot be read is named
    in ``warnings`` and the others go on."""
    from rockphoto_plugin.core.targets.photo_targets import (SIGMA_FLOOR_PX, background_warning,
                                                             check_codes, detect_photo)
    from rockphoto_plugin.core.parallel import ordered_map
    feedback = feedback or NoFeedback()
    codes = check_codes(request.codes)
    if request.polarity not in ("bright", "dark"):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "polarity must be bright or dark")), field="polarity")
    floor = SIGMA_FLOOR_PX if request.sigma_floor_px is None else request.sigma_floor_px
    out = DetectEpochResult()
    with open_site(request.site) as site:
        photos = site.photos(request.epoch)
        if request.photos is not None:
            wanted = set(request.photos)
            unknown = wanted - {p.name for p in photos}
            if unknown:
                raise SiteError(Message(QT_TRANSLATE_NOOP(
                                        "EngineMessages",
                                        "no photo {photo} in epoch '{epoch}'"),
                                        photo=", ".join(sorted(unknown)), epoch=request.epoch),
                                field="photos")
            photos = [p for p in photos if p.name in wanted]
        found, tilts = {}, []
        paths = [site.photo_path(p) for p in photos]    # the store stays in this thread

        def detect_one(k):
            # photos are independent: detected side by side in threads (OpenCV and
            # numpy release the GIL); a photo that cannot be read is reported, not raised
            try:
                img = read_photo(paths[k], request.channel,
                                 min_photo_side(request.max_diameter_px))
                rows, _, tilt = detect_photo(img.gray, photos[k].name, request.polarity,
                                             codes, request.min_diameter_px,
                                             request.max_diameter_px,
                                             min_contrast=request.min_contrast)
            except (InputError, OSError, ValueError, MemoryError) as exc:
                return None, exc
            return (rows, tilt), None

        results = ordered_map(detect_one, range(len(photos)), request.workers, "thread")
        for k, (ok, exc) in enumerate(results):
            _check_cancel(feedback)
            p = photos[k]
            feedback.progress((k + 1) / max(len(photos), 1) * 0.8, p.name)
            if exc is not None:
                out.failed.append(p.name)
                out.warnings.append(Message(QT_TRANSLATE_NOOP(
                                            "EngineMessages",
                                            "photo '{name}': {msg}"),
                                            name=p.name, msg=message_of(exc)))
                continue
            found[p.name], tilt = ok
            tilts.append(tilt)
        _check_cancel(feedback)
        if request.match and len(found) >= 2:
            feedback.progress(0.85, Message(QT_TRANSLATE_NOOP("EngineMessages", "matching")))
            found = _match(site, request.epoch, found, out, feedback)
            _check_cancel(feedback)
        feedback.progress(0.95, Message(QT_TRANSLATE_NOOP("EngineMessages", "writing")))
        with site.transaction():
            for name, rows in found.items():
                manual = [o for o in site.observations(request.epoch, name)
                          if o.source != "detected"]
                site.delete_observations(request.epoch, name, "detected")
                ids = {o.target for o in manual}
                xy = np.array([[o.col_px, o.row_px] for o in manual], float).reshape(-1, 2)
                detected = []
                for r in rows:
                    _, target, col, row, sigma, diam, kind, minor, angle = r
                    near = len(xy) and np.min(np.hypot(xy[:, 0] - col, xy[:, 1] - row)) < \
                        max(2.0, 0.5 * (diam if np.isfinite(diam) else 0.0))
                    if target in ids or near:
                        continue
                    extra = {k: round(float(v), 4) for k, v in (
                        ("diameter_px", diam), ("minor_px", minor),
                        ("angle_deg", math.degrees(angle) if np.isfinite(angle) else angle))
                        if np.isfinite(v)}
                    detected.append(Observation(
                        request.epoch, name, target, float(col), float(row),
                        max(float(sigma), floor), "detected", kind, extra))
                site.set_observations(detected)
                out.counts[name] = len(detected)
                out.kept[name] = len(manual)
    bg = background_warning(tilts)
    if bg:
        out.warnings.append(bg)
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    return out


# --- control, scale bars -------------------------------------------------------------------

def _names_in(path, columns):
    from rockphoto_plugin.core.project_files import read_table
    rows = read_table(path, columns)
    return sorted({rec[c] for _, rec in rows for c in columns if rec.get(c)})


def import_control(store, path):
    """Control points of a CSV (target,X,Y,Z and optionally sX,sY,sZ; checked
    as ``adjust`` checks them) into the site, replacing those of the same
    targets; returns the number imported.  One transaction."""
    from rockphoto_plugin.core.project_files import read_control
    targets = _names_in(path, ["target"])
    idx, xyz, sig = read_control(path, targets)
    with store.transaction():
        for t, x, s in zip(idx, xyz, sig):
            store.put_control(ControlPoint(targets[t], tuple(map(float, x)),
                                           tuple(map(float, s))))
    return len(idx)


def import_scalebars(store, path):
    """Scale bars of a CSV (from,to,length_m,sigma_m) into the site (a bar
    already there is not added twice); returns the number added."""
    from rockphoto_plugin.core.project_files import read_scalebars
    targets = _names_in(path, ["from", "to"])
    return add_new_scalebars(store, [Bar(targets[b.start], targets[b.end], b.length_m,
                                         b.sigma_m) for b in read_scalebars(path, targets)])


def import_bar_library(store, path):
    """A scale-bar library (bar,from_id,to_id,length_m,sigma_m: bars between
    two coded targets) into the site; returns the number added."""
    from rockphoto_plugin.core.targets.scalebars import read_bar_library
    return add_new_scalebars(store, [Bar(b["from_id"], b["to_id"], b["length_m"], b["sigma_m"],
                                         b["bar"]) for b in read_bar_library(path)])


def replace_control(store, points):
    """The site's control points become ``points`` (one transaction)."""
    with store.transaction():
        for c in store.control():
            store.delete_control(c.target)
        for p in points:
            store.put_control(p)


def replace_scalebars(store, bars):
    """The site's scale bars become ``bars`` (one transaction)."""
    with store.transaction():
        for b in store.scalebars():
            store.delete_scalebar(b.start, b.end)
        for b in bars:
            store.add_scalebar(b)


__all__ = ["AddPhotosRequest", "AddPhotosResult", "Cancelled", "DetectEpochRequest",
           "DetectEpochResult", "add_photos", "add_photos_job", "camera_name", "detect_epoch",
           "import_bar_library", "import_control", "import_scalebars",
           "replace_control", "replace_scalebars"]
