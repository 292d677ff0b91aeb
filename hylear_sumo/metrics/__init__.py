"""The episode measures: crash, near miss, time to goal, comfort, perceived risk and the per-step trace.
Table 1 over many episodes is :mod:`hylear_sumo.reporting`'s."""
