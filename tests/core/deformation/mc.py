"""Monte-Carlo helpers shared by the tests (fixed seeds, modest draws)."""
import numpy as np

from rockphoto_plugin.core.deformation import alignment, displacement, simulate, strain

BLOCK = ["T01", "T02", "T09", "T10"]
DIRECTION = np.array([0.0, -1.0, 1.0]) / np.sqrt(2.0)


def mdd_along(names, Q, alpha=0.05, power=0.80):
    """MDD along DIRECTION per target from the true cofactors (two epochs)."""
    lam0 = displacement.noncentrality(alpha, power, 3)
    return {t: float(np.sqrt(lam0 / (DIRECTION @ np.linalg.solve(2 * Q[i], DIRECTION))))
            for i, t in enumerate(names)}


def run_block(factor, draws=300, alpha=0.05, seed0=0, familywise="none"):
    """Sliding block moved by factor * MDD (max over block targets if factor >= 1,
    min if < 1).  Returns (detection rate on the block, false-alarm rate on the
    other targets, mean normalised squared error of all estimates).
    ``familywise="none"``: the per-target test at alpha and its MDD; holm or
    bonferroni: the family-wise test over the 40 targets and the MDD at alpha/40."""
    _e, truth = simulate.scenario(seed=0, days=(0, 1), geometry_seed=0)
    level = alpha if familywise == "none" else alpha / len(truth["targets"])
    m = mdd_along(truth["targets"], truth["Q"], level)
    mb = [m[t] for t in BLOCK]
    mag = factor * (max(mb) if factor >= 1 else min(mb))
    det = fa = nb = no = 0
    z2 = []
    for k in range(draws):
        eps, tr = simulate.scenario(seed=seed0 + k, geometry_seed=0, days=(0, 1), block=BLOCK,
                                    block_velocity=tuple(mag * DIRECTION))
        al = alignment.align(eps[0], eps[1], alpha=alpha)
        D = displacement.displacements(eps[0], al.epoch, al.stable, al.u, alpha,
                                       familywise=familywise)
        err = D.d - tr["disp"][1]
        for i, t in enumerate(D.targets):
            z2.append(err[i] @ np.linalg.solve(D.block(i), err[i]))
            if t in BLOCK:
                nb += 1
                det += bool(D.significant[i])
            else:
                no += 1
                fa += bool(D.significant[i])
    return det / nb, fa / no, float(np.mean(z2)), mag


def run_stable(draws=300, alpha=0.05, seed0=7000):
    """No motion, 40 stable targets: per epoch pair, is any target flagged?
    Returns {method: family-wise false-alarm rate} on the same draws (holm and
    none through the engine, bonferroni from the raw p-values)."""
    hits = {"holm": 0, "bonferroni": 0, "none": 0}
    for k in range(draws):
        eps, _tr = simulate.scenario(seed=seed0 + k, geometry_seed=0, days=(0, 1))
        al = alignment.align(eps[0], eps[1], alpha=alpha)
        for meth in ("holm", "none"):
            D = displacement.displacements(eps[0], al.epoch, al.stable, al.u, alpha,
                                           familywise=meth)
            hits[meth] += bool(D.significant.any())
        hits["bonferroni"] += bool(
            (displacement.adjust_pvalues(D.p_value, "bonferroni") <= alpha).any())
    return {meth: h / draws for meth, h in hits.items()}


def run_moved_reference(shift_factor=3.0, draws=200, alpha=0.05):
    """One reference point moved by shift_factor * its MDD along X.
    Returns (rate identified as unstable, mean number of other points rejected)."""
    _e, truth = simulate.scenario(seed=0, days=(0, 1), geometry_seed=0)
    lam0 = displacement.noncentrality(alpha, 0.8, 3)
    i = truth["targets"].index("T20")
    ex = np.array([1.0, 0, 0])
    mdd = np.sqrt(lam0 / (ex @ np.linalg.solve(2 * truth["Q"][i], ex)))
    ok, others = 0, 0
    for k in range(draws):
        eps, _tr = simulate.scenario(seed=5000 + k, geometry_seed=0, days=(0, 1),
                                     moved_ref="T20",
                                     moved_ref_shift=(shift_factor * mdd, 0.0, 0.0))
        al = alignment.align(eps[0], eps[1], alpha=alpha)
        rej = [r["target"] for r in al.rejected]
        ok += "T20" in rej
        others += len([r for r in rej if r != "T20"])
    return ok / draws, others / draws, mdd


SITE_BLOCK_SHIFT = np.array([0.0, -0.010, 0.015])      # simulate.site_scenario, 30 days


def run_strain(triangles, draws=200, seed0=20000, geometry_seed=3, moving=True):
    """Strain of the named triangles (sets of 3 target names) over ``draws``
    realisations of the site slope (simulate.site_scenario's geometry, the
    block sliding 18 mm or nothing moving), through the engine as ``compare``
    runs it: alignment on the auto-identified stable points, S-transformed
    displacements, ``strain.strain_field`` with their full covariance.
    Returns {quantity: (draws, k) values}, {sigma_quantity: (draws, k)} and
    the true area strain of each triangle (noise-free displacements)."""
    vel = tuple(SITE_BLOCK_SHIFT / 30.0) if moving else (0.0, 0.0, 0.0)
    names = truth = None
    vals, sigs = {}, {}
    for k in range(draws):
        eps, truth = simulate.scenario(seed=seed0 + k, geometry_seed=geometry_seed,
                                       days=(0, 30), block=BLOCK, block_velocity=vel)
        if names is None:
            names = truth["targets"]
            tri_all, _ex = strain.triangulate(truth["xyz0"])
            by_name = {frozenset(names[i] for i in t): t for t in tri_all}
            tris = [by_name[frozenset(t)] for t in triangles]
        al = alignment.align(eps[0], eps[1])
        D = displacement.displacements(eps[0], al.epoch, al.stable, al.u)
        di = D.index()
        sel = [di[t] for t in names]
        ix = np.concatenate([np.arange(3 * s, 3 * s + 3) for s in sel])
        C = D.C[np.ix_(ix, ix)]
        for r in strain.strain_field(eps[0].xyz, D.d[sel], C, tris):
            for q, v in r.items():
                if q != "vertices":
                    (sigs if q.startswith("sigma_") else vals).setdefault(q, []).append(v)
    vals = {q: np.array(v).reshape(draws, -1) for q, v in vals.items()}
    sigs = {q: np.array(v).reshape(draws, -1) for q, v in sigs.items()}
    true = strain.strain_field(truth["xyz0"], truth["disp"][1], np.zeros_like(C), tris)
    return vals, sigs, np.array([r["area_strain"] for r in true])
