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


def random_buffer(cfg: NavSACConfig, rng: np.random.Generator) -> ReplayBuffer:
    """A replay buffer of random transitions for ``cfg``'s observation (an update's cost does not depend
    on the pixels), four batches or at least 256."""
    n = max(cfg.batch_size * 4, 256)
    buf = ReplayBuffer(n, cfg.image.shape, VECTOR_SIZE, seed=0)
    for _ in range(n):
        o = {
            "image": rng.integers(0, 256, cfg.image.shape, dtype=np.uint8),
            "vector": rng.random(VECTOR_SIZE).astype(np.float32),
        }
        buf.add(o, int(rng.integers(3)), float(rng.normal(0, 0.01)), o, bool(rng.random() < 0.02))
    return buf


def measure_learner(repeats: int = 200, checkpoint: Path | None = None, rounds: int = 5) -> dict:
    cfg = NavSACConfig()
    source = "default hyperparameters"
    if checkpoint is not None or _shipped() is not None:
        from hylear_sumo.learning.policy import load_policy

        policy = load_policy(checkpoint or _shipped())
        cfg, source = policy.config, str(policy.path)
    torch.set_num_threads(1)
    algo = NavSAC(cfg, seed=0)
    buf = random_buffer(cfg, np.random.default_rng(0))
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


#: The observations ``perf learner --observations`` compares: the learners' default (the layered image)
#: and the RGB picture the weights of before issue 21 read.
OBSERVATION_CONFIGS = {
    "layers": {},
    "rgb": {
        "observation": "rgb",
        "image_height": 48,
        "image_width": 48,
        "image_resolution": 0.8,
        "image_ego_row": 42,
        "image_ped_radius": 0.8,
    },
}


def compare_observations(repeats: int = 200, rounds: int = 5, draws: int = 200) -> dict:
    """ms of one NavSAC update, one greedy decision and one drawn observation for each observation of
    :data:`OBSERVATION_CONFIGS`, interleaved in rounds (a change of load hits them alike). The drawing
    is the encoder's on states of a real scene (scenario 03: a parked car, a walker behind it)."""
    from hylear_sumo.envs import CTSEnv
    from hylear_sumo.scenarios.scenes import Scene

    torch.set_num_threads(1)
    rng = np.random.default_rng(0)
    kinds = {}
    for name, over in OBSERVATION_CONFIGS.items():
        cfg = NavSACConfig(**over)
        algo = NavSAC(cfg, seed=0)
        buf = random_buffer(cfg, rng)
        env = CTSEnv(scenes=[Scene("03", ped_speed=1.0, trigger=20.0)], image=cfg.image)
        env.reset(seed=0)
        for _ in range(120):  # the parked car and the walker in view
            env.step(0 if env.state.ego.speed < 8.0 else 1)
        for _ in range(5):
            algo.update(buf.sample(cfg.batch_size))
            env.encoder.encode()
        kinds[name] = {"cfg": cfg, "algo": algo, "buf": buf, "env": env, "update": [], "decision": [], "draw": []}
    per_round = max(repeats // rounds, 1)
    clock = time.perf_counter
    for _ in range(rounds):
        for k in kinds.values():
            for _ in range(per_round):
                batch = k["buf"].sample(k["cfg"].batch_size)
                t0 = clock()
                k["algo"].update(batch)
                k["update"].append((clock() - t0) * 1e3)
            with torch.inference_mode():
                ob = {"image": k["buf"].image[0], "vector": k["buf"].vector[0]}
                for _ in range(per_round * 10):
                    t0 = clock()
                    k["algo"].net.greedy(ob)
                    k["decision"].append((clock() - t0) * 1e3)
            for _ in range(max(draws // rounds, 1)):
                t0 = clock()
                k["env"].encoder.encode()
                k["draw"].append((clock() - t0) * 1e3)
    out = {"torch": torch.__version__, "threads": torch.get_num_threads(), "observations": {}}
    for name, k in kinds.items():
        k["env"].close()
        out["observations"][name] = {
            "image": list(k["cfg"].image.shape),
            "bytes_per_image": int(np.prod(k["cfg"].image.shape)),
            "update": _stats(k["update"]),
            "decision": _stats(k["decision"]),
            "draw": _stats(k["draw"]),
        }
    base = out["observations"]["rgb"]
    for r in out["observations"].values():
        r["update_vs_rgb"] = round(r["update"]["p50_ms"] / base["update"]["p50_ms"], 2)
        r["draw_vs_rgb"] = round(r["draw"]["p50_ms"] / base["draw"]["p50_ms"], 2)
    return out


def format_observations(r: dict) -> str:
    lines = [
        f"NavSAC on one core (torch {r['torch']}, {r['threads']} thread), observations side by side, p50 ms",
        f"{'observation':<12} {'image':<12} {'bytes':>7} {'update':>8} {'decision':>9} {'draw':>7} "
        f"{'update/rgb':>11} {'draw/rgb':>9}",
    ]
    for name, o in r["observations"].items():
        shape = "x".join(map(str, o["image"]))
        lines.append(
            f"{name:<12} {shape:<12} {o['bytes_per_image']:>7} {o['update']['p50_ms']:>8.2f} "
            f"{o['decision']['p50_ms']:>9.3f} {o['draw']['p50_ms']:>7.3f} "
            f"{o['update_vs_rgb']:>11} {o['draw_vs_rgb']:>9}"
        )
    return "\n".join(lines)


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
