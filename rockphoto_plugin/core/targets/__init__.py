"""Targets in photos: detection (seed 4.1.2), ring codes, ArUco markers,
correspondence and scale bars."""
