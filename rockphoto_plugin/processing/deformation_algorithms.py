"""Processing algorithms of the deformation engine (issue 4).

``rockphoto:compare``, ``rockphoto:forecast`` and ``rockphoto:tscheck`` are thin
wrappers: they read the parameters into the typed request of the job the command
line calls too (``rockphoto_plugin.core.deformation`` for compare;
``app.forecast_job`` and ``app.tscheck_job``), run it through :func:`run_job`, which
turns the engine's ``InputError``/``AdjustmentError`` into ``QgsProcessingException``
with the same message, and return the result object's numbers.  The engine is
imported inside ``processAlgorithm`` so that the provider lists its algorithms
even if the engine cannot be imported.
"""
import os
import re

from qgis.core import (
    QgsCoordinateReferenceSystem,
    QgsFeature,
    QgsFeatureSink,
    QgsField,
    QgsFields,
    QgsGeometry,
    QgsPointXY,
    QgsProcessing,
    QgsProcessingException,
    QgsProcessingOutputBoolean,
    QgsProcessingOutputFile,
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterCrs,
    QgsProcessingParameterDefinition,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterFolderDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterString,
    QgsWkbTypes,
)
from qgis.PyQt.QtCore import QCoreApplication, QVariant

from rockphoto_plugin.processing.checked_algorithm import CheckedAlgorithm
from rockphoto_plugin.processing.feedback import ProcessingFeedbackAdapter
from rockphoto_plugin.gui.engine_messages import localize

GROUP_ID = "deformation"
TESTS = ["F", "chi2"]
TRANSFORMS = ["auto", "rigid", "similarity"]
FAMILYWISE = ["holm", "bonferroni", "none"]

#: files written by ``analysis.write_outputs`` (velocity.csv only with dated epochs)
COMPARE_FILES = {
    "DISPLACEMENTS": "displacements.csv",
    "ALERTS": "alerts.json",
    "ALIGNMENT": "alignment.json",
    "STRAIN": "strain.csv",
    "VELOCITY": "velocity.csv",
}
TSCHECK_FILES = {
    "DISTANCES": "distances.csv",
    "RESIDUALS": "residuals.csv",
    "REPORT": "tscheck.json",
}


def split_folders(text):
    """Epoch folders from one string: separated by ';' or new lines; quotes dropped."""
    out = []
    for item in re.split(r"[;\r\n]+", text or ""):
        item = item.strip().strip('"').strip("'").strip()
        if item:
            out.append(item)
    return out


def parse_stable(text):
    """``auto`` (or empty) → "auto"; otherwise the comma-separated target names."""
    text = (text or "").strip()
    if not text or text.lower() == "auto":
        return "auto"
    return [t.strip() for t in text.split(",") if t.strip()]


def run_job(job, request, feedback):
    """``job(request, progress)`` of the application layer with the engine's
    errors as ``QgsProcessingException`` (same one-line message) and the
    job's messages in the log."""
    from rockphoto_plugin.core.errors import AdjustmentError, InputError

    try:
        result = job(request, ProcessingFeedbackAdapter(feedback))
    except (InputError, AdjustmentError) as exc:
        raise QgsProcessingException(localize(exc))
    for line in getattr(result, "messages", []):
        feedback.pushInfo(localize(line))
    for line in getattr(result, "warnings", []):
        feedback.pushWarning(localize(line))
    return result


def _number(value):
    try:
        value = float(value)
    except (TypeError, ValueError):
        return None
    return value if value == value and abs(value) != float("inf") else None


def _text(value):
    return None if value is None else str(value)


def _advanced(parameter):
    parameter.setFlags(parameter.flags() | QgsProcessingParameterDefinition.FlagAdvanced)
    return parameter


class CompareAlgorithm(CheckedAlgorithm):
    REFERENCE = "REFERENCE"
    EPOCHS = "EPOCHS"
    STABLE = "STABLE"
    RULES = "RULES"
    ALPHA = "ALPHA"
    POWER = "POWER"
    TEST = "TEST"
    TRANSFORM = "TRANSFORM"
    FAMILYWISE = "FAMILYWISE"
    NORTH_AZIMUTH = "NORTH_AZIMUTH"
    OUTPUT = "OUTPUT"
    DISPLACEMENT_LAYER = "DISPLACEMENT_LAYER"
    ALERT_LEVEL = "ALERT_LEVEL"
    ALERT_STATE = "ALERT_STATE"
    LATEST_EPOCH = "LATEST_EPOCH"
    SIGNIFICANT = "SIGNIFICANT"

    def tr(self, string):
        return QCoreApplication.translate("CompareAlgorithm", string)

    def createInstance(self):
        return CompareAlgorithm()

    def name(self):
        return "compare"

    def displayName(self):
        return self.tr("Compare epochs (displacements and alert levels)")

    def group(self):
        return self.tr("Deformation")

    def groupId(self):
        return GROUP_ID

    def shortHelpString(self):
        return "\n".join([
            self.tr("Aligns later epochs on the stable points of the reference epoch, tests "
                    "each target's displacement, computes strain and the management level "
                    "(I-IV) of the latest epoch."),
            self.tr("Each epoch is an adjust output folder (points.csv, points_cov.csv, "
                    "summary.json). Give the later epochs in time order, one folder per "
                    "line or separated by ';'."),
            self.tr("Stable points: auto (all common points, unstable ones removed) or a "
                    "comma-separated list such as T01,T02,T05. Without a rule file the "
                    "default rules (seed Table 5.1.2) are used."),
            self.tr("Multiple testing: with Holm (default) or Bonferroni the chance that any "
                    "stable target of an epoch is flagged stays at the significance level; "
                    "with None each target is tested at that level, so with many targets "
                    "some stable target is flagged in most epochs. The minimal detectable "
                    "displacement is reported at the family-wise level too."),
            self.tr("Writes displacements.csv, alignment.json, strain.csv, alerts.json and, "
                    "for dated epochs, velocity.csv. The optional point layer holds the "
                    "displacements at the reference position (X, Y of the face view)."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.REFERENCE, self.tr("Reference epoch folder"),
            behavior=QgsProcessingParameterFile.Folder))
        self.addParameter(QgsProcessingParameterString(
            self.EPOCHS, self.tr("Later epoch folders (one per line or separated by ';')"),
            multiLine=True))
        self.addParameter(QgsProcessingParameterString(
            self.STABLE, self.tr("Stable points (auto or T01,T02,...)"),
            defaultValue="auto"))
        self.addParameter(QgsProcessingParameterFile(
            self.RULES, self.tr("Rule file (JSON)"), extension="json", optional=True))
        self.addParameter(QgsProcessingParameterNumber(
            self.ALPHA, self.tr("Significance level"),
            type=QgsProcessingParameterNumber.Double, defaultValue=0.05,
            minValue=1e-6, maxValue=0.5))
        self.addParameter(QgsProcessingParameterEnum(
            self.FAMILYWISE, self.tr("Multiple-testing control over the targets"),
            options=[self.tr("Holm (family-wise)"), self.tr("Bonferroni (family-wise)"),
                     self.tr("None (each target at the significance level)")],
            defaultValue=0))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.POWER, self.tr("Power for the minimal detectable displacement"),
            type=QgsProcessingParameterNumber.Double, defaultValue=0.80,
            minValue=0.01, maxValue=0.999)))
        self.addParameter(_advanced(QgsProcessingParameterEnum(
            self.TEST, self.tr("Test"), options=list(TESTS), defaultValue=0)))
        self.addParameter(_advanced(QgsProcessingParameterEnum(
            self.TRANSFORM, self.tr("Transformation between epochs"),
            options=[self.tr("automatic"), self.tr("rigid"), self.tr("similarity")],
            defaultValue=0)))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.NORTH_AZIMUTH, self.tr("True azimuth of -Z (into the face), degrees"),
            type=QgsProcessingParameterNumber.Double, defaultValue=0.0,
            minValue=-360.0, maxValue=360.0)))
        self.addParameter(QgsProcessingParameterFolderDestination(
            self.OUTPUT, self.tr("Output folder")))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.DISPLACEMENT_LAYER, self.tr("Displacements (face view X, Y)"),
            type=QgsProcessing.TypeVectorPoint, optional=True, createByDefault=False))

        self.addOutput(QgsProcessingOutputString(self.ALERT_LEVEL, self.tr("Overall level")))
        self.addOutput(QgsProcessingOutputString(self.ALERT_STATE, self.tr("Overall state")))
        self.addOutput(QgsProcessingOutputString(self.LATEST_EPOCH, self.tr("Latest epoch")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SIGNIFICANT, self.tr("Targets with a significant displacement (latest epoch)")))
        for key, filename in COMPARE_FILES.items():
            self.addOutput(QgsProcessingOutputFile(key, filename))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.core.deformation import analysis, rules
        from rockphoto_plugin.core.deformation.epochs import read_epoch
        from rockphoto_plugin.core.errors import AdjustmentError, InputError

        progress = ProcessingFeedbackAdapter(feedback)
        reference = self.parameterAsFile(parameters, self.REFERENCE, context)
        epochs = split_folders(self.parameterAsString(parameters, self.EPOCHS, context))
        if not epochs:
            raise QgsProcessingException(self.tr("Give at least one later epoch folder"))
        stable = parse_stable(self.parameterAsString(parameters, self.STABLE, context))
        rules_path = self.parameterAsFile(parameters, self.RULES, context) or None
        alpha = self.parameterAsDouble(parameters, self.ALPHA, context)
        power = self.parameterAsDouble(parameters, self.POWER, context)
        test = TESTS[self.parameterAsEnum(parameters, self.TEST, context)]
        transform = TRANSFORMS[self.parameterAsEnum(parameters, self.TRANSFORM, context)]
        familywise = FAMILYWISE[self.parameterAsEnum(parameters, self.FAMILYWISE, context)]
        north = self.parameterAsDouble(parameters, self.NORTH_AZIMUTH, context)
        out_dir = self.parameterAsString(parameters, self.OUTPUT, context)
        if not out_dir:
            raise QgsProcessingException(self.tr("No output folder given"))

        try:
            ruleset = rules.load_rules(rules_path)
            folders = [reference] + epochs
            read = []
            for i, folder in enumerate(folders):
                if feedback.isCanceled():
                    return {}
                progress.progress(0.4 * i / len(folders),
                                  self.tr("Reading epoch {}").format(folder))
                read.append(read_epoch(folder))
            ref, eps = read[0], read[1:]
            progress.progress(0.4, self.tr("Aligning epochs and testing displacements"))
            res = analysis.compare(ref, eps, stable, ruleset, alpha, test, power, transform,
                                   north, familywise=familywise)
            if feedback.isCanceled():
                return {}
            progress.progress(0.85, self.tr("Writing results"))
            analysis.write_outputs(out_dir, res)
        except (InputError, AdjustmentError) as exc:
            raise QgsProcessingException(localize(exc))

        alerts = res["alerts"]
        overall = alerts["overall"]
        latest = alerts["epoch"]
        n_sig = sum(1 for r in res["displacements"]
                    if r["significant"] and r["epoch"] == latest)
        feedback.pushInfo(self.tr("{} epoch(s); latest {}: {} significant target(s); "
                                  "overall level {} ({})").format(
            len(eps), latest, n_sig, overall["level"], overall.get("state_en", "")))
        for warning in alerts.get("warnings") or []:
            feedback.pushWarning(localize(warning))

        results = {
            self.OUTPUT: out_dir,
            self.ALERT_LEVEL: overall["level"],
            self.ALERT_STATE: overall.get("state_en"),
            self.LATEST_EPOCH: latest,
            self.SIGNIFICANT: n_sig,
        }
        for key, filename in COMPARE_FILES.items():
            path = os.path.join(out_dir, filename)
            results[key] = path if os.path.exists(path) else None

        if parameters.get(self.DISPLACEMENT_LAYER) is not None:
            progress.progress(0.95, self.tr("Writing the displacement layer"))
            dest = self._write_layer(parameters, context, ref, res["displacements"])
            if dest is not None:
                results[self.DISPLACEMENT_LAYER] = dest
        progress.progress(1.0)
        return results

    def _write_layer(self, parameters, context, ref, rows):
        from rockphoto_plugin.app.map_layers import decision_mdd_m
        fields = QgsFields()
        for name in ("target", "epoch", "level", "test"):
            fields.append(QgsField(name, QVariant.String))
        for name in ("X", "Y", "Z", "dX_mm", "dY_mm", "dZ_mm", "d_mm", "sigma_d_mm",
                     "test_value", "p_value", "p_adjusted", "mdd_mm", "mdd_single_mm",
                     "mdd_familywise_mm",
                     "trend_deg", "plunge_deg"):
            fields.append(QgsField(name, QVariant.Double))
        for name in ("significant", "in_datum"):
            fields.append(QgsField(name, QVariant.Bool))
        sink, dest = self.parameterAsSink(parameters, self.DISPLACEMENT_LAYER, context, fields,
                                          QgsWkbTypes.Point, QgsCoordinateReferenceSystem())
        if sink is None:
            return None
        index = ref.index()
        mm = {"dX_mm": "dX", "dY_mm": "dY", "dZ_mm": "dZ", "d_mm": "d_m",
              "sigma_d_mm": "sigma_d_m", "mdd_single_mm": "mdd_m",
              "mdd_familywise_mm": "mdd_familywise_m"}
        for row in rows:
            i = index.get(row["target"])
            if i is None:
                continue
            x, y, z = (float(v) for v in ref.xyz[i])
            feature = QgsFeature(fields)
            feature.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(x, y)))
            values = {"target": row["target"], "epoch": row["epoch"], "level": row["level"],
                      "test": row.get("test"), "X": x, "Y": y, "Z": z,
                      "significant": bool(row["significant"]),
                      "in_datum": bool(row["in_datum"])}
            for key, src in mm.items():
                value = _number(row.get(src))
                values[key] = None if value is None else 1000.0 * value
            for key in ("test_value", "p_value", "p_adjusted", "trend_deg", "plunge_deg"):
                values[key] = _number(row.get(key))
            # the MDD of the test that decided "significant" (family-wise or not)
            values["mdd_mm"] = 1000.0 * decision_mdd_m(row)
            for key, value in values.items():
                feature[key] = value
            sink.addFeature(feature, QgsFeatureSink.FastInsert)
        return dest


class ForecastAlgorithm(CheckedAlgorithm):
    SERIES = "SERIES"
    SMOOTH = "SMOOTH"
    MIN_POINTS = "MIN_POINTS"
    LEVEL = "LEVEL"
    BOOTSTRAP = "BOOTSTRAP"
    SEED = "SEED"
    OUTPUT = "OUTPUT"
    ACCELERATING = "ACCELERATING"
    FAILURE_TIME = "FAILURE_TIME"
    LOWER = "LOWER"
    UPPER = "UPPER"
    REASON = "REASON"

    def tr(self, string):
        return QCoreApplication.translate("ForecastAlgorithm", string)

    def createInstance(self):
        return ForecastAlgorithm()

    def name(self):
        return "forecast"

    def displayName(self):
        return self.tr("Failure-time forecast (inverse velocity)")

    def group(self):
        return self.tr("Deformation")

    def groupId(self):
        return GROUP_ID

    def shortHelpString(self):
        return "\n".join([
            self.tr("Forecasts the failure time of one target by the inverse-velocity "
                    "method (Fukuzono 1985) with a bootstrap prediction interval; when the "
                    "series is not accelerating it refuses and gives the reason."),
            self.tr("Series: CSV with the columns time,displacement_m; time is ISO 8601 or "
                    "days. The forecast times are given in the same form."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.SERIES, self.tr("Displacement series (CSV)"), extension="csv"))
        self.addParameter(QgsProcessingParameterNumber(
            self.SMOOTH, self.tr("Velocity over this many intervals"),
            type=QgsProcessingParameterNumber.Integer, defaultValue=2, minValue=1))
        self.addParameter(QgsProcessingParameterNumber(
            self.MIN_POINTS, self.tr("Minimum number of points"),
            type=QgsProcessingParameterNumber.Integer, defaultValue=4, minValue=2))
        self.addParameter(QgsProcessingParameterNumber(
            self.LEVEL, self.tr("Prediction interval level"),
            type=QgsProcessingParameterNumber.Double, defaultValue=0.90,
            minValue=0.5, maxValue=0.999))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.BOOTSTRAP, self.tr("Bootstrap samples"),
            type=QgsProcessingParameterNumber.Integer, defaultValue=1000, minValue=10)))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.SEED, self.tr("Random seed"),
            type=QgsProcessingParameterNumber.Integer, defaultValue=0, minValue=0)))
        self.addParameter(QgsProcessingParameterFileDestination(
            self.OUTPUT, self.tr("Forecast file (JSON)"),
            fileFilter=self.tr("JSON files (*.json)")))

        self.addOutput(QgsProcessingOutputBoolean(self.ACCELERATING, self.tr("Accelerating")))
        self.addOutput(QgsProcessingOutputString(self.FAILURE_TIME, self.tr("Failure time")))
        self.addOutput(QgsProcessingOutputString(self.LOWER, self.tr("Interval lower bound")))
        self.addOutput(QgsProcessingOutputString(self.UPPER, self.tr("Interval upper bound")))
        self.addOutput(QgsProcessingOutputString(self.REASON, self.tr("Reason")))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.app.forecast_job import ForecastRequest, run_forecast

        series = self.parameterAsFile(parameters, self.SERIES, context)
        out = self.parameterAsFileOutput(parameters, self.OUTPUT, context)
        if not out:
            raise QgsProcessingException(self.tr("No output file given"))
        request = ForecastRequest(
            series, out, smooth=self.parameterAsInt(parameters, self.SMOOTH, context),
            min_points=self.parameterAsInt(parameters, self.MIN_POINTS, context),
            level=self.parameterAsDouble(parameters, self.LEVEL, context),
            bootstrap=self.parameterAsInt(parameters, self.BOOTSTRAP, context),
            seed=self.parameterAsInt(parameters, self.SEED, context))
        feedback.setProgressText(self.tr("Fitting the inverse velocity"))
        res = run_job(run_forecast, request, feedback)
        feedback.setProgress(100)
        if not res.accelerating:
            feedback.pushWarning(self.tr("No forecast: {}").format(res.reason))
        return {
            self.OUTPUT: out,
            self.ACCELERATING: res.accelerating,
            self.FAILURE_TIME: _text(res.failure_time),
            self.LOWER: _text(res.lower),
            self.UPPER: _text(res.upper),
            self.REASON: _text(res.reason),
        }


class TsCheckAlgorithm(CheckedAlgorithm):
    POINTS = "POINTS"
    TS = "TS"
    PAIRS = "PAIRS"
    TS_SIGMA_MM = "TS_SIGMA_MM"
    TS_PPM = "TS_PPM"
    K = "K"
    CRS = "CRS"
    TS_XY = "TS_XY"
    OUTPUT = "OUTPUT"
    PAIR_COUNT = "PAIR_COUNT"
    RMS_MM = "RMS_MM"
    OUTLIERS = "OUTLIERS"
    SIMILARITY_RMS_MM = "SIMILARITY_RMS_MM"

    def tr(self, string):
        return QCoreApplication.translate("TsCheckAlgorithm", string)

    def createInstance(self):
        return TsCheckAlgorithm()

    def name(self):
        return "tscheck"

    def displayName(self):
        return self.tr("Check against total station")

    def group(self):
        return self.tr("Deformation")

    def groupId(self):
        return GROUP_ID

    def shortHelpString(self):
        return "\n".join([
            self.tr("Compares distances between target pairs from photogrammetry with the "
                    "total station's (seed Table 5.2.2) and, with three or more common "
                    "targets, fits a 3D similarity to the total-station frame."),
            self.tr("Points: points.csv of an adjust output (points_cov.csv beside it is "
                    "used). Total-station file: CSV (target,E,N,H, target,N,E,H or "
                    "target,X,Y,H; H or Z; UTF-8 or Shift_JIS) or SIMA (.sim); X,Y columns "
                    "follow the CRS's axis order (JGD2011: X north, Y east; without a CRS "
                    "X east). Pairs: a,b[,distance_m]. Give the total-station file, the "
                    "pairs, or both."),
            self.tr("Writes distances.csv, tscheck.json and, with a similarity, "
                    "residuals.csv into the output folder."),
        ])

    def initAlgorithm(self, config=None):
        self.addParameter(QgsProcessingParameterFile(
            self.POINTS, self.tr("Adjusted points (points.csv)"), extension="csv"))
        self.addParameter(QgsProcessingParameterFile(
            self.TS, self.tr("Total-station coordinates (CSV or SIMA)"), optional=True,
            fileFilter=self.tr("Total-station points (*.csv *.txt *.sim *.SIM)")))
        self.addParameter(QgsProcessingParameterFile(
            self.PAIRS, self.tr("Target pairs (CSV)"), extension="csv", optional=True))
        self.addParameter(QgsProcessingParameterCrs(
            self.CRS, self.tr("CRS of the total-station coordinates"), optional=True))
        self.addParameter(_advanced(QgsProcessingParameterEnum(
            self.TS_XY, self.tr("X,Y columns of the total-station file"),
            options=[self.tr("by the CRS's axis order"), self.tr("X north, Y east"),
                     self.tr("X east, Y north")], defaultValue=0)))
        self.addParameter(QgsProcessingParameterNumber(
            self.TS_SIGMA_MM, self.tr("Total-station sigma, constant part (mm)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=3.0, minValue=0.0))
        self.addParameter(QgsProcessingParameterNumber(
            self.TS_PPM, self.tr("Total-station sigma, distance part (ppm)"),
            type=QgsProcessingParameterNumber.Double, defaultValue=3.0, minValue=0.0))
        self.addParameter(_advanced(QgsProcessingParameterNumber(
            self.K, self.tr("Outlier factor"),
            type=QgsProcessingParameterNumber.Double, defaultValue=3.0, minValue=0.1)))
        self.addParameter(QgsProcessingParameterFolderDestination(
            self.OUTPUT, self.tr("Output folder")))

        self.addOutput(QgsProcessingOutputNumber(self.PAIR_COUNT, self.tr("Pairs compared")))
        self.addOutput(QgsProcessingOutputNumber(self.RMS_MM, self.tr("Distance RMS (mm)")))
        self.addOutput(QgsProcessingOutputNumber(self.OUTLIERS, self.tr("Outliers")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SIMILARITY_RMS_MM, self.tr("Similarity RMS (mm)")))
        for key, filename in TSCHECK_FILES.items():
            self.addOutput(QgsProcessingOutputFile(key, filename))

    def processAlgorithm(self, parameters, context, feedback):
        from rockphoto_plugin.app.tscheck_job import TsCheckRequest, run_tscheck

        points = self.parameterAsFile(parameters, self.POINTS, context)
        ts = self.parameterAsFile(parameters, self.TS, context)
        pairs = self.parameterAsFile(parameters, self.PAIRS, context)
        if not ts and not pairs:
            raise QgsProcessingException(self.tr(
                "Give the total-station coordinates, the target pairs with measured "
                "distances, or both"))
        out_dir = self.parameterAsString(parameters, self.OUTPUT, context)
        if not out_dir:
            raise QgsProcessingException(self.tr("No output folder given"))
        crs = self.parameterAsCrs(parameters, self.CRS, context)
        request = TsCheckRequest(
            points, out_dir, ts or None, pairs or None,
            ts_sigma_mm=self.parameterAsDouble(parameters, self.TS_SIGMA_MM, context),
            ts_ppm=self.parameterAsDouble(parameters, self.TS_PPM, context),
            k=self.parameterAsDouble(parameters, self.K, context),
            crs=crs.authid() if crs.isValid() else None,
            ts_xy=["auto", "ne", "en"][self.parameterAsEnum(parameters, self.TS_XY, context)])
        feedback.setProgressText(self.tr("Comparing with the total station"))
        res = run_job(run_tscheck, request, feedback)
        feedback.setProgress(100)
        results = {
            self.OUTPUT: out_dir,
            self.PAIR_COUNT: _number(res.pairs),
            self.RMS_MM: _number(res.rms_mm),
            self.OUTLIERS: len(res.outliers),
            self.SIMILARITY_RMS_MM: _number(res.similarity_rms_mm),
        }
        for key, filename in TSCHECK_FILES.items():
            path = os.path.join(out_dir, filename)
            results[key] = path if os.path.exists(path) else None
        return results
