"""The plugin as qgis_process sees it (a separate, real QGIS process)."""
import json
import os
import shutil
import subprocess

import pytest

from rockphoto_qgis_helpers import link_plugin_folder, write_synthetic_network

# Debian's qgis_process wrapper passes --noversioncheck, which the binary rejects.
QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"

pytestmark = pytest.mark.skipif(not os.path.exists(QGIS_PROCESS),
                                reason="qgis_process.bin not installed")


@pytest.fixture(scope="module")
def qgis_process_env(tmp_path_factory):
    """Environment with an isolated profile and QGIS_PLUGINPATH → our package."""
    base = tmp_path_factory.mktemp("qgis_process")
    plugins = base / "plugins"
    plugins.mkdir()
    link_plugin_folder(plugins / "rockphoto_plugin")
    home = base / "home"
    home.mkdir()
    env = dict(os.environ)
    env.update({
        "HOME": str(home),
        "XDG_DATA_HOME": str(home / ".local" / "share"),
        "XDG_CONFIG_HOME": str(home / ".config"),
        "XDG_RUNTIME_DIR": str(base),
        "QGIS_PLUGINPATH": str(plugins),
        "QT_QPA_PLATFORM": "offscreen",
    })
    env.pop("QGIS_CUSTOM_CONFIG_PATH", None)
    result = run(env, "plugins", "enable", "rockphoto_plugin")
    assert result.returncode == 0, result.stdout + result.stderr
    return env


def run(env, *args, timeout=300):
    return subprocess.run([QGIS_PROCESS, *args], env=env, capture_output=True, text=True,
                          timeout=timeout, stdin=subprocess.DEVNULL)


def test_list_shows_rockphoto_algorithms(qgis_process_env):
    result = run(qgis_process_env, "list")
    assert result.returncode == 0, result.stderr
    assert "rockphoto:adjust" in result.stdout
    assert "rockphoto:plan" in result.stdout


def test_help_lists_adjust_parameters(qgis_process_env):
    result = run(qgis_process_env, "help", "rockphoto:adjust")
    assert result.returncode == 0, result.stderr
    for name in ("CAMERAS", "IMAGES", "OBSERVATIONS", "SCALEBARS", "CONTROL", "DATUM",
                 "CALIB", "SIGMA_PX", "OUTPUT"):
        assert name in result.stdout


def test_run_adjust_through_qgis_process(qgis_process_env, tmp_path):
    import rockphoto_plugin.core.jobs  # noqa: F401  (needs the engine)

    paths, _ = write_synthetic_network(tmp_path / "in")
    out_dir = tmp_path / "out"
    result = run(qgis_process_env, "run", "rockphoto:adjust", "--json", "--",
                 "CAMERAS=" + paths["cameras"], "IMAGES=" + paths["images"],
                 "OBSERVATIONS=" + paths["observations"],
                 "SCALEBARS=" + paths["scalebars"], "DATUM=0", "CALIB=none",
                 "SIGMA_PX=0.1", "OUTPUT=" + str(out_dir))
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    payload = json.loads(result.stdout[result.stdout.index("{"):])
    assert payload["results"]["OUTPUT"] == str(out_dir)
    assert (out_dir / "points.csv").is_file()
    assert payload["results"]["SIGMA0"] is not None


def test_bad_input_fails_with_engine_message(qgis_process_env, tmp_path):
    import rockphoto_plugin.core.jobs  # noqa: F401

    paths, _ = write_synthetic_network(tmp_path / "in")
    with open(paths["cameras"], "w", encoding="utf-8") as handle:
        handle.write("camera,width_px,height_px,pixel_size_mm,c_mm\nCAM1,6000,4000,abc,24\n")
    result = run(qgis_process_env, "run", "rockphoto:adjust", "--",
                 "CAMERAS=" + paths["cameras"], "IMAGES=" + paths["images"],
                 "OBSERVATIONS=" + paths["observations"], "CALIB=none",
                 "OUTPUT=" + str(tmp_path / "out"))
    assert result.returncode != 0
    assert "cameras.csv" in result.stdout + result.stderr


def test_japanese_names_with_japanese_locale(qgis_process_env):
    env = dict(qgis_process_env)
    for key in ("LC_ALL", "LC_MESSAGES", "LANGUAGE"):
        env.pop(key, None)
    env["LANG"] = "ja_JP.UTF-8"
    result = run(env, "list")
    assert result.returncode == 0, result.stderr
    assert "バンドル調整" in result.stdout
