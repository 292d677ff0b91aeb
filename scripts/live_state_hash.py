"""Issue 20 items 3 and 5: hashes of the per-step world states and traces (but ``exec_ms``) of live drives
in the perf town (100 and 1,000 actors, 600 steps, the constant agent), live episodes to their end (ttc,
constant) and 48 CTS episodes (the first and middle quick-split scenes of each scenario, ttc and
constant), for whichever checkout is on PYTHONPATH: run it from two checkouts and compare the lines
(docs/benchmarks.md, "Issue 20 item 5").

    PYTHONPATH=/work/main python scripts/live_state_hash.py   # before
    PYTHONPATH=.          python scripts/live_state_hash.py   # after
"""

import hashlib
import tempfile
from pathlib import Path

import numpy as np

from hylear_sumo.agents import make_agent
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.perf.live import PERF_SEED, write_demand
from hylear_sumo.runner.episode import run_episode
from hylear_sumo.scenarios.scenes import split_scenes
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.live import LiveScene, LiveSession
from hylear_sumo.sim.session import Session
from hylear_sumo.sim.town import build_town


def h_state(h, st):
    a = st.actors
    h.update(repr((st.step, st.time, st.ego, st.goal, st.triggered, a.ids, a.roles)).encode())
    for arr in (a.kind, a.xy, a.heading, a.velocity, a.length, a.width, a.visible):
        h.update(np.ascontiguousarray(arr).tobytes())
        h.update(str(arr.dtype).encode())
    sf = st.safety
    h.update(repr((sf.crash, sf.crash_with, sf.near_miss, sf.on_sidewalk, sf.in_oncoming, sf.sumo_collision)).encode())
    h.update(np.ascontiguousarray(sf.ped_distance).tobytes())
    h.update(np.ascontiguousarray(sf.ped_ttc).tobytes())
    o = st.observed()
    h.update(repr(o.actors.ids).encode())
    h.update(np.ascontiguousarray(o.actors.xy).tobytes())


def h_frame(h, df):
    df = df.drop(columns=["exec_ms"])
    h.update(df.to_csv(float_format="%.17g").encode())


out = {}
with tempfile.TemporaryDirectory() as tmp:
    folder = Path(tmp)
    net = build_town(folder, "perftown", 8, 8, 100.0)
    for n in (100, 1000):
        cfg = write_demand(folder, net, n, 8)
        h = hashlib.sha256()
        with LiveSession(end_on_crash=False, max_steps=601) as session:
            agent = make_agent("constant")
            state = session.reset(LiveScene(str(cfg), "ego", seed=PERF_SEED))
            agent.reset(EpisodeContext.of(session, PERF_SEED))
            trace = Trace()
            h_state(h, state)
            for _ in range(600):
                d = agent.act(state.observed())
                sb = state.ego.speed
                state = session.step(d.action, d.path)
                h_state(h, state)
                trace.record(state, sb, d.action, session.last_executed_action, 0.0, d.info)
            h_frame(h, trace.to_frame())
        out[f"live{n}"] = h.hexdigest()[:16]
    # live episodes to the end with ttc and constant (ends on crash)
    cfg = write_demand(folder, net, 100, 8)
    for m in ("ttc", "constant"):
        h = hashlib.sha256()
        with LiveSession(end_on_crash=True, max_steps=1500) as session:
            for seed in (0, 1):
                r = run_episode(LiveScene(str(cfg), "ego", seed=seed), make_agent(m), session, seed=seed)
                h_frame(h, r.trace.to_frame())
        out[f"livep_{m}"] = h.hexdigest()[:16]
scenes = []
by = {}
for s in split_scenes("quick"):
    by.setdefault(s.scenario, []).append(s)
for _, v in sorted(by.items()):
    scenes += [v[0], v[len(v) // 2]]
with Session() as session:
    for m in ("ttc", "constant"):
        h = hashlib.sha256()
        for sc in scenes:
            r = run_episode(sc, make_agent(m), session)
            h_frame(h, r.trace.to_frame())
        out[f"cts_{m}"] = h.hexdigest()[:16]
out["cts_scenes"] = len(scenes)
print(out)
