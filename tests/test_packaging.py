"""The wheel carries the networks and routes, so that an install without the source checkout runs.

The wheel is built from a copy of the checkout's sources in a temporary folder (the build writes its
``build/`` and ``*.egg-info`` there, not into the checkout), without build isolation: the test venv's
setuptools builds it offline.
"""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: What the build reads: the project files and the package with the two data folders beside it.
SOURCES = ("pyproject.toml", "setup.py", "MANIFEST.in", "README.md", "hylear_sumo", "networks", "routes")
DATA_DIRS = ("networks", "routes")


def _data_files() -> list[str]:
    return sorted(str(p.relative_to(ROOT)) for d in DATA_DIRS for p in (ROOT / d).rglob("*") if p.is_file())


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    if importlib.util.find_spec("setuptools.command.bdist_wheel") is None:
        pytest.skip("this venv's setuptools cannot build wheels (setuptools >= 70.1 or the wheel package needed)")
    src = tmp_path_factory.mktemp("src")
    for name in SOURCES:
        path = ROOT / name
        if path.is_dir():
            shutil.copytree(path, src / name, ignore=shutil.ignore_patterns("__pycache__", "*.pyc", "data"))
        else:
            shutil.copy2(path, src / name)
    dist = tmp_path_factory.mktemp("dist")
    cmd = [
        sys.executable,
        "-m",
        "pip",
        "wheel",
        "--no-deps",
        "--no-build-isolation",
        "--no-index",
        "-q",
        "--disable-pip-version-check",
        "-w",
        str(dist),
        str(src),
    ]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    (whl,) = dist.glob("hylear_sumo-*.whl")
    return whl


def test_wheel_contains_the_networks_and_routes(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    data = _data_files()
    assert any(f.endswith(".net.xml") for f in data) and any(f.endswith(".sumocfg") for f in data)
    missing = [f for f in data if f"hylear_sumo/data/{f}" not in names]
    assert not missing, f"not in the wheel: {missing}"
    # the shipped weights and the start-up file of the Gymnasium registration
    assert "hylear_sumo/learning/weights/navsac-p.pt" in names
    assert "hylear_sumo/planning/weights/m2p3.pt" in names
    assert "hylear_sumo_gym.pth" in names
    # byte for byte what the checkout has
    with zipfile.ZipFile(wheel) as z:
        for f in data:
            assert z.read(f"hylear_sumo/data/{f}") == (ROOT / f).read_bytes(), f


def test_data_root_of_a_source_checkout_is_the_checkout():
    from hylear_sumo import config

    assert config.data_root() == ROOT
    assert (config.data_root() / "routes" / config.LIVE_TOWN_CONFIG).is_file()


@pytest.mark.slow
def test_the_wheel_alone_runs_the_demo(wheel, tmp_path):
    """A fresh venv with only the wheel installed (the dependencies come from this venv's site-packages
    through a path file) runs ``hylear-sumo demo`` from a folder outside the checkout."""
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    py = venv / "bin" / "python"
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "--python",
            str(py),
            "install",
            "--no-deps",
            "--no-index",
            "-q",
            "--disable-pip-version-check",
            str(wheel),
        ],
        check=True,
        timeout=300,
    )
    site = Path(
        subprocess.check_output(
            [str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], text=True
        ).strip()
    )
    deps = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "zz_hylear_test_deps.pth").write_text("".join(f"{d}\n" for d in sorted(deps)))
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["HOME"] = str(tmp_path)  # SUMO's log under the test's folder
    cwd = tmp_path / "elsewhere"
    cwd.mkdir()
    where = subprocess.run(
        [str(py), "-c", "import hylear_sumo.config as c; print(c.__file__); print(c.data_root())"],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert where.returncode == 0, where.stderr
    module, data_root = where.stdout.split()
    assert Path(module).is_relative_to(site) and Path(data_root) == site / "hylear_sumo" / "data"
    cmd = [str(venv / "bin" / "hylear-sumo"), "demo", "--per-scenario", "1", "--methods", "constant,ttc"]
    demo = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert demo.returncode == 0, demo.stderr[-2000:]
    assert "24 episodes" in demo.stdout
    rows = {line.split("|")[1].strip() for line in demo.stdout.splitlines() if line.startswith("| ")}
    assert {"constant", "ttc"} <= rows
