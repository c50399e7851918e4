"""Photo renderer: synthetic photos of targets with exactly known centres.

Scenes (a slope face, a tunnel section, a flat panel) carry circular
targets (uncoded dots, ring-coded targets of :mod:`.targets.ringcodes`)
that are flat discs on the surface.  Each photo is rendered through the
engine's camera model — collinearity (eq. 2.3.6) and the lens distortion of
eq. 2.4.8 via :func:`camera_model.correct` — by tracing every pixel (and,
near a target's edges, 16×16 sub-pixel samples) back to the target's plane,
with each sample weighted by its signed distance to the circular edges, so
the coverage of each pixel is known to ~1e-3; the centre of the imaged dot
(its area centroid) is computed from the projected rim, exactly.  Then defocus blur,
vignetting, a flash hot-spot, noise and quantisation are applied.

Ground truth per target: the projection of the 3-D centre (what the bundle
adjustment needs) and the area centroid of the imaged dot (what a perfect
centroid operator, eq. 4.1.1, measures); they differ by the perspective
eccentricity.
"""
import csv
import math
from dataclasses import dataclass, field

import cv2
import numpy as np

from .camera_model import correct
from .collinearity import pixels_of
from .rotation import angles_from_matrix, rotation_matrix
from .targets import ringcodes  # the target design
from .targets.ringcodes import RING_INNER, RING_OUTER, SQUARE_HALF



@dataclass
class Target:
    """A flat circular target: dot radius in metres; ``code`` is the ring's
    bit pattern (bit k = sector k, counter-clockwise from the plane's e1)
    for the ring families (:data:`ringcodes.KINDS`)."""
    name: str
    centre: np.ndarray
    normal: np.ndarray
    radius_m: float
    kind: str = "uncoded"
    code: int = 0
    rotation: float = 0.0          # in-plane rotation of the code ring, rad

    def __post_init__(self):
        self.centre = np.asarray(self.centre, float)
        n = np.asarray(self.normal, float)
        self.normal = n / np.linalg.norm(n)

    @property
    def n_sectors(self):
        return ringcodes.KINDS.get(self.kind, 0)

    @property
    def square(self):
        """The dark surround is a square (MMVII's design), not a disc."""
        return self.n_sectors > 0 and ringcodes.square_surround(self.kind)

    def extent(self):
        """Outer radius of the printed target, in dot radii."""
        return ringcodes.outer_radius(self.kind) if self.n_sectors else 1.0


class Plane:
    """Background surface n·X = d with a procedural albedo."""

    def __init__(self, point, normal, albedo=0.3, texture=0.0, seed=0):
        self.point = np.asarray(point, float)
        n = np.asarray(normal, float)
        self.normal = n / np.linalg.norm(n)
        self.albedo_mean, self.texture = albedo, texture
        rng = np.random.default_rng(seed)
        self.waves = [(rng.normal(size=3) * f, rng.uniform(0, 2 * np.pi), a)
                      for f, a in ((0.7, 0.5), (2.3, 0.3), (6.1, 0.2), (17.0, 0.15))]

    def intersect(self, o, d):
        den = d @ self.normal
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((self.point - o) @ self.normal) / den
        t[~(t > 0)] = np.nan
        return t

    def albedo(self, p):
        a = np.full(p.shape[0], self.albedo_mean)
        if self.texture:
            s = sum(amp * np.sin(p @ k + ph) for k, ph, amp in self.waves)
            a = a * (1.0 + self.texture * s / 1.15)
        return np.clip(a, 0.0, 1.0)


class Cylinder(Plane):
    """Tunnel wall: x² + y² = r² around the Z axis (seen from inside)."""

    def __init__(self, radius, albedo=0.3, texture=0.0, seed=0):
        super().__init__((0, 0, 0), (0, 0, 1), albedo, texture, seed)
        self.radius = radius

    def intersect(self, o, d):
        a = d[:, 0] ** 2 + d[:, 1] ** 2
        b = 2 * (o[0] * d[:, 0] + o[1] * d[:, 1])
        cc = o[0] ** 2 + o[1] ** 2 - self.radius ** 2
        disc = b * b - 4 * a * cc
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (-b + np.sqrt(disc)) / (2 * a)
        t[~(t > 0)] = np.nan
        return t


@dataclass
class Scene:
    surface: Plane
    targets: list = field(default_factory=list)
    bright_albedo: float = 1.0      # target reflectance (retro film: ~1)
    black_albedo: float = 0.05      # ring targets' black surround


def look_at(camera_pos, target, up=(0.0, 1.0, 0.0), roll=0.0):
    """EO (X0, Y0, Z0, ω, φ, κ) of a camera at ``camera_pos`` looking at
    ``target`` (seed rotation convention, eq. 2.2.2)."""
    c = np.asarray(camera_pos, float)
    fwd = np.asarray(target, float) - c
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, up)
    right /= np.linalg.norm(right)
    upc = np.cross(right, fwd)
    m = np.array([right, upc, -fwd])
    cr, sr = math.cos(roll), math.sin(roll)
    m = np.array([[cr, sr, 0], [-sr, cr, 0], [0, 0, 1]]) @ m
    om, ph, ka = angles_from_matrix(m)
    return np.array([c[0], c[1], c[2], float(om), float(ph), float(ka)])


def _plane_basis(n):
    a = np.array([1.0, 0, 0]) if abs(n[0]) < 0.9 else np.array([0, 1.0, 0])
    e1 = np.cross(a, n)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(n, e1)


def pixel_rays(camera, eo, col, row):
    """World directions of the rays through pixels (col, row): eq. 2.4.8
    correction of the measured coordinates, then the inverse of eq. 2.3.6."""
    x, y = camera.pixel_to_image(col, row)
    xc, yc = correct(x, y, camera.params)
    m = rotation_matrix(eo[3], eo[4], eo[5])
    dc = np.stack([xc.ravel(), yc.ravel(), np.full(xc.size, -camera.params[0])], 1)
    return dc @ m            # = (Mᵀ dc)ᵀ


def project_pixels(camera, eo, points):
    """Pixel positions and q3 of object points (n, 3)."""
    return pixels_of(camera, camera.params, points, eo)


def _target_values(t, u, v, step=None):
    """(inside-target, bright, dot) at plane coordinates u, v (dot radii).

    Without ``step``: indicators (0 or 1).  With ``step`` (the change of the radius
    ρ = |(u, v)| from one sample to the next): the fraction of each sample's
    cell inside each circular edge, from its signed distance to the edge
    (ρ − edge)/step -- exact for straight edges, so supersampling errs by
    O(1/ss²) instead of O(1/ss).  The code ring's sector edges stay sampled."""
    rho = np.sqrt(u * u + v * v)

    def within(edge, r=rho):
        if step is None:
            return (r <= edge).astype(float)
        return np.clip(0.5 - (r - edge) / step, 0.0, 1.0)
    if t.square:           # turned with the ring; |Δ max(|u'|,|v'|)| ≤ Δρ, close enough
        cr, sr = math.cos(t.rotation), math.sin(t.rotation)
        inside = within(SQUARE_HALF, np.maximum(np.abs(cr * u + sr * v), np.abs(cr * v - sr * u)))
    else:
        inside = within(t.extent())
    dot = within(1.0)
    if not t.n_sectors:
        return inside, dot, dot
    n = t.n_sectors
    ang = (np.arctan2(v, u) - t.rotation) % (2 * np.pi)
    sector = np.minimum((ang * n / (2 * np.pi)).astype(int), n - 1)
    bits = (t.code >> sector) & 1
    ring = (within(RING_OUTER) - within(RING_INNER)) * bits
    return inside, dot + ring, dot


def _dot_centroid(t, camera, eo, samples=2048):
    """Area centroid (col, row) of the imaged dot: the polygon centroid of its
    rim projected through the camera model (the continuous centroid; the
    centroid of the pixel coverages would be off by ~0.003 px at the
    partially covered edge pixels, whose centres stand for their pieces)."""
    e1, e2 = _plane_basis(t.normal)
    a = 2 * np.pi * np.arange(samples) / samples
    rim = t.centre + t.radius_m * (np.cos(a)[:, None] * e1 + np.sin(a)[:, None] * e2)
    x, y, _ = project_pixels(camera, eo, rim)
    x2, y2 = np.roll(x, -1), np.roll(y, -1)
    cross = x * y2 - x2 * y
    area6 = 3.0 * cross.sum()
    return float(((x + x2) * cross).sum() / area6), float(((y + y2) * cross).sum() / area6)


def _render_target(t, camera, eo, ss):
    """Coverage maps of one target: (r0, c0, cover, bright, dot) or None."""
    e1, e2 = _plane_basis(t.normal)
    cpos = eo[:3]
    if (cpos - t.centre) @ t.normal <= 0:
        return None                                     # seen from behind
    a = np.linspace(0, 2 * np.pi, 73)[:-1]
    rim = t.centre + t.radius_m * t.extent() * (np.cos(a)[:, None] * e1 + np.sin(a)[:, None] * e2)
    col, row, q3 = project_pixels(camera, eo, rim)
    if np.any(q3 >= 0):
        return None
    c0, c1 = int(math.floor(col.min())) - 2, int(math.ceil(col.max())) + 3
    r0, r1 = int(math.floor(row.min())) - 2, int(math.ceil(row.max())) + 3
    if c0 < 0 or r0 < 0 or c1 > camera.width_px or r1 > camera.height_px:
        return None
    def plane_uv(cc, rr):
        d = pixel_rays(camera, eo, cc, rr)
        tt = ((t.centre - cpos) @ t.normal) / (d @ t.normal)
        q = cpos + tt[:, None] * d - t.centre
        return (q @ e1) / t.radius_m, (q @ e2) / t.radius_m

    h, w = r1 - r0, c1 - c0
    # values at pixel corners decide which pixels are uniform
    cg, rg = np.meshgrid(np.arange(c0, c1 + 1) - 0.5, np.arange(r0, r1 + 1) - 0.5)
    u, v = plane_uv(cg.ravel(), rg.ravel())
    ins, bri, dot = (x.reshape(h + 1, w + 1) for x in _target_values(t, u, v))
    code = ins.astype(np.uint8) + 2 * bri + 4 * dot
    mixed = ((code[:-1, :-1] != code[1:, :-1]) | (code[:-1, :-1] != code[:-1, 1:])
             | (code[:-1, :-1] != code[1:, 1:]))
    mixed = cv2.dilate(mixed.astype(np.uint8), np.ones((3, 3), np.uint8)) > 0
    cover = ins[:-1, :-1].astype(np.float64)
    bright = bri[:-1, :-1].astype(np.float64)
    dotc = dot[:-1, :-1].astype(np.float64)
    rr, cc = np.nonzero(mixed)
    if len(rr):
        off = (np.arange(ss) + 0.5) / ss - 0.5
        ou, ov = np.meshgrid(off, off)
        sc = (cc[:, None] + c0 + ou.ravel()[None, :]).ravel()
        sr = (rr[:, None] + r0 + ov.ravel()[None, :]).ravel()
        u, v = plane_uv(sc, sr)
        grid = np.hypot(u, v).reshape(len(rr), ss, ss)
        g0, g1 = np.gradient(grid, axis=(1, 2))
        step = np.hypot(g0, g1).ravel()              # Δρ per sample spacing
        i2, b2, d2 = (x.reshape(len(rr), ss * ss).mean(1)
                      for x in _target_values(t, u, v, step))
        cover[rr, cc], bright[rr, cc], dotc[rr, cc] = i2, b2, d2
    return r0, c0, cover, bright, dotc


def render_photo(scene, camera, eo, *, blur_px=0.6, noise=0.01, vignetting=0.3,
                 hotspot=0.0, hotspot_sigma=0.25, hotspot_centre=(0.5, 0.5),
                 exposure=0.8, bit_depth=8, polarity="bright", supersample=16,
                 bg_step=8, seed=0):
    """Render one photo.  Returns ``(image, truth)``: image uint8/uint16 (or
    float32 for bit_depth=0), truth a list of dicts (name, kind, code, X, Y,
    Z, col_px, row_px, col_area_px, row_area_px, diameter_px, minor_px).

    ``polarity='dark'`` prints the targets black on the surface (a printed
    sheet): target reflectance and surround swap roles.
    ``blur_px``: Gaussian defocus sigma in pixels; ``noise``: sigma of the
    additive noise as a fraction of full scale (plus a shot-noise term);
    ``vignetting``: relative fall-off at the image corners; ``hotspot``:
    relative extra illumination of a Gaussian flash spot.
    """
    rng = np.random.default_rng(seed)
    wpx, hpx = camera.width_px, camera.height_px
    # background at low resolution: surface albedo seen through the camera
    gc = np.arange(0, wpx + bg_step, bg_step, dtype=float)
    gr = np.arange(0, hpx + bg_step, bg_step, dtype=float)
    cg, rg = np.meshgrid(gc, gr)
    d = pixel_rays(camera, eo, cg.ravel(), rg.ravel())
    tt = scene.surface.intersect(eo[:3], d)
    alb = np.zeros(tt.shape)
    ok = np.isfinite(tt)
    alb[ok] = scene.surface.albedo(eo[:3] + tt[ok, None] * d[ok])
    small = alb.reshape(cg.shape).astype(np.float32)
    # upsample: pixel (c, r) of the full image sits at c / bg_step in the grid
    mx, my = np.meshgrid(np.arange(wpx, dtype=np.float32) / bg_step,
                         np.arange(hpx, dtype=np.float32) / bg_step)
    img = cv2.remap(small, mx, my, cv2.INTER_LINEAR)
    del mx, my
    hi, lo = scene.bright_albedo, scene.black_albedo
    if polarity == "dark":
        hi, lo = lo, hi
    truth = []
    for t in scene.targets:
        res = _render_target(t, camera, eo, supersample)
        if res is None:
            continue
        r0, c0, cover, bright, dot = res
        h, w = cover.shape
        patch = img[r0:r0 + h, c0:c0 + w]
        patch[:] = (patch * (1 - cover) + lo * (cover - bright) + hi * bright).astype(np.float32)
        cols = np.arange(c0, c0 + w, dtype=float)
        rows = np.arange(r0, r0 + h, dtype=float)
        sw = dot.sum()
        ca, ra = _dot_centroid(t, camera, eo)
        dc = cols[None, :] - ca
        dr = rows[:, None] - ra
        cov = np.array([[(dot * dc * dc).sum(), (dot * dc * dr).sum()],
                        [(dot * dc * dr).sum(), (dot * dr * dr).sum()]]) / sw
        ev = np.linalg.eigvalsh(cov)
        pc, pr, _ = project_pixels(camera, eo, t.centre)
        truth.append(dict(name=t.name, kind=t.kind, code=t.code, X=t.centre[0], Y=t.centre[1],
                          Z=t.centre[2], col_px=float(pc[0]), row_px=float(pr[0]),
                          col_area_px=ca, row_area_px=ra,
                          diameter_px=4 * math.sqrt(ev[1]), minor_px=4 * math.sqrt(max(ev[0], 0))))
    # illumination: vignetting (cos⁴-like) and flash hot-spot
    yy = (np.arange(hpx, dtype=np.float32) - (hpx - 1) / 2) / (0.5 * math.hypot(wpx, hpx))
    xx = (np.arange(wpx, dtype=np.float32) - (wpx - 1) / 2) / (0.5 * math.hypot(wpx, hpx))
    r2 = xx[None, :] ** 2 + yy[:, None] ** 2
    shade = (1.0 - vignetting * r2).astype(np.float32)
    if hotspot:
        hx = (hotspot_centre[0] - 0.5) * wpx / (0.5 * math.hypot(wpx, hpx))
        hy = (hotspot_centre[1] - 0.5) * hpx / (0.5 * math.hypot(wpx, hpx))
        d2 = (xx[None, :] - hx) ** 2 + (yy[:, None] - hy) ** 2
        shade *= (1.0 + hotspot * np.exp(-d2 / (2 * hotspot_sigma ** 2))).astype(np.float32)
    img *= shade
    img *= exposure
    if blur_px > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_px)
    if noise > 0:
        sig = noise * np.sqrt(0.3 + np.clip(img, 0, None))
        img += (rng.standard_normal(img.shape, dtype=np.float32) * sig).astype(np.float32)
    if bit_depth == 0:
        return img, truth
    top = float((1 << bit_depth) - 1)
    img = np.clip(img * top + 0.5, 0, top)
    return img.astype(np.uint8 if bit_depth == 8 else np.uint16), truth


# ----------------------------------------------------------------------------- scenes

def flat_panel_scene(n_cols=12, n_rows=9, spacing=0.1, radius=0.01, coded=(),
                     polarity="bright", seed=0):
    """A flat panel in Z = 0 with a grid of dots; ``coded`` lists
    (kind, code, id) tuples placed at the first grid positions."""
    rng = np.random.default_rng(seed)
    surface = Plane((0, 0, 0), (0, 0, 1), albedo=0.9 if polarity == "dark" else 0.12,
                    texture=0.02, seed=seed)
    scene = Scene(surface)
    xs = (np.arange(n_cols) - (n_cols - 1) / 2) * spacing
    ys = (np.arange(n_rows) - (n_rows - 1) / 2) * spacing
    k = 0
    coded = list(coded)
    for y in ys:
        for x in xs:
            if k < len(coded):
                kind, code, cid = coded[k]
                scene.targets.append(Target("%s_%d" % (kind, cid), (x, y, 0), (0, 0, 1), radius,
                                            kind, code, rng.uniform(0, 2 * np.pi)))
            else:
                scene.targets.append(Target("T%03d" % k, (x, y, 0), (0, 0, 1), radius))
            k += 1
    return scene


def slope_scene(width=60.0, height=40.0, n_targets=60, radius=0.1, coded=(), seed=0,
                tilt_deg=15.0, rock_albedo=0.25):
    """A rock face leaning back by ``tilt_deg`` around X through the origin,
    textured, with retro-reflective targets at random spots (each facing a
    little off the face normal).  ``rock_albedo`` is the rock's brightness
    relative to the targets' (0.25: daylight; a flash exposed for the
    retro-reflective film leaves the rock at a few per cent)."""
    rng = np.random.default_rng(seed)
    a = math.radians(tilt_deg)
    n = np.array([0.0, math.sin(a), math.cos(a)])
    up = np.array([0.0, math.cos(a), -math.sin(a)])
    surface = Plane((0, 0, 0), n, albedo=rock_albedo, texture=0.5, seed=seed)
    scene = Scene(surface)
    coded = list(coded)
    placed = []
    while len(placed) < n_targets:
        p = (rng.uniform(-0.5, 0.5) * width * np.array([1.0, 0, 0])
             + rng.uniform(-0.5, 0.5) * height * up)
        if any(np.linalg.norm(p - q) < 12 * radius for q in placed):
            continue
        placed.append(p)
    for k, p in enumerate(placed):
        nn = n + rng.normal(scale=0.15, size=3)
        if k < len(coded):
            kind, code, cid = coded[k]
            scene.targets.append(Target("%s_%d" % (kind, cid), p, nn, radius, kind, code,
                                        rng.uniform(0, 2 * np.pi)))
        else:
            scene.targets.append(Target("T%03d" % k, p, nn, radius))
    return scene


def tunnel_scene(radius=4.0, sections=(0.0, -1.5, -3.0), per_section=13, target_radius=0.03,
                 seed=0):
    """The seed's tunnel (section 4.1.2): ``per_section`` targets on the
    upper wall of each cross-section z = const, facing half-way between the
    tunnel axis and the portal (+Z) so a camera on the axis sees them."""
    surface = Cylinder(radius, albedo=0.3, texture=0.4, seed=seed)
    scene = Scene(surface)
    k = 0
    for z in sections:
        for a in np.linspace(math.radians(-10), math.radians(190), per_section):
            p = np.array([radius * math.cos(a), radius * math.sin(a), z])
            inward = -np.array([math.cos(a), math.sin(a), 0.0])
            scene.targets.append(Target("T%03d" % k, p * 0.999, inward + np.array([0, 0, 1.0]),
                                        target_radius))
            k += 1
    return scene


def write_truth(path, truth, image_name):
    """Ground truth CSV: image,target,kind,code,X,Y,Z,col_px,row_px,
    col_area_px,row_area_px,diameter_px."""
    cols = ["image", "target", "kind", "code", "X", "Y", "Z", "col_px", "row_px",
            "col_area_px", "row_area_px", "diameter_px"]
    new = not _exists(path)
    with open(path, "a", newline="") as fh:
        w = csv.writer(fh)
        if new:
            w.writerow(cols)
        for t in truth:
            w.writerow([image_name, t["name"], t["kind"], t["code"]]
                       + ["%.6f" % t[k] for k in ("X", "Y", "Z")]
                       + ["%.5f" % t[k] for k in ("col_px", "row_px", "col_area_px",
                                                  "row_area_px", "diameter_px")])


def _exists(path):
    import os
    return os.path.exists(path)


def write_panel_photo(path, camera, eye, n_cols=5, n_rows=4, seed=0, spacing=0.1,
                      radius=0.012):
    """Render a flat panel of dots seen from ``eye`` (looking at its centre)
    and write it to ``path`` (PNG/JPEG by the name); returns the truth
    {target name: truth record of :func:`render_photo`}."""
    scene = flat_panel_scene(n_cols, n_rows, spacing, radius)
    img, truth = render_photo(scene, camera, look_at(eye, (0, 0, 0)), noise=0.005,
                              blur_px=0.8, seed=seed)
    cv2.imwrite(str(path), img)
    return {t["name"]: t for t in truth}
