"""Table 1 of the paper from a results store (benchmark.md section 6), and the per-scenario table.

Per scenario and method, over the episodes that finished (status ``ok``; ``error`` episodes are
counted in their own column and left out of every rate):

* crash % = crashes / episodes; near-miss % = near-misses (counted only in episodes without a crash)
  / all episodes; goal % = goals / episodes; each with a 95 % Wilson interval;
* TTG = mean time to goal over the episodes that reached it; ``ttg_all`` = the all-episode mean of
  the episode's end time, the original benchmark's figure, kept beside it (benchmark.md, TTG);
* comfort = mean of the episodes' comfort, 1 / (J + R) with R the benchmark's perceived risk of the
  driven path (``metrics.perceived_risk``, every method); jerk = mean absolute longitudinal jerk;
* exec ms = mean agent decision time per step (step-weighted over the episodes), exec p95 = mean of
  the episodes' 95th percentiles.

Table 1, per method: each column is the mean over the scenarios of the per-scenario values
(scenarios without a value, e.g. TTG where no episode reached the goal, are left out of that mean),
``SI`` = the number of scenarios with crash % < ``SI_CRASH_LIMIT`` and near-miss % <
``SI_NEAR_MISS_LIMIT``, ``scenarios`` the number of scenarios present, ``scenes`` the number of
distinct (scene, seed) pairs, training time from the method's checkpoint metadata.

Confidence interval of a table-level rate: the rate is the equal-weight mean of the per-scenario
rates, p̄ = (1/S) Σ p_s, so the interval is a Wilson interval centred on that estimate with Kish's
effective sample size n_eff = S² / Σ_s (1/n_s), the sample size at which a single binomial
proportion has the variance of p̄ under a common rate. With equal episode counts per scenario this
is exactly the Wilson interval of the pooled counts (n_eff = Σ n_s); with unequal counts (the quick
and test splits give 11 and 12 far fewer scenes) it stays centred on the reported mean, which a
pooled-count interval would not.

The SI's uncertainty, two ways (docs/results-store.md). Per scenario, a verdict on the 95 % Wilson
intervals of its rates: ``passes clearly`` where the crash interval lies entirely below
``SI_CRASH_LIMIT`` and the near-miss interval entirely below ``SI_NEAR_MISS_LIMIT``, ``fails clearly``
where either lies entirely at or above its line, else ``within noise``. Per method, ``SI_lo``/``SI_hi``:
the percentile interval of the SI over a bootstrap that resamples each scenario's scenes with
replacement, within the scenario (``si_bootstrap``; the numbers of resamples, the seed and the level in
``config.SI_BOOTSTRAP_*``); a scenario's resampled (crash, near-miss, neither) counts are one multinomial
draw, so the bootstrap is a few numpy calls, not a loop over episodes. It says how far the SI moves
when other scenes of the same scenarios had been drawn; a scenario with no crash in its sample never
crashes in a resample, so read it with the verdicts, which cover that case (0 of 300: Wilson's upper
bound 1.3 %, a clear pass; 0 of 5: 43 %, within noise).

A table whose methods ran on different sets of (scene, seed) pairs is refused (:class:`TableError`);
:func:`common_scenes` keeps the pairs they share (``table --common``). Episodes come from a store or
from committed results files (``runner.results``, docs/results.md), read into the same frame.
"""

from __future__ import annotations

import json
import math
import zlib
from collections.abc import Iterable
from pathlib import Path

import numpy as np
import pandas as pd

from hylear_sumo import config
from hylear_sumo.errors import UserError

Z95 = 1.959963984540054  # two-sided 95 % normal quantile
FORMATS = ("md", "csv", "latex", "json")
#: A scenario's SI verdict on the Wilson intervals of its crash and near-miss rates.
PASSES, NOISE, FAILS = "passes clearly", "within noise", "fails clearly"


class TableError(UserError, ValueError):
    """The store cannot give a fair table (mixed scene sets, nothing stored, unknown method)."""


# --- intervals -----------------------------------------------------------------------------------------
def wilson(p: float, n: float, z: float = Z95) -> tuple[float, float]:
    """Wilson score interval of a proportion ``p`` observed on ``n`` trials (``n`` may be fractional)."""
    if n <= 0 or not math.isfinite(p):
        return (math.nan, math.nan)
    z2 = z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def wilson_counts(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    return wilson(k / n, n, z) if n > 0 else (math.nan, math.nan)


def effective_n(counts: Iterable[int]) -> float:
    """Kish's effective sample size of an equal-weight mean of proportions: S² / Σ 1/n_s."""
    counts = [n for n in counts if n > 0]
    return len(counts) ** 2 / sum(1.0 / n for n in counts) if counts else 0.0


# --- loading -------------------------------------------------------------------------------------------
def load_episodes(
    store: str | Path | None = None,
    split: str | None = None,
    methods: list[str] | None = None,
    results: list[str | Path] | None = None,
) -> pd.DataFrame:
    """Episode rows of a store, or of a set of results files (``results``: files, folders, globs;
    ``runner.results``), optionally only the scenes of ``split`` and the given methods.

    ``methods`` entries match a method label (``ttc``, ``ttc:path=hybrid``) or a bare method name.
    """
    from hylear_sumo.runner.results import read_results, store_frame

    if results:
        df, source = read_results(results), ", ".join(map(str, results))
    else:
        if store is None:
            raise TableError("no results: name a store or results files")
        df, source = store_frame(store), str(store)
    if split == "live":  # the live suite's episodes (bench --suite live, docs/live.md)
        df = df[df["scenario"].astype(str).str.startswith("live:")]
    elif split is not None:
        from hylear_sumo.scenarios.scenes import split_scenes

        keys = {scene.key for scene in split_scenes(split)}
        df = df[df["scene_key"].isin(keys)]
    if methods:
        from hylear_sumo.runner.results import labels_with_options, select_methods

        labels = set(df["method_label"])
        known = labels | set(df["method"])
        # a method as given to bench (hylear:checkpoint=X) is the labels that carry its options
        benched = {m: labels_with_options(labels, m) for m in methods if m not in known}
        missing = [m for m, found in benched.items() if not found]
        if missing:
            raise TableError(f"no episodes of method(s) {', '.join(missing)} in {source}")
        # a row's label picks that row alone (``ttc``, not ``ttc:path=hybrid`` too), a bare name every
        # label of that method (``a2c-cadrl-p`` its weights' label): the rule of export and claims
        df = df[select_methods(df, methods)]
    if df.empty:
        raise TableError(f"no episodes in {source}" + (f" for the {split} split" if split else ""))
    return df.reset_index(drop=True)


def check_scene_sets(df: pd.DataFrame) -> None:
    """Refuse methods that ran on different (scene, seed) sets (error episodes count as run)."""
    groups = df.groupby("method_label", sort=True)
    sets = {label: set(zip(g["scene_key"], g["seed"], strict=True)) for label, g in groups}
    if len(sets) < 2:
        return
    union = set().union(*sets.values())
    short = {label: union - s for label, s in sets.items() if union - s}
    if short:
        worst = max(short, key=lambda k: len(short[k]))
        example = sorted(short[worst])[0]
        sizes = ", ".join(f"{label} {len(s)}" for label, s in sets.items())
        raise TableError(
            f"methods ran on different scene sets ({sizes} scenes); e.g. {worst} lacks {example[0]} seed {example[1]}"
            " - finish the runs, pick a split/methods they share, or keep the shared scenes (--common)"
        )


def common_scenes(df: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """Only the (scene, seed) pairs that every method ran (a fair table of methods run on different
    parts), and how many episodes that left out."""
    pairs = df["scene_key"].astype(str) + "#" + df["seed"].astype(str)
    sets = [set(pairs[df["method_label"] == m]) for m in df["method_label"].unique()]
    shared = set.intersection(*sets) if sets else set()
    keep = pairs.isin(shared)
    return df[keep].reset_index(drop=True), int((~keep).sum())


def common_note(df: pd.DataFrame, left_out: int) -> str:
    """What :func:`common_scenes` kept, for the first line of a table (``df``: what it returned)."""
    scenes = len(set(zip(df["scene_key"], df["seed"], strict=True)))
    rows = df["method_label"].nunique()
    if not left_out:
        return f"common scenes: all {rows} rows ran the same {scenes:,} scenes, nothing left out"
    return (
        f"common scenes only: the {scenes:,} scenes all {rows} rows ran; {left_out:,} episodes on other scenes left out"
    )


# --- aggregation -----------------------------------------------------------------------------------------
def _mean(values) -> float | None:
    arr = pd.to_numeric(pd.Series(values), errors="coerce").dropna().to_numpy(dtype=float)
    arr = arr[np.isfinite(arr)]
    return float(arr.mean()) if arr.size else None


def _scenario_row(label: str, scenario: str, g: pd.DataFrame) -> dict:
    ok = g[g["status"] == "ok"]
    n = len(ok)
    crashes = int(ok["crash"].fillna(False).astype(bool).sum())
    near = int((ok["near_miss"].fillna(False).astype(bool) & ~ok["crash"].fillna(False).astype(bool)).sum())
    goals = int(ok["goal"].fillna(False).astype(bool).sum())
    row = {"method": label, "scenario": scenario, "episodes": n, "errors": int((g["status"] == "error").sum())}
    for name, k in (("crash", crashes), ("near_miss", near), ("goal", goals)):
        lo, hi = wilson_counts(k, n)
        row[name] = k
        row[f"{name}_pct"] = 100.0 * k / n if n else math.nan
        row[f"{name}_lo"] = 100.0 * lo
        row[f"{name}_hi"] = 100.0 * hi
    reached = ok[ok["goal"].fillna(False).astype(bool)]
    row["ttg"] = _mean(reached["ttg"])
    row["ttg_all"] = _mean(ok["duration"])
    row["jerk"] = _mean(ok["jerk"])
    row["comfort"] = _mean(ok["comfort"])
    steps = ok["steps"].to_numpy(dtype=float)
    exec_ms = ok["exec_ms"].to_numpy(dtype=float)
    row["exec_ms"] = float((exec_ms * steps).sum() / steps.sum()) if n and steps.sum() > 0 else None
    row["exec_ms_p95"] = _mean(ok["exec_ms_p95"])
    row["min_ped_distance"] = _mean(ok["min_ped_distance"])
    row["impact_speed"] = _mean(ok["impact_speed"])
    row["si_pass"] = bool(
        n and row["crash_pct"] < config.SI_CRASH_LIMIT and row["near_miss_pct"] < config.SI_NEAR_MISS_LIMIT
    )
    row["si_verdict"] = si_verdict(row) if n else None
    return row


def si_verdict(row) -> str:
    """Whether a scenario passes the SI's lines clearly, fails one clearly, or sits within noise of them
    (on the Wilson intervals of ``per_scenario``'s row, in %)."""
    crash, near = config.SI_CRASH_LIMIT, config.SI_NEAR_MISS_LIMIT
    if row["crash_hi"] < crash and row["near_miss_hi"] < near:
        return PASSES
    if row["crash_lo"] >= crash or row["near_miss_lo"] >= near:
        return FAILS
    return NOISE


def per_scenario(df: pd.DataFrame) -> pd.DataFrame:
    """One row per (method, scenario)."""
    rows = [_scenario_row(label, scenario, g) for (label, scenario), g in df.groupby(["method_label", "scenario"])]
    return pd.DataFrame(rows)


def safety_index(scen: pd.DataFrame) -> int:
    ok = (scen["crash_pct"] < config.SI_CRASH_LIMIT) & (scen["near_miss_pct"] < config.SI_NEAR_MISS_LIMIT)
    return int((ok & (scen["episodes"] > 0)).sum())


def si_bootstrap(
    scen: pd.DataFrame,
    label: str,
    resamples: int = config.SI_BOOTSTRAP_RESAMPLES,
    seed: int = config.SI_BOOTSTRAP_SEED,
) -> np.ndarray:
    """The SI of each of ``resamples`` bootstrap resamples of one method's scenes, each scenario's
    resampled within it (``scen``: that method's ``per_scenario`` rows).

    Drawing n_s episodes with replacement from a scenario's n_s is one multinomial draw of its
    (crash, near-miss, neither) counts; the generator is seeded with ``seed`` and the label, so a row's
    interval does not depend on the other rows."""
    scen = scen[scen["episodes"] > 0]
    n = scen["episodes"].to_numpy(dtype=np.int64)
    if not n.size:
        return np.zeros(resamples, dtype=np.int64)
    counts = np.column_stack([scen["crash"], scen["near_miss"], n - scen["crash"] - scen["near_miss"]])
    rng = np.random.default_rng([seed, zlib.crc32(label.encode())])
    draws = rng.multinomial(n, counts / n[:, None], size=(resamples, n.size))  # (resample, scenario, outcome)
    crash_pct = 100.0 * draws[..., 0] / n
    near_pct = 100.0 * draws[..., 1] / n
    return ((crash_pct < config.SI_CRASH_LIMIT) & (near_pct < config.SI_NEAR_MISS_LIMIT)).sum(axis=1)


def si_interval(si: np.ndarray, level: float = config.SI_BOOTSTRAP_LEVEL) -> tuple[int, int]:
    """The percentile interval of bootstrap SIs (values that occurred)."""
    lo, hi = np.quantile(si, [(1 - level) / 2, (1 + level) / 2], method="inverted_cdf")
    return int(lo), int(hi)


def verdict_table(scen: pd.DataFrame) -> pd.DataFrame:
    """Method x scenario: ``pass``/``fail`` where the scenario passes or fails the SI's lines clearly,
    ``pass?``/``fail?`` (the point estimate's side) where it is within noise of them."""
    scen = scen[scen["episodes"] > 0]
    cell = np.where(
        scen["si_verdict"] == PASSES,
        "pass",
        np.where(scen["si_verdict"] == FAILS, "fail", np.where(scen["si_pass"], "pass?", "fail?")),
    )
    return scen.assign(cell=cell).pivot(index="method", columns="scenario", values="cell").fillna("-")


def table1(df: pd.DataFrame, check: bool = True) -> pd.DataFrame:
    """Table 1: one row per method (see the module docstring for every column)."""
    if check:
        check_scene_sets(df)
    scen_all = per_scenario(df)
    rows = []
    for label, scen in scen_all.groupby("method", sort=False):
        g = df[df["method_label"] == label]
        scen = scen[scen["episodes"] > 0]
        n_eff = effective_n(scen["episodes"])
        si_lo, si_hi = si_interval(si_bootstrap(scen, label))
        verdicts = scen["si_verdict"]
        row = {
            "method": label,
            "SI": safety_index(scen),
            "SI_lo": si_lo,
            "SI_hi": si_hi,
            "SI_clear": int((verdicts == PASSES).sum()),
            "SI_noise": int((verdicts == NOISE).sum()),
            "SI_fail": int((verdicts == FAILS).sum()),
            "scenarios": len(scen),
            "scenes": len(set(zip(g["scene_key"], g["seed"], strict=True))),
            "episodes": int(scen["episodes"].sum()),
            "errors": int((g["status"] == "error").sum()),
        }
        for name in ("crash", "near_miss", "goal"):
            pct = float(scen[f"{name}_pct"].mean()) if len(scen) else math.nan
            lo, hi = wilson(pct / 100.0, n_eff)
            row[f"{name}_pct"], row[f"{name}_lo"], row[f"{name}_hi"] = pct, 100.0 * lo, 100.0 * hi
        for name in ("ttg", "ttg_all", "jerk", "comfort", "exec_ms", "exec_ms_p95"):
            row[name] = _mean(scen[name])
        row["training_time_s"] = _mean(g["training_time_s"]) if "training_time_s" in g else None
        versions = sorted(set(g["method_version"].dropna()))
        row["method_version"] = ",".join(versions)
        row["scenario_verdicts"] = dict(zip(scen["scenario"].astype(str), verdicts, strict=True))
        rows.append(row)
    return pd.DataFrame(rows)


def by_training_range(df: pd.DataFrame) -> pd.DataFrame:
    """Crash, near-miss and goal % of each row inside and outside the learners' training ranges
    (scenarios.scenes.TRAINING_RANGES), pooled over the row's scenes, with Wilson intervals: where a
    learner generalises and where it does not. Error episodes are left out, as in Table 1."""
    from hylear_sumo.scenarios.scenes import in_training_ranges

    ok = df[df["status"] == "ok"]
    inside = in_training_ranges(ok["scenario"].astype(str), ok["ped_speed"], ok["trigger"])
    where = np.where(inside, "inside", "outside")
    rows = []
    for (label, name), g in ok.groupby([ok["method_label"], where], sort=False):
        row = {"method": label, "training_range": name, "episodes": len(g)}
        for m in ("crash", "near_miss", "goal"):
            k = int(g[m].astype(bool).sum())
            lo, hi = wilson_counts(k, len(g))
            row[f"{m}_pct"], row[f"{m}_lo"], row[f"{m}_hi"] = 100.0 * k / len(g), 100.0 * lo, 100.0 * hi
        rows.append(row)
    return pd.DataFrame(rows).sort_values(["method", "training_range"], kind="stable", ignore_index=True)


def _display_by_training_range(t: pd.DataFrame) -> tuple[list[str], list[list[str]]]:
    head = ["method", "training range", "episodes", "crash % [95% CI]", "near-miss % [95% CI]", "goal % [95% CI]"]
    body = [
        [
            r["method"],
            r["training_range"],
            str(r["episodes"]),
            _rate(r, "crash"),
            _rate(r, "near_miss"),
            _rate(r, "goal"),
        ]
        for _, r in t.iterrows()
    ]
    return head, body


def render_verdicts(scen: pd.DataFrame) -> str:
    """:func:`verdict_table` as Markdown, one row per method, one column per scenario."""
    v = verdict_table(scen)
    return markdown_table(
        ["method", *map(str, v.columns)], [[m, *row] for m, row in zip(v.index, v.to_numpy().tolist())]
    )


# --- formatting ----------------------------------------------------------------------------------------
def fmt_number(value, digits: int = 2) -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    return f"{value:.{digits}f}"


def _rate(row, name: str) -> str:
    pct, lo, hi = (fmt_number(row[f"{name}_{k}"], 1) for k in ("pct", "lo", "hi"))
    return f"{pct} [{lo}, {hi}]"


def _hours(seconds) -> str:
    return "-" if seconds is None or not math.isfinite(seconds) else f"{seconds / 3600:.2f} h"


def _display_table1(t: pd.DataFrame) -> tuple[list[str], list[list[str]]]:
    head = [
        "method",
        "SI",
        "SI 95% CI",
        "clear / noise / fail",
        "crash % [95% CI]",
        "near-miss % [95% CI]",
        "goal %",
        "TTG s",
        "TTG all s",
        "comfort",
        "training",
        "exec ms",
        "scenes",
    ]
    body = [
        [
            r["method"],
            f"{r['SI']}/{r['scenarios']}",
            f"[{r['SI_lo']}, {r['SI_hi']}]",
            f"{r['SI_clear']} / {r['SI_noise']} / {r['SI_fail']}",
            _rate(r, "crash"),
            _rate(r, "near_miss"),
            fmt_number(r["goal_pct"], 1),
            fmt_number(r["ttg"]),
            fmt_number(r["ttg_all"]),
            fmt_number(r["comfort"]),
            _hours(r["training_time_s"]),
            fmt_number(r["exec_ms"], 3),
            str(r["scenes"]) + (f" ({r['errors']} err)" if r["errors"] else ""),
        ]
        for _, r in t.iterrows()
    ]
    return head, body


def _display_per_scenario(s: pd.DataFrame) -> tuple[list[str], list[list[str]]]:
    head = [
        "method",
        "scenario",
        "episodes",
        "crash % [95% CI]",
        "near-miss % [95% CI]",
        "goal %",
        "TTG s",
        "TTG all s",
        "jerk",
        "comfort",
        "exec ms",
        "errors",
        "SI verdict",
    ]
    body = [
        [
            r["method"],
            r["scenario"],
            str(r["episodes"]),
            _rate(r, "crash"),
            _rate(r, "near_miss"),
            fmt_number(r["goal_pct"], 1),
            fmt_number(r["ttg"]),
            fmt_number(r["ttg_all"]),
            fmt_number(r["jerk"]),
            fmt_number(r["comfort"]),
            fmt_number(r["exec_ms"], 3),
            str(r["errors"]),
            r["si_verdict"] or "-",
        ]
        for _, r in s.iterrows()
    ]
    return head, body


def markdown_table(head, body) -> str:
    widths = [max(len(h), *(len(r[i]) for r in body)) if body else len(h) for i, h in enumerate(head)]
    line = lambda cells: "| " + " | ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)) + " |"  # noqa: E731
    return "\n".join([line(head), "|" + "|".join("-" * (w + 2) for w in widths) + "|", *map(line, body)])


def _latex(head, body) -> str:
    esc = lambda t: t.replace("%", r"\%").replace("_", r"\_").replace("&", r"\&")  # noqa: E731
    lines = [
        r"\begin{tabular}{l" + "r" * (len(head) - 1) + "}",
        r"\toprule",
        " & ".join(map(esc, head)) + r" \\",
        r"\midrule",
        *(" & ".join(map(esc, r)) + r" \\" for r in body),
        r"\bottomrule",
        r"\end{tabular}",
    ]
    return "\n".join(lines)


def _json_ready(df: pd.DataFrame) -> list[dict]:
    out = []
    for rec in df.to_dict(orient="records"):
        clean = {}
        for k, v in rec.items():
            if isinstance(v, (np.integer,)):
                v = int(v)
            elif isinstance(v, (np.floating, float)):
                v = float(v) if math.isfinite(v) else None
            clean[k] = v
        out.append(clean)
    return out


def render(
    df: pd.DataFrame, fmt: str = "md", per_scenario_table: bool = False, training_range_table: bool = False
) -> str:
    """Text of Table 1 (or the per-scenario table, or the rows inside / outside the training ranges)
    from episode rows, in ``fmt``."""
    if fmt not in FORMATS:
        raise TableError(f"unknown format {fmt!r}: choose one of {', '.join(FORMATS)}")
    check_scene_sets(df)
    if training_range_table:
        data = by_training_range(df)
        if fmt == "json":
            return json.dumps(_json_ready(data), indent=2)
        if fmt == "csv":
            return data.to_csv(index=False, float_format="%.6g").rstrip("\n")
        head, body = _display_by_training_range(data)
        return markdown_table(head, body) if fmt == "md" else _latex(head, body)
    data = per_scenario(df) if per_scenario_table else table1(df, check=False)
    if fmt == "json":
        return json.dumps(_json_ready(data), indent=2)
    if fmt == "csv":
        flat = data.drop(columns=["scenario_verdicts"], errors="ignore")  # per scenario: the --per-scenario rows
        return flat.to_csv(index=False, float_format="%.6g").rstrip("\n")
    head, body = _display_per_scenario(data) if per_scenario_table else _display_table1(data)
    return markdown_table(head, body) if fmt == "md" else _latex(head, body)
