"""A HyLEAR / NavSAC policy file on the trainers' validation scenes (108 stratified episodes by default),
with the score that picks ``best.pt``: the same figures as a training run's eval.csv, for weights trained
with another validation set (docs/learning.md, "The layered observation in training"). ``PERIOD``: the
steps between decisions (default: the policy's acting period, as its agent drives).

    PYTHONPATH=. python scripts/validate_policy.py hylear_sumo/learning/weights/hylear.pt [PER_SCENARIO [PERIOD]]
"""

import json
import sys

from hylear_sumo.learning.policy import load_policy
from hylear_sumo.training.run import RunConfig, evaluate, make_cts_env, validation_scenes

checkpoint = sys.argv[1] if len(sys.argv) > 1 else "hylear_sumo/learning/weights/hylear.pt"
per_scenario = int(sys.argv[2]) if len(sys.argv) > 2 else 12
policy = load_policy(checkpoint)
period = int(sys.argv[3]) if len(sys.argv) > 3 else policy.acting_period
path = "astar" if policy.meta.get("method") == "navsac-p" else "hybrid"
env = make_cts_env(RunConfig(path=path), policy.config)
result = evaluate(env, policy.net.greedy, validation_scenes(per_scenario), period)
info = {"checkpoint": str(policy.path), "observation": policy.config.observation, "period": period}
print(json.dumps({**info, **result}))
