"""The engine's feedback protocol: any object with ``progress(fraction,
text)`` (fraction in [0, 1]) and ``is_canceled()``.  :class:`ProgressPart`
maps the progress of one stage into a part of the whole."""


class ProgressPart:
    """Progress of one stage mapped into [start, end] of ``feedback``'s."""

    def __init__(self, feedback, start, end):
        self.f, self.a, self.b = feedback, start, end

    def progress(self, fraction, text=None):
        self.f.progress(self.a + (self.b - self.a) * float(fraction or 0.0), text)

    def is_canceled(self):
        return self.f.is_canceled()
