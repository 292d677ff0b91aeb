"""The training loops, one module per learner (NavSAC-p, HyLEAR, A2C-CADRL-p, HyLEAP), and the run
bookkeeping they share (``run.py``). They drive the envs, the planners and the runner's episodes; the
networks they train and the agents load live below, in :mod:`hylear_sumo.learning`."""
