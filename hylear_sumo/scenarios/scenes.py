"""Scenes and splits of benchmark.md section 4.

A scene is a scenario with its parameters: pedestrian speed (m/s) and trigger distance (m), or for 11
and 12 the car speed (km/h). Grids are inclusive regular steps, built from integers so that every
value is exact to the printed decimal and the same on every machine.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from hylear_sumo import config
from hylear_sumo.scenarios.catalogue import SCENARIOS, ScenarioError, get_scenario

SPLITS = config.SPLITS
#: The quick split takes every QUICK_STRIDE-th scene of each scenario's test grid (starting with the
#: first), giving 50 of the 1,242 pedestrian scenes and 6 of the 101 car-speed scenes per scenario (512 in all).
QUICK_STRIDE_PEDESTRIAN = 25
QUICK_STRIDE_CAR = 20


@dataclass(frozen=True, order=True)
class Scene:
    scenario: str
    ped_speed: float | None = None  # m/s
    trigger: float | None = None  # m; 0 = the pedestrian never crosses
    car_speed_kmh: float | None = None

    def __post_init__(self) -> None:
        spec = get_scenario(self.scenario)
        object.__setattr__(self, "scenario", spec.id)
        if spec.takes_car_speed:
            if self.ped_speed is not None or self.trigger is not None:
                raise ScenarioError(f"scenario {spec.id} takes --car-speed, not pedestrian parameters")
            if self.car_speed_kmh is None:
                raise ScenarioError(f"scenario {spec.id} needs a car speed (km/h)")
            if not 0.0 < self.car_speed_kmh <= 50.0:
                raise ScenarioError(f"car speed must be in (0, 50] km/h, got {self.car_speed_kmh}")
        else:
            if self.car_speed_kmh is not None:
                raise ScenarioError(f"scenario {spec.id} takes pedestrian parameters, not a car speed")
            if self.ped_speed is None or self.trigger is None:
                raise ScenarioError(f"scenario {spec.id} needs a pedestrian speed and a trigger distance")
            if not 0.0 < self.ped_speed <= 5.0:
                raise ScenarioError(f"pedestrian speed must be in (0, 5] m/s, got {self.ped_speed}")
            if not 0.0 <= self.trigger <= 200.0:
                raise ScenarioError(f"trigger distance must be in [0, 200] m, got {self.trigger}")

    @property
    def key(self) -> str:
        """A stable text id, e.g. ``01/v1.50/t20.00`` or ``11/c15.0``."""
        if self.car_speed_kmh is not None:
            return f"{self.scenario}/c{self.car_speed_kmh:.1f}"
        return f"{self.scenario}/v{self.ped_speed:.2f}/t{self.trigger:.2f}"

    def to_dict(self) -> dict:
        return asdict(self)


def _grid(start_x100: int, stop_x100: int, step_x100: int) -> list[float]:
    return [v / 100.0 for v in range(start_x100, stop_x100 + 1, step_x100)]


_TRAIN_SPEEDS = _grid(60, 200, 10)
_TRAIN_TRIGGERS = _grid(0, 4000, 100)
_VAL_SPEEDS = _grid(20, 50, 10) + _grid(210, 280, 10)
_VAL_TRIGGERS = _grid(425, 4925, 100)
_TEST_SPEEDS = _grid(25, 285, 10)
_TEST_TRIGGERS = _grid(475, 4975, 100)
_TEST_CAR_SPEEDS = [v / 10.0 for v in range(100, 201)]
_TRAINED = [f"{i:02d}" for i in range(1, 10)]
#: The generated "wide" training scenes (beyond the paper's protocol; a separate, labelled row, never the
#: Table 1 learner): the train split's scenarios, pedestrians at 0.20-3.00 m/s on the 0.1 m/s grid of the
#: train and validation splits (the test split's speeds end in 5: none is one) and triggers 0-50 m every
#: 0.5 m (the validation and test triggers end in .25 and .75: none is one), so no scene of it is a
#: validation or test scene while its ranges cover theirs.
_WIDE_SPEEDS = _grid(20, 300, 10)
_WIDE_TRIGGERS = _grid(0, 5000, 50)
#: The scene sets a learner can train on: the train split (the paper's protocol) and the wide set.
TRAINING_SCENE_SETS = ("train", "wide")


#: What the learned rows train on (the train split): these scenarios, pedestrian speeds and triggers.
#: A test scene outside them (another scenario, a faster or slower pedestrian, a farther trigger) is
#: one the learners never saw the like of; ``table --by-training-range`` splits the rows by it.
TRAINING_RANGES = {
    "scenarios": tuple(_TRAINED),
    "ped_speed": (_TRAIN_SPEEDS[0], _TRAIN_SPEEDS[-1]),
    "trigger": (_TRAIN_TRIGGERS[0], _TRAIN_TRIGGERS[-1]),
}


def in_training_ranges(scenario, ped_speed, trigger):
    """Whether scenes (scalars or numpy/pandas arrays) lie inside :data:`TRAINING_RANGES`."""
    import numpy as np

    v_lo, v_hi = TRAINING_RANGES["ped_speed"]
    t_lo, t_hi = TRAINING_RANGES["trigger"]
    v, t = np.asarray(ped_speed, dtype=float), np.asarray(trigger, dtype=float)
    known = np.isin(np.asarray(scenario, dtype=str), TRAINING_RANGES["scenarios"])
    eps = 1e-9  # grid values are exact to the printed decimal: compare with a hair of slack
    return known & (v >= v_lo - eps) & (v <= v_hi + eps) & (t >= t_lo - eps) & (t <= t_hi + eps)


def _ped_scenes(scenarios, speeds, triggers) -> list[Scene]:
    return [Scene(s, ped_speed=v, trigger=t) for s in scenarios for v in speeds for t in triggers]


def training_scenes(name: str) -> list[Scene]:
    """The scenes a training run draws from: the train split, or the generated wide set (above)."""
    if name == "wide":
        return _ped_scenes(_TRAINED, _WIDE_SPEEDS, _WIDE_TRIGGERS)
    if name not in TRAINING_SCENE_SETS:
        raise ScenarioError(f"unknown training scenes {name!r}: choose one of {', '.join(TRAINING_SCENE_SETS)}")
    return split_scenes(name)


def split_scenes(split: str, scenarios: list[str] | None = None) -> list[Scene]:
    """All scenes of ``split``, optionally only those of ``scenarios``, in a fixed order."""
    if split not in SPLITS:
        raise ScenarioError(f"unknown split {split!r}: choose one of {', '.join(SPLITS)}")
    if split == "train":
        scenes = _ped_scenes(_TRAINED, _TRAIN_SPEEDS, _TRAIN_TRIGGERS)
    elif split == "validation":
        scenes = _ped_scenes(_TRAINED, _VAL_SPEEDS, _VAL_TRIGGERS)
    else:
        ped = [s for s in SCENARIOS if not SCENARIOS[s].takes_car_speed]
        cars = [s for s in SCENARIOS if SCENARIOS[s].takes_car_speed]
        scenes = []
        for sid in ped:
            grid = _ped_scenes([sid], _TEST_SPEEDS, _TEST_TRIGGERS)
            scenes += grid[::QUICK_STRIDE_PEDESTRIAN] if split == "quick" else grid
        for sid in cars:
            grid = [Scene(sid, car_speed_kmh=c) for c in _TEST_CAR_SPEEDS]
            scenes += grid[::QUICK_STRIDE_CAR] if split == "quick" else grid
    if scenarios is not None:
        wanted = {get_scenario(s).id for s in scenarios}
        scenes = [s for s in scenes if s.scenario in wanted]
    return scenes
