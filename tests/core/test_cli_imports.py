"""Issue 16.7: a command imports its own modules only — not those of the
other commands, and not OpenCV or scipy.stats unless it needs them."""
import json
import os
import subprocess
import sys

import pytest

from rockphoto_plugin.cli import COMMAND_MODULES

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))

PROBE = """
import json, sys
from rockphoto_plugin import cli
try:
    cli.main(sys.argv[1:])
except SystemExit:
    pass
print(json.dumps(sorted(sys.modules)))
"""


def modules_loaded(*argv):
    env = dict(os.environ, PYTHONPATH=ROOT)
    run = subprocess.run([sys.executable, "-c", PROBE, *argv], cwd=ROOT, env=env,
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    return set(json.loads(run.stdout.strip().splitlines()[-1]))


#: commands that need neither OpenCV nor scipy.stats to parse their options
LIGHT = ["adjust", "plan", "compare", "forecast", "tscheck", "sheet", "export"]


@pytest.mark.parametrize("command", LIGHT)
def test_a_command_loads_only_its_own_modules(command):
    loaded = modules_loaded(command, "--help")
    commands = {m.rsplit(".", 1)[1] for m in loaded if m.startswith("rockphoto_plugin.commands.")}
    assert commands <= {command, "options"}
    assert "cv2" not in loaded and "scipy.stats" not in loaded
    assert not any(m.startswith("rockphoto_plugin.app.") for m in loaded)


def test_the_list_of_commands_loads_every_command():
    loaded = modules_loaded("--help")
    assert {"rockphoto_plugin.commands." + c for c in COMMAND_MODULES} <= loaded


def test_an_adjustment_does_not_import_scipy_stats(tmp_path):
    # scipy.stats takes ~0.3 s to import (over 1 s on a loaded machine): the
    # adjustment's normal quantiles come from scipy.special
    ex = os.path.join(ROOT, "examples", "slope")
    loaded = modules_loaded("adjust", "--cameras", os.path.join(ex, "cameras.csv"),
                            "--images", os.path.join(ex, "images.csv"),
                            "--observations", os.path.join(ex, "observations.csv"),
                            "--out", str(tmp_path / "out"))
    assert "rockphoto_plugin.core.adjustment" in loaded
    assert (tmp_path / "out" / "points.csv").exists()
    assert "scipy.stats" not in loaded
