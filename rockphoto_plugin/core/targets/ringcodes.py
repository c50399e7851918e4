"""Ring-coded circular targets of the Schneider type (n = 12 or 14 sectors).

Geometry, in units of the centre dot's radius R: the dot (ρ ≤ 1), a dark
gap, the code ring RING_INNER < ρ ≤ RING_OUTER divided into n equal
sectors (bright = 1), a dark surround to SURROUND.

Code table: a code is the set of n-bit words equal up to rotation (the
target may be photographed at any roll); its canonical form is the smallest
of its n rotations.  Only aperiodic words (n distinct rotations) of even
weight between 2 and n − 2 are used: even parity makes any two codes differ
in at least two sectors in every relative rotation, so a single misread
sector can never turn one valid code into another — it fails the check and
the target is dropped, never guessed.

The decoder samples the ring along ellipses derived from the dot's fitted
ellipse (affine approximation of the perspective), reads each sector
against the target's own two-class threshold and drops anything that fails
one of its checks.
"""
import math

import cv2
import numpy as np


#: ring geometry in units of the dot radius (used by the renderer too)
RING_INNER = 2.0
RING_OUTER = 3.0
SURROUND = 3.6

KINDS = {"ring12": 12, "ring14": 14}


def rotations(word, n):
    mask = (1 << n) - 1
    return [((word >> k) | (word << (n - k))) & mask for k in range(n)]


def canonical(word, n):
    """Rotation-invariant form: the smallest rotation of the n-bit word."""
    return min(rotations(word, n))


_TABLES = {}


def code_table(n):
    """Sorted canonical codes of the n-sector family; id = index + 1."""
    if n not in _TABLES:
        out = []
        for w in range(1 << n):
            wt = bin(w).count("1")
            if wt % 2 or wt < 2 or wt > n - 2:
                continue
            rots = rotations(w, n)
            if w != min(rots) or len(set(rots)) != n:
                continue
            out.append(w)
        _TABLES[n] = out
    return _TABLES[n]


def code_of_id(n, ident):
    table = code_table(n)
    if not 1 <= ident <= len(table):
        raise ValueError("ring%d ids run from 1 to %d, not %s" % (n, len(table), ident))
    return table[ident - 1]


def id_of_code(n, word):
    """Id of a word read in any rotation, or None when not in the table."""
    c = canonical(word, n)
    table = code_table(n)
    i = int(np.searchsorted(table, c))
    return i + 1 if i < len(table) and table[i] == c else None


# ------------------------------------------------------------------- sheet generator

def _sector_path(cx, cy, r1, r2, a0, a1):
    """SVG path of an annular sector (angles counter-clockwise, y down on paper
    so they are negated)."""
    p = []
    for r, a in ((r2, a0), (r2, a1), (r1, a1), (r1, a0)):
        p.append((cx + r * math.cos(a), cy - r * math.sin(a)))
    large = 1 if (a1 - a0) > math.pi else 0
    return ("M %.4f %.4f A %.4f %.4f 0 %d 0 %.4f %.4f L %.4f %.4f "
            "A %.4f %.4f 0 %d 1 %.4f %.4f Z"
            % (p[0][0], p[0][1], r2, r2, large, p[1][0], p[1][1], p[2][0], p[2][1],
               r1, r1, large, p[3][0], p[3][1]))


def target_svg_elements(cx, cy, kind, ident, dot_diameter_mm, label=True, ink="#000",
                        paper="#fff"):
    """SVG elements of one target centred at (cx, cy) mm: a dark surround disc,
    a bright dot and bright code sectors (for retro film: cut or print the
    bright parts)."""
    n = KINDS[kind]
    word = code_of_id(n, ident)
    r = dot_diameter_mm / 2.0
    el = ['<circle cx="%.4f" cy="%.4f" r="%.4f" fill="%s"/>' % (cx, cy, SURROUND * r, ink),
          '<circle cx="%.4f" cy="%.4f" r="%.4f" fill="%s"/>' % (cx, cy, r, paper)]
    step = 2 * math.pi / n
    for k in range(n):
        if (word >> k) & 1:
            el.append('<path d="%s" fill="%s"/>'
                      % (_sector_path(cx, cy, RING_INNER * r, RING_OUTER * r, k * step,
                                      (k + 1) * step), paper))
    if label:
        size = _label_mm(dot_diameter_mm)[0]
        el.append('<text x="%.3f" y="%.3f" font-family="sans-serif" font-size="%.2f" '
                  'fill="#000">%s %d</text>'
                  % (cx + SURROUND * r + 1.0, cy + 0.35 * size, size, kind, ident))
    return el


def _label_mm(dot_diameter_mm):
    """Font size and the width kept for a label such as 'ring14 576'."""
    size = max(2.5, 0.3 * dot_diameter_mm)
    return size, 10 * 0.5 * size + 1.5


def _cells(dot_diameter_mm, page_mm, margin_mm):
    size, label_w = _label_mm(dot_diameter_mm)
    cell_w = SURROUND * dot_diameter_mm + label_w
    cell_h = SURROUND * dot_diameter_mm + 4.0
    ncol = int((page_mm[0] - 2 * margin_mm) // cell_w)
    nrow = int((page_mm[1] - 2 * margin_mm - 6.0) // cell_h)      # 6 mm for the footer
    return cell_w, cell_h, max(ncol, 0), max(nrow, 0)


def sheet_capacity(dot_diameter_mm, page_mm=(210.0, 297.0), margin_mm=10.0):
    """How many targets of that dot diameter fit on one page."""
    _, _, ncol, nrow = _cells(dot_diameter_mm, page_mm, margin_mm)
    return ncol * nrow


def sheet_svg(path, kind, ids, dot_diameter_mm=10.0, page_mm=(210.0, 297.0), margin_mm=10.0):
    """Write a printable true-size SVG sheet (page in mm, viewBox in mm) of
    ring-coded targets with the id printed beside each.  Returns the number
    of targets placed; raises ValueError when they do not fit."""
    cell_w, cell_h, ncol, nrow = _cells(dot_diameter_mm, page_mm, margin_mm)
    ids = list(ids)
    if len(ids) > ncol * nrow:
        raise ValueError("%d targets of %.1f mm do not fit on one %gx%g mm page (max %d)"
                         % (len(ids), dot_diameter_mm, page_mm[0], page_mm[1], ncol * nrow))
    body = []
    for k, ident in enumerate(ids):
        cx = margin_mm + (k % ncol) * cell_w + SURROUND * dot_diameter_mm / 2
        cy = margin_mm + (k // ncol) * cell_h + SURROUND * dot_diameter_mm / 2 + 2.0
        body += target_svg_elements(cx, cy, kind, ident, dot_diameter_mm)
    svg = ('<?xml version="1.0" encoding="UTF-8"?>\n'
           '<svg xmlns="http://www.w3.org/2000/svg" width="%gmm" height="%gmm" '
           'viewBox="0 0 %g %g">\n<rect width="100%%" height="100%%" fill="#fff"/>\n%s\n'
           '<text x="%g" y="%g" font-family="sans-serif" font-size="3">rockphoto %s targets, '
           'dot diameter %.2f mm — print at 100 %% (no scaling)</text>\n</svg>\n'
           % (page_mm[0], page_mm[1], page_mm[0], page_mm[1], "\n".join(body), margin_mm,
              page_mm[1] - 4, kind, dot_diameter_mm))
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(svg)
    return len(ids)


# ----------------------------------------------------------------------------- decoder

SAMPLES_PER_SECTOR = 8
#: scales of the dot's ellipse at which the ring is read
SCALES = (1.0, 0.92, 1.1)
#: least length (px) of one sector along the ring's middle on the short side
#: of the ellipse: shorter sectors blur into each other and a ring of one
#: family can then read as a valid word of the other
MIN_SECTOR_PX = 4.0


def _sample_ring(img, col, row, a, b, theta, radii, m):
    """Bilinear samples (k, len(radii), m) around each target along ellipses
    scaled from the dot's ellipse (semi-axes a, b, direction theta)."""
    phi = np.arange(m) * 2 * np.pi / m
    cp, sp = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta)[:, None, None], np.sin(theta)[:, None, None]
    rad = np.asarray(radii, float)[None, :, None]
    u = rad * a[:, None, None] * cp[None, None, :]
    # minus: counter-clockwise on the target (seen from the front) is
    # clockwise in (col, row) with rows downward
    v = -rad * b[:, None, None] * sp[None, None, :]
    mx = (col[:, None, None] + u * ct - v * st).astype(np.float32)
    my = (row[:, None, None] + u * st + v * ct).astype(np.float32)
    shp = mx.shape
    out = cv2.remap(img, mx.reshape(shp[0], -1), my.reshape(shp[0], -1), cv2.INTER_LINEAR,
                    borderMode=cv2.BORDER_CONSTANT, borderValue=float("nan"))
    return out.reshape(shp)


def decode(image, targets, kinds=("ring12", "ring14"), min_margin=0.2):
    """Read ring codes around detected dots.

    ``image`` grey (bright-target polarity: pass the negated image for dark
    targets); ``targets`` a :class:`detection.TargetSet`.  Returns a list of
    (index into targets, kind, id, word) for the targets that pass every
    check; a dot whose ring fails any check is not in the list.

    The ring is sampled along ellipses scaled from the dot's fitted ellipse
    (centre and axes of the edge fit where available), at five radii across
    the code ring; each angular sample takes the brightest of them (robust
    to the ring's radial placement under tilt and blur).  The sector
    threshold is the two-class (Otsu) split of the sector means of this
    target's own ring, so a thin, blurred, tilted ring is read at its own
    contrast.

    Checks: the sectors are long enough to be resolved (``MIN_SECTOR_PX``
    on the short side of the ellipse); the ring lies inside the photo; the dark gap and surround are
    dark; the on and off sectors are separated by at least a third of the
    dot's contrast; every sector's central samples lie clearly
    (``min_margin`` × separation) on one side of the threshold; every on/off
    transition sits on a sector boundary of the family; the word is in the
    family's table (even parity, aperiodic); exactly one family gives a
    valid id, and every scale at which the ring reads gives the same id.
    """
    img = np.asarray(image, np.float32)
    if len(targets) == 0:
        return []
    ce, re = targets.col_ellipse, targets.row_ellipse
    fit = np.isfinite(ce) & np.isfinite(re)
    col = np.where(fit, ce, targets.col)
    row = np.where(fit, re, targets.row)
    a, b = targets.diameter / 2, targets.minor / 2
    theta = targets.angle
    dot = targets.background + targets.amplitude     # level of the dot
    results = {}
    rmid = 0.5 * (RING_INNER + RING_OUTER)
    wr = RING_OUTER - RING_INNER
    radii = (1.5,) + tuple(rmid + f * wr for f in (-0.3, -0.15, 0.0, 0.15, 0.3)) + (
        0.5 * (RING_OUTER + SURROUND),)
    for kind in kinds:
        n = KINDS[kind]
        m = n * SAMPLES_PER_SECTOR
        # the dot's half-level ellipse of a small blurred dot is a little
        # small or large for the ring: the ring is also read at scales
        # 0.92 and 1.1; a reading counts when it is at the dot's own scale or
        # confirmed at a second scale, and all valid readings must agree
        reads = {}
        resolved = 2 * np.pi * rmid * b / n >= MIN_SECTOR_PX
        for si, scale in enumerate(SCALES):
            s = _sample_ring(img, col, row, scale * a, scale * b, theta, radii, m)
            for i in np.nonzero(resolved)[0]:
                w = _read_one(s[i], dot[i], n, min_margin)
                ident = id_of_code(n, w) if w is not None else None
                if ident is not None:
                    reads.setdefault(i, []).append((si, ident, canonical(w, n)))
        for i, got in reads.items():
            if got[0][0] == 0 or len(got) >= 2:
                results.setdefault(i, []).append((kind, {g[1:] for g in got}))
    out = []
    for i, found in sorted(results.items()):
        if len(found) != 1:
            continue                        # two families give valid ids: drop
        kind, got = found[0]
        if len(got) != 1:
            continue                        # the scales disagree: drop
        ident, word = next(iter(got))
        out.append((i, kind, ident, word))
    return out


def _otsu(values):
    """Threshold of the best two-class split of a few values (None if the
    values do not split into two non-empty classes)."""
    v = np.sort(values)
    best, thr = -1.0, None
    for j in range(1, len(v)):
        w0, w1 = j, len(v) - j
        d = v[j:].mean() - v[:j].mean()
        between = w0 * w1 * d * d
        if between > best:
            best, thr = between, 0.5 * (v[j - 1] + v[j])
    return thr


def _read_one(s, dot_level, n, min_margin, max_boundary_dev=1.5):
    if not np.all(np.isfinite(s)):
        return None
    gap, ring, outer = s[0], s[1:-1], s[-1]
    dark = float(np.median(np.concatenate([gap, outer])))
    contrast = dot_level - dark
    if contrast <= 0:
        return None
    # the gap and the surround must be dark (the surround's outer samples
    # may catch the blur of the ring's outer edge under strong tilt)
    if np.max(gap) > dark + 0.35 * contrast:
        return None
    if np.max(outer) > dark + 0.6 * contrast or np.percentile(outer, 90) > dark + 0.35 * contrast:
        return None
    prof = ring.max(axis=0)                 # brightest across the ring, per angle
    k = SAMPLES_PER_SECTOR
    best = None
    for phase in range(k):
        r = np.roll(prof, -phase).reshape(n, k)[:, 2:k - 2]          # central samples
        sec = r.mean(1)
        thr = _otsu(sec)
        if thr is None:
            continue
        on = sec > thr
        if on.all() or not on.any():
            continue
        sep = float(sec[on].mean() - sec[~on].mean())
        if sep < contrast / 3.0:
            continue
        lo, hi = r.min(1), r.max(1)
        ok_on = lo > thr + min_margin * sep
        ok_off = hi < thr - min_margin * sep
        if np.all(np.where(on, ok_on, ok_off)):
            margin = float(np.min(np.where(on, lo - thr, thr - hi))) / sep
            if best is None or margin > best[0]:
                best = (margin, on, thr)
    if best is None:
        return None
    _, on, thr = best
    # every on/off transition of the ring profile must sit on a sector
    # boundary of this family (the same sub-sample offset modulo the
    # sector): a ring of the other family, or no ring at all, fails here
    mid = prof - thr
    nxt = np.roll(mid, -1)
    j = np.nonzero(np.sign(mid) != np.sign(nxt))[0]
    if len(j) < 2:
        return None
    x = j + mid[j] / (mid[j] - nxt[j]) + 0.5          # boundary position, samples
    phi = 2 * np.pi * x / (n * k)                      # boundary angle on the target

    def grid_dev(nn):
        """Largest deviation (in samples of k per sector of nn) of the
        boundaries from a grid of nn equal sectors."""
        ang = nn * phi
        mean = np.angle(np.mean(np.exp(1j * ang)))
        return float(np.max(np.abs(np.angle(np.exp(1j * (ang - mean)))))) * k / (2 * np.pi)
    dev = grid_dev(n)
    if dev > max_boundary_dev:
        return None
    # the other families' grids must fit the boundaries clearly worse: with
    # few transitions a ring of 14 sectors can pass as one of 12 (the same
    # bit pattern), and such a target is dropped, never guessed
    for nn in KINDS.values():
        if nn != n and grid_dev(nn) < dev + 1.0:
            return None
    word = int(sum(1 << j for j in range(n) if on[j]))
    return word
