"""IS-DESPOT-p and IS-DESPOT: the POMDP speed planner on a path source's path (methods.md section 2).

Each environment step the agent asks its path source for the path, updates its particle belief over
every visible pedestrian's intention with the real elapsed time (0.05 s), and — every ``period``
environment steps (default 1: every step) — builds the model for this decision (the ego on the path,
the nearest visible pedestrians, the vehicles as known-velocity obstacles), samples K scenarios from
the belief (with importance sampling when on) and searches the DESPOT for the speed action. Between
decisions it holds the last action.

Turn governor: a careful driver slows for a tight turn (where a pedestrian may be crossing just
beyond it). From the route's curvature the agent derives, once per episode, the turn speed
sqrt(lat_acc / |κ|) and, backward from every turn, the speed from which ``curve_decel`` reaches it;
above that cap (+ ``curve_tolerance``) it brakes, at the cap it does not accelerate. The model knows
the governor and the scenario's speed band (below the band the environment forces accelerate, above
it brake), so the search plans with what will actually be executed.

Fast path: with no pedestrian in the model and no vehicle in the way of full acceleration over the
horizon, the upper-bound policy (accelerate; maintain at the limit) is optimal, and the search is
skipped.

Options (keyword arguments, strings accepted as from the command line):
``K`` scenarios, ``D`` depth (model steps of 0.25 s), ``lambda`` regularisation, ``budget_ms`` time
budget per decision (used when ``trials=0``), ``is`` importance sampling on/off, ``trials`` trial cap
(default 5: decisions deterministic and machine-independent; 0 = none, the anytime search stops at the
budget), ``discount``, ``alpha`` proposal mass on critical hypotheses, ``period`` environment steps
between decisions.
"""

from __future__ import annotations

import math

import numpy as np

from hylear_sumo import config
from hylear_sumo.actions import ACCELERATE, BRAKE, MAINTAIN
from hylear_sumo.agents.base import AgentError, Decision, EpisodeContext
from hylear_sumo.agents.options import DESPOT_DEFAULT_TRIALS, OptionError, despot_schema
from hylear_sumo.planning.paths import PATH_SOURCES, make_path_source
from hylear_sumo.pomdp.belief import BeliefTracker
from hylear_sumo.pomdp.despot import Despot, DespotParams, PedestrianPrior, sample_scenarios
from hylear_sumo.pomdp.model import ModelParams, SpeedModel, rows_for
from hylear_sumo.sim.world import WorldState

VERSION = "4"  # 2: turn governor, the speed band in the model; 3: a trial cap by default; 4: the lane check
#: The lane check (issue 15): when the selected path leaves the lane centre by more than this (m) within
#: the model's reach and a pedestrian is in the model, the speed is also searched on the lane and the
#: more cautious of the two actions is taken: the path is re-planned every 0.25 s and falls back to the
#: lane when a pedestrian vetoes it, so a swerve is never a reason to accelerate into a conflict.
LANE_CHECK_OFFSET = 0.3
#: Trials per decision by default (agents/options.py, where every option of the agent is declared).
DEFAULT_TRIALS = DESPOT_DEFAULT_TRIALS

GOAL_MARGIN = 1.0  # m: a path must pass the goal this much inside the goal tolerance


def parse_options(agent: str, options: dict) -> dict:
    """Validated options with defaults; raises ``AgentError`` with a one-line message."""
    schema = despot_schema("astar")
    if "path" in options:
        raise AgentError(f"{agent}: give the path source as the path argument, not an option")
    try:
        checked = schema.check(agent, options)
    except OptionError as exc:
        raise AgentError(str(exc)) from None
    checked.pop("path")
    return checked


class DespotAgent:
    """IS-DESPOT speed on the path of a path source; see the module docstring."""

    def __init__(self, name: str, path: str, options: dict) -> None:
        self.name = name
        self.path_name = path
        if path not in PATH_SOURCES:
            raise AgentError(
                f"{name} needs the path source {path!r}, which is not available "
                f"(have: {', '.join(PATH_SOURCES)}); pass path='lane' to run on the lane centre line"
            )
        self.paths = make_path_source(path)
        self.options = parse_options(name, options)
        o = self.options
        self.model_params = ModelParams(depth=o["D"], discount=o["discount"], lat_acc=o["lat_acc"])
        self.search_params = DespotParams(
            scenarios=o["K"],
            depth=o["D"],
            lam=o["lambda"],
            budget_ms=o["budget_ms"],
            max_trials=o["trials"] or None,
            importance=o["is"],
            alpha=o["alpha"],
        )
        self.despot = Despot(self.search_params)
        self.tracker = BeliefTracker()
        self.context: EpisodeContext | None = None

    def describe(self) -> dict:
        return {"version": VERSION, "options": {"path": self.path_name, **self.options}}

    def reset(self, context: EpisodeContext) -> None:
        self.context = context
        self.paths.reset(context)
        self.tracker.reset()
        self._last_action = ACCELERATE
        self._last_decision_step = -(10**9)
        self.stats = {"decisions": 0, "searches": 0}
        self.last_model = self.last_peds = self.last_search = None
        self._curve_s, self._curve_v = curve_speeds(context.route, self.model_params)

    def curve_cap(self, route_s):
        """The turn governor's speed at route arc lengths ``route_s``."""
        return np.interp(route_s, self._curve_s, self._curve_v)

    def _govern(self, action: int, speed: float, route_s: float) -> int:
        cap = float(self.curve_cap(route_s))
        if speed > cap + self.model_params.curve_tolerance:
            return BRAKE
        if action == ACCELERATE and speed >= cap:
            return MAINTAIN
        return action

    # --- the model of this decision -------------------------------------------------------------------
    def _pedestrians(self, obs: WorldState, path, s0: float, seen: list[str]) -> list[PedestrianPrior]:
        e = obs.ego
        a = obs.actors
        index = {aid: i for i, aid in enumerate(a.ids)}
        c, sn = math.cos(e.heading), math.sin(e.heading)
        cands = []
        for pid in seen:  # visible pedestrians (a handful)
            i = index[pid]
            dx, dy = a.xy[i, 0] - e.x, a.xy[i, 1] - e.y
            if dx * c + dy * sn < -config.EGO_LENGTH:  # behind the ego
                continue
            cands.append((math.hypot(dx, dy), pid, i))
        cands.sort()
        out = []
        horizon = self.model_params.depth * self.model_params.dt
        hw = config.EGO_WIDTH / 2 + config.PEDESTRIAN_RADIUS + self.model_params.ped_margin + 0.3
        for _, pid, i in cands[: self.model_params.max_peds]:
            b = self.tracker.beliefs[pid]
            x, y = float(a.xy[i, 0]), float(a.xy[i, 1])
            sp, lat = path.project(x, y)
            _, _, hp = path.pose(sp)
            dirs = b.directions()
            speeds = b.h.speed
            v_lat = speeds * (np.cos(dirs) * math.sin(hp) - np.sin(dirs) * math.cos(hp))  # positive: to the right
            inside = abs(lat) <= hw
            with np.errstate(divide="ignore", invalid="ignore"):
                t_in = np.where(lat * v_lat < 0, (abs(lat) - hw) / np.abs(v_lat), np.inf)
            critical = (sp > s0 - config.EGO_LENGTH) & (inside | (t_in <= horizon))
            out.append(
                PedestrianPrior(
                    x,
                    y,
                    dirs,
                    speeds,
                    b.weights,
                    np.broadcast_to(critical, speeds.shape),
                    velocity=(float(a.velocity[i, 0]), float(a.velocity[i, 1])),
                )
            )
        return out

    def _vehicles(self, obs: WorldState, plan, path, s0: float) -> np.ndarray:
        """Vehicles as known-velocity boxes; a blocked plan's hold point (``info["stop_s"]``, route arc of
        the ego's centre) becomes a thin static wall across the path just ahead of it."""
        a = obs.actors
        m = a.vehicles
        boxes = np.column_stack([a.xy[m], a.heading[m], a.velocity[m], a.length[m], a.width[m]])
        stop_s = plan.info.get("stop_s") if plan.blocked else None
        if stop_s is not None:
            x, y, _ = self.context.route.pose(float(stop_s))
            sp, _ = path.project(x, y)
            ahead = sp + config.EGO_LENGTH / 2 + self.model_params.veh_margin + 0.15
            wx, wy, wh = path.pose(ahead)
            boxes = np.vstack([boxes, [wx, wy, wh, 0.0, 0.0, 0.2, config.LANE_WIDTH]])
        return boxes

    def _reaches_goal(self, path, ego_s: float) -> bool:
        """Whether ``path`` passes the route's goal within the goal tolerance (less a margin for the
        tracker), or the goal is still beyond its reach; a path that goes past the goal off the lane (a
        swerve onto the sidewalk around a crossing pedestrian right at the goal) never reaches it."""
        ctx = self.context
        if ctx.goal_s - ego_s > config.SPEED_LIMIT * self.model_params.depth * self.model_params.dt:
            return True
        gx, gy, _ = ctx.route.pose(ctx.goal_s)
        sp, lat = path.project(gx, gy)
        if sp >= path.length - 1e-6:
            return True  # the path ends before the goal
        return abs(lat) <= config.GOAL_TOLERANCE - GOAL_MARGIN

    def act(self, observation: WorldState) -> Decision:
        return self.decide(observation, self.paths.plan(observation))

    def executed(self, action: int) -> None:
        """The action the ego executed after this agent's last decision, where it was not this agent's
        own (HyLEAR's collector mixes the learner's actions in): the next search's model starts from it
        as its previous action, as the ``is-despot`` row's does from the action it executed itself."""
        self._last_action = int(action)

    def decide_next_step(self) -> None:
        """Search at the next step whatever the decision period (``perf`` times every recorded state)."""
        self._last_decision_step = -(10**9)

    def decide(self, observation: WorldState, plan) -> Decision:
        """The speed action on ``plan`` (this step's plan of the path source). The decision's model, its
        pedestrians and the search's result stay in ``last_model``, ``last_peds`` and ``last_search``
        (None where the search was skipped) for a learner that watches the planner (HyLEAP)."""
        path = plan.path
        ctx = self.context
        fallback = path is not ctx.route and not self._reaches_goal(path, observation.ego.s)
        if fallback:
            path = ctx.route
        seen = self.tracker.update(observation, ctx.route)
        info = dict(plan.trace_info())
        if fallback:
            info["path_fallback"] = "misses the goal"
        if observation.step - self._last_decision_step < self.options["period"]:
            return Decision(self._last_action, path=path, info=info)
        self._last_decision_step = observation.step
        e = observation.ego
        s0, _ = path.project(e.x, e.y)
        peds = self._pedestrians(observation, path, s0, seen)
        rng = np.random.default_rng([ctx.seed, observation.step, 0x15DE5])
        offset = e.s - s0  # path arc -> route arc, near the ego
        model = SpeedModel(
            self.model_params,
            path,
            s0,
            d_goal=ctx.goal_s - e.s,
            route_length=ctx.goal_s - ctx.start_s,
            vehicles=self._vehicles(observation, plan, path, s0),
            n_scenarios=self.search_params.scenarios,
            rng=rng,
            speed_band=ctx.scenario.speed_band,
            curve_speed=lambda s: self.curve_cap(s + offset),
        )
        self.stats["decisions"] += 1
        self.last_model, self.last_peds, self.last_search = model, peds, None
        if not peds and model.clear_ahead(e.speed):
            action = MAINTAIN if e.speed >= config.SPEED_LIMIT - 1e-6 else ACCELERATE
            info["despot"] = "clear"
        else:
            rows = rows_for(self.search_params.scenarios, s0, e.speed, self._last_action)
            w = sample_scenarios(peds, model, rng, self.search_params.importance, self.search_params.alpha)
            result = self.despot.search(model, rows, w)
            action = result.action
            self.last_search = result
            self.stats["searches"] += 1
            info.update(
                despot_trials=result.trials,
                despot_nodes=result.nodes,
                despot_lower=[round(x, 5) for x in result.action_lower],
            )
            if peds and self._leaves_lane(path, s0):
                lane_action = self._lane_action(observation, plan, seen)
                info["despot_lane"] = lane_action
                action = max(int(action), lane_action)  # BRAKE > MAINTAIN > ACCELERATE: the more cautious
        governed = self._govern(int(action), e.speed, e.s)
        if governed != action:
            info["governor"] = int(action)
            action = governed
        probs = [float(self.tracker.beliefs[pid].p_crossing()) for pid in seen]
        info["p_cross"] = max(probs) if probs else None
        self._last_action = int(action)
        return Decision(int(action), path=path, info=info)

    def _leaves_lane(self, path, s0: float) -> bool:
        """Whether ``path`` leaves the lane centre by more than ``LANE_CHECK_OFFSET`` within the model's
        reach (full acceleration over the horizon)."""
        route = self.context.route
        if path is route:
            return False
        reach = config.SPEED_LIMIT * self.model_params.depth * self.model_params.dt
        x, y, _ = path.poses(np.arange(s0, s0 + reach, 1.0))
        s_r, _ = route.project(float(x[0]), float(y[0]))
        rx, ry, _ = route.poses(np.arange(s_r - 5.0, s_r + reach + 10.0, 0.5))
        d2 = (x[:, None] - rx[None, :]) ** 2 + (y[:, None] - ry[None, :]) ** 2
        return bool(np.sqrt(d2.min(axis=1)).max() > LANE_CHECK_OFFSET)

    def _lane_action(self, observation: WorldState, plan, seen: list[str]) -> int:
        """The speed action on the lane centre line (the route) for the same decision: the same
        pedestrians and vehicles, its own scenarios (deterministic per seed and step)."""
        ctx = self.context
        e = observation.ego
        route = ctx.route
        s0, _ = route.project(e.x, e.y)
        peds = self._pedestrians(observation, route, s0, seen)
        rng = np.random.default_rng([ctx.seed, observation.step, 0x1A4E])
        offset = e.s - s0
        model = SpeedModel(
            self.model_params,
            route,
            s0,
            d_goal=ctx.goal_s - e.s,
            route_length=ctx.goal_s - ctx.start_s,
            vehicles=self._vehicles(observation, plan, route, s0),
            n_scenarios=self.search_params.scenarios,
            rng=rng,
            speed_band=ctx.scenario.speed_band,
            curve_speed=lambda s: self.curve_cap(s + offset),
        )
        if not peds and model.clear_ahead(e.speed):
            return MAINTAIN if e.speed >= config.SPEED_LIMIT - 1e-6 else ACCELERATE
        rows = rows_for(self.search_params.scenarios, s0, e.speed, self._last_action)
        w = sample_scenarios(peds, model, rng, self.search_params.importance, self.search_params.alpha)
        self.stats["searches"] += 1
        return int(self.despot.search(model, rows, w).action)


def curve_speeds(route, params: ModelParams, ds: float = 0.5, window: float = 2.0):
    """(s, v) along ``route``: the turn speed sqrt(lat_acc / |κ|) (κ from the heading change over
    ± ``window`` m), lowered backward from every turn so that ``curve_decel`` reaches it."""
    s = np.arange(0.0, route.length + ds, ds)
    _, _, h = route.poses(np.minimum(s, route.length))
    h = np.unwrap(h)
    w = max(1, round(window / ds))
    hp = np.concatenate([np.full(w, h[0]), h, np.full(w, h[-1])])
    kappa = np.abs(hp[2 * w :] - hp[: -2 * w]) / (2 * w * ds)
    with np.errstate(divide="ignore"):
        v = np.minimum(np.sqrt(params.lat_acc / np.maximum(kappa, 1e-9)), config.SPEED_LIMIT)
    two_b_ds = 2.0 * params.curve_decel * ds
    for i in range(len(v) - 2, -1, -1):  # once per episode, over the route's samples
        v[i] = min(v[i], math.sqrt(v[i + 1] ** 2 + two_b_ds))
    return s, v


def _factory(name: str, default_path: str):
    def make(path: str | None = None, **options) -> DespotAgent:
        return DespotAgent(name, path or default_path, options)

    make.__doc__ = f"{name} on the {default_path!r} path source by default"
    return make


make_is_despot_p = _factory("is-despot-p", "astar")
make_is_despot = _factory("is-despot", "hybrid")
