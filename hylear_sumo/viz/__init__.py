"""Figures: episode replays drawn from above."""
