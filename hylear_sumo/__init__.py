"""hylear-sumo: the HyLEAR benchmark of critical traffic scenarios with pedestrians, on SUMO.

The package's folders follow the data flow: ``scenarios`` (the catalogue) → ``sim`` (the libsumo session
and its safety checks) → ``planning`` and ``pomdp`` (paths and speed planning) → ``agents`` (the named
methods) → ``metrics`` → ``runner`` (episodes, batches, the store) → ``cli``; ``envs`` wraps the session as
a Gymnasium environment, ``viz`` draws replays, ``perf`` measures speed.
"""

__version__ = "0.1.0"
