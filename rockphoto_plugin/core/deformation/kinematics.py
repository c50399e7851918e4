"""Markland-type kinematic checks (Hoek & Bray 1981; beyond the seed, cf.
its fig. 5.3.1) set beside measured displacement directions.

Orientations are geographic: dip (deg from horizontal) and dip direction
(deg clockwise from north); lines as trend/plunge (plunge positive down).
Vectors use east-north-up (E, N, U).

* planar: |dipdir_j - dipdir_s| <= lateral (20 deg), phi < dip_j < dip_s
  (the plane daylights and is steeper than friction);
  characteristic direction = the joint's dip vector.
* wedge: intersection line of two sets with plunge phi < p < apparent dip of
  the face in the line's trend, trend within 90 deg of dipdir_s;
  characteristic direction = the intersection line (downward).
* flexural toppling (Goodman & Bray): set dipping into the face,
  |dipdir_j - (dipdir_s + 180)| <= lateral (10 deg), and
  (90 - dip_j) <= dip_s - phi; characteristic direction = the downward
  pole of the set (direction of the top of a toppling column).
"""
import numpy as np


def _angdiff(a, b):
    return abs((a - b + 180.0) % 360.0 - 180.0)


def line_vector(trend, plunge):
    """Unit ENU vector of a line (plunge positive down)."""
    t, p = np.radians(trend), np.radians(plunge)
    return np.array([np.cos(p) * np.sin(t), np.cos(p) * np.cos(t), -np.sin(p)])


def vector_trend_plunge(v):
    v = np.asarray(v, float)
    v = v / np.linalg.norm(v)
    if v[2] > 0:                       # lines: report the downward sense
        v = -v
    return float(np.degrees(np.arctan2(v[0], v[1])) % 360.0), float(np.degrees(np.arcsin(-v[2])))


def plane_normal(dip, dipdir):
    """Upward unit normal of a plane."""
    d, a = np.radians(dip), np.radians(dipdir)
    return np.array([np.sin(d) * np.sin(a), np.sin(d) * np.cos(a), np.cos(d)])


def intersection(j1, j2):
    """Trend/plunge of the intersection line of two planes (dip, dipdir)."""
    v = np.cross(plane_normal(*j1), plane_normal(*j2))
    if np.linalg.norm(v) < 1e-9:
        return None
    return vector_trend_plunge(v)


def apparent_dip(dip, dipdir, trend):
    return float(np.degrees(np.arctan(np.tan(np.radians(dip)) *
                                      np.cos(np.radians(trend - dipdir)))))


def angle_between(v1, v2):
    c = np.dot(v1, v2) / (np.linalg.norm(v1) * np.linalg.norm(v2))
    return float(np.degrees(np.arccos(np.clip(c, -1, 1))))


def kinematic_checks(slope_dip, slope_dipdir, joints, friction=30.0,
                     planar_lateral=20.0, topple_lateral=10.0):
    """joints: dict name -> (dip, dipdir). Returns a list of feasible modes,
    each {mode, sets, trend, plunge, detail}."""
    modes = []
    for name, (dip, dd) in joints.items():
        if (_angdiff(dd, slope_dipdir) <= planar_lateral and friction < dip < slope_dip):
            modes.append({"mode": "planar", "sets": [name], "trend": float(dd % 360),
                          "plunge": float(dip),
                          "detail": "set dips out of the face at %.0f deg, between friction "
                                    "%.0f and face dip %.0f" % (dip, friction, slope_dip)})
        if (_angdiff(dd, slope_dipdir + 180.0) <= topple_lateral
                and 90.0 - dip <= slope_dip - friction):
            modes.append({"mode": "toppling", "sets": [name],
                          "trend": float((dd + 180.0) % 360.0),
                          "plunge": float(90.0 - dip),
                          "detail": "set dips into the face at %.0f deg" % dip})
    names = list(joints)
    for i in range(len(names)):
        for k in range(i + 1, len(names)):
            tp = intersection(joints[names[i]], joints[names[k]])
            if tp is None:
                continue
            tr, pl = tp
            if _angdiff(tr, slope_dipdir) >= 90.0:
                continue
            app = apparent_dip(slope_dip, slope_dipdir, tr)
            if friction < pl < app:
                modes.append({"mode": "wedge", "sets": [names[i], names[k]],
                              "trend": tr, "plunge": pl,
                              "detail": "intersection plunges %.0f toward %.0f, face "
                                        "apparent dip %.0f" % (pl, tr, app)})
    return modes


def compare_directions(modes, displacements):
    """displacements: dict target -> (trend, plunge) of significant vectors.
    Returns per target the angle to each mode's characteristic direction and
    the best-matching mode."""
    out = {}
    for t, (tr, pl) in displacements.items():
        v = line_vector(tr, pl)
        angs = [{"mode": m["mode"], "sets": m["sets"],
                 "angle_deg": angle_between(v, line_vector(m["trend"], m["plunge"]))}
                for m in modes]
        best = min(angs, key=lambda a: a["angle_deg"]) if angs else None
        out[t] = {"trend": tr, "plunge": pl, "angles": angs, "best": best}
    return out
