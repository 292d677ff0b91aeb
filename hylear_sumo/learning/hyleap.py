"""HyLEAP (Pusse & Klusch, IV 2019): IS-DESPOT on the single hybrid A* path whose new nodes take their
upper bound from a learned value and whose rollouts follow a learned policy (methods.md section 5).

The network, in two parts that run at different rates:

* **context** (once per model step of 0.25 s, on the real observation history): the learners' 48 x 48
  image and scalar vector through the shared CNN trunk, then an LSTM over the episode; its output is
  the decision's context, fixed for the whole tree;
* **node head** (per row of every new node, thousands of times per decision): a 2-layer MLP on the
  context and the node's model state (:func:`hylear_sumo.pomdp.learned.node_features`: the ego's
  speed, cap, distance to go and last action, the model's pedestrians and two nearest vehicles in the
  ego's frame) giving a value and three action logits. The search runs it with the context folded
  into the first layer's bias (:class:`NodeHeadMLP`): a CNN per node would cost about 0.4 ms a row on
  this CPU, three small matrix products cost microseconds.

How the search uses it (:mod:`hylear_sumo.pomdp.learned`): a new node's upper bound is the head's
value, cut to the optimistic time-to-goal value and kept at least the node's lower bound; its lower
bound is the best of IS-DESPOT's open-loop profiles and of rollouts of the head's greedy policy for
``rollout_steps`` model steps, after which each open-loop profile takes over (so it stays a lower
bound). Without a network (``net=None``) the agent is IS-DESPOT-p itself: the same code with the
default bounds.

Training, from the planner's own episodes, in ``rounds``: collect episodes with the current planner
(round 0: the default bounds), then train on everything collected so far, then plan with the new
network and collect again. At every model step of an episode the recorded sample is the observation
(for the context), the real state's node features (observed pedestrian velocities in place of the
hidden intentions), the root's action values and the rewards. The losses, over the valid steps of a
batch of whole episodes:

* value:  ``(V(ctx_t, x_t) − G_t)²`` with ``G_t = Σ_k γ^k r_{t+k}`` the discounted return on the
  model's scale (γ the model's discount per 0.25 s, r the environment's reward summed over the model
  step, as the model's own reward); the tail after a truncation (the 500-step cap) counts 0;
* policy: ``KL(softmax(Q_t / τ) ‖ π(· | ctx_t, x_t))`` with ``Q_t`` the root's action values (the
  search's lower bounds per action); where the search was skipped (nothing in the way: accelerating
  is optimal) the target is the taken action.

Episodes are collected, and validation episodes driven, in ``collectors`` worker processes
(:class:`~hylear_sumo.parallel.ProcessPool`); the learner trains in this process.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from hylear_sumo import config
from hylear_sumo.lazy import lazy_import
from hylear_sumo.learning.configs import IMAGE_RANGES, HyLEAPConfig, ImageConfig  # noqa: F401 (re-exported)
from hylear_sumo.learning.networks import ImageVectorTrunk
from hylear_sumo.observation.encoder import N_ACTIONS, VECTOR_SIZE
from hylear_sumo.pomdp.learned import N_FEATURES

LOSS_COLUMNS = ("value_loss", "policy_kl", "holdout_value_loss", "holdout_policy_kl", "value_mean")
SAMPLE_FIELDS = ("image", "vector", "features", "value_target", "policy_target")
#: updates between two evaluations of the held-out losses
HOLDOUT_PERIOD = 50
#: the node head's hidden widths for which the compiled head (``kernels.head_forward``) was checked to
#: give torch's ``addmm`` bits on this build (tests/test_kernels.py): 8 and odd widths take other orders
COMPILED_WIDTHS = (16, 32, 64, 128)
#: rows from which torch's ``addmm`` sums a hidden layer by FMAs in k order (MKL's kernel); fewer rows
#: take its unfused loop from the bias (measured on this build, tests/test_kernels.py checks it)
TORCH_FUSED_MIN_ROWS = 4

kernels = lazy_import("hylear_sumo.pomdp.kernels")  # numba loads when a search first runs


class NodeHeadMLP:
    """The node head as the search runs it: two ReLU layers and a linear output (value, 3 logits) on a
    node batch's features, the first layer's context part folded into its bias once per decision
    (:meth:`set_context`), so a batch costs three small matrix products over its rows.

    Compiled (``kernels.head_forward``, numba on the calling thread) for batches of at most
    ``config.HEAD_COMPILED_MAX_ROWS`` rows, with torch's bits: the summation orders torch's ``addmm``
    takes on this build for these shapes, checked on the shipped weights and random ones
    (tests/test_kernels.py). Only for the hidden widths checked (:data:`COMPILED_WIDTHS`, one output
    layer of 4); larger batches, any other head, and ``compiled=False`` run :meth:`evaluate_reference`:
    torch on the process's one thread, not numpy (numpy's OpenBLAS splits even these small products
    over both cores and then waits for the other one, which a training or a worker keeps busy; measured
    in HyLEAP's searches (``perf hyleap``'s states, cProfile), 2.6 ms per call against about 20 µs
    alone, and 66 against 19 ms per search (docs/learning.md))."""

    def __init__(self, w1f, w1c, b1, w2, b2, w3, b3, compiled: bool = True) -> None:
        def t(a):
            return torch.as_tensor(np.ascontiguousarray(a, dtype=np.float32))

        self.w1f, self.w1c, self.b1, self.w2, self.b2, self.w3, self.b3 = map(t, (w1f, w1c, b1, w2, b2, w3, b3))
        if self.w1f.shape[1] != N_FEATURES:
            raise ValueError(f"node head expects {self.w1f.shape[1]} features, the model gives {N_FEATURES}")
        self.w1f_t, self.w2_t, self.w3_t = self.w1f.T.contiguous(), self.w2.T.contiguous(), self.w3.T.contiguous()
        widths = (self.w1f.shape[0], self.w2.shape[0], self.w2.shape[1], self.w3.shape[1])
        self.compiled = (
            compiled
            and all(w in COMPILED_WIDTHS for w in widths)
            and self.w1f.shape[0] == self.w2.shape[1]
            and self.w3.shape[0] == 1 + N_ACTIONS
        )
        # the kernel's weights: numpy views of the same float32 tensors (in, out), contiguous
        self._w = (self.w1f_t.numpy(), self.w2_t.numpy(), self.b2.numpy(), self.w3_t.numpy(), self.b3.numpy())
        self.set_context(None)
        self.rows = 0

    @torch.inference_mode()
    def set_context(self, context: np.ndarray | None) -> None:
        if context is None:
            self.bias1 = self.b1.clone()
        else:
            self.bias1 = torch.addmv(self.b1, self.w1c, torch.as_tensor(np.asarray(context, dtype=np.float32)))
        self._bias1 = self.bias1.numpy()

    def evaluate(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if not self.compiled or len(features) > config.HEAD_COMPILED_MAX_ROWS:
            return self.evaluate_reference(features)
        self.rows += len(features)
        x = np.ascontiguousarray(features, dtype=np.float32)
        out = kernels.head_forward(x, *self.kernel_head())
        return out[:, 0].astype(float), out[:, 1:]

    def kernel_head(self) -> tuple | None:
        """The compiled head's arguments after the features (``kernels.head_forward``: the weights, the
        context's bias, the fused-sum row count), or None where the head runs in torch."""
        if not self.compiled:
            return None
        w1, w2, b2, w3, b3 = self._w
        return w1, self._bias1, w2, b2, w3, b3, TORCH_FUSED_MIN_ROWS

    @torch.inference_mode()
    def evaluate_reference(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The head in torch (the compiled :meth:`evaluate`'s reference)."""
        self.rows += len(features)
        x = torch.from_numpy(np.ascontiguousarray(features, dtype=np.float32))
        h = torch.addmm(self.bias1, x, self.w1f_t).clamp_(min=0.0)
        h = torch.addmm(self.b2, h, self.w2_t).clamp_(min=0.0)
        out = torch.addmm(self.b3, h, self.w3_t).numpy()
        return out[:, 0].astype(float), out[:, 1:]


class HyLEAPNet(nn.Module):
    """CNN trunk -> LSTM (the context) and the node head on [context, node features]."""

    def __init__(self, cfg: HyLEAPConfig) -> None:
        super().__init__()
        self.trunk = ImageVectorTrunk(cfg.image.shape, VECTOR_SIZE, cfg.features)
        self.norm = nn.LayerNorm(cfg.features)  # keeps the LSTM's gates out of saturation (as A2C-CADRL-p's)
        self.lstm = nn.LSTM(cfg.features, cfg.context_size, batch_first=True)
        self.fc1 = nn.Linear(cfg.context_size + N_FEATURES, cfg.head_hidden)
        self.fc2 = nn.Linear(cfg.head_hidden, cfg.head_hidden)
        self.out = nn.Linear(cfg.head_hidden, 1 + N_ACTIONS)
        self.context_size = cfg.context_size

    def context(self, image, vector, state=None):
        """Sequences (B, T, ...) from ``state`` (None: an episode's start) -> contexts (B, T, C), state."""
        b, t = image.shape[:2]
        feats = self.trunk(image.reshape(b * t, *image.shape[2:]), vector.reshape(b * t, -1))
        return self.lstm(self.norm(feats).reshape(b, t, -1), state)

    def head(self, context, features):
        h = F.relu(self.fc1(torch.cat([context, features], dim=-1)))
        out = self.out(F.relu(self.fc2(h)))
        return out[..., 0], out[..., 1:]

    def forward(self, image, vector, features):
        ctx, _ = self.context(image, vector)
        return self.head(ctx, features)

    @torch.no_grad()
    def context_step(self, obs: dict, state=None):
        """One model step of the real history: the context (numpy (C,)) and the next LSTM state."""
        image = torch.from_numpy(np.ascontiguousarray(obs["image"]))[None, None]
        vector = torch.from_numpy(np.asarray(obs["vector"], dtype=np.float32))[None, None]
        ctx, state = self.context(image, vector, state)
        return ctx[0, 0].numpy(), state

    def node_head(self) -> NodeHeadMLP:
        """The head for the search (a copy of its weights; the context part of layer 1 split off)."""
        w1 = self.fc1.weight.detach().numpy()
        c = self.context_size
        return NodeHeadMLP(
            w1[:, c:],
            w1[:, :c],
            self.fc1.bias.detach().numpy(),
            self.fc2.weight.detach().numpy(),
            self.fc2.bias.detach().numpy(),
            self.out.weight.detach().numpy(),
            self.out.bias.detach().numpy(),
        )


def discounted_returns(rewards: np.ndarray, gamma: float) -> np.ndarray:
    """G_t = r_t + γ G_{t+1}, G after the last step 0 (a terminal, or a truncation counted as 0)."""
    g = np.zeros(len(rewards))
    acc = 0.0
    for t in range(len(rewards) - 1, -1, -1):  # over one episode's model steps (at most 100)
        acc = float(rewards[t]) + gamma * acc
        g[t] = acc
    return g


def policy_target(q: np.ndarray | None, action: int, temperature: float) -> np.ndarray:
    """softmax(q / τ) over the root's action values, or the taken action where nothing was searched."""
    if q is None:
        out = np.zeros(N_ACTIONS)
        out[int(action)] = 1.0
        return out
    z = (np.asarray(q, dtype=float) - np.max(q)) / temperature
    p = np.exp(z)
    return p / p.sum()


class HyLEAP:
    """The learner: the network, its optimiser and one update (the losses above)."""

    def __init__(self, cfg: HyLEAPConfig, seed: int = 0) -> None:
        torch.manual_seed(seed)
        torch.set_num_threads(cfg.threads)
        self.cfg = cfg
        self.net = HyLEAPNet(cfg)
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=cfg.learning_rate)
        self.updates = 0
        #: the latest held-out losses (train.csv reports them with every update's)
        self.last_holdout = {"holdout_value_loss": float("nan"), "holdout_policy_kl": float("nan")}

    def losses(self, batch: dict) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Value loss, policy KL (means over valid steps) and the mean predicted value."""
        value, logits = self.net(
            torch.from_numpy(batch["image"]), torch.from_numpy(batch["vector"]), torch.from_numpy(batch["features"])
        )
        lengths = torch.from_numpy(batch["length"])
        mask = (torch.arange(value.shape[1])[None, :] < lengths[:, None]).float()
        count = mask.sum()
        target_v = torch.from_numpy(batch["value_target"])
        target_pi = torch.from_numpy(batch["policy_target"])
        value_loss = (((value - target_v) ** 2) * mask).sum() / count
        log_pi = F.log_softmax(logits, dim=-1)
        kl = (target_pi * (torch.log(target_pi.clamp_min(1e-12)) - log_pi)).sum(-1)
        policy_kl = (kl * mask).sum() / count
        return value_loss, policy_kl, (value * mask).sum() / count

    def update(self, batch: dict) -> dict[str, float]:
        value_loss, policy_kl, value_mean = self.losses(batch)
        loss = self.cfg.value_coef * value_loss + self.cfg.policy_coef * policy_kl
        self.optimizer.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(self.net.parameters(), self.cfg.grad_clip)
        self.optimizer.step()
        self.updates += 1
        return {
            "value_loss": value_loss.item(),
            "policy_kl": policy_kl.item(),
            "value_mean": value_mean.item(),
            **self.last_holdout,
        }

    @torch.no_grad()
    def holdout(self, batch: dict) -> dict[str, float]:
        value_loss, policy_kl, _ = self.losses(batch)
        return {"holdout_value_loss": value_loss.item(), "holdout_policy_kl": policy_kl.item()}

    def state_dict(self) -> dict:
        return {
            "net": self.net.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "updates": self.updates,
            "torch_rng": torch.get_rng_state(),
        }

    def policy_state_dict(self) -> dict:
        return {"net": self.net.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["net"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.updates = int(state["updates"])
        torch.set_rng_state(state["torch_rng"])


# --- acting ------------------------------------------------------------------------------------------------
def load_acting(meta: dict, state: dict, path) -> tuple[HyLEAPConfig, HyLEAPNet]:
    from hylear_sumo.checkpoint import CheckpointError, load_into

    try:
        cfg = HyLEAPConfig.from_dict(meta["config"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: bad settings in its metadata ({exc})") from None
    net = HyLEAPNet(cfg)
    load_into(net, state, "net", path)
    return cfg, net.eval()
