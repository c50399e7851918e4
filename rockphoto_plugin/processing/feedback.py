"""Adapter from ``QgsProcessingFeedback`` to the engine's feedback protocol.

The engine (``rockphoto_plugin.core``) knows nothing about QGIS; it accepts any
object with ``progress(fraction_0_to_1, text)`` and ``is_canceled() -> bool``.
Its progress texts and log lines are English; both classes here show them
in the user's language (:func:`gui.engine_messages.localize`).
"""
from rockphoto_plugin.gui.engine_messages import localize


class ProcessingFeedbackAdapter:
    """Wrap a ``QgsProcessingFeedback`` (or ``None``) for the engine."""

    def __init__(self, feedback=None):
        self._feedback = feedback
        self._last_text = None

    def progress(self, fraction, text=None):
        """Report progress; ``fraction`` in [0, 1] (clamped), ``text`` optional."""
        if self._feedback is None:
            return
        try:
            value = float(fraction)
        except (TypeError, ValueError):
            value = 0.0
        if value != value:  # NaN
            value = 0.0
        value = min(1.0, max(0.0, value))
        self._feedback.setProgress(100.0 * value)
        if text and text != self._last_text:
            self._feedback.setProgressText(localize(text))
            self._last_text = text

    def is_canceled(self):
        return bool(self._feedback is not None and self._feedback.isCanceled())

    # Optional extras an engine may use if present (not part of the protocol).
    def info(self, text):
        if self._feedback is not None:
            self._feedback.pushInfo(localize(text))

    def warning(self, text):
        if self._feedback is not None:
            self._feedback.pushWarning(localize(text))


class LocalizedFeedback:
    """A ``QgsProcessingFeedback`` handed to engine code that logs through
    ``pushInfo``/``pushWarning``/``setProgressText`` itself (the pipeline):
    those texts are translated, everything else is the feedback's own."""

    def __init__(self, feedback):
        self._feedback = feedback

    def pushInfo(self, text):  # noqa: N802 - QGIS API
        self._feedback.pushInfo(localize(text))

    def pushWarning(self, text):  # noqa: N802 - QGIS API
        self._feedback.pushWarning(localize(text))

    def setProgressText(self, text):  # noqa: N802 - QGIS API
        self._feedback.setProgressText(localize(text))

    def __getattr__(self, name):
        return getattr(self._feedback, name)
