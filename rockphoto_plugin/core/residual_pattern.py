"""The residual-pattern test: does the lens model leave a systematic image error?

A camera model that fits leaves residuals without structure over the image.
Per camera, the residuals of every photo are pooled on a grid over the sensor
(5 × 5 cells by default); each cell's mean residual vector is tested against
zero by its t-value (mean over its standard error from the cell's own scatter),
at a level corrected for the number of cells tested (Bonferroni).  A cell that
fails names the image region (corner, edge, centre) in the warning.

Residuals of neighbouring targets in one photo are also correlated when the
image errors are (a pattern finer than the model or a correlated centring
error); the correlation of each target's residual with its nearest neighbour's
is reported, since the stated σ (seed 3.6.7) assumes independent observations
and is then a lower bound.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np
from scipy import special
from scipy.spatial import cKDTree

from .camera_model import POLY_PARAMS
from .messages import Message, MessageList, QT_TRANSLATE_NOOP

GRID = 5
#: family-wise level of the cell tests (per camera)
ALPHA = 0.001
#: at least this many residuals in a cell to test it
MIN_CELL = 8
#: a nearest-neighbour correlation above this (and significant) is reported
NEIGHBOUR_RHO = 0.2


@dataclass
class CameraPattern:
    camera: str
    grid: int
    mean_px: np.ndarray          # (grid, grid, 2) mean residual (col, row) per cell, px
    t: np.ndarray                # (grid, grid, 2) t-values
    count: np.ndarray            # (grid, grid)
    critical_t: float
    flagged: np.ndarray          # (grid, grid) bool
    neighbour_rho: float         # correlation of nearest neighbours' residuals
    neighbour_pairs: int
    regions: List[str] = field(default_factory=list)

    @property
    def largest_px(self):
        m = np.hypot(self.mean_px[..., 0], self.mean_px[..., 1])
        return float(np.nanmax(np.where(self.flagged, m, np.nan))) if self.flagged.any() else 0.0

    def summary(self):
        return {"camera": self.camera, "grid": self.grid,
                "mean_px": np.round(np.nan_to_num(self.mean_px), 5).tolist(),
                "t": np.round(np.nan_to_num(self.t), 2).tolist(),
                "count": self.count.tolist(), "critical_t": round(self.critical_t, 2),
                "flagged_cells": int(self.flagged.sum()), "regions": list(self.regions),
                "largest_px": round(self.largest_px, 5),
                "neighbour_rho": None if not np.isfinite(self.neighbour_rho)
                else round(self.neighbour_rho, 3),
                "neighbour_pairs": self.neighbour_pairs}


def _region(i, j, grid):
    """The name of cell (row i, column j) of the grid: corner, edge or centre."""
    top, bottom, left, right = i == 0, i == grid - 1, j == 0, j == grid - 1
    if (top or bottom) and (left or right):
        return "corners"
    if top or bottom or left or right:
        return "edges"
    return "centre"


def _neighbour_correlation(px, res, photo):
    """Correlation of each residual component with that of the nearest other
    target in the same photo (pooled over photos and both components)."""
    a, b = [], []
    for j in np.unique(photo):
        sel = np.flatnonzero(photo == j)
        if len(sel) < 3:
            continue
        d, k = cKDTree(px[sel]).query(px[sel], k=2)
        a.append(res[sel])
        b.append(res[sel[k[:, 1]]])
    if not a:
        return float("nan"), 0
    a, b = np.concatenate(a), np.concatenate(b)
    a = a - a.mean(0)
    b = b - b.mean(0)
    den = np.sqrt((a * a).sum(0) * (b * b).sum(0))
    rho = np.where(den > 0, (a * b).sum(0) / np.where(den > 0, den, 1), np.nan)
    return float(np.nanmean(rho)), len(a)


def analyse(result, grid=GRID, alpha=ALPHA):
    """The pattern of every camera of an adjustment result (observations used)."""
    net = result.network
    active = result.active & np.all(np.isfinite(result.residual_px), axis=1)
    cams = net.image_camera[net.obs_image]
    out = []
    for k, cam in enumerate(net.cameras):
        sel = np.flatnonzero(active & (cams == k))
        if len(sel) < MIN_CELL:
            continue
        px, res = net.obs_px[sel], result.residual_px[sel]
        col = np.clip((px[:, 0] / cam.width_px * grid).astype(int), 0, grid - 1)
        row = np.clip((px[:, 1] / cam.height_px * grid).astype(int), 0, grid - 1)
        cell = row * grid + col
        count = np.bincount(cell, minlength=grid * grid)
        mean = np.full((grid * grid, 2), np.nan)
        t = np.full((grid * grid, 2), np.nan)
        for c in np.flatnonzero(count >= MIN_CELL):
            r = res[cell == c]
            m = r.mean(0)
            se = r.std(0, ddof=1) / np.sqrt(len(r))
            mean[c] = m
            t[c] = np.where(se > 0, m / np.where(se > 0, se, 1), 0.0)
        tested = int(np.sum(count >= MIN_CELL)) * 2
        crit = float(-special.ndtri(alpha / 2 / max(tested, 1)))
        flagged = np.any(np.abs(np.nan_to_num(t)) > crit, axis=1).reshape(grid, grid)
        regions = []
        for name in ("corners", "edges", "centre"):
            if any(flagged[i, j] and _region(i, j, grid) == name
                   for i in range(grid) for j in range(grid)):
                regions.append(name)
        rho, pairs = _neighbour_correlation(px, res, net.obs_image[sel])
        out.append(CameraPattern(cam.name, grid, mean.reshape(grid, grid, 2),
                                 t.reshape(grid, grid, 2), count.reshape(grid, grid), crit,
                                 flagged, rho, pairs, regions))
    return out


def _region_text(region):
    if region == "corners":
        return Message(QT_TRANSLATE_NOOP("EngineMessages", "in the corners"))
    if region == "edges":
        return Message(QT_TRANSLATE_NOOP("EngineMessages", "along the edges"))
    return Message(QT_TRANSLATE_NOOP("EngineMessages", "in the centre"))


def hint(free_params):
    """What to estimate next when a pattern remains with the parameters
    ``free_params`` (None when the extended model was used already)."""
    free = set(free_params)
    if any(p in free for p in POLY_PARAMS):
        return None
    if "b1" in free:
        return Message(QT_TRANSLATE_NOOP("EngineMessages",
                                         "try the extended model (--calib extended)"))
    return Message(QT_TRANSLATE_NOOP("EngineMessages",
                                     "estimate b1,b2 or the extended model (--calib extended)"))


def warnings(patterns, model_hint):
    """The warnings of :func:`analyse`: a pattern per camera (naming the image
    regions and its size) with what to estimate (``model_hint``, see
    :func:`hint`), and correlated neighbours."""
    out = []
    for p in patterns:
        if p.flagged.any():
            where = MessageList([_region_text(r) for r in p.regions], ", ")
            if model_hint is not None:
                out.append(Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "camera '{camera}': the lens model leaves a systematic pattern of "
                    "{size:.3f} px {where} ({cells} image cell(s) with significant mean "
                    "residuals): {hint}"), camera=p.camera, size=p.largest_px, where=where,
                    cells=int(p.flagged.sum()), hint=model_hint))
            else:
                out.append(Message(QT_TRANSLATE_NOOP(
                    "EngineMessages",
                    "camera '{camera}': the lens model leaves a systematic pattern of "
                    "{size:.3f} px {where} ({cells} image cell(s) with significant mean "
                    "residuals) that even the extended model does not take; the stated "
                    "precision is optimistic"), camera=p.camera, size=p.largest_px,
                    where=where, cells=int(p.flagged.sum())))
        if (np.isfinite(p.neighbour_rho) and p.neighbour_rho > NEIGHBOUR_RHO
                and p.neighbour_pairs > 30
                and p.neighbour_rho * np.sqrt(p.neighbour_pairs) > 4):
            out.append(Message(QT_TRANSLATE_NOOP(
                "EngineMessages",
                "camera '{camera}': residuals of neighbouring targets correlate "
                "(ρ = {rho:.2f}); the stated σ assumes independent image errors and is a "
                "lower bound (a split check, --split-check, measures by how much)"),
                camera=p.camera, rho=p.neighbour_rho))
    return out
