"""M2P3 (methods.md 1.3): a conditional-VAE pedestrian path predictor with GRU encoder and decoder.

Architecture as the original: each 2-D offset goes through a 2 -> 128 linear layer with tanh, a GRU
of 256 encodes the 15 past positions (0.05 s apart, as offsets from the last one), a second GRU the
20 future offsets (training only); q(z | past, future) and the prior N(0, I) over a 24-d latent; a
GRU decoder of 256 started from [h_past, z] emits the 20 future offsets, here 0.1 s apart (2 s, the
planner's horizon). Loss = MSE + beta KL, Adam 1e-4 (the original), CPU.

Training data: pedestrian tracks that the train-split scenes generate through the scenario scripts
(``scenarios.scripts``), with varied walking behaviour so that the model cannot memorise the
scripts: per-track speed jitter, a slowly wandering heading, pauses, and hidden-then-seen tracks
(the history starts late and is padded with the first seen position). Held-out validation-split
scenes give the ADE/FDE report beside the Kalman baseline.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.planning.tracking import PedestrianTracker, make_filter

PAST = 15
FUTURE = 20
PAST_DT = config.STEP_LENGTH  # 0.05 s
FUTURE_DT = 0.1
FUTURE_STRIDE = int(round(FUTURE_DT / PAST_DT))
DEFAULT_WEIGHTS = config.M2P3_WEIGHTS
WEIGHTS_DIR = DEFAULT_WEIGHTS.parent


# --- tracks ------------------------------------------------------------------------------------------------
def scene_tracks(scene, rng: np.random.Generator, network_cache: dict, duration: float = 14.0) -> np.ndarray:
    """One pedestrian track (n, 2), 0.05 s apart, of ``scene`` with randomised walking behaviour."""
    from hylear_sumo.scenarios.catalogue import get_scenario
    from hylear_sumo.scenarios.scripts import ScriptedActors
    from hylear_sumo.sim.network import Network

    scenario = get_scenario(scene.scenario)
    if scenario.layout not in network_cache:
        network_cache[scenario.layout] = Network(scenario.layout)
    net = network_cache[scenario.layout]
    key = ("route", scenario.id)
    if key not in network_cache:
        network_cache[key] = net.centre_line(scenario.ego.edges, scenario.ego.lane_index)
    route = network_cache[key]
    spec = scenario.ego
    start_s = route.length - spec.length if spec.end_at_lane_end else spec.start
    anchors = {}
    if scenario.pedestrian.anchor:
        anchors[scenario.pedestrian.anchor] = net.node_xy(scenario.pedestrian.anchor)
    actors = ScriptedActors.for_scene(scenario, scene, route, start_s, anchors)
    ped = actors.pedestrians[0]
    base = ped.speed * float(np.clip(rng.normal(1.0, 0.15), 0.5, 1.5))
    ego_v = float(rng.uniform(4.0, 13.0))
    wander = 0.0
    pause_left = 0
    out = []
    ego_s = start_s
    dt = config.STEP_LENGTH
    for _ in range(int(duration / dt)):
        if pause_left == 0 and rng.random() < 0.004:
            pause_left = int(rng.uniform(0.3, 1.5) / dt)
        jitter = 1.0 + 0.1 * math.sin(len(out) * dt * rng.uniform(0.5, 1.5))
        ped.speed = 0.0 if pause_left > 0 else base * jitter
        pause_left = max(pause_left - 1, 0)
        s_before = ped.s
        ped.step(ego_s, dt)
        wander = 0.97 * wander + rng.normal(0.0, 0.03)
        if ped.triggered and not ped.stopped:
            ped.s = s_before + ped.speed * math.sin(wander) * dt  # heading noise while crossing
        ego_s += ego_v * dt
        x, y, _ = route.to_world(ped.s, ped.lat)
        out.append((x, y))
    return np.array(out)


def windows(track: np.ndarray, rng: np.random.Generator, per_track: int = 24, hidden_prob: float = 0.25):
    """(past (m, PAST, 2), future (m, FUTURE, 2)) offset windows relative to the last past position."""
    need = PAST + FUTURE * FUTURE_STRIDE
    if len(track) < need:
        return np.zeros((0, PAST, 2)), np.zeros((0, FUTURE, 2))
    moving = np.flatnonzero(np.linalg.norm(np.diff(track, axis=0), axis=1) > 1e-4)
    lo = min(max(int(moving[0]) - PAST, 0) if moving.size else 0, len(track) - need)  # around the motion
    starts = rng.integers(lo, len(track) - need + 1, size=per_track)
    pasts, futs = [], []
    for s in starts:
        past = track[s : s + PAST].copy()
        fut = track[s + PAST - 1 + FUTURE_STRIDE : s + PAST + FUTURE * FUTURE_STRIDE : FUTURE_STRIDE]
        if rng.random() < hidden_prob:  # hidden, then seen: only the last k positions were observed
            k = int(rng.integers(1, PAST))
            past[: PAST - k] = past[PAST - k]
        ref = past[-1]
        pasts.append(past - ref)
        futs.append(fut - ref)
    return np.array(pasts), np.array(futs)


def make_dataset(split: str, n_tracks: int, seed: int, per_track: int = 24):
    from hylear_sumo.scenarios.scenes import split_scenes

    rng = np.random.default_rng(seed)
    scenes = [s for s in split_scenes(split) if s.trigger is not None and s.trigger > 0]
    pick = rng.choice(len(scenes), size=min(n_tracks, len(scenes)), replace=False)
    cache: dict = {}
    P, F = [], []
    for i in pick:
        p, f = windows(scene_tracks(scenes[i], rng, cache), rng, per_track)
        P.append(p)
        F.append(f)
    return np.concatenate(P).astype(np.float32), np.concatenate(F).astype(np.float32)


# --- the model ----------------------------------------------------------------------------------------------
def build_model(hidden: int = 256, embed: int = 128, latent: int = 24):
    import torch
    from torch import nn

    class M2P3(nn.Module):
        def __init__(self) -> None:
            super().__init__()
            self.latent = latent
            self.embed_past = nn.Sequential(nn.Linear(2, embed), nn.Tanh())
            self.embed_fut = nn.Sequential(nn.Linear(2, embed), nn.Tanh())
            self.enc_past = nn.GRU(embed, hidden, batch_first=True)
            self.enc_fut = nn.GRU(embed, hidden, batch_first=True)
            self.q = nn.Linear(2 * hidden, 2 * latent)
            self.init_dec = nn.Linear(hidden + latent, hidden)
            self.embed_dec = nn.Sequential(nn.Linear(2, embed), nn.Tanh())
            self.dec = nn.GRUCell(embed, hidden)
            self.out = nn.Linear(hidden, 2)

        def encode_past(self, past):
            _, h = self.enc_past(self.embed_past(past))
            return h[0]

        def decode(self, h_past, z):
            h = torch.tanh(self.init_dec(torch.cat([h_past, z], dim=1)))
            prev = torch.zeros(h_past.shape[0], 2)
            outs = []
            for _ in range(FUTURE):
                h = self.dec(self.embed_dec(prev), h)
                prev = prev + self.out(h)  # offsets accumulate: the output is a displacement
                outs.append(prev)
            return torch.stack(outs, dim=1)

        def forward(self, past, future):
            h_past = self.encode_past(past)
            _, hf = self.enc_fut(self.embed_fut(future))
            mu, logvar = self.q(torch.cat([h_past, hf[0]], dim=1)).chunk(2, dim=1)
            z = mu + torch.randn_like(mu) * torch.exp(0.5 * logvar)
            return self.decode(h_past, z), mu, logvar

        @torch.no_grad()
        def sample(self, past, k: int = 1, mean: bool = False):
            """(k, b, FUTURE, 2) futures; ``mean`` uses z = 0 (the prior's mode) for one estimate."""
            h_past = self.encode_past(past)
            outs = []
            for _ in range(k):
                z = torch.zeros(past.shape[0], self.latent) if mean else torch.randn(past.shape[0], self.latent)
                outs.append(self.decode(h_past, z))
            return torch.stack(outs)

    return M2P3()


@dataclass
class TrainResult:
    losses: list[float]
    weights: Path
    seconds: float
    epochs: int


def train(
    out: Path = DEFAULT_WEIGHTS,
    n_tracks: int = 400,
    epochs: int = 30,
    batch: int = 256,
    lr: float = 1e-4,
    beta: float = 0.01,
    seed: int = 0,
    log=print,
    checkpoint: Path | None = None,
    max_seconds: float | None = None,
    hidden: int = 256,
) -> TrainResult:
    """Train on train-split tracks and write ``out`` (state dict + metadata); resumable from ``checkpoint``."""
    import torch

    torch.manual_seed(seed)
    torch.set_num_threads(1)
    t0 = time.perf_counter()
    model = build_model(hidden=hidden)
    opt = torch.optim.Adam(model.parameters(), lr=lr)
    start_epoch, losses = 0, []
    ckpt = checkpoint or out.with_suffix(".ckpt")
    if ckpt.exists():  # read before the dataset is built: a bad file is one line, not a wasted minute
        start_epoch, losses = _resume(ckpt, model, opt)
        log(f"resumed from {ckpt} at epoch {start_epoch}")
    past, fut = make_dataset("train", n_tracks, seed)
    log(f"dataset: {len(past)} windows from {n_tracks} train-split tracks ({time.perf_counter() - t0:.1f} s)")
    P, F = torch.from_numpy(past), torch.from_numpy(fut)
    gen = torch.Generator().manual_seed(seed)
    epoch = start_epoch
    for epoch in range(start_epoch, epochs):
        perm = torch.randperm(len(P), generator=gen)
        total, n = 0.0, 0
        for i in range(0, len(P), batch):
            idx = perm[i : i + batch]
            pred, mu, logvar = model(P[idx], F[idx])
            mse = ((pred - F[idx]) ** 2).sum(dim=2).mean()
            kl = -0.5 * torch.mean(torch.sum(1 + logvar - mu**2 - logvar.exp(), dim=1))
            loss = mse + beta * kl
            opt.zero_grad()
            loss.backward()
            opt.step()
            total += loss.item() * len(idx)
            n += len(idx)
        losses.append(total / n)
        log(f"epoch {epoch + 1}/{epochs} loss {losses[-1]:.5f} ({time.perf_counter() - t0:.0f} s)")
        torch.save({"model": model.state_dict(), "opt": opt.state_dict(), "epoch": epoch + 1, "losses": losses}, ckpt)
        if max_seconds is not None and time.perf_counter() - t0 > max_seconds:
            log("time limit reached")
            break
    out.parent.mkdir(parents=True, exist_ok=True)
    torch.save(
        {
            "model": model.state_dict(),
            "hidden": hidden,
            "meta": {"epochs": epoch + 1, "losses": losses, "n_tracks": n_tracks, "seed": seed, "beta": beta, "lr": lr},
        },
        out,
    )
    return TrainResult(losses, out, time.perf_counter() - t0, epoch + 1)


def _read(path: Path, keys: tuple[str, ...]) -> dict:
    """A torch file of ours (tensors only: ``weights_only``) with ``keys``; ``CheckpointError`` (one line
    naming the file) for one that is missing, truncated, corrupt or of something else."""
    import torch

    from hylear_sumo.checkpoint import CheckpointError

    if not Path(path).is_file():
        raise CheckpointError(f"{path}: no such weights file")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - torch raises many types for a bad file; all mean the same here
        raise CheckpointError(
            f"{path}: cannot load it ({exc.__class__.__name__}: truncated, corrupt or foreign)"
        ) from None
    missing = [k for k in keys if not isinstance(state, dict) or k not in state]
    if missing:
        raise CheckpointError(f"{path}: not M2P3 weights of hylear-sumo (no {', '.join(missing)})")
    return state


def _fit(module, state, path: Path, what: str) -> None:
    from hylear_sumo.checkpoint import CheckpointError

    try:
        module.load_state_dict(state)
    except (RuntimeError, TypeError, KeyError, ValueError) as exc:
        first = (str(exc).strip().splitlines() or [exc.__class__.__name__])[0][:160]
        raise CheckpointError(f"{path}: its {what} does not fit ({first})") from None


def _resume(ckpt: Path, model, opt) -> tuple[int, list[float]]:
    from hylear_sumo.checkpoint import CheckpointError

    state = _read(ckpt, ("model", "opt", "epoch", "losses"))
    _fit(model, state["model"], ckpt, "model (another --hidden?)")
    _fit(opt, state["opt"], ckpt, "optimiser state")
    try:
        return int(state["epoch"]), [float(x) for x in state["losses"]]
    except (TypeError, ValueError):
        raise CheckpointError(f"{ckpt}: bad epoch or losses in the training checkpoint") from None


def check_resume(out: Path) -> None:
    """``CheckpointError`` if ``out``'s training checkpoint (``.ckpt`` beside it) exists but cannot be
    read as one (the command line calls it before any work)."""
    ckpt = Path(out).with_suffix(".ckpt")
    if ckpt.exists():
        _read(ckpt, ("model", "opt", "epoch", "losses"))


def load(path: Path = DEFAULT_WEIGHTS):
    """The M2P3 model of weights file ``path`` (``CheckpointError``, one line, if it is not one)."""
    from hylear_sumo.checkpoint import CheckpointError

    state = _read(Path(path), ("model",))
    try:
        hidden = int(state.get("hidden", 256))
    except (TypeError, ValueError):
        raise CheckpointError(f"{path}: bad hidden size in the M2P3 weights") from None
    model = build_model(hidden=hidden)
    _fit(model, state["model"], Path(path), "model")
    model.eval()
    return model


def kalman_baseline(past: np.ndarray) -> np.ndarray:
    """Constant-velocity Kalman prediction of each window's future (b, FUTURE, 2)."""
    out = np.zeros((len(past), FUTURE, 2))
    t = np.arange(1, FUTURE + 1) * FUTURE_DT
    for b, window in enumerate(past):
        kf = make_filter(*window[0])
        for p in window[1:]:
            kf.predict()
            kf.update(p)
        x, y, vx, vy = kf.x
        out[b] = np.column_stack([x + vx * t, y + vy * t])
    return out


def evaluate(model, n_tracks: int = 150, seed: int = 1, k: int = 20) -> dict:
    """ADE/FDE (m) on validation-split tracks: M2P3 (z = 0, and best of k samples) and the Kalman baseline."""
    import torch

    past, fut = make_dataset("validation", n_tracks, seed, per_track=8)
    P = torch.from_numpy(past)
    mean = model.sample(P, 1, mean=True)[0].numpy()
    samples = model.sample(P, k).numpy()
    kal = kalman_baseline(past)

    def ade_fde(pred):
        d = np.linalg.norm(pred - fut, axis=-1)
        return float(d.mean()), float(d[:, -1].mean())

    d_s = np.linalg.norm(samples - fut[None], axis=-1)  # (k, b, T)
    best = d_s.mean(axis=2).argmin(axis=0)
    b = np.arange(len(past))
    t0 = time.perf_counter()
    for _ in range(20):
        model.sample(P[:1], 1, mean=True)
    ms = (time.perf_counter() - t0) / 20 * 1e3
    t0 = time.perf_counter()
    for _ in range(20):
        kalman_baseline(past[:1])
    kms = (time.perf_counter() - t0) / 20 * 1e3
    return {
        "windows": int(len(past)),
        "tracks": n_tracks,
        "k": k,
        "m2p3_mean": dict(zip(("ade", "fde"), ade_fde(mean))),
        "m2p3_best_of_k": {"ade": float(d_s.mean(axis=2)[best, b].mean()), "fde": float(d_s[best, b, -1].mean())},
        "kalman": dict(zip(("ade", "fde"), ade_fde(kal))),
        "ms_per_pedestrian": {"m2p3": ms, "kalman": kms},
    }


class M2P3Predictor:
    """The planner's M2P3 predictor: z = 0 futures from each visible pedestrian's last 15 positions."""

    name = "m2p3"

    def __init__(self, weights: Path = DEFAULT_WEIGHTS) -> None:
        self.model = load(weights)
        self.tracker = PedestrianTracker()

    def reset(self) -> None:
        self.tracker.reset()

    def update(self, observation) -> None:
        self.tracker.update(observation)

    def predict(self, horizon: float, dt: float) -> dict[str, np.ndarray]:
        import torch

        ids = list(self.tracker.history)
        if not ids:
            return {}
        pasts, refs = [], []
        for pid in ids:
            h = np.array(self.tracker.history[pid][-PAST:])
            if len(h) < PAST:
                h = np.vstack([np.repeat(h[:1], PAST - len(h), axis=0), h])
            refs.append(h[-1])
            pasts.append(h - h[-1])
        out = self.model.sample(torch.from_numpy(np.array(pasts, dtype=np.float32)), 1, mean=True)[0].numpy()
        n = min(int(round(horizon / FUTURE_DT)), FUTURE)
        return {pid: out[i, :n] + refs[i] for i, pid in enumerate(ids)}


def write_report(metrics: dict, train_result: dict, path: Path) -> None:
    path.write_text(json.dumps({"evaluation": metrics, "training": train_result}, indent=2))
