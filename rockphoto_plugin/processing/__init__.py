"""Processing provider ``rockphoto`` and its algorithms.

Thin wrappers around ``rockphoto_plugin.core.jobs``.
"""
