"""Learner commands: ``hylear-sumo train navsac-p | hylear | a2c-cadrl-p | hyleap`` and ``hylear-sumo perf
learner | hyleap | decision``."""

from __future__ import annotations

import json
import os
import signal
import sys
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
#: the algorithm of each trained method's checkpoints, for the parser's help: ``learning.policy.ALGORITHMS``,
#: written out so that building the parser imports nothing more (tests/test_cli_imports.py checks they agree);
#: each method trains on the path source its agent steers along by default (``agents.default_path``)
ALGORITHM = {"navsac-p": "navsac", "hylear": "navsac", "a2c-cadrl-p": "a2c", "hyleap": "hyleap"}
#: the config dataclass of each algorithm, by name (the parser names it without importing torch)
CONFIG_NAME = {"navsac": "NavSACConfig", "a2c": "A2CConfig", "hyleap": "HyLEAPConfig"}
#: Most env steps or updates a run may ask for, and most collector processes.
MAX_COUNT = 10**12
MAX_COLLECTORS = 64
#: the trained methods whose episodes collectors drive (they can run on a Ray cluster: --executor ray);
#: navsac-p's only with --collectors N >= 1 (by default its env runs in the learner's process)
COLLECTED = ("navsac-p", "hylear", "a2c-cadrl-p", "hyleap")
#: Exit code of a run that stopped because a collector failed (bad input is 2, a signal 128 + its number).
EXIT_COLLECTOR_FAILED = 1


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
            "--eval-per-scenario",
            type=integer(1, 552),
            default=12,
            help="validation scenes per scenario, stratified over the speed x trigger grid (default 12: 108 "
            "episodes, enough to tell checkpoints apart)",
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
        if method == "navsac-p":
            t.add_argument(
                "--collectors",
                type=integer(0, MAX_COLLECTORS),
                help="collector processes (or Ray actors) that drive the episodes, the learner training on what "
                "they send (default 0: the one env runs in the learner's process; a resumed run keeps its)",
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
                help=f"imitation loss weight toward IS-DESPOT's action ({config.HYLEAR_IMITATION_WEIGHT})",
            )
            t.add_argument("--brake-fraction", type=unit_number, help="least share of brake labels per batch")
            t.add_argument("--collectors", type=integer(1, MAX_COLLECTORS), default=1, help="collector processes")
            t.add_argument(
                "--scenes",
                choices=("train", "wide"),
                default="train",
                help="train: the train split (the paper's protocol, the Table 1 row; default); wide: generated "
                "scenes beyond its ranges, never a validation or test scene (a separate, labelled row)",
            )
        if method in COLLECTED:
            t.add_argument(
                "--executor",
                choices=("local", "ray"),
                default="local",
                help="where the collectors run: local processes (default) or Ray actors, one CPU each, on a Ray "
                "cluster (docs/cluster.md)",
            )
            t.add_argument("--address", help="Ray cluster address (default: $RAY_ADDRESS, else a local Ray)")
        add_log_options(t)
        t.set_defaults(func=cmd_train_learner, method=method)


def hylear_settings(args):
    """The HyLEAR settings of ``train hylear``'s options."""
    from dataclasses import replace

    from hylear_sumo.training.hylear_config import ORIGINAL_MIX, HyLEARConfig, MixSchedule

    mix = ORIGINAL_MIX if args.mix == "original" else MixSchedule()
    if args.anneal_steps is not None:
        mix = replace(mix, anneal_steps=args.anneal_steps)
    if args.floor is not None:
        mix = replace(mix, floor=args.floor)
    h = HyLEARConfig(mix=mix, collectors=args.collectors)
    if args.brake_fraction is not None:
        h = replace(h, brake_fraction=min(args.brake_fraction, 0.95))
    return h


def _options_as_pairs(args) -> list[str]:
    """The options of ``train`` that are hyperparameters (``--imitation`` of hylear, ``--collectors`` of
    a2c-cadrl-p and hyleap) as ``--set`` pairs; one given both ways is refused, not overridden."""
    from hylear_sumo.cli.common import UsageError

    given = {pair.partition("=")[0].strip() for pair in args.set}
    options = {"imitation_weight": ("--imitation", getattr(args, "imitation", None))}
    if args.method not in ("hylear", "navsac-p"):  # their --collectors is a run's setting, not NavSAC's
        options["collectors"] = ("--collectors", getattr(args, "collectors", None))
    pairs = []
    for key, (flag, value) in options.items():
        if value is None:
            continue
        if key in given:
            raise UsageError(f"{flag} and --set {key}=... say the same thing: give one of them")
        pairs.append(f"{key}={value}")
    if args.method == "hylear" and "imitation_weight" not in given and args.imitation is None:
        pairs.append(f"imitation_weight={config.HYLEAR_IMITATION_WEIGHT}")
    return pairs


def _hylear_settings(args):
    from hylear_sumo.cli.common import UsageError

    try:
        return hylear_settings(args)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


def register(sub, perf_sub, parser_class) -> None:
    from hylear_sumo.cli.common import add_log_options

    p = perf_sub.add_parser("learner", help="ms of one NavSAC update and of one greedy decision, side by side")
    p.add_argument("--json", action="store_true")
    p.add_argument("--repeats", type=integer(10, 100_000), default=200, help="timed updates (decisions x10)")
    p.add_argument("--checkpoint", type=input_file, help="time this policy's decisions (default: the shipped one)")
    p.add_argument(
        "--observations",
        action="store_true",
        help="compare the layered and the RGB observation: update, decision and drawing, side by side",
    )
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
        from hylear_sumo.learning.configs import A2CConfig

        return A2CConfig
    if algorithm == "hyleap":
        from hylear_sumo.learning.configs import HyLEAPConfig

        return HyLEAPConfig
    from hylear_sumo.learning.configs import NavSACConfig

    return NavSACConfig


def hyperparameters(pairs: list[str], cls=None):
    """A config of ``cls`` (default NavSACConfig) from ``KEY=VALUE`` texts, checked as the config checks
    every value (type and range, :mod:`hylear_sumo.learning.hyperparameters`); ``UsageError`` otherwise."""
    from hylear_sumo.cli.common import UsageError

    if cls is None:
        from hylear_sumo.learning.configs import NavSACConfig as cls
    try:
        return cls.parse_pairs(pairs)
    except ValueError as exc:
        raise UsageError(str(exc)) from None


class _Stop:
    """SIGTERM and SIGINT end a run as Ctrl-C does (a last checkpoint, then the exit code of the signal:
    143 or 130); even where the shell started the run in the background, which ignores SIGINT."""

    def __init__(self) -> None:
        self.signum: int | None = None
        self.previous = {s: signal.signal(s, self._raise) for s in (signal.SIGTERM, signal.SIGINT)}

    def _raise(self, signum, frame) -> None:
        if self.signum is None:
            self.signum = signum
        raise KeyboardInterrupt

    def restore(self) -> None:
        for s, handler in self.previous.items():
            signal.signal(s, handler)

    @property
    def exit_code(self) -> int:
        return 0 if self.signum is None else 128 + self.signum


def cmd_train_learner(args) -> int:
    from hylear_sumo.checkpoint import CheckpointError, read_meta
    from hylear_sumo.cli.common import UsageError, sumo_messages
    from hylear_sumo.training.hylear_config import HyLEARConfig

    cls = config_class(args.method)
    executor, address = getattr(args, "executor", "local"), getattr(args, "address", None)
    if address is not None and executor != "ray":
        raise UsageError("--address names a Ray cluster: it goes with --executor ray")
    out = args.out or Path("runs") / f"{args.method}-s{args.seed}"
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and not os.access(out, os.W_OK | os.X_OK):
        raise UsageError(f"--out {out}: the folder is not writable")
    if args.resume:
        if not (out / "last.pt").exists() and (out / "best.pt").exists():
            raise CheckpointError(
                f"{out}: nothing to resume: it holds best.pt (a policy to act with) but no last.pt (a run's state)"
            )
        meta = read_meta(out / "last.pt", ALGORITHM[args.method])  # CheckpointError: one line
        if "behaviour_rng" not in meta:  # every resumable checkpoint has it; best.pt has the policy only
            raise CheckpointError(f"{out / 'last.pt'}: holds a policy to act with (a best.pt), not a run to resume")
        try:
            cfg = cls.from_dict(meta["config"])
            int(meta["seed"])
            h = HyLEARConfig.from_dict(meta["extra_config"]["hylear"]) if args.method == "hylear" else None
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
        cfg = hyperparameters(args.set + _options_as_pairs(args), cls)
        h = _hylear_settings(args) if args.method == "hylear" else None
        seed = args.seed
        if (out / "last.pt").exists():
            raise UsageError(f"{out} already holds a run: pass --resume, or choose another --out")
    collectors = _navsac_collectors(args, out, meta if args.resume else None) if args.method == "navsac-p" else None
    if collectors == 0 and executor == "ray":
        raise UsageError("--executor ray runs navsac-p's collectors on Ray: give --collectors N (N >= 1) as well")
    owns_ray = _join_ray(args) if executor == "ray" else False  # before the run folder: a bad address leaves none
    if not args.resume:
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            _leave_ray(owns_ray)
            raise UsageError(f"--out {out}: cannot create it ({exc.strerror})") from None
    from hylear_sumo.agents import default_path
    from hylear_sumo.training.run import RunConfig  # numpy and the training's modules once the input is good

    run = RunConfig(
        method=args.method,
        path=default_path(args.method),
        hours=args.hours,
        max_env_steps=args.max_steps,
        seed=seed,
        eval_every_s=args.eval_every * 60.0,
        eval_per_scenario=args.eval_per_scenario,
        checkpoint_every_s=args.checkpoint_every * 60.0,
        split=(meta.get("run") or {}).get("split", "train") if args.resume else getattr(args, "scenes", "train"),
    )
    best = out / "best.pt"
    best_before = best.stat().st_mtime_ns if best.exists() else None
    from hylear_sumo.parallel import WorkerFailed

    pools = {"executor": executor, "address": address}  # the collectors' pool (the trainers that have them)
    stop = _Stop()
    try:
        with sumo_messages(args):
            if args.method == "hylear":
                from hylear_sumo.training.train_hylear import train_hylear

                result = train_hylear(out, run, cfg, h, resume=args.resume, progress=not args.no_progress, **pools)
            elif args.method == "a2c-cadrl-p":
                from hylear_sumo.training.train_a2c import train_a2c

                result = train_a2c(out, run, cfg, resume=args.resume, progress=not args.no_progress, **pools)
            elif args.method == "hyleap":
                from hylear_sumo.training.train_hyleap import train_hyleap

                result = train_hyleap(out, run, cfg, resume=args.resume, progress=not args.no_progress, **pools)
            else:
                from hylear_sumo.training.train_navsac import train_navsac

                pools = {**pools, "collectors": collectors}
                result = train_navsac(out, run, cfg, resume=args.resume, progress=not args.no_progress, **pools)
    except WorkerFailed as exc:  # one line, as a worker's failure always is: the run stops at its last checkpoint
        text = " ".join(str(exc).split())
        if "collector failed" not in text:
            text = f"a collector failed: {text}"
        last = out / "last.pt"
        then = f"; --resume goes on from {last}" if last.exists() else "; no checkpoint was written yet"
        print(f"hylear-sumo: error: train {args.method}: {text}{then}", file=sys.stderr)
        return EXIT_COLLECTOR_FAILED
    finally:
        stop.restore()
        _leave_ray(owns_ray)
    v = result["validation"] or {}
    r = result
    print(
        f"{args.method}: {r['stopped']} after {r['training_time_s'] / 3600:.2f} h, {r['env_steps']:,} env steps, "
        f"{r['updates']:,} updates, {r['episodes']:,} episodes"
    )
    if v:
        rates = f"goal {v['goal_pct']:.1f} %  crash {v['crash_pct']:.1f} %  near-miss {v['near_miss_pct']:.1f} %"
        print(f"  last validation ({v['episodes']} episodes): {rates}  SI {v['si']}/{v['scenarios']}")
    print(f"  checkpoint to resume from: {out / 'last.pt'}")
    if best.exists():
        new = best_before is None or best.stat().st_mtime_ns != best_before
        print(
            f"  best policy{'' if new else ' (of an earlier session, not improved on)'}: {best}  "
            f"(bench --methods {args.method}:checkpoint={best})"
        )
    else:
        print("  no best policy yet: no validation ran (the next one writes best.pt)")
    if stop.signum is not None:
        print(f"hylear-sumo: {'terminated' if stop.signum == signal.SIGTERM else 'interrupted'}", file=sys.stderr)
    return stop.exit_code


def _navsac_collectors(args, out: Path, meta: dict | None) -> int:
    """navsac-p's collectors: ``--collectors`` (default 0) for a new run; a resumed run's own count (kept
    in its checkpoint's ``extra_config``), which ``--collectors`` may repeat but not change."""
    from hylear_sumo.checkpoint import CheckpointError
    from hylear_sumo.cli.common import UsageError

    if meta is None:
        return args.collectors or 0
    kept = (meta.get("extra_config") or {}).get("collectors", 0)
    if isinstance(kept, bool) or not isinstance(kept, int) or not 0 <= kept <= MAX_COLLECTORS:
        raise CheckpointError(f"{out / 'last.pt'}: its collector count {kept!r} is not one a run can have")
    if args.collectors is not None and args.collectors != kept:
        raise UsageError(
            f"--collectors {args.collectors}: the run being resumed has {kept} (a resumed run keeps its collectors)"
        )
    return kept


def _join_ray(args) -> bool:
    """Join the Ray cluster of ``--address`` before the run starts (:class:`ExecutorError`, one line, if it
    cannot be reached or Ray is missing); whether this process started Ray (then it leaves at the end)."""
    from hylear_sumo.cli.common import log_file
    from hylear_sumo.parallel.ray_pool import connect_ray, import_ray

    import_ray("--executor ray")  # "needs Ray: pip install ..." naming the option
    return connect_ray(args.address, log_file=None if args.verbose else str(log_file(args)))


def _leave_ray(joined: bool) -> None:
    if joined:
        from hylear_sumo.parallel.ray_pool import disconnect_ray

        disconnect_ray()


def cmd_perf_decision(args) -> int:
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.runner.methods import parse_methods

    parse_methods(args.methods)  # a bad method: one line, before SUMO, the planners and torch load
    from hylear_sumo.perf.decision import format_decisions, measure_decisions

    with sumo_messages(args):
        result = measure_decisions(args.methods, rounds=args.rounds)
    print(json.dumps(result) if args.json else format_decisions(result))
    return 0


def cmd_perf_hyleap(args) -> int:
    from hylear_sumo.checkpoint import read_meta
    from hylear_sumo.cli.common import sumo_messages
    from hylear_sumo.learning.policy import load_policy

    read_meta(args.checkpoint, "hyleap")  # CheckpointError (one line) at once: no torch for the metadata
    load_policy(args.checkpoint, "hyleap")  # and weights that do not load, before any episode runs
    from hylear_sumo.perf.hyleap import format_hyleap, measure_hyleap

    with sumo_messages(args):
        result = measure_hyleap(str(args.checkpoint))
    print(json.dumps(result) if args.json else format_hyleap(result))
    return 0


def cmd_perf_learner(args) -> int:
    from hylear_sumo.checkpoint import read_meta

    if args.checkpoint is not None:
        read_meta(args.checkpoint, "navsac")  # CheckpointError (one line) before torch loads
    from hylear_sumo.perf.learner import compare_observations, format_learner, format_observations, measure_learner

    if args.observations:
        from hylear_sumo.cli.common import sumo_messages

        with sumo_messages(args):
            result = compare_observations(repeats=args.repeats)
        print(json.dumps(result) if args.json else format_observations(result))
        return 0
    result = measure_learner(repeats=args.repeats, checkpoint=args.checkpoint)
    print(json.dumps(result) if args.json else format_learner(result))
    return 0
