"""The benchmark as a Gymnasium environment: ``gymnasium.make("hylear_sumo/CTS-v0", ...)``.

One process, one simulation
    libsumo runs one SUMO simulation per process. Every :class:`CTSEnv` of a process therefore shares
    that process's one :class:`~hylear_sumo.sim.session.Session`: each ``reset`` inserts its own scene
    into it, so several envs may live in one process and be used one after the other (as
    ``gymnasium.utils.env_checker.check_env`` does), but not interleaved: stepping an env after another
    env of the same process has reset raises :class:`SharedSimulationError`. To run envs side by side,
    run each in its own process: :func:`hylear_sumo.envs.make_vector_env` builds a
    ``gymnasium.vector.AsyncVectorEnv`` (subprocesses, ``spawn`` start method) by default, and so does
    ``gymnasium.make_vec("hylear_sumo/CTS-v0", num_envs=n)``. A ``SyncVectorEnv`` of more than one
    CTSEnv cannot work.

Spaces
    action ``Discrete(3)``: 0 accelerate (+2.5 m/s^2), 1 maintain, 2 brake (-5 m/s^2); the ego steers
    along the path that the path source (``path=``: ``lane``, ``astar``, ``hybrid``, whatever is
    registered in :data:`hylear_sumo.planning.paths.PATH_SOURCES`) plans each step.
    observation ``Dict`` of the parts chosen with ``observation=`` (default both):
    ``image`` uint8 (84, 84, 3), the bird's-eye crop of :mod:`hylear_sumo.observation.image`;
    ``vector`` float32 (5,): last reward, speed / 13.89, one-hot previous action (zeros after reset).
    Both come from :class:`~hylear_sumo.observation.encoder.ObservationEncoder`, the encoder a policy
    agent uses in ``run`` and ``bench``, so a trained policy sees there what it saw in training.

Episodes
    The scene is drawn at each ``reset`` from the env's seeded generator (``self.np_random``) among the
    scenes of ``split``, restricted to ``scenario`` (one id or a list) when given; ``scenes=`` gives an
    explicit list instead, and ``reset(options={"scene": Scene or dict})`` runs one chosen scene.
    ``decision_period=k`` (default 1) makes one ``step`` hold the action for k simulation steps (fewer
    at the episode's end), summing their rewards, like an Atari frame skip; the learners use it.
    ``terminated`` at the goal or a crash, ``truncated`` at ``max_steps`` (at most the benchmark's 500).
    ``info`` holds the step's safety flags, the scene (as a dict), the reward terms, and at the episode's
    end ``info["metrics"]``: the episode metrics of benchmark.md section 6, computed by the same
    :func:`~hylear_sumo.metrics.episode.episode_metrics` on the same kind of trace as ``hylear-sumo run``
    (the agent's decision time there is the path source's planning time here).

SUMO's messages
    SUMO's warnings go to a log file, not to the program's terminal: while the env calls into libsumo,
    file descriptor 2 points at ``sumo_log`` (default: the command line's log,
    ``~/.local/state/hylear-sumo/sumo.log``); ``verbose=True`` leaves them on stderr.
"""

from __future__ import annotations

import os
import time
import weakref
from collections.abc import Iterable, Sequence

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from hylear_sumo import config
from hylear_sumo.metrics import perceived_risk
from hylear_sumo.metrics.episode import episode_metrics
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.observation.encoder import (
    N_ACTIONS,
    OBSERVATION_PARTS,
    VECTOR_HIGH,
    VECTOR_LOW,
    VECTOR_SIZE,
    ObservationEncoder,
    ObservationSpec,
    observation_spaces,
)
from hylear_sumo.observation.image import (
    OBSERVATION_IMAGE,
    RENDER_IMAGE,
    ImageSpec,
    Predictor,
    constant_velocity_prediction,
)
from hylear_sumo.observation.reward import REWARD, TERMS, RewardConfig, reward_after_step
from hylear_sumo.planning.paths import make_path_source
from hylear_sumo.planning.plan import PathPlan
from hylear_sumo.scenarios.catalogue import ScenarioError
from hylear_sumo.scenarios.scenes import Scene, split_scenes
from hylear_sumo.sim import session as session_module
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.logs import NativeStderrWhile, default_log_file
from hylear_sumo.sim.session import Session
from hylear_sumo.sim.world import WorldState

__all__ = ["OBSERVATION_PARTS", "VECTOR_HIGH", "VECTOR_LOW", "VECTOR_SIZE", "CTSEnv", "SharedSimulationError"]


class SharedSimulationError(RuntimeError):
    """Two envs of one process were interleaved: libsumo has one simulation per process."""


class _Shared:
    """The process's one session and the env whose episode it holds."""

    session: Session | None = None
    pid: int | None = None
    owner: weakref.ref | None = None
    users: weakref.WeakSet = weakref.WeakSet()


def _session_for(env: CTSEnv) -> Session:
    s = _Shared.session
    # a session another part of the program closed (a new Session closes the old), or one inherited
    # from a parent process by fork, cannot be used: start this process's own
    if s is None or s not in session_module._ACTIVE or _Shared.pid != os.getpid():
        _Shared.session = s = Session()
        _Shared.pid = os.getpid()
    _Shared.owner = weakref.ref(env)
    return s


def _release(env: CTSEnv) -> None:
    _Shared.users.discard(env)
    if _Shared.owner is not None and _Shared.owner() is env:
        _Shared.owner = None
    if not len(_Shared.users) and _Shared.session is not None and _Shared.pid == os.getpid():
        _Shared.session.close()
        _Shared.session = None


def sumo_output(sumo_log: str | os.PathLike | None, verbose: bool) -> NativeStderrWhile:
    """Where SUMO's own messages go while an env calls into it: ``sumo_log`` (default: the command line's
    log, ``~/.local/state/hylear-sumo/sumo.log``), or the terminal with ``verbose``."""
    from pathlib import Path

    return NativeStderrWhile(None if verbose else Path(sumo_log) if sumo_log is not None else default_log_file())


def _as_scene(value) -> Scene:
    if isinstance(value, Scene):
        return value
    if isinstance(value, dict):
        return Scene(**value)
    raise TypeError(f"a scene must be a Scene or a dict of its fields, got {type(value).__name__}")


def resolve_scenes(scenario=None, split: str = "train", scenes: Iterable | None = None) -> list[Scene]:
    """The scenes an env draws from (see the module docstring); raises ``ScenarioError`` if none."""
    if scenes is not None:
        out = [_as_scene(s) for s in scenes]
        if not out:
            raise ScenarioError("scenes= is empty")
        return out
    ids = None
    if scenario is not None:
        ids = [str(scenario)] if isinstance(scenario, (str, int)) else [str(s) for s in scenario]
    out = split_scenes(split, ids)
    if not out:
        raise ScenarioError(
            f"split {split!r} holds no scene of scenario(s) {', '.join(ids or [])} "
            "(10-12 are in the test and quick splits only)"
        )
    return out


class CTSEnv(gym.Env):
    """The critical traffic scenarios of HyLEAR on SUMO, as a Gymnasium env (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": int(round(1.0 / config.STEP_LENGTH))}

    def __init__(
        self,
        scenario: str | int | Sequence[str | int] | None = None,
        split: str = "train",
        path: str = "lane",
        observation: str | Sequence[str] = OBSERVATION_PARTS,
        max_steps: int = config.MAX_STEPS,
        render_mode: str | None = None,
        scenes: Iterable[Scene | dict] | None = None,
        reward: RewardConfig = REWARD,
        image: ImageSpec = OBSERVATION_IMAGE,
        predictor: Predictor = constant_velocity_prediction,
        decision_period: int = 1,
        sumo_log: str | os.PathLike | None = None,
        verbose: bool = False,
    ) -> None:
        self._sumo_output = sumo_output(sumo_log, verbose)
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of {self.metadata['render_modes']}, got {render_mode!r}")
        obs_spec = ObservationSpec(parts=observation, image=image)  # ValueError for a bad parts list
        parts = obs_spec.parts
        if not 1 <= int(max_steps) <= config.MAX_STEPS:
            raise ValueError(f"max_steps must be in [1, {config.MAX_STEPS}], got {max_steps}")
        if isinstance(decision_period, bool) or int(decision_period) != decision_period or decision_period < 1:
            raise ValueError(f"decision_period must be an integer of at least 1, got {decision_period!r}")
        self.decision_period = int(decision_period)
        self.scenes = resolve_scenes(scenario, split, scenes)
        self.path_source_name = path
        self._paths = make_path_source(path)  # PathSourceError (a ValueError) names the registered ones
        self.parts = parts
        self.max_steps = int(max_steps)
        self.render_mode = render_mode
        self.reward_config = reward
        self.image_spec = image
        self.predictor = predictor
        self.encoder = ObservationEncoder(obs_spec, predictor)
        self.observation_space = observation_spaces(obs_spec)
        self.action_space = spaces.Discrete(N_ACTIONS)
        self._session: Session | None = None
        self._state: WorldState | None = None
        self._done = True
        self._closed = False
        _Shared.users.add(self)

    # --- gymnasium API -------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if self._closed:
            raise RuntimeError("this env is closed")
        options = options or {}
        if options.get("scene") is not None:
            scene = _as_scene(options["scene"])
        else:
            scene = self.scenes[int(self.np_random.integers(len(self.scenes)))]
        episode_seed = int(self.np_random.integers(2**31 - 1))
        self._session = session = _session_for(self)
        with self._sumo_output:
            state = session.reset(scene)
        self.scene = scene
        self._context = EpisodeContext.of(session, episode_seed)
        self._paths.reset(self._context)
        self._trace = Trace(actor_ids=state.actors.ids, static_risk=perceived_risk.static_points(self._context))
        self._trace.record(state, state.ego.speed, -1, -1, 0.0)
        self._prev_action: int | None = None
        self._executed = -1
        self._terms = dict.fromkeys(TERMS, 0.0)
        self._state = state
        self._done = False
        self._plan_next(state)
        self.encoder.reset(session.world.network.road_map, state.observed(), self._plan.path)
        return self.encoder.encode(), self._info(state, None)

    def step(self, action):
        if self._done or self._state is None:
            raise RuntimeError("the episode has ended (or never began): call reset()")
        self._check_owner()
        if isinstance(action, (bool, np.bool_)) or not self.action_space.contains(action):
            raise ValueError(f"action must be an integer in [0, {N_ACTIONS}) (Discrete({N_ACTIONS})), got {action!r}")
        action = int(action)
        total = 0.0
        terms = dict.fromkeys(TERMS, 0.0)
        self.step_plan_ms = 0.0
        for _ in range(self.decision_period):
            reward, step_terms, terminated, truncated = self._one_step(action)
            total += reward
            for k, v in step_terms.items():
                terms[k] += v
            if terminated or truncated:
                break
        self._terms = terms
        info = self._info(self._state, episode_metrics(self._trace).to_dict() if self._done else None)
        return self.encoder.encode(), total, terminated, truncated, info

    def _check_owner(self) -> None:
        """SharedSimulationError unless this env's session is the one libsumo runs now."""
        owner = _Shared.owner() if _Shared.owner is not None else None
        taken = self._session not in session_module._ACTIVE  # a Session made elsewhere took libsumo over
        if owner is not self or _Shared.session is not self._session or os.getpid() != _Shared.pid or taken:
            raise SharedSimulationError(
                "another CTSEnv (or Session) in this process has used the simulation since this env's reset: libsumo "
                "runs one simulation per process, so run envs side by side in subprocesses "
                "(hylear_sumo.envs.make_vector_env / gymnasium.vector.AsyncVectorEnv)"
            )

    def _one_step(self, action: int) -> tuple[float, dict, bool, bool]:
        """One simulation step under ``action``: the reward, its terms, terminated, truncated."""
        session = self._session
        before = self._state
        plan = self._plan
        with self._sumo_output:
            state = session.step(action, plan.path)
        self._executed = session.last_executed_action
        self._trace.record(state, before.ego.speed, action, self._executed, self._plan_ms, plan.trace_info())
        reward, terms = reward_after_step(before, state, action, self._prev_action, self.reward_config)
        terminated = bool(state.safety.crash or state.goal)
        truncated = not terminated and (state.step >= self.max_steps or session.done)
        self._done = terminated or truncated
        self._prev_action = action
        self._state = state
        if not self._done:
            self._plan_next(state)
            self.step_plan_ms += self._plan_ms
        self.encoder.update(state.observed(), self._plan.path, action, reward)
        return reward, terms, terminated, truncated

    def render(self):
        if self.render_mode != "rgb_array" or self._state is None:
            return None
        return self.encoder.draw(RENDER_IMAGE)

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            with self._sumo_output:
                _release(self)
            self._sumo_output.close()
        self._session = None
        super().close()

    # --- parts ----------------------------------------------------------------------------------------------
    @property
    def sim_pid(self) -> int | None:
        """The id of the process that runs this env's simulation (None before the first reset)."""
        return _Shared.pid if self._session is not None else None

    @property
    def state(self) -> WorldState | None:
        """The full world state of the last step (for analysis; the agent's view is the observation)."""
        return self._state

    #: wall-clock ms the path source planned during the last ``step`` (timing, so not in ``info``, which
    #: must be the same for the same seed and actions)
    step_plan_ms: float = 0.0

    @property
    def plan(self) -> PathPlan:
        """The path source's plan that the next step follows."""
        return self._plan

    def _plan_next(self, state: WorldState) -> None:
        t0 = time.perf_counter()
        self._plan = self._paths.plan(state.observed())
        self._plan_ms = (time.perf_counter() - t0) * 1e3

    def _scene_info(self) -> dict:
        """The scene as a dict, made once per scene (its fields are flat: a copy a step does what asdict did)."""
        cached = self.__dict__.get("_scene_dict")
        if cached is None or cached[0] is not self.scene:
            cached = self._scene_dict = (self.scene, self.scene.to_dict())
        return dict(cached[1])

    def _info(self, state: WorldState, metrics: dict | None) -> dict:
        sf = state.safety
        info = {
            "scene": self._scene_info(),
            "scene_key": self.scene.key,
            "step": state.step,
            "crash": sf.crash,
            "crash_with": sf.crash_with,
            "near_miss": sf.near_miss,
            "goal": state.goal,
            "on_sidewalk": sf.on_sidewalk,
            "in_oncoming": sf.in_oncoming,
            "sumo_collision": sf.sumo_collision,
            "triggered": state.triggered,
            "min_ped_distance": float(sf.ped_distance.min()) if sf.ped_distance.size else float("inf"),
            "min_ped_ttc": float(sf.ped_ttc.min()) if sf.ped_ttc.size else float("inf"),
            "executed_action": self._executed,
            "reward_terms": dict(self._terms),
        }
        if metrics is not None:
            info["metrics"] = metrics
        return info
