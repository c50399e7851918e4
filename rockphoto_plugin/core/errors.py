"""Errors the engine raises for bad input or an unsolvable network."""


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


class InputError(ValueError):
    """Bad input, located as precisely as possible.

    ``str(err)`` gives one line: ``file:line: field 'name': problem``.
    """

    def __init__(self, message, path=None, line=None, field=None):
        self.path = path
        self.line = line
        self.field = field
        self.problem = message
        super().__init__(location(path, line, field) + message)


class AdjustmentError(RuntimeError):
    """The network cannot be solved (too few rays, singular system...);
    the message names the photo/target at fault."""
