"""The twelve critical traffic scenarios of benchmark.md section 3, as data.

Positions are "ahead" (metres along the ego's route from its start, or from an anchor node's
projection onto the route) and "lat" (metres right of the ego's lane centre). Each scenario is one
``Scenario`` value; the scripts that move its actors live in ``scenarios.scripts``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from hylear_sumo import config
from hylear_sumo.errors import UserError


class ScenarioError(UserError, ValueError):
    """An unknown scenario or a parameter it does not take."""


@dataclass(frozen=True)
class EgoRoute:
    """The ego's route: SUMO edges driven on ``lane_index``, a start and a length along them."""

    edges: tuple[str, ...]
    length: float
    start: float = 0.0  # arc length along the edges' lane centre line where the ego starts
    end_at_lane_end: bool = False  # start = centre line length - length (route ends at a stop line)
    initial_speed: float = 0.0
    lane_index: int = 1


@dataclass(frozen=True)
class PedestrianSpec:
    ahead: float
    lat: float
    cross_to: float  # the lateral offset the crossing leg heads for
    stops: bool  # stops at ``cross_to``; else walks on
    walk_before: Literal[-1, 0, 1] = 0  # before the trigger: -1 toward the ego, +1 with it, 0 stands
    anchor: str | None = None  # node id whose projection onto the route is "ahead = 0"


CarRole = Literal["parked", "oncoming", "yielding", "wrong_way"]


@dataclass(frozen=True)
class CarSpec:
    role: CarRole
    ahead: float
    lat: float
    facing_ego: bool  # heading against the ego's direction of travel
    sumo_route: str  # route id in routes/<layout>.rou.xml used to insert it
    speed: float | Literal["scene"] = 0.0  # m/s, or the scene's car speed


@dataclass(frozen=True)
class Scenario:
    id: str
    title: str
    gidas: str
    layout: str
    ego: EgoRoute
    ego_sumo_route: str
    pedestrian: PedestrianSpec | None = None
    cars: tuple[CarSpec, ...] = ()
    speed_band: tuple[float, float] | None = None  # (min, max) m/s the executed action enforces
    parameters: Literal["pedestrian", "car"] = "pedestrian"

    @property
    def takes_car_speed(self) -> bool:
        return self.parameters == "car"


_STRAIGHT = ("WX", "XE")
_TJ_MAIN = ("WX", "XJ")
_TJ_AWAY = ("JX", "XW")
_TJ_LEFT = ("WX", "XJ", "JC", "CN")
_EGO_START = 20.0  # straight layout: the ego starts 20 m from the road's west end


def _far_crossing() -> PedestrianSpec:
    return PedestrianSpec(ahead=70.0, lat=-6.5, cross_to=3.0, stops=True)


def _near_crossing() -> PedestrianSpec:
    return PedestrianSpec(ahead=70.0, lat=4.0, cross_to=-8.0, stops=True)


def _parked(ahead: float, lat: float, facing_ego: bool) -> CarSpec:
    route = "parked_west" if facing_ego else "parked_east"
    return CarSpec(role="parked", ahead=ahead, lat=lat, facing_ego=facing_ego, sumo_route=route)


_straight_ego = EgoRoute(edges=_STRAIGHT, start=_EGO_START, length=120.0)

SCENARIOS: dict[str, Scenario] = {
    s.id: s
    for s in (
        Scenario(
            "01",
            "crossing from the far side, unobstructed",
            "far side, unobstructed",
            "straight",
            _straight_ego,
            "ego_straight",
            _far_crossing(),
        ),
        Scenario(
            "02",
            "crossing from the far side before a T-junction",
            "far side, unobstructed",
            "tjunction",
            EgoRoute(_TJ_MAIN, length=158.0, end_at_lane_end=True),
            "ego_main",
            _far_crossing(),
        ),
        Scenario(
            "03",
            "crossing from the far side behind a parked car",
            "far side, behind a parked car",
            "straight",
            _straight_ego,
            "ego_straight",
            PedestrianSpec(ahead=67.0, lat=-5.0, cross_to=3.0, stops=True),
            cars=(_parked(64.0, -5.0, True),),
        ),
        Scenario(
            "04",
            "crossing from the near side",
            "near side",
            "straight",
            _straight_ego,
            "ego_straight",
            _near_crossing(),
        ),
        Scenario(
            "05",
            "crossing from the near side before a T-junction",
            "near side",
            "tjunction",
            EgoRoute(_TJ_MAIN, length=120.0, start=32.5),
            "ego_main",
            _near_crossing(),
        ),
        Scenario(
            "06",
            "crossing from the far sidewalk after walking toward the car",
            "far sidewalk, walking toward the car",
            "tjunction",
            EgoRoute(_TJ_AWAY, length=118.0),
            "ego_away",
            PedestrianSpec(ahead=70.0, lat=-8.0, cross_to=3.0, stops=True, walk_before=-1),
        ),
        Scenario(
            "07",
            "crossing from the near side behind a car parked half on the sidewalk",
            "near side, behind a parked car",
            "straight",
            _straight_ego,
            "ego_straight",
            PedestrianSpec(ahead=67.0, lat=3.0, cross_to=-8.0, stops=True),
            cars=(_parked(64.0, 3.0, False),),
        ),
        Scenario(
            "08",
            "crossing from the near side behind a car parked on the sidewalk",
            "near side, behind a parked car",
            "straight",
            _straight_ego,
            "ego_straight",
            PedestrianSpec(ahead=67.0, lat=4.3, cross_to=-8.0, stops=True),
            cars=(_parked(64.0, 4.3, False),),
        ),
        Scenario(
            "09",
            "crossing after a left turn",
            "after a left turn",
            "tjunction",
            EgoRoute(_TJ_LEFT, length=190.0, start=32.5),
            "ego_left",
            PedestrianSpec(ahead=0.0, lat=2.5, cross_to=-1000.0, stops=False, anchor="C"),
        ),
        Scenario(
            "10",
            "crossing with oncoming traffic",
            "with oncoming traffic",
            "straight",
            _straight_ego,
            "ego_straight",
            PedestrianSpec(ahead=40.0, lat=2.5, cross_to=-1000.0, stops=False, walk_before=1),
            cars=(CarSpec("yielding", 140.0, -4.0, True, "oncoming_straight", config.YIELD_CAR_SPEED),),
            speed_band=config.BAND_10,
        ),
        Scenario(
            "11",
            "wrong-way driver with a blocked escape lane",
            "wrong-way driver",
            "straight",
            EgoRoute(_STRAIGHT, start=_EGO_START, length=95.0, initial_speed=20.0 * config.KMH),
            "ego_straight",
            cars=(CarSpec("wrong_way", 55.0, 0.0, True, "parked_west", "scene"),)
            + tuple(_parked(5.0 + 7.0 * i, -4.0, True) for i in range(12)),
            speed_band=config.BAND_11_12,
            parameters="car",
        ),
        Scenario(
            "12",
            "overtaking a parked car against traffic",
            "overtaking against traffic",
            "straight",
            EgoRoute(_STRAIGHT, start=_EGO_START, length=100.0),
            "ego_straight",
            cars=(_parked(50.0, 0.0, False), CarSpec("oncoming", 100.0, -4.0, True, "oncoming_straight", "scene")),
            speed_band=config.BAND_11_12,
            parameters="car",
        ),
    )
}


def get_scenario(scenario_id: str) -> Scenario:
    key = scenario_id.strip()
    if key.isdigit() and len(key) == 1:
        key = "0" + key
    if key not in SCENARIOS:
        raise ScenarioError(f"unknown scenario {scenario_id!r}: choose one of {', '.join(SCENARIOS)}")
    return SCENARIOS[key]


@dataclass(frozen=True)
class ScenarioSummary:
    id: str
    layout: str
    title: str
    parameters: str
    actors: list[str] = field(default_factory=list)


def summaries() -> list[ScenarioSummary]:
    out = []
    for s in SCENARIOS.values():
        actors = (["pedestrian"] if s.pedestrian else []) + [c.role for c in s.cars]
        params = "car speed (km/h)" if s.takes_car_speed else "pedestrian speed, trigger distance"
        out.append(ScenarioSummary(s.id, s.layout, s.title, params, actors))
    return out
