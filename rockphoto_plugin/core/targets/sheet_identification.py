"""Identification of the targets of a planar calibration sheet: a regular
grid of uncoded dots with a few control dots each surrounded by a ring of
n separate dark segments (n is the code; PhotoModeler's calibration sheet
is of this kind, :func:`photomodeler_sheet`).

Per photo: the control dots are found by counting the ring segments around
every detected dot (rotation- and perspective-invariant) and around every
dark blob that is a filled ellipse the detector rejected (a centre dot
crowded by its ring: it orients the photo but is not labelled), the photo is
oriented from them by planar resection (nominal c), the sheet's grid is
projected and each grid point takes the detected dot mutually nearest to
it within a tolerance (a fraction of the projected grid spacing); the
orientation is then refined from all labelled dots and the labelling
repeated.  Nothing is guessed: a photo whose control codes are missing,
repeated or inconsistent raises :class:`SheetIdentificationError`.
"""
import itertools
from dataclasses import dataclass

import cv2
import numpy as np
from scipy.spatial import cKDTree

from ..collinearity import project
from ..dlt import planar_resection
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


class SheetIdentificationError(ValueError):
    """The sheet could not be identified in a photo (the message says why)."""


@dataclass
class Sheet:
    """A planar sheet: ``ids`` (n,) and ``xyz`` (n, 3) of every dot (control
    dots included), ``codes`` {ring-segment count: control id}, ``spacing``
    the grid spacing (same unit as xyz)."""
    ids: list
    xyz: np.ndarray
    codes: dict
    spacing: float


def photomodeler_sheet():
    """PhotoModeler's calibration sheet as in DBAT's camcal demo: 10 × 10
    dots, spacing 1/7 m, the control dots at grid (1, 1), (8, 1), (1, 8),
    (8, 8) being 1003 (0, 0), 1004 (1, 0), 1001 (0, 1), 1002 (1, 1) (m);
    control 100n carries n ring segments.  The grid dots are named
    ``G<i><j>`` (i along X, j along Y, 0…9)."""
    s = 1.0 / 7.0
    ctrl = {(1, 1): "1003", (8, 1): "1004", (1, 8): "1001", (8, 8): "1002"}
    ids, xyz = [], []
    for j in range(10):
        for i in range(10):
            ids.append(ctrl.get((i, j), "G%d%d" % (i, j)))
            xyz.append(((i - 1) * s, (j - 1) * s, 0.0))
    return Sheet(ids, np.array(xyz), {1: "1001", 2: "1002", 3: "1003", 4: "1004"}, s)


def _dark_components(gray, diameter):
    """Dark components of ``gray`` (adaptive threshold, block from the dot
    ``diameter``): (labels, areas, centroids, semi-axes (n, 2), angles) with
    the moment ellipse of every component."""
    gray = np.asarray(gray)
    if gray.dtype != np.uint8:
        g = gray.astype(float)
        gray = np.clip(255.0 * (g - g.min()) / max(np.ptp(g), 1e-12), 0, 255).astype(np.uint8)
    block = int(max(31, 6 * np.median(diameter))) | 1
    binary = cv2.adaptiveThreshold(gray, 255, cv2.ADAPTIVE_THRESH_MEAN_C, cv2.THRESH_BINARY_INV,
                                   block, 25)
    n, lab, stats, cent = cv2.connectedComponentsWithStats(binary, connectivity=8)
    area = stats[:, cv2.CC_STAT_AREA].astype(float)
    r, c = np.nonzero(lab)
    k = lab[r, c]
    dx, dy = c - cent[k, 0], r - cent[k, 1]
    sxx, syy, sxy = (np.bincount(k, w, n) / area for w in (dx * dx, dy * dy, dx * dy))
    half, diff = 0.5 * (sxx + syy), np.hypot(0.5 * (sxx - syy), sxy)
    axes = 2.0 * np.sqrt(np.maximum(np.stack([half + diff, half - diff], 1), 0.0))
    return lab, area, cent, axes, 0.5 * np.arctan2(2 * sxy, sxx - syy)


def ring_segment_counts(gray, targets, max_radius=4.5, min_area=0.3, max_area=30.0,
                        fill=0.03):
    """Number of dark ring segments around every dark dot that is the centre
    of a ring (0 for the others).  The dots are the detected ``targets``
    followed by the dark components that fill their moment ellipse (area
    ratio 1 ± ``fill``; ring segments do not), of a detected dot's size, but
    hold no detected dot (the detector may reject a centre dot whose ring
    crowds its window): returns (counts (n + m,), centres (m, 2) of those m
    undetected dots).  The segments are the dark
    components (adaptive threshold) other than the dot itself whose
    centroid lies within ``max_radius`` dot radii (in the dot's own ellipse
    metric, so that perspective does not matter) and whose area is between
    ``min_area`` and ``max_area`` dot areas.  A dot is a ring centre only
    when it is the dot nearest to the area-weighted centroid of itself and
    those components (a ring segment taken for a dot is not)."""
    lab, area, cent, axes, angles = _dark_components(gray, targets.diameter)
    h, w = lab.shape
    r0, c0 = np.round(targets.row).astype(int), np.round(targets.col).astype(int)
    inside = (r0 >= 0) & (r0 < h) & (c0 >= 0) & (c0 < w)
    own = np.zeros(len(targets), int)
    own[inside] = lab[r0[inside], c0[inside]]
    dot_area = np.pi / 4 * targets.diameter * targets.minor
    med = np.median(dot_area)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = area / (np.pi * axes[:, 0] * axes[:, 1])
    extra = np.flatnonzero((abs(ratio - 1) <= fill) & (area >= 0.25 * med) & (area <= 4 * med))
    extra = np.setdiff1d(extra, own)
    own = np.r_[own, extra]
    xy = np.r_[np.stack([targets.col, targets.row], 1), cent[extra]]
    a = np.r_[0.5 * targets.diameter, axes[extra, 0]]
    b = np.r_[0.5 * targets.minor, axes[extra, 1]]
    angle = np.r_[targets.angle, angles[extra]]
    tree, dots = cKDTree(cent[1:]), cKDTree(xy)
    counts = np.zeros(len(xy), int)
    for k in np.flatnonzero((own > 0) & (a > 0) & (b > 0)):
        ca, sa = np.cos(angle[k]), np.sin(angle[k])
        ring = []
        for j in tree.query_ball_point(xy[k], max_radius * a[k]):
            j += 1
            if j == own[k] or not (min_area <= area[j] / (np.pi * a[k] * b[k]) <= max_area):
                continue
            dx, dy = cent[j] - xy[k]
            u, v = (dx * ca + dy * sa) / a[k], (-dx * sa + dy * ca) / b[k]
            if np.hypot(u, v) <= max_radius:
                ring.append(j)
        if not ring:
            continue
        sel = np.array(ring + [own[k]])
        centre = (cent[sel] * area[sel, None]).sum(0) / area[sel].sum()
        d, nearest = dots.query(centre)
        if nearest == k and d < 1.5 * a[k]:
            counts[k] = len(ring)
    return counts, cent[extra]


def find_controls(gray, targets, sheet):
    """Candidate control dots from the ring-segment codes: returns ({control
    id: indices into the detected ``targets`` followed by the undetected
    dots}, centres (m, 2) of the undetected dots; see
    :func:`ring_segment_counts`).  One code without a candidate (a segment
    lost or merged) takes every detected dot as candidate (the grid fit in
    :func:`label_photo` then decides); more raise
    :class:`SheetIdentificationError`."""
    counts, extra = ring_segment_counts(gray, targets)
    found = {cid: [int(i) for i in np.flatnonzero(counts == n)] for n, cid in sheet.codes.items()}
    missing = [cid for cid in found if not found[cid]]
    if len(missing) > 1:
        raise SheetIdentificationError(Message(QT_TRANSLATE_NOOP(
                                               "EngineMessages",
                                               "controls {value} not found"),
                                               value=", ".join(missing)))
    for cid in missing:          # one misread code: any other dot may be it
        found[cid] = list(range(len(targets)))
    return found, extra


def _pixels(xyz, eo, c, pixel_mm, size):
    eos = np.repeat(np.asarray(eo, float)[None], len(xyz), 0)
    x, y, q3 = project(np.asarray(xyz, float), eos, np.full(len(xyz), c))
    return np.stack([x / pixel_mm + (size[0] - 1) / 2.0,
                     (size[1] - 1) / 2.0 - y / pixel_mm], 1), q3


def _label(pts, tree, sheet, ctrl, c_mm, pixel_mm, size, tol, passes):
    """One labelling from the control choice ``ctrl`` {id: index into
    ``pts``, the detected dots (those of ``tree``) then the undetected
    ones}, or None when the controls do not fit the sheet."""
    n = tree.n
    pos = {t: k for k, t in enumerate(sheet.ids)}
    sel_det = np.array([ctrl[t] for t in ctrl])
    sel_pts = np.array([pos[t] for t in ctrl])
    for _ in range(passes):
        xy = np.stack([(pts[sel_det, 0] - (size[0] - 1) / 2.0) * pixel_mm,
                       ((size[1] - 1) / 2.0 - pts[sel_det, 1]) * pixel_mm], 1)
        try:
            eo = planar_resection(xy, sheet.xyz[sel_pts], c_mm)
        except (ValueError, np.linalg.LinAlgError):
            return None
        proj, q3 = _pixels(sheet.xyz, eo, c_mm, pixel_mm, size)
        # local spacing: projected distance to the grid neighbours one spacing away
        step, _ = _pixels(sheet.xyz + [sheet.spacing, 0, 0], eo, c_mm, pixel_mm, size)
        step2, _ = _pixels(sheet.xyz + [0, sheet.spacing, 0], eo, c_mm, pixel_mm, size)
        local = np.minimum(np.linalg.norm(step - proj, axis=1),
                           np.linalg.norm(step2 - proj, axis=1))
        d, j = tree.query(proj)
        back = cKDTree(proj).query(pts[:n])[1]
        ok = (q3 < 0) & (d < tol * local) & (back[j] == np.arange(len(proj)))
        # the coded controls must stay where their codes put them; an
        # undetected one (no observation) labels no detected dot
        if not all(ok[pos[t]] and j[pos[t]] == k if k < n else
                   np.linalg.norm(proj[pos[t]] - pts[k]) < tol * local[pos[t]]
                   for t, k in ctrl.items()):
            return None
        ok[[pos[t] for t, k in ctrl.items() if k >= n]] = False
        sel_pts = np.flatnonzero(ok)
        sel_det = j[ok]
    return sel_det, [sheet.ids[k] for k in sel_pts], eo


def label_photo(gray, targets, sheet, c_mm, pixel_mm, size, tol=0.25, passes=3):
    """Labels of the detected ``targets`` of one photo of ``sheet``:
    returns (index into targets (m,), sheet ids (m,), EO (6,)).  ``tol`` is
    the acceptance radius as a fraction of the local projected spacing.
    A control whose centre dot was not detected orients the photo from
    its dark component (:func:`ring_segment_counts`) but is not labelled.
    When a code has several candidates, every combination is tried and the
    one labelling the most dots kept; it must beat the next by a clear
    margin (10 % of the sheet), else :class:`SheetIdentificationError`."""
    col = np.where(np.isfinite(targets.col_ellipse), targets.col_ellipse, targets.col)
    row = np.where(np.isfinite(targets.row_ellipse), targets.row_ellipse, targets.row)
    cands, extra = find_controls(gray, targets, sheet)
    tree = cKDTree(np.stack([col, row], 1))
    pts = np.r_[tree.data, extra]
    results = []
    for combo in itertools.product(*cands.values()):
        if len(set(combo)) < len(combo):
            continue
        r = _label(pts, tree, sheet, dict(zip(cands, combo)), c_mm, pixel_mm, size, tol, passes)
        if r is not None:
            results.append(r)
    if not results:
        raise SheetIdentificationError(Message(QT_TRANSLATE_NOOP(
                                               "EngineMessages",
                                               "no combination of the control candidates fits "
                                               "the sheet")))
    results.sort(key=lambda r: -len(r[1]))
    if len(results) > 1 and len(results[0][1]) - len(results[1][1]) < 0.1 * len(sheet.ids):
        raise SheetIdentificationError(Message(QT_TRANSLATE_NOOP(
                                               "EngineMessages",
                                               "ambiguous: {n} and {n2} dots labelled by two "
                                               "control choices"),
                                               n=len(results[0][1]), n2=len(results[1][1])))
    return results[0]
