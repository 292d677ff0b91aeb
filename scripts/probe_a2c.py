"""Read out an A2C-CADRL-p policy along greedy episodes: per decision the ego's speed, the nearest
visible pedestrian's CADRL position (m, ego frame), the policy's probabilities and the critic's value.

    PYTHONPATH=. python scripts/probe_a2c.py [WEIGHTS] [--scenarios 04,07,09] [--per-scenario 6]

WEIGHTS: a checkpoint (default: the shipped ``a2c-cadrl-p.pt``); the episodes are the validation
subset's scenes of those scenarios; the last decisions of each crash are printed.
"""

from __future__ import annotations

import argparse

import torch.nn.functional as F

from hylear_sumo.envs import CTSEnv
from hylear_sumo.learning.a2c import OBSERVATION
from hylear_sumo.learning.policy import DEFAULT_CHECKPOINTS, load_policy
from hylear_sumo.observation.encoder import CADRL_POSITION_SCALE
from hylear_sumo.training.run import validation_scenes


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("weights", nargs="?", default=None)
    ap.add_argument("--scenarios", default="04,07,09")
    ap.add_argument("--per-scenario", type=int, default=6)
    ap.add_argument("--last", type=int, default=10, help="decisions shown before a crash")
    args = ap.parse_args()
    policy = load_policy(args.weights or DEFAULT_CHECKPOINTS["a2c-cadrl-p"], "a2c")
    wanted = set(args.scenarios.split(","))
    scenes = [s for s in validation_scenes(args.per_scenario) if s.scenario in wanted]
    env = CTSEnv(
        scenes=scenes,
        path="astar",
        observation=OBSERVATION,
        image=policy.config.image,
        decision_period=policy.config.decision_period,
    )
    for scene in scenes:
        obs, _ = env.reset(seed=0, options={"scene": scene})
        state, rows = None, []
        while True:
            logits, value, state = policy.net.step(obs, state)
            p = F.softmax(logits, 0).numpy()
            ped = obs["pedestrians"][0]
            rows.append(
                f"v {obs['vector'][1] * 13.89:5.1f}  ped {'seen' if ped[5] else '-   '} "
                f"x {ped[0] * CADRL_POSITION_SCALE:5.1f} y {ped[1] * CADRL_POSITION_SCALE:5.1f}  "
                f"pi {p[0]:.2f} {p[1]:.2f} {p[2]:.2f}  V {value:+.2f}"
            )
            obs, _, terminated, truncated, info = env.step(int(p.argmax()))
            if terminated or truncated:
                break
        m = info["metrics"]
        print(scene, "crash" if m["crash"] else "goal" if m["goal"] else "timeout", f"{len(rows)} decisions")
        if m["crash"]:
            print("\n".join("    " + r for r in rows[-args.last :]))
    env.close()


if __name__ == "__main__":
    main()
