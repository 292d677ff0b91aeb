"""What the CTS session and the live session share: the Protocol the runner drives, and their common base.

:class:`SimSession` is everything the episode loop (:func:`hylear_sumo.runner.episode.run_episode`,
:func:`~hylear_sumo.runner.episode.drive`), :meth:`hylear_sumo.sim.context.EpisodeContext.of` and the
envs use of a session; :class:`~hylear_sumo.sim.session.Session` (SUMO mirrors the project's poses) and
:class:`~hylear_sumo.sim.live.LiveSession` (SUMO drives the world) both conform. :class:`SessionBase` is
the code they had twice: one libsumo simulation per process, moving the ego by the action and the path,
placing it in SUMO by its front bumper, and turning the actors of a step into a checked
:class:`~hylear_sumo.sim.world.WorldState`.
"""

from __future__ import annotations

import math
from typing import Protocol, runtime_checkable

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.scenarios.catalogue import Scenario
from hylear_sumo.sim import safety
from hylear_sumo.sim.ego import EgoKinematics
from hylear_sumo.sim.network import OFFROAD, ROAD, SIDEWALK, Network, RoadMap
from hylear_sumo.sim.world import Actors, EgoState, Safety, WorldState

#: The sessions that hold this process's libsumo simulation (at most one: libsumo runs one per process).
ACTIVE: list[SessionBase] = []
_EMPTY, _EMPTY_BOOL = np.zeros(0), np.zeros(0, dtype=bool)
_NO_PEDESTRIANS = safety.PedestrianChecks(_EMPTY, _EMPTY_BOOL, False, _EMPTY)


class _HasNetwork(Protocol):
    @property
    def network(self) -> Network: ...


@runtime_checkable
class SimSession(Protocol):
    """A session the runner drives: ``reset(scene)``, then ``step(action, path)`` until ``done``.

    After ``reset`` it holds the episode's ``scene`` and ``scenario``, the ego's ``route`` with
    ``start_s`` and ``goal_s``, and ``world.network``: what :class:`~hylear_sumo.sim.context.EpisodeContext`
    gives the agent. ``fixed_actors``: whether the actors are the same from the first step to the last
    (CTS), so that the trace keeps per-actor columns; live actors come and go.
    """

    scene: object
    scenario: Scenario | None
    route: Polyline
    start_s: float
    goal_s: float
    fixed_actors: bool

    @property
    def world(self) -> _HasNetwork: ...

    @property
    def done(self) -> bool: ...

    @property
    def last_executed_action(self) -> int: ...

    def reset(self, scene) -> WorldState: ...

    def step(self, action: int, path: Polyline | None = None) -> WorldState: ...

    def close(self) -> None: ...


def sumo_angle(heading: float) -> float:
    """SUMO's angle (degrees clockwise from north) of a heading (radians counter-clockwise from east)."""
    return 90.0 - math.degrees(heading)


def front_bumper(x: float, y: float, heading: float, length: float) -> tuple[float, float, float]:
    """Where SUMO places a vehicle (its front bumper) and SUMO's angle, from the footprint's centre."""
    half = length / 2.0
    return x + half * math.cos(heading), y + half * math.sin(heading), sumo_angle(heading)


class SessionBase:
    """The part of a session that is the same in CTS and live mode (see the module docstring)."""

    fixed_actors = True
    ego: EgoKinematics
    route: Polyline
    goal_xy: tuple[float, float]
    start_s: float
    goal_s: float
    step_count: int
    time: float
    _done = True
    _executed = -1
    _accel = 0.0
    _steer = 0.0

    # --- one simulation per process ----------------------------------------------------------------------
    def _claim_simulation(self) -> None:
        """Close every other session of this process (libsumo runs one simulation per process)."""
        for other in list(ACTIVE):
            if other is not self:
                other.close()
        if self not in ACTIVE:
            ACTIVE.append(self)

    def _release_simulation(self) -> None:
        if self in ACTIVE:
            ACTIVE.remove(self)

    def close(self) -> None:  # pragma: no cover - each session closes its own simulation
        raise NotImplementedError

    def __enter__(self):
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- the loop's view ---------------------------------------------------------------------------------
    @property
    def done(self) -> bool:
        return self._done

    @property
    def last_executed_action(self) -> int:
        return self._executed

    def executed_action(self, action: int) -> int:
        """The action the scenario lets through (CTS speed bands override it; by default all pass)."""
        return action

    # --- a step ------------------------------------------------------------------------------------------
    def _drive_ego(self, action: int, path: Polyline | None) -> None:
        """Move the ego model one step with ``action`` along ``path`` (default: the route)."""
        self._executed = self.executed_action(action)
        accel = config.ACTION_ACCELERATIONS[self._executed]
        self._prev_pose = (self.ego.x, self.ego.y, self.ego.heading)
        self._accel, self._steer = self.ego.step(accel, path if path is not None else self.route)

    def _ego_sweep_reach(self) -> float:
        """The pre-filters' reach of the check between samples: what the ego's footprint moved in the last
        step (its centre's move and its turn times the half-diagonal, as :func:`safety.swept_crash`
        measures it), the sweep's resolution and ``config.CHECK_PREFILTER_MARGIN``; -inf before the first
        step (nothing to sweep)."""
        if self.step_count == 0:
            return -math.inf
        e, (px, py, ph) = self.ego, self._prev_pose
        ego_move = math.hypot(e.x - px, e.y - py) + abs(safety.wrap_angle(e.heading - ph)) * safety.EGO_HALF_DIAGONAL
        return ego_move + config.SWEEP_RESOLUTION + config.CHECK_PREFILTER_MARGIN

    def _ego_front(self) -> tuple[float, float, float]:
        e = self.ego
        return front_bumper(e.x, e.y, e.heading, config.EGO_LENGTH)

    def _sumo_collision(self, sumo, ego_id: str) -> bool:
        """SUMO's own collision report for the ego this step (kept beside the project's checks)."""
        return self.step_count > 0 and any(ego_id in (c.collider, c.victim) for c in sumo.simulation.getCollisions())

    def _checked_state(
        self,
        actors: Actors,
        s: float,
        lat: float,
        road_map: RoadMap,
        lane_width: float,
        prev_xy: np.ndarray | None,
        prev_heading: np.ndarray,
        sumo_collision: bool,
        triggered: bool,
        crash_vehicles: np.ndarray | None = None,
        sweep: bool = True,
    ) -> WorldState:
        """The world now, with the project's checks on the ego's footprint (hylear_sumo.sim.safety).

        Sets the pedestrians' line-of-sight flags in ``actors.visible``. ``prev_xy`` and ``prev_heading``
        are the actors' poses at the last sample (for the check between samples; ``prev_xy`` may be None
        where ``sweep`` is False); ``lane_width`` the ego
        lane's, for the oncoming-lane flag. Pre-filters a session may give, which skip only what cannot
        change a result: ``crash_vehicles``, a mask of the vehicles that can touch the footprint now
        (default all); ``sweep=False`` where no actor can have come near the ego between the samples.
        """
        e = self.ego
        peds = actors.pedestrians
        any_peds = bool(peds.any())
        if any_peds:
            actors.visible[peds] = safety.pedestrian_visibility(e.x, e.y, e.heading, actors)
            ped = safety.actors_pedestrian_checks(e.x, e.y, e.heading, e.speed, actors)
        else:  # what pedestrian_checks gives for none, without its numpy calls
            ped = _NO_PEDESTRIANS
        classes = safety.road_classes_under(road_map, e.x, e.y, e.heading)
        present = set(classes.tolist())  # the classes under the footprint (a few dozen cells, three classes)
        crash_with = safety.crash_check(
            e.x, e.y, e.heading, actors, classes, ped_hit=ped.hit, vehicles=crash_vehicles, offroad=OFFROAD in present
        )
        if not crash_with and sweep and self.step_count > 0:  # a contact between the last sample and this one
            crash_with = safety.swept_crash(
                self._prev_pose,
                (e.x, e.y, e.heading),
                actors,
                prev_xy,
                prev_heading,
                ped_clearance=ped.clearance if any_peds else None,
            )
        report = Safety(
            crash=bool(crash_with),
            crash_with=crash_with,
            near_miss=not crash_with and ped.near_miss,
            ped_distance=ped.clearance,
            ped_ttc=ped.ttc,
            on_sidewalk=SIDEWALK in present,
            in_oncoming=lat < -(lane_width - config.EGO_WIDTH / 2.0) and ROAD in present,
            sumo_collision=sumo_collision,
        )
        goal = not crash_with and math.hypot(e.x - self.goal_xy[0], e.y - self.goal_xy[1]) <= config.GOAL_TOLERANCE
        return WorldState(
            step=self.step_count,
            time=self.time,
            ego=EgoState(e.x, e.y, e.heading, e.speed, self._accel, self._steer, s, lat),
            actors=actors,
            route=self.route,
            goal_s=self.goal_s,
            start_s=self.start_s,
            triggered=triggered,
            safety=report,
            goal=goal,
        )
