"""Planning cost maps (methods.md 1.1): a static layer per layout and route, a dynamic layer per plan.

The static layer rasters the SUMO network (lane shapes and widths through sumolib, as
``sim.network`` reads them) at ``PlannerConfig.resolution``: off-road, the ego's lanes (the route's
lane ids, with its junction lanes), other road (the oncoming lane, other roads, crossings) and
sidewalk. A cell's cost is the cost of putting the *ego's centre* there: the worst class under a
disc of the ego's half width around it, so a centre 1 m from the kerb already pays for the sidewalk;
off-road is impassable when the footprint would reach it (half width plus a margin). The static layer
is cached per (layout, route).

The dynamic layer marks as impassable what the ego's centre must not reach: other vehicles'
footprints grown by the ego's half width plus a margin (moving ones swept ahead along their
velocity), visible pedestrians likewise, and, on the third variant, the predicted positions of the
pedestrians. Cells are marked conservatively (grown by half a cell diagonal), so a centre point in
an unmarked cell keeps the whole margin. Only what the observation holds is used.

Variants: ``normal``; ``relaxed`` (free sidewalk cells cost little); ``predicted`` (normal plus
predicted pedestrians).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.lazy import lazy_import
from hylear_sumo.planning.settings import DEFAULT, PlannerConfig
from hylear_sumo.sim.network import ROAD, SIDEWALK, Network, build_road_map, fill_polygon, lane_polygons
from hylear_sumo.sim.world import WorldState

astar_kernel = lazy_import("hylear_sumo.planning.astar_kernel")  # numba loads when a search first runs

#: Footprint classes of the static layer (worst class under the ego's width around a cell).
FP_EGO_LANE, FP_OTHER_ROAD, FP_SIDEWALK, FP_OFFROAD = 0, 1, 2, 3
HALF_WIDTH = config.EGO_WIDTH / 2.0


def _disc_offsets(radius: float, res: float) -> list[tuple[int, int]]:
    r = int(math.ceil(radius / res))
    return [(dy, dx) for dy in range(-r, r + 1) for dx in range(-r, r + 1) if math.hypot(dx, dy) * res <= radius + 1e-9]


def _dilate_max(grid: np.ndarray, radius: float, res: float) -> np.ndarray:
    """Maximum of ``grid`` over a disc of ``radius`` around each cell (cells outside count as ``grid``'s max)."""
    r = int(math.ceil(radius / res))
    pad = np.pad(grid, r, mode="constant", constant_values=grid.max())
    out = grid.copy()
    ny, nx = grid.shape
    for dy, dx in _disc_offsets(radius, res):
        np.maximum(out, pad[r + dy : r + dy + ny, r + dx : r + dx + nx], out=out)
    return out


@dataclass
class StaticLayer:
    """The static cost layer of one layout and route."""

    origin: tuple[float, float]
    resolution: float
    shape: tuple[int, int]  # (ny, nx)
    classes: np.ndarray  # uint8: sim.network OFFROAD / ROAD / SIDEWALK at cell centres
    ego_lane: np.ndarray  # bool: cell centre in one of the route's lanes
    footprint_class: np.ndarray  # uint8 FP_* per cell (worst class under the ego's width)
    cost_normal: np.ndarray  # float64 flat, inf = impassable
    cost_relaxed: np.ndarray
    risk_points: np.ndarray  # (n, 3) x, y, cost of the static risk-field objects (1 m apart)

    def flat_index(self, x, y) -> np.ndarray:
        """Flat cell index of points (-1 outside the grid)."""
        col = np.floor((np.asarray(x) - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((np.asarray(y) - self.origin[1]) / self.resolution).astype(np.int64)
        ny, nx = self.shape
        inside = (col >= 0) & (col < nx) & (row >= 0) & (row < ny)
        return np.where(inside, row * nx + col, -1)

    def footprint_class_at(self, x, y) -> np.ndarray:
        idx = self.flat_index(x, y)
        fc = self.footprint_class.ravel()
        return np.where(idx >= 0, fc[np.maximum(idx, 0)], FP_OFFROAD)


_STATIC_CACHE: dict[tuple, StaticLayer] = {}


def static_layer(network: Network, route_lane_ids: tuple[str, ...], cfg: PlannerConfig = DEFAULT) -> StaticLayer:
    """The cached static layer of ``network`` with the ego driving on ``route_lane_ids``."""
    key = (
        network.layout,
        route_lane_ids,
        cfg.resolution,
        cfg.cost_ego_lane,
        cfg.cost_other_road,
        cfg.cost_sidewalk,
        cfg.cost_sidewalk_relaxed,
        cfg.margin_offroad,
        cfg.risk_cost_other_road,
        cfg.risk_cost_sidewalk,
    )
    if key not in _STATIC_CACHE:
        _STATIC_CACHE[key] = build_static_layer(network, route_lane_ids, cfg)
    return _STATIC_CACHE[key]


def build_static_layer(network: Network, route_lane_ids: tuple[str, ...], cfg: PlannerConfig = DEFAULT) -> StaticLayer:
    res = cfg.resolution
    road = build_road_map(network, resolution=res)
    classes = road.classes
    origin = np.array(road.origin)
    ego = np.zeros_like(classes)
    for lane_id in route_lane_ids:
        lane = network.lane(lane_id)
        for poly in lane_polygons(lane.shape, lane.width):
            fill_polygon(ego, origin, res, poly, ROAD)
    ego_lane = (ego == ROAD) & (classes == ROAD)
    fp = np.full(classes.shape, FP_OFFROAD, dtype=np.uint8)
    fp[classes == SIDEWALK] = FP_SIDEWALK
    fp[classes == ROAD] = FP_OTHER_ROAD
    fp[ego_lane] = FP_EGO_LANE
    # the ego's width: worst of lane / other road / sidewalk under a disc of its half width, and
    # off-road within the half width plus the margin (plus half a cell diagonal: conservative)
    no_off = np.where(fp == FP_OFFROAD, FP_SIDEWALK, fp)
    footprint = _dilate_max(no_off, HALF_WIDTH, res)
    grow = HALF_WIDTH + cfg.margin_offroad + res * math.sqrt(0.5)
    offroad = _dilate_max((fp == FP_OFFROAD).astype(np.uint8), grow, res)
    footprint[offroad > 0] = FP_OFFROAD
    table_n = np.array([cfg.cost_ego_lane, cfg.cost_other_road, cfg.cost_sidewalk, np.inf])
    table_r = np.array([cfg.cost_ego_lane, cfg.cost_other_road, cfg.cost_sidewalk_relaxed, np.inf])
    # static risk objects: other road and sidewalk cells, subsampled to 1 m
    step = max(int(round(1.0 / res)), 1)
    sub = classes[::step, ::step]
    sub_ego = ego_lane[::step, ::step]
    rows, cols = np.nonzero(((sub == ROAD) & ~sub_ego) | (sub == SIDEWALK))
    xs = origin[0] + (cols * step + step / 2.0) * res
    ys = origin[1] + (rows * step + step / 2.0) * res
    cost = np.where(sub[rows, cols] == SIDEWALK, cfg.risk_cost_sidewalk, cfg.risk_cost_other_road)
    return StaticLayer(
        origin=(float(origin[0]), float(origin[1])),
        resolution=res,
        shape=classes.shape,
        classes=classes,
        ego_lane=ego_lane,
        footprint_class=footprint,
        cost_normal=table_n[footprint].ravel(),
        cost_relaxed=table_r[footprint].ravel(),
        risk_points=np.column_stack([xs, ys, cost]),
    )


def _box_window(layer: StaticLayer, x: float, y: float, heading: float, half_length: float, half_width: float):
    """The oriented box grown by half a cell diagonal and the grid window around it: (hl, hw, cos, sin,
    c0, c1, r0, r1), or None where the window is empty. Shared by :func:`box_cells` and its reference."""
    res = layer.resolution
    pad = res * math.sqrt(0.5)
    hl, hw = half_length + pad, half_width + pad
    c, s = math.cos(heading), math.sin(heading)
    ex = abs(hl * c) + abs(hw * s)
    ey = abs(hl * s) + abs(hw * c)
    ny, nx = layer.shape
    ox, oy = layer.origin
    c0 = max(int((x - ex - ox) / res), 0)
    c1 = min(int((x + ex - ox) / res) + 1, nx)
    r0 = max(int((y - ey - oy) / res), 0)
    r1 = min(int((y + ey - oy) / res) + 1, ny)
    if c1 <= c0 or r1 <= r0:
        return None
    return hl, hw, c, s, c0, c1, r0, r1


def box_cells(
    layer: StaticLayer, x: float, y: float, heading: float, half_length: float, half_width: float
) -> np.ndarray:
    """Flat indices of the cells whose centres lie in an oriented box (grown by half a cell diagonal)."""
    window = _box_window(layer, x, y, heading, half_length, half_width)
    if window is None:
        return np.zeros(0, dtype=np.int64)
    hl, hw, c, s, c0, c1, r0, r1 = window
    res, (ox, oy), nx = layer.resolution, layer.origin, layer.shape[1]
    return astar_kernel.box_cells(
        float(ox), float(oy), float(res), nx, c0, c1, r0, r1, float(x), float(y), c, s, float(hl), float(hw)
    )


def box_cells_reference(
    layer: StaticLayer, x: float, y: float, heading: float, half_length: float, half_width: float
) -> np.ndarray:
    """:func:`box_cells` in numpy (the compiled test checks the same cells, in the same order)."""
    window = _box_window(layer, x, y, heading, half_length, half_width)
    if window is None:
        return np.zeros(0, dtype=np.int64)
    hl, hw, c, s, c0, c1, r0, r1 = window
    res, (ox, oy), nx = layer.resolution, layer.origin, layer.shape[1]
    cx = ox + (np.arange(c0, c1) + 0.5) * res - x
    cy = oy + (np.arange(r0, r1) + 0.5) * res - y
    fx = cx[None, :] * c + cy[:, None] * s
    fy = -cx[None, :] * s + cy[:, None] * c
    rr, cc = np.nonzero((np.abs(fx) <= hl) & (np.abs(fy) <= hw))
    return (rr + r0) * nx + (cc + c0)


@dataclass(frozen=True)
class Obstacle:
    """An impassable region for the ego's centre: an oriented box already grown for the ego."""

    x: float
    y: float
    heading: float
    half_length: float
    half_width: float
    kind: str  # "vehicle", "pedestrian", "predicted"
    moving: bool = False  # a vehicle faster than 0.1 m/s (its space-time occupancy: CostMaps.add_moving)


def observed_obstacles(
    observation: WorldState, predictions: dict | None, cfg: PlannerConfig = DEFAULT
) -> list[Obstacle]:
    """Grown obstacles from the observation: vehicles (swept when moving), visible pedestrians, and the
    pedestrians' predicted positions (kind "predicted", used by the third variant only)."""
    a = observation.actors
    out: list[Obstacle] = []
    for i in range(len(a)):
        x, y = float(a.xy[i, 0]), float(a.xy[i, 1])
        if a.kind[i] == 1:
            g = HALF_WIDTH + cfg.margin_vehicle
            vx, vy = float(a.velocity[i, 0]), float(a.velocity[i, 1])
            speed = math.hypot(vx, vy)
            h = float(a.heading[i])
            if speed > 0.1 and cfg.vehicle_sweep_time > 0.0:
                sweep = speed * cfg.vehicle_sweep_time
                ux, uy = vx / speed, vy / speed
                # box from the current footprint to the footprint ``sweep`` ahead, along the motion
                along = abs(math.cos(h) * ux + math.sin(h) * uy)
                if along > 0.9:
                    out.append(
                        Obstacle(
                            x + ux * sweep / 2,
                            y + uy * sweep / 2,
                            h,
                            a.length[i] / 2 + g + sweep / 2,
                            a.width[i] / 2 + g,
                            "vehicle",
                        )
                    )
                    continue
                out.append(
                    Obstacle(x + ux * sweep, y + uy * sweep, h, a.length[i] / 2 + g, a.width[i] / 2 + g, "vehicle")
                )
            out.append(Obstacle(x, y, h, a.length[i] / 2 + g, a.width[i] / 2 + g, "vehicle", speed > 0.1))
        elif a.visible[i]:
            r = config.PEDESTRIAN_RADIUS + HALF_WIDTH + cfg.margin_pedestrian
            out.append(Obstacle(x, y, 0.0, r, r, "pedestrian"))
    if predictions:
        r = config.PEDESTRIAN_RADIUS + HALF_WIDTH + cfg.margin_pedestrian
        for track in predictions.values():
            for px, py in np.asarray(track)[:: max(1, int(round(0.5 / cfg.prediction_dt)))]:
                out.append(Obstacle(float(px), float(py), 0.0, r, r, "predicted"))
    return out


def _variant_cost(layer: StaticLayer, variant: str) -> np.ndarray:
    """The layer's cost a variant's map starts from (``predicted`` is the normal map with more cells)."""
    return layer.cost_relaxed if variant == "relaxed" else layer.cost_normal


class MapScratch:
    """Reusable cost arrays over one static layer's grid, so that a plan writes only its obstacles' cells
    instead of copying the grid per map (three copies of the grid were a fifth of a re-plan in
    HyLEAR's collector, issue 20). Each array is the layer's cost with the cells of the last
    :class:`CostMaps` built on it set to inf; the next one puts those cells back from the layer first,
    so its arrays hold exactly what copies would. Maps built on a scratch live until the next maps
    built on the same scratch (the planner's maps live for one ``plan`` call)."""

    def __init__(self, layer: StaticLayer) -> None:
        self.layer = layer
        self._base = {name: _variant_cost(layer, name) for name in ("normal", "relaxed", "predicted")}
        self._arrays = {name: base.copy() for name, base in self._base.items()}
        self._dirty = {name: np.zeros(0, dtype=np.int64) for name in self._base}

    def take(self, name: str, *cells: np.ndarray) -> np.ndarray:
        """The array ``name`` with only ``cells`` impassable (its previous cells restored first)."""
        arr, base, dirty = self._arrays[name], self._base[name], self._dirty[name]
        arr[dirty] = base[dirty]
        for c in cells:
            arr[c] = np.inf
        self._dirty[name] = np.concatenate(cells) if len(cells) > 1 else cells[0]
        return arr


class CostMaps:
    """The three variants for one plan: flat cost arrays over the static layer's grid, each made when
    first asked for (the single-path sources read only ``normal``). With a :class:`MapScratch` the
    arrays are its (no copy of the grid; valid until the next maps on that scratch), else copies."""

    def __init__(self, layer: StaticLayer, obstacles: list[Obstacle], scratch: MapScratch | None = None) -> None:
        self.layer = layer
        self.obstacles = obstacles
        if scratch is not None and scratch.layer is not layer:
            raise ValueError("the scratch belongs to another static layer")
        self._scratch = scratch

        def cells(o: Obstacle) -> np.ndarray:
            return box_cells(layer, o.x, o.y, o.heading, o.half_length, o.half_width)

        now = [cells(o) for o in obstacles if o.kind != "predicted"]
        later = [cells(o) for o in obstacles if o.kind == "predicted"]
        self._blocked = np.concatenate(now) if now else np.zeros(0, dtype=np.int64)
        self._predicted = np.concatenate(later) if later else np.zeros(0, dtype=np.int64)
        self.maps: dict[str, np.ndarray] = {}
        self.same_as_normal = {"normal": False, "relaxed": False, "predicted": self._predicted.size == 0}
        self.occupancy = None  # (t_enter, t_exit) flat arrays of the moving vehicles, see add_moving

    def _make(self, variant: str) -> np.ndarray:
        if variant == "predicted" and self.same_as_normal["predicted"]:
            return self["normal"]
        cells = (self._blocked, self._predicted) if variant == "predicted" else (self._blocked,)
        if self._scratch is not None:
            return self._scratch.take(variant, *cells)
        arr = _variant_cost(self.layer, variant).copy()
        for c in cells:
            arr[c] = np.inf
        return arr

    def add_moving(self, observation: WorldState, cfg: PlannerConfig = DEFAULT) -> None:
        """Space-time occupancy of the moving vehicles: when each cell is first and last covered by a
        vehicle's footprint (grown like the static ones) within ``moving_horizon`` at constant velocity."""
        a = observation.actors
        layer = self.layer
        t_in = t_out = None
        for i in range(len(a)):
            if a.kind[i] != 1:
                continue
            vx, vy = float(a.velocity[i, 0]), float(a.velocity[i, 1])
            if math.hypot(vx, vy) <= 0.1:
                continue
            if t_in is None:
                t_in = np.full(layer.shape[0] * layer.shape[1], np.inf)
                t_out = np.full_like(t_in, -np.inf)
            g = HALF_WIDTH + cfg.margin_vehicle
            for t in np.arange(0.0, cfg.moving_horizon + 1e-9, cfg.moving_time_step):
                cells = box_cells(
                    layer,
                    a.xy[i, 0] + vx * t,
                    a.xy[i, 1] + vy * t,
                    float(a.heading[i]),
                    a.length[i] / 2 + g,
                    a.width[i] / 2 + g,
                )
                t_in[cells] = np.minimum(t_in[cells], t)
                t_out[cells] = np.maximum(t_out[cells], t)
        if t_in is not None:
            self.occupancy = (t_in, t_out)

    def without_moving(self) -> np.ndarray:
        """The normal map without the moving vehicles (the road as it will be once traffic has passed)."""
        cells = [
            box_cells(self.layer, o.x, o.y, o.heading, o.half_length, o.half_width)
            for o in self.obstacles
            if o.kind != "predicted" and not o.moving
        ]
        still = self.layer.cost_normal.copy()
        if cells:
            still[np.concatenate(cells)] = np.inf
        return still

    def __getitem__(self, variant: str) -> np.ndarray:
        arr = self.maps.get(variant)
        if arr is None:
            if variant not in self.same_as_normal:
                raise KeyError(variant)
            arr = self.maps[variant] = self._make(variant)
        return arr
