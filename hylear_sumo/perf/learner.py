"""``hylear-sumo perf learner``: ms of one NavSAC update and of one greedy decision, side by side.

Both on one core (torch with one thread, as in training), interleaved in rounds so that a change of
machine load hits both alike. The update runs at the default batch on a buffer of random transitions
(the cost does not depend on the pixels); the decision is the network alone (trunk + policy head, batch
1) on the same kind of observation, with the shipped policy's configuration when it is there.
"""

from __future__ import annotations

import platform
import time
from pathlib import Path

import numpy as np
import torch

from hylear_sumo.learning.navsac import NavSAC, NavSACConfig
from hylear_sumo.learning.replay import ReplayBuffer
from hylear_sumo.observation.encoder import VECTOR_SIZE


def _stats(ms: list[float]) -> dict:
    a = np.asarray(ms)
    return {
        "n": int(a.size),
        "mean_ms": round(float(a.mean()), 3),
        "p50_ms": round(float(np.percentile(a, 50)), 3),
        "p95_ms": round(float(np.percentile(a, 95)), 3),
    }


def measure_learner(repeats: int = 200, checkpoint: Path | None = None, rounds: int = 5) -> dict:
    cfg = NavSACConfig()
    source = "default hyperparameters"
    if checkpoint is not None or _shipped() is not None:
        from hylear_sumo.learning.policy import load_policy

        policy = load_policy(checkpoint or _shipped())
        cfg, source = policy.config, str(policy.path)
    torch.set_num_threads(1)
    algo = NavSAC(cfg, seed=0)
    rng = np.random.default_rng(0)
    n = max(cfg.batch_size * 4, 256)
    buf = ReplayBuffer(n, cfg.image.shape, VECTOR_SIZE, seed=0)
    for _ in range(n):
        o = {
            "image": rng.integers(0, 256, cfg.image.shape, dtype=np.uint8),
            "vector": rng.random(VECTOR_SIZE).astype(np.float32),
        }
        buf.add(o, int(rng.integers(3)), float(rng.normal(0, 0.01)), o, bool(rng.random() < 0.02))
    obs = [{"image": buf.image[i], "vector": buf.vector[i]} for i in range(64)]
    for _ in range(5):  # warm-up
        algo.update(buf.sample(cfg.batch_size))
        algo.act(obs[0], greedy=True)
    update_ms, decide_ms = [], []
    per_round = max(repeats // rounds, 1)
    clock = time.perf_counter
    for _ in range(rounds):
        for _ in range(per_round):
            batch = buf.sample(cfg.batch_size)
            t0 = clock()
            algo.update(batch)
            update_ms.append((clock() - t0) * 1e3)
        with torch.inference_mode():
            for i in range(per_round * 10):
                t0 = clock()
                algo.net.greedy(obs[i % len(obs)])
                decide_ms.append((clock() - t0) * 1e3)
    return {
        "machine": platform.processor() or platform.machine(),
        "torch": torch.__version__,
        "threads": torch.get_num_threads(),
        "config": source,
        "image": list(cfg.image.shape),
        "batch_size": cfg.batch_size,
        "update": _stats(update_ms),
        "decision": _stats(decide_ms),
        "ratio_update_to_decision": round(float(np.median(update_ms) / np.median(decide_ms)), 1),
    }


def _shipped() -> Path | None:
    from hylear_sumo.learning.policy import DEFAULT_CHECKPOINTS

    p = DEFAULT_CHECKPOINTS["navsac-p"]
    return p if p.exists() else None


def format_learner(r: dict) -> str:
    u, d = r["update"], r["decision"]
    h, w, _ = r["image"]
    lines = [
        f"NavSAC on one core (torch {r['torch']}, {r['threads']} thread), {h}x{w} image; {r['config']}",
        f"{'what':<34} {'n':>6} {'mean ms':>9} {'p50 ms':>9} {'p95 ms':>9}",
        f"{'update (batch ' + str(r['batch_size']) + ')':<34} {u['n']:>6} {u['mean_ms']:>9.3f} {u['p50_ms']:>9.3f} "
        f"{u['p95_ms']:>9.3f}",
        f"{'greedy decision (network, batch 1)':<34} {d['n']:>6} {d['mean_ms']:>9.3f} {d['p50_ms']:>9.3f} "
        f"{d['p95_ms']:>9.3f}",
        f"update / decision (p50): {r['ratio_update_to_decision']}x",
    ]
    return "\n".join(lines)
