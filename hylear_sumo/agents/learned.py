"""Agents that act with a trained policy: ``navsac-p`` (NavSAC on the single hybrid A* path),
``hylear`` (NavSAC trained by interposed learning, on the hybrid planner's path), ``a2c-cadrl-p``
(A2C with an LSTM on CADRL pedestrian features, on the single hybrid A* path) and ``hyleap``
(IS-DESPOT with learned bounds, :mod:`hylear_sumo.agents.hyleap`).

The agent sees exactly what the policy saw in training: it feeds the same
:class:`~hylear_sumo.observation.encoder.ObservationEncoder` every step with its observed state, its
plan, its own last action and the reward the env would have paid for it, and decides every
``period`` steps (default: the policy's acting period, ``NavSACConfig.act_period``, which its training
validated; for weights without one, the period it was trained with), holding its action in between,
as the env's ``decision_period`` does.
"""

from __future__ import annotations

import torch

from hylear_sumo import config
from hylear_sumo.actions import BRAKE
from hylear_sumo.agents.base import Decision, EpisodeContext
from hylear_sumo.agents.options import AgentError
from hylear_sumo.agents.reference import conflict_time
from hylear_sumo.learning.policy import ALGORITHMS, LoadedPolicy, check_hash, load_policy, resolve_checkpoint
from hylear_sumo.observation.encoder import ObservationEncoder, ObservationFeed, ObservationSpec
from hylear_sumo.planning.paths import make_path_source
from hylear_sumo.sim.world import WorldState


class PolicyAgent:
    """Greedy actions of a trained policy along a path source's path."""

    def __init__(
        self,
        name: str,
        policy: LoadedPolicy,
        path: str,
        keep_observations: bool = False,
        shield_horizon: float | None = None,
        period: int | None = None,
    ) -> None:
        # one core per agent: a batch runs one worker per core, and torch's own threads on top of them
        # oversubscribe the machine (decision times several times longer under load)
        torch.set_num_threads(1)
        self.name = name
        self.policy = policy
        self.paths = make_path_source(path)
        self.path_name = path
        self.encoder = ObservationEncoder(ObservationSpec(image=policy.config.image))
        self.feed = ObservationFeed(self.encoder)
        #: environment steps between decisions: the policy's acting period unless ``period`` says otherwise
        self.period = policy.acting_period if period is None else int(period)
        #: with ``keep_observations``, every observation the policy decided on (for tests and analysis)
        self.observations: list[dict] | None = [] if keep_observations else None
        #: the ttc shield's horizon (s), None without a shield (the paper's method)
        self.shield_horizon = shield_horizon

    def describe(self) -> dict:
        m = self.policy.meta
        options: dict = {"path": self.path_name}
        if self.shield_horizon is not None:
            options.update(shield="ttc", shield_horizon=self.shield_horizon)
        if self.period != self.policy.decision_period:
            options.update(period=self.period)
        return {
            "checkpoint_hash": self.policy.checkpoint_hash,
            "checkpoint": str(self.policy.path),
            "training_time_s": m.get("training_time_s"),
            "env_steps": m.get("env_steps"),
            "updates": m.get("updates"),
            "options": options,
        }

    def reset(self, context: EpisodeContext) -> None:
        self.context = context
        self.paths.reset(context)
        self.feed.reset(context.network.road_map)
        self._action: int | None = None
        self._steps = 0
        if self.observations is not None:
            self.observations.clear()

    def act(self, observation: WorldState) -> Decision:
        plan = self.paths.plan(observation)
        self.feed.see(observation, plan.path)
        if self._steps % self.period == 0:
            obs = self.encoder.encode()
            if self.observations is not None:
                self.observations.append(obs)
            decided = self.choose(obs)
        else:
            decided = self._action
        self._action = decided
        info = plan.trace_info()
        if self.shield_horizon is not None and decided != BRAKE:
            soonest = conflict_time(observation, plan.path, self.shield_horizon)
            shielded = soonest <= self.shield_horizon
            info["shield"] = float(shielded)
            if shielded:
                decided = BRAKE  # this step only: the policy's held action resumes when the conflict clears
        self.feed.acted(decided)
        self._steps += 1
        return Decision(decided, path=plan.path, info=info)

    def choose(self, obs: dict) -> int:
        """The policy's greedy action on a decision step's observation."""
        with torch.inference_mode():
            return self.policy.net.greedy(obs)


class RecurrentPolicyAgent(PolicyAgent):
    """A2C-CADRL-p: the greedy action of a recurrent policy; the LSTM state starts at zero in every
    episode and steps once per decision, as in training."""

    def __init__(
        self,
        name: str,
        policy: LoadedPolicy,
        path: str,
        keep_observations: bool = False,
        shield_horizon: float | None = None,
        period: int | None = None,
    ) -> None:
        from hylear_sumo.learning.a2c import OBSERVATION

        super().__init__(name, policy, path, keep_observations, shield_horizon, period)
        self.encoder = ObservationEncoder(ObservationSpec(parts=OBSERVATION, image=policy.config.image))
        self.feed = ObservationFeed(self.encoder)
        self.state = None

    def reset(self, context: EpisodeContext) -> None:
        super().reset(context)
        self.state = None

    def choose(self, obs: dict) -> int:
        """The greedy action; the LSTM steps once per decision."""
        with torch.inference_mode():
            logits, _, self.state = self.policy.net.step(obs, self.state)
        return int(logits.argmax())


def make_learned(method: str, path: str, checkpoint: str | None = None, weights: str | None = None, **options):
    """A learned method's agent: its trained policy's greedy speed on the path source ``path`` (the
    registry's factory gives the method's default, ``agents/registry.py``).

    ``checkpoint``: a weights file (default: the shipped one); ``weights``: the expected checkpoint hash
    (the benchmark adds it to the method's identity, so that other weights are another method);
    ``options``: HyLEAP's IS-DESPOT options (as for ``is-despot-p``); for the policy methods
    ``shield`` ("none" or "ttc", beyond the paper), ``shield_horizon`` (s) and ``period`` (steps between
    decisions; default the weights' acting period), checked by the schema
    (agents/options.py ``learned_schema``) as every option is."""
    policy = load_policy(resolve_checkpoint(method, checkpoint), ALGORITHMS[method])
    check_weights(policy, weights)
    if method == "hyleap":
        from hylear_sumo.agents.hyleap import HyLEAPAgent

        return HyLEAPAgent(policy.config, policy.net, path, options, loaded=policy)
    shield = options.pop("shield", "none")
    horizon = options.pop("shield_horizon", config.SHIELD_TTC_HORIZON)
    period = options.pop("period", None)
    if options:
        unknown = ", ".join(sorted(options))
        raise AgentError(
            f"{method}: unknown option(s) {unknown}: "
            "it takes path, checkpoint, weights, shield, shield_horizon and period"
        )
    shield_horizon = float(horizon) if shield == "ttc" else None
    cls = RecurrentPolicyAgent if method == "a2c-cadrl-p" else PolicyAgent
    return cls(method, policy, path, shield_horizon=shield_horizon, period=period)


def check_weights(policy: LoadedPolicy, weights: str | None) -> None:
    """``CheckpointError`` unless the loaded weights have the hash ``weights`` asked for (where asked)."""
    check_hash(policy.path, policy.checkpoint_hash, weights)
