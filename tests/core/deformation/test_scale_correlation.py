"""Each epoch's scale (from its scale bars or control) has an error common to
every target; the per-target 3×3 covariance blocks carry it in each target's
σ but not its correlation between targets.  The automatic alignment must
take the scale out (similarity), or the congruency test rejects stable
points one by one and the datum left on the survivors flags stable targets
(site_with_renumbered_targets with the full self-calibration: 4 false
alarms beside the 4 moved targets)."""
import numpy as np
import pytest

from rockphoto_plugin.core.deformation import alignment, displacement
from rockphoto_plugin.core.deformation.epochs import Epoch

SHIFT = (0.0, -0.025, 0.010)


def _pair(seed, scale_error, sigma=1.5e-3, sigma_s=1e-4, n=40):
    """Two epochs of a 60 × 40 m face whose stated covariances are honest:
    σ per coordinate plus each epoch's scale σ_s (about the centroid); epoch
    a has a scale error +scale_error, b −scale_error; T00–T03 move by SHIFT."""
    rng = np.random.default_rng(seed)
    p = np.stack([rng.uniform(-30, 30, n), rng.uniform(-20, 20, n), rng.normal(0, 2, n)], 1)
    r = p - p.mean(0)
    cov = sigma ** 2 * np.eye(3) + sigma_s ** 2 * np.einsum("ni,nj->nij", r, r)
    names = ["T%02d" % i for i in range(n)]
    moved = p.copy()
    moved[:4] += SHIFT
    xa = p + scale_error * r + rng.normal(0, sigma, p.shape)
    xb = moved - scale_error * r + rng.normal(0, sigma, p.shape)
    return [Epoch(names, x, cov.copy(), 1.0, 500, "inner-points", True, None, label)
            for x, label in ((xa, "a"), (xb, "b"))], names[:4]


def test_auto_alignment_is_a_similarity_even_with_a_defined_scale():
    (a, b), _ = _pair(0, 0.0)
    assert a.scale_defined and b.scale_defined
    assert alignment.choose_dof(a, b, "auto") == ("similarity", 7)
    assert alignment.choose_dof(a, b, "rigid") == ("rigid", 6)


@pytest.mark.parametrize("seed", range(4))
def test_scale_errors_of_the_epochs_do_not_reject_stable_points(seed):
    # 1.5 σ_s each way: the epochs' scales differ by 2.1 σ of their difference
    (a, b), moved = _pair(seed, 1.5e-4)
    al = alignment.align(a, b, "auto")
    assert sorted(r["target"] for r in al.rejected) == moved
    assert al.test["passed"]
    D = displacement.displacements(a, al.epoch, al.stable, al.u)
    assert sorted(t for t, s in zip(D.targets, D.significant) if s) == moved
    # a rigid alignment keeps the scale difference and rejects stable points too
    rigid = alignment.align(a, b, "auto", transform="rigid")
    assert len(rigid.rejected) > len(moved) + 3
