"""Camera poses for rendered target scenes (imported by the target tests)."""
import math

import numpy as np

from rockphoto_plugin.core import render as R


def view(k, dist=1.2, spread=0.6):
    rng = np.random.default_rng(k)
    pos = rng.uniform(-spread, spread, 3) * [1, 1, 0] + [0, 0, dist]
    return R.look_at(pos, (0, 0, 0), roll=rng.uniform(-3, 3))


def tilted_view(rng, tilt_max_deg=60.0):
    tilt = math.radians(rng.uniform(0, tilt_max_deg))
    az = rng.uniform(0, 2 * np.pi)
    dist = rng.uniform(0.9, 1.5)
    pos = dist * np.array([math.sin(tilt) * math.cos(az), math.sin(tilt) * math.sin(az),
                           math.cos(tilt)])
    return R.look_at(pos, (0, 0, 0), roll=rng.uniform(-np.pi, np.pi))
