"""The monitoring layers of a site on the QGIS map (issue 10).

:func:`add_monitoring_layers` opens the layers the monitoring job wrote into
the site file (each with its default style from the file, temporal settings
included) in a layer-tree group per site, with the map view (projected CRS)
and the face view as sub-groups; the project takes the map CRS when it has
none yet, and the map zooms to the targets.  :class:`MonitoringInfoTool` is
the map tool that opens a target's time series or a triangle's strain when
the surveyor clicks one.
"""
import os

from qgis.core import (QgsCoordinateReferenceSystem, QgsLayerTreeGroup, QgsMapLayer, QgsProject,
                       QgsRectangle, QgsVectorLayer)
from qgis.gui import QgsMapToolIdentify
from qgis.PyQt.QtCore import QCoreApplication, Qt, QTimer, pyqtSignal

from rockphoto_plugin.app.gpkg_layers import layer_names
from rockphoto_plugin.app.site_names import is_postgres_name

#: layer name in the site file -> its name on the map (translated in layer_title)
MAP_LAYERS = ("displacements", "strain", "targets", "stations", "ts_points", "ts_distances",
              "ellipses")
FACE_LAYERS = ("face_displacements", "face_strain", "face_targets", "face_ellipses")
#: custom property marking a layer as RockPhoto's: (site file, layer name in it)
PROP_SITE, PROP_NAME = "rockphoto/site", "rockphoto/layer"


translate = QCoreApplication.translate       # the name pylupdate5 looks for


def layer_title(name, exaggeration=None):
    titles = {
        "displacements": translate("MonitoringMap", "Displacements"),
        "strain": translate("MonitoringMap", "Area strain"),
        "targets": translate("MonitoringMap", "Targets"),
        "stations": translate("MonitoringMap", "Camera stations"),
        "ts_points": translate("MonitoringMap", "Total-station points"),
        "ts_distances": translate("MonitoringMap", "Total-station distances"),
        "ellipses": translate("MonitoringMap", "Error ellipses"),
    }
    base = name[5:] if name.startswith("face_") else name
    title = titles.get(base, base)
    if base == "displacements" and exaggeration:
        title += " (×%g)" % exaggeration
    return title


def _legend_labels():
    """The default styles' legend labels (resources/styles/*.qml, English)
    in the user's language: {English label: translated}."""
    levels = {"I stable": translate("MonitoringLegend", "level I stable"),
              "II caution": translate("MonitoringLegend", "level II caution"),
              "III abnormal": translate("MonitoringLegend", "level III abnormal"),
              "IV limit": translate("MonitoringLegend", "level IV limit")}
    out = {"level " + k: v for k, v in levels.items()}
    out.update({
        "reference epoch / no level": translate("MonitoringLegend",
                                                "reference epoch / no level"),
        "area strain < −1000 µε (shortening)": translate(
            "MonitoringLegend", "area strain < −1000 µε (shortening)"),
        "area strain > +1000 µε (extension)": translate(
            "MonitoringLegend", "area strain > +1000 µε (extension)"),
        "total station: georeferencing target": translate(
            "MonitoringLegend", "total station: georeferencing target"),
        "total station: target left out (does not fit)": translate(
            "MonitoringLegend", "total station: target left out (does not fit)"),
        "total station: check point": translate("MonitoringLegend",
                                                "total station: check point"),
        "photogrammetry − total station within 3σ": translate(
            "MonitoringLegend", "photogrammetry − total station within 3σ"),
        "outlier (> 3σ)": translate("MonitoringLegend", "outlier (> 3σ)"),
    })
    return out, levels


def translate_legend(layer):
    """Put the layer's legend labels (from its default style) in the user's
    language; labels it does not know stay as they are."""
    import re
    labels, levels = _legend_labels()
    arrows = re.compile(r"(not significant|significant, level (.+)) \(arrows ×(.+)\)\Z")

    def tr(label):
        m = arrows.match(label)
        if m:
            if m.group(2) is None:
                return translate("MonitoringLegend", "not significant (arrows ×{})").format(
                    m.group(3))
            return translate("MonitoringLegend", "significant, {level} (arrows ×{x})").format(
                level=levels.get(m.group(2), m.group(2)), x=m.group(3))
        return labels.get(label, label)
    r = layer.renderer()
    kind = r.type() if r is not None else ""
    if kind == "RuleRenderer":
        for rule in r.rootRule().children():
            rule.setLabel(tr(rule.label()))
    elif kind == "categorizedSymbol":
        for k, cat in enumerate(r.categories()):
            r.updateCategoryLabel(k, tr(cat.label()))
    elif kind == "graduatedSymbol":
        for k, rng in enumerate(r.ranges()):
            r.updateRangeLabel(k, tr(rng.label()))


def site_id(site_path):
    """How a layer names its site: the site file's absolute path, or the
    name of a site in a database (which holds no password)."""
    return site_path if is_postgres_name(site_path) else os.path.abspath(site_path)


def site_layer_names(site_path):
    """The monitoring layers a site holds (a GeoPackage's feature tables,
    a PostGIS site's geometry tables)."""
    if not is_postgres_name(site_path):
        return layer_names(site_path)
    from rockphoto_plugin.app.postgis_layers import layer_tables
    from rockphoto_plugin.app.site_store import open_site
    with open_site(site_path) as store:
        return layer_tables(store)


def site_layer(site_path, name, title):
    """A monitoring layer of a site as a QgsVectorLayer: from the GeoPackage
    (ogr), or from the site's schema through QGIS's postgres provider (a
    QGIS connection's authentication configuration, never a password)."""
    if not is_postgres_name(site_path):
        return QgsVectorLayer("%s|layername=%s" % (site_path, name), title, "ogr")
    from rockphoto_plugin.app.postgis_store import _schema, parse_site_name

    from .pg_connections import layer_uri
    schema = _schema(parse_site_name(site_path)[1])
    return QgsVectorLayer(layer_uri(site_path, schema, name), title, "postgres")


def _group(parent, name):
    g = parent.findGroup(name)
    return g if g is not None else parent.addGroup(name)


def add_monitoring_layers(site_path, site_name, exaggeration=None, project=None,
                          canvas=None):
    """Open the site file's monitoring layers on the map; returns the layers
    added ({name in the site file: QgsVectorLayer}).  Layers of an earlier
    run of the same site are replaced, the rest of the project is kept.

    When the map layers are georeferenced the face layers (in the face
    frame, which no map CRS transforms to) are not put in the project at all:
    QGIS would try to transform them to the map's CRS (and say "No transform
    available" for each) even with their group unchecked.  They are returned
    with the others, for the face view's own canvas (:mod:`.face_view`)."""
    project = project or QgsProject.instance()
    present = set(site_layer_names(site_path))
    root = project.layerTreeRoot()
    # drop this site's layers of an earlier run (the file's layers were replaced)
    for layer in list(project.mapLayers().values()):
        if layer.customProperty(PROP_SITE) == site_id(site_path):
            project.removeMapLayer(layer.id())
    site_group = _group(root, translate("MonitoringMap", "RockPhoto — {}").format(site_name))
    for child in list(site_group.children()):
        if isinstance(child, QgsLayerTreeGroup) and not child.children():
            site_group.removeChildNode(child)
    added = {}
    map_title = translate("MonitoringMap", "Map")
    parts = [(MAP_LAYERS, map_title), (FACE_LAYERS, translate("MonitoringMap", "Face view"))]
    georeferenced = any(n in present for n in MAP_LAYERS)
    for names, title in parts:
        names = [n for n in names if n in present]
        if not names:
            continue
        on_map = title == map_title or not georeferenced
        group = _group(site_group, title) if on_map else None
        for name in names:
            layer = site_layer(site_path, name, layer_title(name, exaggeration))
            if not layer.isValid():
                continue
            layer.loadDefaultStyle()          # renderer, labels and temporal settings
            translate_legend(layer)
            layer.setCustomProperty(PROP_SITE, site_id(site_path))
            layer.setCustomProperty(PROP_NAME, name)
            if group is not None:
                project.addMapLayer(layer, False)
                group.addLayer(layer)
            added[name] = layer
        if group is not None:
            group.setItemVisibilityChecked(True)
            group.setExpanded(True)
    shown = [added[n] for n in (MAP_LAYERS if georeferenced else FACE_LAYERS) if n in added]
    if shown:
        crs = shown[0].crs()
        if not project.crs().isValid() or not project.mapLayers() or \
                project.crs() == QgsCoordinateReferenceSystem("EPSG:4326") or \
                not georeferenced:
            project.setCrs(crs)
        if canvas is not None:
            extent = QgsRectangle()
            for layer in shown:
                if layer.featureCount():
                    extent.combineExtentWith(layer.extent())
            if not extent.isEmpty():
                extent.scale(1.15)

                def zoom(canvas=canvas, crs=crs, extent=extent):
                    canvas.setDestinationCrs(crs)
                    canvas.setExtent(extent)
                    canvas.refresh()
                zoom()
                # the layer tree's canvas bridge may still set the canvas up for the new
                # layers once events are processed: zoom again after it
                QTimer.singleShot(0, zoom)
    step_by_epoch([lay for lay in added.values() if project.mapLayer(lay.id()) is not None],
                  project, canvas)
    return added


def epoch_steps(dates):
    """(first, last, step in days) for the temporal controller from the
    epochs' dates (QDateTime): one frame per epoch where the epochs are
    evenly spaced, the shortest gap between two epochs otherwise (never the
    default hour); None for fewer than two dates."""
    dates = sorted({d for d in dates if d is not None and d.isValid()})
    if len(dates) < 2:
        return None
    gaps = [a.secsTo(b) / 86400.0 for a, b in zip(dates, dates[1:])]
    return dates[0], dates[-1], max(min(gaps), 1.0 / 24)


def step_by_epoch(layers, project=None, canvas=None):
    """Make the temporal controller (the project's time settings and the
    canvas's navigation) step from epoch to epoch of the layers' ``epoch_date``
    instead of hour by hour (issue 17.10); returns (first, last, days) or None."""
    from qgis.core import QgsDateTimeRange, QgsInterval, QgsUnitTypes

    project = project or QgsProject.instance()
    dates = []
    for layer in layers:
        k = layer.fields().indexOf("epoch_date")
        if k >= 0 and layer.temporalProperties().isActive():
            dates.extend(v for v in layer.uniqueValues(k) if hasattr(v, "isValid"))
    steps = epoch_steps(dates)
    if steps is None:
        return None
    first, last, days = steps
    # the last frame begins at the last epoch: the range ends one step after it
    whole = QgsDateTimeRange(first, last.addSecs(int(round(days * 86400))))
    ts = project.timeSettings()
    ts.setTemporalRange(whole)
    ts.setTimeStepUnit(QgsUnitTypes.TemporalDays)
    ts.setTimeStep(days)
    nav = canvas.temporalController() if canvas is not None else None
    if nav is not None and hasattr(nav, "setFrameDuration"):
        nav.setTemporalExtents(whole)
        nav.setFrameDuration(QgsInterval(days, QgsUnitTypes.TemporalDays))
    return steps


def rockphoto_layer(layer):
    """(site file, layer name in it) of a RockPhoto monitoring layer, else None."""
    if layer is None or layer.type() != QgsMapLayer.VectorLayer:
        return None
    site = layer.customProperty(PROP_SITE)
    name = layer.customProperty(PROP_NAME)
    return (site, name) if site and name else None


class MonitoringInfoTool(QgsMapToolIdentify):
    """Click a target (point or arrow) or a strain triangle of RockPhoto's
    layers: ``targetClicked(site, target, face)`` / ``triangleClicked(site,
    triangle, face)``; a click beside them says so in ``missed``."""

    targetClicked = pyqtSignal(str, str, bool)
    triangleClicked = pyqtSignal(str, str, bool)
    missed = pyqtSignal()

    def __init__(self, canvas):
        super().__init__(canvas)
        self.setCursor(Qt.WhatsThisCursor)

    def _layers(self):
        return [lay for lay in self.canvas().layers() if rockphoto_layer(lay)]

    def canvasReleaseEvent(self, event):  # noqa: N802 - Qt API
        self.identify_at(event.x(), event.y())

    def identify_at(self, x, y):
        """Identify at screen position (x, y); returns what was emitted."""
        layers = self._layers()
        hits = self.identify(x, y, layers, QgsMapToolIdentify.TopDownAll) if layers else []
        # points and arrows first: a target sits on top of its triangles
        order = {"targets": 0, "displacements": 1, "ts_points": 2, "strain": 3}
        best = None
        for hit in hits:
            site, name = rockphoto_layer(hit.mLayer)
            base = name[5:] if name.startswith("face_") else name
            if base not in order:
                continue
            key = order[base]
            if best is None or key < best[0]:
                best = (key, site, name, base, hit.mFeature)
        if best is None:
            self.missed.emit()
            return None
        _k, site, name, base, feature = best
        face = name.startswith("face_")
        if base == "strain":
            triangle = str(feature["triangle"])
            self.triangleClicked.emit(site, triangle, face)
            return ("triangle", triangle)
        field = "target"
        if field not in feature.fields().names():
            self.missed.emit()
            return None
        target = str(feature[field])
        self.targetClicked.emit(site, target, face)
        return ("target", target)
