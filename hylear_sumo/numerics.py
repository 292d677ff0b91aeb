"""The same floating-point results on every machine: numpy's AVX-512 loops off (``config``'s
``NUMPY_DISABLED_CPU_FEATURES``), set before numpy is imported.

numpy reads ``NPY_DISABLE_CPU_FEATURES`` once, when it is first imported, and passes it on to the
processes this one starts (the batch runner's workers, the collectors). A user's own setting of either
numpy variable is kept. Where numpy was imported before the package and runs its AVX-512 loops, nothing
can be changed any more: :func:`check` says so once, as a warning.
"""

from __future__ import annotations

import os
import re
import sys
from pathlib import Path

from hylear_sumo import config

_ENV_DISABLE, _ENV_ENABLE = "NPY_DISABLE_CPU_FEATURES", "NPY_ENABLE_CPU_FEATURES"


def disabled_features(numpy_version: str) -> tuple[str, ...]:
    """The feature names to turn off for this numpy release (its dispatch groups were renamed in 2.4)."""
    major, minor = (int(p) if p.isdigit() else 0 for p in (numpy_version.split(".") + ["0"])[:2])
    if (major, minor) >= (2, 4):
        return config.NUMPY_DISABLED_CPU_FEATURES
    return config.NUMPY_DISABLED_CPU_FEATURES_BEFORE_2_4


def apply() -> None:
    """Set ``NPY_DISABLE_CPU_FEATURES`` unless numpy is already imported or the user set either variable."""
    if "numpy" in sys.modules or _ENV_DISABLE in os.environ or _ENV_ENABLE in os.environ:
        return
    numpy_version = installed_numpy_version()
    if numpy_version is not None:
        os.environ[_ENV_DISABLE] = " ".join(disabled_features(numpy_version))


def installed_numpy_version() -> str | None:
    """The installed numpy's version, read from its ``version.py`` without importing it (and without
    ``importlib.metadata``, which costs every Python start in the venv about 40 ms: the package is
    imported at start-up by its Gymnasium hook)."""
    from importlib.util import find_spec

    try:
        spec = find_spec("numpy")
    except (ImportError, ValueError):
        return None
    if spec is None or not spec.origin:
        return None
    try:
        text = Path(spec.origin).with_name("version.py").read_text()
    except OSError:
        return None
    found = re.search(r"""^version\s*(?::\s*str)?\s*=\s*["']([^"']+)["']""", text, re.M)
    return found.group(1) if found else None


def avx512_loops_active() -> bool:
    """Whether the numpy imported in this process runs its AVX-512 loops (the machine has them and
    they were not turned off)."""
    import numpy as np

    try:
        from numpy._core import _multiarray_umath as umath
    except ImportError:  # numpy 1.x
        from numpy.core import _multiarray_umath as umath  # type: ignore[no-redef]
    features = getattr(umath, "__cpu_features__", {})
    return any(features.get(name, False) for name in disabled_features(np.__version__))


def check() -> None:
    """Warn once where numpy came first and runs its AVX-512 loops: results may then differ from the
    recorded ones in the last bit (and, rarely, in a decision)."""
    if "numpy" in sys.modules and _ENV_DISABLE not in os.environ and avx512_loops_active():
        import warnings

        warnings.warn(
            "numpy was imported before hylear_sumo and runs its AVX-512 loops: results may differ in the last "
            f'bit from other machines\'; set {_ENV_DISABLE}="{" ".join(config.NUMPY_DISABLED_CPU_FEATURES)}" '
            "or import hylear_sumo first",
            RuntimeWarning,
            stacklevel=3,
        )
