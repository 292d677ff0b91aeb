"""Live commands (docs/live.md): ``run --sumocfg``, ``bench --suite live``, ``perf live``; ``--gui``.

Registered through :data:`hylear_sumo.cli.main.COMMAND_MODULES`: ``register`` adds the live options to
the ``run`` and ``bench`` parsers that main and :mod:`hylear_sumo.cli.bench` made, and ``perf live``.
Bad input (a ``--sumocfg`` that is missing or does not parse, an ``--ego`` its demand does not define,
``--gui`` without sumo-gui or a display) gets one line on stderr and exit code 2.
"""

from __future__ import annotations

import contextlib
import json
import math
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.cli import args as types
from hylear_sumo.cli.common import (
    UsageError,
    add_log_options,
    batch_config,
    same_scene_sets,
    sumo_messages,
    usage_error,
)
from hylear_sumo.outputs import atomic_output

#: perf live: at most this many actors in one measurement (the town's demand is generated for them).
MAX_PERF_ACTORS = 100_000


def _counts(text: str) -> tuple[int, ...]:
    import argparse

    try:
        values = tuple(int(v) for v in text.split(",") if v.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a comma-separated list of whole numbers: {text!r}") from None
    if not values or min(values) < 1 or max(values) > MAX_PERF_ACTORS:
        raise argparse.ArgumentTypeError(f"actor counts must be in [1, {MAX_PERF_ACTORS}], got {text!r}")
    return values


def register(sub, perf_sub, parser_class) -> None:
    run = sub.choices["run"]
    run.add_argument("--sumocfg", type=Path, help="live: run this SUMO scenario, SUMO driving everyone but the ego")
    run.add_argument("--ego", help="live: the id of the vehicle to take over when it departs")
    run.add_argument("--ego-type", help="live: take over the first vehicle of this vType to depart")
    run.add_argument("--gui", action="store_true", help="show the run in sumo-gui (CTS and live)")

    b = sub.choices["bench"]
    b.add_argument(
        "--suite",
        choices=("cts", "live"),
        default="cts",
        help="cts: the scenes of --split; live: --episodes seeded episodes of a live scenario",
    )
    b.add_argument(
        "--episodes",
        type=types.integer(1, 1_000_000),
        metavar="N",
        help=f"live: seeds --seed .. --seed+N-1 (default {config.LIVE_BENCH_EPISODES})",
    )
    b.add_argument("--sumocfg", type=Path, help="live: the SUMO scenario (default: the shipped town)")
    b.add_argument("--ego", help=f"live: the vehicle to take over (default for the town: {config.LIVE_TOWN_EGO})")
    b.add_argument("--ego-type", help="live: take over the first vehicle of this vType to depart")
    b.set_defaults(func=lambda args: cmd_bench_live(args) if args.suite == "live" else _cmd_bench_cts(args))

    p = perf_sub.add_parser("live", help="live env steps/s with about 10, 100 and 1,000 SUMO-driven actors")
    p.add_argument(
        "--actors",
        type=_counts,
        default=config.LIVE_PERF_ACTORS,
        help="comma-separated actor counts (default 10,100,1000)",
    )
    p.add_argument(
        "--steps",
        type=types.integer(100, 10**6),
        default=config.LIVE_PERF_STEPS,
        help="measured steps per actor count (100 to 10^6)",
    )
    p.add_argument(
        "--repeats", type=types.integer(1, 1000), default=3, help="interleaved rounds per actor count, best taken"
    )
    p.add_argument(
        "--sumo-options",
        default="",
        help="extra SUMO options as '--name value' pairs, replacing "
        "the live defaults of the same name, e.g. '--default.action-step-length 0.05'",
    )
    p.add_argument("--json", action="store_true")
    add_log_options(p)
    p.set_defaults(func=cmd_perf_live)


def _cmd_bench_cts(args) -> int:
    from hylear_sumo.cli import bench as bench_cli

    given = [n for n in ("episodes", "sumocfg", "ego", "ego_type") if getattr(args, n) is not None]
    live = [f"--{n.replace('_', '-')}" for n in given]
    if live:
        raise UsageError(f"{', '.join(live)} belong to --suite live")
    return bench_cli.cmd_bench(args)


# --- run --------------------------------------------------------------------------------------------
def _check_live_args(args) -> None:
    cts = [
        f"--{n.replace('_', '-')}"
        for n in ("scenario", "ped_speed", "trigger", "car_speed")
        if getattr(args, n, None) is not None
    ]
    if cts:
        raise UsageError(f"--sumocfg runs a live SUMO scenario: {', '.join(cts)} belong to the CTS scenarios")
    from hylear_sumo.sim.live_config import read_sumocfg

    read_sumocfg(args.sumocfg)  # a missing or broken file is named before the ego choice
    if (args.ego is None) == (args.ego_type is None):
        raise UsageError("--sumocfg needs exactly one of --ego ID and --ego-type TYPE")


def cmd_run_live(args) -> int:
    from hylear_sumo.runner.methods import parse_agent
    from hylear_sumo.sim.live_config import LiveScene, check_scene

    _check_live_args(args)
    spec = parse_agent(args.agent, path=args.path)  # checked as bench checks a method
    scene = LiveScene(str(args.sumocfg), args.ego, args.ego_type, args.seed)
    check_scene(scene)  # an ego the demand lacks: one line, before SUMO and the agent's libraries load
    from hylear_sumo.runner.live import run_live_episode
    from hylear_sumo.sim.live import LiveSession

    agent = spec.make()
    with sumo_messages(args):
        with LiveSession(fcd_file=args.fcd, gui=args.gui) as session:
            result = run_live_episode(scene, agent, session)
            took_over, depart = session.ego_id, session.depart_time
            in_radius = session.in_radius
            lost = session.ego_lost
    m = result.metrics
    if args.trace:
        with atomic_output(args.trace) as tmp:  # whole or not at all, as run's CTS trace
            result.trace.to_frame().to_csv(tmp, index=False)
    radius = {
        "ego_id": took_over,
        "depart_time": depart,
        "ego_lost": lost,
        "in_radius_mean": float(sum(in_radius) / len(in_radius)) if in_radius else 0.0,
        "in_radius_max": max(in_radius, default=0),
    }
    if args.json:
        out = {"scene": scene.to_dict(), "agent": agent.name, "seed": args.seed, **radius}
        out.update({k: _jsonable(v) for k, v in m.to_dict().items()})
        print(json.dumps(out))
        return 0
    if m.crash:
        outcome = f"crash ({m.crash_with}, {m.impact_speed:.1f} m/s)"
    else:
        outcome = "goal" if m.goal else ("the ego left SUMO" if lost else "step limit")
    print(f"{scene.key}  agent {agent.name}  seed {args.seed}: {outcome}")
    print(
        f"  took over {took_over} at t = {depart:.2f} s; road users within {config.LIVE_SUBSCRIPTION_RADIUS:g} m: "
        f"mean {radius['in_radius_mean']:.1f}, max {radius['in_radius_max']}"
    )
    ttg = f"{m.ttg:.2f} s" if m.ttg is not None else "-"
    mind = f"{m.min_ped_distance:.2f} m" if m.min_ped_distance is not None else "-"
    ttc = f"{m.min_ped_ttc:.2f} s" if m.min_ped_ttc is not None else "-"
    print(f"  steps {m.steps}  time to goal {ttg}  near-miss {'yes' if m.near_miss else 'no'}")
    print(f"  min pedestrian distance {mind}  min TTC {ttc}  jerk {m.jerk:.2f} m/s^3")
    print(
        f"  sidewalk {m.sidewalk_time:.2f} s  oncoming lane {m.oncoming_time:.2f} s  "
        f"exec {m.exec_ms:.3f} ms (p95 {m.exec_ms_p95:.3f})  SUMO collision report: {m.sumo_collision}"
    )
    return 0


def _jsonable(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


class _GuiTraci:
    """libsumo's place for the CTS session while ``--gui`` runs: TraCI driving sumo-gui."""

    def __init__(self, binary: str) -> None:
        from hylear_sumo.sim.live import gui_backend

        self._traci = gui_backend()
        self._binary = binary

    def start(self, cmd: list[str]):
        extra = ["--start", "true", "--quit-on-end", "true"] if self._binary.endswith("sumo-gui") else []
        return self._traci.start([self._binary, *cmd[1:], *extra])

    def __getattr__(self, name: str):
        if name == "simulation":
            return _TraciSimulation(self._traci)
        return getattr(self._traci, name)


class _TraciSimulation:
    """TraCI's simulation domain with libsumo's ``simulation.load`` (TraCI has it at its top level)."""

    def __init__(self, traci) -> None:
        self._traci = traci

    def load(self, args):
        return self._traci.load(args)

    def __getattr__(self, name: str):
        return getattr(self._traci.simulation, name)


@contextlib.contextmanager
def cts_gui(enabled: bool, binary: str | None = None):
    """With ``enabled``, the CTS session talks to sumo-gui through TraCI instead of libsumo (same API);
    ``binary`` names another SUMO binary (the tests drive the TraCI path with the headless sumo)."""
    if not enabled:
        yield
        return
    from hylear_sumo.sim import session as session_module
    from hylear_sumo.sim.live_config import gui_binary

    shim = _GuiTraci(binary or gui_binary())
    saved = session_module.libsumo
    session_module.libsumo = shim
    try:
        yield
    finally:
        session_module.libsumo = saved


# --- bench --suite live -----------------------------------------------------------------------------------
def cmd_bench_live(args) -> int:
    from hylear_sumo.runner.methods import MethodError, parse_methods
    from hylear_sumo.runner.store import StoreError, check_store
    from hylear_sumo.sim.live_config import LiveScene, check_scene, read_sumocfg, town_config

    if args.address is not None and args.executor != "ray":
        raise UsageError("--address names a Ray cluster: it goes with --executor ray")
    if args.scenarios or args.max_scenes:
        raise UsageError("--suite live takes --episodes (and --sumocfg, --ego), not --scenarios or --max-scenes")
    if args.episodes is None:
        args.episodes = config.LIVE_BENCH_EPISODES
    last = args.seed + args.episodes - 1
    if last > config.SEED_MAX:
        raise UsageError(
            f"--seed {args.seed} with --episodes {args.episodes}: the last seed, {last}, passes {config.SEED_MAX}"
        )
    try:
        methods = parse_methods(args.methods)
    except MethodError as exc:
        raise usage_error(exc) from None
    sumocfg = args.sumocfg or town_config()
    ego, ego_type = args.ego, args.ego_type
    read_sumocfg(sumocfg)  # a missing or broken file is named before the ego choice
    if ego is None and ego_type is None:
        if args.sumocfg is not None:
            raise UsageError("--suite live with --sumocfg needs --ego ID or --ego-type TYPE")
        ego = config.LIVE_TOWN_EGO
    resolved = str(Path(sumocfg).resolve())
    check_scene(LiveScene(resolved, ego, ego_type, args.seed))  # an ego the demand lacks: one line, at once
    try:
        check_store(args.store)
    except StoreError as exc:
        raise usage_error(exc) from None
    # the batch's libraries and SUMO's once the input is known good
    from hylear_sumo.reporting.table import per_scenario, render
    from hylear_sumo.runner.batch import batch_frame, run_batch
    from hylear_sumo.runner.live import LIVE_SPLIT, live_scenes
    from hylear_sumo.sim.live import LiveSession

    scenes = live_scenes(resolved, ego, ego_type, args.episodes, args.seed)
    LiveSession()._check(scenes[0])  # routes the net lacks: one line before any worker starts
    cfg = batch_config(args, methods, scenes, LIVE_SPLIT)
    try:
        summary = run_batch(cfg, progress=not args.no_progress)
    except StoreError as exc:
        raise usage_error(exc) from None
    df = batch_frame(args.store, methods, scenes, args.seed)
    if not df.empty:
        print(render(df, "md", per_scenario_table=True) if same_scene_sets(df) else per_scenario(df).to_string())
    n_workers = summary.workers or 1
    rate = summary.episodes_per_s
    print(
        f"bench: {summary.planned} live episodes ({len(methods)} methods x {len(scenes)} seeds of "
        f"{Path(sumocfg).name}), {summary.skipped} already stored, {summary.done} run in {summary.wall_s:.1f} s "
        f"({rate:.1f} ep/s on {n_workers} workers); crashes {summary.crashes}, errors {summary.errors}; "
        f"store {args.store}"
    )
    return 0


# --- perf live ------------------------------------------------------------------------------------------
def cmd_perf_live(args) -> int:
    options = tuple(args.sumo_options.split())
    if len(options) % 2 or any(not o.startswith("--") for o in options[::2]):
        raise UsageError(f"--sumo-options takes '--name value' pairs, got {args.sumo_options!r}")
    from hylear_sumo.perf.live import format_live, measure_live

    with sumo_messages(args):
        result = measure_live(args.actors, steps=args.steps, sumo_options=options, repeats=args.repeats)
    print(json.dumps(result) if args.json else format_live(result))
    return 0
