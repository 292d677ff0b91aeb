"""Live SUMO scenarios as a Gymnasium env: ``gymnasium.make("hylear_sumo/SumoLive-v0", ...)``.

SUMO drives every vehicle and person of the scenario with its own models; the env's action drives the
ego, the vehicle the project takes over when it departs (docs/live.md). The observation and action
spaces, the reward, the path sources, ``decision_period`` and the ``info`` fields are those of
:class:`~hylear_sumo.envs.cts_env.CTSEnv`; only where the episodes come from differs:

* ``sumocfg`` (default: the shipped town, ``routes/town.sumocfg``) and ``ego`` (a vehicle id; default
  ``"ego"`` for the town) or ``ego_type`` (the first vehicle of that vType to depart);
* each ``reset`` reloads SUMO with a seed drawn from the env's seeded generator (``reset(seed=...)``
  makes the episodes reproducible), or ``reset(options={"seed": n})`` runs SUMO's seed ``n``;
* ``terminated`` at the end of the ego's route (the goal) or a crash; ``truncated`` at ``max_steps``
  (default ``LIVE_MAX_STEPS``) or when SUMO removes the ego; ``info["ego_lost"]`` says which.

One process, one simulation: as for CTS-v0, envs of one process share the process's libsumo and
cannot be interleaved (:class:`~hylear_sumo.envs.cts_env.SharedSimulationError`); run them side by
side in subprocesses (``gymnasium.vector.AsyncVectorEnv``).
"""

from __future__ import annotations

import os
import weakref
from collections.abc import Sequence

import gymnasium as gym
from gymnasium import spaces

from hylear_sumo import config
from hylear_sumo.envs.cts_env import CTSEnv, SharedSimulationError, sumo_output
from hylear_sumo.metrics import perceived_risk
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.observation.encoder import (
    N_ACTIONS,
    OBSERVATION_PARTS,
    ObservationEncoder,
    ObservationSpec,
    observation_spaces,
)
from hylear_sumo.observation.image import OBSERVATION_IMAGE, ImageSpec, Predictor, constant_velocity_prediction
from hylear_sumo.observation.reward import REWARD, TERMS, RewardConfig
from hylear_sumo.planning.paths import make_path_source
from hylear_sumo.sim import session as session_module
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.live import LiveScene, LiveSession, read_sumocfg, town_config


class _LiveShared:
    session: LiveSession | None = None
    pid: int | None = None
    owner: weakref.ref | None = None
    users: weakref.WeakSet = weakref.WeakSet()


def _live_session() -> LiveSession:
    s = _LiveShared.session
    if s is None or _LiveShared.pid != os.getpid():
        _LiveShared.session = s = LiveSession()
        _LiveShared.pid = os.getpid()
    return s


class SumoLiveEnv(CTSEnv):
    """A live SUMO scenario with the CTS env's spaces and reward (see the module docstring)."""

    def __init__(
        self,
        sumocfg: str | os.PathLike | None = None,
        ego: str | None = None,
        ego_type: str | None = None,
        path: str = "lane",
        observation: str | Sequence[str] = OBSERVATION_PARTS,
        max_steps: int = config.LIVE_MAX_STEPS,
        render_mode: str | None = None,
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
        obs_spec = ObservationSpec(parts=observation, image=image)
        if int(max_steps) < 1:
            raise ValueError(f"max_steps must be at least 1, got {max_steps}")
        if isinstance(decision_period, bool) or int(decision_period) != decision_period or decision_period < 1:
            raise ValueError(f"decision_period must be an integer of at least 1, got {decision_period!r}")
        if sumocfg is None:
            sumocfg = town_config()
            if ego is None and ego_type is None:
                ego = config.LIVE_TOWN_EGO
        read_sumocfg(sumocfg)  # LiveError naming a missing or broken file, before the ego choice
        self.template = LiveScene(str(sumocfg), ego, ego_type)  # LiveError for a bad ego choice
        LiveSession()._check(self.template)  # LiveError for a missing or broken configuration or ego
        self.decision_period = int(decision_period)
        self.scenes = []
        self.path_source_name = path
        self._paths = make_path_source(path)
        self.parts = obs_spec.parts
        self.max_steps = int(max_steps)
        self.render_mode = render_mode
        self.reward_config = reward
        self.image_spec = image
        self.predictor = predictor
        self.encoder = ObservationEncoder(obs_spec, predictor)
        self.observation_space = observation_spaces(obs_spec)
        self.action_space = spaces.Discrete(N_ACTIONS)
        self._session = None
        self._state = None
        self._done = True
        self._closed = False
        _LiveShared.users.add(self)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        gym.Env.reset(self, seed=seed)
        if self._closed:
            raise RuntimeError("this env is closed")
        options = options or {}
        drawn = int(self.np_random.integers(2**31 - 1))
        episode_seed = int(options["seed"]) if options.get("seed") is not None else drawn
        if not 0 <= episode_seed <= config.SEED_MAX or isinstance(options.get("seed"), bool):
            raise ValueError(f"options['seed'] must be in [0, {config.SEED_MAX}], got {options['seed']!r}")
        t = self.template
        scene = LiveScene(t.sumocfg, t.ego, t.ego_type, episode_seed)
        self._session = session = _live_session()
        session.max_steps = self.max_steps
        _LiveShared.owner = weakref.ref(self)
        with self._sumo_output:
            state = session.reset(scene)
        self.scene = scene
        self._context = EpisodeContext.of(session, episode_seed)
        self._paths.reset(self._context)
        self._trace = Trace(static_risk=perceived_risk.static_points(self._context))
        self._trace.record(state, state.ego.speed, -1, -1, 0.0)
        self._prev_action = None
        self._executed = -1
        self._terms = dict.fromkeys(TERMS, 0.0)
        self._state = state
        self._done = False
        self._plan_next(state)
        self.encoder.reset(session.network.road_map, state.observed(), self._plan.path)
        return self.encoder.encode(), self._info(state, None)

    def _check_owner(self) -> None:
        owner = _LiveShared.owner() if _LiveShared.owner is not None else None
        taken = self._session not in session_module._ACTIVE
        if owner is not self or _LiveShared.session is not self._session or os.getpid() != _LiveShared.pid or taken:
            raise SharedSimulationError(
                "another env (or Session) in this process has used the simulation since this env's reset: libsumo "
                "runs one simulation per process, so run envs side by side in subprocesses"
            )

    def _info(self, state, metrics):
        info = super()._info(state, metrics)
        session = self._session
        info["ego_lost"] = bool(session is not None and session.ego_lost)
        info["in_radius"] = len(state.actors)
        return info

    def close(self) -> None:
        if not self._closed:
            self._closed = True
            _LiveShared.users.discard(self)
            if not len(_LiveShared.users) and _LiveShared.session is not None and _LiveShared.pid == os.getpid():
                with self._sumo_output:
                    _LiveShared.session.close()
                _LiveShared.session = None
            self._sumo_output.close()
        self._session = None
        gym.Env.close(self)
