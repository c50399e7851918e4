"""The engine and the command line must not depend on QGIS or Qt."""
import ast
import os
import subprocess
import sys
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
PACKAGE_DIR = REPO_ROOT / "rockphoto_plugin"
CORE_DIR = PACKAGE_DIR / "core"
FORBIDDEN = ("qgis", "PyQt4", "PyQt5", "PyQt6", "PySide2", "PySide6", "sip", "Qt")


def imported_modules(path):
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.lineno, node.module
        elif (isinstance(node, ast.Call) and isinstance(node.func, (ast.Name, ast.Attribute))
              and getattr(node.func, "attr", getattr(node.func, "id", None))
              in ("import_module", "__import__")
              and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)):
            yield node.lineno, node.args[0].value


def test_core_sources_import_no_qt_or_qgis():
    """rockphoto_plugin/core/**, the command modules and cli.py stay Qt-free."""
    files = sorted(CORE_DIR.rglob("*.py"))
    assert files, "no engine sources found"
    files += sorted((PACKAGE_DIR / "commands").rglob("*.py")) + [PACKAGE_DIR / "cli.py",
                                                                PACKAGE_DIR / "__init__.py"]
    offending = []
    for path in files:
        for lineno, module in imported_modules(path):
            if module.split(".")[0] in FORBIDDEN:
                offending.append("%s:%d imports %s" % (path.relative_to(REPO_ROOT), lineno,
                                                       module))
    assert offending == []


def test_import_core_and_cli_loads_no_qgis():
    code = (
        "import sys\n"
        "import rockphoto_plugin, rockphoto_plugin.core, rockphoto_plugin.cli\n"
        "import importlib, pkgutil\n"
        "import rockphoto_plugin.core.errors, rockphoto_plugin.commands\n"
        "for pkg in (rockphoto_plugin.core, rockphoto_plugin.commands):\n"
        "    for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + '.'):\n"
        "        importlib.import_module(info.name)\n"
        "bad = sorted(m for m in sys.modules\n"
        "             if m.split('.')[0] in ('qgis', 'PyQt5', 'PyQt6', 'sip', 'PySide2'))\n"
        "print(','.join(bad))\n"
        "sys.exit(1 if bad else 0)\n"
    )
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO_ROOT)
    result = subprocess.run([sys.executable, "-c", code], cwd=str(REPO_ROOT), env=env,
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, "Qt/QGIS modules loaded: %s %s" % (result.stdout,
                                                                      result.stderr)


def test_cli_help_runs_without_qgis():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO_ROOT)
    result = subprocess.run([sys.executable, "-m", "rockphoto_plugin.cli", "--help"],
                            cwd=str(REPO_ROOT), env=env, capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stderr
    assert "adjust" in result.stdout
