"""Errors the engine raises for bad input or an unsolvable network."""
from .messages import QT_TRANSLATE_NOOP, Message


def location(path=None, line=None, field=None, field_text="field '{0}': "):
    """The ``file:line: field 'name': `` prefix of a located message
    (``field_text``: how the field is named, e.g. translated)."""
    where = ""
    if path is not None:
        where = str(path)
        if line is not None:
            where += ":%d" % line
        where += ": "
    if field is not None:
        where += field_text.format(field)
    return where


def located(problem, path=None, line=None, field=None):
    """``problem`` (a :class:`~.messages.Message` or text) with its place in
    front, ``file:line: field 'name': problem``, as a Message whose place is
    translated too (the file name and line as they are)."""
    if path is not None:
        path = str(path)
        if line is not None and field is not None:
            return Message(QT_TRANSLATE_NOOP("EngineMessages",
                                             "{path}:{line}: field '{field}': {problem}"),
                           path=path, line=line, field=field, problem=problem)
        if line is not None:
            return Message(QT_TRANSLATE_NOOP("EngineMessages", "{path}:{line}: {problem}"),
                           path=path, line=line, problem=problem)
        if field is not None:
            return Message(QT_TRANSLATE_NOOP("EngineMessages",
                                             "{path}: field '{field}': {problem}"),
                           path=path, field=field, problem=problem)
        return Message(QT_TRANSLATE_NOOP("EngineMessages", "{path}: {problem}"),
                       path=path, problem=problem)
    if field is not None:
        return Message(QT_TRANSLATE_NOOP("EngineMessages", "field '{field}': {problem}"),
                       field=field, problem=problem)
    return problem


class InputError(ValueError):
    """Bad input, located as precisely as possible.

    ``str(err)`` gives one line: ``file:line: field 'name': problem``;
    ``err.problem`` is the problem and ``err.message`` the whole, both
    :class:`~.messages.Message` (translated at the edge).
    """

    def __init__(self, message, path=None, line=None, field=None):
        self.path = path
        self.line = line
        self.field = field
        self.problem = message
        self.message = located(message, path, line, field)
        super().__init__(self.message)

    def __reduce__(self):                  # pickles (process pools) keep the place
        return (type(self), (self.problem, self.path, self.line, self.field))


class AdjustmentError(RuntimeError):
    """The network cannot be solved (too few rays, singular system...);
    the message names the photo/target at fault."""
