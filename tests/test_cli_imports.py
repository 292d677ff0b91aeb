"""The command line answers at once: ``--help``, ``scenarios`` and every refusal of bad input run without
importing torch, scipy or libsumo (each costs about a second to import), nor numpy, pandas, pyarrow,
matplotlib or sumolib where the refusal needs none of them (issue 20 item 4).

Each case runs in a fresh interpreter, as a user's command does: import the CLI, run the command, then
list the heavy modules it loaded. How long it takes is in docs/benchmarks.md (scripts/cli_latency.sh),
not here.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

#: never loaded by an answer of this file's cases
HEAVY = ("torch", "scipy", "libsumo", "traci")
#: nor these, unless a case names the one it needs (none does now)
LIGHT_TOO = ("numpy", "pandas", "pyarrow", "matplotlib", "sumolib", "numba")

PROBE = """
import contextlib, io, json, sys
from hylear_sumo.cli.main import main
out, err = io.StringIO(), io.StringIO()
with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
    try:
        rc = main(json.loads(sys.argv[1]))
    except SystemExit as exc:
        rc = exc.code
print(json.dumps({"rc": rc, "err": err.getvalue(), "loaded": [m for m in WATCHED if m in sys.modules]}))
"""

RUN = ["run", "--scenario", "01", "--ped-speed", "1", "--trigger", "20"]

#: (argv, exit code): the answers that need none of the watched modules. Upper-case words are the
#: files of the ``files`` fixture: TEXT (a text file), TEXTPARQ (a text file named .parquet), STORE (an
#: empty hylear-sumo store), BADPT (weights without their metadata file), BROKENCFG (a .sumocfg that does
#: not parse), TOWN (the shipped live town), DIR (a folder), FILE (a plain file), MISSING (no such file).
CASES = [
    (["--help"], 0),
    (["scenarios"], 0),
    (["nonsense"], 2),
    # run: the scene, then the agent as bench checks a method: name, options, weights file
    (["run", "--scenario", "99"], 2),
    (["run", "--scenario", "01", "--ped-speed", "-1", "--trigger", "20"], 2),
    (["run", "--scenario", "11", "--ped-speed", "1", "--trigger", "20"], 2),
    ([*RUN, "--seed", "-1"], 2),
    ([*RUN, "--agent", "bogus"], 2),
    ([*RUN, "--agent", "ttc:horizon=-1"], 2),
    ([*RUN, "--agent", "hyleap:period=0"], 2),
    ([*RUN, "--agent", "is-despot:bogus=1"], 2),
    ([*RUN, "--agent", "navsac-p:shield=bogus"], 2),
    ([*RUN, "--path", "bogus"], 2),
    ([*RUN, "--agent", "navsac-p:checkpoint=MISSING"], 2),
    ([*RUN, "--agent", "navsac-p:checkpoint=BADPT"], 2),
    ([*RUN, "--agent", "navsac-p:weights=0123"], 2),
    ([*RUN, "--agent", "hyleap:period=3"], 2),
    # run --sumocfg (live): the files and the ego
    (["run", "--sumocfg", "MISSING", "--ego", "a"], 2),
    (["run", "--sumocfg", "BROKENCFG", "--ego", "a"], 2),
    (["run", "--sumocfg", "TOWN", "--ego", "nobody"], 2),
    # bench, demo
    (["bench", "--methods", "bogus"], 2),
    (["bench", "--methods", "is-despot-p:K=-5"], 2),
    (["bench", "--methods", "ttc,ttc"], 2),
    (["bench", "--methods", "ttc", "--part", "30/25"], 2),
    (["bench", "--methods", "ttc", "--scenarios", "99"], 2),
    (["bench", "--methods", "ttc", "--address", "x"], 2),
    (["bench", "--methods", "ttc", "--store", "TEXT"], 2),
    (["bench", "--methods", "bogus", "--suite", "live"], 2),
    (["bench", "--methods", "ttc", "--suite", "live", "--sumocfg", "MISSING"], 2),
    (["bench", "--methods", "ttc", "--suite", "live", "--ego", "nobody"], 2),
    (["bench", "--methods", "ttc", "--suite", "live", "--scenarios", "01"], 2),
    (["demo", "--methods", "bogus"], 2),
    # table, claims, export, replay: the files before their readers
    (["table", "--store", "MISSING"], 2),
    (["table", "--store", "TEXT"], 2),
    (["table", "--results", "MISSING"], 2),
    (["table", "--results", "TEXTPARQ"], 2),
    (["claims", "--results", "MISSING"], 2),
    (["claims", "--store", "TEXT"], 2),
    (["export", "--store", "TEXT", "--out", "DIR/x.parquet"], 2),
    (["export", "--store", "STORE", "--out", "DIR/x.csv"], 2),
    (["export", "--store", "STORE", "--out", "DIR/x.parquet", "--part", "1/5"], 2),
    (["replay", "--store", "MISSING", "--episode", "1", "--out", "DIR/x.png"], 2),
    (["replay", "--store", "TEXT", "--episode", "1", "--out", "DIR/x.png"], 2),
    (["replay", "--store", "STORE", "--episode", "5", "--out", "DIR/x.png"], 2),
    # train: --set against the torch-free configs, the run folder, the predictor's packaged weights
    (["train", "navsac-p", "--set", "bogus=1"], 2),
    (["train", "a2c-cadrl-p", "--set", "gamma=7"], 2),
    (["train", "hyleap", "--set", "bogus=1"], 2),
    (["train", "hylear", "--set", "gamma=7"], 2),
    (["train", "hylear", "--imitation", "0.5", "--set", "imitation_weight=0.1"], 2),
    (["train", "hylear", "--hours", "-1"], 2),
    (["train", "navsac-p", "--out", "FILE"], 2),
    (["train", "navsac-p", "--out", "DIR", "--resume"], 2),
    (["train", "navsac-p", "--collectors", "-1"], 2),
    (["train", "navsac-p", "--executor", "ray"], 2),
    (["train", "navsac-p", "--collectors", "1", "--address", "auto"], 2),
    (["train", "predictor"], 2),
    # perf
    (["perf", "env", "--steps", "5"], 2),
    (["perf", "despot", "--option", "K=-5"], 2),
    (["perf", "despot", "--option", "path=lane"], 2),
    (["perf", "decision", "--methods", "bogus"], 2),
    (["perf", "hyleap", "--checkpoint", "BADPT"], 2),
    (["perf", "learner", "--checkpoint", "BADPT"], 2),
    (["perf", "live", "--sumo-options", "bad"], 2),
    (["perf", "planner", "--scenarios", "99"], 2),
]


@pytest.fixture(scope="module")
def files(tmp_path_factory) -> dict[str, Path]:
    from hylear_sumo.runner.store import Store

    root = tmp_path_factory.mktemp("cli-imports")
    (root / "text.sqlite").write_text("not a database\n")
    (root / "text.parquet").write_text("not parquet\n")
    (root / "bad.pt").write_bytes(b"weights without metadata")
    (root / "broken.sumocfg").write_text("<configuration><input>")
    (root / "a-file").write_text("x")
    Store(root / "store.sqlite").close()
    return {
        "TEXTPARQ": root / "text.parquet",
        "TEXT": root / "text.sqlite",
        "STORE": root / "store.sqlite",
        "BADPT": root / "bad.pt",
        "BROKENCFG": root / "broken.sumocfg",
        "TOWN": Path(__file__).resolve().parents[1] / "routes" / "town.sumocfg",
        "MISSING": root / "missing.file",
        "FILE": root / "a-file",
        "DIR": root,
    }


def _argv(argv: list[str], files: dict[str, Path]) -> list[str]:
    out = []
    for word in argv:
        for key, value in files.items():
            if word == key or word.startswith(key + "/") or word.endswith("=" + key):
                word = word.replace(key, str(value), 1)
                break
        out.append(word)
    return out


@pytest.mark.parametrize(("argv", "code"), CASES, ids=[" ".join(a) for a, _ in CASES])
def test_the_command_loads_no_heavy_module(argv, code, files, tmp_path):
    probe = f"WATCHED = {HEAVY + LIGHT_TOO!r}\n" + PROBE
    env = {**os.environ, "XDG_STATE_HOME": str(tmp_path / "state")}  # demo's log folder, not the user's
    argv = _argv(argv, files)
    done = subprocess.run(
        [sys.executable, "-c", probe, json.dumps(argv)], capture_output=True, text=True, timeout=60, env=env
    )
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["rc"] == code, result["err"]
    if code == 2:
        assert len(result["err"].strip().splitlines()) == 1, result["err"]
    assert result["loaded"] == [], f"{' '.join(argv)} imported {result['loaded']} ({result['err'].strip()})"


def test_the_agent_registry_imports_no_numpy():
    """Checking every agent's options (and listing the agents) imports only the light registry."""
    code = (
        "import sys\n"
        "from hylear_sumo.agents import AGENTS, check_options, default_path\n"
        "for name in AGENTS:\n"
        "    check_options(name, {})\n"
        "    default_path(name)\n"
        f"print([m for m in {HEAVY + LIGHT_TOO!r} if m in sys.modules])\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == "[]"


def test_the_light_registry_and_the_built_agents_agree():
    """The registry declares each agent's name, options and default path source without importing the
    agent; built with its defaults, each agent has that name, steers along that path source, and reports
    only options its schema declares, at the schema's defaults (HyLEAP's discount defaults to its
    network's γ instead)."""
    from hylear_sumo.agents import AGENTS, default_path, make_agent, option_schema

    declared = [name for name in AGENTS if option_schema(name) is not None]  # not the tests' plugins
    assert {"constant", "ttc", "is-despot-p", "is-despot", "navsac-p", "hylear", "a2c-cadrl-p", "hyleap"} <= set(
        declared
    )
    for name in declared:
        agent = make_agent(name)
        schema = option_schema(name)
        assert agent.name == name
        assert agent.paths.name == default_path(name), name
        own = getattr(type(agent), "option_schema", None)
        assert own is None or own is schema, name
        reported = agent.describe().get("options", {}) if hasattr(agent, "describe") else {}
        assert set(reported) <= set(schema.options), name
        defaults = schema.defaults()
        for key, value in reported.items():
            if key == "path" or (name == "hyleap" and key == "discount"):
                continue
            if key == "period" and defaults[key] is None:  # None: the weights' acting period, reported as such
                assert value == agent.policy.acting_period, name
                continue
            assert value == defaults[key], (name, key)


def test_the_parser_s_lists_agree_with_the_registry():
    """``train``'s methods are agents, and their algorithms those the checkpoints are loaded as (the
    parser writes them out so that building it imports nothing more)."""
    from hylear_sumo.agents import AGENTS
    from hylear_sumo.cli.learning import ALGORITHM, TRAINABLE
    from hylear_sumo.learning.policy import ALGORITHMS

    assert set(TRAINABLE) <= set(AGENTS)
    assert ALGORITHM == ALGORITHMS
