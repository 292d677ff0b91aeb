"""numba's on-disk cache kept in step with every kernel's source.

numba keys a cached kernel on its own file's timestamp and size only. A kernel that calls a kernel of
another module (``astar_kernel`` and ``draw_kernel`` call ``geometry_kernel``; ``search_kernel`` calls
``pomdp/kernels``) compiles the callee into itself, so after an edit of the callee alone its cache
would keep running the code from before the edit. Every kernel module calls :func:`ensure_fresh` when
it is imported: one stamp over all the kernel sources (and numba's version); when it changes, every
cached kernel of those modules is deleted before any is loaded, and they compile again on first use
(about a minute).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent
#: The modules with ``cache=True`` kernels, relative to the package.
KERNEL_MODULES = (
    "geometry_kernel.py",
    "planning/astar_kernel.py",
    "planning/risk_kernel.py",
    "observation/draw_kernel.py",
    "learning/policy_kernel.py",
    "pomdp/kernels.py",
    "pomdp/search_kernel.py",
)
STAMP_NAME = "hylear_sumo_kernels.stamp"
_checked: set[Path] = set()


def sources_digest(package: Path = PACKAGE) -> str:
    """The stamp: a digest of every kernel module's source and numba's version."""
    import numba

    h = hashlib.sha256(numba.__version__.encode())
    for rel in KERNEL_MODULES:
        path = package / rel
        h.update(rel.encode())
        h.update(path.read_bytes() if path.exists() else b"")
    return h.hexdigest()


def cache_dirs(package: Path = PACKAGE) -> dict[Path, set[str]]:
    """Where numba keeps the kernels' caches, with the module names cached in each: each module's
    ``__pycache__``, or its mirror under ``$NUMBA_CACHE_DIR`` when that is set."""
    user = os.environ.get("NUMBA_CACHE_DIR")
    out: dict[Path, set[str]] = {}
    for rel in KERNEL_MODULES:
        src = (package / rel).parent
        folder = Path(user) / str(src).lstrip(os.sep) if user else src / "__pycache__"
        out.setdefault(folder, set()).add(Path(rel).stem)
    return out


def ensure_fresh(package: Path = PACKAGE) -> bool:
    """Delete the kernels' cached code when any kernel source changed since it was cached; once per
    process and package. Returns whether anything was deleted. A cache folder it cannot write is left
    alone (numba then finds its own place for the cache)."""
    if package in _checked:
        return False
    _checked.add(package)
    digest = sources_digest(package)
    deleted = False
    for folder, stems in cache_dirs(package).items():
        stamp = folder / STAMP_NAME
        try:
            if stamp.exists() and stamp.read_text().strip() == digest:
                continue
            for stem in stems:
                for cached in [*folder.glob(f"{stem}.*.nbi"), *folder.glob(f"{stem}.*.nbc")]:
                    cached.unlink(missing_ok=True)
                    deleted = True
            folder.mkdir(parents=True, exist_ok=True)
            stamp.write_text(digest + "\n")
        except OSError:
            continue
    return deleted
