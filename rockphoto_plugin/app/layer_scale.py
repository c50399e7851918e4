"""Map layers of a survey without scale (issue 17.3): what they must not claim.

A free network with no scale bar or control point has no metric scale, and
neither have layers drawn from it unless a similarity georeferencing on
total-station points gives them one.  Such a layer keeps its fields (the
styles and scripts read them by name) but says, where a reader of the
GeoPackage or PostGIS table sees it in plain QGIS, that its lengths are in
the network's arbitrary unit: the table's description (``gpkg_contents`` or
the table comment) starts with "scale arbitrary (network units)", the layer
notes of its default style say it, the length fields' aliases carry no unit,
and the labels drop "mm".
"""
import re
from xml.sax.saxutils import quoteattr

#: the description's first words for a layer without scale
SCALE_ARBITRARY = "scale arbitrary (network units)"

#: the layer notes (QGIS 3.20+: the note icon in the Layers panel)
NOTE = ("<p><b>Scale arbitrary (network units).</b> The survey had no scale bar, no control "
        "point and no similarity georeferencing on total-station points: its lengths are in "
        "the network's own arbitrary unit, not in metres. Fields ending in _m or named sX, "
        "sY, sZ are network units; fields ending in _mm are network units × 1000. Give the "
        "adjustment a scale bar or control points for lengths in mm.</p>")

#: per layer style, the length fields and their aliases without a unit
LENGTH_ALIASES = {
    "targets": {"sX": "sX (scale arbitrary)", "sY": "sY (scale arbitrary)",
                "sZ": "sZ (scale arbitrary)"},
    "displacements": {"dx_m": "dx (scale arbitrary)", "dy_m": "dy (scale arbitrary)",
                      "dz_m": "dz (scale arbitrary)",
                      "d_mm": "d (scale arbitrary, ×1000)",
                      "sigma_mm": "σ (scale arbitrary, ×1000)",
                      "mdd_mm": "MDD (scale arbitrary, ×1000)",
                      "mdd_single_mm": "MDD single (scale arbitrary, ×1000)"},
    "ellipses": {"semi_major_mm": "semi-major (scale arbitrary, ×1000)",
                 "semi_minor_mm": "semi-minor (scale arbitrary, ×1000)"},
}

_UNIT_IN_LABEL = re.compile(r"\s*\|\|\s*' mm'")


def _aliases(qml, aliases):
    """The QML's <aliases> with ``aliases`` ({field: alias}) set: an entry of
    the field replaced, a missing one added (QGIS reads them by field name)."""
    for name, alias in aliases.items():
        entry = re.compile(r'<alias field="%s" name="[^"]*" index="(-?\d+)"/>' % re.escape(name))
        found = entry.search(qml)
        new = '<alias field="%s" name=%s index="%s"/>' % (
            name, quoteattr(alias), found.group(1) if found else "-1")
        if found:
            qml = qml[:found.start()] + new + qml[found.end():]
        else:
            qml = qml.replace("</aliases>", "  " + new + "\n  </aliases>", 1)
    return qml


def _notes(qml, note):
    """``note`` as the layer notes of the style (``<userNotes>`` after ``<qgis>``)."""
    qml = re.sub(r"\s*<userNotes value=\"[^\"]*\"/>", "", qml)
    return re.sub(r"(<qgis\b[^>]*>)", lambda m: m.group(1) + "\n  <userNotes value=%s/>"
                  % quoteattr(note), qml, count=1)


def mark_scale_arbitrary(layer, style):
    """Make a :class:`gpkg_layers.FeatureLayer` (``style``: its style's name,
    :data:`map_layers.STYLE_OF`) say that its lengths have no scale, in its
    description, notes, aliases and labels.  Layers without lengths (strain
    is a ratio) are left as they are."""
    aliases = LENGTH_ALIASES.get(style)
    if not aliases:
        return layer
    if not layer.description.startswith(SCALE_ARBITRARY):
        layer.description = "%s, not m or mm (no scale bar, control point or similarity " \
                            "georeferencing; _mm fields: network units ×1000): %s" % (
                                SCALE_ARBITRARY, layer.description)
    if layer.style_qml:
        qml = _aliases(layer.style_qml, {f: a for f, a in aliases.items()
                                         if f in layer.field_names()})
        qml = _UNIT_IN_LABEL.sub("", qml)
        layer.style_qml = _notes(qml, NOTE)
    return layer
