"""The project's own speed measurements (``hylear-sumo perf …``); figures go to docs/benchmarks.md."""
