"""The ``hylear-sumo`` command line."""
