"""Issue 16.6: after ``make setup`` the project is installed in its
environment (``pyproject.toml``, editable) with a ``rockphoto`` command that
runs from any folder, not only from the repository."""
import configparser
import os
import subprocess
import sys
import tomllib

from rockphoto_plugin.cli import COMMAND_MODULES

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EX = os.path.join(ROOT, "examples", "slope")


def rockphoto_command():
    """The ``rockphoto`` script of the environment running the tests."""
    path = os.path.join(os.path.dirname(sys.executable), "rockphoto")
    assert os.path.isfile(path), "no %s: run `make setup` (it installs the command)" % path
    return path


def outside(tmp_path, *args):
    """Run in a folder outside the repository, without PYTHONPATH."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    return subprocess.run(list(args), cwd=str(tmp_path), env=env, capture_output=True,
                          text=True, timeout=300)


def test_rockphoto_help_runs_outside_the_repository(tmp_path):
    run = outside(tmp_path, rockphoto_command(), "--help")
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("usage: rockphoto ")
    listed = {line.split()[0] for line in run.stdout.splitlines()
              if line.startswith("    ") and line.strip()}
    for name in COMMAND_MODULES:                 # commands/copy_site.py is `copy-site`
        assert name.replace("_", "-") in listed, name


def test_rockphoto_adjusts_the_example_outside_the_repository(tmp_path):
    run = outside(tmp_path, rockphoto_command(), "adjust",
                  "--cameras", os.path.join(EX, "cameras.csv"),
                  "--images", os.path.join(EX, "images.csv"),
                  "--observations", os.path.join(EX, "observations.csv"),
                  "--scalebars", os.path.join(EX, "scalebars.csv"), "--out", "out")
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("datum inner-points")
    assert sorted(os.listdir(tmp_path / "out")) == [
        "cameras.csv", "images.csv", "points.csv", "points_cov.csv", "residuals.csv",
        "summary.json"]


def test_the_module_runs_outside_the_repository_and_bad_usage_is_one_line(tmp_path):
    run = outside(tmp_path, sys.executable, "-m", "rockphoto_plugin.cli", "forecast",
                  "--series", "s.csv", "--level", "1.5", "--out", "f.json")
    assert run.returncode == 2
    assert run.stderr.strip() == ("rockphoto forecast: error: argument --level: must lie "
                                  "between 0 and 1 (exclusive), not 1.5 (see --help)")


def test_the_installed_package_is_this_plugin_and_its_version():
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        project = tomllib.load(fh)["project"]
    meta = configparser.ConfigParser()
    meta.read(os.path.join(ROOT, "metadata.txt"), encoding="utf-8")
    assert project["version"] == meta["general"]["version"]
    assert project["scripts"]["rockphoto"] == "rockphoto_plugin.cli:main"
