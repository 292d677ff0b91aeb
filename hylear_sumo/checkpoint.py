"""Checkpoints: a weights file (``.pt``, tensors only) and a JSON side file (``.json``) beside it.

The weights load with ``torch.load(..., weights_only=True)``, which cannot run code. The side file
holds every hyperparameter, the seed, the counters (env steps, decisions, updates, episodes), the
wall-clock training time, the code's commit, the validation figures and the SHA-256 of the weights
file, so a truncated, corrupt or swapped weights file is caught before torch reads it. Both are
written to a temporary name and renamed: a kill during a save leaves the previous checkpoint whole.

Every problem with a checkpoint is a :class:`CheckpointError` with one line that names the file.
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import io
import json
import os
import subprocess
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.errors import UserError

FORMAT = "hylear-sumo-checkpoint/1"


class CheckpointError(UserError, ValueError):
    """A checkpoint that is missing, unreadable, corrupt, truncated or made for something else."""


def side_file(weights: str | Path) -> Path:
    return Path(weights).with_suffix(".json")


def file_sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def code_commit() -> str | None:
    """The git commit of the package's checkout (with ``-dirty`` when it has changes), None outside git."""
    root = config.PACKAGE_DIR.parent
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        if rev.returncode != 0:
            return None
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=root,
            capture_output=True,
            text=True,
            timeout=10,
        )
        return rev.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "")
    except (OSError, subprocess.SubprocessError):
        return None


def _atomic_write(path: Path, data: bytes) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "wb") as f:
        f.write(data)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def save_checkpoint(path: str | Path, state: dict, meta: dict) -> dict:
    """Write ``state`` (tensors, numbers, strings, lists and dicts of them) and ``meta`` (JSON-able);
    returns the side file's contents (``meta`` plus format, hash, time and commit)."""
    import torch

    path = Path(path)
    buf = io.BytesIO()
    torch.save(state, buf)
    data = buf.getvalue()
    full = {
        "format": FORMAT,
        **meta,
        "weights_file": path.name,
        "weights_sha256": hashlib.sha256(data).hexdigest(),
        "saved_at": _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds"),
        "commit": meta.get("commit", code_commit()),
        "torch_version": torch.__version__,
    }
    _atomic_write(path, data)
    _atomic_write(side_file(path), (json.dumps(full, indent=2, sort_keys=True) + "\n").encode())
    return full


def read_meta(path: str | Path, algorithm: str | None = None) -> dict:
    """The side file of weights ``path``, checked: it exists, parses, has our format, fits ``algorithm``,
    and the weights file exists and has the recorded hash."""
    path = Path(path)
    if path.is_dir():
        raise CheckpointError(f"{path}: is a folder, not a checkpoint file")
    if not path.exists():
        raise CheckpointError(f"{path}: no such checkpoint")
    meta_path = side_file(path)
    for part in (path, meta_path):  # a pipe would block the read for ever, a device never end
        if part.exists() and not part.is_file():
            raise CheckpointError(f"{part}: not a regular file (a device, pipe or socket), not a checkpoint")
    try:
        meta = json.loads(meta_path.read_text())
    except FileNotFoundError:
        raise CheckpointError(f"{path}: its metadata file {meta_path.name} is missing") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise CheckpointError(f"{meta_path}: unreadable checkpoint metadata ({exc.__class__.__name__})") from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise CheckpointError(f"{meta_path}: not a hylear-sumo checkpoint (format {FORMAT} expected)")
    if algorithm is not None and meta.get("algorithm") != algorithm:
        raise CheckpointError(f"{path}: a {meta.get('algorithm')!r} checkpoint, not {algorithm!r}")
    try:
        digest = file_sha256(path)
    except OSError as exc:
        raise CheckpointError(f"{path}: unreadable ({exc.strerror or exc})") from None
    if digest != meta.get("weights_sha256"):
        raise CheckpointError(f"{path}: weights do not match their metadata (truncated, corrupt or replaced)")
    meta["checkpoint_hash"] = digest[:16]
    return meta


def load_state(path: str | Path) -> dict:
    """The weights of ``path`` (tensors only; nothing in the file can run code)."""
    import torch

    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # torch raises several types for a bad file; all mean the same here
        raise CheckpointError(f"{path}: cannot load the weights ({exc.__class__.__name__})") from None
    if not isinstance(state, dict):
        raise CheckpointError(f"{path}: not a checkpoint of hylear-sumo (no state dict)")
    return state


def load_into(module, state: dict, key: str, path: str | Path) -> None:
    """``module.load_state_dict(state[key])`` with a one-line error for a missing or mismatched part."""
    if key not in state:
        raise CheckpointError(f"{path}: has no {key!r} weights")
    try:
        module.load_state_dict(state[key])
    except (RuntimeError, TypeError, KeyError) as exc:
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else exc.__class__.__name__
        raise CheckpointError(f"{path}: {key!r} weights do not fit the network ({first[:160]})") from None
