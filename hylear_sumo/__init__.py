"""hylear-sumo: the HyLEAR benchmark of critical traffic scenarios with pedestrians, on SUMO.

The package's layers follow the data flow and import only downward (``tests/test_layers.py`` checks it):
``config``, ``numerics`` (numpy set to the same floating point on every machine), ``geometry``, ``actions`` and
the checkpoint format ``checkpoint`` (the ground floor)
→ ``scenarios`` (the catalogue) → ``sim`` (the libsumo session, the episode context, the safety checks) →
``parallel`` (the worker processes of the batch runner and of every trainer's collectors) →
``planning`` (paths, tracking and prediction, the risk field) → ``metrics`` and ``observation`` (the trace,
the episode metrics and the benchmark's perceived risk, which is the planner's risk field along the driven
path; what a learner sees and earns) → ``pomdp`` (IS-DESPOT, whose reward is the env's) → the learned
models (``learning``'s networks, policies) → ``agents`` (the named methods) → ``envs`` (the Gymnasium
environments) → ``runner`` (episodes, batches, the store, results files) → ``learning``'s training loops
→ Table 1 (``reporting.table``), the claims and the paper comparison, ``perf``, ``viz`` → ``cli``.
"""

__version__ = "0.1.0"

from hylear_sumo import numerics

numerics.check()  # before apply: a numpy imported earlier cannot be changed any more
numerics.apply()
