"""HyLEAP: IS-DESPOT-p whose search takes a learned upper bound and rollout policy (methods.md section 5).

The agent is :class:`~hylear_sumo.agents.despot.DespotAgent` (the same belief, model, search, lane
check and turn governor as ``is-despot-p``) with two additions: every ``context_period`` steps it
feeds the real observation (the learners' image and vector, :mod:`hylear_sumo.observation.encoder`)
through the network's CNN + LSTM and hands the context to the node head; and the search's bounds are
the learned ones of :mod:`hylear_sumo.pomdp.learned`. Without a network it is ``is-despot-p``
exactly (the default bounds; the training's first round collects with it).

With ``record`` on it also keeps, at every context step, the training sample of
:mod:`hylear_sumo.learning.hyleap` (observation, real-state features, the root's action values and
the rewards until the next context step); :meth:`finish` closes the episode and returns them.
"""

from __future__ import annotations

import numpy as np
import torch

from hylear_sumo.agents.base import Decision
from hylear_sumo.agents.despot import DespotAgent
from hylear_sumo.agents.options import check_period
from hylear_sumo.observation.encoder import ObservationEncoder, ObservationFeed, ObservationSpec
from hylear_sumo.pomdp.despot import Despot
from hylear_sumo.pomdp.learned import learned_bounds, node_features
from hylear_sumo.pomdp.model import rows_for
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.world import WorldState

VERSION = "2"


class HyLEAPAgent(DespotAgent):
    """See the module docstring. ``cfg``: a HyLEAPConfig; ``net``: a HyLEAPNet in eval mode, or None
    for the default bounds; ``options``: IS-DESPOT's (``discount`` defaults to the config's γ, the
    discount of the values the head learned)."""

    def __init__(
        self, cfg, net, path: str = "astar", options: dict | None = None, *, record: bool = False, loaded=None
    ) -> None:
        super().__init__("hyleap", path, {"discount": cfg.gamma, **(options or {})})
        check_period(cfg, self.options["period"])
        torch.set_num_threads(1)  # one worker per core in a batch
        self.cfg, self.net, self.loaded, self.record = cfg, net, loaded, record
        self.encoder = ObservationEncoder(ObservationSpec(image=cfg.image))
        self.feed = ObservationFeed(self.encoder)
        self.head = None
        if net is not None:
            self.head = net.node_head()
            lower, self.upper = learned_bounds(
                self.head, cfg.rollout_steps, cfg.profiles, cfg.value_margin, cfg.rollout_leaf
            )
            self.despot = Despot(self.search_params, lower=lower, upper=self.upper)

    def describe(self) -> dict:
        out = {"version": f"{super().describe()['version']}+hyleap{VERSION}", "options": super().describe()["options"]}
        if self.loaded is not None:
            m = self.loaded.meta
            out.update(
                checkpoint_hash=self.loaded.checkpoint_hash,
                checkpoint=str(self.loaded.path),
                training_time_s=m.get("training_time_s"),
                env_steps=m.get("env_steps"),
                updates=m.get("updates"),
            )
        return out

    def reset(self, context: EpisodeContext) -> None:
        super().reset(context)
        self.feed.reset(context.network.road_map)
        self._lstm = None
        self._steps = 0
        self._path = None
        self._samples: dict[str, list] = {k: [] for k in ("image", "vector", "features", "q", "action", "reward")}
        self._reward = 0.0

    def act(self, observation: WorldState) -> Decision:
        plan = self.paths.plan(observation)
        self.feed.see(observation, plan.path)
        self._path = plan.path
        if self._steps > 0:
            self._reward += self.feed.last_reward
        context_step = self._steps % self.cfg.context_period == 0
        obs = None
        if context_step and (self.net is not None or self.record):
            obs = self.encoder.encode()
            if self.net is not None:
                with torch.inference_mode():
                    ctx, self._lstm = self.net.context_step(obs, self._lstm)
                self.head.set_context(ctx)
        prev = self._last_action
        decision = self.decide(observation, plan)
        if context_step and self.record:
            self._record(obs, observation, prev, decision)
        self.feed.acted(decision.action)
        self._steps += 1
        return decision

    def _record(self, obs: dict, observation: WorldState, prev: int, decision: Decision) -> None:
        s = self._samples
        if s["action"]:
            s["reward"].append(self._reward)
        self._reward = 0.0
        model = self.last_model  # a decision was made at this step: context_period is a multiple of period
        peds = self.last_peds or []
        rows = rows_for(1, model.s0, observation.ego.speed, prev)
        vel = np.array([p.velocity for p in peds], dtype=float).reshape(-1, 2)
        feats = node_features(model, rows, 0, ped_velocity=vel)[0]
        result = self.last_search
        s["image"].append(obs["image"])
        s["vector"].append(obs["vector"])
        s["features"].append(feats)
        s["q"].append(None if result is None else np.asarray(result.action_lower, dtype=float))
        s["action"].append(int(decision.action))

    def finish(self, final: WorldState) -> dict | None:
        """Close a recorded episode with its final (observed) state: its samples as arrays (None if none)."""
        from hylear_sumo.learning.hyleap import discounted_returns, policy_target

        s = self._samples
        if not s["action"]:
            return None
        self.feed.see(final, self._path)
        s["reward"].append(self._reward + self.feed.last_reward)
        reward = np.asarray(s["reward"], dtype=np.float32)
        targets = [policy_target(q, a, self.cfg.policy_temperature) for q, a in zip(s["q"], s["action"])]
        return {
            "image": np.stack(s["image"]),
            "vector": np.stack(s["vector"]),
            "features": np.stack(s["features"]).astype(np.float32),
            "value_target": discounted_returns(reward, self.options["discount"]).astype(np.float32),
            "policy_target": np.stack(targets).astype(np.float32),
            "reward": reward,
            "searched": np.array([q is not None for q in s["q"]]),
        }
