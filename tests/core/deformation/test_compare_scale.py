"""A comparison needs the reference epoch's scale (issue 17.3): every epoch
is put into the reference's frame and scale, so without it the displacements,
their σ and MDD are in an arbitrary unit and the management levels (mm
thresholds) would be decided on numbers that are not mm.  Refused in one
line; a later epoch without scale takes the reference's by the similarity."""
import os
import subprocess
import sys

import numpy as np
import pytest

from rockphoto_plugin.core.deformation import analysis, simulate
from rockphoto_plugin.core.errors import InputError

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
BLOCK = ["T01", "T02", "T09", "T10"]


def _epochs(**kw):
    return simulate.scenario(seed=4, days=(0, 30), block=BLOCK,
                             block_velocity=(0.0, -4e-4, 4e-4), **kw)


def test_a_reference_without_scale_is_refused_in_one_line():
    eps, _ = _epochs(frame0_random=True)          # the reference a free network too
    assert not eps[0].scale_defined
    with pytest.raises(InputError) as exc:
        analysis.compare(eps[0], eps[1:])
    text = str(exc.value)
    assert "epoch_00 has no scale" in text and "\n" not in text and "scale bar" in text
    assert exc.value.field == "reference"


def test_a_later_epoch_without_scale_takes_the_reference_scale():
    eps, truth = _epochs()                        # reference held by control, epoch 1 free
    assert eps[0].scale_defined and not eps[1].scale_defined
    res = analysis.compare(eps[0], eps[1:])
    moved = {r["target"]: r["d_m"] for r in res["displacements"] if r["significant"]}
    assert set(moved) == set(BLOCK)
    true_d = np.linalg.norm(truth["disp"][1][[truth["targets"].index(t) for t in BLOCK]],
                            axis=1)
    assert np.allclose([moved[t] for t in BLOCK], true_d, atol=4e-3)     # in metres
    with pytest.raises(InputError) as exc:        # a rigid alignment keeps its own scale
        analysis.compare(eps[0], eps[1:], transform="rigid")
    assert "epoch_01 has no scale" in str(exc.value) and exc.value.field == "transform"


def test_the_compare_command_refuses_it_with_one_line_and_writes_nothing(tmp_path):
    eps, _ = _epochs(frame0_random=True)
    folders = simulate.write_scenario(tmp_path / "epochs", eps)
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "rockphoto_plugin.cli", "compare",
                        "--reference", folders[0], "--epoch", folders[1], "--out", str(out)],
                       cwd=ROOT, env=dict(os.environ, PYTHONPATH=ROOT), capture_output=True,
                       text=True, timeout=120)
    assert p.returncode != 0
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and "has no scale" in lines[0] and folders[0] in lines[0], p.stderr
    assert not out.exists()


def test_a_report_of_an_older_comparison_without_scale_is_refused(tmp_path):
    """A compare folder written before the refusal, its reference without
    scale: the report does not print its displacements as mm."""
    import dataclasses

    from rockphoto_plugin.app.report_content import content_from_folders
    eps, _ = _epochs(frame0_random=True)
    folders = simulate.write_scenario(tmp_path / "epochs", eps)
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    read = [read_epoch(f) for f in folders]
    res = analysis.compare(dataclasses.replace(read[0], scale_defined=True), read[1:])
    analysis.write_outputs(str(tmp_path / "cmp"), res)
    with pytest.raises(InputError) as exc:
        content_from_folders(folders, str(tmp_path / "cmp"))
    assert "has no scale" in str(exc.value)
