"""Write the client report (issue 18): gather the content
(:mod:`app.report_content`), assemble the print layout (:mod:`.layout`),
export it to one PDF.  The one job the command line, the Processing
algorithm and the dock's task share; it needs a running QgsApplication."""
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from typing import Optional, Sequence

from rockphoto_plugin.app.jobs import Cancelled, NoFeedback
from rockphoto_plugin.app.site_names import is_postgres_name
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.feedback import ProgressPart
from rockphoto_plugin.core.messages import QT_TRANSLATE_NOOP, Message
from rockphoto_plugin.core.outputs import check_output

from .texts import LANGUAGES, ReportTexts

PAPERS = ("a4", "a3")


@dataclass
class ReportRequest:
    out: str                                  # the PDF
    site: Optional[str] = None                # a site GeoPackage, or:
    epochs: Sequence[str] = ()                # site: epoch names; else adjust folders
    compare: Optional[str] = None             # compare output folder (folders only)
    georef: Optional[str] = None              # total-station file for the plan view
    ts: Optional[str] = None                  # total-station check points (Table 5.2.2)
    crs: Optional[str] = None                 # EPSG:NNNN
    lang: str = "en"
    paper: str = "a4"
    template: Optional[str] = None            # a user's .qpt (overrides paper)
    client: str = ""
    surveyor: str = ""


@dataclass
class ReportResult:
    out: str
    pages: int
    seconds: float
    level: Optional[str]
    moved: list


def check_request(req):
    """Everything that can be checked before any work, one clear line each."""
    if req.lang not in LANGUAGES:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "ja or en, not '{value}'"),
                                 value=req.lang), field="--lang")
    if req.paper not in PAPERS:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "a4 or a3, not '{value}'"),
                                 value=req.paper), field="--paper")
    if not req.site and not req.epochs:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages",
                                                   "give --site or --epochs")), field="--epochs")
    if req.template and not os.path.isfile(req.template):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file missing")),
                         path=req.template, field="--template")
    if req.site and not is_postgres_name(req.site) and not os.path.isfile(req.site):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "file missing")),
                         path=req.site, field="--site")
    check_output(req.out, "file")


def gather(req, feedback):
    from rockphoto_plugin.app.report_content import content_from_folders, content_from_site
    if req.site:
        return content_from_site(req.site, list(req.epochs) or None, req.georef, req.ts,
                                 req.crs, req.client, req.surveyor, feedback)
    return content_from_folders(list(req.epochs), req.compare, req.georef, req.ts, req.crs,
                                client=req.client, surveyor=req.surveyor, feedback=feedback)


def build_layout(req, project, asset_dir, feedback=None, content=None):
    """The report's QgsPrintLayout in ``project`` (its layers and plots kept
    in ``asset_dir``); returns (layout, content)."""
    from .layout import ReportLayout, template_path
    feedback = feedback or NoFeedback()
    content = content or gather(req, ProgressPart(feedback, 0.0, 0.7))
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    tr = ReportTexts(req.lang)
    rep = ReportLayout(project, content, tr, template_path(req.paper, req.template), asset_dir,
                       feedback)
    with tr.engine_language():
        layout = rep.build()
    return layout, content


def write_report(req, feedback=None):
    """The PDF of ``req``, written whole or not at all (a cancelled or failed
    job leaves no file and no temporary one)."""
    t0 = time.perf_counter()
    feedback = feedback or NoFeedback()
    check_request(req)
    content = gather(req, ProgressPart(feedback, 0.0, 0.7))
    if feedback.is_canceled():
        raise Cancelled("cancelled by the user")
    pages = write_pdf(req, content, ProgressPart(feedback, 0.7, 1.0))
    return ReportResult(req.out, pages, time.perf_counter() - t0, content.level,
                        [r.target for r in content.moved])


def write_pdf(req, content, feedback=None):
    """Assemble the layout of gathered ``content`` and export it (the UI
    thread's part of the dock's report task); returns the page count."""
    from qgis.core import QgsProject

    from .layout import export_pdf
    feedback = feedback or NoFeedback()
    asset_dir = tempfile.mkdtemp(prefix="rockphoto_report_")
    project = QgsProject()
    try:
        layout, _ = build_layout(req, project, asset_dir, feedback, content)
        if feedback.is_canceled():
            raise Cancelled("cancelled by the user")
        feedback.progress(0.9, "writing %s" % req.out)
        export_pdf(layout, req.out)
        pages = layout.pageCollection().pageCount()
        feedback.progress(1.0, "done")
        del layout
    finally:
        project.clear()
        shutil.rmtree(asset_dir, ignore_errors=True)
    return pages


def open_as_layout(req, content, project):
    """The report as a print layout of ``project`` (added to its layout
    manager, to edit in the layout designer and save as a template); its
    layers and plots are kept in ``<out>_files/`` beside the PDF's path.
    Returns the layout."""
    asset_dir = os.path.splitext(os.path.abspath(req.out))[0] + "_files"
    if os.path.isdir(asset_dir):
        shutil.rmtree(asset_dir)
    os.makedirs(asset_dir)
    layout, _ = build_layout(req, project, asset_dir, None, content)
    manager = project.layoutManager()
    base, k = layout.name(), 1
    while manager.layoutByName(layout.name()) is not None:
        k += 1
        layout.setName("%s (%d)" % (base, k))
    manager.addLayout(layout)
    return layout
