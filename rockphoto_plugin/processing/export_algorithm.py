"""Processing algorithm ``rockphoto:export`` (issue 10): the deformation
results as GeoPackage layers in a projected CRS and in the face view.

A thin wrapper of ``app.export_job.export_layers`` (the code of the
``export`` command): the parameters become an ``ExportLayersRequest``, the
engine's errors a ``QgsProcessingException`` with the same message.
"""
import os

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsProcessingContext,
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.processing.deformation_algorithms import (
    GROUP_ID,
    _advanced,
    run_job,
    split_folders,
)

TRANSFORMS = ["similarity", "rigid"]
TS_XY = ["auto", "ne", "en"]


class ExportLayersAlgorithm(CheckedAlgorithm):
    EPOCHS = "EPOCHS"
    COMPARE = "COMPARE"
    GEOREF = "GEOREF"
    TS = "TS"
    CRS = "CRS"
    TRANSFORM = "TRANSFORM"
    TS_XY = "TS_XY"
    SIMA = "SIMA"
    TS_SIGMA_MM = "TS_SIGMA_MM"
    EXAGGERATION = "EXAGGERATION"
    ELLIPSES = "ELLIPSES"
    FACE = "FACE"
    LOAD = "LOAD"
    OUTPUT = "OUTPUT"
    REPORT = "REPORT"
    GEOREF_RMS_MM = "GEOREF_RMS_MM"
    LAYERS = "LAYERS"

    def tr(self, string):
        return QCoreApplication.translate("ExportLayersAlgorithm", string)

    def createInstance(self):
        return ExportLayersAlgorithm()

    def name(self):
        return "export"

    def displayName(self):
        return self.tr("Export deformation layers (GeoPackage)")

    def group(self):
        return self.tr("Deformation")

    def groupId(self):
        return GROUP_ID

    def shortHelpString(self):
        return "\n".join([
            self.tr("Writes the targets, camera stations, displacement arrows, strain "
                    "triangles and total-station points of adjust (and compare) output "
                    "folders as GeoPackage layers with default styles, in a projected CRS "
                    "and in the face view (X along the face, Y up the dip, Z out of the "
                    "face)."),
            self.tr("Georeferencing: a 3D similarity (or rigid transformation) from at least "
                    "3 targets with total-station coordinates; the residual of every target "
                    "and their RMS are reported and written to georef.json beside the "
                    "GeoPackage, and a target that does not fit the others is named and "
                    "left out."),
            self.tr("Total-station files: target,E,N,H or target,N,E,H are read by their "
                    "labels; target,X,Y,H follows the CRS: under JGD2011 / Japan Plane "
                    "Rectangular CS (EPSG:6669-6687) X is north and Y east. Heights are "
                    "taken as given (no geoid conversion)."),
            self.tr("Without georeferencing only the face-view layers are written."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterString(
            self.EPOCHS, self.tr("Epoch folders, the reference first (one per line or "
                                 "separated by ';')"), multiLine=True))
        self.addParameter(QgsProcessingParameterFile(
            self.COMPARE, self.tr("Compare output folder"),
            behavior=QgsProcessingParameterFile.Folder, optional=True))
        self.addParameter(QgsProcessingParameterFile(
            self.GEOREF, self.tr("Total-station coordinates for georeferencing (CSV or SIMA)"),
            optional=True,
            fileFilter=self.tr("Total-station points (*.csv *.txt *.sim *.SIM)")))
        self.addParameter(QgsProcessingParameterFile(
            self.TS, self.tr("Total-station check points (CSV or SIMA)"), optional=True,
            fileFilter=self.tr("Total-station points (*.csv *.txt *.sim *.SIM)")))
        self.addParameter(QgsProcessingParameterCrs(
            self.CRS, self.tr("Coordinate reference system"),
            defaultValue="EPSG:6677", optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            self.TRANSFORM, self.tr("Georeferencing transformation"),
            options=[self.tr("similarity (7 parameters)"), self.tr("rigid (6 parameters)")],
            defaultValue=0))
        self.addParameter(QgsProcessingParameterEnum(
            self.TS_XY, self.tr("X,Y columns of the total-station files"),
            options=[self.tr("by the CRS's axis order"), self.tr("X north, Y east"),
                     self.tr("X east, Y north")], defaultValue=0))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.TS_SIGMA_MM, self.tr("Sigma of a total-station coordinate (mm)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=3.0, minValue=0.01)))
        self.addParameter(QgsProcessingParameterNumber(
            self.EXAGGERATION, self.tr("Arrow exaggeration (0: automatic)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=0.0, minValue=0.0))
        self.addParameter(QgsProcessingParameterBoolean(
            self.ELLIPSES, self.tr("Error ellipses"), defaultValue=False))
        self.addParameter(QgsProcessingParameterBoolean(
            self.FACE, self.tr("Face-view layers"), defaultValue=True))
        self.addParameter(QgsProcessingParameterBoolean(
            self.LOAD, self.tr("Open the layers when done"), defaultValue=True))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT, self.tr("GeoPackage"), fileFilter="GeoPackage (*.gpkg)"))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.SIMA, self.tr("Targets of the last epoch as SIMA (optional)"),
            fileFilter="SIMA (*.sim)", optional=True, createByDefault=False))
        self.addOutput(QgsProcessingOutputFile(self.REPORT, self.tr("Georeferencing report")))
        self.addOutput(QgsProcessingOutputNumber(
            self.GEOREF_RMS_MM, self.tr("Georeferencing residual RMS (mm)")))
        self.addOutput(QgsProcessingOutputString(self.LAYERS, self.tr("Layers written")))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.app.export_job import ExportLayersRequest, export_layers

        epochs = split_folders(self.parameterAsString(parameters, self.EPOCHS, context))
        if not epochs:
            raise QgsProcessingException(self.tr("Give at least one epoch folder"))
        crs = self.parameterAsCrs(parameters, self.CRS, context)
        crs_text = crs.authid() if isinstance(crs, QgsCoordinateReferenceSystem) and \
            crs.isValid() else None
        exag = self.parameterAsDouble(parameters, self.EXAGGERATION, context)
        out = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        if not out:
            raise QgsProcessingException(self.tr("No output GeoPackage given"))
        request = ExportLayersRequest(
            epochs, out, crs_text,
            self.parameterAsFile(parameters, self.COMPARE, context) or None,
            self.parameterAsFile(parameters, self.GEOREF, context) or None,
            self.parameterAsFile(parameters, self.TS, context) or None,
            TRANSFORMS[self.parameterAsEnum(parameters, self.TRANSFORM, context)],
            TS_XY[self.parameterAsEnum(parameters, self.TS_XY, context)],
            self.parameterAsDouble(parameters, self.TS_SIGMA_MM, context),
            exag if exag > 0 else None,
            self.parameterAsBool(parameters, self.ELLIPSES, context),
            self.parameterAsBool(parameters, self.FACE, context))
        request.sima = self.parameterAsFileOutput(parameters, self.SIMA, context) or None
        result = run_job(export_layers, request, feedback)
        if result.georef_rms_mm is not None:
            feedback.pushInfo(self.tr("Georeferencing residual RMS {:.1f} mm").format(
                result.georef_rms_mm))
        if self.parameterAsBool(parameters, self.LOAD, context):
            for name in result.layers:
                layer = QgsVectorLayer("%s|layername=%s" % (out, name), name, "ogr")
                if layer.isValid():
                    layer.loadDefaultStyle()
                    context.temporaryLayerStore().addMapLayer(layer)
                    details = QgsProcessingContext.LayerDetails(name, context.project(), name)
                    context.addLayerToLoadOnCompletion(layer.id(), details)
        return {self.OUTPUT: out,
                self.REPORT: result.report_path if result.report_path and
                os.path.exists(result.report_path) else None,
                self.GEOREF_RMS_MM: result.georef_rms_mm,
                self.LAYERS: ",".join(result.layers),
                self.SIMA: result.sima_path}
