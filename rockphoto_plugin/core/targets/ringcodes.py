"""Ring-coded circular targets of the Schneider type (n = 12 or 14 sectors).

Geometry, in units of the centre dot's radius R: the dot (ρ ≤ 1), a dark
gap, the code ring RING_INNER < ρ ≤ RING_OUTER divided into n equal
sectors (bright = 1, sector k counter-clockwise from k·360°/n as seen on
the print), a dark surround: a disc to SURROUND for our families, a square
of half-side SQUARE_HALF for ``mmvii14``.

Families (:data:`KINDS`) and their code tables; a code is the set of n-bit
words equal up to rotation (the target may be photographed at any roll),
its canonical form the smallest of its n rotations:

* ``ring12``, ``ring14`` (our numbering): aperiodic words (n distinct
  rotations) of even weight between 2 and n − 2, id = rank + 1 among the
  canonical forms.
* ``mmvii14``: the 14-bit circular code table of MicMac MMVII (CERN type,
  ``14bit_lookup.txt``), which is the coding rule of the expired patent
  DE19733466A1: words of even weight with at least one pair of
  diametrically opposite sectors both bright, all-bright excluded; id =
  rank + 1 among the canonical forms (516 codes).  It includes 18
  rotation-symmetric words: their roll is ambiguous, their id is not.
  Bit k lies counter-clockwise from 3 o'clock on the printed target, as
  MMVII's generator draws it (its ``AntiClockWiseBit = false`` counts angles
  in image rows-down axes); the geometry is ours (dot R, ring 2R–3R), the
  surround MMVII's black square of side 8R.

Even parity makes any two codes differ in at least two sectors in every
relative rotation, so a single misread sector can never turn one valid
code into another — it fails the check and the target is dropped, never
guessed.

The decoder samples the ring along ellipses derived from the dot's fitted
ellipse (affine approximation of the perspective), reads each sector
against the target's own two-class threshold and drops anything that fails
one of its checks.
"""
import math

import cv2
import numpy as np
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


#: ring geometry in units of the dot radius (used by the renderer too)
RING_INNER = 2.0
RING_OUTER = 3.0
SURROUND = 3.6
#: half-side of the black square of an MMVII target (its image spans ±4R)
SQUARE_HALF = 4.0

#: code families and their number of sectors
KINDS = {"ring12": 12, "ring14": 14, "mmvii14": 14}


def family(kind):
    """Family name of ``kind`` ("ring12", …; an int n stands for "ring<n>")."""
    name = "ring%d" % kind if isinstance(kind, (int, np.integer)) else kind
    if name not in KINDS:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown ring code family '{kind}' ({value})"),
                                 kind=kind, value=", ".join(KINDS)))
    return name


def square_surround(kind):
    """True when the family's dark surround is a square (MMVII's design)."""
    return family(kind) == "mmvii14"


def outer_radius(kind):
    """Largest radius of the printed target, in dot radii."""
    return SQUARE_HALF * math.sqrt(2.0) if square_surround(kind) else SURROUND


def rotations(word, n):
    mask = (1 << n) - 1
    return [((word >> k) | (word << (n - k))) & mask for k in range(n)]


def canonical(word, n):
    """Rotation-invariant form: the smallest rotation of the n-bit word."""
    return min(rotations(word, n))


def _in_family(name, w, n):
    """The family's rule for a canonical n-bit word w."""
    wt = bin(w).count("1")
    if wt % 2:
        return False
    if name == "mmvii14":
        half = n // 2
        return w != (1 << n) - 1 and (w & (w >> half) & ((1 << half) - 1)) != 0
    return 2 <= wt <= n - 2 and len(set(rotations(w, n))) == n


_TABLES = {}


def code_table(kind):
    """Sorted canonical codes of the family; id = index + 1."""
    name = family(kind)
    if name not in _TABLES:
        n = KINDS[name]
        _TABLES[name] = [w for w in range(1 << n)
                         if w == canonical(w, n) and _in_family(name, w, n)]
    return _TABLES[name]


def code_of_id(kind, ident):
    table = code_table(kind)
    if not 1 <= ident <= len(table):
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{value} ids run from 1 to {n}, not {ident}"),
                                 value=family(kind), n=len(table), ident=ident))
    return table[ident - 1]


_IDS = {}


def id_of_code(kind, word):
    """Id of a word read in any rotation, or None when not in the table."""
    name = family(kind)
    if name not in _IDS:
        _IDS[name] = {w: i + 1 for i, w in enumerate(code_table(name))}
    return _IDS[name].get(canonical(word, KINDS[name]))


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
    """SVG elements of one target centred at (cx, cy) mm: a dark surround
    (disc, or MMVII's square with its 3-digit name split between the top-left
    and, turned 180°, the bottom-right corner), a bright dot and bright code
    sectors (for retro film: cut or print the bright parts)."""
    n = KINDS[family(kind)]
    word = code_of_id(kind, ident)
    r = dot_diameter_mm / 2.0
    if square_surround(kind):
        h = SQUARE_HALF * r
        el = ['<rect x="%.4f" y="%.4f" width="%.4f" height="%.4f" fill="%s"/>'
              % (cx - h, cy - h, 2 * h, 2 * h, ink)]
        name = "%03d" % ident
        corner, size = (SQUARE_HALF - 0.1) * r, 1.2 * r
        for part, rot in ((name[:2], ""), (name[2:], ' transform="rotate(180 %.4f %.4f)"'
                                          % (cx, cy))):
            el.append('<text x="%.4f" y="%.4f" font-family="sans-serif" font-size="%.3f" '
                      'fill="%s"%s>%s</text>' % (cx - corner, cy - corner + 0.75 * size, size,
                                                 paper, rot, part))
    else:
        el = ['<circle cx="%.4f" cy="%.4f" r="%.4f" fill="%s"/>' % (cx, cy, SURROUND * r, ink)]
    el.append('<circle cx="%.4f" cy="%.4f" r="%.4f" fill="%s"/>' % (cx, cy, r, paper))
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
                  % (cx + _half_width(kind) * r + 1.0, cy + 0.35 * size, size, kind, ident))
    return el


def _half_width(kind):
    """Half the printed target's width, in dot radii."""
    return SQUARE_HALF if square_surround(kind) else SURROUND


def _label_mm(dot_diameter_mm):
    """Font size and the width kept for a label such as 'mmvii14 516'."""
    size = max(2.5, 0.3 * dot_diameter_mm)
    return size, 11 * 0.5 * size + 1.5


def _cells(dot_diameter_mm, page_mm, margin_mm, kind="ring12"):
    size, label_w = _label_mm(dot_diameter_mm)
    cell_w = _half_width(kind) * dot_diameter_mm + label_w
    cell_h = _half_width(kind) * dot_diameter_mm + 4.0
    ncol = int((page_mm[0] - 2 * margin_mm) // cell_w)
    nrow = int((page_mm[1] - 2 * margin_mm - 6.0) // cell_h)      # 6 mm for the footer
    return cell_w, cell_h, max(ncol, 0), max(nrow, 0)


def sheet_capacity(dot_diameter_mm, page_mm=(210.0, 297.0), margin_mm=10.0, kind="ring12"):
    """How many targets of that dot diameter fit on one page."""
    _, _, ncol, nrow = _cells(dot_diameter_mm, page_mm, margin_mm, kind)
    return ncol * nrow


def sheet_svg(path, kind, ids, dot_diameter_mm=10.0, page_mm=(210.0, 297.0), margin_mm=10.0):
    """Write a printable true-size SVG sheet (page in mm, viewBox in mm) of
    ring-coded targets with the id printed beside each.  Returns the number
    of targets placed; raises ValueError when they do not fit."""
    cell_w, cell_h, ncol, nrow = _cells(dot_diameter_mm, page_mm, margin_mm, kind)
    ids = list(ids)
    if len(ids) > ncol * nrow:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{n} targets of {dot_diameter_mm:.1f} mm do not fit on one "
                                 "{page_mm:g}x{page_mm2:g} mm page (max {n2})"),
                                 n=len(ids), dot_diameter_mm=dot_diameter_mm,
                                 page_mm=page_mm[0], page_mm2=page_mm[1], n2=int(ncol * nrow)))
    body = []
    for k, ident in enumerate(ids):
        half = _half_width(kind) * dot_diameter_mm / 2
        cx = margin_mm + (k % ncol) * cell_w + half
        cy = margin_mm + (k // ncol) * cell_h + half + 2.0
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


def decode(image, targets, kinds=("ring12", "ring14"), min_margin=0.2, batched=True):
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

    ``batched``: all rings of a scale read at once (:func:`_read_batch`);
    False reads them one by one (:func:`_read_one`, the reference): the
    same words, bit for bit.
    """
    sectors = [KINDS[family(k)] for k in kinds]
    if len(set(sectors)) != len(sectors):
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "families with the same ring ({value}) cannot be read together: "
                                 "their tables share codes"),
                                 value=", ".join(kinds)))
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
        idx = np.flatnonzero(2 * np.pi * rmid * b / n >= MIN_SECTOR_PX)     # resolved
        for si, scale in enumerate(SCALES if len(idx) else ()):
            s = _sample_ring(img, col[idx], row[idx], scale * a[idx], scale * b[idx],
                             theta[idx], radii, m)
            if batched:
                words = _read_batch(s, dot[idx], n, min_margin)
            else:
                words = [_read_one(s[q], dot[i], n, min_margin) for q, i in enumerate(idx)]
            for i, w in zip(idx.tolist(), words):
                ident = id_of_code(kind, w) if w is not None else None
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


def ring_bearing(image, targets):
    """Mask of the dots that carry a code ring, decodable or not: the gap
    (1.5R) dark, some of the ring (2R–3R) bright, the surround (3.3R) dark,
    all against the dot's own contrast.  ``image`` as for :func:`decode`."""
    img = np.asarray(image, np.float32)
    n = len(targets)
    if n == 0:
        return np.zeros(0, bool)
    fit = np.isfinite(targets.col_ellipse) & np.isfinite(targets.row_ellipse)
    col = np.where(fit, targets.col_ellipse, targets.col)
    row = np.where(fit, targets.row_ellipse, targets.row)
    radii = (1.5, 2.25, 2.5, 2.75, 0.5 * (RING_OUTER + SURROUND))
    s = _sample_ring(img, col, row, targets.diameter / 2, targets.minor / 2, targets.angle,
                     radii, 96)
    gap, ring, outer = s[:, 0], s[:, 1:-1].max(1), s[:, -1]
    with np.errstate(invalid="ignore"):
        dark = np.median(np.concatenate([gap, outer], 1), 1)
        contrast = targets.background + targets.amplitude - dark
        return ((contrast > 0) & (gap.max(1) < dark + 0.35 * contrast)
                & (ring.max(1) > dark + 0.5 * contrast)
                & (np.percentile(outer, 90, axis=1) < dark + 0.35 * contrast))


def within_target(targets, host, radius, inner=0.0):
    """Mask of the other dots whose centre lies between ``inner`` and
    ``radius`` dot radii from dot ``host``'s centre (in the metric of its
    imaged ellipse): parts of that target, not targets."""
    fit = np.isfinite(targets.col_ellipse) & np.isfinite(targets.row_ellipse)
    col = np.where(fit, targets.col_ellipse, targets.col)
    row = np.where(fit, targets.row_ellipse, targets.row)
    dc, dr = col - col[host], row - row[host]
    ct, st = math.cos(targets.angle[host]), math.sin(targets.angle[host])
    u = (dc * ct + dr * st) / (targets.diameter[host] / 2)
    v = (-dc * st + dr * ct) / (targets.minor[host] / 2)
    rho = np.hypot(u, v)
    out = (rho > inner) & (rho < radius)
    out[host] = False
    return out


#: a code-ring sector's place and shape (:func:`ring_sectors`), measured on
#: rendered unread rings (ring14/mmvii14 read as ring12, shadowed ring12: 265
#: pieces, centres at 2.31-2.65 R, radial widths 0.96-1.37 R, none round) and
#: dense fields of plain dots (round: axis ratio within 3 %, fill >= 0.957)
SECTOR_RHO = (2.2, 2.8)
SECTOR_WIDTH = (0.85, 1.5)
SECTOR_MIN_ELONGATION = 1.08
SECTOR_MAX_FILL = 0.95


def ring_sectors(targets, hosts):
    """Mask of the dots that have the place and shape of a sector (or a run
    of sectors) of the code ring of one of ``hosts`` (indices), measured in
    the frame where that host's imaged ellipse is a circle of radius 1 (the
    affine image of the target's plane): the centre on the ring's radius
    (:data:`SECTOR_RHO`), the width across the ring that of the ring itself
    (a bar of width w has a moment-ellipse width of 1.155 w:
    :data:`SECTOR_WIDTH`), and not round -- elongated along the ring or cut
    across it (axis ratio beyond :data:`SECTOR_MIN_ELONGATION`) or with a
    sector's corners (fill below :data:`SECTOR_MAX_FILL`); a plain round dot
    lying there is a target.  All hosts at once (arrays hosts × dots)."""
    n = len(targets)
    hosts = np.asarray(hosts, int).reshape(-1)
    step = max(1, 2_000_000 // max(n, 1))          # (hosts × dots arrays of bounded size)
    if len(hosts) > step:
        out = np.zeros(n, bool)
        for k in range(0, len(hosts), step):
            out |= ring_sectors(targets, hosts[k:k + step])
        return out
    if not len(hosts) or n < 2:
        return np.zeros(n, bool)
    fit = np.isfinite(targets.col_ellipse) & np.isfinite(targets.row_ellipse)
    col = np.where(fit, targets.col_ellipse, targets.col)
    row = np.where(fit, targets.row_ellipse, targets.row)
    # each host's ellipse to the unit circle: rows (ct, st)/A and (-st, ct)/B
    th = targets.angle[hosts]
    ct, st = np.cos(th)[:, None], np.sin(th)[:, None]
    ia = 2.0 / targets.diameter[hosts][:, None]
    ib = 2.0 / targets.minor[hosts][:, None]
    dc, dr = col[None, :] - col[hosts, None], row[None, :] - row[hosts, None]
    u, v = (dc * ct + dr * st) * ia, (-dc * st + dr * ct) * ib          # (hosts, dots)
    rho = np.hypot(u, v)
    near = (rho >= SECTOR_RHO[0]) & (rho <= SECTOR_RHO[1])
    near[np.arange(len(hosts)), hosts] = False
    h, j = np.nonzero(near)
    out = np.zeros(n, bool)
    if not len(j):
        return out
    gu, gv = u[h, j] / rho[h, j], v[h, j] / rho[h, j]                   # across the ring
    # the dot's moment-ellipse axes (semi-axes a, b at angle t) in the host's frame
    a, b, t = targets.diameter[j] / 2, targets.minor[j] / 2, targets.angle[j]
    c1, s1 = np.cos(t), np.sin(t)
    cth, sth, ia, ib = ct[h, 0], st[h, 0], ia[h, 0], ib[h, 0]
    e1u, e1v = a * (c1 * cth + s1 * sth) * ia, a * (-c1 * sth + s1 * cth) * ib
    e2u, e2v = b * (-s1 * cth + c1 * sth) * ia, b * (s1 * sth + c1 * cth) * ib
    across = np.hypot(e1u * gu + e1v * gv, e2u * gu + e2v * gv)
    along = np.hypot(-e1u * gv + e1v * gu, -e2u * gv + e2v * gu)
    ratio = along / np.maximum(across, 1e-12)
    width = 2 * across / (RING_OUTER - RING_INNER)
    sector = ((width >= SECTOR_WIDTH[0]) & (width <= SECTOR_WIDTH[1])
              & ((ratio > SECTOR_MIN_ELONGATION) | (ratio < 1 / SECTOR_MIN_ELONGATION)
                 | (targets.fill[j] < SECTOR_MAX_FILL)))
    out[j[sector]] = True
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
    return _ring_word(prof, on, thr, n, max_boundary_dev)


def _ring_word(prof, on, thr, n, max_boundary_dev):
    """The reader's last checks on the ring profile ``prof`` cut at ``thr``
    (``on``: the sectors read bright) and the word read, or None."""
    k = SAMPLES_PER_SECTOR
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

    def grid(nn):
        """Largest deviation (in samples of k per sector of nn) of the
        boundaries from the best grid of nn equal sectors, and the word read
        on that grid."""
        ang = nn * phi
        mean = np.angle(np.mean(np.exp(1j * ang)))
        dev = float(np.max(np.abs(np.angle(np.exp(1j * (ang - mean)))))) * k / (2 * np.pi)
        centre = (mean + 2 * np.pi * (np.arange(nn) + 0.5)) / nn      # sector centres
        j = np.round(centre * n * k / (2 * np.pi) - 0.5).astype(int) % (n * k)
        return dev, _bits_word(mid[j[:nn]] > 0)
    dev = grid(n)[0]
    if dev > max_boundary_dev:
        return None
    # another family's grid must fit the boundaries clearly worse, or read
    # no valid code of that family: with few transitions a ring of 14
    # sectors can pass as one of 12 (the same bit pattern), and such a
    # target is dropped, never guessed
    for nn in set(KINDS.values()) - {n}:
        dev_other, other = grid(nn)
        if dev_other < dev + 1.0 and any(id_of_code(f, other) for f, m in KINDS.items()
                                         if m == nn):
            return None
    return _bits_word(on[:n])


def _bits_word(bits):
    """The word whose bit k is ``bits[k]``."""
    return sum(1 << b for b in np.flatnonzero(bits).tolist())


def _sum_f32(a, length=None):
    """Sums of ``a[..., :length]`` (float32) in numpy's own order of
    additions for float32 (its pairwise summation: sequential below 8
    terms, else eight partial sums, then the rest one by one), so that
    ``_sum_f32(a, L) / L`` is, bit for bit, ``a[:L].mean()`` of each row;
    ``length`` (per row, at most 15; default all) may differ from row to row."""
    n = a.shape[-1]
    if n > 15:
        raise ValueError(Message(QT_TRANSLATE_NOOP("EngineMessages", "at most 15 terms")))
    L = np.full(a.shape[:-1], n) if length is None else np.asarray(length)
    zero = np.float32(0.0)
    terms = [a[..., i] if length is None else np.where(i < L, a[..., i], zero)
             for i in range(n)]
    seq = np.zeros(a.shape[:-1], np.float32)
    for t in terms[:min(n, 7)]:
        seq = seq + t
    if n < 8:
        return seq
    blk = (((terms[0] + terms[1]) + (terms[2] + terms[3]))
           + ((terms[4] + terms[5]) + (terms[6] + terms[7])))
    for t in terms[8:]:
        blk = blk + t
    return np.where(L < 8, seq, blk)


def _mean_f32(a, length=None):
    """numpy's float32 mean of ``a[..., :length]`` (see :func:`_sum_f32`)."""
    L = a.shape[-1] if length is None else np.maximum(length, 1)
    return (_sum_f32(a, length) / np.asarray(L, np.float32)).astype(np.float32)


def _phase_index(n, k):
    """Indices into a ring profile of ``n * k`` samples: for each phase p
    the central samples 2 … k−3 of each sector (the reader's sectors start
    p samples later)."""
    base = np.arange(n)[:, None] * k + np.arange(2, k - 2)[None, :]
    return (base[None] + np.arange(k)[:, None, None]) % (n * k)           # (k, n, k−4)


def _read_batch(S, dot_level, n, min_margin, max_boundary_dev=1.5):
    """:func:`_read_one` for a stack of samples S (K, radii, m), bit for bit:
    the words read (K,) as Python ints, None where a check fails.  Every
    step of the scalar reader is taken for all targets and phases at once,
    in the same float32/float64 arithmetic (numpy's order of additions for
    its means, float64 thresholds rounded to float32 where the scalar reader
    compares them with float32 arrays)."""
    K = len(S)
    out = [None] * K
    if K == 0:
        return out
    k = SAMPLES_PER_SECTOR
    S = np.asarray(S, np.float32)
    fin = np.isfinite(S).all(axis=(1, 2))
    with np.errstate(invalid="ignore"):
        gap, ring, outer = S[:, 0], S[:, 1:-1], S[:, -1]
        dark = np.median(np.concatenate([gap, outer], 1), axis=1).astype(np.float64)
        contrast = dot_level - dark
        ok = fin & (contrast > 0)
        ok &= ~(gap.max(1) > dark + 0.35 * contrast)
        ok &= ~((outer.max(1) > dark + 0.6 * contrast)
                | (np.percentile(outer, 90, axis=1) > dark + 0.35 * contrast))
    live = np.flatnonzero(ok)
    if not len(live):
        return out
    prof = ring[live].max(axis=1)                                # (K', m)
    contrast = contrast[live]
    R = prof[:, _phase_index(n, k)]                              # (K', k, n, k−4)
    sec = _mean_f32(R)                                           # (K', k, n)
    # Otsu's two-class split of each phase's sector means (_otsu)
    v = np.sort(sec, axis=-1)
    between = np.empty(v.shape[:-1] + (n - 1,))
    for j in range(1, n):
        w0, w1 = j, n - j
        hi_ = _mean_f32(v[..., j:])
        lo_ = _mean_f32(v[..., :j])
        d = (hi_ - lo_).astype(np.float64)
        between[..., j - 1] = float(w0 * w1) * d * d
    jb = np.argmax(between, axis=-1) + 1                         # first best split
    vj = np.take_along_axis(v, jb[..., None], -1)[..., 0]
    vj1 = np.take_along_axis(v, (jb - 1)[..., None], -1)[..., 0]
    thr = 0.5 * (vj1 + vj).astype(np.float64)                    # float64, as _otsu's
    thr32 = thr.astype(np.float32)
    on = sec > thr32[..., None]
    n_on = on.sum(-1)
    valid = (n_on > 0) & (n_on < n)
    # means of the on and off sectors in sector order
    order_on = np.argsort(~on, axis=-1, kind="stable")
    order_off = np.argsort(on, axis=-1, kind="stable")
    m_on = _mean_f32(np.take_along_axis(sec, order_on, -1), n_on)
    m_off = _mean_f32(np.take_along_axis(sec, order_off, -1), n - n_on)
    sep = (m_on - m_off).astype(np.float64)
    valid &= ~(sep < contrast[:, None] / 3.0)
    lo, hi = R.min(-1), R.max(-1)                                # (K', k, n)
    up = (thr + min_margin * sep).astype(np.float32)
    down = (thr - min_margin * sep).astype(np.float32)
    good = np.where(on, lo > up[..., None], hi < down[..., None]).all(-1)
    valid &= good
    with np.errstate(invalid="ignore", divide="ignore"):
        marg = np.where(on, lo - thr32[..., None], thr32[..., None] - hi).min(-1)
        marg = marg.astype(np.float64) / sep
    marg = np.where(valid, marg, -np.inf)
    best = np.argmax(marg, axis=1)                               # first best phase
    has = valid.any(1)
    rows = np.arange(len(live))
    on_b = on[rows, best]
    thr_b = thr[rows, best]
    for q in np.flatnonzero(has):
        out[live[q]] = _ring_word(prof[q], on_b[q], thr_b[q], n, max_boundary_dev)
    return out
