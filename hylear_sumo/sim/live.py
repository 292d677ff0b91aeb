"""Live mode: SUMO drives the world, the project drives the ego (docs/live.md).

In the CTS scenarios SUMO is a mirror of poses the project computes (:mod:`hylear_sumo.sim.session`).
Here it is the other way round: any SUMO scenario (a ``.sumocfg``) runs with SUMO's own models (car
following, lane changing, the striping pedestrian model on sidewalks, walking areas and crossings,
teleports after jams), and the project takes over one vehicle, the ego, the moment it departs: from
then on the ego is moved every step by the same bicycle model and path tracker as in CTS
(``moveToXY``, speed mode 0), along the path its agent chooses, and SUMO's other road users react to it.

The world is read back from SUMO through two context subscriptions on the ego, one for vehicles
and one for persons, within :data:`~hylear_sumo.config.LIVE_SUBSCRIPTION_RADIUS`: the cost of a step
grows with the road users near the ego, not with the size of the city. Persons on sidewalks,
crossings and walking areas, and persons SUMO lets walk on a road, all come through the same
subscription. The set of actors changes from step to step (persons arrive, SUMO teleports or removes
them): a :class:`~hylear_sumo.sim.world.WorldState` holds whoever is near the ego now.

The session produces the types of the CTS session (``WorldState``, and through
:func:`hylear_sumo.runner.live.run_live_episode` an ``EpisodeContext``), so every agent, path source
and safety check works unchanged; its scene and scenario are :class:`LiveScene` and a
:class:`~hylear_sumo.scenarios.catalogue.Scenario` whose id starts with ``live:``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.scenarios.catalogue import EgoRoute, Scenario
from hylear_sumo.sim import safety
from hylear_sumo.sim import session as session_module
from hylear_sumo.sim.base import SessionBase
from hylear_sumo.sim.ego import EgoKinematics
from hylear_sumo.sim.live_config import (  # noqa: F401 - re-exported
    LIVE_PREFIX,
    Demand,
    LiveConfig,
    LiveError,
    LiveRouteError,
    LiveScene,
    LiveSumoError,
    check_scene,
    gui_binary,
    read_demand,
    read_sumocfg,
    town_config,
)
from hylear_sumo.sim.network import OFFROAD, Network, NetworkError
from hylear_sumo.sim.session import SessionError
from hylear_sumo.sim.world import PEDESTRIAN, VEHICLE, Actors, WorldState

libsumo = session_module.libsumo  # imported there with the quiet environment setting
_tc = libsumo.constants
_POS, _ANGLE, _SPEED, _LENGTH, _WIDTH = _tc.VAR_POSITION, _tc.VAR_ANGLE, _tc.VAR_SPEED, _tc.VAR_LENGTH, _tc.VAR_WIDTH
_VEHICLE_VARS = [_POS, _ANGLE, _SPEED, _LENGTH, _WIDTH]
_PERSON_VARS = [_POS, _ANGLE, _SPEED]
_clock = time.perf_counter
#: The vehicle class whose lanes the ego's route follows (the ego model is a car).
EGO_VCLASS = "passenger"


# --- the network ------------------------------------------------------------------------------------
_NETS: dict[tuple[str, float], object] = {}


def _sumolib_net(path: Path):
    import sumolib

    key = (str(path), path.stat().st_mtime)
    if key not in _NETS:
        _NETS.clear()  # one city at a time
        _NETS[key] = sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)
    return _NETS[key]


_ROUTES_CHECKED: dict[tuple, Demand] = {}  # the value keeps the keyed demand (and so its id) alive


def check_routes(cfg: LiveConfig, demand: Demand) -> None:
    """:class:`LiveRouteError` for the first explicit route of ``demand`` that names an edge the net lacks
    or two consecutive edges without a connection: SUMO would stop at that vehicle's insertion (a
    traceback in the middle of a run), so it is found before SUMO starts. Trips SUMO routes itself, and
    connections closed to a vehicle's class, are SUMO's to report (:class:`LiveSumoError`)."""
    key = (str(cfg.net_file), cfg.net_file.stat().st_mtime_ns, id(demand))
    if key in _ROUTES_CHECKED or not demand.routes:
        return
    net = _sumolib_net(cfg.net_file)
    for edges, vid, fname in demand.routes:
        for a, b in zip(edges, edges[1:] + (None,)):
            if not net.hasEdge(a):
                raise LiveRouteError(
                    f"--sumocfg {cfg.path.name}: the route of {vid} ({fname}) names edge {a}, which "
                    f"{cfg.net_file.name} does not have"
                )
            if b is not None and net.hasEdge(b) and net.getEdge(b) not in net.getEdge(a).getOutgoing():
                raise LiveRouteError(
                    f"--sumocfg {cfg.path.name}: the route of {vid} ({fname}) cannot be built: no "
                    f"connection from edge {a} to edge {b}"
                )
    if len(_ROUTES_CHECKED) > 16:
        _ROUTES_CHECKED.clear()
    _ROUTES_CHECKED[key] = demand


class LiveNetwork(Network):
    """Any SUMO network, read by sumolib, with its road raster limited to a box (the ego's surroundings).

    ``route_lanes`` follows the ego's edges on the lanes that connect them, whatever their index.
    """

    def __init__(self, net_file: Path, clip: tuple[float, float, float, float] | None = None) -> None:
        self.layout = LIVE_PREFIX + net_file.name.removesuffix(".net.xml")
        self.path = net_file
        self.net = _sumolib_net(net_file)
        self.clip = clip

    def _inside(self, shape: np.ndarray) -> bool:
        if self.clip is None:
            return True
        x0, y0, x1, y1 = self.clip
        lo, hi = shape.min(axis=0), shape.max(axis=0)
        return bool(hi[0] >= x0 and lo[0] <= x1 and hi[1] >= y0 and lo[1] <= y1)

    def lanes(self):
        return [lane for lane in super().lanes() if self._inside(lane.shape)]

    def junction_shapes(self) -> list[np.ndarray]:
        return [s for s in super().junction_shapes() if self._inside(s)]

    def route_lanes(self, edges: tuple[str, ...], lane_index: int) -> list[str]:
        ids: list[str] = []
        current = lane_index
        for a, b in zip(edges, edges[1:]):
            edge = self.net.getEdge(a)
            options = []
            for lane in edge.getLanes():
                if not lane.allows(EGO_VCLASS):
                    continue
                for c in lane.getOutgoing():
                    if c.getTo().getID() == b and c.getToLane().allows(EGO_VCLASS):
                        options.append((abs(lane.getIndex() - current), lane.getIndex(), lane, c))
                        break
            if not options:
                raise NetworkError(f"no connection from {a} to {b} for a {EGO_VCLASS} car")
            _, _, lane, conn = min(options, key=lambda o: (o[0], -o[1]))
            ids.append(lane.getID())
            if conn.getViaLaneID():
                ids.append(conn.getViaLaneID())
            current = conn.getToLane().getIndex()
        last = self.net.getEdge(edges[-1])
        lanes = [ln for ln in last.getLanes() if ln.allows(EGO_VCLASS)] or last.getLanes()
        ids.append(min(lanes, key=lambda ln: abs(ln.getIndex() - current)).getID())
        return ids


def gui_backend():
    """The pure-Python TraCI client (libsumo cannot drive sumo-gui); the same API as libsumo.

    ``traci.main`` and not ``traci``: with ``LIBSUMO_AS_TRACI`` set, as this package sets it, ``import
    traci`` hands back libsumo itself.
    """
    import traci.main

    return traci.main


def merge_options(defaults: tuple[str, ...], extra: tuple[str, ...]) -> list[str]:
    """SUMO options as ``--name value`` pairs, ``extra`` replacing the ``defaults`` of the same name
    (SUMO refuses an option given twice)."""
    pairs = dict(zip(defaults[::2], defaults[1::2]))
    pairs.update(zip(extra[::2], extra[1::2]))
    return [item for kv in pairs.items() for item in kv]


# --- the session -----------------------------------------------------------------------------------------
@dataclass
class _LiveWorld:
    network: LiveNetwork


class LiveSession(SessionBase):
    """Runs a SUMO scenario live (a :class:`~hylear_sumo.sim.base.SimSession`). ``reset(LiveScene)`` waits
    for the ego's departure and takes it over; ``step(action, path)`` until ``done`` (goal = end of the
    ego's route, crash, step limit, or the ego gone from SUMO).

    ``reset`` accepts a :class:`LiveScene` (or a seed for the scene given here), so that
    :func:`hylear_sumo.runner.episode.run_episode` drives it like the CTS session.
    """

    fixed_actors = False  # SUMO's road users come and go: no per-actor trace columns

    def __init__(
        self,
        sumocfg: str | Path | None = None,
        ego: str | None = None,
        ego_type: str | None = None,
        *,
        fcd_file: Path | None = None,
        log_file: Path | None = None,
        gui: bool = False,
        radius: float = config.LIVE_SUBSCRIPTION_RADIUS,
        max_steps: int = config.LIVE_MAX_STEPS,
        sumo_options: tuple[str, ...] = (),
        end_on_crash: bool = True,
        traci_binary: str | None = None,
    ) -> None:
        self.fcd_file, self.log_file = fcd_file, log_file
        self.radius = float(radius)
        self.max_steps = int(max_steps)
        self.sumo_options = tuple(sumo_options)
        self.gui = gui
        self.end_on_crash = end_on_crash  # perf live drives on through crashes (the flags stay)
        # --gui runs the session through TraCI with sumo-gui; ``traci_binary`` through TraCI with another
        # SUMO binary (the tests drive the TraCI path with the headless sumo)
        self._binary = gui_binary() if gui else traci_binary
        self._sumo = gui_backend() if self._binary else libsumo
        self._started = False
        self._done = True
        self._roads: dict[tuple, LiveNetwork] = {}
        self.scene: LiveScene | None = None
        self.default_scene = LiveScene(str(sumocfg), ego, ego_type) if sumocfg is not None else None
        if self.default_scene is not None:
            self._check(self.default_scene)

    # --- life cycle --------------------------------------------------------------------------------------
    def _check(self, scene: LiveScene) -> LiveConfig:
        cfg, demand = check_scene(scene)
        if demand is not None:
            check_routes(cfg, demand)
        return cfg

    def _args(self, cfg: LiveConfig, seed: int) -> list[str]:
        args = [
            "-c",
            str(cfg.path),
            "--step-length",
            str(config.STEP_LENGTH),
            "--seed",
            str(int(seed)),
            *merge_options(config.LIVE_SUMO_OPTIONS, self.sumo_options),
        ]
        if self.log_file is not None:
            args += ["--error-log", str(self.log_file)]
        if self.fcd_file is not None:
            args += ["--fcd-output", str(self.fcd_file)]
        if self.gui:
            args += ["--start", "true", "--quit-on-end", "true"]
        return args

    def _load(self, cfg: LiveConfig, seed: int) -> None:
        self._claim_simulation()
        args = self._args(cfg, seed)
        try:
            if not self._started:
                self._sumo.start([self._binary or "sumo", *args])
                self._started = True
            else:
                self._sumo.load(args)  # libsumo and traci both have it at the top level
        except self._sumo.TraCIException as exc:
            self._started = False
            raise LiveError(f"SUMO could not load {cfg.path.name}: {str(exc).strip()}") from None

    def close(self) -> None:
        if self._started:
            try:
                self._sumo.close()
            except Exception:  # noqa: BLE001 - closing what may already be gone
                pass
            self._started = False
        self._done = True
        self._release_simulation()

    def _fatal(self, exc: Exception) -> LiveSumoError:
        """SUMO's fatal error (its simulation is gone) as one line; the session is closed."""
        name = Path(self.scene.sumocfg).name if self.scene is not None else "the configuration"
        self.close()
        return LiveSumoError(f"SUMO stopped the simulation of {name}: {str(exc).strip()}")

    # --- episodes ----------------------------------------------------------------------------------------
    def reset(self, scene: LiveScene | int | None = None) -> WorldState:
        """Start (or reload) SUMO with the scene's seed, wait for the ego's departure, take it over."""
        if scene is None or isinstance(scene, int):
            if self.default_scene is None:
                raise LiveError("no live scene: give one to reset() or a sumocfg to LiveSession()")
            scene = LiveScene(
                self.default_scene.sumocfg, self.default_scene.ego, self.default_scene.ego_type, int(scene or 0)
            )
        cfg = self._check(scene)
        self.scene = scene
        self._load(cfg, scene.seed)
        sumo = self._sumo
        ego_id = self._wait_for_departure(scene)
        self.ego_id = ego_id
        try:
            sumo.vehicle.setLaneChangeMode(ego_id, 0)
            sumo.vehicle.setLength(ego_id, config.EGO_LENGTH)
            sumo.vehicle.setWidth(ego_id, config.EGO_WIDTH)
            edges = tuple(sumo.vehicle.getRoute(ego_id))
            lane_index = int(sumo.vehicle.getLaneIndex(ego_id))
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO refused the takeover of {ego_id}: {exc}") from exc
        base = LiveNetwork(cfg.net_file)
        try:
            route = base.centre_line(edges, lane_index)
            route_lanes = base.route_lanes(edges, lane_index)
        except NetworkError as exc:
            raise LiveError(f"the route of {ego_id} cannot be driven: {exc}") from None
        self.network = self._road_network(cfg.net_file, edges, lane_index, route)
        self.route_edges, self.lane_index = edges, lane_index
        self._lane_width = min(base.lane(i).width for i in route_lanes if not base.lane(i).function)
        self.route = route
        x, y, heading, speed = self._wait_until_on_road(base.lane(route_lanes[0]).width)
        try:
            sumo.vehicle.setSpeedMode(ego_id, 0)
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO refused the takeover of {ego_id}: {exc}") from exc
        self.depart_time = sumo.simulation.getTime()
        self.ego = EgoKinematics(x, y, heading, speed)
        self.start_s, _ = route.project(x, y)
        self.goal_s = route.length
        self.goal_xy = route.pose(self.goal_s)[:2]
        self.scenario = Scenario(
            id=scene.scenario,
            title=f"live: SUMO drives {cfg.path.name}, the project drives {ego_id}",
            gidas="live",
            layout=self.network.layout,
            ego=EgoRoute(
                edges=edges,
                length=self.goal_s - self.start_s,
                start=self.start_s,
                initial_speed=speed,
                lane_index=lane_index,
            ),
            ego_sumo_route="",
        )
        try:
            sumo.vehicle.subscribeContext(ego_id, _tc.CMD_GET_VEHICLE_VARIABLE, self.radius, _VEHICLE_VARS)
            sumo.vehicle.subscribeContext(ego_id, _tc.CMD_GET_PERSON_VARIABLE, self.radius, _PERSON_VARS)
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO refused the subscriptions around {ego_id}: {exc}") from exc
        self.step_count = 0
        self.time = 0.0
        self._accel = self._steer = 0.0
        self._executed = -1
        self._done = False
        self.ego_lost = False
        self.in_radius: list[int] = []
        self.sumo_s = 0.0  # wall-clock seconds inside SUMO's calls of this episode's steps (perf live)
        return self._state(sumo.vehicle.getContextSubscriptionResults(ego_id))

    def _takeover_pose(self, first_lane_width: float) -> tuple[float, float, float, float]:
        """The ego's centre, heading and speed as SUMO has it now (SUMO places a vehicle by its front)."""
        sumo, ego_id = self._sumo, self.ego_id
        fx, fy = sumo.vehicle.getPosition(ego_id)
        heading = math.radians(90.0 - sumo.vehicle.getAngle(ego_id))
        speed = float(sumo.vehicle.getSpeed(ego_id))
        # the heading of a vehicle SUMO has just inserted is taken from its back, which may hang before
        # its lane's start (77 degrees instead of 90 in the town): the ego starts aligned with its lane
        front_s, front_lat = self.route.project(fx, fy)
        if abs(front_lat) < first_lane_width:
            heading = self.route.pose(front_s)[2]
        half = config.EGO_LENGTH / 2.0
        return fx - half * math.cos(heading), fy - half * math.sin(heading), heading, speed

    def _wait_until_on_road(self, first_lane_width: float) -> tuple[float, float, float, float]:
        """The takeover pose, once the ego's footprint is wholly on road cells: SUMO inserts a vehicle with
        its front at ``departPos``, so at departPos="0" its back hangs off its first lane's start, and SUMO
        drives it on until it fits (at most ``LIVE_TAKEOVER_WAIT_S``). Where SUMO put it is never charged
        to the agent as an off-road crash."""
        sumo, ego_id = self._sumo, self.ego_id
        limit = sumo.simulation.getTime() + config.LIVE_TAKEOVER_WAIT_S
        try:
            while True:
                x, y, heading, speed = self._takeover_pose(first_lane_width)
                classes = safety.road_classes_under(self.network.road_map, x, y, heading)
                if not (classes == OFFROAD).any():
                    return x, y, heading, speed
                if sumo.simulation.getTime() >= limit:
                    raise LiveError(
                        f"{ego_id} did not get wholly onto the road within {config.LIVE_TAKEOVER_WAIT_S:g} s of "
                        f"its departure (its footprint is partly off the road at x = {x:.1f}, y = {y:.1f} m)"
                    )
                sumo.simulationStep()
                if ego_id not in sumo.vehicle.getIDList():
                    raise LiveError(f"{ego_id} left the simulation before it was wholly on the road")
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO failed before the takeover of {ego_id}: {exc}") from exc
        except sumo.FatalTraCIError as exc:
            raise self._fatal(exc) from None

    def _wait_for_departure(self, scene: LiveScene) -> str:
        sumo = self._sumo
        limit = sumo.simulation.getTime() + config.LIVE_MAX_WAIT_S
        try:
            while True:
                departed = sumo.simulation.getDepartedIDList()
                if scene.ego is not None:
                    if scene.ego in departed:
                        return scene.ego
                elif departed:
                    for vid in departed:
                        if sumo.vehicle.getTypeID(vid) == scene.ego_type:
                            return vid
                now = sumo.simulation.getTime()
                if sumo.simulation.getMinExpectedNumber() == 0 and now > 0:
                    who = f"--ego {scene.ego}" if scene.ego is not None else f"--ego-type {scene.ego_type}"
                    raise LiveError(f"{who}: no such vehicle departed before the simulation ran empty at t = {now:g} s")
                if now > limit:
                    who = scene.ego if scene.ego is not None else f"a vehicle of type {scene.ego_type}"
                    raise LiveError(f"{who} did not depart within {config.LIVE_MAX_WAIT_S:g} s of simulated time")
                sumo.simulationStep()
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO failed before the ego departed: {exc}") from exc
        except sumo.FatalTraCIError as exc:
            raise self._fatal(exc) from None

    def _road_network(self, net_file: Path, edges, lane_index: int, route: Polyline) -> LiveNetwork:
        key = (str(net_file), edges, lane_index)
        if key not in self._roads:
            m = config.LIVE_RASTER_MARGIN
            lo, hi = route.points.min(axis=0), route.points.max(axis=0)
            self._roads[key] = LiveNetwork(net_file, clip=(lo[0] - m, lo[1] - m, hi[0] + m, hi[1] + m))
        return self._roads[key]

    @property
    def world(self) -> _LiveWorld:
        return _LiveWorld(self.network)

    def executed_action(self, action: int) -> int:
        return int(action)  # live scenarios have no speed band

    def step(self, action: int, path: Polyline | None = None) -> WorldState:
        """Advance one step with speed ``action`` (0, 1, 2) along ``path`` (default: the route's lanes)."""
        if self._done:
            raise SessionError("the episode has ended; call reset()")
        sumo = self._sumo
        self._drive_ego(action, path)
        fx, fy, angle = self._ego_front()
        t0 = _clock()
        try:  # SUMO maps the ego onto the lanes within a few metres (cheaper than its 100 m default) ...
            sumo.vehicle.moveToXY(
                self.ego_id, "", -1, fx, fy, angle, keepRoute=2, matchThreshold=config.LIVE_MATCH_THRESHOLD
            )
        except sumo.TraCIException:
            try:  # ... or further away; failing that, SUMO has removed the ego (it arrived, or was teleported)
                sumo.vehicle.moveToXY(self.ego_id, "", -1, fx, fy, angle, keepRoute=2)
            except sumo.TraCIException:
                self.ego_lost = True
        try:
            sumo.simulationStep()
            results = sumo.vehicle.getContextSubscriptionResults(self.ego_id) if not self.ego_lost else {}
        except sumo.TraCIException as exc:
            raise SessionError(f"SUMO failed in {self.scene.key} at step {self.step_count}: {exc}") from exc
        except sumo.FatalTraCIError as exc:
            raise self._fatal(exc) from None
        self.sumo_s += _clock() - t0  # SUMO's share of the step: the move, its step, the subscription
        if self.ego_id not in results:
            self.ego_lost = True
        self.step_count += 1
        self.time = self.step_count * config.STEP_LENGTH
        state = self._state(results)
        crash = state.safety.crash and self.end_on_crash
        if crash or state.goal or self.ego_lost or self.step_count >= self.max_steps:
            self._done = True
        return state

    # --- the world as SUMO hands it back ---------------------------------------------------------------
    def _actors(self, results: dict) -> tuple[Actors, np.ndarray, bool]:
        """The road users of the subscription results, in SUMO's order (plain Python per actor: there
        are a few dozen at most, and numpy's call overhead would dominate), with the pre-filters of the
        checks (:meth:`SessionBase._checked_state`): the mask of the vehicles whose footprint could touch
        the ego's now (centres closer than the two half-diagonals), and whether any actor could have come
        near it since the last sample (its move and the ego's within their gap)."""
        ids, kind, xy, heading, velocity, length, width, reach = [], [], [], [], [], [], [], []
        ego, disc = self.ego_id, 2 * config.PEDESTRIAN_RADIUS
        cos, sin, rad, hypot = math.cos, math.sin, math.radians, math.hypot
        e = self.ego
        ex, ey = e.x, e.y
        margin = config.CHECK_PREFILTER_MARGIN
        sweep_reach = self._ego_sweep_reach()
        ped_reach = hypot(disc / 2.0, disc / 2.0)
        sweep = False
        for oid, v in results.items():
            if oid == ego:
                continue
            x, y = v[_POS]
            h = rad(90.0 - v[_ANGLE])
            c, s = cos(h), sin(h)
            speed = v[_SPEED]
            ln = v.get(_LENGTH)
            if ln is None:  # a person
                kind.append(PEDESTRIAN)
                length.append(disc)
                width.append(disc)
                r = ped_reach
            else:  # a vehicle, placed by SUMO by its front bumper
                wd = v[_WIDTH]
                kind.append(VEHICLE)
                length.append(ln)
                width.append(wd)
                x, y = x - 0.5 * ln * c, y - 0.5 * ln * s
                r = hypot(ln / 2.0, wd / 2.0)
            gap = hypot(x - ex, y - ey) - safety.EGO_HALF_DIAGONAL - r
            reach.append(ln is not None and gap <= margin)  # a vehicle whose footprint can touch the ego's
            sweep = sweep or gap <= sweep_reach + abs(speed) * config.STEP_LENGTH
            ids.append(oid)
            xy.append((x, y))
            heading.append(h)
            velocity.append((speed * c, speed * s))
        n = len(ids)
        self.in_radius.append(n)
        if n == 0:
            z = np.zeros(0)
            empty = Actors(
                (), (), np.zeros(0, dtype=np.int8), np.zeros((0, 2)), z, np.zeros((0, 2)), z, z, np.zeros(0, dtype=bool)
            )
            return empty, np.zeros(0, dtype=bool), False
        roles = tuple("pedestrian" if k == PEDESTRIAN else "vehicle" for k in kind)
        heading_length_width = np.array((heading, length, width), dtype=float)  # one conversion, three rows
        actors = Actors(
            tuple(ids),
            roles,
            np.array(kind, dtype=np.int8),
            np.array(xy),
            heading_length_width[0],
            np.array(velocity),
            heading_length_width[1],
            heading_length_width[2],
            np.ones(n, dtype=bool),
        )
        return actors, np.array(reach, dtype=bool), sweep

    def _state(self, results: dict) -> WorldState:
        e = self.ego
        s, lat = self.route.project(e.x, e.y)
        actors, within_reach, sweep = self._actors(results)
        return self._checked_state(
            actors,
            s,
            lat,
            self.network.road_map,
            self._lane_width,
            # SUMO's road users moved back along their reported velocity, for the check between samples
            # (needed only where it runs)
            actors.xy - actors.velocity * config.STEP_LENGTH if sweep else None,
            actors.heading,
            self._sumo_collision(self._sumo, self.ego_id),
            False,
            crash_vehicles=within_reach,
            sweep=sweep,
        )
