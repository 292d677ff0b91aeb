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
bound is the best of IS-DESPOT's open-loop profiles and a rollout of the head's greedy policy for
``rollout_steps`` model steps ended with the head's value. Without a network (``net=None``) the agent
is IS-DESPOT-p itself: the same code with the default bounds.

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
(:mod:`~hylear_sumo.learning.workers`); the learner trains in this process.
"""

from __future__ import annotations

import concurrent.futures as cf
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path

import numpy as np
import torch
import torch.nn.functional as F
from torch import nn

from hylear_sumo.learning.networks import ImageVectorTrunk
from hylear_sumo.observation.encoder import N_ACTIONS, VECTOR_SIZE
from hylear_sumo.observation.image import LEARNER_IMAGE, ImageSpec
from hylear_sumo.pomdp.learned import N_FEATURES

LOSS_COLUMNS = ("value_loss", "policy_kl", "holdout_value_loss", "holdout_policy_kl", "value_mean")
SAMPLE_FIELDS = ("image", "vector", "features", "value_target", "policy_target")
#: updates between two evaluations of the held-out losses
HOLDOUT_PERIOD = 50


@dataclass(frozen=True)
class HyLEAPConfig:
    """Every setting of HyLEAP's network and training (docs/learning.md says why)."""

    image_height: int = LEARNER_IMAGE.height
    """Observation image height, px (the learners' 48 x 48 crop at 0.8 m/px)."""
    image_width: int = LEARNER_IMAGE.width
    """Observation image width, px."""
    image_resolution: float = LEARNER_IMAGE.resolution
    """Metres per pixel of the observation image."""
    image_ego_row: int = LEARNER_IMAGE.ego_row
    """Image row of the ego's centre."""
    image_ped_radius: float = LEARNER_IMAGE.ped_draw_radius
    """Smallest radius a pedestrian is drawn with, m."""
    context_period: int = 5
    """Simulation steps between two context updates (and training samples): 5 = the model's 0.25 s
    step. The planner itself decides every step, as is-despot-p."""
    gamma: float = 0.98
    """Discount per model step of the value targets, and the planner's (IS-DESPOT's default)."""
    features: int = 256
    """Width of the CNN trunk's dense layer."""
    context_size: int = 128
    """LSTM state size: the context of a decision."""
    head_hidden: int = 64
    """Units of each of the node head's two hidden layers."""
    rollout_steps: int = 3
    """Model steps of the learned-policy rollout in a new node's lower bound (then the learned value):
    each costs a model step and a head evaluation over the node's rows (docs/learning.md measures it)."""
    profiles: bool = True
    """Whether a node's lower bound also takes IS-DESPOT's open-loop profiles (the best counts)."""
    value_margin: float = 0.0
    """Added to the learned value before it is cut to the optimistic bound (> 0: more exploration)."""
    policy_temperature: float = 0.005
    """τ of the policy target softmax(Q / τ): root action values differ by about 1e-3 where nothing is
    at stake and by 0.1-1 where a crash is, so the target is near uniform in the first case and near
    one-hot in the second."""
    learning_rate: float = 3e-4
    """Adam step size."""
    value_coef: float = 1.0
    """Weight of the value loss."""
    policy_coef: float = 0.1
    """Weight of the policy loss (the value, the upper bound, matters most to the search)."""
    batch_episodes: int = 8
    """Whole episodes per update (the LSTM runs over each from its start)."""
    grad_clip: float = 1.0
    """Gradient-norm clip."""
    rounds: int = 3
    """Collect -> train rounds; the time budget is split evenly between them."""
    collect_fraction: float = 0.5
    """Share of a round's time spent collecting (the rest trains)."""
    episodes_per_round: int = 0
    """Collected episodes after which a round's collection stops early (0: only its time)."""
    updates_per_round: int = 0
    """Updates after which a round's training stops early (0: only its time)."""
    holdout_every: int = 10
    """Every n-th collected episode is held out of training, for the held-out losses in train.csv."""
    max_decisions: int = 150_000
    """Recorded model steps kept for training (the oldest go first): about 1 GB of images."""
    collectors: int = 2
    """Worker processes that drive the planner's episodes (collection and validation)."""
    threads: int = 1
    """torch threads of the learner."""

    def __post_init__(self) -> None:
        checks = {
            "context_period": self.context_period >= 1,
            "gamma": 0.0 < self.gamma < 1.0,
            "features": self.features >= 1,
            "context_size": self.context_size >= 1,
            "head_hidden": self.head_hidden >= 1,
            "rollout_steps": self.rollout_steps >= 0,
            "policy_temperature": self.policy_temperature > 0,
            "learning_rate": self.learning_rate > 0,
            "value_coef": self.value_coef >= 0,
            "policy_coef": self.policy_coef >= 0,
            "batch_episodes": self.batch_episodes >= 1,
            "grad_clip": self.grad_clip > 0,
            "rounds": self.rounds >= 1,
            "collect_fraction": 0.0 < self.collect_fraction < 1.0,
            "episodes_per_round": self.episodes_per_round >= 0,
            "updates_per_round": self.updates_per_round >= 0,
            "holdout_every": self.holdout_every >= 2,
            "max_decisions": self.max_decisions >= 1,
            "collectors": self.collectors >= 1,
            "threads": self.threads >= 1,
            "image_height": self.image_height >= 36,
            "image_width": self.image_width >= 36,
        }
        bad = [k for k, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"HyLEAPConfig: out of range: {', '.join(f'{k}={getattr(self, k)!r}' for k in bad)}")

    @property
    def image(self) -> ImageSpec:
        return ImageSpec(height=self.image_height, width=self.image_width, resolution=self.image_resolution,
                         ego_row=self.image_ego_row, ped_draw_radius=self.image_ped_radius)  # fmt: skip

    @property
    def decision_period(self) -> int:
        """Steps per training sample (the learned methods' common name for it)."""
        return self.context_period

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict) -> HyLEAPConfig:
        unknown = sorted(set(data) - {f.name for f in fields(cls)})
        if unknown:
            raise ValueError(f"unknown HyLEAP settings: {', '.join(unknown)}")
        return cls(**data)


class NodeHeadMLP:
    """The node head as the search runs it: two ReLU layers and a linear output (value, 3 logits) on a
    node batch's features, the first layer's context part folded into its bias once per decision
    (:meth:`set_context`), so a batch costs three small matrix products over its rows.

    In torch on the process's one thread, not numpy: numpy's OpenBLAS splits even these small products
    over both cores and then waits for the other one, which a training or a worker keeps busy; measured
    in HyLEAP's searches (``perf hyleap``'s states, cProfile), 2.6 ms per call against about 20 µs
    alone, and 66 against 19 ms per search (docs/learning.md)."""

    def __init__(self, w1f, w1c, b1, w2, b2, w3, b3) -> None:
        def t(a):
            return torch.as_tensor(np.ascontiguousarray(a, dtype=np.float32))

        self.w1f, self.w1c, self.b1, self.w2, self.b2, self.w3, self.b3 = map(t, (w1f, w1c, b1, w2, b2, w3, b3))
        if self.w1f.shape[1] != N_FEATURES:
            raise ValueError(f"node head expects {self.w1f.shape[1]} features, the model gives {N_FEATURES}")
        self.w1f_t, self.w2_t, self.w3_t = self.w1f.T.contiguous(), self.w2.T.contiguous(), self.w3.T.contiguous()
        self.bias1 = self.b1.clone()
        self.rows = 0

    @torch.inference_mode()
    def set_context(self, context: np.ndarray | None) -> None:
        if context is None:
            self.bias1 = self.b1.clone()
        else:
            self.bias1 = torch.addmv(self.b1, self.w1c, torch.as_tensor(np.asarray(context, dtype=np.float32)))

    @torch.inference_mode()
    def evaluate(self, features: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
        return NodeHeadMLP(w1[:, c:], w1[:, :c], self.fc1.bias.detach().numpy(), self.fc2.weight.detach().numpy(),
                       self.fc2.bias.detach().numpy(), self.out.weight.detach().numpy(),
                       self.out.bias.detach().numpy())  # fmt: skip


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
        value, logits = self.net(torch.from_numpy(batch["image"]), torch.from_numpy(batch["vector"]),
                                 torch.from_numpy(batch["features"]))  # fmt: skip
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
        return {"value_loss": value_loss.item(), "policy_kl": policy_kl.item(), "value_mean": value_mean.item(),
                **self.last_holdout}  # fmt: skip

    @torch.no_grad()
    def holdout(self, batch: dict) -> dict[str, float]:
        value_loss, policy_kl, _ = self.losses(batch)
        return {"holdout_value_loss": value_loss.item(), "holdout_policy_kl": policy_kl.item()}

    def state_dict(self) -> dict:
        return {"net": self.net.state_dict(), "optimizer": self.optimizer.state_dict(), "updates": self.updates,
                "torch_rng": torch.get_rng_state()}  # fmt: skip

    def policy_state_dict(self) -> dict:
        return {"net": self.net.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["net"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.updates = int(state["updates"])
        torch.set_rng_state(state["torch_rng"])


# --- the recorded episodes ---------------------------------------------------------------------------------
class EpisodeData:
    """The planner's recorded episodes (one dict of arrays per episode, a row per model step), training
    and held-out, in memory; saved in numbered ``.npz`` chunks (no pickle) of the episodes collected
    between two checkpoints."""

    def __init__(self, folder: Path, cfg: HyLEAPConfig) -> None:
        self.folder = Path(folder)
        self.cfg = cfg
        self.train: list[dict] = []
        self.holdout: list[dict] = []
        self.seen = 0

    def __len__(self) -> int:
        return sum(len(e["value_target"]) for e in self.train)

    def add(self, ep: dict) -> None:
        self.seen += 1
        (self.holdout if self.seen % self.cfg.holdout_every == 0 else self.train).append(ep)
        while len(self) > self.cfg.max_decisions and len(self.train) > 1:
            self.train.pop(0)

    def batch(self, rng: np.random.Generator, which: str = "train") -> dict | None:
        pool = self.train if which == "train" else self.holdout
        if not pool:
            return None
        pick = rng.integers(len(pool), size=self.cfg.batch_episodes)
        return pad([pool[i] for i in pick])

    # --- chunks --------------------------------------------------------------------------------------------
    def chunk_path(self, i: int) -> Path:
        return self.folder / f"chunk-{i:05d}.npz"

    def save_chunk(self, i: int, episodes: list[dict]) -> None:
        import os

        self.folder.mkdir(parents=True, exist_ok=True)
        lengths = np.array([len(e["value_target"]) for e in episodes], dtype=np.int64)
        arrays = {k: np.concatenate([e[k] for e in episodes]) for k in SAMPLE_FIELDS}
        tmp = self.folder / f".chunk-{i:05d}.tmp.npz"
        np.savez(tmp, lengths=lengths, **arrays)
        os.replace(tmp, self.chunk_path(i))

    def load_chunks(self, n: int) -> None:
        """Episodes of chunks 0..n-1 (in order); chunks from n on (written after the last checkpoint) go."""
        for i in range(n):
            with np.load(self.chunk_path(i), allow_pickle=False) as d:
                ends = np.cumsum(d["lengths"])
                arrays = {k: d[k] for k in SAMPLE_FIELDS}
            start = 0
            for end in ends:
                self.add({k: v[start:end] for k, v in arrays.items()})
                start = end
        for p in self.folder.glob("chunk-*.npz") if self.folder.exists() else []:
            if int(p.stem.split("-")[1]) >= n:
                p.unlink()


def pad(episodes: list[dict]) -> dict:
    """A batch of whole episodes padded to the longest: (B, T, ...) arrays and length (B,)."""
    t = max(len(e["value_target"]) for e in episodes)
    out = {}
    for k in SAMPLE_FIELDS:
        first = episodes[0][k]
        a = np.zeros((len(episodes), t, *first.shape[1:]), dtype=first.dtype)
        for i, e in enumerate(episodes):
            a[i, : len(e[k])] = e[k]
        out[k] = a
    out["length"] = np.array([len(e["value_target"]) for e in episodes], dtype=np.int64)
    return out


# --- episodes in worker processes --------------------------------------------------------------------------
def worker_setup(cfg_dict: dict, path: str) -> dict:
    from hylear_sumo.sim.session import Session

    return {"cfg": HyLEAPConfig.from_dict(cfg_dict), "path": path, "session": Session(), "agents": {}}


class _LastState:
    """A session that remembers the state of its last step (the episode's final state)."""

    def __init__(self, session) -> None:
        self.session, self.state = session, None

    def step(self, action, path=None):
        self.state = self.session.step(action, path)
        return self.state

    @property
    def done(self) -> bool:
        return self.session.done

    @property
    def last_executed_action(self) -> int:
        return self.session.last_executed_action


def play_episode(agent, session, scene, seed: int = 0):
    """``run_episode``'s episode (the same control loop), also returning the final world state (a
    recording agent's last reward): (trace, metrics dict, final state)."""
    from hylear_sumo.metrics.episode import episode_metrics
    from hylear_sumo.runner.episode import Trace, drive
    from hylear_sumo.sim.context import EpisodeContext

    state = session.reset(scene)
    ctx = EpisodeContext(scene=scene, scenario=session.scenario, seed=int(seed), network=session.world.network,
                         route=session.route, start_s=session.start_s, goal_s=session.goal_s)  # fmt: skip
    agent.reset(ctx)
    wrapped = _LastState(session)
    trace = drive(agent, wrapped, state, Trace(actor_ids=state.actors.ids))
    return trace, episode_metrics(trace).to_dict(), wrapped.state if wrapped.state is not None else state


def worker_episode(worker: dict, job: dict) -> dict:
    """One episode of HyLEAP on ``job["scene"]`` with the job's weights (None: the default bounds);
    returns the episode's metrics and, when ``job["record"]``, its training samples."""
    from hylear_sumo.agents.hyleap import HyLEAPAgent
    from hylear_sumo.learning.workers import from_numpy

    t0 = time.monotonic()
    cfg, version = worker["cfg"], job["version"]
    agent = worker["agents"].get(version)
    if agent is None:
        net = None
        if job["weights"] is not None:
            net = HyLEAPNet(cfg)
            net.load_state_dict(from_numpy(job["weights"]))
            net.eval()
        agent = HyLEAPAgent(cfg, net, worker["path"], {})
        worker["agents"] = {version: agent}  # only the newest
    agent.record = bool(job["record"])
    scene = job["scene"]
    _, metrics, final = play_episode(agent, worker["session"], scene, job["seed"])
    out = {"scenario": scene.scenario, "metrics": metrics, "env_steps": int(final.step),
           "wall_s": time.monotonic() - t0, "searches": agent.stats["searches"]}  # fmt: skip
    if job["record"]:
        samples = agent.finish(final.observed())
        if samples is not None:
            out["episode"] = samples
            out["return"] = float(samples["reward"].sum())
    return out


# --- training ------------------------------------------------------------------------------------------------
def train_hyleap(out: str | Path, run, cfg: HyLEAPConfig = HyLEAPConfig(), *, resume: bool = False,
                 progress: bool = True, eval_scenes=None) -> dict:  # fmt: skip
    """Train (or resume) HyLEAP in folder ``out`` in rounds of collect -> train; see the module docstring."""
    from hylear_sumo.learning.train import TrainingRun, summarise, validation_scenes
    from hylear_sumo.learning.workers import EpisodePool, to_numpy
    from hylear_sumo.scenarios.scenes import split_scenes

    algo = HyLEAP(cfg, seed=run.seed)
    tr = TrainingRun(out, run, cfg, algorithm="hyleap", resume=resume, progress=progress, algo=algo, buffer=None,
                     loss_columns=LOSS_COLUMNS,
                     counters={"round": 0, "phase": "collect", "round_episodes": 0, "round_updates": 0,
                               "data_chunks": 0, "rounds_done": 0})  # fmt: skip
    c = tr.counters
    data = EpisodeData(tr.out / "data", cfg)
    data.load_chunks(c["data_chunks"])
    pending: list[dict] = []

    def save_pending() -> None:
        if pending:
            data.save_chunk(c["data_chunks"], pending)
            c["data_chunks"] += 1
            pending.clear()

    tr.before_checkpoint = save_pending
    scenes = split_scenes(run.split)
    if eval_scenes is None:
        eval_scenes = validation_scenes(run.eval_per_scenario)
    round_s = tr.budget_s / cfg.rounds
    pool = EpisodePool(cfg.collectors, worker_setup, (cfg.to_dict(), run.path))
    weights = {"version": None, "state": None}

    def planner_weights(network: bool) -> tuple:
        """The weights the planner drives with: the default bounds, or the latest network."""
        if not network or algo.updates == 0:
            return "default", None
        if weights["version"] != algo.updates:
            weights["version"], weights["state"] = algo.updates, to_numpy(algo.policy_state_dict()["net"])
        return f"u{algo.updates}", weights["state"]

    def job(scene, seed: int, record: bool) -> dict:
        """Collection (``record``) plans with the network from round 1 on; validation always does."""
        version, state = planner_weights(network=not record or c["rounds_done"] > 0)
        return {"scene": scene, "seed": seed, "record": record, "version": version, "weights": state}

    def take(result: dict) -> None:
        c["env_steps"] += result["env_steps"]
        ep = result.get("episode")
        m = result["metrics"]
        tr.episode_ended(result.get("return", 0.0), m["crash"], m["goal"])
        c["round_episodes"] += 1
        if ep is not None:
            c["decisions"] += len(ep["value_target"])
            sample = {k: ep[k] for k in SAMPLE_FIELDS}
            data.add(sample)
            pending.append(sample)

    def validate() -> None:
        t0 = time.monotonic()
        results = pool.map(worker_episode, [job(s, 0, False) for s in eval_scenes])
        tr.record_validation(summarise([(r["scenario"], r["metrics"]) for r in results]), time.monotonic() - t0)

    in_flight: list[cf.Future] = []
    extra: dict = {}
    try:
        while not tr.done() and c["round"] < cfg.rounds:
            r = c["round"]
            if c["phase"] == "collect":
                capped = cfg.episodes_per_round and c["round_episodes"] >= cfg.episodes_per_round
                if capped or tr.elapsed() >= (r + cfg.collect_fraction) * round_s:
                    for f in in_flight:  # the episodes under way finish and count
                        take(f.result())
                    in_flight.clear()
                    c["phase"], c["round_updates"] = "train", 0
                    tr.checkpoint()
                    continue
                want = 2 * cfg.collectors
                if cfg.episodes_per_round:
                    want = min(want, cfg.episodes_per_round - c["round_episodes"] - len(in_flight))
                t0 = time.monotonic()
                while len(in_flight) < max(want, 0):
                    scene = scenes[int(tr.rng.integers(len(scenes)))]
                    seed = run.seed * 1_000_003 + c["round_episodes"] + len(in_flight) + 7919 * r
                    in_flight.append(pool.submit(worker_episode, job(scene, seed, True)))
                done, _ = cf.wait(in_flight, timeout=1.0, return_when=cf.FIRST_COMPLETED)
                for f in done:
                    in_flight.remove(f)
                    take(f.result())
                c["time_env_s"] += time.monotonic() - t0
            else:
                capped = cfg.updates_per_round and c["round_updates"] >= cfg.updates_per_round
                if capped or tr.elapsed() >= (r + 1) * round_s or not data.train:
                    c["rounds_done"] += 1
                    validate()
                    c["round"], c["phase"], c["round_episodes"] = r + 1, "collect", 0
                    tr.checkpoint()
                    continue
                tr.update(1, lambda: data.batch(tr.rng))
                c["round_updates"] += 1
                if c["round_updates"] % HOLDOUT_PERIOD == 1 and data.holdout:
                    algo.last_holdout = algo.holdout(data.batch(tr.rng, "holdout"))
            extra = {"round": c["round"], "phase": c["phase"], "data_decisions": len(data)}
            tr.periodic(lambda: None, extra)
    except KeyboardInterrupt:
        tr.stop_reason = "interrupted"
    in_training = c["phase"] == "train" and c["round"] < cfg.rounds
    if in_training and tr.stop_reason == "time budget":  # the budget's end is the last round's end
        c["rounds_done"] += 1
        c["round"], c["phase"], c["round_episodes"] = c["round"] + 1, "collect", 0
    if c["round"] >= cfg.rounds:
        tr.stop_reason = "rounds done"
    try:
        # a run that ended in a training phase validates the network it has (a finished round did)
        result = tr.finish(validate if in_training else None)
    finally:
        for f in in_flight:
            f.cancel()
        pool.close()
    return result


# --- acting ------------------------------------------------------------------------------------------------
def load_acting(meta: dict, state: dict, path) -> tuple[HyLEAPConfig, HyLEAPNet]:
    from hylear_sumo.learning.checkpoint import CheckpointError, load_into

    try:
        cfg = HyLEAPConfig.from_dict(meta["config"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: bad settings in its metadata ({exc})") from None
    net = HyLEAPNet(cfg)
    load_into(net, state, "net", path)
    return cfg, net.eval()
