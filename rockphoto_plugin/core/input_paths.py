"""Checks on a path before it is read: a named pipe (FIFO), a device such as
``/dev/zero`` or a folder given as an input file would block for ever or
fill the memory; each is refused in one line naming the path."""
import os
import stat

from .errors import InputError
from .messages import QT_TRANSLATE_NOOP, Message

_KINDS = ((stat.S_ISFIFO, Message(QT_TRANSLATE_NOOP("EngineMessages", "a named pipe (FIFO)"))),
          (stat.S_ISCHR, Message(QT_TRANSLATE_NOOP("EngineMessages", "a device"))),
          (stat.S_ISBLK, Message(QT_TRANSLATE_NOOP("EngineMessages", "a device"))),
          (stat.S_ISSOCK, Message(QT_TRANSLATE_NOOP("EngineMessages", "a socket"))),
          (stat.S_ISDIR, Message(QT_TRANSLATE_NOOP("EngineMessages", "a folder"))))


def special_kind(path):
    """What ``path`` is when it exists and is not a regular file (a
    :class:`Message` such as "a named pipe (FIFO)"), else None."""
    try:
        mode = os.stat(path).st_mode
    except (OSError, ValueError):
        return None                       # missing or unreadable: the reader says so
    for test, kind in _KINDS:
        if test(mode):
            return kind
    return None


def check_regular_file(path):
    """InputError naming ``path`` when it is a FIFO, a device, a socket or a
    folder rather than a file (a missing file is left to the reader)."""
    kind = special_kind(path)
    if kind is not None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "is {kind}, not a file: give a file"), kind=kind), path=path)
