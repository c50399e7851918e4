"""Sub-pixel detection of circular targets (seed section 4.1.2).

Two stages, both vectorised over all candidates (no per-candidate Python
work except for the rare merged components that must be split):

1. *Candidates* on an image reduced by an area average (factor chosen so the
   smallest target keeps >= 2.5 px), in its own integer depth: local
   background by a grey opening of a further-reduced copy (flash hot-spots
   and shadow move the background, not the threshold), a threshold of the
   background-removed image at a multiple of the robust noise level,
   ``cv2.connectedComponentsWithStats``, then tests computed for all
   components at once: a peak above the contrast and SNR limits (texture is
   rejected here), size, aspect and fill of the box.  A component that
   fails the shape tests but has a peak (a dot merged with its code ring or
   with a bright streak) is split at half of its own peak.
2. *Refinement* at full resolution in square windows, processed as stacks
   of equal-size windows: a robust background plane fitted to each window's
   border, the target's own half-amplitude level, connected components of
   the stack in one OpenCV call, shape tests (area, fill ratio of the moment
   ellipse, axis ratio, contrast/SNR, isolation), then the centre by the
   intensity-weighted centroid of eq. 4.1.1 with the background removed,

       x = sum m f(m,n) / sum f(m,n),   y = sum n f(m,n) / sum f(m,n)   (4.1.1)

   over an elliptical window that holds the whole blurred image of the
   target, or alternatively by a least-squares ellipse (Halir-Flusser
   direct fit, batched) through sub-pixel half-level edge points.  The
   per-target sigma propagates the window's noise through eq. 4.1.1
   (sx^2 = sn^2 sum(m - x)^2 / (sum f)^2).

The seed's size rule (image diameter >= 5 px, section 4.1.2) is checked: the
``size_ok`` flag is False for targets whose major axis is below
``min_diameter_px``.

Pixel coordinates: (0, 0) is the centre of the top-left pixel, column to the
right, row downward -- the engine's observation convention.
"""
import math
from dataclasses import dataclass

import cv2
import numpy as np
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

FIELDS = ("col", "row", "sigma", "diameter", "minor", "angle", "amplitude", "background",
          "noise", "snr", "fill", "size_ok", "col_ellipse", "row_ellipse", "background_tilt")


@dataclass
class TargetSet:
    """Detected targets as parallel arrays (see :data:`FIELDS`); ``angle``
    is the major axis direction in radians (from the column axis, toward
    the row axis); ``diameter``/``minor`` the ellipse's axes in pixels at the
    half-amplitude level; ``background_tilt`` the change of the background
    across the target's radius as a fraction of its amplitude (a gradient of
    the surface's brightness under the target, which biases its centre the
    same way in every photo)."""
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
    background_tilt: np.ndarray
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
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "an image must be 2-D (grey) or 3-D (colour), got shape {shape}"),
                                 shape=img.shape))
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


def _row_median(v):
    """Median of each row (the upper median for even lengths; fast)."""
    j = v.shape[1] // 2
    # (a full sort of the short rows is faster than np.partition row by row)
    return np.sort(v, axis=1)[:, j]


#: counts of rejected candidates by reason (diagnostics, cumulative)
REJECTS = {}


def _count(reason, mask):
    n = int(np.count_nonzero(mask))
    if n:
        REJECTS[reason] = REJECTS.get(reason, 0) + n


def _reduce(img, f, dst=None):
    """Area-average reduction by f (dtype kept for integer images), written
    into ``dst`` when it has the result's shape and dtype."""
    h, w = img.shape
    work = img if img.dtype in (np.uint8, np.uint16, np.float32) else img.astype(np.float32)
    if f > 1:
        work = cv2.resize(work, (w // f, h // f), dst=dst, interpolation=cv2.INTER_AREA)
    return work


def _middle_pair(counts, n):
    """The values (bin indices) of the two middle elements of n samples
    from their histogram: the (n-1)//2-th and n//2-th smallest."""
    cum = np.cumsum(counts)
    return (int(np.searchsorted(cum, (n - 1) // 2 + 1)),
            int(np.searchsorted(cum, n // 2 + 1)))


def _robust_sigma_int(x):
    """:func:`_robust_sigma` of integer samples, bit for bit (the medians of
    integers are exact halves and quarters), from two histograms instead of
    two partitions."""
    x = x.ravel()
    n = x.size
    x0 = int(x.min())
    lo, hi = _middle_pair(np.bincount(x - x0), n)
    med2 = lo + hi + 2 * x0                               # twice the median
    lo, hi = _middle_pair(np.bincount(np.abs(2 * x - med2)), n)
    return 1.4826 * ((lo + hi) / 4.0)


#: the candidate stage's large work arrays, kept for its next call: fresh
#: ones cost a page fault per 4 KiB on every call (a fifth of the stage on a
#: 24-MP photo).  A call takes them out (a concurrent call finds none and
#: allocates its own) and puts them back when done; one of each is kept.
_SPARE = {}


def _take(key, shape, dtype):
    a = _SPARE.pop(key, None)
    if a is None or a.shape != tuple(shape) or a.dtype != dtype:
        a = np.empty(shape, dtype)
    return a


def find_candidates(img, polarity, min_diameter_px, max_diameter_px, min_snr, min_contrast):
    """Stage 1.  Returns (boxes (k, 8): window guess c0, r0, c1, r1 and the
    candidate's own box c0, r0, c1, r1, full-resolution pixels; shading
    (k, 2): relative illumination gradient; f: the reduction factor)."""
    f = max(1, int(math.floor(max(min_diameter_px, 2.5) / 2.5)))
    h, w = img.shape
    spare = {}
    if f > 1:
        dt = img.dtype if img.dtype in (np.uint8, np.uint16, np.float32) else np.float32
        small = spare["small"] = _reduce(img, f, _take("small", (h // f, w // f), dt))
    else:
        small = _reduce(img, f)
    fs = full_scale(img)
    integer = small.dtype in (np.uint8, np.uint16)
    if polarity == "dark":
        # (in place in the work array, never in the caller's image)
        small = cv2.bitwise_not(small, dst=small if spare else None) if integer else -small
    # background: opening of a coarser copy with a kernel wider than any target
    g = max(1, int(max_diameter_px / f / 6))
    hs, ws = small.shape
    # (an exact integer factor: OpenCV's fast area-average path)
    wc_, hc_ = max(ws // g, 1), max(hs // g, 1)
    # (float: the illumination gradient below is read from it)
    idt = np.int32 if small.dtype == np.uint8 else np.float64
    integ = spare["integ"] = cv2.integral(small, sum=_take("integ", (hs + 1, ws + 1), idt),
                                          sdepth=cv2.CV_32S if idt is np.int32 else cv2.CV_64F)
    k = int(math.ceil(max_diameter_px / (f * g))) + 3
    ker = cv2.getStructuringElement(cv2.MORPH_RECT, (k, k))
    if integer:
        # (the g×g block sums from the integral image -- exact, and what
        # INTER_AREA computes -- without a float copy of the whole image)
        ig = np.ascontiguousarray(integ[:hc_ * g + 1:g, :wc_ * g + 1:g])
        bsum = np.diff(np.diff(ig, axis=0), axis=1)
        scale = np.float32(1.0 / (g * g))
        if small.dtype == np.uint8 and g * g * 255 <= 65535:
            # (the opening of the sums in 16 bits: min and max commute with
            # the monotone scaling to the mean, so this is the same opening)
            opened = cv2.morphologyEx(bsum.astype(np.uint16), cv2.MORPH_OPEN, ker)
            opened = opened.astype(np.float32) * scale
        else:
            opened = cv2.morphologyEx(bsum.astype(np.float32) * scale, cv2.MORPH_OPEN, ker)
    else:
        coarse = cv2.resize(small[:hc_ * g, :wc_ * g].astype(np.float32), (wc_, hc_),
                            interpolation=cv2.INTER_AREA)
        opened = cv2.morphologyEx(coarse, cv2.MORPH_OPEN, ker)
    bgc = cv2.blur(opened, (3, 3))
    if small.dtype == np.uint8:
        bgs = cv2.convertScaleAbs(bgc)       # (bgc >= 0: round half even, saturate)
    else:
        bgs = bgc if not integer else np.clip(np.round(bgc), 0,
                                              np.iinfo(small.dtype).max).astype(small.dtype)
    hb, wb = hc_ * g, wc_ * g
    # (resized into the full-size buffer, the margin replicated: no copy)
    bg = spare["bg"] = _take("bg", small.shape, bgs.dtype)
    res = cv2.resize(bgs, (wb, hb), dst=bg[:hb, :wb], interpolation=cv2.INTER_LINEAR)
    if not np.shares_memory(res, bg):
        bg[:hb, :wb] = res
    bg[hb:, :wb] = bg[hb - 1:hb, :wb]
    bg[:, wb:] = bg[:, wb - 1:wb]
    top = cv2.subtract(small, bg, dst=bg)    # saturating for integer images
    # robust noise of the reduced image from a sparse sample of its high-pass
    if integer:
        hp = small[::16, :-1:3].astype(np.intp) - small[::16, 1::3]
        sig = max(_robust_sigma_int(hp) / math.sqrt(2.0), 0.3)
    else:
        samp = small[::16].astype(np.float32)
        hp = samp[:, :-1:3] - samp[:, 1::3]
        sig = max(_robust_sigma(hp.ravel()) / math.sqrt(2.0), 1e-6)
    thr = max(0.5 * min_snr * sig, min_contrast * fs * 0.5)
    # a component must hold a peak near the final contrast and SNR limits
    # (the SNR of stage 2 is against the full-resolution pixel noise)
    if integer:
        hpf = img[::48, :-1:6].astype(np.intp) - img[::48, 1::6]
        sig_full = max(_robust_sigma_int(hpf) / math.sqrt(2.0), sig)
    else:
        full = img[::48].astype(np.float32)
        hpf = full[:, :-1:6] - full[:, 1::6]
        sig_full = max(_robust_sigma(hpf.ravel()) / math.sqrt(2.0), sig)
    thr_pk = max(thr, 0.7 * max(min_snr * sig_full, min_contrast * fs))
    # the components' own level: their boxes only, stage 2 finds the half
    # amplitude of each target
    thr = max(thr, 0.5 * thr_pk)
    if integer:
        thr = min(int(math.floor(thr)), int(fs) - 1)
        thr_pk = min(int(math.floor(thr_pk)), int(fs) - 1)
    # each pixel is cut at half of the local maximum around it (over a
    # square wider than any target): a target is thresholded at half its own
    # peak, so it separates from its code ring and from texture, and texture
    # bumps do not percolate into image-wide components; only pixels near
    # a pixel above the peak level are labelled at all
    kl = int(math.ceil(max_diameter_px / f)) + 3
    rect = cv2.getStructuringElement(cv2.MORPH_RECT, (kl, kl))
    lmax = spare["lmax"] = cv2.dilate(top, rect, dst=_take("lmax", top.shape, top.dtype))
    if integer:
        # top > max(lmax >> 1, thr) as top > max(lmax - top, thr): for
        # integers floor(l / 2) < t is l < 2 t, and lmax >= top (the square
        # holds the pixel) -- one pass fewer, no shift
        half = spare["half"] = cv2.subtract(lmax, top, dst=_take("half", top.shape, top.dtype))
        if thr > thr_pk // 2:
            # (else implied where near: 2 top > lmax > thr_pk gives top > thr)
            cv2.max(half, float(thr), dst=half)
        binary = cv2.compare(top, half, cv2.CMP_GT, dst=half if top.dtype == np.uint8 else None)
        # (the dilation of the peak mask is the peak test of the dilation;
        # floats keep the mask's own dilation: a NaN does not order)
        near = cv2.compare(lmax, float(thr_pk), cv2.CMP_GT, dst=lmax)
        cv2.bitwise_and(binary, near, dst=binary)
    else:
        half = np.maximum(0.5 * lmax, thr)
        near = cv2.dilate(cv2.compare(top, float(thr_pk), cv2.CMP_GT), rect)
        binary = cv2.bitwise_and(cv2.compare(top, half, cv2.CMP_GT), near)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(
        binary, labels=_take("labels", binary.shape, np.int32), connectivity=8,
        ltype=cv2.CV_32S)
    spare["labels"] = labels
    if n <= 1:
        _SPARE.update(spare)
        return np.zeros((0, 8), int), np.zeros((0, 2)), f
    idx = np.arange(1, n)
    st = stats[1:]
    size_lim = max_diameter_px / f + 2

    def compact(s):
        bw, bh, ar = s[:, 2].astype(float), s[:, 3].astype(float), s[:, 4].astype(float)
        asp = np.minimum(bw, bh) / np.maximum(bw, bh)
        return (bw <= size_lim) & (bh <= size_lim) & (asp >= 0.2) & (ar / (bw * bh) >= 0.3)

    # contrast against the local background: the component's peak (the
    # 5×5 maximum at its box centre) less the mean of a ring of pixels
    # around its box -- what stage 2's border plane sees; a texture bump,
    # high above the wide opening background, is low against its own ring
    # (integers: the 5×5 maxima gathered at the box centres only; floats
    # keep OpenCV's dilation, whose NaN handling numpy's max does not share)
    lm5 = None if integer else cv2.dilate(small, np.ones((5, 5), np.uint8))
    d5 = np.arange(-2, 3)

    def peak5(cy_, cx_):
        if lm5 is not None:
            return lm5[cy_, cx_]
        yy = np.minimum(np.maximum(cy_ + d5[:, None], 0), hs - 1)[:, None, :]   # (5, 1, k)
        xx = np.minimum(np.maximum(cx_ + d5[:, None], 0), ws - 1)[None, :, :]   # (1, 5, k)
        if small.flags.c_contiguous:
            return small.ravel().take((yy * ws + xx).reshape(25, -1)).max(0)
        return small[yy, xx].reshape(25, -1).max(0)

    def clip(a, hi):                         # (np.clip is slow on small arrays)
        return np.minimum(np.maximum(a, 0), hi)

    def local_contrast(s):
        bw_, bh_ = s[:, 2], s[:, 3]
        mloc = np.maximum(2, (0.5 * np.maximum(bw_, bh_)).astype(int)) + 1
        box_o = [clip(s[:, 0] - mloc, ws), clip(s[:, 1] - mloc, hs),
                 clip(s[:, 0] + bw_ + mloc, ws), clip(s[:, 1] + bh_ + mloc, hs)]
        box_i = [clip(s[:, 0] - 1, ws), clip(s[:, 1] - 1, hs),
                 clip(s[:, 0] + bw_ + 1, ws), clip(s[:, 1] + bh_ + 1, hs)]

        def boxsum(x0, y0, x1, y1):
            return integ[y1, x1] - integ[y0, x1] - integ[y1, x0] + integ[y0, x0]
        na = ((box_o[2] - box_o[0]) * (box_o[3] - box_o[1])
              - (box_i[2] - box_i[0]) * (box_i[3] - box_i[1]))
        ring_mean = (boxsum(*box_o) - boxsum(*box_i)) / np.maximum(na, 1)
        cx_ = np.minimum(s[:, 0] + bw_ // 2, ws - 1)
        cy_ = np.minimum(s[:, 1] + bh_ // 2, hs - 1)
        return peak5(cy_, cx_).astype(np.float64) - ring_mean

    loc_ok = local_contrast(st) >= thr_pk
    _count("candidate-local-contrast", ~loc_ok)
    idx, st = idx[loc_ok], st[loc_ok]
    ok = compact(st)
    # components with a peak that fail the shape tests (a dot merged with
    # its code ring through a blurred gap, or with a bright streak) are split
    # at 3/4 of their own peak -- the half-local-maximum cut did the split
    # at 1/2 already.  A component far larger than any target is texture or
    # scene: with that cut a target does not merge into it.
    extra = []
    huge = (st[:, 2] > 2 * size_lim) | (st[:, 3] > 2 * size_lim)
    _count("candidate-size", huge)
    sp = np.nonzero(~ok & ~huge)[0]
    if len(sp):
        # all the splits in few labellings: the components' windows (of one
        # size, inside the image) stacked with a blank row between them
        sw_ = int(min(st[sp, 2].max(), ws))
        sh_ = int(min(st[sp, 3].max(), hs))
        chunk = max(1, int(2e6 // (sw_ * (sh_ + 1))))
        for j in range(0, len(sp), chunk):
            lab_s, st_s = idx[sp[j:j + chunk]], st[sp[j:j + chunk]]
            ns = len(lab_s)
            ox = np.clip(st_s[:, 0], 0, ws - sw_)
            oy = np.clip(st_s[:, 1], 0, hs - sh_)
            rr = oy[:, None, None] + np.arange(sh_)[None, :, None]
            cc = ox[:, None, None] + np.arange(sw_)[None, None, :]
            tw = np.where(labels[rr, cc] == lab_s[:, None, None], top[rr, cc], 0)
            pk = 0.75 * tw.reshape(ns, -1).max(1).astype(np.float64)
            if tw.dtype.kind == "f":
                pk = pk.astype(tw.dtype)          # (the comparison in the image's depth)
            bsp = tw > pk[:, None, None]
            st2 = cv2.connectedComponentsWithStats(_tall(bsp.view(np.uint8), 1),
                                                   connectivity=8, ltype=cv2.CV_32S)[2][1:]
            wi = st2[:, 1] // (sh_ + 1)
            st2[:, 0] += ox[wi]
            st2[:, 1] += oy[wi] - wi * (sh_ + 1)
            ok2 = compact(st2) & (st2[:, 4] >= 2)
            if ok2.any():
                st2 = st2[ok2]
                extra.append(st2[local_contrast(st2) >= thr_pk])
    _SPARE.update(spare)
    _count("candidate-shape", ~ok)
    st = np.concatenate([st[ok]] + extra) if extra else st[ok]
    c0 = st[:, 0] * f
    r0 = st[:, 1] * f
    c1 = (st[:, 0] + st[:, 2]) * f
    r1 = (st[:, 1] + st[:, 3]) * f
    size = np.maximum(c1 - c0, r1 - r0)
    m = (np.maximum(4, 0.6 * size) + f).astype(int)
    # relative illumination gradient (per full-resolution pixel) at each
    # candidate from the smooth large-scale background
    if integer and polarity == "dark":
        bgc = bgc - float(np.iinfo(small.dtype).max)      # = −(the photo's level)
    big = cv2.copyMakeBorder(cv2.blur(bgc, (9, 9)), 1, 1, 1, 1, cv2.BORDER_REPLICATE)
    step = float(f * g)
    ci = np.clip(((c0 + c1) / 2 / step).astype(int), 0, big.shape[1] - 3) + 1
    ri = np.clip(((r0 + r1) / 2 / step).astype(int), 0, big.shape[0] - 3) + 1
    lev = big[ri, ci]
    gx = 0.5 * (big[ri, ci + 1] - big[ri, ci - 1])
    gy = 0.5 * (big[ri + 1, ci] - big[ri - 1, ci])
    okl = np.abs(lev) > 10 * sig
    rel_x = np.where(okl, gx / np.where(okl, lev, 1) / step, 0.0)
    rel_y = np.where(okl, gy / np.where(okl, lev, 1) / step, 0.0)
    # light fall-off is gentle; steeper slopes come from dark surrounds of
    # coded targets or scene edges and are not illumination
    rel_x = np.where(np.abs(rel_x) < 0.002, rel_x, 0.0)
    rel_y = np.where(np.abs(rel_y) < 0.002, rel_y, 0.0)
    boxes = np.stack([np.maximum(c0 - m, 0), np.maximum(r0 - m, 0),
                      np.minimum(c1 + m, w), np.minimum(r1 + m, h), c0, r0, c1, r1], 1)
    return boxes, np.stack([rel_x, rel_y], 1), f


# --------------------------------------------------------------- stage 2 helpers

def _tall(x, gap, fill=0):
    """(k, S, S) → one 2-D image of the windows stacked with ``gap`` rows
    of ``fill`` between them (for one OpenCV call over all windows)."""
    k, s, t = x.shape
    out = np.full((k, s + gap, t), fill, x.dtype)
    out[:, :s] = x
    return out.reshape(k * (s + gap), t)


def _untall(y, k, s, gap):
    return y.reshape(k, s + gap, -1)[:, :s]


def _group_median(vals, grp, k):
    """Median of ``vals`` per group id (0..k-1); NaN for empty groups."""
    out = np.full(k, np.nan)
    if len(vals) == 0:
        return out, np.zeros(k, int)
    v = vals.astype(np.float64)
    lo, hi = v.min(), v.max()
    order = np.argsort(grp * (hi - lo + 1.0) + (v - lo), kind="stable")
    sv = v[order]
    cnt = np.bincount(grp, minlength=k)
    start = np.concatenate([[0], np.cumsum(cnt)[:-1]])
    has = cnt > 0
    i1 = start + (cnt - 1) // 2
    i2 = start + cnt // 2
    out[has] = 0.5 * (sv[i1[has]] + sv[i2[has]])
    return out, cnt


def _ellipse_fit_batch(px, py, grp, k, cx, cy, scale):
    """Direct least-squares ellipses (Halir & Flusser) through the points
    (px, py) of each group, batched: centres (x, y), semi-axes (a >= b) and
    the major axis direction; NaN where no ellipse."""
    out_x = np.full(k, np.nan)
    out_y = np.full(k, np.nan)
    out_a = np.full(k, np.nan)
    out_b = np.full(k, np.nan)
    out_t = np.full(k, np.nan)
    fail = (out_x, out_y, out_a, out_b, out_t)
    cnt = np.bincount(grp, minlength=k)
    if len(px) == 0:
        return fail
    sc = scale[grp]
    x = (px - cx[grp]) / sc
    y = (py - cy[grp]) / sc
    mono = {}
    xp = [np.ones_like(x), x, x * x, x * x * x, x * x * x * x]
    yp = [np.ones_like(y), y, y * y, y * y * y, y * y * y * y]

    def s(i, j):
        if (i, j) not in mono:
            mono[(i, j)] = np.bincount(grp, weights=xp[i] * yp[j], minlength=k)
        return mono[(i, j)]
    # D1 = [x², xy, y²], D2 = [x, y, 1] as (power of x, power of y)
    d1 = [(2, 0), (1, 1), (0, 2)]
    d2 = [(1, 0), (0, 1), (0, 0)]

    def block(p, q):
        m = np.empty((k, 3, 3))
        for i, (a1, b1) in enumerate(p):
            for j, (a2, b2) in enumerate(q):
                m[:, i, j] = s(a1 + a2, b1 + b2)
        return m
    s1, s2, s3 = block(d1, d1), block(d1, d2), block(d2, d2)
    ok = (cnt >= 6)
    ok &= np.abs(np.linalg.det(s3)) > 1e-12 * np.maximum(cnt, 1) ** 3
    if not ok.any():
        return fail
    s1, s2, s3 = s1[ok], s2[ok], s3[ok]
    t = -np.linalg.solve(s3, np.transpose(s2, (0, 2, 1)))
    mm = s1 + s2 @ t
    m2 = np.stack([mm[:, 2] / 2, -mm[:, 1], mm[:, 0] / 2], 1)
    try:
        ev, vec = np.linalg.eig(m2)
    except np.linalg.LinAlgError:
        return fail
    vec = np.real(vec)
    cond = 4 * vec[:, 0, :] * vec[:, 2, :] - vec[:, 1, :] ** 2
    j = np.argmax(cond, 1)
    good = cond[np.arange(len(j)), j] > 0
    a1 = vec[np.arange(len(j)), :, j]
    a2 = np.einsum("kij,kj->ki", t, a1)
    A, B, C = a1[:, 0], a1[:, 1], a1[:, 2]
    D, E = a2[:, 0], a2[:, 1]
    den = B * B - 4 * A * C
    with np.errstate(divide="ignore", invalid="ignore"):
        x0 = (2 * C * D - B * E) / den
        y0 = (2 * A * E - B * D) / den
    F = a2[:, 2]
    with np.errstate(invalid="ignore"):
        fc = F + 0.5 * (D * x0 + E * y0)                     # conic value at the centre
        tr = A + C
        dd = np.sqrt(np.maximum((A - C) ** 2 + B * B, 0.0))
        l1, l2 = 0.5 * (tr - dd), 0.5 * (tr + dd)           # |l1| <= |l2| when A, C > 0
        sa = np.sqrt(-fc / l1)
        sb = np.sqrt(-fc / l2)
        th = 0.5 * np.arctan2(B, A - C) + 0.5 * np.pi      # direction of the major axis
    good &= np.isfinite(x0) & np.isfinite(y0) & (np.hypot(x0, y0) < 1.0)
    good &= np.isfinite(sa) & np.isfinite(sb)
    kk = np.nonzero(ok)[0][good]
    out_x[kk] = cx[kk] + scale[kk] * x0[good]
    out_y[kk] = cy[kk] + scale[kk] * y0[good]
    out_a[kk] = scale[kk] * np.maximum(sa, sb)[good]
    out_b[kk] = scale[kk] * np.minimum(sa, sb)[good]
    out_t[kk] = np.where(sa >= sb, th, th - 0.5 * np.pi)[good]
    return out_x, out_y, out_a, out_b, out_t


def _ring_plane(res, ring, xc, yc, noise, allow):
    """Local background of each window from the pixels of the ring just
    outside the target: their median, or a robust plane through them where
    its slope is significant (> 4 sigma of the pixel ``noise``) in a window
    with other objects (``allow``): the border plane was pulled by a code
    ring or a neighbour under the window border.
    Returns the level at (xc, yc) and the map."""
    k, s, _ = res.shape
    gi, fi = np.nonzero(ring.reshape(k, -1))
    vals = res.reshape(k, -1)[gi, fi].astype(np.float64)
    med, cnt = _group_median(vals, gi, k)
    med = np.where(cnt >= 8, med, 0.0)
    level = med.copy()
    gx = np.zeros(k)
    gy = np.zeros(k)
    use = allow[gi]                         # the plane only where it may be needed
    gi, fi, vals = gi[use], fi[use], vals[use]
    if len(vals):
        dev = np.abs(vals - med[gi])
        mad, _ = _group_median(dev, gi, k)
        w = (dev <= 3 * 1.4826 * np.nan_to_num(mad)[gi] + 1e-9).astype(np.float64)
        x = (fi % s) - xc[gi]
        y = (fi // s) - yc[gi]

        def bc(wt):
            return np.bincount(gi, weights=wt, minlength=k)
        sw, sx, sy = bc(w), bc(w * x), bc(w * y)
        sxx, sxy, syy = bc(w * x * x), bc(w * x * y), bc(w * y * y)
        sv, sxv, syv = bc(w * vals), bc(w * x * vals), bc(w * y * vals)
        N = np.stack([np.stack([sw, sx, sy], 1), np.stack([sx, sxx, sxy], 1),
                      np.stack([sy, sxy, syy], 1)], 1)
        rhs = np.stack([sv, sxv, syv], 1)
        det = np.linalg.det(N)
        okp = (sw >= 12) & (np.abs(det) > 1e-6 * np.maximum(sw, 1) ** 3)
        if okp.any():
            sol = np.linalg.solve(N[okp], rhs[okp][..., None])[..., 0]
            cov = np.linalg.inv(N[okp])
            sgx = noise[okp] * np.sqrt(np.maximum(cov[:, 1, 1], 0))
            sgy = noise[okp] * np.sqrt(np.maximum(cov[:, 2, 2], 0))
            sig = (np.abs(sol[:, 1]) > 4 * sgx) | (np.abs(sol[:, 2]) > 4 * sgy)
            kk = np.nonzero(okp)[0][sig]
            level[kk], gx[kk], gy[kk] = sol[sig, 0], sol[sig, 1], sol[sig, 2]
    ar = np.arange(s, dtype=np.float32)
    dc = ar[None, :] - xc.astype(np.float32)[:, None]            # (k, s)
    dr = ar[None, :] - yc.astype(np.float32)[:, None]
    offmap = (level.astype(np.float32)[:, None, None]
              + (gx.astype(np.float32)[:, None] * dc)[:, None, :]
              + (gy.astype(np.float32)[:, None] * dr)[:, :, None])
    return level, offmap


def _border_index(s, k=2):
    m = np.zeros((s, s), bool)
    m[:k] = m[-k:] = True
    m[:, :k] = m[:, -k:] = True
    return np.flatnonzero(m)


def _refine_stack(img, wc0, wr0, s, inner, shading, negate, quantum, p):
    """Stage 2 on k square windows of side s at (wc0, wr0).  ``inner`` (k, 4)
    is each candidate's box inside its window (where the peak is sought).
    Returns the rows (k', len(FIELDS)) of the accepted targets."""
    k = len(wc0)
    ar = np.arange(s)
    P = np.stack([img[r:r + s, c:c + s] for c, r in zip(wc0.tolist(), wr0.tolist())])
    P = P.astype(np.float32)
    if negate:
        P = -P
    half = (s - 1) / 2.0
    xg = (ar - half).astype(np.float32)
    # robust background plane a + b·col + c·row from the window border
    bidx = _border_index(s)
    bx = (bidx % s - half).astype(np.float32)
    by = (bidx // s - half).astype(np.float32)
    v = P.reshape(k, -1)[:, bidx]
    med = _row_median(v)
    dv = np.abs(v - med[:, None])
    mad = np.maximum(1.4826 * _row_median(dv), quantum)
    wt = (dv < 3 * mad[:, None]).astype(np.float32)
    few = wt.sum(1) < 6
    wt[few] = 1.0
    X = np.stack([np.ones_like(bx), bx, by], 1)
    N = (wt @ (X[:, :, None] * X[:, None, :]).reshape(-1, 9)).reshape(k, 3, 3)
    N = N.astype(np.float64) + 1e-9 * np.eye(3)
    rhs = ((wt * v) @ X).astype(np.float64)
    coef = np.linalg.solve(N, rhs[..., None])[..., 0]
    # pixel noise from differences of neighbouring border pixels (a smooth
    # texture or shading of the background does not count as noise)
    dif = np.concatenate([np.diff(P[:, 0], axis=1), np.diff(P[:, -1], axis=1),
                          np.diff(P[:, :, 0], axis=1), np.diff(P[:, :, -1], axis=1)], 1)
    dif -= _row_median(dif)[:, None]
    noise = 1.4826 * _row_median(np.abs(dif)).astype(np.float64) / math.sqrt(2.0)
    noise = np.maximum(noise, max(0.3 * quantum, 1e-12))
    c32 = coef.astype(np.float32)
    res = P
    res -= c32[:, 0, None, None]
    res -= c32[:, 1, None, None] * xg[None, None, :]
    res -= c32[:, 2, None, None] * xg[None, :, None]
    sh = shading.astype(np.float32)
    if negate and p.get("local_shading", True):
        # dark targets on a printed sheet: the uniform paper around each
        # target shows the illumination itself, and its border plane gives
        # the local relative gradient (steeper than the large-scale estimate
        # allows, e.g. a desk lamp)
        lvl = coef[:, 0]
        okp = lvl < -10 * noise                       # negated: paper level < 0
        rel = np.where(okp[:, None], coef[:, 1:] / np.where(okp, lvl, -1.0)[:, None], 0.0)
        sh = np.where(np.abs(rel) < 0.02, rel, 0.0).astype(np.float32)
    if np.any(sh):
        # illumination is multiplicative: the relative gradient of the
        # large-scale background (vignetting, flash hot-spot) is divided out
        fac = (1.0 + sh[:, 0, None, None] * xg[None, None, :]
               + sh[:, 1, None, None] * xg[None, :, None])
        res /= np.clip(fac, 0.5, 2.0)
    sm = cv2.blur(res.reshape(k * s, s), (3, 3)).reshape(k, s, s)
    inr = (ar >= inner[:, 1, None]) & (ar < inner[:, 3, None])
    inc = (ar >= inner[:, 0, None]) & (ar < inner[:, 2, None])
    smi = np.where(inr[:, :, None] & inc[:, None, :], sm, -np.inf).reshape(k, -1)
    jpk = np.argmax(smi, 1)
    kr = np.arange(k)
    amp = smi[kr, jpk].astype(np.float64)
    ok = (amp >= p["min_snr"] * noise) & (amp >= p["min_contrast"]) & (amp > 0)
    _count("contrast", ~ok)
    if not ok.any():
        return np.zeros((0, len(FIELDS)))
    sel = np.nonzero(ok)[0]
    k, res, amp, noise, coef, jpk = len(sel), res[sel], amp[sel], noise[sel], coef[sel], jpk[sel]
    wc0, wr0, kr = wc0[sel], wr0[sel], np.arange(len(sel))
    # the target: the blob above its own half amplitude holding the peak
    binary = res > (0.5 * amp).astype(np.float32)[:, None, None]
    lab = _untall(cv2.connectedComponents(_tall(binary.view(np.uint8), 1), connectivity=8)[1],
                  k, s, 1)
    lpk = lab.reshape(k, -1)[kr, jpk]
    ok = lpk > 0
    mask = lab == lpk[:, None, None]
    iso = ~(mask[:, 0].any(1) | mask[:, -1].any(1) | mask[:, :, 0].any(1)
            | mask[:, :, -1].any(1))
    _count("not-isolated", ok & ~iso)
    ok &= iso
    mf = mask.astype(np.float32)
    colsum = mf.sum(1).astype(np.float64)              # (k, s) per column
    rowsum = mf.sum(2).astype(np.float64)
    npx = colsum.sum(1)
    npx1 = np.maximum(npx, 1)
    ard = ar.astype(np.float64)
    mx = colsum @ ard / npx1
    my = rowsum @ ard / npx1
    sxx = colsum @ (ard ** 2) / npx1 - mx ** 2 + 1 / 12
    syy = rowsum @ (ard ** 2) / npx1 - my ** 2 + 1 / 12
    sxy = (mf.reshape(k, -1) @ np.outer(ar, ar).ravel().astype(np.float32)).astype(
        np.float64) / npx1 - mx * my
    tr, det = sxx + syy, sxx * syy - sxy * sxy
    disc = np.sqrt(np.maximum(tr * tr / 4 - det, 0.0))
    l1, l2 = tr / 2 + disc, np.maximum(tr / 2 - disc, 1e-9)
    a, b = 2 * np.sqrt(l1), 2 * np.sqrt(l2)                     # semi-axes
    theta = 0.5 * np.arctan2(2 * sxy, sxx - syy)
    fill = npx / (np.pi * a * b)
    shape_ok = (fill >= p["fill_range"][0]) & (fill <= p["fill_range"][1]) & \
        (b / a >= p["min_axis_ratio"])
    _count("shape", ok & ~shape_ok)
    ok &= shape_ok
    size_ok = (2 * a >= max(2.0, 0.5 * p["min_diameter_px"])) & (2 * a <= p["max_diameter_px"])
    _count("size", ok & ~size_ok)
    ok &= size_ok
    if not ok.any():
        return np.zeros((0, len(FIELDS)))
    sel = np.nonzero(ok)[0]
    k = len(sel)
    res, binary, mask, amp, noise, coef = res[sel], binary[sel], mask[sel], amp[sel], \
        noise[sel], coef[sel]
    a, b, theta, fill, mx, my = a[sel], b[sel], theta[sel], fill[sel], mx[sel], my[sel]
    wc0, wr0 = wc0[sel], wr0[sel]
    # blur from the width of the edge zone (10–90 % of amplitude ≈ 2.56 σ)
    # next to this target only; pixels of other objects are excluded
    other = binary & ~mask
    near = _untall(cv2.dilate(_tall(mask.view(np.uint8), 4), np.ones((7, 7), np.uint8)),
                   k, s, 4) > 0
    anyo = np.nonzero(other.any((1, 2)))[0]
    gap = int(0.45 * s) + 3
    d_oth = None
    if len(anyo):
        # (distances to this target's own blob: pixels nearer to it than to
        # the other objects stay in, e.g. the gap of a tilted coded target)
        d_own = _untall(cv2.distanceTransform(_tall((~mask[anyo]).view(np.uint8), gap, 1),
                                              cv2.DIST_C, 3), len(anyo), s, gap)
        d_oth = np.full((k, s, s), 1e9, np.float32)
        d_oth[anyo] = _untall(cv2.distanceTransform(_tall((~other[anyo]).view(np.uint8), gap, 1),
                                                    cv2.DIST_C, 3), len(anyo), s, gap)
        near &= d_oth > 2
    a32 = amp.astype(np.float32)[:, None, None]
    edge = np.count_nonzero((res > 0.1 * a32) & (res < 0.9 * a32) & near, axis=(1, 2))
    perim = np.pi * (3 * (a + b) - np.sqrt((3 * a + b) * (a + 3 * b)))
    sblur = edge / perim / 2.56
    grow = np.minimum(3.0 * sblur + 1.5, 0.45 * s)
    incl = np.ones((k, s, s), bool)
    incl_ring = incl
    if d_oth is not None:
        # the background ring keeps clear of other objects' blur; the
        # centroid window keeps what is nearer to this target than to them
        far = d_oth[anyo] > np.ceil(grow[anyo])[:, None, None]
        incl_ring = incl.copy()
        incl_ring[anyo] = far
        incl[anyo] = far | (d_oth[anyo] > d_own)
    ct, st = np.cos(theta).astype(np.float32), np.sin(theta).astype(np.float32)
    xc, yc = mx.copy(), my.copy()
    ag2 = (1.0 / (a + grow) ** 2).astype(np.float32)[:, None, None]
    bg2 = (1.0 / (b + grow) ** 2).astype(np.float32)[:, None, None]
    q2 = (((a + grow + 2) / (a + grow)) ** 2).astype(np.float32)[:, None, None]
    xgf = ar.astype(np.float32)
    for it in range(2):
        dc = xgf[None, :] - xc.astype(np.float32)[:, None]        # (k, s) columns
        dr = xgf[None, :] - yc.astype(np.float32)[:, None]        # (k, s) rows
        u = dc[:, None, :] * ct[:, None, None] + dr[:, :, None] * st[:, None, None]
        vv = dr[:, :, None] * ct[:, None, None] - dc[:, None, :] * st[:, None, None]
        e2 = u * u * ag2 + vv * vv * bg2
        win = (e2 <= 1.0) & incl
        # local background: the median of a 2-px ring just outside the
        # window (the target may sit on a printed surround, not on the
        # window border's background)
        # (once: the window moves by a small fraction of a pixel)
        if it == 0:
            ring = (e2 > 1.0) & (e2 <= q2) & incl_ring
            has_other = np.zeros(k, bool)
            has_other[anyo] = True
            off, offmap = _ring_plane(res, ring, xc, yc, noise, has_other)
            resl = res - offmap
        wts = resl * win
        sw = wts.sum((1, 2), dtype=np.float64)
        good = sw > 0
        swg = np.where(good, sw, 1.0)
        xc = np.where(good, wts.sum(1, dtype=np.float64) @ ard / swg, xc)     # eq. 4.1.1
        yc = np.where(good, wts.sum(2, dtype=np.float64) @ ard / swg, yc)
    _count("empty-window", ~good)
    sxd = (win.sum(1) * (ard[None, :] - xc[:, None]) ** 2).sum(1)
    syd = (win.sum(2) * (ard[None, :] - yc[:, None]) ** 2).sum(1)
    sx = noise * np.sqrt(sxd) / swg
    sy = noise * np.sqrt(syd) / swg
    sigma = np.sqrt(0.5 * (sx * sx + sy * sy))
    ce = np.full(k, np.nan)
    re = np.full(k, np.nan)
    # amplitude above the local background (the ring just outside the
    # target), not above the border plane: a code ring under the window
    # border lifts the plane
    ampl = amp - off
    if p["with_ellipse"]:
        ce, re, ea, eb, et = _edge_ellipse(resl, 0.5 * ampl, win & near, xc, yc, a)
        # the axes at the true half level, from the fitted ellipse
        fit = np.isfinite(ea) & (ea < 2 * a + 2) & (eb > 0.3 * b)
        a = np.where(fit, ea, a)
        b = np.where(fit, eb, b)
        theta = np.where(fit, np.arctan2(np.sin(2 * et), np.cos(2 * et)) / 2, theta)
    c0 = wc0.astype(np.float64)
    r0 = wr0.astype(np.float64)
    bgl = coef[:, 0] + coef[:, 1] * (xc - half) + coef[:, 2] * (yc - half) + off
    rows = np.stack([xc + c0, yc + r0, sigma, 2 * a, 2 * b, theta, ampl, bgl, noise,
                     ampl / noise, fill, (2 * a >= p["min_diameter_px"]).astype(float),
                     ce + c0, re + r0, np.hypot(coef[:, 1], coef[:, 2]) * a / ampl], 1)
    return rows[good]


def _edge_ellipse(res, level, win, xc, yc, a):
    """Centres of ellipses fitted to the sub-pixel points where each
    window's background-removed image crosses its ``level`` (along rows and
    columns, inside the window), batched."""
    k = len(level)
    d = res - level[:, None, None]
    pos = d > 0
    px, py, grp = [], [], []
    for axis in (2, 1):
        if axis == 2:
            d0, d1 = d[:, :, :-1], d[:, :, 1:]
            cr = (pos[:, :, :-1] != pos[:, :, 1:]) & win[:, :, :-1] & win[:, :, 1:]
        else:
            d0, d1 = d[:, :-1, :], d[:, 1:, :]
            cr = (pos[:, :-1, :] != pos[:, 1:, :]) & win[:, :-1, :] & win[:, 1:, :]
        g, r, c = np.nonzero(cr)
        a0, a1 = d0[g, r, c], d1[g, r, c]
        t = a0 / (a0 - a1)
        if axis == 2:
            px.append(c + t)
            py.append(r.astype(np.float64))
        else:
            px.append(c.astype(np.float64))
            py.append(r + t)
        grp.append(g)
    px, py, grp = np.concatenate(px), np.concatenate(py), np.concatenate(grp)
    return _ellipse_fit_batch(px, py, grp, k, xc, yc, np.maximum(a, 1.0))


_SIZES = np.concatenate([np.arange(12, 64, 4), np.arange(64, 128, 8), np.arange(128, 256, 16),
                         np.arange(256, 1025, 32)])


def detect_targets(image, polarity="bright", min_diameter_px=5.0, max_diameter_px=60.0,
                   min_snr=8.0, min_contrast=0.03, min_axis_ratio=0.3, with_ellipse=True,
                   fill_range=(0.9, 1.2)):
    """Detect circular targets in a photo (grey or colour array, any depth).

    ``polarity``: ``bright`` (retro-reflective, seed 4.1.2), ``dark``
    (printed dots) or ``auto`` (both tried, the one giving more targets
    kept).  ``min_contrast`` is a fraction of the full scale: raise it
    (e.g. 0.15) for retro-reflective targets on texture, the fast path.
    Returns a :class:`TargetSet` sorted by row then column.
    """
    img = to_gray(image)
    if polarity == "auto":
        sets = [detect_targets(img, p, min_diameter_px, max_diameter_px, min_snr, min_contrast,
                               min_axis_ratio, with_ellipse, fill_range)
                for p in ("bright", "dark")]
        return max(sets, key=lambda s: int(s.size_ok.sum()))
    if polarity not in ("bright", "dark"):
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "polarity must be bright, dark or auto, not {polarity!r}"),
                                 polarity=polarity))
    fs = full_scale(img)
    boxes, shading, _ = find_candidates(img, polarity, min_diameter_px, max_diameter_px,
                                        min_snr, min_contrast)
    quantum = 1.0 if img.dtype.kind in "ui" else 1e-9
    p = dict(min_diameter_px=min_diameter_px, max_diameter_px=max_diameter_px,
             min_snr=min_snr, min_contrast=min_contrast * fs, min_axis_ratio=min_axis_ratio,
             fill_range=fill_range, with_ellipse=with_ellipse)
    h, w = img.shape
    rows = []
    if len(boxes):
        need = np.maximum(boxes[:, 2] - boxes[:, 0], boxes[:, 3] - boxes[:, 1])
        s_all = _SIZES[np.minimum(np.searchsorted(_SIZES, need), len(_SIZES) - 1)]
        s_all = np.minimum(s_all, min(h, w))
        cx = (boxes[:, 4] + boxes[:, 6]) / 2.0
        cy = (boxes[:, 5] + boxes[:, 7]) / 2.0
        for s in np.unique(s_all):
            ii = np.nonzero(s_all == s)[0]
            wc0 = np.clip(np.round(cx[ii] - s / 2.0).astype(int), 0, w - s)
            wr0 = np.clip(np.round(cy[ii] - s / 2.0).astype(int), 0, h - s)
            inner = np.stack([boxes[ii, 4] - wc0, boxes[ii, 5] - wr0, boxes[ii, 6] - wc0,
                              boxes[ii, 7] - wr0], 1)
            inner = np.clip(inner, 0, s)
            chunk = max(1, int(3e6 // (s * s)))
            for j in range(0, len(ii), chunk):
                sl = slice(j, j + chunk)
                rows.append(_refine_stack(img, wc0[sl], wr0[sl], int(s), inner[sl],
                                          shading[ii[sl]], polarity == "dark", quantum, p))
    rows = np.concatenate(rows) if rows else np.zeros((0, len(FIELDS)))
    ts = TargetSet.from_rows(list(rows), polarity)
    if polarity == "dark" and len(ts):
        ts.background = -ts.background
    if len(ts) > 1:
        # a target found from two overlapping windows is kept once
        from scipy.spatial import cKDTree
        order = np.lexsort((ts.col, ts.row))
        ts = ts.select(order)
        pts = np.stack([ts.col, ts.row], 1)
        pairs = cKDTree(pts).query_pairs(0.5 * float(ts.minor.max()), output_type="ndarray")
        keep = np.ones(len(ts), bool)
        if len(pairs):
            d = np.hypot(*(pts[pairs[:, 0]] - pts[pairs[:, 1]]).T)
            i, j = np.minimum(pairs[:, 0], pairs[:, 1]), np.maximum(pairs[:, 0], pairs[:, 1])
            close = d < 0.5 * ts.minor[i]
            for ii, jj in sorted(zip(i[close], j[close])):
                if keep[ii]:
                    keep[jj] = False
        ts = ts.select(keep)
    return ts
