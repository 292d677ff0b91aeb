"""A module imported on first use (the standard library's ``importlib.util.LazyLoader`` recipe).

The compiled kernels (``pomdp/kernels.py``, ``planning/astar_kernel.py``) import numba, and numba
imports scipy where it is installed: about a second. The agent registry, and so every command line
that only checks a method's options, imports the planning and POMDP modules; through this their
kernels load only when a search first runs (tests/test_cli_imports.py).
"""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType


def lazy_import(name: str) -> ModuleType:
    """Module ``name``, executed when one of its attributes is first read."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    if spec is None or spec.loader is None:
        raise ImportError(f"no module named {name!r}")
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module
