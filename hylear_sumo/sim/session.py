"""The simulation session: one libsumo simulation per process, reused across episodes.

SUMO holds the network, the clock, every actor (the ego, parked and moving cars, pedestrians) and its
own collision report. The project computes every pose: the ego through its bicycle model and path
tracker, the other actors through their scripts, and pushes them into SUMO each step with
``moveToXY`` (ego: ``keepRoute=2``, speed mode 0, lane-change mode 0), so SUMO's state, FCD output
and GUI show exactly what the project's checks see. Where the ego leaves the lanes it may use, SUMO
keeps it off-lane where it is put.

Between episodes the session removes the actors and inserts the next scene's: SUMO is not
restarted, and only a change of layout reloads the network (``simulation.load``).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.scenarios.catalogue import Scenario, get_scenario
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.scenarios.scripts import ScriptedActors
from hylear_sumo.sim import safety
from hylear_sumo.sim.base import ACTIVE, SessionBase, front_bumper, sumo_angle
from hylear_sumo.sim.ego import EgoKinematics
from hylear_sumo.sim.network import Network, net_file
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE, Actors, WorldState

os.environ.setdefault("LIBSUMO_AS_TRACI", "quiet")  # silences libsumo's pyarrow version notice
import libsumo  # noqa: E402

_ACTIVE = ACTIVE  # the sessions holding this process's simulation (sim.base; the envs check it)


class SessionError(RuntimeError):
    """SUMO refused something the session asked of it."""


def routes_file(layout: str) -> Path:
    return config.data_root() / "routes" / f"{layout}.rou.xml"


def vtypes_file() -> Path:
    return config.data_root() / "routes" / config.VTYPES_FILE


def sumo_args(layout: str, fcd_file: Path | None, log_file: Path | None, seed: int) -> list[str]:
    args = [
        "-n",
        str(net_file(layout)),
        "-a",
        str(vtypes_file()),
        "-r",
        str(routes_file(layout)),
        "--step-length",
        str(config.STEP_LENGTH),
        "--begin",
        "0",
        "--no-step-log",
        "true",
        "--time-to-teleport",
        "-1",
        "--collision.action",
        "warn",
        "--collision.check-junctions",
        "true",
        "--seed",
        str(seed),
    ]
    if log_file is not None:
        args += ["--error-log", str(log_file)]
    if fcd_file is not None:
        args += ["--fcd-output", str(fcd_file)]
    return args


@dataclass
class LayoutWorld:
    """What the session knows of the loaded layout: lanes, the road raster, node positions."""

    network: Network
    routes: dict[tuple[str, ...], Polyline] = field(default_factory=dict)

    def centre_line(self, edges: tuple[str, ...], lane_index: int) -> Polyline:
        key = (*edges, str(lane_index))
        if key not in self.routes:
            self.routes[key] = self.network.centre_line(edges, lane_index)
        return self.routes[key]


class Session(SessionBase):
    """Runs scenes on libsumo. ``reset(scene)`` then ``step(action, path)`` until the episode ends
    (a :class:`~hylear_sumo.sim.base.SimSession`)."""

    def __init__(self, fcd_file: Path | None = None, log_file: Path | None = None, seed: int = 0) -> None:
        """``seed``: SUMO's, a whole number in [0, ``config.SEED_MAX``] (``ValueError`` otherwise)."""
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or not 0 <= seed <= config.SEED_MAX:
            raise ValueError(f"a SUMO seed is a whole number in [0, {config.SEED_MAX}], got {seed!r}")
        self._claim_simulation()
        self.fcd_file = fcd_file
        self.log_file = log_file
        self.seed = int(seed)
        self.layout: str | None = None
        self.worlds: dict[str, LayoutWorld] = {}
        self._started = False
        self._sumo_ids: list[str] = []  # SUMO vehicle ids of the current episode, the ego first
        self._person_ids: list[str] = []  # SUMO person ids of the pedestrians (config.CTS_PEDESTRIANS_AS_PERSONS)
        self._episode = 0
        self.scenario: Scenario | None = None
        self.scene: Scene | None = None

    # --- life cycle ------------------------------------------------------------------------------------
    def _load_layout(self, layout: str) -> None:
        args = sumo_args(layout, self.fcd_file, self.log_file, self.seed)
        try:
            if not self._started:
                libsumo.start(["sumo", *args])
                self._started = True
            else:
                libsumo.simulation.load(args)
        except libsumo.TraCIException as exc:  # pragma: no cover - SUMO's own message is the point
            raise SessionError(f"SUMO could not load layout {layout}: {exc}") from exc
        self.layout = layout
        self._sumo_ids = []
        self._person_ids = []
        if layout not in self.worlds:
            self.worlds[layout] = LayoutWorld(Network(layout))

    def close(self) -> None:
        """Closes SUMO; a later ``reset`` starts it again (another Session may have taken over)."""
        if self._started:
            libsumo.close()
            self._started = False
        self.layout = None
        self._sumo_ids = []
        self._person_ids = []
        self._release_simulation()

    @property
    def world(self) -> LayoutWorld:
        assert self.layout is not None
        return self.worlds[self.layout]

    # --- episodes --------------------------------------------------------------------------------------
    def reset(self, scene: Scene) -> WorldState:
        scenario = get_scenario(scene.scenario)
        if self not in ACTIVE:  # another session took libsumo over: take it back
            self._claim_simulation()
        if scenario.layout != self.layout:
            self._load_layout(scenario.layout)
        else:
            self._remove_actors()
        self.scenario, self.scene = scenario, scene
        self._episode += 1
        world = self.world
        spec = scenario.ego
        route = world.centre_line(spec.edges, spec.lane_index)
        start_s = route.length - spec.length if spec.end_at_lane_end else spec.start
        self.route, self.start_s, self.goal_s = route, start_s, start_s + spec.length
        gx, gy, _ = route.pose(self.goal_s)
        self.goal_xy = (gx, gy)
        x, y, h = route.pose(start_s)
        self.ego = EgoKinematics(x, y, h, spec.initial_speed)
        anchors = {}
        if scenario.pedestrian is not None and scenario.pedestrian.anchor:
            anchors[scenario.pedestrian.anchor] = world.network.node_xy(scenario.pedestrian.anchor)
        self.actors = ScriptedActors.for_scene(scenario, scene, route, start_s, anchors)
        self._roles = self.actors.roles
        self._ids = self.actors.ids
        n_ped = len(self.actors.pedestrians)
        self._kind = np.array([PEDESTRIAN] * n_ped + [VEHICLE] * len(self.actors.cars), dtype=np.int8)
        self._length = np.array([2 * config.PEDESTRIAN_RADIUS] * n_ped + [config.CAR_LENGTH] * len(self.actors.cars))
        self._width = np.array([2 * config.PEDESTRIAN_RADIUS] * n_ped + [config.CAR_WIDTH] * len(self.actors.cars))
        self._xy, self._heading = self.actors.poses()
        self._prev_xy, self._prev_heading = self._xy, self._heading
        self._velocity = np.zeros_like(self._xy)
        self._moving = np.array([True] * n_ped + [c.spec.role != "parked" for c in self.actors.cars])
        self._insert_actors()
        self.step_count = 0
        self.time = 0.0
        self._accel = 0.0
        self._steer = 0.0
        self._done = False
        return self._state()

    def _insert_actors(self) -> None:
        ep = self._episode
        ego_id = f"ego.{ep}"
        ego_route = self.scenario.ego_sumo_route
        slots: dict[str, int] = {}
        try:
            libsumo.vehicle.add(
                ego_id, ego_route, typeID="ego", depart="now", departLane="1", departPos="1", departSpeed="0"
            )
            self._sumo_ids = [ego_id]
            self._mirror: list[tuple[str, int]] = []  # (SUMO id, index into the actor arrays)
            n_ped = len(self.actors.pedestrians)
            for j, (car_id, car) in enumerate(zip(self._ids[n_ped:], self.actors.cars)):
                sumo_id = f"{car_id}.{ep}"
                k = slots.get(car.spec.sumo_route, 0)
                slots[car.spec.sumo_route] = k + 1
                # parked cars ("ignoring" class) wait on the sidewalk lane, moving ones on the driving
                # lane, in slots 6 m apart, until _push puts them where the scene says
                parked = car.spec.role == "parked"
                libsumo.vehicle.add(
                    sumo_id,
                    car.spec.sumo_route,
                    typeID="parked" if parked else "car",
                    depart="now",
                    departLane="0" if parked else "1",
                    departPos=str(5.0 + 6.0 * k),
                    departSpeed="0",
                )
                self._sumo_ids.append(sumo_id)
                self._mirror.append((sumo_id, n_ped + j))
            as_persons = config.CTS_PEDESTRIANS_AS_PERSONS
            self._person_ids = []
            for j, ped_id in enumerate(self._ids[:n_ped]):
                sumo_id = f"{ped_id}.{ep}"
                if as_persons:  # SUMO persons of type "walker", placed by person.moveToXY (docs/decisions.md)
                    edges = libsumo.route.getEdges(f"pedestrians_{self.layout}")
                    libsumo.person.add(sumo_id, edges[0], 60.0 + 6.0 * j, typeID="walker")
                    libsumo.person.appendWalkingStage(sumo_id, edges, -1.0)
                    self._person_ids.append(sumo_id)
                else:  # the workaround: small vehicles of type "pedestrian"
                    libsumo.vehicle.add(
                        sumo_id,
                        f"pedestrians_{self.layout}",
                        typeID="pedestrian",
                        depart="now",
                        departLane="1",
                        departPos=str(60.0 + 6.0 * j),
                        departSpeed="0",
                    )
                    self._sumo_ids.append(sumo_id)
                self._mirror.append((sumo_id, j))
            # insert, then place: a vehicle placed off its lanes before its insertion crashes SUMO 1.28's
            # FCD output
            libsumo.simulationStep()
            self._person_set = frozenset(self._person_ids)
            persons = libsumo.person.getIDList()
            missing = [i for i in self._sumo_ids if i not in libsumo.vehicle.getIDList()]
            missing += [i for i in self._person_ids if i not in persons]
            if missing:
                raise SessionError(f"SUMO did not insert {missing}")
            for sumo_id in self._sumo_ids:
                libsumo.vehicle.setSpeedMode(sumo_id, 0)
                libsumo.vehicle.setLaneChangeMode(sumo_id, 0)
                libsumo.vehicle.setSpeed(sumo_id, 0.0)
            self._push(all_actors=True)
            libsumo.simulationStep()
        except libsumo.TraCIException as exc:
            raise SessionError(f"SUMO refused the scene {self.scene.key}: {exc}") from exc

    def _remove_actors(self) -> None:
        for sumo_id in self._sumo_ids:
            try:
                libsumo.vehicle.remove(sumo_id)
            except libsumo.TraCIException:
                pass  # already gone
        for sumo_id in self._person_ids:
            try:
                libsumo.person.remove(sumo_id)
            except libsumo.TraCIException:
                pass
        self._sumo_ids = []
        self._person_ids = []

    def _push(self, all_actors: bool = False) -> None:
        """Mirror the project's poses into SUMO (vehicles by their front bumper, as SUMO places them)."""
        fx, fy, angle = self._ego_front()
        libsumo.vehicle.moveToXY(self._sumo_ids[0], "", -1, fx, fy, angle, keepRoute=2)
        persons = self._person_set
        for sumo_id, idx in self._mirror:
            if not (all_actors or self._moving[idx]):
                continue
            x, y = self._xy[idx]
            h = self._heading[idx]
            if sumo_id in persons:  # a person is placed by its centre
                libsumo.person.moveToXY(sumo_id, "", x, y, sumo_angle(h), keepRoute=2)
                continue
            fx, fy, angle = front_bumper(x, y, h, self._length[idx])
            libsumo.vehicle.moveToXY(sumo_id, "", -1, fx, fy, angle, keepRoute=2)

    def step(self, action: int, path: Polyline | None = None) -> WorldState:
        """Advance one step with speed ``action`` (0, 1, 2) along ``path`` (default: the lane)."""
        if self._done:
            raise SessionError("the episode has ended; call reset()")
        self._prev_heading = self._heading
        self._drive_ego(action, path)
        prev = self._prev_xy = self._xy
        ego_s, ego_lat = self.route.project(self.ego.x, self.ego.y)
        self.actors.step(ego_s, config.STEP_LENGTH)
        self._xy, self._heading = self.actors.poses()
        self._velocity = (self._xy - prev) / config.STEP_LENGTH
        try:
            self._push()
            libsumo.simulationStep()
        except libsumo.TraCIException as exc:
            raise SessionError(f"SUMO failed in {self.scene.key} at step {self.step_count}: {exc}") from exc
        self.step_count += 1
        self.time = self.step_count * config.STEP_LENGTH
        state = self._state(ego_s, ego_lat)
        if state.safety.crash or state.goal or self.step_count >= config.MAX_STEPS:
            self._done = True
        return state

    def executed_action(self, action: int) -> int:
        """The action the scenario's speed band lets through (benchmark.md section 3)."""
        band = self.scenario.speed_band if self.scenario else None
        if band is None:
            return action
        if self.ego.speed < band[0] - 1e-9:
            return 0
        if self.ego.speed > band[1] + 1e-9:
            return 2
        return action

    def _state(self, s: float | None = None, lat: float | None = None) -> WorldState:
        """The world as it is now; ``s`` and ``lat`` are the ego's route frame when already known."""
        e = self.ego
        if s is None or lat is None:
            s, lat = self.route.project(e.x, e.y)
        actors = Actors(
            ids=self._ids,
            roles=self._roles,
            kind=self._kind,
            xy=self._xy,
            heading=self._heading,
            velocity=self._velocity,
            length=self._length,
            width=self._width,
            visible=np.ones(len(self._ids), dtype=bool),
        )
        return self._checked_state(
            actors,
            s,
            lat,
            self.world.network.road_map,
            config.LANE_WIDTH,
            self._prev_xy,
            self._prev_heading,
            self._sumo_collision(libsumo, self._sumo_ids[0]),
            self.actors.any_triggered(),
            *self._prefilters(),
        )

    def _prefilters(self) -> tuple[np.ndarray, bool]:
        """The pre-filters of the checks (:meth:`SessionBase._checked_state`), on Python floats for the
        scene's few actors: the mask of the vehicles whose footprint can touch the ego's now (centres
        closer than the two half-diagonals), and whether any actor can have come near the ego since the
        last sample (the reach test :func:`~hylear_sumo.sim.safety.swept_crash` starts with, its moves
        and gaps), both with ``config.CHECK_PREFILTER_MARGIN`` for the rounding between the two."""
        e = self.ego
        ex, ey, margin, half = e.x, e.y, config.CHECK_PREFILTER_MARGIN, safety.EGO_HALF_DIAGONAL
        sweep_reach = self._ego_sweep_reach()
        touch, sweep = [], False
        rows = zip(
            self._xy.tolist(),
            self._prev_xy.tolist(),
            self._heading.tolist(),
            self._prev_heading.tolist(),
            self._kind.tolist(),
            self._length.tolist(),
            self._width.tolist(),
        )
        for (x, y), (qx, qy), h, qh, kind, length, width in rows:
            reach = math.hypot(length / 2, width / 2)
            gap = math.hypot(x - ex, y - ey) - half - reach
            touch.append(kind == VEHICLE and gap <= margin)
            sweep = sweep or gap <= sweep_reach + math.hypot(x - qx, y - qy) + abs(safety.wrap_angle(h - qh)) * reach
        return np.array(touch, dtype=bool), sweep
