"""Issue 20 item 5: live steps/s against bare SUMO's, by wall-clock and by CPU time, for whichever checkout
is on PYTHONPATH, so that two checkouts can be compared side by side in one run (docs/benchmarks.md).

The drive and the bare steps are those of ``hylear-sumo perf live`` (the perf town, the constant agent,
``run_episode``'s loop: observe, act, step, record), written here only with what both checkouts have.
One JSON line per actor count; the best of ``--repeats`` interleaved rounds.

    PYTHONPATH=/work/bg python scripts/live_perf_ab.py --actors 100,1000
    PYTHONPATH=.        python scripts/live_perf_ab.py --actors 100,1000
"""

import argparse
import json
import tempfile
import time
from pathlib import Path

import hylear_sumo
from hylear_sumo.agents import make_agent
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.perf.live import PERF_SEED, write_demand
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.live import LiveScene, LiveSession
from hylear_sumo.sim.town import build_town


def drive(session: LiveSession, cfg: Path, steps: int) -> tuple[float, float]:
    agent = make_agent("constant")
    state = session.reset(LiveScene(str(cfg), "ego", seed=PERF_SEED))
    agent.reset(EpisodeContext.of(session, PERF_SEED))
    trace = Trace()
    clock = time.perf_counter
    cpu0, t0 = time.process_time(), clock()
    for _ in range(steps):
        t1 = clock()
        decision = agent.act(state.observed())
        exec_ms = (clock() - t1) * 1e3
        speed_before = state.ego.speed
        state = session.step(decision.action, decision.path)
        trace.record(state, speed_before, decision.action, session.last_executed_action, exec_ms, decision.info)
    return steps / (clock() - t0), steps / (time.process_time() - cpu0)


def bare(session: LiveSession, cfg: Path, steps: int) -> tuple[float, float]:
    session.reset(LiveScene(str(cfg), "ego", seed=PERF_SEED))
    sumo = session._sumo
    cpu0, t0 = time.process_time(), time.perf_counter()
    for _ in range(steps):
        sumo.simulationStep()
    return steps / (time.perf_counter() - t0), steps / (time.process_time() - cpu0)


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--actors", default="100,1000")
    parser.add_argument("--steps", type=int, default=1000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        net = build_town(folder, "perftown", 8, 8, 100.0)
        for n in (int(v) for v in args.actors.split(",")):
            cfg = write_demand(folder, net, n, 8)
            drives, bares = [], []
            with LiveSession(end_on_crash=False, max_steps=args.steps + 1) as session:
                for _ in range(args.repeats):
                    drives.append(drive(session, cfg, args.steps))
                    bares.append(bare(session, cfg, args.steps))
            env_wall, env_cpu = max(d[0] for d in drives), max(d[1] for d in drives)
            bare_wall, bare_cpu = max(b[0] for b in bares), max(b[1] for b in bares)
            row = {
                "checkout": str(Path(hylear_sumo.__file__).parent.parent),
                "actors": n,
                "env_steps_per_s": round(env_wall, 1),
                "bare_steps_per_s": round(bare_wall, 1),
                "share_wall": round(env_wall / bare_wall, 3),
                "env_cpu_steps_per_s": round(env_cpu, 1),
                "bare_cpu_steps_per_s": round(bare_cpu, 1),
                "share_cpu": round(env_cpu / bare_cpu, 3),
            }
            print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
