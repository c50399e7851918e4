"""`make package` builds a zip the QGIS plugin repository accepts."""
import configparser
import shutil
import subprocess
import zipfile

import pytest

from rockphoto_qgis_helpers import PLUGIN_DIR, REPO_ROOT

pytestmark = pytest.mark.skipif(shutil.which("make") is None, reason="make not installed")


@pytest.fixture(scope="module")
def package_zip():
    result = subprocess.run(["make", "-s", "package"], cwd=REPO_ROOT, capture_output=True,
                            text=True, timeout=300, stdin=subprocess.DEVNULL)
    assert result.returncode == 0, result.stdout + result.stderr
    parser = configparser.ConfigParser(interpolation=None)
    parser.read(PLUGIN_DIR.parent / "metadata.txt", encoding="utf-8")
    version = parser["general"]["version"]
    path = REPO_ROOT / "dist" / ("rockphoto_plugin-%s.zip" % version)
    assert path.is_file()
    with zipfile.ZipFile(path) as archive:
        assert archive.testzip() is None
        return {info.filename: info for info in archive.infolist()}, path


def test_single_top_folder(package_zip):
    names, _ = package_zip
    assert {name.split("/", 1)[0] for name in names} == {"rockphoto_plugin"}


def test_required_files_present(package_zip):
    names, _ = package_zip
    for required in ("metadata.txt", "__init__.py", "LICENSE", "resources/icon.png",
                     "plugin.py", "cli.py", "processing/provider.py",
                     "processing/adjust_algorithm.py", "processing/plan_algorithm.py",
                     "core/__init__.py", "core/errors.py", "i18n/rockphoto_ja.qm"):
        assert "rockphoto_plugin/" + required in names, required


def test_every_source_file_is_packaged(package_zip):
    names, _ = package_zip
    for source in PLUGIN_DIR.rglob("*.py"):
        rel = source.relative_to(PLUGIN_DIR)
        if "__pycache__" in rel.parts or "tests" in rel.parts:
            continue
        assert "rockphoto_plugin/" + rel.as_posix() in names, rel


def test_no_bytecode_tests_or_hidden_files(package_zip):
    names, _ = package_zip
    for name in names:
        parts = name.rstrip("/").split("/")
        assert "__pycache__" not in parts, name
        assert not name.endswith((".pyc", ".pyo")), name
        assert "tests" not in parts and not parts[-1].startswith("test_"), name
        assert not any(p.startswith(".") for p in parts), name
        assert not name.endswith(".ts"), name


def test_license_is_gpl2(package_zip):
    _, path = package_zip
    with zipfile.ZipFile(path) as archive:
        text = archive.read("rockphoto_plugin/LICENSE").decode("utf-8")
    assert "GNU GENERAL PUBLIC LICENSE" in text and "Version 2, June 1991" in text


def test_zip_loads_as_plugin_metadata(package_zip, tmp_path):
    _, path = package_zip
    with zipfile.ZipFile(path) as archive:
        archive.extractall(tmp_path)
    parser = configparser.ConfigParser(interpolation=None)
    parser.read(tmp_path / "rockphoto_plugin" / "metadata.txt", encoding="utf-8")
    assert parser["general"]["name"] == "RockPhoto"
    assert (tmp_path / "rockphoto_plugin" / parser["general"]["icon"]).is_file()
