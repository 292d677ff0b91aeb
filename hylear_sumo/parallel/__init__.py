"""Worker processes, one way for everything that runs episodes in parallel: the batch runner's workers,
the trainers' collectors (A2C-CADRL-p, HyLEAP, NavSAC-p's when asked) and HyLEAR's collectors
(:mod:`.pool`); and the same pool on a Ray cluster, for the trainers' collectors (:mod:`.ray_pool`, which
also joins the cluster for the batch runner's Ray executor).

The layer sits right above the simulation: a worker owns a libsumo (one per process) and sends SUMO's
messages to the SUMO log (:mod:`hylear_sumo.sim.logs`), and knows nothing of what its jobs are."""

from hylear_sumo.parallel.pool import Job, JobPool, ProcessPool, Weights, WorkerFailed, WorkerSettings, prepare_worker
from hylear_sumo.parallel.ray_pool import EXECUTORS, ExecutorError, RayPool, make_pool

__all__ = [
    "EXECUTORS",
    "ExecutorError",
    "Job",
    "JobPool",
    "ProcessPool",
    "RayPool",
    "Weights",
    "WorkerFailed",
    "WorkerSettings",
    "make_pool",
    "prepare_worker",
]
