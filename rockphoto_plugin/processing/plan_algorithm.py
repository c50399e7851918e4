"""Processing algorithm ``rockphoto:plan``: pre-analysis of a planned network.

Thin wrapper around ``rockphoto_plugin.core.jobs.run_plan``.
"""
import os

from qgis.core import (
    QgsProcessingException,
    QgsProcessingOutputFile,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
)
from qgis.PyQt.QtCore import QCoreApplication

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.processing.feedback import ProcessingFeedbackAdapter
from rockphoto_plugin.core.messages import stored_warnings
from rockphoto_plugin.gui.engine_messages import localize


class PlanAlgorithm(CheckedAlgorithm):
    DESIGN = "DESIGN"
    OUTPUT = "OUTPUT"
    SUMMARY = "SUMMARY"

    def tr(self, string):
        return QCoreApplication.translate("PlanAlgorithm", string)

    def createInstance(self):
        return PlanAlgorithm()

    def name(self):
        return "plan"

    def displayName(self):
        return self.tr("Network pre-analysis (plan)")

    def group(self):
        return self.tr("Photogrammetry")

    def groupId(self):
        return "photogrammetry"

    def shortHelpString(self):
        return self.tr(
            "Predicts the precision of a planned camera network before going to the "
            "site: reads a design file (JSON) and writes the expected point "
            "precisions into the output folder."
        )

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.DESIGN, self.tr("Design file (JSON)"), extension="json"))
        self.addParameter(QgsProcessingParameterFolderDestination(
            self.OUTPUT, self.tr("Output folder")))
        self.addOutput(QgsProcessingOutputFile(self.SUMMARY, "summary.json"))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.core.errors import AdjustmentError, InputError
        from rockphoto_plugin.core.outputs import check_output
        from rockphoto_plugin.core.jobs import run_plan

        design = self.parameterAsFile(parameters, self.DESIGN, context)
        out_dir = self.parameterAsString(parameters, self.OUTPUT, context)
        if not out_dir:
            raise QgsProcessingException(self.tr("No output folder given"))
        try:                        # (under /sys, or a file in the way: one line, not a traceback)
            check_output(out_dir, "folder", option=self.OUTPUT)
        except InputError as exc:
            raise QgsProcessingException(localize(exc))
        try:
            summary = run_plan(design, out_dir, feedback=ProcessingFeedbackAdapter(feedback))
        except (InputError, AdjustmentError) as exc:
            raise QgsProcessingException(localize(exc))
        for key, value in sorted((summary or {}).items()):
            if isinstance(value, (int, float, str, bool)):
                feedback.pushInfo("{} = {}".format(key, value))
        for warning in stored_warnings(summary or {}):
            feedback.pushWarning(localize(warning))
        path = os.path.join(out_dir, "summary.json")
        return {self.OUTPUT: out_dir, self.SUMMARY: path if os.path.exists(path) else None}
