"""Worker processes, one way for everything that runs episodes in parallel: the batch runner's workers,
the trainers' collectors (A2C-CADRL-p, HyLEAP) and HyLEAR's collectors (:mod:`.pool`).

The layer sits right above the simulation: a worker owns a libsumo (one per process) and sends SUMO's
messages to the SUMO log (:mod:`hylear_sumo.sim.logs`), and knows nothing of what its jobs are."""

from hylear_sumo.parallel.pool import Job, ProcessPool, Weights, WorkerFailed, WorkerSettings, prepare_worker

__all__ = ["Job", "ProcessPool", "Weights", "WorkerFailed", "WorkerSettings", "prepare_worker"]
