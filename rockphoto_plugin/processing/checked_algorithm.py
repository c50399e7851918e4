"""The base of rockphoto's Processing algorithms: parameters checked before
a run, each problem one line naming the parameter as Processing calls it
(the engine names the command line's options instead).

QGIS 3.22 ignores a parameter an algorithm does not have (a mistyped name in
``processing.run`` or ``qgis_process`` then runs with the default without a
word), lets ``nan`` through a number parameter, and turns a CRS it does not
know (``EPSG:99999``) into no CRS at all."""
import math

from qgis.core import (QgsCoordinateReferenceSystem, QgsProcessingAlgorithm,
                       QgsProcessingParameterCrs, QgsProcessingParameterNumber)
from qgis.PyQt.QtCore import QCoreApplication


def _given(value):
    return value is not None and not (isinstance(value, str) and not value.strip())


def parameter_problems(algorithm, parameters):
    """Lines naming each parameter that ``algorithm`` does not have, each
    number that is not finite and each CRS QGIS does not know."""
    definitions = {d.name(): d for d in algorithm.parameterDefinitions()}
    problems = []
    unknown = sorted(str(k) for k in parameters if k not in definitions)
    if unknown:
        problems.append(QCoreApplication.translate(
            "CheckedAlgorithm",
            "unknown parameter(s) {names} (this algorithm has: {known})").format(
            names=", ".join(unknown), known=", ".join(sorted(definitions))))
    for name, definition in definitions.items():
        value = parameters.get(name)
        if not _given(value):
            continue
        if isinstance(definition, QgsProcessingParameterNumber):
            try:
                number = float(value)
            except (TypeError, ValueError):
                continue                           # (a layer property, an expression...)
            if not math.isfinite(number):
                problems.append(QCoreApplication.translate(
                    "CheckedAlgorithm", "{name}: '{value}' is not a finite number").format(
                    name=name, value=value))
        elif isinstance(definition, QgsProcessingParameterCrs) and isinstance(value, str):
            if not QgsCoordinateReferenceSystem(value).isValid():
                problems.append(QCoreApplication.translate(
                    "CheckedAlgorithm", "{name}: '{value}' is not a coordinate reference "
                    "system QGIS knows").format(name=name, value=value))
    return problems


class CheckedAlgorithm(QgsProcessingAlgorithm):
    """A :class:`QgsProcessingAlgorithm` refusing the parameters of
    :func:`parameter_problems` before it runs."""

    def checkParameterValues(self, parameters, context):
        problems = parameter_problems(self, parameters)
        if problems:
            return False, "; ".join(problems)
        return super().checkParameterValues(parameters, context)
