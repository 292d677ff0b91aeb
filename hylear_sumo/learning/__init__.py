"""The learned models the agents load: NavSAC (discrete soft actor-critic with a state-value network),
A2C-CADRL's and HyLEAP's networks, their shared image trunk, replay buffer and policies. One module per
algorithm, CleanRL-style: ``navsac.py`` holds its hyperparameters and losses in plain sight. The loops
that train them are in :mod:`hylear_sumo.training`."""
