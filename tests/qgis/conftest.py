"""Fixtures for tests that run in a real, headless QGIS (pytest-qgis 5.x).

pytest-qgis starts ``QgsApplication`` before this file is imported; nothing here
imports modules that use ``qgis.utils.iface`` at module level.
"""
import os
import sys

import pytest

# Processing (the core plugin) lives outside the default sys.path on Debian.
QGIS_PLUGINS_DIR = "/usr/share/qgis/python/plugins"
if os.path.isdir(QGIS_PLUGINS_DIR) and QGIS_PLUGINS_DIR not in sys.path:
    sys.path.append(QGIS_PLUGINS_DIR)

from rockphoto_qgis_helpers import PLUGIN_DIR, REPO_ROOT, process_deferred_deletes  # noqa: E402


@pytest.fixture(scope="module", autouse=True)
def collect_qt_garbage_while_qgis_lives():
    """Each test file's cyclic garbage collected while QGIS still runs: Qt
    wrappers left in reference cycles (a dock's layers, dialogs, tasks) were
    otherwise collected by some later allocation after QGIS had exited —
    a segfault at the end of the session after every test had passed."""
    yield
    import gc

    process_deferred_deletes()
    gc.collect()
    process_deferred_deletes()


def pytest_sessionfinish(session, exitstatus):
    session.config._rockphoto_exitstatus = int(exitstatus)


@pytest.hookimpl(trylast=True)
def pytest_unconfigure(config):
    """Leave without the interpreter's own teardown once pytest is done (its
    summary printed, QGIS exited by pytest-qgis): PyQt/PyQGIS wrappers freed
    in arbitrary order after exitQgis crashed the whole QGIS suite with
    SIGSEGV after every test had passed (as tools/screenshots_window.py
    leaves by os._exit for the same reason).  The exit status is pytest's."""
    status = getattr(config, "_rockphoto_exitstatus", None)
    if status is None:
        return
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)


@pytest.fixture(scope="session")
def repo_root():
    return REPO_ROOT


@pytest.fixture(scope="session")
def plugin_dir():
    return PLUGIN_DIR


@pytest.fixture
def no_rockphoto_provider():
    """Make sure the test starts and ends with no 'rockphoto' provider registered."""
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    if registry.providerById("rockphoto") is not None:
        registry.removeProvider("rockphoto")
    yield registry
    if registry.providerById("rockphoto") is not None:
        registry.removeProvider("rockphoto")


@pytest.fixture
def rockphoto_provider(qgis_processing, no_rockphoto_provider):
    """The 'rockphoto' provider, registered without iface, removed afterwards."""
    from rockphoto_plugin.processing.provider import register_provider

    return register_provider()


@pytest.fixture
def loaded_plugin(qgis_iface, qgis_processing, no_rockphoto_provider):
    """classFactory(qgis_iface) + initGui(); unload() afterwards if the test did not."""
    import rockphoto_plugin

    plugin = rockphoto_plugin.classFactory(qgis_iface)
    plugin.initGui()
    yield plugin
    if plugin.provider is not None or plugin.menu is not None:
        plugin.unload()
    process_deferred_deletes()


from tests.pg_cluster import pg_cluster, pg_database  # noqa: E402,F401  (PostgreSQL fixtures)
