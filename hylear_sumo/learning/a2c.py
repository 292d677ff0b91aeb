"""A2C-CADRL-p: advantage actor-critic with an LSTM on CADRL-style pedestrian features (methods.md
section 5), on the single hybrid A* path (path source ``astar``).

Input per decision: the learners' bird's-eye image (48 x 48) and the scalar vector (last reward, the
ego's speed, previous action) through the shared CNN trunk, and the CADRL features of the nearest
visible pedestrians (the observation part ``pedestrians``: position and velocity relative to the ego
in its frame, radius, present; Chen et al. 2017) through a small MLP; both feed an LSTM whose state is
the policy's memory over the episode (zero at every episode's start), then an actor (3 logits) and a
critic (the state's value).

The losses, over the valid steps of a batch of whole episodes (means over steps):

* n-step return  ``G_t = Σ_{k<m} γ^k r_{t+k} + γ^m V(s_{t+m})``, ``m = min(n, T − t)``, where
  ``V(s_T)`` is the critic's value of the final observation after a truncation (the 500-step cap)
  and 0 after a crash or the goal (terminal); the critic's values in G carry no gradient;
* advantage      ``A_t = G_t − V(s_t)``;
* actor          ``−log π(a_t | h_t) · A_t`` (A_t without gradient);
* critic         ``½ (G_t − V(s_t))²``, weighted by ``value_coef``;
* entropy bonus  ``−entropy_coef · H(π(· | h_t))``.

Rollouts (synchronous A2C, Mnih et al. 2016): each of ``collectors`` processes
(:class:`~hylear_sumo.parallel.ProcessPool`) drives its own episode and hands over the next
``rollout_decisions`` decisions of it (fewer where the episode ends) with the weights being updated;
one update per round, over every collector's segment; the episodes go on across updates, the LSTM
from the state it had at the segment's start (zero at an episode's start), a segment's last
observation bootstraps its returns as a truncation does. ``rollout_decisions = 0`` is the first
design, kept for comparison: ``episodes_per_update`` whole episodes per update (one update per about
280 decisions; it did not learn to brake in 0.5 h, docs/learning.md).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from hylear_sumo.learning.configs import IMAGE_RANGES, A2CConfig, ImageConfig  # noqa: F401 (re-exported)
from hylear_sumo.learning.networks import ImageVectorTrunk
from hylear_sumo.observation.encoder import CADRL_PEDESTRIANS, N_ACTIONS, PEDESTRIAN_FEATURES, VECTOR_SIZE

OBSERVATION = ("image", "vector", "pedestrians")
LOSS_COLUMNS = ("policy_loss", "value_loss", "entropy", "advantage_abs", "value_mean", "grad_norm")


class A2CNet(nn.Module):
    """CNN trunk (image + vector) and pedestrian MLP -> layer norm -> LSTM -> actor logits and critic value."""

    def __init__(self, cfg: A2CConfig) -> None:
        super().__init__()
        self.trunk = ImageVectorTrunk(cfg.image.shape, VECTOR_SIZE, cfg.features)
        n_ped = CADRL_PEDESTRIANS * len(PEDESTRIAN_FEATURES)
        self.pedestrians = nn.Sequential(nn.Linear(n_ped, cfg.pedestrian_hidden), nn.ReLU())
        # the LSTM's input normalised: unbounded ReLU features saturate its gates (then its output, and the
        # policy, no longer depend on the input: seen on the toy task of tests/test_a2c.py)
        self.norm = nn.LayerNorm(cfg.features + cfg.pedestrian_hidden)
        self.lstm = nn.LSTM(cfg.features + cfg.pedestrian_hidden, cfg.lstm_hidden, batch_first=True)
        self.actor = nn.Linear(cfg.lstm_hidden, N_ACTIONS)
        self.critic = nn.Linear(cfg.lstm_hidden, 1)
        with torch.no_grad():
            self.actor.weight.mul_(0.01)  # the first policy is the initial probabilities, not a random tilt
            self.actor.bias.copy_(torch.log(torch.tensor(cfg.initial_probabilities)))

    def forward(self, image, vector, pedestrians, state=None):
        """Sequences (B, T, ...) from ``state`` (None: zeros, an episode's start) -> logits (B, T, 3),
        values (B, T) and the LSTM state after the last step."""
        b, t = image.shape[:2]
        feats = self.trunk(image.reshape(b * t, *image.shape[2:]), vector.reshape(b * t, -1))
        peds = self.pedestrians(pedestrians.reshape(b * t, -1))
        out, state = self.lstm(self.norm(torch.cat([feats, peds], dim=1)).reshape(b, t, -1), state)
        return self.actor(out), self.critic(out).squeeze(-1), state

    @torch.no_grad()
    def step(self, obs: dict, state=None):
        """One decision from one observation: logits (3,), value, the next LSTM state."""
        image = torch.from_numpy(np.ascontiguousarray(obs["image"]))[None, None]
        vector = torch.from_numpy(np.asarray(obs["vector"], dtype=np.float32))[None, None]
        peds = torch.from_numpy(np.asarray(obs["pedestrians"], dtype=np.float32))[None, None]
        logits, value, state = self(image, vector, peds, state)
        return logits[0, 0], float(value[0, 0]), state


def n_step_returns(rewards, values, lengths, terminal, gamma: float, n: int) -> torch.Tensor:
    """n-step returns of a padded batch: rewards (B, T), values (B, T + 1) where ``values[b, T_b]`` is the
    value of episode b's final observation, lengths (B,) = T_b, terminal (B,) bool. Returns G (B, T),
    zero beyond each episode's end (see the module docstring)."""
    rewards, values = torch.as_tensor(rewards, dtype=torch.float32), torch.as_tensor(values, dtype=torch.float32)
    lengths = torch.as_tensor(lengths, dtype=torch.long)
    terminal = torch.as_tensor(terminal, dtype=torch.bool)
    b, t = rewards.shape
    steps = torch.arange(t)[None, :]
    valid = steps < lengths[:, None]
    g = torch.zeros(b, t)
    for k in range(n):  # over the n look-ahead steps, not over time or episodes
        idx = (steps + k).clamp(max=t - 1)
        inside = (steps + k) < lengths[:, None]
        g = g + (gamma**k) * torch.where(inside, rewards.gather(1, idx.expand(b, t)), torch.zeros(()))
    end = torch.minimum(steps + n, lengths[:, None])  # the state that bootstraps: s_{t+m}
    boot = values.gather(1, end)
    boot = torch.where((end == lengths[:, None]) & terminal[:, None], torch.zeros(()), boot)
    g = g + gamma ** (end - steps).to(torch.float32) * boot
    return torch.where(valid, g, torch.zeros(()))


def returns_and_advantages(rewards, values, lengths, terminal, gamma: float, n: int):
    """(G, A): the n-step returns of :func:`n_step_returns` and the advantages ``A_t = G_t − V(s_t)``,
    both (B, T) and zero beyond each episode's end."""
    g = n_step_returns(rewards, values, lengths, terminal, gamma, n)
    values = torch.as_tensor(values, dtype=torch.float32)
    t = g.shape[1]
    valid = torch.arange(t)[None, :] < torch.as_tensor(lengths)[:, None]
    return g, torch.where(valid, g - values[:, :t], torch.zeros(()))


class A2C:
    """The learner: the network, its optimiser and one update (the losses above)."""

    def __init__(self, cfg: A2CConfig, seed: int = 0) -> None:
        torch.manual_seed(seed)
        torch.set_num_threads(cfg.threads)
        self.cfg = cfg
        self.net = A2CNet(cfg)
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=cfg.learning_rate)
        self.updates = 0

    def update(self, batch: dict) -> dict[str, float]:
        """One update on a padded batch of episodes or segments (:func:`pad_episodes`); a batch with
        ``h0`` and ``c0`` (B, lstm_hidden) starts the LSTM from them (segments), else from zero."""
        cfg = self.cfg
        image, vector = torch.from_numpy(batch["image"]), torch.from_numpy(batch["vector"])
        peds = torch.from_numpy(batch["pedestrians"])
        action, lengths = torch.from_numpy(batch["action"]), torch.from_numpy(batch["length"])
        state = None
        if "h0" in batch:
            state = (torch.from_numpy(batch["h0"])[None], torch.from_numpy(batch["c0"])[None])
        logits, values, _ = self.net(image, vector, peds, state)  # (B, T + 1, 3), (B, T + 1)
        t = action.shape[1]
        g, advantage = returns_and_advantages(
            batch["reward"], values.detach(), lengths, batch["terminal"], cfg.gamma, cfg.n_steps
        )
        mask = (torch.arange(t)[None, :] < lengths[:, None]).float()
        count = mask.sum()
        log_pi = F.log_softmax(logits[:, :t], dim=-1)
        v = values[:, :t]
        log_pi_a = log_pi.gather(2, action[:, :, None]).squeeze(2)
        policy_loss = -(log_pi_a * advantage * mask).sum() / count
        value_loss = 0.5 * (((g - v) ** 2) * mask).sum() / count
        entropy = (-(log_pi.exp() * log_pi).sum(-1) * mask).sum() / count
        loss = policy_loss + cfg.value_coef * value_loss - cfg.entropy_coef * entropy
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        grad_norm = nn.utils.clip_grad_norm_(self.net.parameters(), cfg.grad_clip)
        self.optimizer.step()
        self.updates += 1
        return {
            "policy_loss": policy_loss.item(),
            "value_loss": value_loss.item(),
            "entropy": entropy.item(),
            "advantage_abs": float((advantage.abs() * mask).sum() / count),
            "value_mean": float((v.detach() * mask).sum() / count),
            "grad_norm": float(grad_norm),
        }

    # --- state ------------------------------------------------------------------------------------------------
    def state_dict(self) -> dict:
        return {
            "net": self.net.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "updates": self.updates,
            "torch_rng": torch.get_rng_state(),
        }

    def policy_state_dict(self) -> dict:
        """What acting needs (the whole network: the critic is a few hundred numbers)."""
        return {"net": self.net.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["net"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.updates = int(state["updates"])
        torch.set_rng_state(state["torch_rng"])


def pad_episodes(episodes: Sequence[dict]) -> dict:
    """A batch of whole episodes or segments, padded to the longest: observations (B, T + 1, ...) with
    the final observation at index T_b, actions and rewards (B, T), length (B,), terminal (B,); and the
    LSTM states ``h0``, ``c0`` (B, H) at their starts where the segments carry them."""
    t = max(len(e["action"]) for e in episodes)
    b = len(episodes)

    def pad(key: str, n: int) -> np.ndarray:
        first = episodes[0][key]
        out = np.zeros((b, n, *first.shape[1:]), dtype=first.dtype)
        for i, e in enumerate(episodes):
            out[i, : len(e[key])] = e[key]
        return out

    return {
        "image": pad("image", t + 1),
        "vector": pad("vector", t + 1),
        "pedestrians": pad("pedestrians", t + 1),
        "action": pad("action", t),
        "reward": pad("reward", t),
        "length": np.array([len(e["action"]) for e in episodes], dtype=np.int64),
        "terminal": np.array([e["terminal"] for e in episodes], dtype=bool),
        **({k: np.stack([e[k] for e in episodes]) for k in ("h0", "c0") if k in episodes[0]}),
    }


# --- acting ------------------------------------------------------------------------------------------------
def load_acting(meta: dict, state: dict, path) -> tuple[A2CConfig, A2CNet]:
    """The config and network of an A2C checkpoint (CheckpointError with one line if they do not fit)."""
    from hylear_sumo.checkpoint import CheckpointError, load_into

    try:
        cfg = A2CConfig.from_dict(meta["config"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: bad hyperparameters in its metadata ({exc})") from None
    net = A2CNet(cfg)
    load_into(net, state, "net", path)
    return cfg, net.eval()
