"""Independent jobs (one per photo) on several cores, results in order.

:func:`ordered_map` runs a function over its items in a pool of threads
(OpenCV and numpy release the GIL in their long calls; one copy of the
libraries and no start-up cost: the default) or, on request, of worker
processes started by *spawn* (safe from any thread, the same on every
platform; each process loads its own numpy and OpenCV, ~150 MB).
Processes are not used inside QGIS (its ``sys.executable`` is QGIS itself,
not a Python that could be spawned), in a frozen application, from a
script that a spawned worker would run again, or when the pool cannot
start: threads are used instead.  The result is the same in every case:
each job's result, in the items' order, whatever the order they finish in.
At most ``2 × workers`` jobs are in flight, so a photo's decoded image
lives only in the job that reads it.
"""
import concurrent.futures as cf
from concurrent.futures.process import BrokenProcessPool
import multiprocessing
import os
import signal
import sys
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP

#: kinds of pool of :func:`ordered_map`
MODES = ("thread", "process")

#: default number of workers (also the cap of the default: each worker
#: process holds its own numpy/OpenCV and one photo's work arrays)
MAX_DEFAULT_WORKERS = 4


def default_workers():
    """Workers used when none are asked for: the cores, at most
    :data:`MAX_DEFAULT_WORKERS`."""
    return max(1, min(os.cpu_count() or 1, MAX_DEFAULT_WORKERS))


def check_workers(workers):
    """The worker count to use for ``workers`` (None or 0: the default)."""
    if workers is None or workers == 0:
        return default_workers()
    workers = int(workers)
    if workers < 0:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the number of workers cannot be negative")))
    return workers


def processes_allowed():
    """Whether worker processes can be spawned from this interpreter: not
    inside QGIS or a frozen application, and only when a spawned worker
    would not run the main script again (*spawn* imports the main module
    in each worker: that is safe for rockphoto's own entry points, ``-m``
    modules of packages such as pytest, ``-c`` and the interactive
    interpreter, not for a script of unknown content)."""
    if getattr(sys, "frozen", False) or "qgis" in sys.modules or "qgis.core" in sys.modules:
        return False
    if not os.path.basename(sys.executable or "").lower().startswith("python"):
        return False
    main = sys.modules.get("__main__")
    spec = getattr(main, "__spec__", None)
    if spec is not None and spec.name:
        return spec.name.startswith(SAFE_MAIN)
    return getattr(main, "__file__", None) is None


#: main modules (``python -m``) that spawned workers may import again
SAFE_MAIN = ("rockphoto_plugin.", "pytest", "_pytest")


def ordered_map(fn, items, workers=None, mode="thread"):
    """Yield ``fn(item)`` for each item, in order.  ``workers``: the pool
    size (None: :func:`default_workers`; 1: in the caller); ``mode``:
    ``thread`` or ``process`` (where :func:`processes_allowed`, else
    threads; ``fn`` and the items must then be picklable: a module-level
    function).  An exception raised by ``fn`` reaches the caller when its
    item's turn comes."""
    if mode not in MODES:
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "mode must be one of {value}, not {mode!r}"),
                                 value=", ".join(MODES), mode=mode))
    items = list(items)
    workers = min(check_workers(workers), len(items))
    if workers <= 1:
        for it in items:
            yield fn(it)
        return
    pool = _pool(mode, workers)
    done = 0
    try:
        while done < len(items):
            try:
                for res in _run(pool, fn, items[done:], workers):
                    done += 1
                    yield res
            except BrokenProcessPool:
                if isinstance(pool, cf.ThreadPoolExecutor):
                    raise
                # (a worker could not start or died: the rest in threads)
                pool.shutdown(wait=False, cancel_futures=True)
                pool = _pool("thread", workers)
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _leave_ctrl_c_to_the_caller():
    """Workers ignore Ctrl-C (the terminal sends it to them too): the caller
    stops the run and reports it once, not once per worker."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _pool(mode, workers):
    if mode == "process" and processes_allowed():
        try:
            return cf.ProcessPoolExecutor(workers,
                                          mp_context=multiprocessing.get_context("spawn"),
                                          initializer=_leave_ctrl_c_to_the_caller)
        except (OSError, ValueError, NotImplementedError):
            pass
    return cf.ThreadPoolExecutor(workers, thread_name_prefix="rockphoto")


def _run(pool, fn, items, workers):
    """Results in order, at most ``2 × workers`` jobs submitted ahead."""
    ahead = 2 * workers
    futures = {}
    for i in range(len(items)):
        for j in range(i, min(i + ahead, len(items))):
            if j not in futures:
                futures[j] = pool.submit(fn, items[j])
        yield futures.pop(i).result()
