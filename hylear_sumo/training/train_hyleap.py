"""HyLEAP's training: the planner's recorded episodes, the episodes in worker processes and the rounds
of collect -> train (the network, its losses and the targets are in :mod:`hylear_sumo.learning.hyleap`)."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from hylear_sumo.learning.hyleap import HOLDOUT_PERIOD, LOSS_COLUMNS, SAMPLE_FIELDS, HyLEAP, HyLEAPConfig, HyLEAPNet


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

    return {"cfg": HyLEAPConfig.from_dict(cfg_dict), "path": path, "session": Session(), "agent": None}


def load_weights(worker: dict, weights) -> None:
    """The planner the worker drives with from now on: HyLEAP with the published network, or with
    IS-DESPOT's default bounds where the weights hold none (:class:`~hylear_sumo.parallel.Weights`)."""
    from hylear_sumo.agents.hyleap import HyLEAPAgent

    net = None
    if weights.arrays is not None:
        net = HyLEAPNet(worker["cfg"])
        net.load_state_dict(weights.state_dict())
        net.eval()
    worker["agent"] = HyLEAPAgent(worker["cfg"], net, worker["path"], {})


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
    ctx = EpisodeContext(
        scene=scene,
        scenario=session.scenario,
        seed=int(seed),
        network=session.world.network,
        route=session.route,
        start_s=session.start_s,
        goal_s=session.goal_s,
    )
    agent.reset(ctx)
    wrapped = _LastState(session)
    trace = drive(agent, wrapped, state, Trace(actor_ids=state.actors.ids))
    return trace, episode_metrics(trace).to_dict(), wrapped.state if wrapped.state is not None else state


def worker_episode(worker: dict, job: dict) -> dict:
    """One episode of HyLEAP on ``job["scene"]`` with the published weights; returns the episode's
    metrics and, when ``job["record"]``, its training samples."""
    t0 = time.monotonic()
    agent = worker["agent"]
    if agent is None:
        raise RuntimeError("worker_episode: no weights published to this worker")
    agent.record = bool(job["record"])
    scene = job["scene"]
    _, metrics, final = play_episode(agent, worker["session"], scene, job["seed"])
    out = {
        "scenario": scene.scenario,
        "metrics": metrics,
        "env_steps": int(final.step),
        "wall_s": time.monotonic() - t0,
        "searches": agent.stats["searches"],
    }
    if job["record"]:
        samples = agent.finish(final.observed())
        if samples is not None:
            out["episode"] = samples
            out["return"] = float(samples["reward"].sum())
    return out


# --- training ------------------------------------------------------------------------------------------------
def train_hyleap(
    out: str | Path,
    run,
    cfg: HyLEAPConfig | None = None,
    *,
    resume: bool = False,
    progress: bool = True,
    eval_scenes=None,
    executor: str = "local",
    address: str | None = None,
) -> dict:
    """Train (or resume) HyLEAP in folder ``out`` in rounds of collect -> train; see the module docstring.
    ``executor``: where the collectors run, ``local`` processes or ``ray`` actors on the Ray cluster at
    ``address`` (:func:`~hylear_sumo.parallel.make_pool`)."""
    cfg = cfg if cfg is not None else HyLEAPConfig()
    from hylear_sumo.parallel import Weights, WorkerSettings, make_pool
    from hylear_sumo.scenarios.scenes import split_scenes
    from hylear_sumo.sim.logs import default_log_file
    from hylear_sumo.training.run import TrainingRun, summarise, validation_scenes

    algo = HyLEAP(cfg, seed=run.seed)
    tr = TrainingRun(
        out,
        run,
        cfg,
        algorithm="hyleap",
        resume=resume,
        progress=progress,
        algo=algo,
        buffer=None,
        loss_columns=LOSS_COLUMNS,
        counters={
            "round": 0,
            "phase": "collect",
            "round_episodes": 0,
            "round_updates": 0,
            "data_chunks": 0,
            "rounds_done": 0,
        },
    )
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
    settings = WorkerSettings(log_file=str(default_log_file()), torch_threads=1)
    pool = make_pool(
        executor,
        cfg.collectors,
        worker_setup,
        (cfg.to_dict(), run.path),
        address=address,
        settings=settings,
        load_weights=load_weights,
        name="hyleap-collector",
    )

    def publish(network: bool) -> None:
        """The planner the next jobs drive with: the default bounds, or the latest network."""
        version = f"u{algo.updates}" if network and algo.updates > 0 else "default"
        if pool.weights is None or pool.weights.version != version:
            state = None if version == "default" else algo.policy_state_dict()["net"]
            pool.publish(Weights.of(version, state))

    def job(scene, seed: int, record: bool) -> dict:
        """Collection (``record``) plans with the network from round 1 on; validation always does."""
        publish(network=not record or c["rounds_done"] > 0)
        return {"scene": scene, "seed": seed, "record": record}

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

    in_flight: list = []
    extra: dict = {}
    with tr.until_interrupted():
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
                for f in pool.wait(in_flight, timeout=1.0):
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
