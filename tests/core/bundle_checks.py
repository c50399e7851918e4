"""Checks of adjusted simulated networks against their truth (imported by tests)."""
import numpy as np

from rockphoto_plugin.core import simulate


def true_error(result_points, true_points, with_scale):
    """Errors of the adjusted points after the best similarity (rigid when the
    scale is defined) of the truth onto the adjustment, so that errors and the
    predicted covariance are in the same frame and units."""
    fit = simulate.similarity_fit(true_points, result_points, with_scale=with_scale)
    return result_points - fit


def error_ratio(result, sim):
    """sqrt(Σ|e|² / Σ tr C): true error over predicted sigma, rotation-invariant."""
    e = true_error(result.state.points, sim.true_points, with_scale=not result.scale_defined)
    used = result.point_used
    return float(np.sqrt(np.sum(e[used] ** 2) /
                         np.einsum("nii->", result.precision.point_cov[used])))
