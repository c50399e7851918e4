"""Holding off Python's cyclic garbage collector while a file of many rows
is read or written.

Every row read or written makes a few small containers (a list of fields, a
tuple of values); the collector, triggered by their number, walks all the
young ones again and again although they hold only strings and numbers and
form no cycles.  On ROMA's 90,000 observations that doubles the time of
reading and of writing the tables.  Reference counting still frees
everything as usual; only the search for cycles waits until the block ends.
"""
import contextlib
import gc


@contextlib.contextmanager
def gc_paused():
    """Within the block the cyclic collector does not run (it is enabled
    again afterwards if it was enabled before)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()
