"""The bookkeeping every learner's training loop shares: the run's folder, counters, logs, validation,
checkpoints and time budget (:class:`TrainingRun`), and the benchmark's validation scenes and score.

A run's folder holds:

* ``last.pt`` / ``last.json``: everything to resume (networks, optimisers, counters, RNG states),
  written every ``checkpoint_every_s`` seconds and at the end, with ``buffer.npz`` (the replay
  buffer, for a learner that has one) beside it; ``--resume`` continues from there, so a kill -9 loses
  at most that much work;
* ``best.pt`` / ``best.json``: the acting part of the best validation so far, the file that ships and
  that ``METHOD:checkpoint=PATH`` loads;
* ``train.csv``, ``eval.csv``, ``tb/`` (TensorBoard) and ``curve.png``.

Validation: every ``eval_every_s`` seconds the greedy policy drives a fixed subset of the validation
split (an even stride through each scenario's scenes); its score is goal % − crash % − ½ near-miss %.
"""

from __future__ import annotations

import contextlib
import math
import sys
import time
from collections import deque
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.checkpoint import CheckpointError, load_state, read_meta, save_checkpoint
from hylear_sumo.errors import interrupt_behind
from hylear_sumo.scenarios.scenes import Scene, split_scenes
from hylear_sumo.training.logs import TrainingLog, plot_curve


@dataclass(frozen=True)
class RunConfig:
    """What a training run does, beside the algorithm's hyperparameters."""

    method: str = "navsac-p"
    """The method the weights are for (its agent loads them)."""
    path: str = "astar"
    """Path source the ego steers along while training (and in the method)."""
    split: str = "train"
    """Scenes to train on: the train split (the paper's protocol), or ``wide`` (HyLEAR only: the
    generated scenes of ``scenarios.scenes.training_scenes``, beyond the paper, a separate row)."""
    hours: float = 1.0
    """Wall-clock training budget in hours, counted over all resumes of the run."""
    max_env_steps: int | None = None
    """Stop after this many simulation steps as well (None: the time budget only)."""
    seed: int = 0
    """Seed of the networks, the replay sampling, the behaviour and the scene draws."""
    eval_every_s: float = 600.0
    """Seconds of training between validations (and one at the end)."""
    eval_per_scenario: int = 12
    """Validation scenes per scenario (stratified over the validation grid: `validation_scenes`)."""
    checkpoint_every_s: float = 180.0
    """Seconds between resumable checkpoints: what a kill can lose at most."""
    log_every_s: float = 30.0
    """Seconds between rows of train.csv."""
    recent_episodes: int = 50
    """Training episodes in the progress bar's recent crash and goal rates."""

    def __post_init__(self) -> None:
        for name in ("hours", "eval_every_s", "checkpoint_every_s", "log_every_s"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive number, got {v!r}")
        if self.eval_per_scenario < 1 or self.recent_episodes < 1:
            raise ValueError("eval_per_scenario and recent_episodes must be at least 1")
        if self.max_env_steps is not None and self.max_env_steps < 1:
            raise ValueError(f"max_env_steps must be at least 1, got {self.max_env_steps}")


DEFAULT_RUN = RunConfig()


def validation_scenes(per_scenario: int, split: str = "validation", seed: int = 0) -> list[Scene]:
    """``per_scenario`` scenes of each scenario of ``split``, stratified over its speed x trigger grid (a
    Latin-hypercube draw, fixed by ``seed``): the pedestrian speeds taken in turn, each scene's trigger
    from its own equal share of the trigger range, so that a small validation still spans both
    dimensions (a plain random draw of 6 left whole speed bands out). The same list every run."""
    out = []
    by_scenario: dict[str, list[Scene]] = {}
    for s in split_scenes(split):
        by_scenario.setdefault(s.scenario, []).append(s)
    rng = np.random.default_rng(seed)
    for _, scenes in sorted(by_scenario.items()):
        n = min(per_scenario, len(scenes))
        speeds = sorted({s.ped_speed for s in scenes})
        lo, hi = min(s.trigger for s in scenes), max(s.trigger for s in scenes)
        speed_of = np.concatenate([rng.permutation(len(speeds)) for _ in range(-(-n // len(speeds)))])[:n]
        stratum = rng.permutation(n)
        left = list(scenes)
        for i in range(n):
            want = lo + (stratum[i] + 0.5) / n * (hi - lo)
            same = [s for s in left if s.ped_speed == speeds[speed_of[i]]] or left
            pick = min(same, key=lambda s: (abs(s.trigger - want), s.trigger))
            left.remove(pick)
            out.append(pick)
    return out


def make_cts_env(run: RunConfig, cfg, scenes: Sequence[Scene] | None = None):
    from hylear_sumo.envs import CTSEnv

    return CTSEnv(split=run.split, scenes=scenes, path=run.path, image=cfg.image, decision_period=cfg.decision_period)


def evaluate(env, act: Callable[[dict], int], scenes: Sequence[Scene], period: int | None = None) -> dict:
    """Greedy episodes of ``act`` on ``scenes``: crash, near-miss and goal % overall, SI over scenarios.
    ``period``: the env's decision period during these episodes (the policy's acting period), restored
    after."""
    held = getattr(env, "decision_period", None)
    if period is not None and held is not None:
        env.decision_period = int(period)
    results = []
    try:
        for scene in scenes:
            obs, info = env.reset(options={"scene": scene})
            while True:
                obs, _, terminated, truncated, info = env.step(act(obs))
                if terminated or truncated:
                    break
            results.append((scene.scenario, info["metrics"]))
    finally:
        if held is not None:
            env.decision_period = held
    return summarise(results)


def summarise(results: Sequence[tuple[str, dict]]) -> dict:
    """Validation figures of (scenario, episode metrics) pairs: crash, near-miss and goal % overall, SI
    over the scenarios, and the score that picks ``best.pt``."""
    per: dict[str, list[dict]] = {}
    for scenario, metrics in results:
        per.setdefault(scenario, []).append(metrics)
    allm = [m for ms in per.values() for m in ms]
    n = len(allm)
    crash = 100.0 * sum(m["crash"] for m in allm) / n
    near = 100.0 * sum(m["near_miss"] for m in allm) / n
    goal = 100.0 * sum(m["goal"] for m in allm) / n
    si = 0
    for ms in per.values():
        c = 100.0 * sum(m["crash"] for m in ms) / len(ms)
        nm = 100.0 * sum(m["near_miss"] for m in ms) / len(ms)
        si += int(c < config.SI_CRASH_LIMIT and nm < config.SI_NEAR_MISS_LIMIT)
    return {
        "episodes": n,
        "crash_pct": crash,
        "near_miss_pct": near,
        "goal_pct": goal,
        "si": si,
        "scenarios": len(per),
        "score": goal - crash - 0.5 * near,
    }


class _Progress:
    """A tqdm bar over the time budget; prints a line a minute instead when not on a terminal."""

    def __init__(self, total_s: float, done_s: float, enabled: bool) -> None:
        self.bar = None
        self.enabled = enabled
        self.last_print = 0.0
        self.last_refresh = 0.0
        if enabled and sys.stderr.isatty():
            from tqdm import tqdm

            fmt = "{l_bar}{bar}| {n_fmt}/{total_fmt} s [{elapsed}<{remaining}] {postfix}"
            self.bar = tqdm(total=round(total_s), initial=round(done_s), unit="s", dynamic_ncols=True, bar_format=fmt)

    def update(self, done_s: float, text: str, total_s: float) -> None:
        if time.monotonic() - self.last_refresh < 0.5:
            return
        self.last_refresh = time.monotonic()
        if self.bar is not None:
            self.bar.n = min(round(done_s), self.bar.total)
            self.bar.set_postfix_str(text, refresh=False)
            self.bar.refresh()
        elif self.enabled and time.monotonic() - self.last_print >= 60.0:
            self.last_print = time.monotonic()
            eta = max(total_s - done_s, 0.0)
            print(
                f"[{done_s / 60:6.1f} / {total_s / 60:.0f} min, ETA {eta / 60:.1f} min] {text}",
                file=sys.stderr,
                flush=True,
            )

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


COUNTERS = {
    "env_steps": 0,
    "decisions": 0,
    "updates": 0,
    "episodes": 0,
    "training_time_s": 0.0,
    "time_update_s": 0.0,
    "time_env_s": 0.0,
    "time_plan_s": 0.0,
    "time_act_s": 0.0,
    "time_eval_s": 0.0,
    "best_score": -math.inf,
    "last_eval_at_s": 0.0,
    "weights_version": 0,
}
#: per-session time counters (the shares in train.csv are of this session's time)
_TIMES = ("time_update_s", "time_env_s", "time_plan_s", "time_act_s", "time_eval_s")


class TrainingRun:
    """The bookkeeping every learner's loop shares: the learner and its buffer, counters, the run's
    folder (checkpoints, logs, curve), validation, the progress display and the time budget."""

    def __init__(
        self,
        out: str | Path,
        run: RunConfig,
        cfg,
        *,
        algorithm: str,
        resume: bool,
        progress: bool,
        algo,
        buffer,
        loss_columns: Sequence[str],
        extra_config: dict | None = None,
        counters: dict | None = None,
    ) -> None:
        """``cfg``: the algorithm's config dataclass (``to_dict`` / ``from_dict``); ``algo``: the learner,
        with ``update(batch) -> losses``, ``state_dict``, ``load_state_dict`` and ``policy_state_dict``
        (what ``best.pt`` holds); ``buffer``: its replay buffer, saved with the checkpoint (None for
        none); ``loss_columns``: the losses ``algo.update`` returns, train.csv's columns (NaN before the
        first update); ``counters``: the learner's own counters beside :data:`COUNTERS`, kept in the
        checkpoint and restored on resume."""
        self.out = out = Path(out)
        out.mkdir(parents=True, exist_ok=True)
        self.last = out / "last.pt"
        self.run, self.cfg, self.algorithm = run, cfg, algorithm
        self.extra_config = extra_config or {}
        self.counters = {**COUNTERS, **(counters or {})}
        self.algo = algo
        self.buffer = buffer
        self.rng = np.random.default_rng(run.seed + 1)
        self.validation: dict | None = None
        #: called first by every checkpoint (a learner that saves data of its own beside it)
        self.before_checkpoint: Callable[[], None] | None = None
        if resume:
            self._resume()
        elif self.last.exists():
            raise CheckpointError(f"{out} already holds a run (last.pt): pass --resume or choose another --out")
        for k in _TIMES:
            self.counters[k] = 0.0
        self.log = TrainingLog(out)
        self.budget_s = run.hours * 3600.0
        self.bar = _Progress(self.budget_s, self.counters["training_time_s"], progress)
        self.recent: deque = deque(maxlen=run.recent_episodes)
        self.losses: dict = dict.fromkeys(loss_columns, float("nan"))
        self.extra: dict = {}
        self._start = time.monotonic()
        self._base = self.counters["training_time_s"]
        self._last_log = self._last_ckpt = time.monotonic()
        self.stop_reason = "time budget"

    def _resume(self) -> None:
        if not self.last.exists():
            raise CheckpointError(f"{self.last}: nothing to resume (no checkpoint in {self.out})")
        meta = read_meta(self.last, self.algorithm)
        if "behaviour_rng" not in meta:  # written by every checkpoint(); best.pt holds the policy only
            raise CheckpointError(f"{self.last}: holds a policy to act with (a best.pt), not a run to resume")
        try:
            same = type(self.cfg).from_dict(meta["config"]) == self.cfg
        except (KeyError, TypeError, ValueError) as exc:
            raise CheckpointError(f"{self.last}: its hyperparameters cannot be read ({exc})") from None
        if not same or meta.get("extra_config", {}) != self.extra_config:
            raise CheckpointError(f"{self.last}: made with other hyperparameters than this run's")
        try:
            self.algo.load_state_dict(load_state(self.last))
        except (KeyError, RuntimeError, TypeError) as exc:
            raise CheckpointError(f"{self.last}: its state does not fit this learner ({type(exc).__name__})") from None
        for k in self.counters:
            self.counters[k] = meta.get(k, self.counters[k])
        self.validation = meta.get("validation")
        buf_path = self.out / "buffer.npz"
        if self.buffer is not None and buf_path.exists():
            try:
                self.buffer.load(buf_path)
            except (ValueError, OSError, EOFError) as exc:
                raise CheckpointError(f"{buf_path}: cannot load the replay buffer ({exc})") from None
        if "behaviour_rng" in meta:
            self.rng.bit_generator.state = meta["behaviour_rng"]
        if self.buffer is not None and "buffer_rng" in meta:
            self.buffer.rng.bit_generator.state = meta["buffer_rng"]

    # --- time -------------------------------------------------------------------------------------------------
    def elapsed(self) -> float:
        return self._base + (time.monotonic() - self._start)

    @contextlib.contextmanager
    def until_interrupted(self):
        """Around a learner's loop: Ctrl-C (or SIGTERM, raised as one) ends it with ``stop_reason``
        ``interrupted``, also where the signal lands inside a compiled kernel, which numba reports as a
        ``SystemError`` caused by it (:func:`~hylear_sumo.errors.interrupt_behind`); any other error goes on."""
        try:
            yield
        except (KeyboardInterrupt, SystemError) as exc:
            if interrupt_behind(exc) is None:
                raise
            self.stop_reason = "interrupted"

    def done(self) -> bool:
        if self.elapsed() >= self.budget_s:
            return True
        if self.run.max_env_steps is not None and self.counters["env_steps"] >= self.run.max_env_steps:
            self.stop_reason = "step budget"
            return True
        return False

    # --- files ------------------------------------------------------------------------------------------------
    def meta(self, validation: dict | None) -> dict:
        return {
            "algorithm": self.algorithm,
            "method": self.run.method,
            "config": self.cfg.to_dict(),
            "extra_config": self.extra_config,
            "run": asdict(self.run),
            "seed": self.run.seed,
            **self.counters,
            "validation": validation,
        }

    def checkpoint(self) -> None:
        if self.before_checkpoint is not None:
            self.before_checkpoint()
        self.counters["training_time_s"] = self.elapsed()
        m = self.meta(self.validation)
        m["behaviour_rng"] = self.rng.bit_generator.state
        if self.buffer is not None:
            self.buffer.save(self.out / "buffer.npz")
            m["buffer_rng"] = self.buffer.rng.bit_generator.state
        save_checkpoint(self.last, self.algo.state_dict(), m)
        self._last_ckpt = time.monotonic()

    def validate(self, env, scenes: Sequence) -> dict:
        t0 = time.monotonic()
        period = getattr(self.cfg, "acting_period", None)
        result = evaluate(env, lambda o: self.algo.act(o, greedy=True), scenes, period)
        return self.record_validation(result, time.monotonic() - t0)

    def record_validation(self, result: dict, seconds: float) -> dict:
        """Log a validation's result (:func:`summarise`), keep ``best.pt`` if it is the best so far, and
        redraw the curve."""
        c = self.counters
        c["time_eval_s"] += seconds
        c["last_eval_at_s"] = self.elapsed()
        self.validation = result
        row = {
            "training_time_s": round(self.elapsed(), 1),
            "env_steps": c["env_steps"],
            "updates": c["updates"],
            "episodes": c["episodes"],
            **result,
        }
        self.log.eval(row, c["env_steps"])
        if result["score"] > c["best_score"]:
            c["best_score"] = result["score"]
            c["training_time_s"] = self.elapsed()
            save_checkpoint(self.out / "best.pt", self.algo.policy_state_dict(), self.meta(result))
        plot_curve(self.out, f"{self.run.method} (seed {self.run.seed})")
        return result

    def log_row(self, extra: dict | None = None) -> None:
        if extra is not None:
            self.extra = extra
        c, recent = self.counters, self.recent
        n = max(len(recent), 1)
        t = max(self.elapsed() - self._base, 1e-9)
        row = {
            "training_time_s": round(self.elapsed(), 1),
            "env_steps": c["env_steps"],
            "decisions": c["decisions"],
            "updates": c["updates"],
            "episodes": c["episodes"],
            "buffer": len(self.buffer) if self.buffer is not None else 0,
            "recent_return": float(np.mean([r[0] for r in recent])) if recent else float("nan"),
            "recent_crash_pct": 100.0 * sum(r[1] for r in recent) / n,
            "recent_goal_pct": 100.0 * sum(r[2] for r in recent) / n,
            **{k: round(v, 6) for k, v in self.losses.items()},
            **self.extra,
            "share_update": c["time_update_s"] / t,
            "share_env": (c["time_env_s"] - c["time_plan_s"]) / t,
            "share_planner": c["time_plan_s"] / t,
            "share_act": c["time_act_s"] / t,
            "share_eval": c["time_eval_s"] / t,
        }
        self.log.train(row, c["env_steps"])

    # --- the loop's periodic work -------------------------------------------------------------------------
    def episode_ended(self, ret: float, crash: bool, goal: bool) -> None:
        self.counters["episodes"] += 1
        self.recent.append((ret, bool(crash), bool(goal)))

    def update(self, n: int, sample: Callable[[], dict] | None = None) -> None:
        t0 = time.monotonic()
        for _ in range(n):
            batch = sample() if sample is not None else self.buffer.sample(self.cfg.batch_size)
            self.losses = self.algo.update(batch)
            self.counters["updates"] += 1
        self.counters["time_update_s"] += time.monotonic() - t0

    def periodic(self, validate: Callable[[], None], extra: dict | None = None) -> None:
        """Log, validate and checkpoint when their time has come; refresh the progress display."""
        if extra is not None:
            self.extra = extra
        now = time.monotonic()
        if now - self._last_log >= self.run.log_every_s:
            self._last_log = now
            self.log_row(extra)
        if self.elapsed() - self.counters["last_eval_at_s"] >= self.run.eval_every_s:
            validate()
        if now - self._last_ckpt >= self.run.checkpoint_every_s:
            self.checkpoint()
        self.bar.update(self.elapsed(), self.progress_text(extra), self.budget_s)

    def progress_text(self, extra: dict | None = None) -> str:
        c, recent = self.counters, self.recent
        n = max(len(recent), 1)
        crash, goal = 100.0 * sum(r[1] for r in recent) / n, 100.0 * sum(r[2] for r in recent) / n
        text = f"steps {c['env_steps']:,} upd {c['updates']:,} eps {c['episodes']:,} "
        text += f"crash {crash:.0f}% goal {goal:.0f}%"
        if hasattr(self.algo, "alpha"):
            text += f" α {self.algo.alpha:.1e}"
        for k, v in (extra or {}).items():
            text += f" {k} {v:.2f}" if isinstance(v, float) else f" {k} {v}"
        v = self.validation
        if v:
            text += f" val goal {v['goal_pct']:.0f}% crash {v['crash_pct']:.0f}%"
        return text

    def finish(self, validate: Callable[[], None] | None) -> dict:
        self.bar.close()
        if self.stop_reason != "interrupted" and validate is not None:
            validate()
        self.log_row()
        self.checkpoint()
        self.log.close()
        return {**self.counters, "validation": self.validation, "stopped": self.stop_reason}
