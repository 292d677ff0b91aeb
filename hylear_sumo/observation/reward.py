"""The per-step reward of benchmark.md section 7, every constant named here.

Per step, the sum of:

- crash: ``-(v / 13.89 + 0.1)``, terminal; ``v`` is the impact speed (the ego's speed before the step
  in which the crash happened, as the episode metrics report it);
- goal: ``+1``, terminal;
- progress: ``-0.0012 * (d_goal / route_length) ** 0.8``, ``d_goal`` the distance still to go along the
  route (clipped to [0, route length]);
- sidewalk: ``-0.0025`` while part of the footprint is on the sidewalk;
- pointless action: ``-0.001`` for braking at standstill or accelerating at the speed limit (the agent's
  action and the speed before the step);
- switching: ``-0.00005`` for switching away from a previous accelerate or brake (the agent's previous
  action).

This is the original benchmark's reward divided by 1000, with its defects fixed (the hit box uses the
real heading; "previous speed" is the speed, not an action code).
"""

from __future__ import annotations

from dataclasses import dataclass

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE
from hylear_sumo.sim.world import WorldState


@dataclass(frozen=True)
class RewardConfig:
    crash_speed_scale: float = config.SPEED_LIMIT  # m/s, v is divided by this
    crash_offset: float = 0.1
    goal: float = 1.0
    progress_scale: float = 0.0012
    progress_exponent: float = 0.8
    sidewalk: float = 0.0025
    pointless_action: float = 0.001
    switch: float = 0.00005
    #: Below this speed (m/s) the ego counts as standing, within this much of the limit as at it.
    standstill_speed: float = 1e-3
    limit_tolerance: float = 1e-3


REWARD = RewardConfig()
#: The names of the reward terms, as ``info["reward_terms"]`` reports them.
TERMS = ("crash", "goal", "progress", "sidewalk", "pointless_action", "switch")


def step_reward(
    *,
    crash: bool,
    goal: bool,
    impact_speed: float,
    d_goal: float,
    route_length: float,
    on_sidewalk: bool,
    action: int,
    previous_action: int | None,
    speed_before: float,
    cfg: RewardConfig = REWARD,
) -> tuple[float, dict[str, float]]:
    """The step's reward and its terms (for ``info``; every term is present, 0.0 when it does not apply)."""
    terms = dict.fromkeys(TERMS, 0.0)
    if crash:
        terms["crash"] = -(impact_speed / cfg.crash_speed_scale + cfg.crash_offset)
    if goal:
        terms["goal"] = cfg.goal
    frac = min(max(d_goal / route_length, 0.0), 1.0) if route_length > 0 else 0.0
    terms["progress"] = -cfg.progress_scale * frac**cfg.progress_exponent
    if on_sidewalk:
        terms["sidewalk"] = -cfg.sidewalk
    standstill = speed_before <= cfg.standstill_speed
    at_limit = speed_before >= config.SPEED_LIMIT - cfg.limit_tolerance
    if (action == BRAKE and standstill) or (action == ACCELERATE and at_limit):
        terms["pointless_action"] = -cfg.pointless_action
    if previous_action in (ACCELERATE, BRAKE) and action != previous_action:
        terms["switch"] = -cfg.switch
    return float(sum(terms.values())), terms


def reward_after_step(
    before: WorldState, after: WorldState, action: int, previous_action: int | None, cfg: RewardConfig = REWARD
) -> tuple[float, dict[str, float]]:
    """The reward of the step from ``before`` to ``after`` under the agent's ``action``: what the env
    returns and what a policy agent recomputes from its own observations (both see the same fields)."""
    return step_reward(
        crash=after.safety.crash,
        goal=after.goal,
        impact_speed=before.ego.speed,
        d_goal=after.goal_s - after.ego.s,
        route_length=after.goal_s - after.start_s,
        on_sidewalk=after.safety.on_sidewalk,
        action=action,
        previous_action=previous_action,
        speed_before=before.ego.speed,
        cfg=cfg,
    )
