"""The scenes and methods of the recorded-trace test (tests/test_traces.py, issue 20): the planners'
decisions must not change when they are made faster. ``python -m tests.trace_scenes`` (re)writes the
recorded traces; do that only for a change that is meant to change decisions."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from hylear_sumo.scenarios.scenes import Scene

TRACE_DIR = Path(__file__).parent / "data" / "traces"
#: timing columns, the only ones allowed to differ
TIMING_COLUMNS = ("exec_ms",)
#: (method, scene): one crossing each of 01, 07 and 09 with the hybrid or A* path, a car scene
CASES = (
    ("is-despot-p", Scene("01", ped_speed=1.5, trigger=25.0)),
    ("is-despot-p", Scene("09", ped_speed=1.2, trigger=30.0)),
    ("is-despot", Scene("07", ped_speed=1.5, trigger=25.0)),
    ("is-despot", Scene("11", car_speed_kmh=16.0)),
    ("hyleap", Scene("07", ped_speed=1.5, trigger=25.0)),
    ("hyleap", Scene("03", ped_speed=1.0, trigger=25.0)),
)


def trace_file(method: str, scene: Scene) -> Path:
    return TRACE_DIR / f"{method}_{scene.key.replace('/', '_')}.csv.gz"


def run_trace(method: str, scene: Scene, session) -> pd.DataFrame:
    """The episode's trace (``Trace.to_frame``) without the timing columns, as the CSV writer writes it."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.runner.episode import run_episode

    result = run_episode(scene, make_agent(method), session, seed=0)
    return result.trace.to_frame().drop(columns=list(TIMING_COLUMNS))


def as_csv(df: pd.DataFrame) -> str:
    return df.to_csv(index=False)


#: the recorded-state replay: ``perf despot``'s states through these methods (each deciding on every state)
REPLAY_FILE = TRACE_DIR / "replay_actions.json"
REPLAY_METHODS = ("is-despot-p", "is-despot-p:is=false", "hyleap")


def replay_actions(states) -> dict[str, list[int]]:
    """The action of every method of ``REPLAY_METHODS`` on every recorded state (lane path, as ``perf despot``)."""
    from hylear_sumo.agents import make_agent
    from hylear_sumo.perf.despot import replay

    agents = {}
    for m in REPLAY_METHODS:
        name, _, opt = m.partition(":")
        options = dict([opt.split("=")]) if opt else {}
        agents[m] = make_agent(name, path="lane", **options)
    out: dict[str, list[int]] = {m: [] for m in REPLAY_METHODS}
    for key, decision, _ in replay(states, agents):
        out[key].append(int(decision.action))
    return out


if __name__ == "__main__":
    import gzip
    import json
    import sys

    from hylear_sumo.perf.despot import record_states
    from hylear_sumo.sim.session import Session

    TRACE_DIR.mkdir(parents=True, exist_ok=True)
    if "replay" in sys.argv[1:]:
        states = record_states()
        actions = replay_actions(states)
        REPLAY_FILE.write_text(json.dumps({"states": len(states), "actions": actions}) + "\n")
        print("replay", len(states), {k: sum(v) for k, v in actions.items()})
        sys.exit(0)
    with Session() as s:
        for method, scene in CASES:
            text = as_csv(run_trace(method, scene, s))
            with gzip.GzipFile(trace_file(method, scene), "wb", mtime=0) as f:
                f.write(text.encode())
            print(method, scene.key, len(text), flush=True)
