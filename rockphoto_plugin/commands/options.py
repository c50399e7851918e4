"""Checked types of numeric command-line options (argparse ``type=``): a bad
value is one line ``argument --name: ...`` naming the option."""
import argparse
import math


def _number(text, kind=float):
    try:
        value = kind(text)
    except ValueError:
        raise argparse.ArgumentTypeError("'%s' is not a%s number"
                                         % (text, "n integer" if kind is int else "")) from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError("'%s' is not a finite number" % text)
    return value


def positive(text):
    """A finite number > 0."""
    value = _number(text)
    if not value > 0:
        raise argparse.ArgumentTypeError("must be positive, not %s" % text)
    return value


def non_negative(text):
    """A finite number >= 0."""
    value = _number(text)
    if value < 0:
        raise argparse.ArgumentTypeError("must be 0 or more, not %s" % text)
    return value


def at_least(least):
    """The type of an integer option >= ``least``."""
    def integer(text):
        value = _number(text, int)
        if value < least:
            raise argparse.ArgumentTypeError("must be %d or more, not %s" % (least, text))
        return value
    integer.__name__ = "integer >= %d" % least
    return integer


def probability(text):
    """A number strictly between 0 and 1."""
    value = _number(text)
    if not 0 < value < 1:
        raise argparse.ArgumentTypeError("must lie between 0 and 1 (exclusive), not %s" % text)
    return value


def finite(text):
    """Any finite number."""
    return _number(text)
