"""Planner commands: ``hylear-sumo train predictor`` and ``hylear-sumo perf planner``."""

from __future__ import annotations

import argparse
import json

from hylear_sumo.cli.args import integer, number, output_file, positive_number, seed


def register_train(tr_sub, parser_class) -> None:
    p = tr_sub.add_parser("predictor", help="train M2P3 on train-split pedestrian tracks (CPU)")
    p.add_argument("--tracks", type=integer(2, 100_000), default=400, help="train-split tracks to generate")
    p.add_argument("--epochs", type=integer(1, 100_000), default=40)
    p.add_argument("--lr", type=number(0.0, 1.0, lo_open=True), default=1e-4, help="learning rate, in (0, 1]")
    p.add_argument("--hidden", type=integer(8, 4096), default=256)
    p.add_argument("--seed", type=seed, default=0)
    p.add_argument("--max-seconds", type=positive_number, help="stop after this many seconds (resumable)")
    p.add_argument(
        "--out",
        type=output_file,
        help="weights file to write (and resume from its .ckpt beside it); "
        "without it, the packaged weights, which --force must confirm",
    )
    p.add_argument("--force", action="store_true", help="allow replacing the packaged weights")
    p.add_argument("--report", type=output_file, help="write the ADE/FDE evaluation as JSON here")
    p.add_argument("--val-tracks", type=integer(1, 100_000), default=150)
    p.set_defaults(func=cmd_train_predictor)


def _scenario_ids(text: str) -> tuple[str, ...]:
    from hylear_sumo.scenarios.catalogue import ScenarioError, get_scenario

    ids = tuple(s.strip() for s in text.split(",") if s.strip())
    if not ids:
        raise argparse.ArgumentTypeError("name at least one scenario, e.g. 01,03")
    try:
        return tuple(get_scenario(s).id for s in ids)
    except ScenarioError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def register(sub, perf_sub, parser_class) -> None:
    pp = perf_sub.add_parser("planner", help="time the hybrid planner on recorded scenario states")
    pp.add_argument("--json", action="store_true")
    pp.add_argument("--scenarios", type=_scenario_ids, default=("01", "03", "11", "12"))
    pp.add_argument("--every", type=integer(1, 500), default=5, help="record every n-th step of each episode")
    pp.add_argument("--predictor", default="kalman", choices=("kalman", "m2p3"))
    from hylear_sumo.cli.common import add_log_options

    add_log_options(pp)
    pp.set_defaults(func=cmd_perf_planner)


def cmd_train_predictor(args) -> int:
    from hylear_sumo import config
    from hylear_sumo.cli.common import UsageError

    packaged = config.M2P3_WEIGHTS
    out = args.out or packaged
    if out.resolve() == packaged.resolve() and not args.force:
        raise UsageError(
            f"train predictor would replace the packaged weights {packaged}: write elsewhere "
            "with --out PATH, or pass --force to replace them"
        )
    if args.report is not None and args.report.resolve() == out.resolve():
        raise UsageError("--report and --out name the same file")
    from hylear_sumo.planning import m2p3  # numpy, scipy and torch once the input is known good

    m2p3.check_resume(out)  # a .ckpt beside --out that is not ours: one line before the dataset is built
    res = m2p3.train(
        out,
        n_tracks=args.tracks,
        epochs=args.epochs,
        lr=args.lr,
        seed=args.seed,
        max_seconds=args.max_seconds,
        hidden=args.hidden,
        log=lambda m: print(m, flush=True),
    )
    loss = f"loss {res.losses[0]:.4f} -> {res.losses[-1]:.4f}"
    print(f"wrote {res.weights} after {res.epochs} epochs in {res.seconds:.0f} s; {loss}")
    metrics = m2p3.evaluate(m2p3.load(out), n_tracks=args.val_tracks)
    print(json.dumps(metrics, indent=2))
    if args.report:
        run = {
            "epochs": res.epochs,
            "seconds": res.seconds,
            "losses": res.losses,
            "tracks": args.tracks,
            "lr": args.lr,
            "hidden": args.hidden,
        }
        m2p3.write_report(metrics, run, args.report)
    return 0


def cmd_perf_planner(args) -> int:
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.perf.planner import format_planner, measure_planner

    with sumo_messages(args):
        result = measure_planner(args.scenarios, every=args.every, predictor=args.predictor)
    print(json.dumps(result) if args.json else format_planner(result))
    return 0
