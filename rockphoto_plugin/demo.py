"""``make demo``: adjust the bundled example (a simulated rock face) and
print the precision summary beside the truth."""
import csv
import os
import sys

import numpy as np

from rockphoto_plugin.commands.adjust import print_summary
from rockphoto_plugin.core.jobs import run_adjust
from rockphoto_plugin.core.simulate import similarity_fit

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "examples", "slope")


def _read_points(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return {r["target"]: np.array([float(r[c]) for c in ("X", "Y", "Z")])
                for r in csv.DictReader(fh)}


def main(out_dir=None):
    out_dir = out_dir or os.path.join(HERE, "..", "demo_out", "slope")
    ex = os.path.normpath(EXAMPLE)
    print("rockphoto demo: bundle adjustment of the bundled example %s" % ex)
    s = run_adjust(os.path.join(ex, "cameras.csv"), os.path.join(ex, "images.csv"),
                   os.path.join(ex, "observations.csv"), out_dir,
                   scalebars=os.path.join(ex, "scalebars.csv"))
    print_summary(s)
    est = _read_points(os.path.join(out_dir, "points.csv"))
    truth = _read_points(os.path.join(ex, "truth_points.csv"))
    names = sorted(set(est) & set(truth))
    a = np.array([truth[n] for n in names])
    b = np.array([est[n] for n in names])
    err = b - similarity_fit(a, b, with_scale=False)
    print("true error after a rigid fit to the truth: RMS %.2f mm over %d targets"
          % (1e3 * np.sqrt(np.mean(np.sum(err ** 2, axis=1)) / 3), len(names)))
    print("results written to %s" % os.path.normpath(out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
