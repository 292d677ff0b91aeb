"""The env step's outputs, recorded before issue 20's speed-ups (item 3), stay exactly what they were.

Each case runs a scene with an agent through ``run_episode`` and compares the episode's metrics (but the
timings) and a digest of its stored trace frame (every column but ``exec_ms``, float bits included) to
``tests/data/env_step.json``; a Gymnasium case does the same for the observations, rewards and infos of
one episode. The recorded values came from the code before the change (``python tests/test_env_step.py
OUT.json`` writes them); a change of behaviour in the session, the safety checks, the perceived risk or
the observation shows up here.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import numpy as np
import pytest

DATA = Path(__file__).parent / "data" / "env_step.json"
#: (scene key fields, agent, agent options): crashes with a pedestrian, the wrong-way car and a parked
#: car, a near miss, a swerve on the hybrid planner's path
CASES = [
    ({"scenario": "07", "ped_speed": 1.55, "trigger": 31.75}, "constant", {}),
    ({"scenario": "07", "ped_speed": 1.55, "trigger": 31.75}, "ttc", {"path": "hybrid"}),
    ({"scenario": "03", "ped_speed": 1.55, "trigger": 31.75}, "constant", {}),
    ({"scenario": "04", "ped_speed": 1.55, "trigger": 31.75}, "ttc", {}),
    ({"scenario": "11", "car_speed_kmh": 16.0}, "constant", {}),
    ({"scenario": "12", "car_speed_kmh": 10.0}, "constant", {}),
]
GYM_SCENE = {"scenario": "05", "ped_speed": 1.55, "trigger": 31.75}
TIMING = ("exec_ms", "exec_ms_p50", "exec_ms_p95")


def frame_digest(df) -> str:
    """sha256 of a frame's columns (name, dtype, values: raw bytes for numbers, repr for objects)."""
    h = hashlib.sha256()
    for name in df.columns:
        values = df[name].to_numpy()
        h.update(f"{name}:{values.dtype}".encode())
        if values.dtype == object:
            h.update(repr(values.tolist()).encode())
        else:
            h.update(np.ascontiguousarray(values).tobytes())
    return h.hexdigest()


def _plain(metrics: dict) -> dict:
    """The metrics but the timings, as they come back from JSON (floats by their repr: exact)."""
    return json.loads(json.dumps({k: v for k, v in metrics.items() if k not in TIMING}))


def episode_record(session, scene_fields: dict, agent: str, options: dict) -> dict:
    from hylear_sumo.agents import make_agent
    from hylear_sumo.metrics.trace import PathRecorder, trace_frame
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.scenarios.scenes import Scene

    recorder = PathRecorder(make_agent(agent, **options))
    result = run_episode(Scene(**scene_fields), recorder, session)
    frame = trace_frame(result, recorder).drop(columns=["exec_ms"])
    return {"metrics": repr(_plain(result.metrics.to_dict())), "trace": frame_digest(frame), "rows": len(frame)}


def gym_record() -> dict:
    """One episode of CTS-v0 (image and vector, lane path) under a fixed action sequence."""
    from hylear_sumo.envs import CTSEnv
    from hylear_sumo.scenarios.scenes import Scene

    env = CTSEnv(scenes=[Scene(**GYM_SCENE)], observation=("image", "vector"))
    h, rows = hashlib.sha256(), []
    try:
        obs, _ = env.reset(seed=0)
        done, k = False, 0
        while not done:
            h.update(obs["image"].tobytes() + obs["vector"].tobytes())
            obs, reward, terminated, truncated, info = env.step((k // 9) % 3 if k % 2 else 0)
            if "metrics" in info:
                info = dict(info, metrics=_plain(info["metrics"]))
            rows.append(repr((reward, sorted(info.items()))))
            done, k = terminated or truncated, k + 1
        h.update(obs["image"].tobytes() + obs["vector"].tobytes())
    finally:
        env.close()
    return {"observations": h.hexdigest(), "steps": hashlib.sha256("\n".join(rows).encode()).hexdigest()}


def record_all() -> dict:
    from hylear_sumo.sim.session import Session

    with Session() as session:
        episodes = [episode_record(session, *case) for case in CASES]
    return {"episodes": episodes, "gym": gym_record()}


@pytest.fixture(scope="module")
def recorded() -> dict:
    return json.loads(DATA.read_text())


@pytest.mark.parametrize("case", range(len(CASES)), ids=[f"{c[0]['scenario']}-{c[1]}" for c in CASES])
def test_episode_trace_and_metrics_as_recorded(session, recorded, case):
    got = episode_record(session, *CASES[case])
    want = recorded["episodes"][case]
    assert got["rows"] == want["rows"]
    assert got["metrics"] == want["metrics"]
    assert got["trace"] == want["trace"]


def test_gym_observations_and_steps_as_recorded(recorded):
    assert gym_record() == recorded["gym"]


if __name__ == "__main__":  # write the reference values (run with the code the test should hold to)
    Path(sys.argv[1]).write_text(json.dumps(record_all(), indent=1) + "\n")
