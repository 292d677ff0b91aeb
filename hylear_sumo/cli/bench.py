"""``hylear-sumo bench``, ``table`` and ``replay``: batch runs, Table 1, drawn episodes.

Registered through :data:`hylear_sumo.cli.main.COMMAND_MODULES`. Bad input (unknown method or
split, unreadable store, a table over mixed scene sets) gets one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.cli import args as types
from hylear_sumo.cli.common import UsageError, add_log_options, batch_config, same_scene_sets, usage_error

DEFAULT_STORE = Path("results") / "cts.sqlite"


#: Most worker processes a batch starts (more than any one machine's cores; a Ray cluster counts its own).
MAX_WORKERS = 4096
#: The longest per-episode ``--timeout`` (a week; longer ones overflow the operating system's waits).
MAX_TIMEOUT_S = 7 * 24 * 3600.0


def register(sub, perf_sub, parser_class) -> None:
    # the parser is built for every command, so it imports nothing heavy (tests/test_cli_imports.py)
    DEFAULT_TIMEOUT_S, SPLITS = config.EPISODE_TIMEOUT_S, config.SPLITS

    b = sub.add_parser("bench", help="run methods over a split in parallel into the results store")
    b.add_argument(
        "--methods", required=True, help="comma-separated, each name[:key=value;key=value], e.g. constant,ttc:path=lane"
    )
    b.add_argument("--split", default="quick", choices=SPLITS, help="scene split (default: quick)")
    b.add_argument("--scenarios", help="only these scenarios, e.g. 01,03")
    b.add_argument("--max-scenes", type=types.positive_int, help="at most this many scenes per scenario, evenly spaced")
    b.add_argument(
        "--part",
        type=_part,
        help="only the stratified part I/N of the split: every N-th scene of each "
        "scenario's grid from the I-th (docs/results.md)",
    )
    b.add_argument(
        "--workers", type=types.integer(1, MAX_WORKERS), help="worker processes (default: CPU count; ray: cluster CPUs)"
    )
    b.add_argument("--seed", type=types.seed, default=0, help=f"episode seed, 0 to {config.SEED_MAX} (default 0)")
    b.add_argument(
        "--store",
        type=types.creatable_file,
        default=DEFAULT_STORE,
        help=f"SQLite results store (default {DEFAULT_STORE})",
    )
    b.add_argument("--traces", action="store_true", help="keep per-step traces (Parquet beside the store)")
    b.add_argument(
        "--timeout",
        type=types.number(0.0, MAX_TIMEOUT_S),
        default=DEFAULT_TIMEOUT_S,
        help=f"per-episode wall-clock limit in s, 0 = none (default {DEFAULT_TIMEOUT_S:g})",
    )
    b.add_argument("--retry-errors", action="store_true", help="run again the episodes stored as errors")
    b.add_argument("--executor", choices=("local", "ray"), default="local")
    b.add_argument("--address", help="Ray cluster address (default: $RAY_ADDRESS, else a local Ray)")
    b.add_argument("--no-progress", action="store_true", help="no progress bar or progress lines")
    add_log_options(b)
    b.set_defaults(func=cmd_bench)

    t = sub.add_parser("table", help="Table 1 (or the per-scenario table) from a results store or results files")
    _add_source(t)
    t.add_argument("--format", default="md", choices=("md", "csv", "latex", "json"))
    t.add_argument("--per-scenario", action="store_true", help="one row per method and scenario")
    t.add_argument(
        "--common",
        action="store_true",
        help="rows that ran on different scenes: only the scenes every row ran (said in the first line; "
        "without it such a table is refused)",
    )
    t.add_argument(
        "--by-training-range",
        action="store_true",
        help="crash, near-miss and goal of each row inside and outside the learners' training ranges",
    )
    t.set_defaults(func=cmd_table)

    e = sub.add_parser("export", help="write a store's episodes to a compact results file (Parquet) to commit")
    e.add_argument("--store", type=types.input_file, default=DEFAULT_STORE)
    e.add_argument(
        "--out", type=types.output_file, required=True, help="the results file, e.g. results/test/part-00-of-25.parquet"
    )
    e.add_argument("--split", choices=SPLITS, help="only the scenes of this split")
    e.add_argument("--part", type=_part, help="only the stratified part I/N of --split")
    e.add_argument("--methods", help="only these methods (labels or names, comma-separated)")
    e.set_defaults(func=cmd_export)

    c = sub.add_parser("claims", help="the paper's claims tested on paired scenes (McNemar on crashes, sign tests)")
    _add_source(c)
    c.add_argument(
        "--compare",
        action="append",
        default=[],
        metavar="A,B",
        help="also test 'A crashes less than B' (McNemar, all and per scenario); repeatable",
    )
    c.add_argument("--no-per-scenario", action="store_true", help="only the tests over all scenes")
    c.add_argument("--format", default="md", choices=("md", "csv", "json"))
    c.add_argument(
        "--common",
        action="store_true",
        help="rows that ran on different scenes: only the scenes every row ran (said on stderr first)",
    )
    c.set_defaults(func=cmd_claims)

    r = sub.add_parser("replay", help="draw a stored episode from above (gif animation or png strip)")
    r.add_argument("--store", type=types.input_file, default=DEFAULT_STORE)
    r.add_argument(
        "--episode", type=types.integer(1, types.STORE_INT_MAX), required=True, help="episode id in the store"
    )
    r.add_argument("--out", type=_replay_out, required=True, help="output file, .gif or .png")
    r.add_argument(
        "--frames",
        type=types.integer(1, MAX_FRAMES),
        default=6,
        help=f"frames in a .png strip (default 6, at most {MAX_FRAMES})",
    )
    r.add_argument(
        "--fps",
        type=types.integer(1, MAX_FPS),
        default=10,
        help=f"gif frames per second (default 10, every 2nd step; at most {MAX_FPS})",
    )
    r.add_argument("--resimulate", action="store_true", help="re-run the episode even when a trace is stored")
    add_log_options(r)
    r.set_defaults(func=cmd_replay)


#: ``replay``: at most this many frames in a strip, and a gif at most one frame per simulation step.
MAX_FRAMES = 100
MAX_FPS = round(1.0 / config.STEP_LENGTH)


def _replay_out(text: str) -> Path:
    path = types.output_file(text)
    if path.suffix.lower() not in (".gif", ".png"):
        raise argparse.ArgumentTypeError(f"must end in .gif or .png, got {path}")
    return path


def _part(text: str) -> tuple[int, int]:
    from hylear_sumo.scenarios.coverage import PartError, parse_part

    try:
        return parse_part(text)
    except PartError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _add_source(p) -> None:
    from hylear_sumo.scenarios.scenes import SPLITS

    p.add_argument(
        "--store", type=types.input_file, help=f"SQLite results store (default {DEFAULT_STORE} without --results)"
    )
    p.add_argument(
        "--results",
        nargs="+",
        metavar="PATH",
        help="results files instead of a store: files, folders or globs, e.g. results/test",
    )
    p.add_argument("--split", choices=(*SPLITS, "live"), help="only the scenes of this split (live: the live suite's)")
    p.add_argument("--methods", help="only these methods (labels or names, comma-separated)")


def _episodes(args):
    """The episodes that ``table`` and ``claims`` read: from ``--results`` or ``--store``."""
    from hylear_sumo.runner.result_files import check_parquet, results_files
    from hylear_sumo.runner.store import check_store

    if args.results and args.store:
        raise UsageError("give --store or --results, not both")
    # a missing file, or one that is no results file at all, is named before pandas is imported
    if args.results:
        check_parquet(results_files(args.results))
    else:
        check_store(args.store or DEFAULT_STORE, readonly=True)
    from hylear_sumo.reporting.table import load_episodes

    methods = [m.strip() for m in args.methods.split(",") if m.strip()] if args.methods else None
    return load_episodes(args.store or DEFAULT_STORE, args.split, methods, results=args.results)


def select_scenes(
    split: str, scenarios: str | None = None, max_scenes: int | None = None, part: tuple[int, int] | None = None
):
    """Scenes of ``split`` (optionally some scenarios, the stratified ``part`` (i, n), at most
    ``max_scenes`` evenly spaced per scenario)."""
    from hylear_sumo.scenarios.coverage import part_scenes
    from hylear_sumo.scenarios.scenes import split_scenes

    wanted = [s.strip() for s in scenarios.split(",") if s.strip()] if scenarios else None
    scenes = split_scenes(split, wanted)
    if part is not None:
        scenes = part_scenes(scenes, *part)
    if max_scenes is None:
        return scenes
    groups: dict[str, list] = {}
    for scene in scenes:
        groups.setdefault(scene.scenario, []).append(scene)
    chosen = []
    for group in groups.values():
        if len(group) <= max_scenes:
            chosen += group
        else:
            step = len(group) / max_scenes
            chosen += [group[int(i * step)] for i in range(max_scenes)]
    return chosen


def cmd_bench(args) -> int:
    from hylear_sumo.runner.methods import parse_methods
    from hylear_sumo.runner.store import check_store

    methods = parse_methods(args.methods)
    if args.address is not None and args.executor != "ray":
        raise UsageError("--address names a Ray cluster: it goes with --executor ray")
    scenes = select_scenes(args.split, args.scenarios, args.max_scenes, args.part)
    if not scenes:
        raise UsageError(f"no scenes in split {args.split} for scenarios {args.scenarios}")
    check_store(args.store)  # an existing file that is not our store: one line, before pandas
    from hylear_sumo.reporting.table import per_scenario, render  # the batch's libraries once the input is good
    from hylear_sumo.runner.batch import batch_frame, run_batch

    cfg = batch_config(args, methods, scenes, args.split)
    try:
        summary = run_batch(cfg, progress=not args.no_progress)
    except RuntimeError as exc:
        if "needs Ray" in str(exc):
            raise usage_error(exc) from None
        raise
    df = batch_frame(args.store, methods, scenes, args.seed)
    if not df.empty:
        print(render(df, "md", per_scenario_table=True) if same_scene_sets(df) else per_scenario(df).to_string())
    n_workers = summary.workers or 1
    rate = summary.episodes_per_s
    print(
        f"bench: {summary.planned} episodes ({len(methods)} methods x {len(scenes)} scenes), "
        f"{summary.skipped} already stored, {summary.done} run in {summary.wall_s:.1f} s "
        f"({rate:.1f} ep/s, {rate / n_workers:.1f} per worker on {n_workers}); crashes {summary.crashes}, "
        f"errors {summary.errors}; store {args.store}"
    )
    return 0


def cmd_table(args) -> int:
    """Table 1; its scope (and, with --common, what was kept) is the first line: of the output in md
    (and as a LaTeX comment in latex), of stderr in csv and json, whose output stays data."""
    df = _episodes(args)  # first: a missing input is named before the table's libraries load
    from hylear_sumo.reporting.table import common_note, common_scenes, render
    from hylear_sumo.scenarios.coverage import coverage
    from hylear_sumo.sim.live_config import live_scope

    head = []
    if args.common:
        df, left_out = common_scenes(df)
        if df.empty:
            raise UsageError("--common: no scene was run by every row")
        head.append(common_note(df, left_out))
    text = render(df, args.format, per_scenario_table=args.per_scenario, training_range_table=args.by_training_range)
    scope = live_scope(df["scene_key"]) if args.split in (None, "live") else None
    if scope is None and args.split != "live":
        scope = coverage(df["scene_key"], args.split).text()
    if scope is not None:
        head.insert(0, f"Scenes: {scope}")
    line = "; ".join(head)
    if line and args.format == "md":
        print(f"{line}\n")
    elif line and args.format == "latex":
        print(f"% {line}")
    elif line:
        print(f"table: {line}", file=sys.stderr)
    print(text)
    return 0


def cmd_export(args) -> int:
    from hylear_sumo.runner.store import check_store

    if args.part is not None and args.split is None:
        raise UsageError("--part needs --split")
    if args.out.suffix != ".parquet":
        raise UsageError(f"--out must end in .parquet, got {args.out}")
    keys, note = None, {}
    if args.split is not None:
        keys = [scene.key for scene in select_scenes(args.split, part=args.part)]
        note = {"split": args.split, "part": None if args.part is None else f"{args.part[0]}/{args.part[1]}"}
    methods = [m.strip() for m in args.methods.split(",") if m.strip()] if args.methods else None
    check_store(args.store, readonly=True)  # before pandas and pyarrow
    from hylear_sumo.runner.results import export_results

    n = export_results(args.store, args.out, keys, methods, note)
    print(f"export: {n} episodes from {args.store} -> {args.out} ({args.out.stat().st_size / 1024:.1f} KiB)")
    return 0


def cmd_claims(args) -> int:
    df = _episodes(args)  # first: a missing input is named before the claims' libraries load
    import pandas as pd

    from hylear_sumo.reporting.claims import compare_crashes, paper_claims, render_findings
    from hylear_sumo.reporting.table import common_note, common_scenes

    if args.common:
        df, left_out = common_scenes(df)
        if df.empty:
            raise UsageError("--common: no scene was run by every row")
        print(f"claims: {common_note(df, left_out)}", file=sys.stderr)
    per = not args.no_per_scenario
    findings = [paper_claims(df, per_scenario=per)]
    known = set(df["method_label"]) | set(df["method"])
    for pair in args.compare:
        a, sep, b = (t.strip() for t in pair.partition(","))
        if not sep or not a or not b:
            raise UsageError(f"--compare takes A,B (two method labels), got {pair!r}")
        missing = [m for m in (a, b) if m not in known]
        if missing:
            raise UsageError(f"--compare {pair}: no episodes of {', '.join(missing)}")
        found = compare_crashes(df, a, b, f"{a} crashes less than {b}", per)
        findings.append(pd.DataFrame([f.__dict__ for f in found]))
    print(render_findings(pd.concat(findings, ignore_index=True), args.format))
    return 0


def cmd_replay(args) -> int:
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.runner.store import check_store

    check_store(args.store, readonly=True, episode=args.episode)  # before matplotlib, pandas and SUMO
    from hylear_sumo.viz.replay import replay_episode

    with sumo_messages(args):
        info = replay_episode(
            args.store, args.episode, args.out, frames=args.frames, fps=args.fps, resimulate=args.resimulate
        )
    print(f"replay: episode {args.episode} ({info['source']}) -> {args.out}")
    if info.get("mismatch"):
        print(
            f"replay: warning: the re-simulated episode differs from the stored one: {info['mismatch']}",
            file=sys.stderr,
        )
    return 0


#: The methods of ``hylear-sumo demo``: the two reference agents and the POMDP planner.
DEMO_METHODS = "constant,ttc,is-despot-p"


def run_demo(
    per_scenario: int, workers: int = 2, log_file: Path | None = None, verbose: bool = False, methods: str | None = None
) -> int:
    """``hylear-sumo demo``: a few quick-split scenes per scenario for ``methods``, then Table 1."""
    from hylear_sumo.runner.methods import parse_methods

    methods = methods or DEMO_METHODS
    specs = parse_methods(methods)  # a bad method: one line, before the batch's libraries load
    from hylear_sumo.reporting.table import load_episodes, render
    from hylear_sumo.runner.batch import BatchConfig, run_batch
    from hylear_sumo.sim.logs import default_log_file

    scenes = select_scenes("quick", max_scenes=per_scenario)
    with tempfile.TemporaryDirectory(prefix="hylear-demo-") as tmp:
        store = Path(tmp) / "demo.sqlite"
        cfg = BatchConfig(
            methods=specs,
            scenes=scenes,
            store=store,
            workers=workers,
            split="quick",
            log_file=log_file or default_log_file(),
            verbose=verbose,
            command="hylear-sumo demo",
        )
        summary = run_batch(cfg, progress=sys.stderr.isatty())
        print(
            f"demo: {len(scenes)} scenes of the quick split ({per_scenario} per scenario), {methods}, "
            f"{summary.done} episodes in {summary.wall_s:.1f} s on {workers} workers"
        )
        print(render(load_episodes(store), "md"))
    print(f"full runs: hylear-sumo bench --methods {methods} --split test; then hylear-sumo table")
    return 0
