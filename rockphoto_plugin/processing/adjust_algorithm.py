"""Processing algorithm ``rockphoto:adjust``: bundle adjustment of one epoch.

Thin wrapper: it reads the parameters, calls
``rockphoto_plugin.core.jobs.run_adjust`` and turns the engine's errors into
``QgsProcessingException`` with the same message.
"""
import os

from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.processing.feedback import ProcessingFeedbackAdapter
from rockphoto_plugin.processing.report_lines import push_summary
from rockphoto_plugin.gui.engine_messages import localize

#: datum choices, in the order of the DATUM enum; "auto" (None for the engine)
#: is the control datum when a control file is given, else inner-points
DATUMS = ["inner-points", "inner-all", "control", "auto"]
DEFAULT_CALIB = "default"
#: split-check choices, in the order of the SPLIT_CHECK enum ("" = none)
SPLIT_KEYS = ["", "camera", "series", "station"]
DEFAULT_SIGMA_PX = 0.1

#: files written by the engine into the output folder
OUTPUT_FILES = {
    "POINTS": "points.csv",
    "POINTS_COV": "points_cov.csv",
    "CAMERAS_OUT": "cameras.csv",
    "IMAGES_OUT": "images.csv",
    "RESIDUALS": "residuals.csv",
    "SUMMARY": "summary.json",
}


class AdjustAlgorithm(CheckedAlgorithm):
    CAMERAS = "CAMERAS"
    IMAGES = "IMAGES"
    OBSERVATIONS = "OBSERVATIONS"
    SCALEBARS = "SCALEBARS"
    CONTROL = "CONTROL"
    DATUM = "DATUM"
    CALIB = "CALIB"
    SPLIT_CHECK = "SPLIT_CHECK"
    SIGMA_PX = "SIGMA_PX"
    LOAD_POINTS = "LOAD_POINTS"
    OUTPUT = "OUTPUT"
    SIGMA0 = "SIGMA0"
    SIGMA0_PX = "SIGMA0_PX"
    RMS_PX = "RMS_PX"
    SIGMA_XYZ = "SIGMA_XYZ"

    def tr(self, string):
        return QCoreApplication.translate("AdjustAlgorithm", string)

    def createInstance(self):
        return AdjustAlgorithm()

    def name(self):
        return "adjust"

    def displayName(self):
        return self.tr("Bundle adjustment")

    def group(self):
        return self.tr("Photogrammetry")

    def groupId(self):
        return "photogrammetry"

    def shortHelpString(self):
        return "\n".join([
            self.tr("Adjusts one epoch of target photographs by a self-calibrating bundle "
                    "adjustment and writes points.csv, points_cov.csv, cameras.csv, "
                    "images.csv, residuals.csv and summary.json into the output folder."),
            self.tr("Input files are UTF-8 CSV with one header row: cameras "
                    "(camera,width_px,height_px,pixel_size_mm,c_mm,...), images "
                    "(image,camera,...), observations (image,target,col_px,row_px[,sigma_px]), "
                    "optional scale bars (from,to,length_m,sigma_m) and control points "
                    "(target,X,Y,Z,sX,sY,sZ)."),
            self.tr("Lens model: default (Brown's c,xp,yp,k1,k2,k3,p1,p2, and the affinity "
                    "b1,b2 when the data show it significant), extended (also polynomial "
                    "corrections of degree 3–6, each group kept when significant), brown, a "
                    "comma-separated list of free parameters such as c,xp,yp,k1,k2, or none "
                    "for a calibrated camera."),
            self.tr("Split check: adjust two independent photo sets (by camera, series or "
                    "station) alone and compare them, a check of the stated precision that "
                    "needs no reference."),
        ])

    def initAlgorithm(self, config=None):
        csv_ext = "csv"
        self.addParameter(QgsProcessingParameterFile(
            self.CAMERAS, self.tr("Cameras file (CSV)"), extension=csv_ext))
        self.addParameter(QgsProcessingParameterFile(
            self.IMAGES, self.tr("Images file (CSV)"), extension=csv_ext))
        self.addParameter(QgsProcessingParameterFile(
            self.OBSERVATIONS, self.tr("Image observations file (CSV)"), extension=csv_ext))
        self.addParameter(QgsProcessingParameterFile(
            self.SCALEBARS, self.tr("Scale bars file (CSV)"), extension=csv_ext,
            optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.CONTROL, self.tr("Control points file (CSV)"), extension=csv_ext,
            optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            self.DATUM, self.tr("Datum"),
            options=[self.tr("inner constraints on the targets (G3)"),
                     self.tr("inner constraints on the photos and targets (G1G3)"),
                     self.tr("control points"),
                     self.tr("auto (control if a control file is given)")],
            defaultValue=3))
        self.addParameter(QgsProcessingParameterString(
            self.CALIB, self.tr("Lens model or free interior parameters"),
            defaultValue=DEFAULT_CALIB))
        self.addParameter(QgsProcessingParameterEnum(
            self.SPLIT_CHECK, self.tr("Split check of the stated precision"),
            options=[self.tr("none"), self.tr("by camera"), self.tr("by photo series (folder)"),
                     self.tr("by station")], defaultValue=0))
        sigma = QgsProcessingParameterNumber(
            self.SIGMA_PX, self.tr("A-priori image sigma (px)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=DEFAULT_SIGMA_PX,
            minValue=0.0)
        self.addParameter(sigma)
        self.addParameter(QgsProcessingParameterBoolean(
            self.LOAD_POINTS, self.tr("Open the adjusted points as a layer"),
            defaultValue=False))
        self.addParameter(QgsProcessingParameterFolderDestination(
            self.OUTPUT, self.tr("Output folder")))

        self.addOutput(QgsProcessingOutputNumber(self.SIGMA0, self.tr("Sigma naught")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SIGMA0_PX, self.tr("Sigma naught (px)")))
        self.addOutput(QgsProcessingOutputNumber(self.RMS_PX, self.tr("RMS of residuals (px)")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SIGMA_XYZ, self.tr("Mean point sigma XYZ (m)")))
        for key, filename in OUTPUT_FILES.items():
            self.addOutput(QgsProcessingOutputFile(key, filename))

    def processAlgorithm(self, parameters, context, feedback):
        # Imported here so that the provider lists its algorithms even when the
        # engine cannot be imported (the error then surfaces on run, clearly).
        from rockphoto_plugin.core.errors import AdjustmentError, InputError
        from rockphoto_plugin.core.outputs import check_output
        from rockphoto_plugin.core.jobs import run_adjust

        def path_or_none(name):
            value = self.parameterAsFile(parameters, name, context)
            return value or None

        cameras = path_or_none(self.CAMERAS)
        images = path_or_none(self.IMAGES)
        observations = path_or_none(self.OBSERVATIONS)
        scalebars = path_or_none(self.SCALEBARS)
        control = path_or_none(self.CONTROL)
        datum_index = self.parameterAsEnum(parameters, self.DATUM, context)
        if not 0 <= datum_index < len(DATUMS):
            raise QgsProcessingException(self.tr("Invalid datum index: {}").format(datum_index))
        datum = DATUMS[datum_index] if DATUMS[datum_index] != "auto" else None
        calib = (self.parameterAsString(parameters, self.CALIB, context) or "").strip()
        if not calib:
            calib = "none"
        split_index = self.parameterAsEnum(parameters, self.SPLIT_CHECK, context)
        split_by = SPLIT_KEYS[split_index] if 0 <= split_index < len(SPLIT_KEYS) else ""
        sigma_px = self.parameterAsDouble(parameters, self.SIGMA_PX, context)
        out_dir = self.parameterAsString(parameters, self.OUTPUT, context)
        if not out_dir:
            raise QgsProcessingException(self.tr("No output folder given"))
        try:                        # (under /sys, or a file in the way: one line, not a traceback)
            check_output(out_dir, "folder", option=self.OUTPUT)
        except InputError as exc:
            raise QgsProcessingException(localize(exc))

        feedback.pushInfo(self.tr("Datum: {}; free interior parameters: {}").format(
            datum or DATUMS[3], calib))
        try:
            summary = run_adjust(
                cameras, images, observations, out_dir,
                scalebars=scalebars, control=control, datum=datum, calib=calib,
                sigma_px=sigma_px, split_by=split_by or None,
                feedback=ProcessingFeedbackAdapter(feedback))
        except (InputError, AdjustmentError) as exc:
            raise QgsProcessingException(localize(exc))
        summary = summary or {}

        push_summary(feedback, summary)

        results = {
            self.OUTPUT: out_dir,
            self.SIGMA0: _number(summary.get("sigma0")),
            self.SIGMA0_PX: _number(summary.get("sigma0_px")),
            self.RMS_PX: _number(summary.get("rms_px")),
            self.SIGMA_XYZ: _number(summary.get("sigma_XYZ")),
        }
        for key, filename in OUTPUT_FILES.items():
            path = os.path.join(out_dir, filename)
            results[key] = path if os.path.exists(path) else None

        if self.parameterAsBoolean(parameters, self.LOAD_POINTS, context) and results["POINTS"]:
            self._load_points(results["POINTS"], context, feedback)
        return results

    def _load_points(self, path, context, feedback):
        """Open points.csv (object system, metres, no CRS) as a point layer."""
        uri = "file:///{}?type=csv&delimiter=,&xField=X&yField=Y&zField=Z&detectTypes=yes".format(
            os.path.abspath(path).lstrip("/"))
        layer = QgsVectorLayer(uri, self.tr("RockPhoto points"), "delimitedtext")
        if not layer.isValid():
            feedback.pushWarning(self.tr("Could not open {} as a layer").format(path))
            return
        context.temporaryLayerStore().addMapLayer(layer)
        details = context.LayerDetails(self.tr("RockPhoto points"), context.project(),
                                       self.OUTPUT)
        context.addLayerToLoadOnCompletion(layer.id(), details)


def _number(value):
    try:
        return float(value)
    except (TypeError, ValueError):
        return None
