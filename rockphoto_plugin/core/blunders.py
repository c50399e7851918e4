"""Data snooping (Baarda) with the a-posteriori sigma0: normalised residuals
w = v / (σ0 σ_v √r) with the redundancy numbers r of :mod:`precision`, and
automatic rejection of blunders, worst first."""
import numpy as np


def normalised_residuals(bundle, sol, pr):
    """|w| per active observation (max of its two coordinates)."""
    f = sol.f
    sig = bundle.obs_sigma[bundle.active]
    r = np.clip(pr.redundancy_numbers, 1e-6, 1.0)
    w = np.abs(f) / (sig[:, None] * np.sqrt(r) * max(pr.sigma0, 1e-12))
    w[pr.redundancy_numbers < 1e-3] = 0.0          # uncontrolled: cannot be tested
    return w.max(axis=1)


def snoop(bundle, sol, pr, critical_value=4.0, max_fraction=0.02):
    """Observations to reject in this round: those with |w| above the
    critical value, the worst first, at most one per photo and one per
    target in a round (a blunder spreads into its neighbours), and at most
    ``max_fraction`` of the observations.  Returns [(obs index, w)]."""
    w = normalised_residuals(bundle, sol, pr)
    idx = np.flatnonzero(bundle.active)
    order = np.argsort(-w)
    out = []
    seen_img, seen_pt = set(), set()
    cap = max(1, int(max_fraction * len(idx)))
    net = bundle.net
    for k in order:
        if w[k] <= critical_value or len(out) >= cap:
            break
        o = idx[k]
        j, t = net.obs_image[o], net.obs_target[o]
        if j in seen_img or t in seen_pt:
            continue
        seen_img.add(j)
        seen_pt.add(t)
        out.append((o, float(w[k])))
    return out


def worst_scalebar(tests, critical_value=4.0, separable=1.25):
    """The scale bar to reject, from :func:`precision.scalebar_tests`:
    (index, w, tied) where ``tied`` lists the bars whose w comes within a
    factor ``separable`` of the worst (the data cannot say which of them is
    wrong; two bars that alone fix the scale always tie).  None when every
    testable bar passes."""
    tested = [t for t in tests if t.w is not None]
    if not tested:
        return None
    tested.sort(key=lambda t: -t.w)
    worst = tested[0]
    if worst.w <= critical_value:
        return None
    tied = [t.index for t in tested[1:] if t.w * separable >= worst.w]
    return worst.index, worst.w, tied
