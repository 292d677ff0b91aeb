"""``hylear-sumo``: list scenarios, run an episode, measure speed, rebuild the networks, demo.

Bad input gets one line on stderr and exit code 2; SUMO's own messages go to a log file unless
``--verbose``.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import json
import math
import os
import signal
import sys

from hylear_sumo import config
from hylear_sumo.cli import args as args_types
from hylear_sumo.cli.common import UsageError, add_log_options, log_file, sumo_messages
from hylear_sumo.errors import UserError, interrupt_behind
from hylear_sumo.outputs import atomic_output

EXIT_USAGE = 2
#: Exit codes of a run ended by a signal (128 + the signal's number, as a shell reports it).
EXIT_SIGINT = 130
EXIT_SIGTERM = 143
__all__ = [
    "EXIT_SIGINT",
    "EXIT_SIGTERM",
    "EXIT_USAGE",
    "UsageError",
    "add_log_options",
    "build_parser",
    "log_file",
    "main",
    "sumo_messages",
]


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not argparse's usage block
        raise UsageError(message)


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="hylear-sumo", description="Critical traffic scenarios with pedestrians on SUMO.")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)

    sub.add_parser("scenarios", help="list the twelve scenarios").set_defaults(func=cmd_scenarios)

    r = sub.add_parser("run", help="run one episode (a CTS scenario, or live: any SUMO scenario) and print its outcome")
    r.add_argument("--scenario", help="a CTS scenario, 01-12 (or --sumocfg for a live SUMO scenario)")
    number = args_types.nonnegative_number  # the scene checks each range (Scene)
    r.add_argument("--ped-speed", type=number, help="pedestrian speed, m/s (01-10)")
    r.add_argument("--trigger", type=number, help="trigger distance, m; 0 = never crosses (01-10)")
    r.add_argument("--car-speed", type=number, help="car speed, km/h (11, 12)")
    r.add_argument("--agent", default="ttc", help="a method as for bench, e.g. ttc or navsac-p:checkpoint=PATH")
    r.add_argument("--path", default=None, help="path source: lane, astar, hybrid (default: the agent's own)")
    r.add_argument("--seed", type=args_types.seed, default=0, help=f"0 to {config.SEED_MAX} (default 0)")
    r.add_argument("--json", action="store_true", help="print one JSON object")
    r.add_argument("--trace", type=args_types.output_file, help="write the per-step trace as CSV")
    r.add_argument("--fcd", type=args_types.output_file, help="write SUMO's floating car data (XML)")
    add_log_options(r)
    r.set_defaults(func=cmd_run)  # hylear_sumo.cli.live adds the live options (--sumocfg, --ego, --gui, ...)

    perf = sub.add_parser("perf", help="measure speed")
    perf_sub = perf.add_subparsers(dest="what", required=True, parser_class=_Parser)
    env = perf_sub.add_parser("env", help="env steps/s beside bare libsumo")
    env.add_argument("--json", action="store_true")
    env.add_argument(
        "--steps", type=args_types.integer(100, 10**7), default=6000, help="steps per measurement round (100 to 10^7)"
    )
    add_log_options(env)
    env.set_defaults(func=cmd_perf)

    nets = sub.add_parser("networks", help="rebuild or check the SUMO networks")
    nets.add_argument("action", choices=("build", "check"))
    nets.set_defaults(func=cmd_networks)

    demo = sub.add_parser("demo", help="a short benchmark run that prints Table 1")
    demo.add_argument(
        "--per-scenario", type=args_types.integer(1, 1000), default=3, help="scenes per scenario from the quick split"
    )
    demo.add_argument("--methods", help="as for bench (default: constant,ttc,is-despot-p)")
    add_log_options(demo)
    demo.set_defaults(func=cmd_demo)

    tr = sub.add_parser("train", help="train a learned component (a method's policy, the predictor)")
    train_sub = tr.add_subparsers(dest="what", required=True, parser_class=_Parser)
    for module_name in COMMAND_MODULES:
        module = importlib.import_module(module_name)
        module.register(sub, perf_sub, _Parser)
        if hasattr(module, "register_train"):
            module.register_train(train_sub, _Parser)
    return p


#: Modules that add their own subcommands: each has ``register(sub, perf_sub, parser_class)`` adding
#: parsers to the top-level and the ``perf`` subparsers, each parser with ``set_defaults(func=...)``;
#: a module may also have ``register_train(train_sub, parser_class)`` for ``train`` subcommands.
COMMAND_MODULES: tuple[str, ...] = (
    "hylear_sumo.cli.bench",
    "hylear_sumo.cli.planning",
    "hylear_sumo.cli.despot",
    "hylear_sumo.cli.learning",
    "hylear_sumo.cli.live",
)


def cmd_scenarios(args) -> int:
    from hylear_sumo.scenarios.catalogue import summaries

    for s in summaries():
        actors = ", ".join(s.actors)
        print(f"{s.id}  {s.layout:<9}  {s.title}  [{actors}; {s.parameters}]")
    return 0


def _scene_from_args(args):
    from hylear_sumo.scenarios.catalogue import get_scenario
    from hylear_sumo.scenarios.scenes import Scene

    scenario = get_scenario(args.scenario)
    if scenario.takes_car_speed:
        if args.ped_speed is not None or args.trigger is not None:
            raise UsageError(f"scenario {scenario.id} takes --car-speed, not --ped-speed/--trigger")
        if args.car_speed is None:
            raise UsageError(f"scenario {scenario.id} needs --car-speed (km/h)")
        return Scene(scenario.id, car_speed_kmh=args.car_speed)
    if args.car_speed is not None:
        raise UsageError(f"scenario {scenario.id} takes --ped-speed and --trigger, not --car-speed")
    if args.ped_speed is None or args.trigger is None:
        raise UsageError(f"scenario {scenario.id} needs --ped-speed and --trigger")
    return Scene(scenario.id, ped_speed=args.ped_speed, trigger=args.trigger)


def _jsonable(value):
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def cmd_run(args) -> int:
    from hylear_sumo.cli.live import cmd_run_live, cts_gui
    from hylear_sumo.runner.methods import parse_agent

    if getattr(args, "sumocfg", None) is not None:
        return cmd_run_live(args)
    if args.scenario is None:
        raise UsageError("run needs --scenario (a CTS scenario) or --sumocfg (a live SUMO scenario)")
    scene = _scene_from_args(args)
    spec = parse_agent(args.agent, path=args.path)  # name[:key=value;...] checked as bench checks it
    # SUMO (and the agent's own libraries) only once the input is known good: a refusal answers at once
    from hylear_sumo.runner.episode import run_episode
    from hylear_sumo.sim.session import Session

    agent = spec.make()
    gui = cts_gui(getattr(args, "gui", False))  # --gui: sumo-gui through TraCI (docs/live.md)
    with sumo_messages(args), gui, Session(fcd_file=args.fcd, seed=args.seed) as session:
        result = run_episode(scene, agent, session, seed=args.seed)
    m = result.metrics
    if args.trace:
        with atomic_output(args.trace) as tmp:  # whole or not at all
            result.trace.to_frame().to_csv(tmp, index=False)
    if args.json:
        out = {"scene": scene.to_dict(), "agent": agent.name, "seed": args.seed}
        out.update({k: _jsonable(v) for k, v in m.to_dict().items()})
        print(json.dumps(out))
        return 0
    outcome = f"crash ({m.crash_with}, {m.impact_speed:.1f} m/s)" if m.crash else ("goal" if m.goal else "step limit")
    print(f"{scene.key}  agent {agent.name}  seed {args.seed}: {outcome}")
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


def cmd_perf(args) -> int:
    from hylear_sumo.perf.env import format_env, measure_env

    with sumo_messages(args):
        result = measure_env(min_steps=args.steps)
    print(json.dumps(result) if args.json else format_env(result))
    return 0


def cmd_networks(args) -> int:
    from hylear_sumo.sim.network import build_network, committed_matches_fresh_build

    ok = True
    for layout in config.LAYOUTS:
        if args.action == "build":
            print(f"built {build_network(layout)}")
        else:
            same = committed_matches_fresh_build(layout)
            ok &= same
            print(f"{layout}: {'matches a fresh build' if same else 'DIFFERS from a fresh build'}")
    return 0 if ok else 1


def cmd_demo(args) -> int:
    """A short batch on 2 workers (``hylear-sumo bench``), then Table 1."""
    from hylear_sumo.cli.bench import run_demo

    log = None if args.verbose else log_file(args)
    return run_demo(args.per_scenario, workers=2, log_file=log, verbose=args.verbose, methods=args.methods)


class Terminated(KeyboardInterrupt):
    """SIGTERM: ends a command as Ctrl-C does (every ``finally`` runs: workers stopped, the store closed)."""


def _terminate(signum, frame) -> None:
    raise Terminated


@contextlib.contextmanager
def _sigterm_as_interrupt():
    """While a command runs, SIGTERM raises :class:`Terminated` (restored after, for in-process callers)."""
    try:
        previous = signal.signal(signal.SIGTERM, _terminate)
    except ValueError:  # not the main thread: leave signals alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text


def main(argv: list[str] | None = None) -> int:
    try:
        with _sigterm_as_interrupt():
            args = build_parser().parse_args(argv)
            return args.func(args)
    except UserError as exc:  # every layer's bad-input error (hylear_sumo.errors)
        print(f"hylear-sumo: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except (FileNotFoundError, PermissionError, IsADirectoryError, NotADirectoryError) as exc:
        print(f"hylear-sumo: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except (KeyboardInterrupt, SystemError) as exc:  # a signal inside a compiled kernel arrives as SystemError
        interrupt = interrupt_behind(exc)
        if interrupt is None:
            raise
        terminated = isinstance(interrupt, Terminated)
        print(f"hylear-sumo: {'terminated' if terminated else 'interrupted'}", file=sys.stderr)
        return EXIT_SIGTERM if terminated else EXIT_SIGINT
    except BrokenPipeError:  # the reader went away (`| head`): not an error of ours
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    # run the package's module, not this ``__main__`` copy: one module, one set of registered commands
    from hylear_sumo.cli.main import main as package_main

    sys.exit(package_main())
