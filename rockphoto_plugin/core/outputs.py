"""Writing the results: every output (a folder of files or one file) is
written whole or not at all.  Texts are written to temporary names beside
their final place and moved there only when all of them are complete, so a
failed run never leaves a half-written or mixed result over an earlier good
one.  Missing parent folders are created (as ``mkdir -p``); a file in the way
or a folder that cannot be written is an :class:`InputError` naming the path.

JSON outputs never hold NaN or Infinity (not JSON): a value that is undefined
is written ``null``."""
import contextlib
import json
import math
import os
import shutil
import tempfile

import numpy as np

from .errors import InputError
from .input_paths import special_kind
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, with_templates


def check_output(path, kind="folder", option="--out"):
    """Fail before any computation when ``path`` (``kind`` folder or file,
    given by ``option``) cannot be written: a file where a folder is wanted
    or the reverse, a file in place of a parent folder, or no permission to
    write in the nearest existing folder."""
    target = os.path.abspath(path)
    _refuse_special(path)
    if kind == "folder" and os.path.exists(target) and not os.path.isdir(target):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "is a file, not a folder")),
                         path=path, field=option)
    if kind == "file" and os.path.isdir(target):
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "is a folder, not a file")),
                         path=path, field=option)
    folder = target if kind == "folder" else os.path.dirname(target)
    while not os.path.exists(folder):
        folder = os.path.dirname(folder)
    if not os.path.isdir(folder):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{folder}' is a file, so no folder can be made under it"),
                                 folder=folder),
                         path=path, field=option)
    try:                             # (a trial file: also right for root and read-only mounts)
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "cannot write in the folder '{folder}' ({strerror})"),
                                 folder=folder, strerror=exc.strerror),
                         path=path, field=option) from None


#: real paths of the input files of the running command (see :func:`protecting`)
_PROTECTED = set()


@contextlib.contextmanager
def protecting(paths):
    """While the block runs, refuse to write over any of ``paths`` (the input
    files of a command: ``--out .`` beside them must not replace them)."""
    added = {os.path.realpath(p) for p in paths} - _PROTECTED
    _PROTECTED.update(added)
    try:
        yield
    finally:
        _PROTECTED.difference_update(added)


def _refuse_special(path, option="--out"):
    """A FIFO, device or socket where an output goes would be replaced by a
    plain file (``/dev/null`` too, for root): refused."""
    kind = special_kind(path)
    if kind is not None and not os.path.isdir(path):
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "is {kind}: a result would replace it; give the path of a file "
            "or folder"), kind=kind), path=path, field=option)


def _guard(path):
    _refuse_special(path, None)
    if os.path.realpath(path) in _PROTECTED:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the result would overwrite this input file: give another "
                                 "output")),
                         path=path)


def _mkstemp(path):
    """A temporary file beside ``path`` with the permissions of a plain
    ``open`` (mkstemp's are owner-only)."""
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".",
                               dir=os.path.dirname(os.path.abspath(path)))
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    return fd, tmp


def _cannot_write(path, exc):
    return InputError(Message(QT_TRANSLATE_NOOP(
                              "EngineMessages",
                              "cannot write: {value}"),
                              value=exc.strerror or exc), path=path)


def _make_folder(path):
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as exc:
        raise _cannot_write(path, exc) from None


def write_folder(out_dir, files, stale=()):
    """Write {name: text} into ``out_dir`` (created with its parents): all
    texts first under temporary names, then each moved into place.  Files
    named in ``stale`` that an earlier run left and this one does not write
    are removed."""
    for name in files:
        _guard(os.path.join(out_dir, name))
    _make_folder(out_dir)
    tmp_names = []
    try:
        for name, text in files.items():
            fd, tmp = _mkstemp(os.path.join(out_dir, name))
            tmp_names.append((tmp, os.path.join(out_dir, name)))
            with os.fdopen(fd, "w", encoding="utf-8", newline="") as fh:
                fh.write(text)
        for tmp, final in tmp_names:
            os.replace(tmp, final)
        for name in stale:
            if name not in files and os.path.isfile(os.path.join(out_dir, name)):
                os.remove(os.path.join(out_dir, name))
    except OSError as exc:
        raise _cannot_write(out_dir, exc) from None
    finally:
        for tmp, _ in tmp_names:
            if os.path.exists(tmp):
                os.remove(tmp)


@contextlib.contextmanager
def atomic_path(path):
    """A temporary path beside ``path`` for a writer that takes a path; moved
    to ``path`` when the block ends without an error, removed otherwise."""
    _guard(path)
    folder = os.path.dirname(os.path.abspath(path))
    _make_folder(folder)
    try:
        fd, tmp = _mkstemp(path)
        os.close(fd)
    except OSError as exc:
        raise _cannot_write(path, exc) from None
    try:
        yield tmp
        os.replace(tmp, path)
    except OSError as exc:
        raise _cannot_write(path, exc) from None
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def write_file(path, text):
    """Write one text file atomically (parents created)."""
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline="") as fh:
        fh.write(text)


def _stage_prefix(out_dir):
    return "." + os.path.basename(os.path.abspath(out_dir)) + ".stage-"


def _running(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:                      # (another user's process: it exists)
        return True
    return True


def remove_abandoned_stages(out_dir):
    """Remove the staging folders of ``out_dir`` that a killed run (its
    process gone) left behind; those of a run still going are kept."""
    parent = os.path.dirname(os.path.abspath(out_dir))
    prefix = _stage_prefix(out_dir)
    try:
        names = os.listdir(parent)
    except OSError:
        return
    for name in names:
        pid = name[len(prefix):].split(".", 1)[0]
        if name.startswith(prefix) and pid.isdigit() and not _running(int(pid)):
            shutil.rmtree(os.path.join(parent, name), ignore_errors=True)


@contextlib.contextmanager
def staged_folder(out_dir, stale=()):
    """A temporary folder for a job that writes its files one by one; its
    files replace those of ``out_dir`` only when the block ends without an
    error (see :func:`write_folder` for ``stale``).  The folder's name
    carries the process id, so that one left by a killed run is removed by
    the next run into ``out_dir``."""
    parent = os.path.dirname(os.path.abspath(out_dir))
    _make_folder(parent)
    remove_abandoned_stages(out_dir)
    try:
        stage = tempfile.mkdtemp(prefix=_stage_prefix(out_dir) + "%d." % os.getpid(),
                                 dir=parent)
    except OSError as exc:
        raise _cannot_write(out_dir, exc) from None
    try:
        yield stage
        files = {}
        for name in sorted(os.listdir(stage)):
            with open(os.path.join(stage, name), encoding="utf-8", newline="") as fh:
                files[name] = fh.read()
        write_folder(out_dir, files, stale)
    finally:
        shutil.rmtree(stage, ignore_errors=True)


def _plain(o):
    """numpy scalars and arrays as Python values, non-finite floats as None."""
    if isinstance(o, dict):
        return {str(k): _plain(v) for k, v in o.items()}
    if isinstance(o, (list, tuple, np.ndarray)):
        return [_plain(v) for v in o]
    if isinstance(o, (bool, np.bool_)):
        return bool(o)
    if isinstance(o, (int, np.integer)):
        return int(o)
    if isinstance(o, (float, np.floating)):
        return float(o) if math.isfinite(o) else None
    return o


def json_text(data):
    """JSON text of ``data`` (numpy values converted; NaN/Infinity → null)."""
    return json.dumps(_plain(with_templates(data)), indent=2, ensure_ascii=False,
                      allow_nan=False) + "\n"
