"""The command line answers at once: ``--help``, ``scenarios`` and every refusal of bad input run without
importing torch, scipy or libsumo (each costs about a second to import; issue 20 item 4).

Each case runs in a fresh interpreter, as a user's command does: import the CLI, run the command, then
list the heavy modules it loaded. How long it takes is in docs/benchmarks.md, not here.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

HEAVY = ("torch", "scipy", "libsumo", "traci")

PROBE = """
import contextlib, io, json, sys
from hylear_sumo.cli.main import main
out, err = io.StringIO(), io.StringIO()
with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
    try:
        rc = main(json.loads(sys.argv[1]))
    except SystemExit as exc:
        rc = exc.code
print(json.dumps({"rc": rc, "err": err.getvalue(), "loaded": [m for m in HEAVY if m in sys.modules]}))
"""

#: (argv, exit code): the answers that need none of the heavy modules.
CASES = [
    (["--help"], 0),
    (["scenarios"], 0),
    (["run", "--scenario", "99"], 2),
    (["run", "--scenario", "01", "--ped-speed", "-1", "--trigger", "20"], 2),
    (["run", "--scenario", "01", "--ped-speed", "1", "--trigger", "20", "--agent", "bogus"], 2),
    (["run", "--scenario", "01", "--ped-speed", "1", "--trigger", "20", "--agent", "ttc:horizon=-1"], 2),
    (["run", "--scenario", "01", "--ped-speed", "1", "--trigger", "20", "--seed", "-1"], 2),
    (["run", "--scenario", "11", "--ped-speed", "1", "--trigger", "20"], 2),
    (["bench", "--methods", "bogus"], 2),
    (["bench", "--methods", "ttc", "--part", "30/25"], 2),
    (["bench", "--methods", "is-despot-p:K=-5"], 2),
    (["table", "--store", "/nonexistent/store.sqlite"], 2),
    (["table", "--results", "/nonexistent.parquet"], 2),
    (["claims", "--results", "/nonexistent"], 2),
    (["replay", "--store", "/nonexistent.sqlite", "--episode", "1", "--out", "/tmp/x.png"], 2),
    (["train", "navsac-p", "--set", "bogus=1"], 2),
    (["train", "hylear", "--hours", "-1"], 2),
    (["train", "a2c-cadrl-p", "--set", "gamma=7"], 2),
    (["perf", "env", "--steps", "5"], 2),
    (["nonsense"], 2),
]


@pytest.mark.parametrize(("argv", "code"), CASES, ids=[" ".join(a) for a, _ in CASES])
def test_the_command_loads_no_heavy_module(argv, code):
    probe = f"HEAVY = {HEAVY!r}\n" + PROBE
    done = subprocess.run([sys.executable, "-c", probe, json.dumps(argv)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr[-2000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result["rc"] == code, result["err"]
    if code == 2:
        assert len(result["err"].strip().splitlines()) == 1, result["err"]
    assert result["loaded"] == [], f"{' '.join(argv)} imported {result['loaded']}"
