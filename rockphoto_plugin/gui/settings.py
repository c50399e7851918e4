"""RockPhoto settings in ``QgsSettings`` under ``rockphoto/`` (issue 9): the
a-priori image sigma, the coded-target family, the least target diameter,
the target polarity and the camera parameters the adjustment estimates, read
by the dock's jobs; and a small dialog to edit them."""
from dataclasses import dataclass

from qgis.core import QgsSettings
from qgis.PyQt.QtWidgets import (QComboBox, QDialog, QDialogButtonBox, QDoubleSpinBox,
                                 QFormLayout)

from rockphoto_plugin.core.camera_model import DEFAULT_CALIB

PREFIX = "rockphoto/"
#: code families offered (``none``: uncoded targets only)
CODE_FAMILIES = ("ring12", "ring14", "mmvii14", "aruco", "none")
POLARITIES = ("bright", "dark")
#: the camera parameters the adjustment estimates (self-calibration) offered
CALIBS = (DEFAULT_CALIB, "extended", "c,xp,yp,k1,k2", "c,xp,yp", "none")


@dataclass
class Settings:
    sigma_px: float = 0.1            # a-priori image sigma (px)
    codes: str = "ring12"            # one of CODE_FAMILIES
    min_diameter_px: float = 5.0
    polarity: str = "bright"         # bright: retro-reflective; dark: printed black
    calib: str = CALIBS[0]           # free interior parameters of the adjustment

    def code_families(self):
        """The ``codes`` argument of the detector."""
        return () if self.codes == "none" else (self.codes,)


def _float(value, default):
    try:
        v = float(value)
    except (TypeError, ValueError):
        return default
    return v if v > 0 else default


def load_settings(settings=None):
    """The stored settings (defaults where a value is missing or bad)."""
    s = settings or QgsSettings()
    d = Settings()
    codes = str(s.value(PREFIX + "codes", d.codes))
    polarity = str(s.value(PREFIX + "polarity", d.polarity))
    calib = str(s.value(PREFIX + "calib", d.calib))
    return Settings(_float(s.value(PREFIX + "sigma_px", d.sigma_px), d.sigma_px),
                    codes if codes in CODE_FAMILIES else d.codes,
                    _float(s.value(PREFIX + "min_diameter_px", d.min_diameter_px),
                           d.min_diameter_px),
                    polarity if polarity in POLARITIES else d.polarity,
                    calib if calib in CALIBS else d.calib)


def save_settings(values, settings=None):
    s = settings or QgsSettings()
    s.setValue(PREFIX + "sigma_px", float(values.sigma_px))
    s.setValue(PREFIX + "codes", values.codes)
    s.setValue(PREFIX + "min_diameter_px", float(values.min_diameter_px))
    s.setValue(PREFIX + "polarity", values.polarity)
    s.setValue(PREFIX + "calib", values.calib)


class SettingsDialog(QDialog):
    """Edits :class:`Settings`; ``values()`` gives what was entered."""

    def __init__(self, values=None, parent=None):
        super().__init__(parent)
        values = values or load_settings()
        self.setWindowTitle(self.tr("RockPhoto settings"))
        form = QFormLayout(self)
        self.sigma = QDoubleSpinBox()
        self.sigma.setDecimals(3)
        self.sigma.setRange(0.001, 10.0)
        self.sigma.setSingleStep(0.01)
        self.sigma.setSuffix(" px")
        self.sigma.setValue(values.sigma_px)
        self.sigma.setToolTip(self.tr("Used for observations that carry no sigma of their own"))
        self.codes = QComboBox()
        labels = {"ring12": self.tr("Ring code, 12 sectors"),
                  "ring14": self.tr("Ring code, 14 sectors"),
                  "mmvii14": self.tr("MicMac (MMVII) 14-bit code"),
                  "aruco": self.tr("ArUco markers"),
                  "none": self.tr("None (uncoded targets only)")}
        for key in CODE_FAMILIES:
            self.codes.addItem(labels[key], key)
        self.codes.setCurrentIndex(CODE_FAMILIES.index(values.codes))
        self.min_diameter = QDoubleSpinBox()
        self.min_diameter.setDecimals(1)
        self.min_diameter.setRange(2.0, 200.0)
        self.min_diameter.setSuffix(" px")
        self.min_diameter.setValue(values.min_diameter_px)
        self.polarity = QComboBox()
        self.polarity.addItem(self.tr("Bright targets on a dark ground (retro-reflective)"),
                              "bright")
        self.polarity.addItem(self.tr("Dark targets on a bright ground (printed)"), "dark")
        self.polarity.setCurrentIndex(POLARITIES.index(values.polarity))
        self.calib = QComboBox()
        names = {CALIBS[0]: self.tr("Self-calibration (c, xp, yp, k1–k3, p1, p2; b1, b2 when "
                                    "significant)"),
                 CALIBS[1]: self.tr("Extended lens model (also polynomial corrections the "
                                    "data show; high-precision work)"),
                 CALIBS[2]: self.tr("c, xp, yp, k1, k2"),
                 CALIBS[3]: self.tr("c, xp, yp only"),
                 CALIBS[4]: self.tr("None: the camera table's values are held (calibrated "
                                    "camera)")}
        for key in CALIBS:
            self.calib.addItem(names[key], key)
        self.calib.setCurrentIndex(CALIBS.index(values.calib))
        self.calib.setToolTip(self.tr("For monitoring, a camera calibrated once and held "
                                      "fixed (or the same few parameters in every epoch) "
                                      "keeps a weak calibration from showing up as "
                                      "displacement"))
        form.addRow(self.tr("A-priori image sigma:"), self.sigma)
        form.addRow(self.tr("Camera parameters estimated:"), self.calib)
        form.addRow(self.tr("Coded targets:"), self.codes)
        form.addRow(self.tr("Least target diameter:"), self.min_diameter)
        form.addRow(self.tr("Targets:"), self.polarity)
        buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)

    def values(self):
        return Settings(self.sigma.value(), self.codes.currentData(), self.min_diameter.value(),
                        self.polarity.currentData(), self.calib.currentData())
