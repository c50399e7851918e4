"""App jobs run as QgsTasks (issue 9): the result reaches the callback on
the UI thread; a job cancelled through its task ends as ``cancelled`` and
writes nothing; an error becomes one line (the traceback of an unexpected
one goes to the QGIS log)."""
import os
import threading
import time

import pytest
from qgis.core import QgsApplication
from qgis.PyQt.QtCore import QThread

from rockphoto_plugin.app.jobs import AdjustEpochRequest, adjust_epoch
from rockphoto_plugin.app.site_store import create_site, import_project_files, open_site
from rockphoto_plugin.core.errors import AdjustmentError
from rockphoto_plugin.gui import tasks as T

from rockphoto_qgis_helpers import REPO_ROOT

EXAMPLE = os.path.join(REPO_ROOT, "examples", "slope")
FILES = [os.path.join(EXAMPLE, n + ".csv") for n in ("cameras", "images", "observations",
                                                     "scalebars")]
EPOCH = "2026-10"


@pytest.fixture
def site_path(tmp_path):
    with create_site(tmp_path / "site.gpkg", "slope") as site:
        import_project_files(site, EPOCH, *FILES[:3], scalebars=FILES[3])
        return site.path


def _wait(task, timeout=30.0):
    from qgis.PyQt.QtTest import QTest
    end = time.monotonic() + timeout
    while task.outcome is None and time.monotonic() < end:
        QTest.qWait(20)
    assert task.outcome is not None, "the task did not end"
    QgsApplication.processEvents()


class _Calls:
    def __init__(self):
        self.calls = []

    def __call__(self, *args):
        self.calls.append((args, QThread.currentThread() is QgsApplication.instance().thread()))


def test_a_job_runs_and_the_callback_gets_the_result_on_the_ui_thread(site_path):
    done, err = _Calls(), _Calls()
    steps = []
    task = T.run_job(adjust_epoch, AdjustEpochRequest(site_path, EPOCH), on_done=done,
                     on_error=err, description="adjust")
    task.progressChanged.connect(steps.append)
    assert task in T.running_tasks()
    _wait(task)
    assert task.outcome == "done" and not err.calls
    [((result,), on_ui_thread)] = done.calls
    assert on_ui_thread
    assert result.summary["converged"] and result.run_id >= 1
    assert task not in T.running_tasks()
    with open_site(site_path) as site:
        assert [r["id"] for r in site.runs(EPOCH)] == [result.run_id]


def test_cancel_through_the_task_writes_nothing(site_path):
    """The job blocks at its first progress report until the test has
    cancelled the task; the adjustment then sees ``is_canceled()``."""
    started, release = threading.Event(), threading.Event()

    def gated_adjust(request, feedback):
        class Gate:
            def progress(self, fraction, text=None):
                feedback.progress(fraction, text)
                if not started.is_set():
                    started.set()
                    release.wait(10)

            def is_canceled(self):
                return feedback.is_canceled()
        return adjust_epoch(request, Gate())

    done, err, cancelled = _Calls(), _Calls(), _Calls()
    task = T.run_job(gated_adjust, AdjustEpochRequest(site_path, EPOCH), on_done=done,
                     on_error=err, on_cancelled=cancelled)
    assert started.wait(10), "the job did not start"
    task.cancel()
    release.set()
    _wait(task)
    assert task.outcome == "cancelled"
    assert cancelled.calls and cancelled.calls[0][1] and not done.calls and not err.calls
    assert task not in T.running_tasks()
    with open_site(site_path) as site:
        assert site.runs(EPOCH) == []


def test_an_engine_error_is_one_line(site_path):
    err = _Calls()
    task = T.run_job(adjust_epoch, AdjustEpochRequest(site_path, "no-such-epoch"),
                     on_error=err)
    _wait(task)
    assert task.outcome == "failed"
    [((message,), on_ui_thread)] = err.calls
    assert on_ui_thread and "\n" not in message and "no epoch 'no-such-epoch'" in message
    assert "Traceback" not in message

    def unsolvable(request, feedback):
        raise AdjustmentError("photo 'IMG_001' sees only 2 targets\n(6 needed)")
    task = T.run_job(unsolvable, None, on_error=err)
    _wait(task)
    assert err.calls[-1][0] == ("photo 'IMG_001' sees only 2 targets (6 needed)",)


def test_an_unexpected_error_is_one_line_and_the_traceback_goes_to_the_log():
    logged = []

    def log(message, tag, level):
        logged.append((message, tag))
    QgsApplication.messageLog().messageReceived.connect(log)
    try:
        def buggy(request, feedback):
            feedback.progress(0.5, "half")
            return {}["missing"]
        err = _Calls()
        task = T.run_job(buggy, None, on_error=err, description="buggy job")
        _wait(task)
        QgsApplication.processEvents()
    finally:
        QgsApplication.messageLog().messageReceived.disconnect(log)
    [((message,), _)] = err.calls
    assert "\n" not in message and "KeyError" in message and "log" in message
    assert any(tag == "RockPhoto" and "Traceback" in m and "buggy" in m for m, tag in logged)


def test_cancel_at_once_and_progress_text(site_path):
    """Cancelled before or as it starts: still ``cancelled``, still nothing
    written, the registry empty again; progress texts reach the UI thread."""
    cancelled = _Calls()
    task = T.run_job(adjust_epoch, AdjustEpochRequest(site_path, EPOCH),
                     on_cancelled=cancelled)
    task.cancel()
    _wait(task)
    assert task.outcome == "cancelled" and len(cancelled.calls) == 1
    assert task not in T.running_tasks()
    with open_site(site_path) as site:
        assert site.runs(EPOCH) == []
    texts = []
    task = T.run_job(adjust_epoch, AdjustEpochRequest(site_path, EPOCH))
    task.progressText.connect(lambda t: texts.append(
        (t, QThread.currentThread() is QgsApplication.instance().thread())))
    _wait(task)
    assert task.outcome == "done" and texts and all(ui for _, ui in texts)
    assert texts[-1][0] == "done"
