"""Check of the photogrammetric coordinates against a total station (seed
Table 5.2.2: distances between target pairs, photogrammetry beside TS).

* distances: photogrammetric distance with its sigma (propagated from the
  two points' 3x3 covariances, cross-covariance neglected), TS distance
  (measured, or computed from TS coordinates) with the nominal TS sigma
  +-(a + b ppm * D) (seed: 3 mm + 3 ppm); difference photo - TS in mm;
  outlier when |diff| > k * sqrt(s_photo^2 + s_TS^2) (k = 3);
  RMS and mean of the differences.
* 3D similarity (seed 5.3.1-5.3.11, :func:`alignment.fit_similarity`) of
  the photogrammetric points onto the TS frame with per-point residuals.
"""
import itertools

import numpy as np

from rockphoto_plugin.core.deformation.alignment import fit_similarity
from rockphoto_plugin.core.errors import InputError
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
    summary = {"pairs": len(rows), "rms_mm": float(np.sqrt(np.mean(diffs ** 2))),
               "mean_mm": float(diffs.mean()), "max_abs_mm": float(np.abs(diffs).max()),
               "outliers": [r["a"] + "-" + r["b"] for r in rows if r["outlier"]],
               "outlier_rule": "|diff| > %g * sqrt(sigma_photo^2 + sigma_ts^2)" % k,
               "ts_sigma": "%g mm + %g ppm" % (sigma_mm, ppm)}
    return rows, summary


def similarity_to_ts(photo, ts_xyz, scale=True):
    """Fit photo -> TS frame; returns (Transform, residual rows, rms_mm)."""
    common = [t for t in photo if t in ts_xyz]
    if len(common) < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "a 3D similarity to the total-station frame needs at least 3 "
                                 "common targets, found {n}"),
                                 n=len(common)), field="target")
    y = np.array([photo[t][0] for t in common])
    x = np.array([ts_xyz[t] for t in common])
    T = fit_similarity(x, y, scale=scale)
    r = x - T.apply(y)
    rows = [{"target": t, "rX_mm": v[0] * 1e3, "rY_mm": v[1] * 1e3, "rZ_mm": v[2] * 1e3,
             "r_mm": float(np.linalg.norm(v)) * 1e3} for t, v in zip(common, r)]
    rms = float(np.sqrt((r ** 2).sum() / len(common))) * 1e3
    return T, rows, rms
