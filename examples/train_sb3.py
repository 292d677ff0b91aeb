"""Train a Stable-Baselines3 agent on hylear_sumo/CTS-v0 and report its crash rate.

Small defaults run in about a minute on a laptop core:

    .venv/bin/python examples/train_sb3.py
    .venv/bin/python examples/train_sb3.py --algo dqn --steps 200000 --n-envs 4 --eval-episodes 200

Training draws scenes of the train split (``--scenario`` restricts it); evaluation runs
``--eval-episodes`` scenes drawn from ``--eval-split`` (default: quick, the benchmark's fast subset)
with the deterministic policy, and prints crash, near-miss and goal rates from the env's
``info["metrics"]`` (the same episode metrics as ``hylear-sumo run``). ``--n-envs`` > 1 trains on
that many subprocesses (libsumo runs one simulation per process).
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import numpy as np


def make_env(**kwargs):
    def _thunk():
        return gym.make("hylear_sumo/CTS-v0", **kwargs)

    return _thunk


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--algo", choices=("ppo", "dqn"), default="ppo")
    p.add_argument("--steps", type=int, default=4096, help="training steps")
    p.add_argument("--scenario", nargs="*", default=None, help="training scenarios (default: all of the split)")
    p.add_argument("--path", default="lane", help="path source: lane, astar, hybrid (as registered)")
    p.add_argument("--n-envs", type=int, default=1, help="training envs, each in its own process")
    p.add_argument("--eval-episodes", type=int, default=20)
    p.add_argument("--eval-split", default="quick")
    p.add_argument("--eval-scenario", nargs="*", default=["01", "02", "03", "04", "05", "06", "07", "08", "09"])
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=1, help="torch threads (1 is fastest for small batches)")
    p.add_argument("--save", help="save the trained model here")
    p.add_argument("--json", action="store_true", help="print the evaluation as one JSON object")
    args = p.parse_args(argv)

    import torch
    from stable_baselines3 import DQN, PPO
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    torch.set_num_threads(args.threads)
    train_kwargs = dict(scenario=args.scenario, split="train", path=args.path)
    fns = [make_env(**train_kwargs) for _ in range(args.n_envs)]
    venv = SubprocVecEnv(fns, start_method="spawn") if args.n_envs > 1 else DummyVecEnv(fns)
    venv.seed(args.seed)
    if args.algo == "ppo":
        model = PPO(
            "MultiInputPolicy",
            venv,
            n_steps=max(256 // args.n_envs, 32),
            batch_size=128,
            n_epochs=4,
            seed=args.seed,
            device="cpu",
            verbose=0,
        )
    else:
        model = DQN(
            "MultiInputPolicy",
            venv,
            buffer_size=min(50_000, max(args.steps, 1000)),
            learning_starts=500,
            train_freq=4,
            target_update_interval=1000,
            seed=args.seed,
            device="cpu",
            verbose=0,
        )
    t0 = time.perf_counter()
    model.learn(total_timesteps=args.steps)
    train_s = time.perf_counter() - t0
    venv.close()
    if args.save:
        model.save(args.save)

    env = gym.make("hylear_sumo/CTS-v0", scenario=args.eval_scenario, split=args.eval_split, path=args.path)
    rows = []
    obs, info = env.reset(seed=args.seed + 10_000)
    for _ in range(args.eval_episodes):
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(int(action))
            done = terminated or truncated
        m = info["metrics"]
        rows.append(
            {
                "scene": info["scene_key"],
                "crash": m["crash"],
                "near_miss": m["near_miss"],
                "goal": m["goal"],
                "ttg": m["ttg"],
            }
        )
        obs, info = env.reset()
    env.close()
    crash = float(np.mean([r["crash"] for r in rows]))
    near = float(np.mean([r["near_miss"] for r in rows]))
    goal = float(np.mean([r["goal"] for r in rows]))
    ttgs = [r["ttg"] for r in rows if r["ttg"] is not None]
    result = {
        "algo": args.algo,
        "train_steps": args.steps,
        "train_s": round(train_s, 1),
        "eval_episodes": len(rows),
        "eval_split": args.eval_split,
        "crash_pct": round(100 * crash, 1),
        "near_miss_pct": round(100 * near, 1),
        "goal_pct": round(100 * goal, 1),
        "ttg_s": round(float(np.mean(ttgs)), 2) if ttgs else None,
    }
    if args.json:
        print(json.dumps(result))
    else:
        print(
            f"{args.algo.upper()} trained {args.steps} steps in {train_s:.0f} s; "
            f"evaluated on {len(rows)} {args.eval_split} scenes:"
        )
        print(
            f"  crash {result['crash_pct']:.1f} %  near-miss {result['near_miss_pct']:.1f} %  "
            f"goal {result['goal_pct']:.1f} %  TTG {result['ttg_s']} s"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
