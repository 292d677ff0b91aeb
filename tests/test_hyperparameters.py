"""Every trainer's hyperparameters: one type and one finite range per field, checked by the config itself
(so the CLI, a resumed checkpoint and the collectors see the same verdict), and ``train`` refusing a bad
``--set`` up front for every trainer alike: exit code 2, one line, nothing written, no work started.
``train`` ends on SIGTERM / Ctrl-C with 143 / 130 after its last checkpoint, naming only what it wrote."""

from __future__ import annotations

import json
import math
import re
import signal
import subprocess
import sys
import time
from dataclasses import fields
from pathlib import Path

import pytest
from training_helpers import children, group_gone, small_training_args, wait_for_checkpoint_with_updates

from hylear_sumo.cli.main import main
from hylear_sumo.learning.a2c import A2CConfig
from hylear_sumo.learning.hyleap import HyLEAPConfig
from hylear_sumo.learning.hyperparameters import HyperparameterError, Hyperparameters, Range
from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.training.train_hylear import HyLEARConfig, MixSchedule

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]
DOCS = Path(__file__).resolve().parents[1] / "docs" / "learning.md"
CONFIGS = (NavSACConfig, A2CConfig, HyLEAPConfig, HyLEARConfig, MixSchedule)
TRAINERS = ("navsac-p", "hylear", "a2c-cadrl-p", "hyleap")


@pytest.mark.parametrize("cls", CONFIGS, ids=lambda c: c.__name__)
def test_every_hyperparameter_has_a_type_and_a_finite_range(cls):
    for f in fields(cls):
        default = f.default
        if isinstance(default, bool):
            continue
        if isinstance(default, str):
            assert default in cls.CHOICES[f.name], f.name
        elif isinstance(default, (int, float, tuple)):
            r = cls.RANGES[f.name]
            assert math.isfinite(r.lo) and math.isfinite(r.hi) and r.lo < r.hi, f.name
            assert all(v in r for v in default) if isinstance(default, tuple) else default in r, f.name
        else:
            assert f.name in ("mix", "despot_options"), f"{cls.__name__}.{f.name}: a field with no check"
    assert set(cls.RANGES) <= {f.name for f in fields(cls)}


def _beyond(r: Range, whole: bool) -> list:
    """Values just outside ``r`` at both ends (and the open ends themselves)."""
    step = 1 if whole else max(1e-9, 1e-6 * (r.hi - r.lo))
    out = [r.lo - step, r.hi + step]
    out += [r.lo] if r.lo_open else []
    out += [r.hi] if r.hi_open else []
    return [int(v) if whole else v for v in out]


def _cases() -> list:
    cases = []
    for cls in CONFIGS:
        for f in fields(cls):
            if f.name in cls.RANGES:
                whole = isinstance(f.default, int) and not isinstance(f.default, bool)
                for v in _beyond(cls.RANGES[f.name], whole):
                    if isinstance(f.default, tuple):
                        v = (v,) + tuple(f.default[1:])
                    cases.append((cls, f.name, v))
    return cases


@pytest.mark.parametrize(("cls", "name", "value"), _cases(), ids=lambda x: getattr(x, "__name__", str(x)))
def test_a_value_out_of_range_is_refused_by_the_config_and_its_json(cls, name, value):
    with pytest.raises(HyperparameterError, match=name):
        cls(**{name: value})
    with pytest.raises(HyperparameterError, match=name):
        cls.from_dict({**cls().to_dict(), name: list(value) if isinstance(value, tuple) else value})


def test_types_are_the_defaults_and_numbers_are_taken_as_floats():
    assert NavSACConfig(tau=1).tau == 1.0 and isinstance(NavSACConfig(tau=1).tau, float)
    assert A2CConfig.from_dict(A2CConfig().to_dict()) == A2CConfig()
    for bad in ({"batch_size": 2.5}, {"batch_size": True}, {"gamma": "0.9"}, {"gamma": float("nan")}):
        with pytest.raises(HyperparameterError):
            NavSACConfig(**bad)
    with pytest.raises(HyperparameterError, match="profiles"):
        HyLEAPConfig(profiles=1)
    with pytest.raises(HyperparameterError, match="rollout_leaf"):
        HyLEAPConfig(rollout_leaf="nope")
    with pytest.raises(HyperparameterError, match="option K"):
        HyLEARConfig(despot_options={"K": 0})
    assert issubclass(HyperparameterError, ValueError) and issubclass(HyLEAPConfig, Hyperparameters)


def test_every_set_example_of_the_docs_is_taken_by_its_trainer():
    # one command's --set pairs together (a command continued over lines with a backslash is one line):
    # some values are only valid beside the others (the RGB image's size and its ego row)
    text = re.sub(r"\\\n\s*", " ", DOCS.read_text())
    commands = [re.findall(r"--set ([a-z_]+)=([^\s`]+)", line) for line in text.splitlines()]
    commands = [pairs for pairs in commands if pairs]
    assert ("rollout_leaf", "value") in [pair for pairs in commands for pair in pairs]
    for pairs in commands:
        for key, _ in pairs:
            assert any(key in {f.name for f in fields(c)} for c in (NavSACConfig, A2CConfig, HyLEAPConfig)), key
        for cls in (NavSACConfig, A2CConfig, HyLEAPConfig):
            names = {f.name for f in fields(cls)}
            mine = [f"{k}={v}" for k, v in pairs if k in names]
            if mine:
                parsed = cls.parse_pairs(mine).to_dict()
                assert all(parsed[k] is not None for k, _ in pairs if k in names)


# --- the command line ---------------------------------------------------------------------------------
@pytest.fixture
def no_training(monkeypatch):
    """A case that gets as far as a trainer or SUMO fails; ``calls`` holds what a trainer got."""
    from hylear_sumo.sim import session
    from hylear_sumo.training import train_a2c, train_hyleap, train_hylear, train_navsac

    calls = []

    def refuse(*args, **kwargs):
        raise AssertionError("work started for a bad input")

    def record(out, run, cfg, *rest, **kwargs):
        calls.append(cfg)
        counts = dict.fromkeys(("env_steps", "updates", "episodes"), 0)
        return {"validation": None, "stopped": "test", "training_time_s": 0.0, **counts}

    monkeypatch.setattr(session.libsumo, "start", refuse)
    for module, name in ((train_navsac, "train_navsac"), (train_hylear, "train_hylear"), (train_a2c, "train_a2c")):
        monkeypatch.setattr(module, name, record)
    monkeypatch.setattr(train_hyleap, "train_hyleap", record)
    return calls


#: (--set pair, the trainers that must refuse it, a text of the error line); "all" is every trainer
BAD_SETS = [
    # the observation image: the same range for every learner (one trainer refused it, the others' collectors died)
    ("image_resolution=0", "all", "image_resolution"),
    ("image_resolution=-0.8", "all", "image_resolution"),
    ("image_ego_row=60", "all", "image_ego_row"),
    ("observation=depth", "all", "observation"),
    ("image_ego_row=-1", "all", "image_ego_row"),
    ("image_height=20", "all", "image_height"),
    ("image_height=100000", "all", "image_height"),
    ("image_width=1.5", "all", "whole number"),
    ("image_ped_radius=-1", "all", "image_ped_radius"),
    # shared names, shared verdicts
    ("gamma=1", "all", "gamma"),
    ("gamma=NaN", "all", "finite"),
    ("gamma=Infinity", "all", "finite"),
    ("learning_rate=0", "all", "learning_rate"),
    ("features=1000000000", "all", "features"),
    ("features=true", "all", "whole number"),
    ("threads=0", "all", "threads"),
    ("threads=100000", "all", "threads"),
    ("grad_clip=0", "all", "grad_clip"),
    ("wheels=4", "all", "KEY one of"),
    ("gamma", "all", "KEY=VALUE"),
    ("gamma=abc", "all", "not a number"),
    # NavSAC (navsac-p, hylear): sizes that allocated without limit, relations between fields
    ("buffer_size=10000000000", "navsac-p hylear", "buffer_size"),
    ("batch_size=100000000", "navsac-p hylear", "batch_size"),
    ("buffer_size=10", "navsac-p hylear", "buffer_size"),
    ("warmup_probabilities=[1,0]", "navsac-p hylear", "warmup_probabilities"),
    ("warmup_probabilities=[0.5,0.5,0.5]", "navsac-p hylear", "warmup_probabilities"),
    ("updates_per_decision=1e9", "navsac-p hylear", "updates_per_decision"),
    ("decision_period=0", "navsac-p hylear a2c-cadrl-p", "decision_period"),
    ("decision_period=100000", "navsac-p hylear a2c-cadrl-p", "decision_period"),
    ("imitation_weight=-1", "navsac-p hylear", "imitation_weight"),
    # A2C
    ("lstm_hidden=1000000", "a2c-cadrl-p", "lstm_hidden"),
    ("episodes_per_update=100000000", "a2c-cadrl-p", "episodes_per_update"),
    ("rollout_decisions=-1", "a2c-cadrl-p", "rollout_decisions"),
    ("initial_probabilities=[0,0.5,0.5]", "a2c-cadrl-p", "initial_probabilities"),
    ("n_steps=0", "a2c-cadrl-p", "n_steps"),
    ("collectors=0", "a2c-cadrl-p hyleap", "collectors"),
    ("collectors=1000", "a2c-cadrl-p hyleap", "collectors"),
    # HyLEAP
    ("rollout_leaf=nope", "hyleap", "rollout_leaf"),
    ("rollout_leaf=3", "hyleap", "rollout_leaf"),
    ("profiles=2", "hyleap", "true or false"),
    ("max_decisions=1000000000", "hyleap", "max_decisions"),
    ("context_size=1000000", "hyleap", "context_size"),
    ("collect_fraction=1", "hyleap", "collect_fraction"),
    ("holdout_every=1", "hyleap", "holdout_every"),
    ("rounds=0", "hyleap", "rounds"),
    ("rollout_steps=2.5", "hyleap", "whole number"),
]
#: a key a trainer does not have is refused by it as unknown
KEYS = {m: {f.name for f in fields(c)} for m, c in zip(TRAINERS, (NavSACConfig,) * 2 + (A2CConfig, HyLEAPConfig))}


def _bad_cases() -> list:
    out = []
    for pair, who, message in BAD_SETS:
        for method in TRAINERS if who == "all" else who.split():
            out.append((method, pair, message))
        key = pair.partition("=")[0]
        for method in TRAINERS:  # the others refuse it as a key they do not have
            if who != "all" and method not in who.split() and key not in KEYS[method]:
                out.append((method, pair, "KEY one of"))
    return out


@pytest.mark.parametrize(("method", "pair", "message"), _bad_cases())
def test_a_bad_set_is_refused_up_front_by_every_trainer(method, pair, message, no_training, tmp_path, capsys):
    out = tmp_path / "run"
    code = main(["train", method, "--out", str(out), "--no-progress", "--set", pair])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and err[0].startswith("hylear-sumo: error: "), err
    assert message in err[0] and "Traceback" not in err[0]
    assert not out.exists() and no_training == []


def test_the_docs_rollout_leaf_value_is_taken(no_training, tmp_path, capsys):
    code = main(["train", "hyleap", "--out", str(tmp_path / "run"), "--no-progress", "--set", "rollout_leaf=value"])
    assert code == 0, capsys.readouterr().err
    assert no_training[0].rollout_leaf == "value"


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["train", "hylear", "--imitation", "0.5", "--set", "imitation_weight=0.1"], "give one of them"),
        (["train", "hyleap", "--collectors", "3", "--set", "collectors=2"], "give one of them"),
    ],
)
def test_an_option_and_a_set_of_the_same_hyperparameter_are_refused(argv, message, no_training, tmp_path, capsys):
    code = main([*argv, "--out", str(tmp_path / "run")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and message in err[0]


def test_options_reach_the_config(no_training, tmp_path):
    assert main(["train", "hylear", "--out", str(tmp_path / "a"), "--set", "imitation_weight=0.4"]) == 0
    assert main(["train", "hylear", "--out", str(tmp_path / "b")]) == 0
    assert main(["train", "a2c-cadrl-p", "--out", str(tmp_path / "c"), "--collectors", "3"]) == 0
    assert [c.imitation_weight for c in no_training[:2]] == [0.4, 0.2] and no_training[2].collectors == 3


def test_navsac_p_gets_its_collectors_and_their_executor_from_the_command_line(no_training, monkeypatch, tmp_path):
    from hylear_sumo.training import train_navsac

    got = []

    def record(out, run, cfg, **kwargs):
        got.append((kwargs["collectors"], kwargs["executor"], kwargs["address"]))
        counts = dict.fromkeys(("env_steps", "updates", "episodes"), 0)
        return {"validation": None, "stopped": "test", "training_time_s": 0.0, **counts}

    monkeypatch.setattr(train_navsac, "train_navsac", record)
    assert main(["train", "navsac-p", "--out", str(tmp_path / "a")]) == 0
    assert main(["train", "navsac-p", "--out", str(tmp_path / "b"), "--collectors", "2"]) == 0
    assert got == [(0, "local", None), (2, "local", None)]  # 0: the loop in the learner's process


def _acting_only_run(folder: Path) -> None:
    from hylear_sumo.checkpoint import save_checkpoint
    from hylear_sumo.learning.navsac import NavSAC

    folder.mkdir()
    cfg = NavSACConfig()
    meta = {"algorithm": "navsac", "method": "navsac-p", "config": cfg.to_dict(), "seed": 0, "extra_config": {}}
    save_checkpoint(folder / "best.pt", NavSAC(cfg).policy_state_dict(), meta)


@pytest.mark.parametrize("as_last", [False, True], ids=["best.pt only", "best.pt copied to last.pt"])
def test_resuming_from_a_policy_to_act_with_is_one_line(as_last, no_training, tmp_path, capsys):
    out = tmp_path / "run"
    _acting_only_run(out)
    if as_last:
        for suffix in (".pt", ".json"):
            (out / f"last{suffix}").write_bytes((out / f"best{suffix}").read_bytes())
    before = sorted(p.name for p in out.iterdir())
    code = main(["train", "navsac-p", "--out", str(out), "--resume"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1 and "policy to act with" in err[0], err
    assert sorted(p.name for p in out.iterdir()) == before and no_training == []


def test_training_run_refuses_to_resume_a_policy_to_act_with(tmp_path):
    from hylear_sumo.checkpoint import CheckpointError
    from hylear_sumo.training.run import RunConfig
    from hylear_sumo.training.train_navsac import navsac_run

    out = tmp_path / "run"
    _acting_only_run(out)
    for suffix in (".pt", ".json"):
        (out / f"last{suffix}").write_bytes((out / f"best{suffix}").read_bytes())
    with pytest.raises(CheckpointError, match="policy to act with"):
        navsac_run(out, RunConfig(), NavSACConfig(), resume=True, progress=False)


# --- signals --------------------------------------------------------------------------------------------
@pytest.mark.parametrize(("signum", "code"), [(signal.SIGTERM, 143), (signal.SIGINT, 130)], ids=["SIGTERM", "SIGINT"])
def test_train_ends_on_a_signal_with_its_code_after_its_last_checkpoint(signum, code, tmp_path):
    out = tmp_path / "run"
    args = small_training_args("navsac-p", out, "--set", "features=32", "--set", "head_hidden=16")
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while not (out / "last.json").exists() and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.2)
        assert (out / "last.json").exists(), "no checkpoint within 120 s"
        first = json.loads((out / "last.json").read_text())
        proc.send_signal(signum)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == code, stderr[-2000:]
    assert "Traceback" not in stderr
    meta = json.loads((out / "last.json").read_text())
    assert meta["training_time_s"] > first["training_time_s"] and meta["decisions"] > 0  # written at the signal
    assert f"{out / 'last.pt'}" in stdout and "interrupted" in stdout
    assert not (out / "best.pt").exists() and "best.pt" not in stdout.replace("writes best.pt", "")
    assert stderr.strip().splitlines()[-1] == f"hylear-sumo: {'terminated' if code == 143 else 'interrupted'}"


@pytest.mark.slow
def test_a_signalled_trainer_with_collectors_exits_143_and_leaves_no_worker(tmp_path):
    out = tmp_path / "run"
    tiny = ["--collectors", "1", "--set", "rollout_decisions=8", "--set", "features=32", "--set", "lstm_hidden=16"]
    args = [*CLI, "train", "a2c-cadrl-p", "--out", str(out), "--checkpoint-every", "0.04", "--no-progress", *tiny]
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        wait_for_checkpoint_with_updates(out, 400)
        assert children(proc.pid), "no collector process"
        proc.send_signal(signal.SIGTERM)
        stdout, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 143 and "Traceback" not in stderr, stderr[-2000:]
    assert group_gone(proc.pid), "a collector outlived its signalled learner"
    assert "interrupted" in stdout and json.loads((out / "last.json").read_text())["updates"] > 0
