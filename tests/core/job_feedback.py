"""A job feedback that records progress and cancels after a number of steps."""


class Feedback:
    def __init__(self, cancel_after=None):
        self.steps = []
        self.cancel_after = cancel_after

    def progress(self, fraction, text=None):
        self.steps.append((fraction, text))

    def is_canceled(self):
        return self.cancel_after is not None and len(self.steps) >= self.cancel_after
