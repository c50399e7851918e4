"""Shared, session-scoped simulated adjustments (computed once, on demand)."""
import os
import sys

import numpy as np
import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)

from rockphoto_plugin.core import simulate  # noqa: E402
from rockphoto_plugin.core.adjustment import adjust  # noqa: E402

NETWORKS = {"slope": simulate.slope, "room": simulate.room, "tunnel": simulate.tunnel}


class _Cache:
    def __init__(self):
        self._sims = {}
        self._runs = {}

    def sim(self, kind, seed, **kw):
        key = (kind, seed, tuple(sorted(kw.items())))
        if key not in self._sims:
            self._sims[key] = NETWORKS[kind](seed=seed, **kw)
        return self._sims[key]

    def run(self, kind, seed, datum=None, reject=True, **kw):
        """(simulation, adjustment result) of a simulated network, from scratch."""
        key = (kind, seed, datum, reject, tuple(sorted(kw.items())))
        if key not in self._runs:
            sim = self.sim(kind, seed, **kw)
            self._runs[key] = (sim, adjust(sim.network, datum=datum, reject=reject))
        return self._runs[key]


@pytest.fixture(scope="session")
def simulated():
    return _Cache()


from tests.pg_cluster import pg_cluster, pg_database  # noqa: E402,F401  (PostgreSQL fixtures)
