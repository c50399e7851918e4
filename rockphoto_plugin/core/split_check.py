"""A reference-free check of the stated precision: two independent photo sets.

The photos of one epoch are split into two parts by a key — the camera body,
the photo series (folder), or the station — each part is adjusted alone with
the same model, and the targets both parts determine are compared after a 3D
similarity (seed 5.3.1–5.3.11) that takes away the free networks' different
datums.  Under a right model and independent image errors the differences
d = x_A − T(x_B) have the covariance C = C_A + T(C_B) (seed 3.6.15 in each
part) moved to the datum of the similarity: S C Sᵀ with the S-transformation
S = I − H (HᵀH)⁻¹ Hᵀ of the 7 Helmert parameters over the common targets (a
scale bar's or the free datum's share of C, which the similarity takes away,
goes with it).  With B_i the 3 × 3 blocks of S C Sᵀ,

    ratio = √( Σ d_iᵀ B_i⁻¹ d_i / 3n )

is about 1; a ratio of 1.5 says the stated σ is 1.5 times too optimistic
(a lens term the model lacks, correlated image errors).  The per-axis ratios
are √(mean of d_k² / B_kk).
"""
import os
import re
from dataclasses import dataclass

import numpy as np

from .errors import AdjustmentError
from .messages import Message, QT_TRANSLATE_NOOP

KEYS = ("camera", "series", "station")
MIN_COMMON = 5


@dataclass
class SplitCheck:
    key: str
    parts: list                 # two lists of photo names
    groups: list                # two lists of key values
    n_common: int
    ratio: float                # the 3D ratio (Mahalanobis, 7 parameters taken off)
    ratio_xyz: tuple            # per axis
    rms_difference_m: tuple     # per axis, after the similarity
    sigma0: tuple               # of the two parts

    def summary(self):
        return {"key": self.key, "parts": self.parts, "groups": self.groups,
                "common_targets": self.n_common, "ratio": round(self.ratio, 3),
                "ratio_X": round(self.ratio_xyz[0], 3), "ratio_Y": round(self.ratio_xyz[1], 3),
                "ratio_Z": round(self.ratio_xyz[2], 3),
                "rms_difference_m": [float("%.4g" % v) for v in self.rms_difference_m],
                "sigma0": [round(float(s), 4) for s in self.sigma0]}

    def message(self):
        return Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "split check by {key}: the two independent parts ({na} and {nb} photos) agree on "
            "{n} targets to {ratio:.2f} times their stated σ (X {rx:.2f}, Y {ry:.2f}, "
            "Z {rz:.2f}); about 1 means the stated precision holds, above it the stated σ is "
            "optimistic by about that factor"),
            key=self.key, na=len(self.parts[0]), nb=len(self.parts[1]), n=self.n_common,
            ratio=self.ratio, rx=self.ratio_xyz[0], ry=self.ratio_xyz[1], rz=self.ratio_xyz[2])


def _series(net, j):
    """A photo's series: its folder, else its name without the trailing number."""
    path = net.image_path[j] if j < len(net.image_path) else None
    if path:
        return os.path.dirname(os.path.normpath(path)) or "."
    return re.sub(r"[\W_]*\d+$", "", net.image_names[j]) or net.image_names[j]


def _stations(result, tolerance=0.05):
    """Station labels from the projection centres: photos whose centres lie
    within ``tolerance`` × the median camera-to-target distance share one."""
    st, used = result.state, result.image_used
    centres = st.eo[:, :3]
    pts = st.points[result.point_used]
    dist = np.median(np.linalg.norm(centres[used] - pts.mean(0), axis=1)) if len(pts) else 1.0
    labels = np.full(len(centres), -1)
    k = 0
    for j in np.flatnonzero(used):
        if labels[j] >= 0:
            continue
        near = used & (labels < 0) & (np.linalg.norm(centres - centres[j], axis=1)
                                      <= tolerance * dist)
        labels[near] = k
        k += 1
    return ["station %d" % (lab + 1) if lab >= 0 else "" for lab in labels]


def photo_groups(net, key, result=None):
    """The key value of each photo (camera name, series or station)."""
    if key == "camera":
        return [net.cameras[net.image_camera[j]].name for j in range(net.n_images)]
    if key == "series":
        return [_series(net, j) for j in range(net.n_images)]
    if key == "station":
        if result is None:
            raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "the split check by station needs an adjusted network")))
        return _stations(result)
    raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
        "EngineMessages", "unknown split-check key '{key}' (use {known})"),
        key=key, known=", ".join(KEYS)))


def split(net, key, result=None):
    """Two parts of the photos: whole groups of the key, the largest first,
    each to the part with fewer photos so far (station groups alternate so
    that each part keeps a convergent geometry)."""
    labels = photo_groups(net, key, result)
    used = result.image_used if result is not None else np.ones(net.n_images, bool)
    groups = {}
    for j, lab in enumerate(labels):
        if used[j] and lab:
            groups.setdefault(lab, []).append(j)
    if len(groups) < 2:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "the split check by {key} needs at least two groups of photos; all photos are "
            "in one ({group})"), key=key, group=next(iter(groups), "-")))
    parts, names = ([], []), ([], [])
    if key == "station":
        order = sorted(groups, key=lambda g: int(g.split()[-1]))
        for i, g in enumerate(order):
            parts[i % 2].extend(groups[g])
            names[i % 2].append(g)
    else:
        for g in sorted(groups, key=lambda g: (-len(groups[g]), g)):
            p = 0 if len(parts[0]) <= len(parts[1]) else 1
            parts[p].extend(groups[g])
            names[p].append(g)
    return [sorted(p) for p in parts], [sorted(n) for n in names]


def compare(result_a, result_b, key="", parts=None, groups=None):
    """The split check's numbers from the two parts' results."""
    na, nb = result_a.network, result_b.network
    index_b = {n: i for i, n in enumerate(nb.target_names)}
    ia, ib = [], []
    for i, name in enumerate(na.target_names):
        j = index_b.get(name)
        if j is None or not result_a.point_used[i] or not result_b.point_used[j]:
            continue
        if result_a.well_determined is not None and not result_a.well_determined[i]:
            continue
        if result_b.well_determined is not None and not result_b.well_determined[j]:
            continue
        ia.append(i)
        ib.append(j)
    if len(ia) < MIN_COMMON:
        raise AdjustmentError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages",
            "the split check needs at least {k} targets that both parts determine; they "
            "share {n}"), k=MIN_COMMON, n=len(ia)))
    from .deformation.alignment import fit_similarity     # (the deformation package is heavy)
    xa, xb = result_a.state.points[ia], result_b.state.points[ib]
    ca, cb = result_a.precision.point_cov[ia], result_b.precision.point_cov[ib]
    tr = fit_similarity(xa, xb, scale=True)
    ratio, ratio_xyz, rms = error_ratio(xa, tr.apply(xb), ca + tr.apply_cov(cb))
    names_a = parts[0] if parts else []
    names_b = parts[1] if parts else []
    return SplitCheck(key, [names_a, names_b], groups or [[], []], len(ia), ratio, ratio_xyz,
                      rms, (result_a.precision.sigma0, result_b.precision.sigma0))


def similarity_blocks(x, cov):
    """The 3 × 3 diagonal blocks of S C Sᵀ: the covariance ``cov`` (n, 3, 3,
    block-diagonal) of points ``x`` moved to the datum of a 7-parameter
    similarity over all of them, S = I − H (HᵀH)⁻¹ Hᵀ (O(n): only the
    blocks are formed)."""
    from .deformation.alignment import helmert_design
    h = helmert_design(x - x.mean(0), 7).reshape(len(x), 3, 7)
    a = h @ np.linalg.inv(np.einsum("nki,nkj->ij", h, h))        # A_i = H_i (HᵀH)⁻¹
    ch = cov @ h                                                  # C_i H_i
    k = np.einsum("nki,nkj->ij", h, ch)                           # Σ H_iᵀ C_i H_i
    ach = a @ np.swapaxes(ch, 1, 2)                               # A_i H_iᵀ C_i
    return cov - ach - np.swapaxes(ach, 1, 2) + a @ k @ np.swapaxes(a, 1, 2)


def error_ratio(x, y, cov):
    """(ratio, per-axis ratios, per-axis RMS) of the differences x − y (after
    a similarity) against their covariance ``cov`` (see the module)."""
    d = x - y
    b = similarity_blocks(x, cov)
    m = np.einsum("ni,ni->n", d, np.linalg.solve(b, d[:, :, None])[:, :, 0])
    ratio = float(np.sqrt(m.mean() / 3))
    var = np.einsum("nkk->nk", b)
    ratio_xyz = tuple(float(np.sqrt(np.mean(d[:, k] ** 2 / var[:, k]))) for k in range(3))
    rms = tuple(float(np.sqrt(np.mean(d[:, k] ** 2))) for k in range(3))
    return ratio, ratio_xyz, rms


def split_check(net, key, adjust_part, result=None):
    """Split ``net`` by ``key``, adjust each part with ``adjust_part(sub_net)``
    (a free network: without scale bars and control, inner datum) and compare
    (see the module).  ``result``: the adjustment of the whole
    (for the station key, and to leave out photos it did not use)."""
    parts, groups = split(net, key, result)
    results = []
    for part in parts:
        sub = net.subset(np.isin(net.obs_image, part))
        # free networks: the parts share the scale bars and control (their errors
        # are common to both) and the similarity takes scale and datum away anyway
        sub.scalebars, sub.rejected_scalebars = [], []
        sub.control_target = np.zeros(0, int)
        sub.control_xyz, sub.control_sigma = np.zeros((0, 3)), np.zeros((0, 3))
        results.append(adjust_part(sub))
    names = [[net.image_names[j] for j in p] for p in parts]
    return compare(results[0], results[1], key, names, groups)
