"""Learner commands: ``hylear-sumo train navsac-p | hylear | a2c-cadrl-p | hyleap`` and ``hylear-sumo perf
learner | hyleap | decision``."""

from __future__ import annotations

import json
import math
import os
import signal
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.cli.args import input_file, integer, positive_number, seed, unit_number

#: method -> one-line description, for ``train``
TRAINABLE = {
    "navsac-p": "NavSAC by its own exploration on the single hybrid A* path (train split, all scenarios)",
    "hylear": "NavSAC by interposed learning from IS-DESPOT on the hybrid planner's path (collector + learner)",
    "a2c-cadrl-p": "A2C with an LSTM on the image and CADRL pedestrian features, on the single hybrid A* path "
    "(each collector process drives its own episode, one update per 16-decision segment of each)",
    "hyleap": "HyLEAP: IS-DESPOT's learned upper bound and rollout policy, from the planner's own episodes in rounds "
    "of collect -> train (single hybrid A* path)",
}
#: the path source each trained method steers along
TRAIN_PATH = {"navsac-p": "astar", "hylear": "hybrid", "a2c-cadrl-p": "astar", "hyleap": "astar"}
#: the algorithm of each trained method's checkpoints
ALGORITHM = {"navsac-p": "navsac", "hylear": "navsac", "a2c-cadrl-p": "a2c", "hyleap": "hyleap"}
#: Most env steps or updates a run may ask for, and most collector processes.
#: the config dataclass of each algorithm, by name (the parser names it without importing torch)
CONFIG_NAME = {"navsac": "NavSACConfig", "a2c": "A2CConfig", "hyleap": "HyLEAPConfig"}
MAX_COUNT = 10**12
MAX_COLLECTORS = 64


def register_train(tr_sub, parser_class) -> None:
    from hylear_sumo.cli.common import add_log_options

    for method, help_text in TRAINABLE.items():
        t = tr_sub.add_parser(method, help=help_text)
        t.add_argument(
            "--hours",
            type=positive_number,
            default=1.0,
            help="wall-clock budget in hours, over all resumes (default 1)",
        )
        t.add_argument("--seed", type=seed, default=0)
        t.add_argument("--out", type=Path, help=f"run folder (default runs/{method}-s<seed>)")
        t.add_argument("--resume", action="store_true", help="continue the run in --out from its last checkpoint")
        t.add_argument("--max-steps", type=integer(1, MAX_COUNT), help="also stop after this many env steps")
        t.add_argument("--eval-every", type=positive_number, default=10.0, help="minutes between validations")
        t.add_argument(
            "--eval-per-scenario", type=integer(1, 552), default=6, help="validation scenes per scenario (default 6)"
        )
        t.add_argument("--checkpoint-every", type=positive_number, default=3.0, help="minutes between checkpoints")
        t.add_argument(
            "--set",
            action="append",
            default=[],
            metavar="KEY=VALUE",
            help=f"a hyperparameter of {CONFIG_NAME[ALGORITHM[method]]}, e.g. --set gamma=0.99 (see docs/learning.md)",
        )
        t.add_argument("--no-progress", action="store_true", help="no progress bar")
        if method in ("a2c-cadrl-p", "hyleap"):
            t.add_argument(
                "--collectors",
                type=integer(1, MAX_COLLECTORS),
                help="processes that drive the episodes (default 2; a resumed run keeps its)",
            )
        if method == "hylear":
            t.add_argument(
                "--mix",
                choices=("annealed", "original"),
                default="annealed",
                help="annealed: the planner's share falls from 1 to a floor (default); original: "
                "0.8/0.1/0.1 around the planner's action for the whole run",
            )
            t.add_argument("--anneal-steps", type=integer(1, MAX_COUNT), help="simulation steps of the anneal")
            t.add_argument("--floor", type=unit_number, help="the planner's share after the anneal")
            t.add_argument(
                "--imitation",
                type=unit_number,
                default=config.HYLEAR_IMITATION_WEIGHT,
                help="imitation loss weight toward IS-DESPOT's action (%(default)s)",
            )
            t.add_argument("--brake-fraction", type=unit_number, help="least share of brake labels per batch")
            t.add_argument("--collectors", type=integer(1, MAX_COLLECTORS), default=1, help="collector processes")
        add_log_options(t)
        t.set_defaults(func=cmd_train_learner, method=method)


def hylear_settings(args):
    """The HyLEAR settings of ``train hylear``'s options."""
    from dataclasses import replace

    from hylear_sumo.training.train_hylear import ORIGINAL_MIX, HyLEARConfig, MixSchedule

    mix = ORIGINAL_MIX if args.mix == "original" else MixSchedule()
    if args.anneal_steps is not None:
        mix = replace(mix, anneal_steps=args.anneal_steps)
    if args.floor is not None:
        mix = replace(mix, floor=args.floor)
    h = HyLEARConfig(mix=mix, collectors=args.collectors)
    if args.brake_fraction is not None:
        h = replace(h, brake_fraction=min(args.brake_fraction, 0.95))
    return h


def register(sub, perf_sub, parser_class) -> None:
    from hylear_sumo.cli.common import add_log_options

    p = perf_sub.add_parser("learner", help="ms of one NavSAC update and of one greedy decision, side by side")
    p.add_argument("--json", action="store_true")
    p.add_argument("--repeats", type=integer(10, 100_000), default=200, help="timed updates (decisions x10)")
    p.add_argument("--checkpoint", type=input_file, help="time this policy's decisions (default: the shipped one)")
    add_log_options(p)
    p.set_defaults(func=cmd_perf_learner)
    h = perf_sub.add_parser("hyleap", help="µs per new node of HyLEAP's learned bounds beside IS-DESPOT's defaults")
    h.add_argument("--checkpoint", type=input_file, required=True, help="HyLEAP weights (best.pt of train hyleap)")
    h.add_argument("--json", action="store_true")
    add_log_options(h)
    h.set_defaults(func=cmd_perf_hyleap)
    d = perf_sub.add_parser("decision", help="per-step decision time of methods side by side (same scenes, one core)")
    d.add_argument("--methods", default="ttc,is-despot-p,navsac-p", help="as for bench (default %(default)s)")
    d.add_argument("--rounds", type=integer(1, 100), default=1, help="passes over the scenes")
    d.add_argument("--json", action="store_true")
    add_log_options(d)
    d.set_defaults(func=cmd_perf_decision)


def config_class(method: str):
    """The config dataclass of a trained method's algorithm."""
    algorithm = ALGORITHM[method]
    if algorithm == "a2c":
        from hylear_sumo.learning.a2c import A2CConfig

        return A2CConfig
    if algorithm == "hyleap":
        from hylear_sumo.learning.hyleap import HyLEAPConfig

        return HyLEAPConfig
    from hylear_sumo.learning.navsac import NavSACConfig

    return NavSACConfig


def hyperparameters(pairs: list[str], cls=None):
    """A config of ``cls`` (default NavSACConfig) from ``KEY=VALUE`` texts (values as JSON where they parse)."""
    from dataclasses import fields

    from hylear_sumo.cli.common import UsageError

    if cls is None:
        from hylear_sumo.learning.navsac import NavSACConfig as cls
    known = {f.name: f for f in fields(cls)}
    values = {}
    for pair in pairs:
        key, eq, text = pair.partition("=")
        key = key.strip()
        if not eq or key not in known:
            raise UsageError(f"--set {pair!r}: write KEY=VALUE with KEY one of {', '.join(known)}")
        try:
            value = json.loads(text)
        except ValueError:
            raise UsageError(f"--set {pair!r}: {text!r} is not a number, list or true/false") from None
        values[key] = _typed(pair, value, known[key].default)
    try:
        return cls(**values)
    except (TypeError, ValueError) as exc:
        raise UsageError(str(exc)) from None


def _typed(pair: str, value, default):
    """``value`` of ``--set`` as the type of the hyperparameter's default: a whole number for an int, a
    finite number for a float, a list of finite numbers for a tuple (``UsageError`` otherwise)."""
    from hylear_sumo.cli.common import UsageError

    def finite(v) -> bool:
        return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)

    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, int):
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif isinstance(default, float):
        ok = finite(value)
    elif isinstance(default, tuple):
        ok = isinstance(value, list) and all(finite(v) for v in value)
        value = tuple(value) if ok else value
    else:
        ok = True
    if not ok:
        kind = {
            bool: "true or false",
            int: "a whole number",
            float: "a finite number",
            tuple: "a list of finite numbers",
        }.get(type(default), type(default).__name__)
        raise UsageError(f"--set {pair!r}: must be {kind}")
    return float(value) if isinstance(default, float) else value


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def cmd_train_learner(args) -> int:
    from hylear_sumo.checkpoint import CheckpointError, read_meta
    from hylear_sumo.cli.common import UsageError, sumo_messages
    from hylear_sumo.training.run import RunConfig
    from hylear_sumo.training.train_hylear import HyLEARConfig
    from hylear_sumo.training.train_navsac import train_navsac

    cls = config_class(args.method)
    out = args.out or Path("runs") / f"{args.method}-s{args.seed}"
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and not os.access(out, os.W_OK | os.X_OK):
        raise UsageError(f"--out {out}: the folder is not writable")
    if args.resume:
        meta = read_meta(out / "last.pt", ALGORITHM[args.method])  # CheckpointError: one line
        try:
            cfg = cls.from_dict(meta["config"])
            int(meta["seed"])
            if args.method == "hylear":
                HyLEARConfig.from_dict(meta["extra_config"]["hylear"])
        except (KeyError, TypeError, ValueError) as exc:
            raise CheckpointError(
                f"{out / 'last.pt'}: its metadata does not describe a {args.method} run ({exc})"
            ) from None
        asked = hyperparameters(args.set, cls).to_dict() if args.set else {}
        given = {pair.partition("=")[0].strip() for pair in args.set}
        changed = sorted(k for k in given if asked[k] != cfg.to_dict()[k])
        if changed:
            raise UsageError(f"--set cannot change the hyperparameters of a run being resumed ({', '.join(changed)})")
        seed = int(meta["seed"])
        if seed != args.seed and args.seed != 0:
            raise UsageError(f"--seed {args.seed}: the run in {out} was started with seed {seed}")
    else:
        extra = [f"imitation_weight={args.imitation}"] if args.method == "hylear" else []
        if getattr(args, "collectors", None) is not None and args.method != "hylear":
            extra.append(f"collectors={args.collectors}")
        cfg = hyperparameters(args.set + extra, cls)
        seed = args.seed
        if (out / "last.pt").exists():
            raise UsageError(f"{out} already holds a run: pass --resume, or choose another --out")
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise UsageError(f"--out {out}: cannot create it ({exc.strerror})") from None
    run = RunConfig(
        method=args.method,
        path=TRAIN_PATH[args.method],
        hours=args.hours,
        max_env_steps=args.max_steps,
        seed=seed,
        eval_every_s=args.eval_every * 60.0,
        eval_per_scenario=args.eval_per_scenario,
        checkpoint_every_s=args.checkpoint_every * 60.0,
    )
    # SIGTERM, and SIGINT even where the shell started the run in the background (which ignores SIGINT),
    # end the run as Ctrl-C does: a last checkpoint, then exit
    signal.signal(signal.SIGTERM, _interrupt)
    signal.signal(signal.SIGINT, _interrupt)
    with sumo_messages(args):
        if args.method == "hylear":
            from hylear_sumo.training.train_hylear import train_hylear

            h = HyLEARConfig.from_dict(meta["extra_config"]["hylear"]) if args.resume else hylear_settings(args)
            result = train_hylear(out, run, cfg, h, resume=args.resume, progress=not args.no_progress)
        elif args.method == "a2c-cadrl-p":
            from hylear_sumo.training.train_a2c import train_a2c

            result = train_a2c(out, run, cfg, resume=args.resume, progress=not args.no_progress)
        elif args.method == "hyleap":
            from hylear_sumo.training.train_hyleap import train_hyleap

            result = train_hyleap(out, run, cfg, resume=args.resume, progress=not args.no_progress)
        else:
            result = train_navsac(out, run, cfg, resume=args.resume, progress=not args.no_progress)
    v = result["validation"] or {}
    r = result
    print(
        f"{args.method}: {r['stopped']} after {r['training_time_s'] / 3600:.2f} h, {r['env_steps']:,} env steps, "
        f"{r['updates']:,} updates, {r['episodes']:,} episodes"
    )
    if v:
        rates = f"goal {v['goal_pct']:.1f} %  crash {v['crash_pct']:.1f} %  near-miss {v['near_miss_pct']:.1f} %"
        print(f"  last validation ({v['episodes']} episodes): {rates}  SI {v['si']}/{v['scenarios']}")
    print(f"  best policy: {out / 'best.pt'}  (bench --methods {args.method}:checkpoint={out / 'best.pt'})")
    return 0


def cmd_perf_decision(args) -> int:
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.perf.decision import format_decisions, measure_decisions

    with sumo_messages(args):
        result = measure_decisions(args.methods, rounds=args.rounds)
    print(json.dumps(result) if args.json else format_decisions(result))
    return 0


def cmd_perf_hyleap(args) -> int:
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.learning.policy import load_policy
    from hylear_sumo.perf.hyleap import format_hyleap, measure_hyleap

    load_policy(args.checkpoint, "hyleap")  # CheckpointError (one line) before any episode runs
    with sumo_messages(args):
        result = measure_hyleap(str(args.checkpoint))
    print(json.dumps(result) if args.json else format_hyleap(result))
    return 0


def cmd_perf_learner(args) -> int:
    from hylear_sumo.perf.learner import format_learner, measure_learner

    result = measure_learner(repeats=args.repeats, checkpoint=args.checkpoint)
    print(json.dumps(result) if args.json else format_learner(result))
    return 0
