"""Processing algorithm ``rockphoto:pipeline``: photos to coordinates (issue 3).

Thin wrapper over :func:`rockphoto_plugin.core.pipeline.run_pipeline` — detect,
identify coded targets, find scale bars from the bar library, orient from the
coded targets, match the uncoded targets, adjust, correct the targets'
perspective eccentricity, adjust again.  Engine errors become
``QgsProcessingException`` with the same message.
"""

from qgis.core import (
    QgsProcessingParameterBoolean,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.core.camera_model import DEFAULT_CALIB
from rockphoto_plugin.processing.detect_algorithm import (CHANNELS, POLARITIES, channel_labels,
                                                          polarity_labels)
from rockphoto_plugin.processing.feedback import LocalizedFeedback
from rockphoto_plugin.processing.report_lines import push_summary
from rockphoto_plugin.gui.engine_messages import localize


class PipelineAlgorithm(CheckedAlgorithm):
    IMAGES = "IMAGES"
    CAMERAS = "CAMERAS"
    BARS_LIBRARY = "BARS_LIBRARY"
    SCALEBARS = "SCALEBARS"
    CONTROL = "CONTROL"
    POLARITY = "POLARITY"
    CODES = "CODES"
    CHANNEL = "CHANNEL"
    CALIB = "CALIB"
    ECCENTRICITY = "ECCENTRICITY"
    OUTPUT = "OUTPUT"
    SIGMA0_PX = "SIGMA0_PX"
    SIGMA_XYZ = "SIGMA_XYZ"
    MATCHED = "MATCHED"

    def tr(self, string):
        return QCoreApplication.translate("PipelineAlgorithm", string)

    def createInstance(self):
        return PipelineAlgorithm()

    def name(self):
        return "pipeline"

    def displayName(self):
        return self.tr("Photos to coordinates (detect, match, adjust)")

    def group(self):
        return self.tr("Photogrammetry")

    def groupId(self):
        return "photogrammetry"

    def shortHelpString(self):
        return "\n".join([
            self.tr("Detects and decodes the targets in the photos, finds the scale bars of "
                    "the bar library by their coded targets, orients the photos from the "
                    "coded targets, matches the uncoded targets across photos and runs the "
                    "bundle adjustment."),
            self.tr("The perspective eccentricity of the circular targets (the centre of a "
                    "target's imaged ellipse is not the image of its centre) is estimated "
                    "from a first adjustment and removed before the final one."),
            self.tr("Coded families: ring12, ring14, mmvii14 (MicMac MMVII's 14-bit targets, "
                    "their numbering), aruco[:DICT_4X4_50] (comma-separated). Once the photos "
                    "are oriented, a coded target read as a wrong code (a ring partly in "
                    "shadow) is found by its ray and given back to the target it images."),
            self.tr("Writes the adjust output folder plus observations.csv (with the applied "
                    "correction), scalebars.csv and matching.json (matching and eccentricity "
                    "statistics, warnings, the ambiguous cases left out)."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.IMAGES, self.tr("Images file (CSV: image,camera,path)"), extension="csv"))
        self.addParameter(QgsProcessingParameterFile(
            self.CAMERAS, self.tr("Cameras file (CSV)"), extension="csv"))
        self.addParameter(QgsProcessingParameterFile(
            self.BARS_LIBRARY, self.tr("Scale bar library (CSV) [bar,from_id,to_id,length_m,"
                                       "sigma_m]"), extension="csv", optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.SCALEBARS, self.tr("Scale bars file (CSV)"), extension="csv", optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.CONTROL, self.tr("Control points file (CSV)"), extension="csv", optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            self.POLARITY, self.tr("Target polarity"), options=polarity_labels(),
            defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            self.CHANNEL, self.tr("Colour band measured (green avoids lateral chromatic "
                                  "aberration)"), options=channel_labels(), defaultValue=0))
        self.addParameter(QgsProcessingParameterString(
            self.CODES, self.tr("Coded target families"), defaultValue="ring12"))
        self.addParameter(QgsProcessingParameterString(
            self.CALIB, self.tr("Free interior parameters"), defaultValue=DEFAULT_CALIB))
        self.addParameter(QgsProcessingParameterBoolean(
            self.ECCENTRICITY, self.tr("Correct the perspective eccentricity of the targets"),
            defaultValue=True))
        self.addParameter(QgsProcessingParameterFolderDestination(
            self.OUTPUT, self.tr("Output folder")))
        self.addOutput(QgsProcessingOutputNumber(self.SIGMA0_PX, self.tr("sigma0 (px)")))
        self.addOutput(QgsProcessingOutputNumber(self.SIGMA_XYZ, self.tr("sigma XYZ (m)")))
        self.addOutput(QgsProcessingOutputNumber(self.MATCHED,
                                                 self.tr("Uncoded targets matched")))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.core.errors import AdjustmentError, InputError
        from rockphoto_plugin.core.outputs import check_output
        from rockphoto_plugin.core.pipeline import run_pipeline

        def path(name):
            value = self.parameterAsFile(parameters, name, context)
            return value or None

        out = self.parameterAsString(parameters, self.OUTPUT, context)
        if not out:
            raise QgsProcessingException(self.tr("No output folder given"))
        try:                        # (under /sys, or a file in the way: one line, not a traceback)
            check_output(out, "folder", option=self.OUTPUT)
        except InputError as exc:
            raise QgsProcessingException(localize(exc))
        codes = tuple(c.strip().lower() for c in
                      (self.parameterAsString(parameters, self.CODES, context) or "").split(",")
                      if c.strip())
        calib = (self.parameterAsString(parameters, self.CALIB, context) or "").strip() or "none"
        try:
            s = run_pipeline(path(self.IMAGES), path(self.CAMERAS), out,
                             scalebars=path(self.SCALEBARS), bars_library=path(self.BARS_LIBRARY),
                             control=path(self.CONTROL),
                             polarity=POLARITIES[self.parameterAsEnum(parameters, self.POLARITY,
                                                                      context)],
                             channel=CHANNELS[self.parameterAsEnum(parameters, self.CHANNEL,
                                                                   context)],
                             codes=codes, calib=calib, feedback=LocalizedFeedback(feedback),
                             eccentricity=self.parameterAsBoolean(parameters, self.ECCENTRICITY,
                                                                  context))
        except (InputError, AdjustmentError) as exc:
            raise QgsProcessingException(localize(exc))
        push_summary(feedback, s)
        feedback.setProgress(100)
        return {self.OUTPUT: out, self.SIGMA0_PX: s["sigma0_px"], self.SIGMA_XYZ: s["sigma_XYZ"],
                self.MATCHED: s["matching"]["tracks"]}
