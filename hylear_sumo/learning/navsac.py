"""NavSAC: the paper's discrete soft actor-critic for the speed action (methods.md section 3).

Three losses, as in the paper, plus the entropy weight's own:

* twin Q:   ``Q_i(s, a) -> r + γ · (1 − terminal) · V̄(s')`` with V̄ the slowly updated target of V;
* value:    ``V(s) -> Σ_a π(a|s) · (min_i Q_i(s, a) − α · log π(a|s))``;
* policy:   minimise ``Σ_a π(a|s) · (α · log π(a|s) − min_i Q_i(s, a))``;
* entropy:  ``α`` tuned so that the policy's entropy tends to ``target_entropy_fraction · ln 3``,
  starting small (a fixed α of 1, the paper's implicit value, drowns a reward of about 1e-3 per step:
  shared/spec/cpu-learning.md).

One decision holds its action for ``decision_period`` simulation steps (the env's ``decision_period``),
so γ is per decision. A crash or the goal is terminal; the 500-step cap is a truncation and bootstraps.
An optional imitation term (cross-entropy of π toward a label action, e.g. a planner's) serves HyLEAR.

All networks share one CNN trunk (:mod:`hylear_sumo.learning.networks`); the policy head reads the
trunk's features without a gradient into the trunk, which the Q and V losses train.
"""

from __future__ import annotations

import copy
import math

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from hylear_sumo.learning.configs import IMAGE_RANGES, ImageConfig, NavSACConfig  # noqa: F401 (re-exported)
from hylear_sumo.learning.networks import Head, ImageVectorTrunk
from hylear_sumo.observation.encoder import N_ACTIONS, VECTOR_SIZE


class NavSACPolicy(nn.Module):
    """What acting needs: the trunk and the policy head (the part of a checkpoint that ships)."""

    def __init__(self, cfg: NavSACConfig) -> None:
        super().__init__()
        self.trunk = ImageVectorTrunk(cfg.image.shape, VECTOR_SIZE, cfg.features)
        self.policy = Head(cfg.features, N_ACTIONS, cfg.head_hidden)

    def logits(self, image: torch.Tensor, vector: torch.Tensor) -> torch.Tensor:
        return self.policy(self.trunk(image, vector))

    @torch.no_grad()
    def greedy(self, obs: dict[str, np.ndarray]) -> int:
        image = torch.from_numpy(np.ascontiguousarray(obs["image"]))[None]
        vector = torch.from_numpy(np.asarray(obs["vector"], dtype=np.float32))[None]
        return int(self.logits(image, vector).argmax(dim=1).item())


class NavSAC:
    """The learner: networks, optimisers and one update (the losses above)."""

    def __init__(self, cfg: NavSACConfig, seed: int = 0) -> None:
        torch.manual_seed(seed)
        torch.set_num_threads(cfg.threads)
        self.cfg = cfg
        self.net = NavSACPolicy(cfg)  # trunk + policy head
        f, h = cfg.features, cfg.head_hidden
        self.q1, self.q2, self.v = Head(f, N_ACTIONS, h), Head(f, N_ACTIONS, h), Head(f, 1, h)
        self.trunk_target = copy.deepcopy(self.net.trunk).requires_grad_(False)
        self.v_target = copy.deepcopy(self.v).requires_grad_(False)
        self.log_alpha = torch.tensor(math.log(cfg.alpha_init), requires_grad=True)
        self.target_entropy = cfg.target_entropy_fraction * math.log(N_ACTIONS)
        params = [*self.net.parameters(), *self.q1.parameters(), *self.q2.parameters(), *self.v.parameters()]
        self.optimizer = torch.optim.Adam(params, lr=cfg.learning_rate)
        self.alpha_optimizer = torch.optim.Adam([self.log_alpha], lr=cfg.alpha_learning_rate)
        self._params = params
        self.updates = 0
        self.sample_generator = torch.Generator().manual_seed(seed)

    @property
    def alpha(self) -> float:
        return float(self.log_alpha.detach().exp())

    # --- acting ---------------------------------------------------------------------------------------------
    @torch.no_grad()
    def act(self, obs: dict[str, np.ndarray], greedy: bool = False) -> int:
        if greedy:
            return self.net.greedy(obs)
        image = torch.from_numpy(np.ascontiguousarray(obs["image"]))[None]
        vector = torch.from_numpy(np.asarray(obs["vector"], dtype=np.float32))[None]
        probs = F.softmax(self.net.logits(image, vector), dim=1)
        return int(torch.multinomial(probs, 1, generator=self.sample_generator).item())

    # --- learning -------------------------------------------------------------------------------------------
    def update(self, batch: dict[str, np.ndarray]) -> dict[str, float]:
        cfg = self.cfg
        image = torch.from_numpy(batch["image"])
        vector = torch.from_numpy(batch["vector"])
        action = torch.from_numpy(batch["action"])
        reward = torch.from_numpy(batch["reward"])
        terminal = torch.from_numpy(batch["terminal"])
        alpha = self.log_alpha.exp().detach()

        features = self.net.trunk(image, vector)
        q1, q2 = self.q1(features), self.q2(features)
        v = self.v(features).squeeze(1)

        # twin Q toward r + γ (1 - terminal) V̄(s')
        with torch.no_grad():
            next_image, next_vector = torch.from_numpy(batch["next_image"]), torch.from_numpy(batch["next_vector"])
            next_features = self.trunk_target(next_image, next_vector)
            v_next = self.v_target(next_features).squeeze(1)
            q_target = reward + cfg.gamma * (1.0 - terminal) * v_next
        q1_a = q1.gather(1, action[:, None]).squeeze(1)
        q2_a = q2.gather(1, action[:, None]).squeeze(1)
        q_loss = F.mse_loss(q1_a, q_target) + F.mse_loss(q2_a, q_target)

        # the categorical policy, on the trunk's features without a gradient into the trunk
        logits = self.net.policy(features.detach())
        log_pi = F.log_softmax(logits, dim=1)
        pi = log_pi.exp()
        q_min = torch.min(q1, q2).detach()
        policy_loss = (pi * (alpha * log_pi - q_min)).sum(dim=1).mean()

        # V toward the soft value of the current policy
        v_target = (pi * (q_min - alpha * log_pi)).sum(dim=1).detach()
        v_loss = F.mse_loss(v, v_target)

        loss = q_loss + v_loss + policy_loss
        imitation = torch.zeros(())
        if cfg.imitation_weight > 0:
            label = torch.from_numpy(batch["label"])
            has = label >= 0
            if bool(has.any()):
                imitation = F.nll_loss(log_pi[has], label[has])
                loss = loss + cfg.imitation_weight * imitation

        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(self._params, cfg.grad_clip)
        self.optimizer.step()

        # the entropy weight: up when the policy's entropy is below the target, down above it
        entropy = -(pi.detach() * log_pi.detach()).sum(dim=1)
        alpha_loss = (self.log_alpha * (entropy - self.target_entropy)).mean()
        self.alpha_optimizer.zero_grad(set_to_none=True)
        alpha_loss.backward()
        self.alpha_optimizer.step()
        if cfg.alpha_min > 0.0:  # a floor keeps the entropy term alive (it fell to 1e-6 without one)
            with torch.no_grad():
                self.log_alpha.clamp_(min=math.log(cfg.alpha_min))

        # the slow V target
        with torch.no_grad():
            for target, source in ((self.trunk_target, self.net.trunk), (self.v_target, self.v)):
                for pt, ps in zip(target.parameters(), source.parameters()):
                    pt.lerp_(ps, cfg.tau)
        self.updates += 1
        return {
            "q_loss": q_loss.item(),
            "v_loss": v_loss.item(),
            "policy_loss": policy_loss.item(),
            "imitation_loss": imitation.item(),
            "alpha": float(alpha),
            "entropy": entropy.mean().item(),
            "q_mean": q_min.mean().item(),
        }

    # --- state ------------------------------------------------------------------------------------------------
    def state_dict(self) -> dict:
        """Everything to resume training (tensors and plain values only: loads with weights_only=True)."""
        return {
            "trunk": self.net.trunk.state_dict(),
            "policy": self.net.policy.state_dict(),
            "q1": self.q1.state_dict(),
            "q2": self.q2.state_dict(),
            "v": self.v.state_dict(),
            "trunk_target": self.trunk_target.state_dict(),
            "v_target": self.v_target.state_dict(),
            "log_alpha": self.log_alpha.detach().clone(),
            "optimizer": self.optimizer.state_dict(),
            "alpha_optimizer": self.alpha_optimizer.state_dict(),
            "updates": self.updates,
            "sample_generator": self.sample_generator.get_state(),
            "torch_rng": torch.get_rng_state(),
        }

    def policy_state_dict(self) -> dict:
        """The acting part only (what ships): trunk and policy head."""
        return {"trunk": self.net.trunk.state_dict(), "policy": self.net.policy.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.trunk.load_state_dict(state["trunk"])
        self.net.policy.load_state_dict(state["policy"])
        for name in ("q1", "q2", "v", "trunk_target", "v_target"):
            getattr(self, name).load_state_dict(state[name])
        with torch.no_grad():
            self.log_alpha.copy_(state["log_alpha"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.alpha_optimizer.load_state_dict(state["alpha_optimizer"])
        self.updates = int(state["updates"])
        self.sample_generator.set_state(state["sample_generator"])
        torch.set_rng_state(state["torch_rng"])
