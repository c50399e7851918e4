"""The comparison dialog (issue 10): the reference epoch, the epochs compared
with it, the stable points (found automatically or chosen), the tests'
significance and family-wise rule, the management-level rules, and the
georeferencing of the map layers (total-station file, CRS, similarity or
rigid, arrow exaggeration).  The total-station points come from a file (CSV
or SIMA) or from any point layer of the project (its name field, its Z or a
height field, its CRS): the layer's features are handed as records to
:func:`app.ts_layer.ts_points_from_records`.  It holds no logic: ``choices()``
gives what was entered as a :class:`CompareChoices`, which the dock turns
into the app job's request."""
from dataclasses import dataclass
from typing import List, Optional

from qgis.core import QgsCoordinateReferenceSystem, QgsFieldProxyModel, QgsMapLayerProxyModel
from qgis.gui import QgsFieldComboBox, QgsFileWidget, QgsMapLayerComboBox
from qgis.PyQt.QtCore import Qt
from qgis.PyQt.QtWidgets import (QButtonGroup, QCheckBox, QComboBox, QDialog, QDialogButtonBox,
                                 QDoubleSpinBox, QFormLayout, QGroupBox, QLabel,
                                 QListWidget, QListWidgetItem, QRadioButton, QScrollArea,
                                 QVBoxLayout, QWidget)

from rockphoto_plugin.core.deformation.displacement import FAMILYWISE
from rockphoto_plugin.core.errors import InputError

#: JGD2011 Japan Plane Rectangular CS I–XIX, offered first
JGD2011_PLANE = ["EPSG:%d" % code for code in range(6669, 6688)]
ROMAN = ("I II III IV V VI VII VIII IX X XI XII XIII XIV XV XVI XVII XVIII XIX").split()


@dataclass
class CompareChoices:
    reference: str
    epochs: List[str]                       # oldest first
    stable: object = "auto"                 # "auto" or a list of target names
    alpha: float = 0.05
    familywise: str = "holm"
    rules: Optional[str] = None             # a rules JSON file (None: the seed's tables)
    crs: str = ""                           # "" : face frame only, no georeferencing
    georef: object = None                   # total-station file (CSV/SIMA) or TsPoints of a layer
    axis_order: str = "auto"                # how X,Y columns of the TS file are read
    transform: str = "similarity"           # or "rigid"
    exaggeration: float = 100.0
    check: object = None                    # check points (Table 5.2.2): file or TsPoints
    ellipses: bool = False                  # 95 % error ellipses as a layer


class CompareDialog(QDialog):
    """``epochs``: (name, date) of the site's epochs with an adjustment run,
    oldest first; ``targets``: the reference run's targets (for a chosen
    stable set); ``crs``: the site's CRS (preselected)."""

    def showEvent(self, event):  # noqa: N802 - Qt API
        """As tall as its groups, but never taller than the screen it opens on."""
        super().showEvent(event)
        screen = self.screen() if hasattr(self, "screen") else None
        room = screen.availableGeometry() if screen is not None else None
        want = self.body.sizeHint().height() + self.buttons.sizeHint().height() + \
            self.problem.sizeHint().height() + 48
        if room is not None:
            height = min(want, room.height() - 40)
            width = min(max(self.width(), self.body.sizeHint().width() + 40), room.width())
            self.resize(width, height)
            frame = self.frameGeometry()
            left = min(max(frame.x(), room.left()), room.right() + 1 - frame.width())
            top = min(max(frame.y(), room.top()), room.bottom() + 1 - frame.height())
            self.move(max(left, room.left()), max(top, room.top()))

    def __init__(self, epochs, targets=(), crs="", parent=None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("Compare epochs"))
        self.setMinimumWidth(520)
        self._epochs = list(epochs)
        # the groups scroll; the problem line and the buttons stay below them, so the
        # dialog fits a 1366×768 screen (its OK button was below the screen's edge)
        self.body = QWidget()
        layout = QVBoxLayout(self.body)
        layout.setContentsMargins(0, 0, 0, 0)

        what = QGroupBox(self.tr("Epochs"))
        form = QFormLayout(what)
        self.reference = QComboBox()
        for name, date in self._epochs:
            self.reference.addItem("%s  (%s)" % (name, date[:10]) if date else name, name)
        self.reference.setToolTip(self.tr("The epoch every other one is compared with "
                                          "(usually the first survey)"))
        form.addRow(self.tr("Reference epoch:"), self.reference)
        self.epoch_list = QListWidget()
        self.epoch_list.setMaximumHeight(min(120, 24 + 20 * max(len(self._epochs) - 1, 1)))
        form.addRow(self.tr("Compared epochs:"), self.epoch_list)
        layout.addWidget(what)

        stable = QGroupBox(self.tr("Stable points (datum of the comparison)"))
        sl = QVBoxLayout(stable)
        self.stable_auto = QRadioButton(self.tr("Found automatically (targets that did not "
                                                "move significantly)"))
        self.stable_chosen = QRadioButton(self.tr("Chosen:"))
        group = QButtonGroup(self)
        group.addButton(self.stable_auto)
        group.addButton(self.stable_chosen)
        self.stable_auto.setChecked(True)
        self.target_list = QListWidget()
        self.target_list.setMaximumHeight(110)
        for t in targets:
            item = QListWidgetItem(t)
            item.setFlags(item.flags() | Qt.ItemIsUserCheckable)
            item.setCheckState(Qt.Unchecked)
            self.target_list.addItem(item)
        self.target_list.setEnabled(False)
        self.stable_chosen.toggled.connect(self.target_list.setEnabled)
        sl.addWidget(self.stable_auto)
        sl.addWidget(self.stable_chosen)
        sl.addWidget(self.target_list)
        layout.addWidget(stable)

        tests = QGroupBox(self.tr("Tests and management levels"))
        tf = QFormLayout(tests)
        self.alpha = QDoubleSpinBox()
        self.alpha.setDecimals(3)
        self.alpha.setRange(0.001, 0.2)
        self.alpha.setSingleStep(0.01)
        self.alpha.setValue(0.05)
        tf.addRow(self.tr("Significance level α:"), self.alpha)
        self.familywise = QComboBox()
        names = {"holm": self.tr("Holm (recommended)"), "bonferroni": self.tr("Bonferroni"),
                 "none": self.tr("None (each target alone)")}
        for f in FAMILYWISE:
            self.familywise.addItem(names.get(f, f), f)
        tf.addRow(self.tr("Family-wise control:"), self.familywise)
        self.rules = QgsFileWidget()
        self.rules.setFilter(self.tr("Rules (*.json)"))
        self.rules.setToolTip(self.tr("Empty: the seed's Tables 5.1.1 and 5.1.2"))
        tf.addRow(self.tr("Level rules (JSON):"), self.rules)
        layout.addWidget(tests)

        geo = QGroupBox(self.tr("Map (georeferencing)"))
        gf = QFormLayout(geo)
        self.crs = QComboBox()
        self.crs.addItem(self.tr("Face view only (no georeferencing)"), "")
        for k, authid in enumerate(JGD2011_PLANE):
            self.crs.addItem(self.tr("JGD2011 / Japan Plane Rectangular CS {}").format(
                ROMAN[k]) + "  (%s)" % authid, authid)
        if crs and crs not in JGD2011_PLANE:
            desc = QgsCoordinateReferenceSystem(crs).description() or crs
            self.crs.addItem("%s  (%s)" % (desc, crs), crs)
        k = self.crs.findData(crs)
        self.crs.setCurrentIndex(max(k, 0))
        gf.addRow(self.tr("Map CRS:"), self.crs)
        self.georef_layer, self.georef_name, self.georef_height = self._layer_source()
        gf.addRow(self.tr("Total-station points:"), self.georef_layer)
        self.georef = QgsFileWidget()
        self.georef.setFilter(self.tr("Total-station points (*.csv *.txt *.sim *.SIM)"))
        self.georef.setToolTip(self.tr("Targets measured by total station in the map CRS "
                                       "(at least three): CSV or SIMA"))
        gf.addRow(self.tr("Total-station file:"), self.georef)
        gf.addRow(self.tr("Name field:"), self.georef_name)
        gf.addRow(self.tr("Height:"), self.georef_height)
        self.axis_order = QComboBox()
        self.axis_order.addItem(self.tr("From the column names (X,Y = north,east in the "
                                        "Japan Plane CSs)"), "auto")
        self.axis_order.addItem(self.tr("X = east, Y = north"), "en")
        self.axis_order.addItem(self.tr("X = north, Y = east"), "ne")
        gf.addRow(self.tr("Columns X, Y:"), self.axis_order)
        self.transform = QComboBox()
        self.transform.addItem(self.tr("Similarity (7 parameters, scale from the "
                                       "total station)"), "similarity")
        self.transform.addItem(self.tr("Rigid (6 parameters, scale from the scale bars)"),
                               "rigid")
        gf.addRow(self.tr("Transformation:"), self.transform)
        self.check_layer, self.check_name, self.check_height = self._layer_source()
        gf.addRow(self.tr("Check points (optional):"), self.check_layer)
        self.check = QgsFileWidget()
        self.check.setFilter(self.tr("Total-station points (*.csv *.txt *.sim *.SIM)"))
        self.check.setToolTip(self.tr("Targets measured by total station to check the "
                                      "photogrammetry against (not used for the "
                                      "transformation): CSV or SIMA"))
        gf.addRow(self.tr("Check point file:"), self.check)
        gf.addRow(self.tr("Name field:"), self.check_name)
        gf.addRow(self.tr("Height:"), self.check_height)
        self._form = gf
        self.exaggeration = QDoubleSpinBox()
        self.exaggeration.setRange(1, 100000)
        self.exaggeration.setDecimals(0)
        self.exaggeration.setValue(100)
        self.exaggeration.setSuffix(" ×")
        self.exaggeration.setToolTip(self.tr("Displacement arrows are drawn this many times "
                                             "their length"))
        gf.addRow(self.tr("Arrow exaggeration:"), self.exaggeration)
        self.ellipses = QCheckBox(self.tr("Error ellipses (95 %) as a layer"))
        gf.addRow(self.ellipses)
        self.heights_note = QLabel(self.tr("Heights stay as the total station gives them "
                                           "(no geoid model is applied)."))
        self.heights_note.setWordWrap(True)
        gf.addRow(self.heights_note)
        layout.addWidget(geo)

        self.scroll = QScrollArea()
        self.scroll.setWidgetResizable(True)
        self.scroll.setFrameShape(QScrollArea.NoFrame)
        self.scroll.setHorizontalScrollBarPolicy(Qt.ScrollBarAlwaysOff)
        self.scroll.setWidget(self.body)
        layout = QVBoxLayout(self)
        layout.addWidget(self.scroll, 1)
        self.problem = QLabel()
        self.problem.setStyleSheet("color: #b00020")
        self.problem.setWordWrap(True)
        layout.addWidget(self.problem)
        self.buttons = QDialogButtonBox(QDialogButtonBox.Ok | QDialogButtonBox.Cancel)
        self.buttons.button(QDialogButtonBox.Ok).setText(self.tr("Compare"))
        self.buttons.button(QDialogButtonBox.Cancel).setText(self.tr("Cancel"))
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        layout.addWidget(self.buttons)

        self.reference.currentIndexChanged.connect(self._fill_epochs)
        self.epoch_list.itemChanged.connect(self._check)
        self.target_list.itemChanged.connect(self._check)
        self.stable_chosen.toggled.connect(self._check)
        self.crs.currentIndexChanged.connect(self._check)
        self.georef.fileChanged.connect(self._check)
        for combo in (self.georef_layer, self.check_layer):
            combo.layerChanged.connect(self._check)
        self._fill_epochs()

    def _layer_source(self):
        """A point-layer chooser (its empty entry: a file) with its name and
        height fields (no height field: the geometry's Z)."""
        layer = QgsMapLayerComboBox()
        layer.setFilters(QgsMapLayerProxyModel.PointLayer)
        layer.setAllowEmptyLayer(True)
        layer.setLayer(None)
        layer.setToolTip(self.tr("A point layer of the project with the total-station "
                                 "points, or none to read a file"))
        name = QgsFieldComboBox()
        name.setToolTip(self.tr("The field that holds the target names"))
        height = QgsFieldComboBox()
        height.setFilters(QgsFieldProxyModel.Numeric)
        height.setAllowEmptyFieldName(True)
        height.setToolTip(self.tr("The field that holds the heights; empty: the Z of the "
                                  "geometry"))

        def changed(lyr):
            name.setLayer(lyr)
            height.setLayer(lyr)
            if lyr is not None:
                fields = [f.name() for f in lyr.fields()]
                pick = next((f for f in fields if f.lower() in
                             ("target", "name", "point", "点名", "id")), None)
                if pick:
                    name.setField(pick)
                hpick = next((f for f in fields if f.lower() in ("h", "height", "z", "標高")),
                             "")
                height.setField(hpick)
        layer.layerChanged.connect(changed)
        changed(layer.currentLayer())
        return layer, name, height

    def _show_sources(self):
        for lyr, files, fields in ((self.georef_layer, self.georef,
                                    (self.georef_name, self.georef_height)),
                                   (self.check_layer, self.check,
                                    (self.check_name, self.check_height))):
            from_layer = lyr.currentLayer() is not None
            files.setVisible(not from_layer)
            self._form.labelForField(files).setVisible(not from_layer)
            for w in fields:
                w.setVisible(from_layer)
                self._form.labelForField(w).setVisible(from_layer)

    def _fill_epochs(self):
        ref = self.reference.currentData()
        order = [n for n, _ in self._epochs]
        self.epoch_list.blockSignals(True)
        self.epoch_list.clear()
        for name, date in self._epochs:
            if name == ref:
                continue
            item = QListWidgetItem("%s  (%s)" % (name, date[:10]) if date else name)
            item.setData(Qt.UserRole, name)
            item.setFlags(item.flags() | Qt.ItemIsUserCheckable)
            later = order.index(name) > order.index(ref)
            item.setCheckState(Qt.Checked if later else Qt.Unchecked)
            self.epoch_list.addItem(item)
        self.epoch_list.blockSignals(False)
        self._check()

    def _checked(self, widget, role=None):
        out = []
        for k in range(widget.count()):
            item = widget.item(k)
            if item.checkState() == Qt.Checked:
                out.append(item.data(role) if role is not None else item.text())
        return out

    def _check(self):
        problem = ""
        if not self._checked(self.epoch_list, Qt.UserRole):
            problem = self.tr("Choose at least one epoch to compare with the reference.")
        elif self.stable_chosen.isChecked() and len(self._checked(self.target_list)) < 3:
            problem = self.tr("Choose at least three stable targets (or let them be found "
                              "automatically).")
        elif (self.georef.filePath() or self.georef_layer.currentLayer() is not None) \
                and not self.crs.currentData():
            problem = self.tr("Choose the map CRS of the total-station file.")
        self.problem.setText(problem)
        self.problem.setVisible(bool(problem))
        self.buttons.button(QDialogButtonBox.Ok).setEnabled(not problem)
        geo = bool(self.crs.currentData())
        for w in (self.georef, self.axis_order, self.transform, self.check, self.georef_layer,
                  self.georef_name, self.georef_height, self.check_layer, self.check_name,
                  self.check_height):
            w.setEnabled(geo)
        self._show_sources()

    def layer_points(self, layer, name_field, height_field):
        """The total-station points of a point layer (TsPoints in the map
        CRS); InputError naming the layer and the feature when one is bad."""
        from rockphoto_plugin.app.ts_layer import ts_points_from_records

        records = []
        for f in layer.getFeatures():
            g = f.geometry()
            if g is None or g.isEmpty():
                records.append((f.id(), f[name_field], None, None, None))
                continue
            p = g.vertexAt(0)
            h = f[height_field] if height_field else (p.z() if g.constGet().is3D() else None)
            records.append((f.id(), f[name_field], p.x(), p.y(), h))
        return ts_points_from_records(records, layer.name(), name_field,
                                      height_field or "Z", layer.crs().authid(),
                                      self.crs.currentData() or None)

    def _source(self, layer_combo, name_combo, height_combo, files):
        layer = layer_combo.currentLayer()
        if layer is None:
            return files.filePath() or None
        return self.layer_points(layer, name_combo.currentField(), height_combo.currentField())

    def _read_sources(self):
        return (self._source(self.georef_layer, self.georef_name, self.georef_height,
                             self.georef),
                self._source(self.check_layer, self.check_name, self.check_height,
                             self.check))

    def accept(self):
        """Read a layer's points before closing: a bad one is said here."""
        try:
            self._sources = self._read_sources()
        except InputError as exc:
            from .engine_messages import localize
            self.problem.setText(localize(exc))
            self.problem.setVisible(True)
            return
        super().accept()

    def choices(self):
        order = [n for n, _ in self._epochs]
        epochs = sorted(self._checked(self.epoch_list, Qt.UserRole), key=order.index)
        crs = self.crs.currentData() or ""
        sources = getattr(self, "_sources", None) or self._read_sources()
        return CompareChoices(
            reference=self.reference.currentData(), epochs=epochs,
            stable=self._checked(self.target_list) if self.stable_chosen.isChecked()
            else "auto",
            alpha=self.alpha.value(), familywise=self.familywise.currentData(),
            rules=self.rules.filePath() or None, crs=crs,
            georef=sources[0] if crs else None,
            axis_order=self.axis_order.currentData(),
            transform=self.transform.currentData(), exaggeration=self.exaggeration.value(),
            check=sources[1] if crs else None,
            ellipses=self.ellipses.isChecked())
