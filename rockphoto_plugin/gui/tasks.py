"""One way to run any app job in the background (issue 9).

An app job (:mod:`rockphoto_plugin.app.jobs`) is ``job(request, feedback)``
with a feedback object ``progress(fraction, text)`` / ``is_canceled()``.
:class:`JobTask` wraps one in a :class:`QgsTask`: the job runs in the task
manager's thread, its progress goes to ``setProgress``, its cancel check
to ``isCanceled()``.  The outcome is delivered on the UI thread (from
``QgsTask.finished``, which the task manager calls there)::

    task = run_job(adjust_epoch, AdjustEpochRequest(site, epoch),
                   on_done=show_result, on_error=iface.messageBar().pushWarning...)
    task.succeeded(object)   # the job's result
    task.failed(str)         # one clear line (unexpected errors: + traceback in the log)
    task.cancelled()         # the user cancelled; the job wrote nothing

(The result signal is ``succeeded`` rather than ``finished``: ``finished``
is QgsTask's own virtual method, which this class overrides.)

Each task is kept in a module-level registry until it ends, so that Python
does not collect it (or its feedback) mid-run.  Nothing here touches a widget
from the task's thread.  Once it has ended the task manager deletes the C++
task: read only its Python attributes then (``outcome``, ``result``,
``message``, ``error``), not QgsTask methods.
"""
import logging
import traceback

from qgis.core import Qgis, QgsApplication, QgsMessageLog, QgsTask
from qgis.PyQt.QtCore import QCoreApplication, pyqtSignal

from rockphoto_plugin.app.jobs import Cancelled
from rockphoto_plugin.core.errors import AdjustmentError, InputError

LOG_TAG = "RockPhoto"

#: the tasks that have not ended yet (a Python reference keeps each alive)
_RUNNING = set()


def running_tasks():
    """The JobTasks started by :func:`run_job` that have not ended."""
    return set(_RUNNING)


class TaskFeedback:
    """The app jobs' feedback on a QgsTask: called in the task's thread."""

    def __init__(self, task):
        self._task = task
        self.text = ""

    def progress(self, fraction, text=None):
        try:
            value = 100.0 * min(max(float(fraction), 0.0), 1.0)
        except (TypeError, ValueError):
            value = None
        if value is not None:
            self._task.setProgress(value)     # thread-safe: QgsTask queues the signal
        if text:
            self.text = text                  # a Message keeps its template
            self._task.progressText.emit(self.text)   # queued to the UI thread

    def is_canceled(self):
        return self._task.isCanceled()


class JobTask(QgsTask):
    """``job(request, feedback)`` as a cancelable QgsTask."""

    succeeded = pyqtSignal(object)
    failed = pyqtSignal(str)
    cancelled = pyqtSignal()
    progressText = pyqtSignal(object)

    def __init__(self, job, request, description=""):
        super().__init__(description or getattr(job, "__name__", "job"),
                         QgsTask.CanCancel)
        self.job = job
        self.request = request
        self.feedback = TaskFeedback(self)
        self.result = None
        self.error = None               # the exception the job raised, if any
        self.error_traceback = ""
        self.message = ""               # the one-line message of a failure
        self.outcome = None             # "done", "failed" or "cancelled" once ended

    # --- the task's thread --------------------------------------------------------------
    def run(self):
        try:
            self.result = self.job(self.request, self.feedback)
        except Cancelled as exc:
            self.error = exc
            return False
        except Exception as exc:       # reported on the UI thread in finished()
            self.error = exc
            self.error_traceback = traceback.format_exc()
            return False
        return not self.isCanceled()

    # --- the UI thread ------------------------------------------------------------------
    def finished(self, ok):
        try:
            if ok:
                self.outcome = "done"
                self.succeeded.emit(self.result)
            elif self.isCanceled() or isinstance(self.error, Cancelled):
                self.outcome = "cancelled"
                self.cancelled.emit()
            else:
                self.outcome = "failed"
                self.message = error_message(self.error, self.error_traceback,
                                             self.description())
                self.failed.emit(self.message)
        finally:
            _RUNNING.discard(self)


class EngineLogHandler(logging.Handler):
    """The engine's ``rockphoto`` log (e.g. "read as Shift_JIS") into the
    RockPhoto tab of the QGIS log, translated (QgsMessageLog is thread-safe)."""

    def emit(self, record):
        from .engine_messages import localize
        QgsMessageLog.logMessage(localize(record.msg) if not record.args
                                 else record.getMessage(), LOG_TAG, Qgis.MessageLevel.Info)


def install_log_handler():
    """Route the engine's log to the QGIS log once (returns the handler)."""
    log = logging.getLogger("rockphoto")
    for h in log.handlers:
        if isinstance(h, EngineLogHandler):
            return h
    handler = EngineLogHandler(logging.INFO)
    log.addHandler(handler)
    if log.level == logging.NOTSET or log.level > logging.INFO:
        log.setLevel(logging.INFO)
    return handler


def error_message(exc, trace="", what=""):
    """One line for the user.  The engine's own errors (bad input, a site
    that does not fit, a network that cannot be solved) say what is wrong
    in one line already; anything else is a bug: its type and message, with
    the traceback in the QGIS log."""
    if exc is None:
        return QCoreApplication.translate("JobTask", "The task ended without a result.")
    text = " ".join(str(exc).split()) or type(exc).__name__
    if isinstance(exc, (InputError, AdjustmentError)):
        from .engine_messages import localize
        text = " ".join(localize(exc).split())       # in the user's language, log too
        QgsMessageLog.logMessage("%s: %s" % (what, text) if what else text, LOG_TAG,
                                 Qgis.MessageLevel.Warning)
        return text
    line = QCoreApplication.translate(
        "JobTask", "Unexpected error ({0}): {1} — details in the RockPhoto log").format(
        type(exc).__name__, text)
    QgsMessageLog.logMessage("%s\n%s" % (line, trace or "".join(
        traceback.format_exception(type(exc), exc, exc.__traceback__))), LOG_TAG,
        Qgis.MessageLevel.Critical)
    return line


def _guarded(callback):
    """The callback, with an exception it raises logged (with its traceback)
    instead of reaching Qt, which would abort outside QGIS."""
    def call(*args):
        try:
            callback(*args)
        except Exception as exc:
            error_message(exc, traceback.format_exc())
    return call


def run_job(job, request, on_done=None, on_error=None, description="", on_cancelled=None,
            manager=None):
    """Start ``job(request, feedback)`` in the background; returns the
    :class:`JobTask`.  ``on_done(result)``, ``on_error(message)`` and
    ``on_cancelled()`` are called on the UI thread."""
    task = JobTask(job, request, description)
    if on_done is not None:
        task.succeeded.connect(_guarded(on_done))
    if on_error is not None:
        task.failed.connect(_guarded(on_error))
    if on_cancelled is not None:
        task.cancelled.connect(_guarded(on_cancelled))
    _RUNNING.add(task)
    (manager or QgsApplication.taskManager()).addTask(task)
    return task
