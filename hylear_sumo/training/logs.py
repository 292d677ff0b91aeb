"""Training logs: CSV files, TensorBoard event files and a learning-curve PNG, in the run's folder."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np


class TrainingLog:
    """Appends rows to ``train.csv`` / ``eval.csv`` (kept across resumes) and mirrors them to TensorBoard."""

    def __init__(self, out: Path, tensorboard: bool = True) -> None:
        self.out = Path(out)
        self.writer = None
        if tensorboard:
            try:
                from torch.utils.tensorboard import SummaryWriter
            except ImportError:  # tensorboard not installed: the CSV files still hold everything
                SummaryWriter = None
            if SummaryWriter is not None:
                self.writer = SummaryWriter(str(self.out / "tb"))

    def _append(self, name: str, row: dict) -> None:
        path = self.out / name
        new = not path.exists() or path.stat().st_size == 0
        fields = list(row)
        if not new:  # a resumed run keeps the file's columns
            with open(path, newline="") as f:
                fields = next(csv.reader(f), fields)
        with open(path, "a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, restval="", extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow(row)

    def train(self, row: dict, step: int) -> None:
        self._append("train.csv", row)
        self._scalars("train", row, step)

    def eval(self, row: dict, step: int) -> None:
        self._append("eval.csv", row)
        self._scalars("eval", row, step)

    def _scalars(self, group: str, row: dict, step: int) -> None:
        if self.writer is None:
            return
        for k, v in row.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool) and np.isfinite(v):
                self.writer.add_scalar(f"{group}/{k}", v, step)
        self.writer.flush()

    def close(self) -> None:
        if self.writer is not None:
            self.writer.close()


def read_csv(path: Path) -> dict[str, np.ndarray]:
    if not path.exists():
        return {}
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return {}
    out = {}
    for k in rows[0]:
        try:
            out[k] = np.array([float(r[k]) if r[k] not in ("", "None") else np.nan for r in rows])
        except ValueError:
            continue
    return out


def plot_curve(out: Path, title: str) -> Path:
    """``curve.png``: validation crash / near-miss / goal % and SI, and the training episodes' rates."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    train = read_csv(out / "train.csv")
    ev = read_csv(out / "eval.csv")
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    if ev:
        x = ev["env_steps"] / 1e3
        a.plot(x, ev["goal_pct"], "o-", color="tab:green", label="goal %")
        a.plot(x, ev["crash_pct"], "o-", color="tab:red", label="crash %")
        a.plot(x, ev["near_miss_pct"], "o-", color="tab:orange", label="near-miss %")
        a2 = a.twinx()
        a2.step(x, ev["si"], where="post", color="tab:blue", alpha=0.6, label="SI")
        a2.set_ylabel("SI (validation scenarios)")
        a2.set_ylim(0, max(9, np.nanmax(ev["si"]) + 1))
    a.set_xlabel("env steps (thousands)")
    a.set_ylabel("% of validation episodes (greedy)")
    a.set_ylim(0, 100)
    a.legend(loc="upper left", fontsize=8)
    a.set_title("validation")
    if train:
        x = train["env_steps"] / 1e3
        b.plot(x, train["recent_goal_pct"], color="tab:green", label="goal % (last episodes)")
        b.plot(x, train["recent_crash_pct"], color="tab:red", label="crash % (last episodes)")
        b.set_ylim(0, 100)
        b3 = b.twinx()
        b3.plot(x, train["recent_return"], color="tab:gray", alpha=0.7, label="return")
        b3.set_ylabel("mean episode return")
        b.legend(loc="upper left", fontsize=8)
    b.set_xlabel("env steps (thousands)")
    b.set_title("training (exploring)")
    fig.suptitle(title)
    fig.tight_layout()
    path = out / "curve.png"
    tmp = out / "curve.tmp.png"
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    tmp.replace(path)
    return path
