"""``hylear-sumo perf live``: live env steps/s with about 10, 100 and 1,000 SUMO-driven actors, in one run.

For each actor count the measurement builds (once, in a temporary folder) a town of
``LIVE_PERF_GRID`` x ``LIVE_PERF_GRID`` junctions with :func:`hylear_sumo.sim.town.build_town`, writes
a demand of that many actors (``LIVE_PERF_PERSON_SHARE`` of them persons walking across town, the
others cars circling blocks, all departing in the first 30 s, from a fixed seed) and an ego that
departs at 40 s along the middle row, then drives the ego with the ``constant`` agent exactly as
:func:`~hylear_sumo.runner.live.run_live_episode` does (agent, session step, trace) for ``steps`` steps,
on through crashes (the session's ``end_on_crash=False``), the flags still computed; then, from a
fresh reset, as many bare ``simulationStep`` calls (the ego standing, the subscriptions on). The best
of ``repeats`` interleaved rounds of each is reported, with the steps per second of every round, the
actors in the network and within the subscription radius, and the env's share of bare SUMO's rate both
per second of wall-clock and per second of the process's CPU time (on a shared machine the wall-clock
rates move with the other load, the CPU-time ones much less).
"""

from __future__ import annotations

import platform
import tempfile
import time
from pathlib import Path

import numpy as np

from hylear_sumo import config
from hylear_sumo.agents import make_agent
from hylear_sumo.metrics.trace import Trace
from hylear_sumo.sim.context import EpisodeContext
from hylear_sumo.sim.live import LiveScene, LiveSession
from hylear_sumo.sim.town import build_town, node_id

PERF_EGO_DEPART = 40.0
PERF_DEMAND_SPREAD = 30.0  # s over which the actors depart
PERF_SEED = 0
_VTYPES = """    <vType id="ego" vClass="passenger" length="4.18" width="1.80" minGap="0.0" accel="2.5" decel="5.0" maxSpeed="13.89" sigma="0.0"/>
    <vType id="car" vClass="passenger" length="4.18" width="1.80" minGap="2.0" accel="2.6" decel="4.5" sigma="0.5" maxSpeed="13.89"/>
    <vType id="walker" vClass="pedestrian" length="0.25" width="0.5"/>
"""  # noqa: E501


def _edge(a: tuple[int, int], b: tuple[int, int]) -> str:
    return node_id(*a) + node_id(*b)


def write_demand(folder: Path, net: Path, actors: int, grid: int, seed: int = PERF_SEED) -> Path:
    """A demand of ``actors`` road users and the ego in ``folder``; returns its sumocfg."""
    rng = np.random.default_rng(seed)
    persons = int(round(actors * config.LIVE_PERF_PERSON_SHARE))
    cars = actors - persons
    entries: list[tuple[float, str]] = []
    for k in range(cars):
        i, j = (int(v) for v in rng.integers(0, grid - 1, size=2))
        loop = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
        r = int(rng.integers(4))
        loop = loop[r:] + loop[:r]
        edges = " ".join(_edge(loop[n], loop[(n + 1) % 4]) for n in range(4))
        depart = float(rng.uniform(0.0, PERF_DEMAND_SPREAD))
        entries.append(
            (
                depart,
                f'    <vehicle id="car{k}" type="car" depart="{depart:.2f}" departLane="best" '
                f'departPos="random"><route edges="{" ".join([edges] * 40)}"/></vehicle>',
            )
        )
    roads = [((i, j), (i + 1, j)) for i in range(grid - 1) for j in range(grid)]
    roads += [((i, j), (i, j + 1)) for i in range(grid) for j in range(grid - 1)]
    for k in range(persons):
        a, b = rng.choice(len(roads), size=2, replace=False)
        fa = _edge(*roads[a]) if rng.random() < 0.5 else _edge(*roads[a][::-1])
        fb = _edge(*roads[b]) if rng.random() < 0.5 else _edge(*roads[b][::-1])
        depart = float(rng.uniform(0.0, PERF_DEMAND_SPREAD))
        entries.append(
            (
                depart,
                f'    <person id="p{k}" type="walker" depart="{depart:.2f}" departPos="random">'
                f'<walk from="{fa}" to="{fb}" arrivalPos="random"/></person>',
            )
        )
    mid = grid // 2
    ego_edges = " ".join(_edge((i, mid), (i + 1, mid)) for i in range(grid - 1))
    ego = (
        f'    <vehicle id="ego" type="ego" depart="{PERF_EGO_DEPART:.2f}" departLane="1" departPos="0" '
        f'departSpeed="0"><route edges="{ego_edges}"/></vehicle>'
    )
    entries.append((PERF_EGO_DEPART, ego))
    entries.sort(key=lambda e: e[0])
    routes = folder / f"perf{actors}.rou.xml"
    routes.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n'
        + _VTYPES
        + "\n".join(e[1] for e in entries)
        + "\n</routes>\n"
    )
    cfg = folder / f"perf{actors}.sumocfg"
    cfg.write_text(
        f'<?xml version="1.0" encoding="UTF-8"?>\n<configuration>\n    <input>\n'
        f'        <net-file value="{net.name}"/>\n        <route-files value="{routes.name}"/>\n'
        f"    </input>\n</configuration>\n"
    )
    return cfg


def _count_in_network(sumo) -> int:
    return int(sumo.vehicle.getIDCount()) + len(sumo.person.getIDList())


def _episode_round(session: LiveSession, cfg: Path, steps: int) -> dict:
    """One measured drive: reset, then ``steps`` steps as ``run_live_episode`` takes them."""
    agent = make_agent("constant")
    t0 = time.perf_counter()
    state = session.reset(LiveScene(str(cfg), "ego", seed=PERF_SEED))
    reset_s = time.perf_counter() - t0
    sumo = session._sumo
    agent.reset(EpisodeContext.of(session, PERF_SEED))
    in_network = [_count_in_network(sumo)]
    trace = Trace()
    clock = time.perf_counter
    done = 0
    session.sumo_s = 0.0
    cpu0 = time.process_time()
    t0 = clock()
    while done < steps and not session.done:
        t1 = clock()
        decision = agent.act(state.observed())
        exec_ms = (clock() - t1) * 1e3
        speed_before = state.ego.speed
        state = session.step(decision.action, decision.path)
        trace.record(state, speed_before, decision.action, session.last_executed_action, exec_ms, decision.info)
        done += 1
    wall = clock() - t0
    cpu = time.process_time() - cpu0
    in_network.append(_count_in_network(sumo))
    return {
        "steps": done,
        "wall": wall,
        "cpu": cpu,
        "sumo_s": session.sumo_s,
        "in_network": in_network,
        "crashes": int(np.sum(trace.crash)),
        "in_radius": session.in_radius[1:],
        "reset_s": reset_s,
    }


def _bare_round(session: LiveSession, cfg: Path, steps: int) -> tuple[float, float]:
    """Bare ``simulationStep`` calls per second of wall-clock and of CPU time from the same start (the
    ego taken over, standing, the subscriptions on)."""
    session.reset(LiveScene(str(cfg), "ego", seed=PERF_SEED))
    sumo = session._sumo
    cpu0 = time.process_time()
    t0 = time.perf_counter()
    for _ in range(steps):
        sumo.simulationStep()
    wall, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    return steps / wall, steps / max(cpu, 1e-9)


def measure_one(cfg: Path, steps: int, sumo_options: tuple[str, ...] = (), repeats: int = 3) -> dict:
    """Best of ``repeats`` interleaved rounds (a drive, then bare steps), so both see the same machine."""
    drives, bares = [], []
    with LiveSession(end_on_crash=False, max_steps=steps + 1, sumo_options=sumo_options) as session:
        for _ in range(repeats):
            drives.append(_episode_round(session, cfg, steps))
            bares.append(_bare_round(session, cfg, steps))
    best = min(drives, key=lambda d: d["wall"] / d["steps"])
    in_radius = best["in_radius"]
    env_rate = best["steps"] / best["wall"]
    bare_rate = max(b[0] for b in bares)
    env_cpu = max(d["steps"] / max(d["cpu"], 1e-9) for d in drives)
    bare_cpu = max(b[1] for b in bares)
    return {
        "steps": best["steps"],
        "env_steps_per_s": round(best["steps"] / best["wall"], 1),
        "step_ms": round(best["wall"] / best["steps"] * 1e3, 4),
        "sumo_ms": round(best["sumo_s"] / best["steps"] * 1e3, 4),  # inside SUMO's calls (move, step, results)
        "project_ms": round((best["wall"] - best["sumo_s"]) / best["steps"] * 1e3, 4),  # the rest
        "env_steps_per_s_rounds": [round(d["steps"] / d["wall"], 1) for d in drives],
        "actors_in_network_start": best["in_network"][0],
        "actors_in_network_end": best["in_network"][1],
        "in_radius_mean": round(float(np.mean(in_radius)), 1) if in_radius else 0.0,
        "in_radius_max": int(max(in_radius, default=0)),
        "crash_steps": best["crashes"],
        "reset_s": round(min(d["reset_s"] for d in drives), 2),
        "bare_sumo_steps_per_s": round(bare_rate, 1),
        "share_of_bare": round(env_rate / bare_rate, 3),
        # the same per second of this process's CPU time: what the machine's other load does not move
        "env_cpu_steps_per_s": round(env_cpu, 1),
        "bare_sumo_cpu_steps_per_s": round(bare_cpu, 1),
        "share_of_bare_cpu": round(env_cpu / bare_cpu, 3),
    }


def measure_live(
    actor_counts=config.LIVE_PERF_ACTORS,
    steps: int = config.LIVE_PERF_STEPS,
    grid: int = config.LIVE_PERF_GRID,
    block: float = config.LIVE_PERF_BLOCK,
    sumo_options: tuple[str, ...] = (),
    repeats: int = 3,
) -> dict:
    rows = []
    with tempfile.TemporaryDirectory(prefix="hylear-perf-live-") as tmp:
        folder = Path(tmp)
        net = build_town(folder, "perftown", grid, grid, block)
        for n in actor_counts:
            cfg = write_demand(folder, net, int(n), grid)
            rows.append({"actors": int(n), **measure_one(cfg, steps, tuple(sumo_options), repeats)})
    return {
        "agent": "constant",
        "town": f"{grid} x {grid} junctions, {block:g} m blocks",
        "radius_m": config.LIVE_SUBSCRIPTION_RADIUS,
        "repeats": repeats,
        "sumo_options": list(sumo_options),
        "rows": rows,
        "python": platform.python_version(),
        "machine": platform.machine(),
    }


def format_live(result: dict) -> str:
    extra = f"; SUMO options {' '.join(result['sumo_options'])}" if result.get("sumo_options") else ""
    lines = [
        f"perf live: constant agent, {result['town']}, subscription radius {result['radius_m']:g} m{extra}",
        "| actors | in network (start / end) | within radius (mean / max) | env steps/s | ms/step "
        "| of which SUMO / project | bare SUMO steps/s | env / bare (wall) | env / bare (CPU) | crash steps |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in result["rows"]:
        lines.append(
            f"| {r['actors']} | {r['actors_in_network_start']} / {r['actors_in_network_end']} "
            f"| {r['in_radius_mean']} / {r['in_radius_max']} | {r['env_steps_per_s']:,.0f} "
            f"| {r['step_ms']:.3f} | {r['sumo_ms']:.3f} / {r['project_ms']:.3f} "
            f"| {r['bare_sumo_steps_per_s']:,.0f} | {r['share_of_bare']:.0%} | {r['share_of_bare_cpu']:.0%} "
            f"| {r['crash_steps']} |"
        )
    return "\n".join(lines)
