"""``hylear-sumo perf despot [--json]``: the IS-DESPOT planner's decision time (issue 5)."""

from __future__ import annotations

import json

from hylear_sumo.cli.args import integer


def register(sub, perf_sub, parser_class) -> None:
    from hylear_sumo.cli.common import add_log_options

    p = perf_sub.add_parser("despot", help="IS-DESPOT decision time on recorded states, with and without IS")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--states", type=integer(1, 10_000), default=150, help="recorded states per scene (every second step)"
    )
    p.add_argument(
        "--option", action="append", default=[], metavar="KEY=VALUE", help="planner option, e.g. K=100 (repeatable)"
    )
    add_log_options(p)
    p.set_defaults(func=cmd_perf_despot)


def cmd_perf_despot(args) -> int:
    from hylear_sumo.agents import check_options
    from hylear_sumo.cli.common import UsageError, sumo_messages

    options = {}
    for text in args.option:
        key, sep, value = text.partition("=")
        if not sep or not key.strip():
            raise UsageError(f"--option wants KEY=VALUE, got {text!r}")
        if key.strip() in options:
            raise UsageError(f"--option {key.strip()} given twice")
        options[key.strip()] = value.strip()
    if "path" in options:
        raise UsageError("--option path: perf despot times the speed planner on the lane path only")
    check_options("is-despot-p", options)  # AgentError: one line, before any state is recorded
    from hylear_sumo.perf.despot import format_despot, measure_despot, record_states  # SUMO, the planner

    with sumo_messages(args):
        states = record_states(max_per_scene=args.states)
        result = measure_despot(states, **options)
    print(json.dumps(result) if args.json else format_despot(result))
    return 0
