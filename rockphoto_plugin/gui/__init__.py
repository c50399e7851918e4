"""Widgets of the plugin.

For now the GUI is the RockPhoto menu and toolbar, which open Processing dialogs.
"""
