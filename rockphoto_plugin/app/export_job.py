"""Export the deformation results as GeoPackage layers (issue 10): the typed
job the ``export`` command, the Processing algorithm and the desktop share.

Reads ``adjust`` output folders (points.csv, points_cov.csv, summary.json,
images.csv), an optional ``compare`` output folder (displacements.csv,
strain.csv, alignment.json), total-station files for georeferencing and for
the check, builds the layers (:mod:`map_layers`) and writes them into the
GeoPackage in one transaction (:mod:`gpkg_layers`), with ``georef.json``
beside it (the transformation, residuals per target and their RMS).
"""
import csv
import json
import os
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np

from rockphoto_plugin.core.crs import crs_info
from rockphoto_plugin.core.deformation.alignment import Transform
from rockphoto_plugin.core.deformation.epochs import read_epoch
from rockphoto_plugin.core.deformation.tsfile import TsPoints, read_ts_points
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP
from rockphoto_plugin.core.outputs import atomic_path, check_output, json_text, write_file
from rockphoto_plugin.core.project_files import read_table
from rockphoto_plugin.core.sima import sima_bytes

from .gpkg_layers import Srs, write_layers
from .site_names import is_postgres_name, masked
from .jobs import Cancelled, NoFeedback
from .map_layers import CompareData, LayerInputs, LayerOptions, build_layers
from rockphoto_plugin.core.messages import message_of

TRANSFORMS = ("similarity", "rigid")


@dataclass
class ExportLayersRequest:
    epochs: Sequence[str]                 # adjust output folders (the reference first)
    out: str                              # GeoPackage: new, or existing (layers replaced);
    #                                       or a PostgreSQL site (postgresql://…?site=KEY)
    crs: Optional[str] = None             # EPSG:NNNN of the map layers
    compare: Optional[str] = None         # compare output folder
    georef: Optional[str] = None          # total-station coordinates of >= 3 targets
    ts: Optional[str] = None              # total-station points to check against
    transform: str = "similarity"         # or rigid
    ts_xy: str = "auto"                   # X,Y columns: auto (by the CRS), ne, en
    ts_sigma_mm: float = 3.0
    exaggeration: Optional[float] = None  # None: a round automatic factor
    ellipses: bool = False
    face: bool = True
    epochs_in_crs: bool = False           # the adjustment's control was in the CRS already
    reject: bool = True
    report: Optional[str] = None          # georef.json (default: beside ``out``)
    sima: Optional[str] = None            # SIMA file of the last epoch's targets in the CRS


@dataclass
class ExportLayersResult:
    out: str
    layers: Dict[str, int]                # layer name -> number of features
    exaggeration: float
    georef_rms_mm: Optional[float] = None
    georef_excluded: List[str] = field(default_factory=list)
    report_path: Optional[str] = None
    report: dict = field(default_factory=dict)
    warnings: List[str] = field(default_factory=list)
    messages: List[str] = field(default_factory=list)
    sima_path: Optional[str] = None


def sima_of_targets(build, path, epoch=None):
    """SIMA bytes (:func:`core.sima.sima_bytes`) of the map ``targets`` of
    ``epoch`` (default: the last one), and that epoch's label; InputError
    without map layers (no CRS/georeferencing)."""
    layer = build.layer("targets")
    if layer is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "a SIMA file holds map coordinates: "
                                    "georeference the targets first (--georef with --crs, "
                                    "or --epochs-in-crs)")), path=path, field="--sima")
    labels = [a["epoch"] for _p, a in layer.features]
    label = epoch or (labels[-1] if labels else None)
    feats = [(p, a) for p, a in layer.features if a["epoch"] == label]
    if not feats:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "no target of epoch '{epoch}' to write"),
                                 epoch=label), path=path, field="--sima")
    return sima_bytes([a["target"] for _p, a in feats], np.array([p for p, _a in feats]),
                      "rockphoto %s" % label, path), label, len(feats)


def ts_points(source, first_axis_north=True, xy_order="auto"):
    """Total-station points: None, a file (CSV or SIMA, read by
    :func:`tsfile.read_ts_points`) or TsPoints already read (a QGIS layer:
    :func:`ts_layer.ts_points_from_records`)."""
    if source is None or source == "":
        return None
    if isinstance(source, TsPoints):
        return source
    return read_ts_points(source, first_axis_north, xy_order)


def srs_of(info) -> Srs:
    """gpkg_spatial_ref_sys row of a :class:`core.crs.CrsInfo`."""
    return Srs(info.code if info.auth == "EPSG" else 980000 + info.code % 10000, info.name,
               info.auth, info.code, info.wkt, info.name)


def _num(v):
    if v in ("", None):
        return float("nan")
    if v in ("true", "false"):
        return v == "true"
    try:
        return float(v)
    except ValueError:
        return v


def read_compare_folder(folder) -> CompareData:
    """A ``compare`` output folder as :class:`CompareData`."""
    folder = str(folder)
    if not os.path.isdir(folder):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not a folder (expected a compare output folder)")), path=folder,
                         field="--compare")
    p_al = os.path.join(folder, "alignment.json")
    try:
        with open(p_al, encoding="utf-8") as fh:
            al = json.load(fh)
    except FileNotFoundError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "file missing (not a compare output folder?)")),
                         path=p_al) from None
    except ValueError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "invalid JSON: {msg}"),
                                 msg=message_of(exc)), path=p_al) from None
    tr, paths = {}, {}
    try:
        for e in al["epochs"]:
            t = e["transformation"]
            tr[e["epoch"]] = Transform(float(t["scale"]), np.array(t["rotation"], float),
                                       np.array(t["translation_m"], float))
            paths[e["epoch"]] = e.get("path")
        reference = al["reference"]
        paths.setdefault(reference, al.get("reference_path"))
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "not the alignment of a compare output ({msg})"),
                                 msg=message_of(exc)),
                         path=p_al) from None

    def rows(name, text_fields):
        p = os.path.join(folder, name)
        if not os.path.isfile(p):
            raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file missing")), path=p)
        with open(p, newline="", encoding="utf-8-sig") as fh:     # written with a BOM
            out = []
            for r in csv.DictReader(fh):
                out.append({k: (v if k in text_fields else _num(v)) for k, v in r.items()})
            return out
    disp = rows("displacements.csv", ("target", "epoch", "level", "test", "familywise"))
    strain = rows("strain.csv", ("triangle", "a", "b", "c", "epoch"))
    return CompareData(reference, tr, disp, strain, float(al.get("alpha", 0.05)), paths)


def read_stations(folder, label):
    """Camera positions (image, xyz) of an adjust folder's images.csv (none if absent)."""
    p = os.path.join(folder, "images.csv")
    if not os.path.isfile(p):
        return []
    out = []
    for _line, rec in read_table(p, ["image", "x0", "y0", "z0"]):
        try:
            out.append((rec["image"], np.array([float(rec[k]) for k in ("x0", "y0", "z0")])))
        except ValueError:
            continue
    return out


def check_same_epochs(epochs, cmp, compare_path):
    """InputError (field ``--compare``) when the comparison was made from
    other epoch folders than those exported: its displacements and strains
    would be drawn beside epochs they do not belong to."""
    if cmp is None:
        return
    known = [p for p in cmp.paths.values() if p]
    if len(known) == len(cmp.paths) and known:
        compared = {os.path.realpath(p): p for p in known}
        exported = {os.path.realpath(e.path): e.path for e in epochs}
    else:                                  # (a comparison that kept no folders: by label)
        compared = {lab: lab for lab in cmp.paths}
        exported = {e.label: e.label for e in epochs}
    missing = [compared[k] for k in compared if k not in exported]
    extra = [exported[k] for k in exported if k not in compared]
    if missing or extra:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the comparison was made from other epochs than --epochs "
            "(compared, not exported: {missing}; exported, not compared: {extra}): give the "
            "comparison's epochs or compare these"),
            missing=", ".join(missing) or "-", extra=", ".join(extra) or "-"),
            path=compare_path, field="--compare")


def _label_epochs(epochs, cmp):
    """Give the epochs the labels the comparison used (matched by folder)."""
    if cmp is None:
        return
    by_path = {os.path.realpath(p): lab for lab, p in cmp.paths.items() if p}
    for ep in epochs:
        lab = by_path.get(os.path.realpath(ep.path))
        if lab is not None:
            ep.label = lab


def export_layers(request: ExportLayersRequest, feedback=None) -> ExportLayersResult:
    """Read, build and write every layer; see the module doc."""
    feedback = feedback or NoFeedback()
    if not request.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "give at least one epoch folder")), field="--epochs")
    if request.transform not in TRANSFORMS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "similarity or rigid, not {transform!r}"),
                                 transform=request.transform), field="--transform")
    if not request.ts_sigma_mm > 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be positive, not {ts_sigma_mm}"),
                                 ts_sigma_mm=request.ts_sigma_mm), field="--ts-sigma-mm")
    into_database = is_postgres_name(request.out)
    if not into_database:
        check_output(request.out, "file")
    if request.sima:
        check_output(request.sima, "file", "--sima")
    info = crs_info(request.crs) if request.crs else None
    if info is None and (request.georef or request.ts or request.epochs_in_crs):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "give the CRS of the total-station coordinates (e.g. EPSG:6677)")),
                         field="--crs")
    epochs = []
    for i, folder in enumerate(request.epochs):
        if feedback.is_canceled():
            raise Cancelled("cancelled by the user")
        feedback.progress(0.05 * i / len(request.epochs), Message(QT_TRANSLATE_NOOP(
                                                                  "EngineMessages",
                                                                  "reading {folder}"),
                                                                  folder=folder))
        epochs.append(read_epoch(folder))
    cmp = read_compare_folder(request.compare) if request.compare else None
    check_same_epochs(epochs, cmp, request.compare)
    _label_epochs(epochs, cmp)
    north = info.first_axis_north if info else True
    inputs = LayerInputs(
        epochs, cmp, {e.label: read_stations(e.path, e.label) for e in epochs},
        ts_points(request.georef, north, request.ts_xy),
        ts_points(request.ts, north, request.ts_xy))
    inputs.stations = {k: v for k, v in inputs.stations.items() if v}
    if into_database:
        with _database_site(request.out, request.crs) as site:
            return _build_and_write(inputs, info, request, request.out, feedback, site)
    return _build_and_write(inputs, info, request, request.out, feedback)


def _database_site(name, crs):
    """The PostgreSQL site ``--out`` names: opened, or made (key as its name)."""
    from .postgis_store import list_sites, parse_site_name
    from .site_store import create_site, open_site
    key = parse_site_name(name)[1]
    if key in {k for k, _title in list_sites(name)}:
        return open_site(name)
    return create_site(name, key, crs or "")


def _options(request):
    return LayerOptions(transform=request.transform, ts_sigma_mm=request.ts_sigma_mm,
                        exaggeration=request.exaggeration, ellipses=request.ellipses,
                        face=request.face, epochs_in_crs=request.epochs_in_crs,
                        reject=request.reject)


def _build_and_write(inputs, info, request, out, feedback, site=None):
    in_database = is_postgres_name(out)
    out = masked(out)                   # (what is shown: no password)
    build = build_layers(inputs, srs_of(info) if info else None, _options(request), feedback)
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    sima = None
    if getattr(request, "sima", None):
        sima = sima_of_targets(build, request.sima)        # checked before anything is written
    feedback.progress(0.85, Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "writing {out}"),
                                    out=out))
    if site is not None:
        site.write_map_layers(build.layers)
    else:
        write_layers(out, build.layers)
    report_path = None
    if build.georef is not None or request.epochs_in_crs:
        report_path = request.report or os.path.join(
            os.getcwd() if in_database else os.path.dirname(os.path.abspath(out)),
            "georef.json")
        write_file(report_path, json_text(dict(build.report, gpkg=out)))
    feedback.progress(1.0, Message(QT_TRANSLATE_NOOP("EngineMessages", "done")))
    counts = {lyr.name: len(lyr.features) for lyr in build.layers}
    messages = list(build.messages) + [Message(QT_TRANSLATE_NOOP(
        "EngineMessages", "export: {n} layers written to {path} ({layers}); arrows ×{factor:g}"),
        n=len(counts), path=out, layers=", ".join("%s %d" % kv for kv in counts.items()),
        factor=build.exaggeration)]
    if sima is not None:
        data, label, n = sima
        with atomic_path(request.sima) as tmp, open(tmp, "wb") as fh:
            fh.write(data)
        messages.append(Message(QT_TRANSLATE_NOOP(
                                "EngineMessages",
                                "export: {n} targets of epoch {epoch} written as SIMA "
                                "(X = north, Y = east, Shift_JIS) to {path}"),
                                n=n, epoch=label, path=request.sima))
    fit = build.georef
    return ExportLayersResult(out, counts, build.exaggeration,
                              None if fit is None else fit.rms_m * 1e3,
                              [] if fit is None else [t for t, _ in fit.excluded],
                              report_path, build.report, list(build.warnings), messages,
                              request.sima if sima is not None else None)


@dataclass
class SiteLayersRequest:
    """The layers of a site's epochs written into the site file itself."""
    site: str                             # site GeoPackage
    epochs: Sequence[str]                 # epoch names (their latest runs), the reference first
    compare: Optional[dict] = None        # CompareEpochsResult.report (analysis.compare's dict)
    crs: Optional[str] = None             # None: the site's CRS (site info "crs")
    georef: Optional[str] = None
    ts: Optional[str] = None
    transform: str = "similarity"
    ts_xy: str = "auto"
    ts_sigma_mm: float = 3.0
    exaggeration: Optional[float] = None
    ellipses: bool = False
    face: bool = True
    epochs_in_crs: bool = False
    reject: bool = True
    report: Optional[str] = None          # georef.json (default: beside the site file)
    sima: Optional[str] = None            # SIMA file of the last epoch's targets in the CRS


def site_layers(request: SiteLayersRequest, feedback=None) -> ExportLayersResult:
    """Build the layers from the site's latest runs (and a comparison made by
    ``compare_job.compare_epochs``) and write them into the site file in one
    transaction."""
    from .compare_job import epoch_from_site
    from .map_layers import compare_data_from_result
    from .site_store import open_site

    feedback = feedback or NoFeedback()
    if not request.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "choose at least one epoch")), field="epochs")
    if request.sima:
        check_output(request.sima, "file", "sima")
    with open_site(request.site) as site:
        crs = request.crs or site.info().get("crs") or None
        info = crs_info(crs, "crs") if crs else None
        if info is None and (request.georef or request.ts or request.epochs_in_crs):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "the site has no CRS: choose one (e.g. EPSG:6677)")),
                             field="crs")
        epochs, stations = [], {}
        for name in request.epochs:
            ep = epoch_from_site(site, name)
            epochs.append(ep)
            st = site.result_stations(site.runs(name)[-1]["id"])
            if st:
                stations[ep.label] = st
        north = info.first_axis_north if info else True
        inputs = LayerInputs(
            epochs, compare_data_from_result(request.compare) if request.compare else None,
            stations,
            ts_points(request.georef, north, request.ts_xy),
            ts_points(request.ts, north, request.ts_xy))
        return _build_and_write(inputs, info, request, request.site, feedback, site)
