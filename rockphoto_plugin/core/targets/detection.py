"""Sub-pixel detection of circular targets (seed section 4.1.2).

Two stages, both built on OpenCV operations:

1. *Candidates* on an image reduced by an area average (factor chosen so the
   smallest target keeps ≥ 2.5 px): local background by a grey opening
   (closing for dark targets) of a further-reduced copy, a threshold of the
   background-removed image at a multiple of the robust noise level
   (adaptive: flash hot-spots and shadow move the background, not the
   threshold), connected components (``cv2.connectedComponentsWithStats``).
2. *Refinement* at full resolution in a small window per candidate: a
   robust background plane fitted to the window's border, the target's own
   half-amplitude threshold, shape tests (area, fill ratio of the moment
   ellipse, axis ratio, contrast/SNR, isolation), then the centre by the
   intensity-weighted centroid of eq. 4.1.1 with the background removed,

       x = Σ m f(m,n) / Σ f(m,n),   y = Σ n f(m,n) / Σ f(m,n)      (4.1.1)

   over an elliptical window that holds the whole blurred image of the
   target, or alternatively by a least-squares ellipse through sub-pixel
   half-level edge points.  The per-target sigma propagates the window's
   noise through eq. 4.1.1 (σx² = σn² Σ(m − x)² / (Σf)²).

The seed's size rule (image diameter ≥ 5 px, section 4.1.2) is checked: the
``size_ok`` flag is False for targets whose major axis is below
``min_diameter_px``.

Pixel coordinates: (0, 0) is the centre of the top-left pixel, column to the
right, row downward — the engine's observation convention.
"""
import math
from dataclasses import dataclass

import cv2
import numpy as np

FIELDS = ("col", "row", "sigma", "diameter", "minor", "angle", "amplitude", "background",
          "noise", "snr", "fill", "size_ok", "col_ellipse", "row_ellipse")


@dataclass
class TargetSet:
    """Detected targets as parallel arrays (see :data:`FIELDS`); ``angle``
    is the major axis direction in radians (from the column axis, toward
    the row axis); ``diameter``/``minor`` the ellipse's axes in pixels at the
    half-amplitude level."""
    col: np.ndarray
    row: np.ndarray
    sigma: np.ndarray
    diameter: np.ndarray
    minor: np.ndarray
    angle: np.ndarray
    amplitude: np.ndarray
    background: np.ndarray
    noise: np.ndarray
    snr: np.ndarray
    fill: np.ndarray
    size_ok: np.ndarray
    col_ellipse: np.ndarray
    row_ellipse: np.ndarray
    polarity: str = "bright"

    def __len__(self):
        return len(self.col)

    def select(self, mask):
        kw = {f: getattr(self, f)[mask] for f in FIELDS}
        return TargetSet(polarity=self.polarity, **kw)

    @staticmethod
    def from_rows(rows, polarity):
        if not rows:
            kw = {f: np.zeros(0, bool if f == "size_ok" else float) for f in FIELDS}
        else:
            arr = np.array(rows, float)
            kw = {f: arr[:, k] for k, f in enumerate(FIELDS)}
            kw["size_ok"] = kw["size_ok"] > 0.5
        return TargetSet(polarity=polarity, **kw)


def to_gray(image):
    """A 2-D grey image from grey, BGR or BGRA input (dtype kept)."""
    img = np.asarray(image)
    if img.ndim == 3:
        if img.shape[2] == 1:
            return img[:, :, 0]
        code = cv2.COLOR_BGRA2GRAY if img.shape[2] == 4 else cv2.COLOR_BGR2GRAY
        if img.dtype not in (np.uint8, np.uint16, np.float32):
            img = img.astype(np.float32)
        return cv2.cvtColor(img, code)
    if img.ndim != 2:
        raise ValueError("an image must be 2-D (grey) or 3-D (colour), got shape %s"
                         % (img.shape,))
    return img


def full_scale(img):
    if img.dtype == np.uint8:
        return 255.0
    if img.dtype == np.uint16:
        return 65535.0 if img.max(initial=0) > 4095 else 4095.0
    return float(max(np.nanmax(img) - np.nanmin(img), 1e-12))


def _robust_sigma(x):
    med = np.median(x)
    return 1.4826 * np.median(np.abs(x - med))


def find_candidates(img, polarity, min_diameter_px, max_diameter_px, min_snr, min_contrast):
    """Stage 1: windows (c0, r0, c1, r1) and the candidates' own boxes
    (4 more columns) in full-resolution pixels."""
    f = max(1, int(math.floor(max(min_diameter_px, 2.5) / 2.5)))
    h, w = img.shape
    work = img if img.dtype in (np.uint8, np.uint16, np.float32) else img.astype(np.float32)
    small = cv2.resize(work, (w // f, h // f), interpolation=cv2.INTER_AREA) if f > 1 else work
    small = small.astype(np.float32)
    if polarity == "dark":
        small = -small
    # background: opening of a coarser copy with a kernel wider than any target
    g = max(1, int(max_diameter_px / f / 6))
    hs, ws = small.shape
    coarse = cv2.resize(small, (max(ws // g, 1), max(hs // g, 1)), interpolation=cv2.INTER_AREA)
    k = int(math.ceil(max_diameter_px / (f * g))) + 3
    ker = cv2.getStructuringElement(cv2.MORPH_RECT, (k, k))
    bgc = cv2.morphologyEx(coarse, cv2.MORPH_OPEN, ker)
    bgc = cv2.blur(bgc, (3, 3))
    bg = cv2.resize(bgc, (ws, hs), interpolation=cv2.INTER_LINEAR)
    top = small - bg
    # robust noise of the reduced image from a sparse sample of its high-pass
    hp = small[::4, :-1:3] - small[::4, 1::3]
    sig = max(_robust_sigma(hp[::2].ravel()) / math.sqrt(2.0), 1e-6)
    thr = max(0.5 * min_snr * sig, min_contrast * full_scale(img) * 0.5)
    binary = (top > thr).astype(np.uint8)
    n, _, stats, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
    if n <= 1:
        return np.zeros((0, 8), int), np.zeros((0, 2))
    st = stats[1:]
    size_lim = max_diameter_px / f + 2
    keep = (st[:, 2] <= size_lim) & (st[:, 3] <= size_lim)
    # a target on a bright streak of texture merges with it: such large
    # components are split at half of each of their local maxima's level
    extra = []
    for x0, y0, bw, bh, _ in st[~keep]:
        sub = top[y0:y0 + bh, x0:x0 + bw]
        lev = thr
        for _ in range(3):
            lev = 0.5 * (lev + float(sub.max()))
            nn, _, st2, _ = cv2.connectedComponentsWithStats((sub > lev).astype(np.uint8), 8)
            ok2 = (st2[1:, 2] <= size_lim) & (st2[1:, 3] <= size_lim) & (st2[1:, 4] >= 2)
            if ok2.any():
                e = st2[1:][ok2].copy()
                e[:, 0] += x0
                e[:, 1] += y0
                extra.append(e)
            if ok2.all():
                break
    st = np.concatenate([st[keep]] + extra) if extra else st[keep]
    # cheap vectorised pre-tests: compact (an ellipse fills π/4 of its box,
    # less when tilted), not a streak, and a peak above the full threshold
    bw, bh, ar = st[:, 2].astype(float), st[:, 3].astype(float), st[:, 4].astype(float)
    asp = np.minimum(bw, bh) / np.maximum(bw, bh)
    fillb = ar / (bw * bh)
    keep = (asp >= 0.2) & (fillb >= 0.3)
    if len(st):
        peak = np.array([top[y:y + hh, x:x + ww].max() for x, y, ww, hh, _ in st])
        keep &= peak >= 2 * thr
    st = st[keep]
    c0 = st[:, 0] * f
    r0 = st[:, 1] * f
    c1 = (st[:, 0] + st[:, 2]) * f
    r1 = (st[:, 1] + st[:, 3]) * f
    size = np.maximum(c1 - c0, r1 - r0)
    m = (np.maximum(4, 0.6 * size) + f).astype(int)
    # relative illumination gradient (per full-resolution pixel) at each
    # candidate from the smooth large-scale background
    big = cv2.blur(bgc, (9, 9))
    gy, gx = np.gradient(big)
    step = float(f * g)
    ci = np.clip(((c0 + c1) / 2 / step).astype(int), 0, big.shape[1] - 1)
    ri = np.clip(((r0 + r1) / 2 / step).astype(int), 0, big.shape[0] - 1)
    lev = big[ri, ci]
    okl = np.abs(lev) > 10 * sig
    rel_x = np.where(okl, gx[ri, ci] / np.where(okl, lev, 1) / step, 0.0)
    rel_y = np.where(okl, gy[ri, ci] / np.where(okl, lev, 1) / step, 0.0)
    # light fall-off is gentle; steeper slopes come from dark surrounds of
    # coded targets or scene edges and are not illumination
    rel_x = np.where(np.abs(rel_x) < 0.002, rel_x, 0.0)
    rel_y = np.where(np.abs(rel_y) < 0.002, rel_y, 0.0)
    boxes = np.stack([np.maximum(c0 - m, 0), np.maximum(r0 - m, 0),
                      np.minimum(c1 + m, w), np.minimum(r1 + m, h), c0, r0, c1, r1], 1)
    return boxes, np.stack([rel_x, rel_y], 1)


#: counts of rejected candidates by reason (diagnostics)
REJECTS = {}


def _reject(reason):
    REJECTS[reason] = REJECTS.get(reason, 0) + 1
    return None


def _border(a, k=2):
    return np.concatenate([a[:k].ravel(), a[-k:].ravel(), a[k:-k, :k].ravel(),
                           a[k:-k, -k:].ravel()])


def _plane_fit(patch, quantum=1e-9):
    """Robust background plane a + b·col + c·row from the window border."""
    h, w = patch.shape
    rr, cc = np.mgrid[0:h, 0:w]
    v = _border(patch)
    x = _border(cc).astype(np.float64)
    y = _border(rr).astype(np.float64)
    med = np.median(v)
    mad = max(1.4826 * np.median(np.abs(v - med)), quantum)
    ok = np.abs(v - med) < 3 * mad
    if ok.sum() < 6:
        ok[:] = True
    a = np.stack([np.ones(ok.sum()), x[ok], y[ok]], 1)
    coef = np.linalg.lstsq(a, v[ok], rcond=None)[0]
    # pixel noise from differences of neighbouring border pixels (a smooth
    # texture or shading of the background does not count as noise)
    dif = np.concatenate([np.diff(patch[0]), np.diff(patch[-1]), np.diff(patch[:, 0]),
                          np.diff(patch[:, -1])])
    noise = max(_robust_sigma(dif) / math.sqrt(2.0), 0.3 * quantum, 1e-12)
    return coef, noise, rr, cc


def refine(patch, c0, r0, *, min_diameter_px=5.0, max_diameter_px=60.0, min_snr=6.0,
           min_contrast=0.0, min_axis_ratio=0.3, fill_range=(0.8, 1.2), with_ellipse=True,
           shading=None, inner=None, quantum=1e-9):
    """Stage 2 on one window (target bright on dark, float).  ``inner`` is the
    candidate's box (c0, r0, c1, r1) inside the window, where its peak is
    sought; ``shading`` the relative illumination gradient (d ln I / dcol,
    d ln I / drow); ``quantum`` the grey-level step.  Returns a list of rows
    of :data:`FIELDS` values (blobs that fail a shape test are left out)."""
    h, w = patch.shape
    coef, noise, rr, cc = _plane_fit(patch, quantum)
    plane = coef[0] + coef[1] * cc + coef[2] * rr
    res = patch - plane
    if shading is not None and (shading[0] or shading[1]):
        # illumination is multiplicative: the relative gradient of the
        # large-scale background (vignetting, flash hot-spot) is divided out
        fac = 1.0 + shading[0] * (cc - (w - 1) / 2) + shading[1] * (rr - (h - 1) / 2)
        res = res / np.clip(fac, 0.5, 2.0)
    sm = cv2.blur(res, (3, 3))
    ic0, ir0, ic1, ir1 = inner if inner is not None else (0, 0, w, h)
    sub = sm[ir0:ir1, ic0:ic1]
    if sub.size == 0:
        return []
    top = float(sub.max())
    # every blob of the candidate's box is measured (a box may hold a coded
    # target's dot merged with its ring at the reduced scale)
    ns, sl = cv2.connectedComponents((sub > 0.5 * top).astype(np.uint8), connectivity=8)
    out = []
    for lab in range(1, ns):
        j = int(np.argmax(np.where(sl == lab, sub, -np.inf)))
        ipk = (ir0 + j // sub.shape[1]) * w + ic0 + j % sub.shape[1]
        r = _measure(res, sm, ipk, cc, rr, coef, noise, c0, r0, min_diameter_px,
                     max_diameter_px, min_snr, min_contrast, min_axis_ratio, fill_range,
                     with_ellipse)
        if r is not None:
            out.append(r)
    return out


def _measure(res, sm, ipk, cc, rr, coef, noise, c0, r0, min_diameter_px, max_diameter_px,
             min_snr, min_contrast, min_axis_ratio, fill_range, with_ellipse):
    """Shape tests and centre of the blob whose peak is at flat index ``ipk``."""
    h, w = res.shape
    amp = float(sm.flat[ipk])
    if amp < min_snr * noise or amp < min_contrast or amp <= 0:
        return _reject('contrast')
    half = 0.5 * amp
    binary = (res > half).astype(np.uint8)
    n, labels = cv2.connectedComponents(binary, connectivity=8)
    lab = labels.flat[ipk]
    if lab == 0:
        return _reject('no-peak')
    mask = labels == lab
    ys, xs = np.nonzero(mask)
    if ys.min() == 0 or xs.min() == 0 or ys.max() == h - 1 or xs.max() == w - 1:
        return _reject('not-isolated')                                       # not isolated in its window
    npx = len(xs)
    mx, my = xs.mean(), ys.mean()
    dx, dy = xs - mx, ys - my
    sxx, syy, sxy = (dx * dx).mean() + 1 / 12, (dy * dy).mean() + 1 / 12, (dx * dy).mean()
    tr, det = sxx + syy, sxx * syy - sxy * sxy
    disc = math.sqrt(max(tr * tr / 4 - det, 0.0))
    l1, l2 = tr / 2 + disc, max(tr / 2 - disc, 1e-9)
    a, b = 2 * math.sqrt(l1), 2 * math.sqrt(l2)              # semi-axes
    theta = 0.5 * math.atan2(2 * sxy, sxx - syy)
    fill = npx / (math.pi * a * b)
    if not (fill_range[0] <= fill <= fill_range[1]) or b / a < min_axis_ratio:
        return _reject('shape')
    if 2 * a < max(2.0, 0.5 * min_diameter_px) or 2 * a > max_diameter_px:
        return _reject('size')
    # blur from the width of the edge zone (10–90 % of amplitude ≈ 2.56 σ)
    # next to this target only
    other = (binary > 0) & ~mask
    k3 = np.ones((3, 3), np.uint8)
    near = cv2.dilate(mask.astype(np.uint8), k3, iterations=3) > 0
    if other.any():
        near &= ~(cv2.dilate(other.astype(np.uint8), k3, iterations=2) > 0)
    edge = np.count_nonzero((res > 0.1 * amp) & (res < 0.9 * amp) & near)
    perim = math.pi * (3 * (a + b) - math.sqrt((3 * a + b) * (a + 3 * b)))
    sblur = edge / perim / 2.56
    grow = min(3.0 * sblur + 1.5, 0.45 * min(h, w))
    # pixels of other objects in the window are excluded
    if other.any():
        other = cv2.dilate(other.astype(np.uint8), k3, iterations=int(math.ceil(grow))) > 0
    ct, st = math.cos(theta), math.sin(theta)
    xc, yc = mx, my
    for _ in range(2):
        u = (cc - xc) * ct + (rr - yc) * st
        v = -(cc - xc) * st + (rr - yc) * ct
        e2 = (u / (a + grow)) ** 2 + (v / (b + grow)) ** 2
        win = (e2 <= 1.0) & ~other
        # local background: the median of a 2-px ring just outside the
        # window (the target may sit on a printed surround, not on the
        # window border's background)
        ring = (e2 > 1.0) & (e2 <= ((a + grow + 2) / (a + grow)) ** 2) & ~other
        off = float(np.median(res[ring])) if ring.sum() >= 8 else 0.0
        wts = res[win] - off
        sw = wts.sum()
        if sw <= 0:
            return _reject('empty-window')
        xc = float((cc[win] * wts).sum() / sw)                  # eq. 4.1.1
        yc = float((rr[win] * wts).sum() / sw)
    ddx = cc[win] - xc
    ddy = rr[win] - yc
    sx = noise * math.sqrt((ddx * ddx).sum()) / sw
    sy = noise * math.sqrt((ddy * ddy).sum()) / sw
    sigma = math.sqrt(0.5 * (sx * sx + sy * sy))
    ce, re = math.nan, math.nan
    if with_ellipse:
        ce, re = _ellipse_centre(res - off, 0.5 * (amp - off), win)
    return (xc + c0, yc + r0, sigma, 2 * a, 2 * b, theta, amp, coef[0] + coef[1] * xc
            + coef[2] * yc, noise, amp / noise, fill, float(2 * a >= min_diameter_px),
            ce + c0, re + r0)


def _ellipse_centre(res, level, win):
    """Centre of a direct least-squares ellipse through the sub-pixel points
    where the background-removed image crosses ``level`` (rows and columns)."""
    d = res - level
    pts = []
    for axis in (1, 0):
        a = d[:, :-1] if axis == 1 else d[:-1, :]
        b = d[:, 1:] if axis == 1 else d[1:, :]
        wa = win[:, :-1] & win[:, 1:] if axis == 1 else win[:-1, :] & win[1:, :]
        cross = (np.sign(a) != np.sign(b)) & wa
        r, c = np.nonzero(cross)
        t = a[r, c] / (a[r, c] - b[r, c])
        if axis == 1:
            pts.append(np.stack([c + t, r], 1))
        else:
            pts.append(np.stack([c, r + t], 1))
    p = np.concatenate(pts).astype(np.float32)
    if len(p) < 6:
        return math.nan, math.nan
    (ce, re), _, _ = cv2.fitEllipseDirect(p)
    return ce, re


def detect_targets(image, polarity="bright", min_diameter_px=5.0, max_diameter_px=60.0,
                   min_snr=8.0, min_contrast=0.03, min_axis_ratio=0.3, with_ellipse=True):
    """Detect circular targets in a photo (grey or colour array, any depth).

    ``polarity``: ``bright`` (retro-reflective, seed 4.1.2), ``dark``
    (printed dots) or ``auto`` (both tried, the one giving more targets
    kept).  ``min_contrast`` is a fraction of the full scale.
    Returns a :class:`TargetSet` sorted by row then column.
    """
    img = to_gray(image)
    if polarity == "auto":
        sets = [detect_targets(img, p, min_diameter_px, max_diameter_px, min_snr, min_contrast,
                               min_axis_ratio, with_ellipse) for p in ("bright", "dark")]
        return max(sets, key=lambda s: int(s.size_ok.sum()))
    if polarity not in ("bright", "dark"):
        raise ValueError("polarity must be bright, dark or auto, not %r" % (polarity,))
    fs = full_scale(img)
    boxes, shading = find_candidates(img, polarity, min_diameter_px, max_diameter_px, min_snr,
                            min_contrast)
    rows = []
    sign = -1.0 if polarity == "dark" else 1.0
    quantum = 1.0 if img.dtype.kind in "ui" else 1e-9
    for (c0, r0, c1, r1, bc0, br0, bc1, br1), shade in zip(boxes, shading):
        patch = img[r0:r1, c0:c1].astype(np.float32)
        if sign < 0:
            patch = -patch
        out = refine(patch, c0, r0, min_diameter_px=min_diameter_px,
                     max_diameter_px=max_diameter_px, min_snr=min_snr,
                     min_contrast=min_contrast * fs, min_axis_ratio=min_axis_ratio,
                     with_ellipse=with_ellipse,
                     inner=(bc0 - c0, br0 - r0, bc1 - c0, br1 - r0), shading=shade,
                     quantum=quantum)
        rows.extend(out)
    ts = TargetSet.from_rows(rows, polarity)
    if polarity == "dark" and len(ts):
        ts.background = -ts.background
    if len(ts):
        # a target found from two overlapping windows is kept once
        order = np.lexsort((ts.col, ts.row))
        ts = ts.select(order)
        keep = np.ones(len(ts), bool)
        pts = np.stack([ts.col, ts.row], 1)
        for i in range(len(ts)):
            if keep[i]:
                d = np.hypot(*(pts[i + 1:] - pts[i]).T)
                keep[i + 1:][d < 0.5 * ts.minor[i]] = False
        ts = ts.select(keep)
    return ts
