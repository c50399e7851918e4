"""Errors the engine raises for bad input or an unsolvable network."""


class InputError(ValueError):
    """Bad input, located as precisely as possible.

    ``str(err)`` gives one line: ``file:line: field 'name': problem``.
    """

    def __init__(self, message, path=None, line=None, field=None):
        self.path = path
        self.line = line
        self.field = field
        self.problem = message
        where = ""
        if path is not None:
            where = str(path)
            if line is not None:
                where += ":%d" % line
            where += ": "
        if field is not None:
            where += "field '%s': " % field
        super().__init__(where + message)


class AdjustmentError(RuntimeError):
    """The network cannot be solved (too few rays, singular system...);
    the message names the photo/target at fault."""
