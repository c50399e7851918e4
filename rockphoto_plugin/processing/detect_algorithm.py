"""Processing algorithm ``rockphoto:detect``: targets in photos (issue 3).

Thin wrapper over the ``detect`` command's ``run()`` (its parser supplies the
defaults and checks); ``InputError`` becomes ``QgsProcessingException`` with the
same message, photos that cannot be read are reported as warnings.
"""

from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.processing.deformation_algorithms import run_job

POLARITIES = ["bright", "dark", "auto"]
# = core.photos.CHANNELS, written out: importing core.photos would load OpenCV
# when QGIS loads the provider
CHANNELS = ["green", "red", "blue", "luma"]
CENTRES = ["ellipse", "centroid"]


def polarity_labels():
    """The translated labels of POLARITIES (same order)."""
    translate = QCoreApplication.translate
    return [translate("RockPhotoOptions", "bright (retro-reflective)"),
            translate("RockPhotoOptions", "dark (printed on white)"),
            translate("RockPhotoOptions", "automatic")]


def channel_labels():
    """The translated labels of CHANNELS (same order)."""
    translate = QCoreApplication.translate
    return [translate("RockPhotoOptions", "green"), translate("RockPhotoOptions", "red"),
            translate("RockPhotoOptions", "blue"),
            translate("RockPhotoOptions", "luma (grey mix)")]


def centre_labels():
    """The translated labels of CENTRES (same order)."""
    translate = QCoreApplication.translate
    return [translate("RockPhotoOptions", "ellipse fit"),
            translate("RockPhotoOptions", "centroid (eq. 4.1.1)")]


class DetectAlgorithm(CheckedAlgorithm):
    IMAGES = "IMAGES"
    POLARITY = "POLARITY"
    CODES = "CODES"
    CHANNEL = "CHANNEL"
    MIN_DIAMETER_PX = "MIN_DIAMETER_PX"
    MAX_DIAMETER_PX = "MAX_DIAMETER_PX"
    CENTRE = "CENTRE"
    OUTPUT = "OUTPUT"
    OBSERVATIONS = "OBSERVATIONS"
    CODED = "CODED"
    SKIPPED = "SKIPPED"

    def tr(self, string):
        return QCoreApplication.translate("DetectAlgorithm", string)

    def createInstance(self):
        return DetectAlgorithm()

    def name(self):
        return "detect"

    def displayName(self):
        return self.tr("Detect targets in photos")

    def group(self):
        return self.tr("Photogrammetry")

    def groupId(self):
        return "photogrammetry"

    def shortHelpString(self):
        return "\n".join([
            self.tr("Detects circular targets in photos, decodes coded targets and writes "
                    "the image observations file (image,target,col_px,row_px,sigma_px,"
                    "diameter_px,kind) for the bundle adjustment."),
            self.tr("Images: images.csv (image,camera,path; paths relative to its folder) "
                    "or one photo. Coded families: ring12, ring14, mmvii14 (MicMac MMVII's "
                    "14-bit targets, their numbering), aruco[:DICT_4X4_50] (comma-separated) "
                    "or none. Photos that cannot be read are skipped with a warning."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.IMAGES, self.tr("Images file (CSV) or one photo"),
            fileFilter=self.tr("Image lists and photos (*.csv *.jpg *.jpeg *.png *.tif "
                               "*.tiff);;All files (*.*)")))
        self.addParameter(QgsProcessingParameterEnum(
            self.POLARITY, self.tr("Target polarity"), options=polarity_labels(),
            defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            self.CHANNEL, self.tr("Colour band measured (green avoids lateral chromatic "
                                  "aberration)"), options=channel_labels(), defaultValue=0))
        self.addParameter(QgsProcessingParameterString(
            self.CODES, self.tr("Coded target families"), defaultValue="ring12"))
        self.addParameter(QgsProcessingParameterNumber(
            self.MIN_DIAMETER_PX, self.tr("Minimum target diameter (px)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=5.0, minValue=0.0))
        self.addParameter(QgsProcessingParameterNumber(
            self.MAX_DIAMETER_PX, self.tr("Maximum target diameter (px)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=60.0, minValue=1.0))
        self.addParameter(QgsProcessingParameterEnum(
            self.CENTRE, self.tr("Target centre"), options=centre_labels(), defaultValue=0))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT, self.tr("Image observations file (CSV)"),
            fileFilter=self.tr("CSV files (*.csv)")))
        self.addOutput(QgsProcessingOutputNumber(
            self.OBSERVATIONS, self.tr("Image observations")))
        self.addOutput(QgsProcessingOutputNumber(self.CODED, self.tr("Coded observations")))
        self.addOutput(QgsProcessingOutputNumber(self.SKIPPED, self.tr("Photos skipped")))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.app.detect_job import DetectFilesRequest, detect_files

        images = self.parameterAsFile(parameters, self.IMAGES, context)
        out = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        if not out:
            raise QgsProcessingException(self.tr("No output file given"))
        codes = (self.parameterAsString(parameters, self.CODES, context) or "").strip()
        request = DetectFilesRequest(
            images, out,
            polarity=POLARITIES[self.parameterAsEnum(parameters, self.POLARITY, context)],
            channel=CHANNELS[self.parameterAsEnum(parameters, self.CHANNEL, context)],
            codes=codes or "none",
            min_diameter_px=self.parameterAsDouble(parameters, self.MIN_DIAMETER_PX, context),
            max_diameter_px=self.parameterAsDouble(parameters, self.MAX_DIAMETER_PX, context),
            centre=CENTRES[self.parameterAsEnum(parameters, self.CENTRE, context)])
        feedback.setProgressText(self.tr("Detecting targets"))
        res = run_job(detect_files, request, feedback)
        feedback.setProgress(100)
        return {
            self.OUTPUT: out,
            self.OBSERVATIONS: res.observations,
            self.CODED: res.coded,
            self.SKIPPED: len(res.skipped),
        }
