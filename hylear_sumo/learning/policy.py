"""Loading a trained policy for acting: the weights, checked against their metadata, and what the
policy was trained on (observation image, decision period, path source)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from hylear_sumo import config
from hylear_sumo.checkpoint import CheckpointError, load_into, load_state, read_meta

#: The shipped weights of each learned method (committed with their training log and curve).
WEIGHTS_DIR = config.PACKAGE_DIR / "learning" / "weights"
DEFAULT_CHECKPOINTS = {
    "navsac-p": WEIGHTS_DIR / "navsac-p.pt",
    "hylear": WEIGHTS_DIR / "hylear.pt",
    "a2c-cadrl-p": WEIGHTS_DIR / "a2c-cadrl-p.pt",
    "hyleap": WEIGHTS_DIR / "hyleap.pt",
}
#: learned method -> the algorithm whose checkpoints it loads
ALGORITHMS = {"navsac-p": "navsac", "hylear": "navsac", "a2c-cadrl-p": "a2c", "hyleap": "hyleap"}


def resolve_checkpoint(method: str, checkpoint: str | Path | None) -> Path:
    """The weights file of learned ``method``: ``checkpoint``, else the shipped one."""
    return Path(checkpoint) if checkpoint is not None else DEFAULT_CHECKPOINTS[method]


def check_hash(path: Path, checkpoint_hash: str, weights: str | None) -> None:
    """``CheckpointError`` when the hash ``weights`` was asked for and the weights ``path`` have another."""
    if weights is not None and str(weights) != checkpoint_hash:
        raise CheckpointError(f"{path}: its hash is {checkpoint_hash}, not the {weights} asked for")


def checkpoint_meta(method: str, checkpoint: str | Path | None = None, weights: str | None = None) -> dict:
    """The metadata of learned ``method``'s weights file (``checkpoint``, else the shipped one), checked
    without torch: it exists, has our format and ``method``'s algorithm, matches the weights' hash
    (``read_meta``) and, given ``weights``, has that hash (``CheckpointError``, one line)."""
    path = resolve_checkpoint(method, checkpoint)
    meta = read_meta(path, ALGORITHMS[method])
    check_hash(path, meta["checkpoint_hash"], weights)
    return meta


@dataclass(frozen=True)
class LoadedPolicy:
    path: Path
    meta: dict
    config: object  # NavSACConfig, A2CConfig or HyLEAPConfig
    net: object  # NavSACPolicy, A2CNet or HyLEAPNet, in eval mode

    @property
    def checkpoint_hash(self) -> str:
        return self.meta["checkpoint_hash"]

    @property
    def decision_period(self) -> int:
        return int(self.config.decision_period)

    @property
    def acting_period(self) -> int:
        """Simulation steps between decisions when the policy drives (``NavSACConfig.act_period``; the
        trained period for the other configs)."""
        return int(getattr(self.config, "acting_period", self.decision_period))


_CACHE: dict[tuple[str, str, float, int], LoadedPolicy] = {}


def _navsac(meta: dict, state: dict, path: Path):
    from hylear_sumo.learning.navsac import NavSACConfig, NavSACPolicy

    try:
        cfg = NavSACConfig.from_dict(meta["config"])
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{path}: bad hyperparameters in its metadata ({exc})") from None
    net = NavSACPolicy(cfg)
    load_into(net.trunk, state, "trunk", path)
    load_into(net.policy, state, "policy", path)
    return cfg, net.eval()


def _a2c(meta: dict, state: dict, path: Path):
    from hylear_sumo.learning.a2c import load_acting

    return load_acting(meta, state, path)


def _hyleap(meta: dict, state: dict, path: Path):
    from hylear_sumo.learning.hyleap import load_acting

    return load_acting(meta, state, path)


#: algorithm -> (meta, state, path) -> (config, network in eval mode)
LOADERS = {"navsac": _navsac, "a2c": _a2c, "hyleap": _hyleap}


def load_policy(path: str | Path, algorithm: str = "navsac") -> LoadedPolicy:
    """The policy in weights file ``path`` (``CheckpointError`` with one line if anything is wrong)."""
    path = Path(path)
    try:
        st = path.stat()
        key = (algorithm, str(path.resolve()), st.st_mtime, st.st_size)
    except OSError:
        key = None
    if key is not None and key in _CACHE:
        return _CACHE[key]
    meta = read_meta(path, algorithm)
    cfg, net = LOADERS[algorithm](meta, load_state(path), path)
    policy = LoadedPolicy(path=path, meta=meta, config=cfg, net=net)
    if key is not None:
        _CACHE[key] = policy
    return policy
