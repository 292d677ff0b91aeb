"""How the decision period and γ weigh the benchmark's rewards: measured on real train-split episodes.

For each (decision period k, γ per decision) the discounted return at the start of episodes is computed
from the env's own reward (``reward_after_step``, summed over each decision's k steps): episodes of
``ttc`` on the astar path that reach the goal, episodes of ``constant`` that crash, and standing still
for ever (the progress penalty at the start, -0.0012 per step, bootstrapped: r·k / (1 − γ)). A learner
can only prefer driving to standing, and braking to crashing, when these values lie clearly apart.

    .venv/bin/python scripts/discount_choice.py [--per-scenario 3]
"""

from __future__ import annotations

import argparse

import numpy as np

from hylear_sumo.agents import make_agent
from hylear_sumo.observation.reward import REWARD, reward_after_step
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.sim.logs import default_log_file, native_stderr_to
from hylear_sumo.sim.session import Session

CHOICES = [(1, 0.99), (1, 0.996), (5, 0.95), (5, 0.98), (5, 0.99), (10, 0.96), (10, 0.98)]


class RewardRecorder:
    """Wraps an agent and records the env's reward of every step from consecutive observations."""

    def __init__(self, agent) -> None:
        self.agent, self.name = agent, agent.name

    def reset(self, context) -> None:
        self.agent.reset(context)
        self.prev, self.prev_action, self.action, self.rewards = None, None, None, []

    def act(self, obs):
        if self.prev is not None:
            self.rewards.append(reward_after_step(self.prev, obs, self.action, self.prev_action)[0])
        d = self.agent.act(obs)
        self.prev, self.prev_action, self.action = obs, self.action, d.action
        return d


def discounted(rewards: list[float], k: int, gamma: float) -> float:
    r = np.asarray(rewards)
    n = int(np.ceil(len(r) / k))
    per_decision = np.array([r[i * k : (i + 1) * k].sum() for i in range(n)])
    return float((gamma ** np.arange(n) * per_decision).sum())


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--per-scenario", type=int, default=3)
    args = ap.parse_args()
    scenes = []
    for sid in ("01", "02", "03", "04", "05", "06", "07", "08", "09"):
        sc = [s for s in split_scenes("train", [sid]) if s.trigger >= 10]
        scenes += [sc[i] for i in np.linspace(0, len(sc) - 1, args.per_scenario).round().astype(int)]
    goal_runs, crash_runs, ttg = [], [], []
    with native_stderr_to(default_log_file()), Session() as session:
        for scene in scenes:
            for name, sink in (("ttc", goal_runs), ("constant", crash_runs)):
                rec = RewardRecorder(make_agent(name, path="astar"))
                res = run_episode(scene, rec, session)
                # the last step's reward: the episode ended there, so act() never saw its outcome
                last = (
                    -(res.trace.speed_before[-1] / REWARD.crash_speed_scale + REWARD.crash_offset)
                    if res.metrics.crash
                    else (REWARD.goal if res.metrics.goal else 0.0)
                )
                rewards = rec.rewards + [last - 0.0]
                if (name == "ttc" and res.metrics.goal) or (name == "constant" and res.metrics.crash):
                    sink.append(rewards)
                    if name == "ttc":
                        ttg.append(res.metrics.ttg)
    print(
        f"{len(goal_runs)} ttc episodes to the goal (mean time to goal {np.mean(ttg):.1f} s), "
        f"{len(crash_runs)} constant episodes that crash, of {len(scenes)} train scenes each"
    )
    print(
        f"{'k':>3} {'γ/decision':>10} {'γ/step':>7} {'horizon s':>9} {'V goal':>8} {'V crash':>8} "
        f"{'V stand':>8} {'goal-stand':>10} {'goal-crash':>10}"
    )
    for k, g in CHOICES:
        vg = np.mean([discounted(r, k, g) for r in goal_runs])
        vc = np.mean([discounted(r, k, g) for r in crash_runs])
        vs = -REWARD.progress_scale * k / (1 - g)
        horizon = 0.05 * k / (1 - g)
        print(
            f"{k:>3} {g:>10.3f} {g ** (1 / k):>7.4f} {horizon:>9.1f} {vg:>8.3f} {vc:>8.3f} {vs:>8.3f} "
            f"{vg - vs:>10.3f} {vg - vc:>10.3f}"
        )


if __name__ == "__main__":
    main()
