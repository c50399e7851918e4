"""Processing algorithm ``rockphoto:report`` (issue 18): the client report
as one PDF, from a site GeoPackage or from adjust/compare result folders.

A thin wrapper of ``report.job.write_report`` (the code of the ``report``
command).  It builds a print layout (Qt graphics items), so it runs in the
main thread (``FlagNoThreading``).
"""
from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.deformation_algorithms import GROUP_ID, run_job, split_folders

LANGUAGES = ["ja", "en"]
PAPERS = ["a4", "a3"]


class ReportAlgorithm(QgsProcessingAlgorithm):
    SITE = "SITE"
    EPOCHS = "EPOCHS"
    COMPARE = "COMPARE"
    GEOREF = "GEOREF"
    TS = "TS"
    CRS = "CRS"
    LANGUAGE = "LANGUAGE"
    PAPER = "PAPER"
    TEMPLATE = "TEMPLATE"
    CLIENT = "CLIENT"
    SURVEYOR = "SURVEYOR"
    OUTPUT = "OUTPUT"
    PAGES = "PAGES"
    LEVEL = "LEVEL"

    def tr(self, string):
        return QCoreApplication.translate("ReportAlgorithm", string)

    def createInstance(self):
        return ReportAlgorithm()

    def name(self):
        return "report"

    def displayName(self):
        return self.tr("Client report (PDF)")

    def group(self):
        return self.tr("Deformation")

    def groupId(self):
        return GROUP_ID

    def flags(self):
        return super().flags() | QgsProcessingAlgorithm.FlagNoThreading

    def shortHelpString(self):
        return "\n".join([
            self.tr("Writes the client report as one PDF built on a QGIS print layout: title "
                    "block, summary in plain words, face and plan maps, precision and "
                    "displacement tables, alerts with their actions, plots, method and "
                    "quality, appendix."),
            self.tr("Give a site GeoPackage (epochs: its epoch names, the reference first; "
                    "empty: the first and the latest adjusted epoch), or adjust output "
                    "folders with their compare output folder."),
            self.tr("The PDF is written whole or not at all."),
        ])

    def initAlgorithm(self, config=None):
        from rockphoto_plugin.report.texts import default_language
        self.addParameter(QgsProcessingParameterFile(
            self.SITE, self.tr("Site (GeoPackage)"), extension="gpkg", optional=True))
        self.addParameter(QgsProcessingParameterString(
            self.EPOCHS, self.tr("Epochs: site epoch names or result folders, the reference "
                                 "first (one per line or separated by ';')"),
            multiLine=True, optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.COMPARE, self.tr("Compare output folder (with result folders)"),
            behavior=QgsProcessingParameterFile.Folder, optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.GEOREF, self.tr("Total-station coordinates for the plan view (CSV)"),
            extension="csv", optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.TS, self.tr("Total-station check points (CSV)"), extension="csv",
            optional=True))
        self.addParameter(QgsProcessingParameterCrs(
            self.CRS, self.tr("Coordinate reference system"), optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            self.LANGUAGE, self.tr("Language"), options=[self.tr("Japanese"),
                                                          self.tr("English")],
            defaultValue=LANGUAGES.index(default_language())))
        self.addParameter(QgsProcessingParameterEnum(
            self.PAPER, self.tr("Paper"), options=[self.tr("A4 portrait"),
                                                    self.tr("A3 landscape")], defaultValue=0))
        self.addParameter(QgsProcessingParameterFile(
            self.TEMPLATE, self.tr("Print-layout template of your own (.qpt)"),
            extension="qpt", optional=True))
        self.addParameter(QgsProcessingParameterString(
            self.CLIENT, self.tr("Client"), optional=True))
        self.addParameter(QgsProcessingParameterString(
            self.SURVEYOR, self.tr("Surveyor"), optional=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT, self.tr("Report"), fileFilter="PDF (*.pdf)"))
        self.addOutput(QgsProcessingOutputNumber(self.PAGES, self.tr("Pages")))
        self.addOutput(QgsProcessingOutputString(self.LEVEL, self.tr("Management level")))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.report.job import ReportRequest, write_report

        site = self.parameterAsFile(parameters, self.SITE, context) or None
        epochs = split_folders(self.parameterAsString(parameters, self.EPOCHS, context))
        if not site and not epochs:
            raise QgsProcessingException(self.tr("Give a site or result folders"))
        crs = self.parameterAsCrs(parameters, self.CRS, context)
        crs_text = crs.authid() if isinstance(crs, QgsCoordinateReferenceSystem) and \
            crs.isValid() else None
        out = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        request = ReportRequest(
            out, site, epochs, self.parameterAsFile(parameters, self.COMPARE, context) or None,
            self.parameterAsFile(parameters, self.GEOREF, context) or None,
            self.parameterAsFile(parameters, self.TS, context) or None, crs_text,
            LANGUAGES[self.parameterAsEnum(parameters, self.LANGUAGE, context)],
            PAPERS[self.parameterAsEnum(parameters, self.PAPER, context)],
            self.parameterAsFile(parameters, self.TEMPLATE, context) or None,
            self.parameterAsString(parameters, self.CLIENT, context) or "",
            self.parameterAsString(parameters, self.SURVEYOR, context) or "")
        result = run_job(write_report, request, feedback)
        feedback.pushInfo(self.tr("Report written: {path} ({pages} pages)").format(
            path=result.out, pages=result.pages))
        return {self.OUTPUT: result.out, self.PAGES: result.pages,
                self.LEVEL: result.level or ""}
