"""Check of the photogrammetric coordinates against a total station (seed
Table 5.2.2: distances between target pairs, photogrammetry beside TS).

* distances: photogrammetric distance with its sigma (propagated from the
  two points' 3x3 covariances, cross-covariance neglected), TS distance
  (measured, or computed from TS coordinates) with the nominal TS sigma
  +-(a + b ppm * D) (seed: 3 mm + 3 ppm); difference photo - TS in mm;
  outlier when |diff| > k * sqrt(s_photo^2 + s_TS^2) (k = 3);
  RMS and mean of the differences.
  The point behind the outlying pairs is named (:func:`suspect_points`):
  a point 0.5 m off makes every pair it is in an outlier.
* 3D similarity of the photogrammetric points onto the TS frame
  (:func:`core.georef.fit_georef`: seed 5.3.1-5.3.11 then weighted
  Gauss-Newton) with per-point residuals and the leave-one-out test, which
  names the point that does not fit the others and leaves it out; targets on
  one line (the rotation about it undetermined) and a mirror image (X and Y
  swapped) are refused with the reason.
"""
import itertools

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.georef import fit_georef
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def ts_sigma(dist_m, sigma_mm=3.0, ppm=3.0):
    return (sigma_mm + ppm * 1e-6 * dist_m * 1000.0) / 1000.0


def compare_distances(photo, ts_xyz=None, pairs=None, sigma_mm=3.0, ppm=3.0, k=3.0):
    """photo: dict name -> (xyz (3,), cov (3,3)); ts_xyz: dict name -> xyz;
    pairs: list of (a, b, ts_distance_m or None).  Default pairs: all pairs of
    targets common to both.  Returns (rows, summary)."""
    ts_xyz = ts_xyz or {}
    if pairs is None:
        common = [t for t in photo if t in ts_xyz]
        if len(common) < 2:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "fewer than 2 targets common to the photogrammetric points "
                                     "and the total-station coordinates")), field="target")
        pairs = [(a, b, None) for a, b in itertools.combinations(common, 2)]
    rows = []
    for a, b, dts in pairs:
        for t in (a, b):
            if t not in photo:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "target {t!r} of the pair {a}-{b} is not in the "
                                         "photogrammetric points"),
                                         t=t, a=a, b=b), field="target")
        if dts is None:
            if a not in ts_xyz or b not in ts_xyz:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "pair {a}-{b} has no total-station distance and no TS "
                                         "coordinates for both targets"),
                                         a=a, b=b), field="distance_m")
            dts = float(np.linalg.norm(np.asarray(ts_xyz[b]) - np.asarray(ts_xyz[a])))
        xa, ca = photo[a]
        xb, cb = photo[b]
        vec = np.asarray(xb) - np.asarray(xa)
        dph = float(np.linalg.norm(vec))
        if not dph > 0:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "targets {a} and {b} have the same photogrammetric "
                                     "coordinates"),
                                     a=a, b=b), field="target")
        u = vec / dph
        s_ph = float(np.sqrt(u @ (ca + cb) @ u))
        s_ts = ts_sigma(dts, sigma_mm, ppm)
        diff = dph - dts
        s_diff = np.hypot(s_ph, s_ts)
        rows.append({"a": a, "b": b, "photo_m": dph, "ts_m": dts, "diff_mm": diff * 1e3,
                     "sigma_photo_mm": s_ph * 1e3, "sigma_ts_mm": s_ts * 1e3,
                     "normalized": diff / s_diff, "outlier": bool(abs(diff) > k * s_diff)})
    diffs = np.array([r["diff_mm"] for r in rows])
    suspects = suspect_points(rows)
    clean = np.array([r["diff_mm"] for r in rows
                      if r["a"] not in suspects and r["b"] not in suspects])
    summary = {"pairs": len(rows), "rms_mm": float(np.sqrt(np.mean(diffs ** 2))),
               "mean_mm": float(diffs.mean()), "max_abs_mm": float(np.abs(diffs).max()),
               "outliers": [r["a"] + "-" + r["b"] for r in rows if r["outlier"]],
               "suspect_points": suspects,
               "rms_mm_without_suspects": float(np.sqrt(np.mean(clean ** 2)))
               if suspects and len(clean) else None,
               "outlier_rule": "|diff| > %g * sqrt(sigma_photo^2 + sigma_ts^2)" % k,
               "ts_sigma": "%g mm + %g ppm" % (sigma_mm, ppm)}
    return rows, summary


def suspect_points(rows):
    """Points behind the outlying pairs: repeatedly the point in most outlier
    pairs, when at least two and at least half of its pairs are outliers
    (one bad point spoils all its pairs; a good one only those with a bad one)."""
    out = [(r["a"], r["b"]) for r in rows if r["outlier"]]
    total = {}
    for r in rows:
        for t in (r["a"], r["b"]):
            total[t] = total.get(t, 0) + 1
    named = []
    while out:
        count = {}
        for pair in out:
            for t in pair:
                count[t] = count.get(t, 0) + 1
        t, k = max(count.items(), key=lambda kv: (kv[1], kv[0]))
        if k < 2 or k < 0.5 * total[t]:
            break
        named.append(t)
        out = [p for p in out if t not in p]
    return named


def similarity_to_ts(photo, ts_xyz, sigma_ts_m=0.003, path=None, columns="", alpha=0.01):
    """Fit photo -> TS frame (:func:`core.georef.fit_georef`, similarity, the
    point that does not fit the others left out); returns the GeorefFit.
    InputError (the reason named) when fewer than 3 targets are common, they
    lie on one line, or the TS coordinates are a mirror image."""
    common = [t for t in photo if t in ts_xyz]
    if len(common) < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "a 3D similarity to the total-station frame needs at least 3 "
                                 "common targets, found {n}"),
                                 n=len(common)), field="target")
    y = np.array([photo[t][0] for t in common])
    cy = np.array([photo[t][1] for t in common])
    x = np.array([ts_xyz[t] for t in common])
    return fit_georef(common, x, y, "similarity", sigma_ts_m, cy, alpha=alpha, reject=True,
                      path=path, columns=columns)
