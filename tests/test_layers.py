"""The package's layers point one way, read from the source with ``ast`` (no import is run).

Every ``import`` of a ``hylear_sumo`` module counts, at the top of a file or inside a function (a lazy
import is a dependency all the same). Three rules:

- a module imports only from its own layer or the layers below it (:data:`LAYERS`, lowest first);
- no module imports another module's private names (``_name``);
- the modules import each other without a cycle.
"""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "hylear_sumo"

#: Lowest first, one package a layer; the ground floor is the package's own top-level modules (config,
#: geometry, actions, the checkpoint format, the gym registration). A module belongs to the layer of the
#: package that holds it. The benchmark's perceived risk (``metrics.perceived_risk``) is the planner's
#: risk field along the driven path, so the measures lie above the planning layer; the POMDP's reward is
#: the observation's (``observation.reward``), so the POMDP lies above the observation. The learned models
#: (``learning``), which the agents load, lie below the agents; the training loops (``training``), which
#: drive the envs, the planners and the runner's episodes, above the runner; Table 1, the claims, the
#: paper's table and the figures (``reporting``) read the runner's store. The worker processes
#: (``parallel``: the one pool of the batch runner and of every trainer's collectors) send SUMO's
#: messages to its log, so they lie right above the simulation, below everything that gives them work.
LAYERS: tuple[tuple[str, str], ...] = (
    ("ground floor", ""),
    ("scenarios", "scenarios"),
    ("simulation", "sim"),
    ("worker processes", "parallel"),
    ("planning", "planning"),
    ("measures", "metrics"),
    ("observation", "observation"),
    ("POMDP", "pomdp"),
    ("learned models", "learning"),
    ("agents", "agents"),
    ("envs", "envs"),
    ("runner", "runner"),
    ("training", "training"),
    ("reporting", "reporting"),
    ("performance", "perf"),
    ("visualisation", "viz"),
    ("command line", "cli"),
)


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = ("hylear_sumo", *path.relative_to(PACKAGE).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


MODULES = _modules()
#: the subpackages of hylear_sumo (each a layer of its own)
PACKAGES = {m for m, p in MODULES.items() if p.name == "__init__.py" and m.count(".") == 1}


def _target(name: str) -> str | None:
    """The module that ``name`` (a module, or a name inside one) resolves to."""
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def _imports(module: str, path: Path) -> list[tuple[str, str, int]]:
    """(imported module, imported name or "", line) of every hylear_sumo import in ``module``."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(a.name, "", node.lineno) for a in node.names if a.name.split(".")[0] == "hylear_sumo"]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                base = ".".join([*package.split(".")[: len(package.split(".")) - node.level + 1], base]).strip(".")
            if base.split(".")[0] != "hylear_sumo":
                continue
            for alias in node.names:
                sub = f"{base}.{alias.name}"
                if sub in MODULES:  # from a package, a module
                    out.append((sub, "", node.lineno))
                else:
                    out.append((base, alias.name, node.lineno))
    return out


def _layer(module: str) -> int:
    parts = module.split(".")
    if len(parts) == 1 or (len(parts) == 2 and module not in PACKAGES):
        return 0  # the package itself or one of its top-level modules
    for i, (_, package) in enumerate(LAYERS):
        if package and parts[1] == package:
            return i
    raise AssertionError(f"{module} is in no layer: add its package to LAYERS in {__file__}")


EDGES = {
    m: [(t, name, line) for t, name, line in ((_target(i), n, ln) for i, n, ln in _imports(m, p)) if t and t != m]
    for m, p in MODULES.items()
}


def test_every_module_has_a_layer():
    for module in MODULES:
        _layer(module)


def test_no_layer_imports_a_higher_one():
    bad = []
    for module, edges in EDGES.items():
        for target, _, line in edges:
            if _layer(target) > _layer(module):
                bad.append(
                    f"{module}:{line} ({LAYERS[_layer(module)][0]}) imports {target} ({LAYERS[_layer(target)][0]})"
                )
    assert not bad, "imports that point up:\n" + "\n".join(bad)


def test_no_module_imports_private_names_of_another():
    bad = [
        f"{module}:{line} imports {name} from {target}"
        for module, edges in EDGES.items()
        for target, name, line in edges
        if name.startswith("_") and not name.startswith("__")
    ]
    bad += [
        f"{module} imports the private module {target}"
        for module, edges in EDGES.items()
        for target, _, _ in edges
        if any(p.startswith("_") for p in target.split(".")[1:])
    ]
    assert not bad, "\n".join(bad)


def test_no_import_cycles():
    graph = {m: sorted({t for t, _, _ in edges}) for m, edges in EDGES.items()}
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []
    cycles = []

    def visit(m: str) -> None:
        state[m] = 1
        stack.append(m)
        for t in graph[m]:
            if state.get(t) == 1:
                cycles.append(" -> ".join([*stack[stack.index(t) :], t]))
            elif t not in state:
                visit(t)
        stack.pop()
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m)
    assert not cycles, "import cycles:\n" + "\n".join(cycles)


def test_the_rules_catch_what_they_should():
    """The checks see lazy imports, names imported from a package and a module of a package."""
    edges = {t for t, _, _ in EDGES["hylear_sumo.cli.main"]}
    assert "hylear_sumo.cli.bench" in edges  # inside cmd_demo
    assert "hylear_sumo.config" in edges  # from hylear_sumo import config
    policy, agent, training = "hylear_sumo.learning.policy", "hylear_sumo.agents.learned", "hylear_sumo.training.run"
    assert _layer(policy) < _layer(agent) < _layer(training)
    assert _layer("hylear_sumo.checkpoint") == _layer("hylear_sumo.config") == 0
    assert _layer("hylear_sumo.runner.results") < _layer("hylear_sumo.reporting.table")


def test_each_package_is_one_layer():
    """A newcomer tells a layer from its folder: every subpackage is a layer and every layer a subpackage."""
    assert {f"hylear_sumo.{p}" for _, p in LAYERS if p} == PACKAGES
