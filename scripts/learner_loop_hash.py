"""Issue 21 item 6: one hash of NavSAC-p's default (in-process) training loop and one of HyLEAR's learner
loop, for whichever checkout is on PYTHONPATH: run it from two checkouts and compare.

NavSAC-p trains on a tiny deterministic task (no SUMO); HyLEAR's learner is fed by a fake pool that answers
at once with seeded synthetic episodes (no SUMO, no IS-DESPOT), so its loop runs the same way every time.
Each prints the final counters, the weights' and replay buffer's hashes, the train.csv rows (without the
time columns) and, for HyLEAR, the weights it published (version, env_steps) and its collectors' seeds.

    OMP_NUM_THREADS=1 PYTHONPATH=/work/main python scripts/learner_loop_hash.py > before.json
    OMP_NUM_THREADS=1 PYTHONPATH=.          python scripts/learner_loop_hash.py > after.json
"""

import hashlib
import json
import tempfile
import types
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch

import hylear_sumo.parallel as parallel
import hylear_sumo.training.run as runmod
from hylear_sumo.checkpoint import load_state, read_meta
from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.observation.encoder import VECTOR_SIZE
from hylear_sumo.training.run import RunConfig

torch.set_num_threads(1)


def digest(state):
    h = hashlib.sha256()

    def walk(d, pre=""):
        for k in sorted(d, key=str):
            v = d[k]
            if isinstance(v, dict):
                walk(v, pre + str(k) + ".")
            elif isinstance(v, torch.Tensor):
                h.update((pre + str(k)).encode())
                h.update(v.detach().cpu().numpy().tobytes())
            else:
                h.update(repr((pre + str(k), v)).encode())

    walk(state)
    return h.hexdigest()[:16]


SKIP = {"training_time_s", "time_update_s", "time_env_s", "time_plan_s", "time_act_s", "time_eval_s", "last_eval_at_s"}


def summary(out):
    meta = read_meta(out / "last.pt", "navsac")
    counters = {k: meta[k] for k in ("env_steps", "decisions", "updates", "episodes", "weights_version", "best_score")}
    rows = (out / "train.csv").read_text().splitlines()
    header = rows[0].split(",")
    keep = [i for i, h in enumerate(header) if not h.startswith("share_") and h not in SKIP]
    csv = [[r.split(",")[i] for i in keep] for r in rows]
    buf = np.load(out / "buffer.npz")
    bh = hashlib.sha256(b"".join(buf[k].tobytes() for k in sorted(buf.files))).hexdigest()[:16]
    return {
        "counters": counters,
        "weights": digest(load_state(out / "last.pt")),
        "csv": hashlib.sha256(repr(csv).encode()).hexdigest()[:16],
        "header": [header[i] for i in keep],
        "buffer": bh,
        "extra_config": meta["extra_config"],
    }


class Task(gym.Env):
    def __init__(self, cfg):
        self.cfg, self.rng = cfg, np.random.default_rng(0)
        self.observation_space = gym.spaces.Dict(
            {
                "image": gym.spaces.Box(0, 255, cfg.image.shape, np.uint8),
                "vector": gym.spaces.Box(-2, 2, (VECTOR_SIZE,), np.float32),
            }
        )
        self.action_space = gym.spaces.Discrete(3)

    def obs(self):
        img = np.full(self.cfg.image.shape, 110, dtype=np.uint8)
        if self.ped:
            img[: img.shape[0] // 2] = 255
        return {"image": img, "vector": np.full(VECTOR_SIZE, self.t / 10, dtype=np.float32)}

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        self.ped = bool(self.np_random.random() < 0.5)
        return self.obs(), {}

    def step(self, a):
        self.t += 1
        ok = int(a) == (2 if self.ped else 0)
        done = self.t >= 3
        return (
            self.obs(),
            1.0 if ok else -0.5,
            done and ok,
            done and not ok,
            {
                "step": self.t * 5,
                "crash": not ok and self.ped,
                "goal": ok,
                "metrics": {"crash": False, "near_miss": False, "goal": ok},
            },
        )


def runmod_eval(env, act, scenes, period=None):
    return {
        "episodes": 1,
        "crash_pct": 0.0,
        "near_miss_pct": 0.0,
        "goal_pct": 100.0,
        "si": 1,
        "scenarios": 1,
        "score": 100.0,
    }


def navsac_default(tmp):
    from hylear_sumo.training.train_navsac import train_navsac

    cfg = NavSACConfig.parse_pairs(["batch_size=16", "buffer_size=1000", "warmup_decisions=60"])
    run = RunConfig(max_env_steps=1500, eval_every_s=36000, checkpoint_every_s=36000, seed=3)
    torch.manual_seed(0)
    train_navsac(tmp, run, cfg, progress=False, make_env=lambda: Task(cfg), eval_scenes=[None])
    return summary(tmp)


class FakeJob:
    def __init__(self, ep, worker):
        self.answer, self.worker, self.done = ep, worker, True

    def result(self):
        return self.answer


class FakePool:
    def __init__(self, workers, setup, args, **kw):
        self.n, self.published, self.count, self.args = workers, [], 0, [args(w) for w in range(workers)]
        self.kw = sorted(kw)

    def publish(self, w):
        self.published.append((w.version, w.extra.get("env_steps")))

    def submit(self, fn, job, worker=None):
        self.count += 1
        rng = np.random.default_rng(1000 * worker + self.count)
        n = int(rng.integers(3, 12))
        shape = CFG.image.shape
        ep = types.SimpleNamespace(
            image=rng.integers(0, 256, (n, *shape), dtype=np.uint8),
            vector=rng.random((n, VECTOR_SIZE)).astype(np.float32),
            action=rng.integers(0, 3, n),
            label=rng.integers(0, 3, n),
            reward=rng.normal(size=n).astype(np.float32),
            next_image=rng.integers(0, 256, (n, *shape), dtype=np.uint8),
            next_vector=rng.random((n, VECTOR_SIZE)).astype(np.float32),
            terminal=(np.arange(n) == n - 1).astype(np.float32),
            env_steps=5 * n,
            crash=bool(rng.random() < 0.3),
            goal=bool(rng.random() < 0.5),
            ret=float(rng.normal()),
            planner_s=0.5,
            wall_s=1.0,
            weights_version=len(self.published),
        )
        return FakeJob(ep, worker)

    def wait(self, jobs, timeout=None):
        return [jobs[0]]

    def close(self):
        pass


CFG = None


def hylear_fake(tmp):
    global CFG
    import hylear_sumo.training.train_hylear as th
    from hylear_sumo.training.hylear_config import HyLEARConfig, MixSchedule

    pools = []
    parallel.make_pool = lambda ex, n, setup, args, **kw: pools.append(FakePool(n, setup, args, **kw)) or pools[-1]
    th.make_cts_env = lambda *a, **k: None
    cfg = CFG = NavSACConfig.parse_pairs(
        ["batch_size=16", "buffer_size=1000", "warmup_decisions=40", "imitation_weight=0.2"]
    )
    hcfg = HyLEARConfig(mix=MixSchedule(anneal_steps=2000), collectors=2, sync_every_updates=30)
    run = RunConfig(
        method="hylear", path="hybrid", max_env_steps=3000, eval_every_s=36000, checkpoint_every_s=36000, seed=2
    )
    torch.manual_seed(0)
    th.train_hylear(tmp, run, cfg, hcfg, progress=False, eval_scenes=[None])
    s = summary(tmp)
    s["published"] = pools[0].published
    s["setup_args"] = [a[0] for a in pools[0].args]
    s["pool_options"] = pools[0].kw
    return s


runmod.evaluate = runmod_eval
with tempfile.TemporaryDirectory() as d:
    print(
        json.dumps(
            {"navsac_default": navsac_default(Path(d) / "a"), "hylear_loop": hylear_fake(Path(d) / "b")}, sort_keys=True
        )
    )
