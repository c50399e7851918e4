"""Widgets of the plugin: the site dock (``dock.py``), the photo view
(``photo_view.py``), the results panel (``results_panel.py``), the task
runner (``tasks.py``), settings, and the engine's messages in the user's
language (``engine_messages.py``).  Widgets hold no logic: they collect a
request for ``rockphoto_plugin.app`` and show its result."""
