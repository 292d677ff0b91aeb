"""The actors' scripts: where each starts and how it moves, in the ego route's (s, lat) frame.

Pedestrians never react to the ego: constant speed, straight legs. Scripted cars move along their
lane line at constant lateral offset; the yielding car of 10 slows for a pedestrian in front of it,
the wrong-way car of 11 stops a fixed gap before the ego. The session mirrors every pose into SUMO.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from hylear_sumo import config
from hylear_sumo.geometry import Polyline
from hylear_sumo.scenarios.catalogue import CarSpec, PedestrianSpec, Scenario
from hylear_sumo.scenarios.scenes import Scene


@dataclass
class PedestrianScript:
    spec: PedestrianSpec
    speed: float
    trigger: float
    s: float
    lat: float
    triggered: bool = False
    stopped: bool = False

    def step(self, ego_s: float, dt: float) -> None:
        if not self.triggered and self.trigger > 0.0 and self.s - ego_s < self.trigger:
            self.triggered = True
        if self.triggered:
            if self.stopped:
                return
            target = self.spec.cross_to
            direction = 1.0 if target > self.lat else -1.0
            self.lat += direction * self.speed * dt
            if self.spec.stops and (self.lat - target) * direction >= 0.0:
                self.lat = target
                self.stopped = True
        else:
            self.s += self.spec.walk_before * self.speed * dt


@dataclass
class CarScript:
    spec: CarSpec
    s: float
    lat: float
    speed: float
    cruise: float

    @property
    def direction(self) -> float:
        return -1.0 if self.spec.facing_ego else 1.0

    def step(self, ego_front_s: float, pedestrian: PedestrianScript | None, dt: float) -> None:
        role = self.spec.role
        if role == "parked":
            return
        if role == "wrong_way":
            gap = (self.s - config.CAR_LENGTH / 2.0) - ego_front_s - config.WRONG_WAY_STOP_GAP
            target = min(self.cruise, math.sqrt(2.0 * config.WRONG_WAY_DECEL * max(gap, 0.0)))
            self.speed = min(self.speed, max(target, self.speed - config.WRONG_WAY_DECEL * dt, 0.0))
        elif role == "yielding":
            target = self.cruise
            if pedestrian is not None and abs(pedestrian.lat - self.lat) < config.YIELD_CORRIDOR:
                ahead = (self.s - pedestrian.s) * -self.direction - config.CAR_LENGTH / 2.0
                if ahead > -config.PEDESTRIAN_RADIUS:
                    gap = max(ahead - config.YIELD_GAP, 0.0)
                    target = min(target, math.sqrt(2.0 * config.YIELD_DECEL * gap))
            accel = config.YIELD_ACCEL if target > self.speed else -2.0 * config.YIELD_DECEL
            new = self.speed + accel * dt
            self.speed = min(new, target) if accel > 0 else max(new, target, 0.0)
        self.s += self.direction * self.speed * dt


def scene_car_speed(spec: CarSpec, scene: Scene) -> float:
    if spec.speed == "scene":
        if scene.car_speed_kmh is None:
            raise ValueError(f"scenario {scene.scenario} needs a car speed")
        return scene.car_speed_kmh * config.KMH
    return float(spec.speed)


@dataclass
class ScriptedActors:
    """All actors of one episode, with their fixed ids, roles and footprints."""

    pedestrians: list[PedestrianScript]
    cars: list[CarScript]
    route: Polyline

    @classmethod
    def for_scene(cls, scenario: Scenario, scene: Scene, route: Polyline, start_s: float, anchors) -> ScriptedActors:
        peds = []
        if scenario.pedestrian is not None:
            p = scenario.pedestrian
            base = start_s if p.anchor is None else route.project(*anchors[p.anchor])[0]
            peds.append(PedestrianScript(p, float(scene.ped_speed), float(scene.trigger), base + p.ahead, p.lat))
        cars = []
        for c in scenario.cars:
            v = scene_car_speed(c, scene)
            cars.append(CarScript(c, start_s + c.ahead, c.lat, v, v))
        return cls(peds, cars, route)

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(f"ped{i}" for i in range(len(self.pedestrians))) + tuple(
            f"{c.spec.role}{i}" for i, c in enumerate(self.cars)
        )

    @property
    def roles(self) -> tuple[str, ...]:
        return ("pedestrian",) * len(self.pedestrians) + tuple(c.spec.role for c in self.cars)

    def step(self, ego_s: float, dt: float) -> None:
        for p in self.pedestrians:
            p.step(ego_s, dt)
        ped = self.pedestrians[0] if self.pedestrians else None
        front = ego_s + config.EGO_LENGTH / 2.0
        for c in self.cars:
            c.step(front, ped, dt)

    def poses(self) -> tuple[np.ndarray, np.ndarray]:
        """World centres (n, 2) and headings (n,) of all actors, pedestrians first."""
        n = len(self.pedestrians) + len(self.cars)
        xy = np.empty((n, 2))
        heading = np.empty(n)
        for i, p in enumerate(self.pedestrians):
            x, y, h = self.route.to_world(p.s, p.lat)
            xy[i] = (x, y)
            heading[i] = h
        k = len(self.pedestrians)
        for j, c in enumerate(self.cars):
            x, y, h = self.route.to_world(c.s, c.lat)
            xy[k + j] = (x, y)
            heading[k + j] = h + math.pi if c.spec.facing_ego else h
        return xy, heading

    def any_triggered(self) -> bool:
        return any(p.triggered for p in self.pedestrians)
