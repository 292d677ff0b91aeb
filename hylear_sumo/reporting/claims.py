"""The paper's claims, tested on paired episodes (docs/results.md).

Two methods are compared on the episodes they both finished on the same (scene, seed): a paired
design, so the scene-to-scene variation (a pedestrian stepping out 5 m ahead is hard for everyone)
cancels. Crashes: McNemar's test on the discordant pairs (b = A crashed where B did not, c = the
reverse), exact two-sided binomial p = min(1, 2 P(X <= min(b, c))), X ~ Bin(b + c, 1/2), over all
scenes and per scenario. Comfort and decision time: the exact sign test on the per-scene differences
(ties dropped), the same binomial. Each comparison is ``supported`` (the claimed direction, p < alpha),
``contradicted`` (the other direction, p < alpha) or ``not significant``; p-values are per comparison,
not corrected for the number of comparisons (per-scenario rows are twelve tests each). SI (a count
over scenarios) and training time (one figure per method) have no test: they are compared as numbers,
the SI with its bootstrap interval beside it (``reporting.table.si_bootstrap``).

The claims (methods.md, "Anchors"): the hybrids (``hylear``, ``hyleap``) are safer than the single
methods (``is-despot-p``, ``navsac-p``, ``a2c-cadrl-p``); HyLEAR has the best SI and comfort, trains
fastest of the learners and decides far faster (``FAR_FASTER`` times or more) than the planners.
A comparison whose methods have no results is ``not testable``.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

#: Significance level of every comparison.
ALPHA = 0.05
#: "Decides far faster": mean decision time per step at most 1 / FAR_FASTER of the planner's.
FAR_FASTER = 2.0
HYBRIDS = ("hylear", "hyleap")
SINGLES = ("is-despot-p", "navsac-p", "a2c-cadrl-p")
LEARNERS = ("hylear", "hyleap", "navsac-p", "a2c-cadrl-p")
PLANNERS = ("is-despot-p", "is-despot", "hyleap")
HYLEAR = "hylear"


@dataclass(frozen=True)
class Paired:
    """A paired comparison of A and B: pairs, pairs where each is the better, exact two-sided p."""

    pairs: int
    a_better: int  # McNemar: B crashed where A did not; sign test: A's value is the better
    b_better: int
    p: float

    def verdict(self, alpha: float = ALPHA) -> str:
        """Against the claim "A is better than B"."""
        if self.p < alpha and self.a_better > self.b_better:
            return "supported"
        if self.p < alpha and self.b_better > self.a_better:
            return "contradicted"
        return "not significant"


def binomial_two_sided(k: int, n: int) -> float:
    """Exact two-sided p of k (or fewer, or as few on the other side) successes in n fair trials."""
    if n == 0:
        return 1.0
    lo = min(k, n - k)
    tail = sum(math.comb(n, i) for i in range(lo + 1)) / (1 << n)  # exact integers: 2.0**n overflows past n = 1023
    return min(1.0, 2.0 * tail)


def mcnemar(crash_a, crash_b) -> Paired:
    """McNemar's exact test on paired crash flags (arrays aligned by scene): A better = only B crashed."""
    a = np.asarray(crash_a, dtype=bool)
    b = np.asarray(crash_b, dtype=bool)
    only_a, only_b = int((a & ~b).sum()), int((~a & b).sum())
    return Paired(len(a), only_b, only_a, binomial_two_sided(only_a, only_a + only_b))


def sign_test(values_a, values_b, higher_is_better: bool) -> Paired:
    """Exact sign test on paired values (ties and unknown values dropped)."""
    a = np.asarray(values_a, dtype=float)
    b = np.asarray(values_b, dtype=float)
    ok = np.isfinite(a) & np.isfinite(b)
    d = (a[ok] - b[ok]) * (1.0 if higher_is_better else -1.0)
    better, worse = int((d > 0).sum()), int((d < 0).sum())
    return Paired(int(ok.sum()), better, worse, binomial_two_sided(better, better + worse))


def paired_frame(df: pd.DataFrame, a: str, b: str) -> pd.DataFrame:
    """One row per (scene, seed) that both methods finished (``ok``): columns ``<metric>_a``, ``_b``."""
    ok = df[df["status"] == "ok"]
    cols = ["scene_key", "seed", "scenario", "crash", "comfort", "exec_ms"]
    left = ok[_matches(ok, a)][cols]
    right = ok[_matches(ok, b)][cols].drop(columns="scenario")
    return left.merge(right, on=["scene_key", "seed"], suffixes=("_a", "_b"))


def resolve_label(df: pd.DataFrame, method: str) -> str | None:
    """The row label a claim's method stands for: the label itself; else, for a method name, its only
    label in ``df``, or the label of its default options (a learned method's shipped weights, whose
    options name only the weights' hash); None where absent or ambiguous."""
    labels = df["method_label"]
    if (labels == method).any():
        return method
    own = df[df["method"] == method]
    names = sorted(set(own["method_label"]))
    if len(names) == 1:
        return names[0]
    default = own["options"].map(lambda o: o == "{}" or set(json.loads(o)) == {"weights"})
    names = sorted(set(own.loc[default, "method_label"]))
    return names[0] if len(names) == 1 else None


def _matches(df: pd.DataFrame, method: str) -> pd.Series:
    label = resolve_label(df, method)
    return df["method_label"] == label if label is not None else pd.Series(False, index=df.index)


def _present(df: pd.DataFrame, method: str) -> bool:
    return bool(_matches(df, method).any())


@dataclass(frozen=True)
class Finding:
    claim: str
    comparison: str  # "A vs B" or the method
    scope: str  # "all" or a scenario id
    verdict: str
    pairs: int | None
    a_better: int | None
    b_better: int | None
    p: float | None
    numbers: str  # the figures behind the verdict, in words


def compare_crashes(df: pd.DataFrame, a: str, b: str, claim: str, per_scenario: bool = True) -> list[Finding]:
    """ "A crashes less than B": McNemar over all paired scenes, then per scenario."""
    pairs = paired_frame(df, a, b)
    groups = [("all", pairs)] + (sorted(pairs.groupby("scenario"), key=lambda g: g[0]) if per_scenario else [])
    out = []
    for scope, g in groups:
        ca, cb = g["crash_a"].fillna(False).to_numpy(bool), g["crash_b"].fillna(False).to_numpy(bool)
        t = mcnemar(ca, cb)
        text = "no paired scenes"
        if t.pairs:
            text = (
                f"pooled crash {100 * ca.mean():.1f} % vs {100 * cb.mean():.1f} % of {t.pairs} paired scenes; "
                f"only {a} crashed {t.b_better}, only {b} crashed {t.a_better}"
            )
        out.append(
            Finding(
                claim,
                f"{a} vs {b}",
                scope,
                t.verdict() if t.pairs else "not testable",
                t.pairs,
                t.a_better,
                t.b_better,
                t.p,
                text,
            )
        )
    return out


def _compare_values(df, a, b, metric, higher_is_better, claim, ratio_needed=None) -> Finding:
    pairs = paired_frame(df, a, b)
    t = sign_test(pairs[f"{metric}_a"], pairs[f"{metric}_b"], higher_is_better)
    ma, mb = pd.to_numeric(pairs[f"{metric}_a"]).mean(), pd.to_numeric(pairs[f"{metric}_b"]).mean()
    verdict = t.verdict() if t.pairs else "not testable"
    text = f"mean {metric} {ma:.3g} vs {mb:.3g} on {t.pairs} paired scenes"
    text += f"; {a} better in {t.a_better}, {b} in {t.b_better}"
    if ratio_needed is not None and t.pairs:
        ratio = mb / ma if ma > 0 else math.inf
        text += f"; {ratio:.1f}x faster (claim needs {ratio_needed:g}x)"
        if verdict == "supported" and ratio < ratio_needed:
            verdict = "contradicted"  # significantly faster, but not far faster
    return Finding(claim, f"{a} vs {b}", "all", verdict, t.pairs, t.a_better, t.b_better, t.p, text)


def _missing(claim: str, comparison: str, missing: list[str]) -> Finding:
    return Finding(
        claim, comparison, "all", "not testable", None, None, None, None, "no results for " + ", ".join(missing)
    )


def paper_claims(df: pd.DataFrame, per_scenario: bool = True, table: pd.DataFrame | None = None) -> pd.DataFrame:
    """Every claim of the paper that the methods in ``df`` allow, as a frame of :class:`Finding` rows.

    ``table`` is :func:`metrics.table.table1` of ``df`` (computed when not given) for SI and training.
    """
    from hylear_sumo.reporting.table import table1

    found: list[Finding] = []
    claim = "the hybrids are safer than the single methods"
    for h in HYBRIDS:
        for s in SINGLES:
            missing = [m for m in (h, s) if not _present(df, m)]
            found += (
                [_missing(claim, f"{h} vs {s}", missing)] if missing else compare_crashes(df, h, s, claim, per_scenario)
            )
    hylear = resolve_label(df, HYLEAR)
    others = [m for m in sorted(set(df["method_label"])) if m != hylear]
    has_hylear = hylear is not None
    if table is None:
        table = table1(df)
    t = table.set_index("method")
    claim = "HyLEAR has the best SI"
    if not has_hylear:
        found.append(_missing(claim, HYLEAR, [HYLEAR]))
    else:
        si = t["SI"].astype(int)
        best_other = si.drop(hylear).max() if len(si) > 1 else None
        verdict = (
            "not testable"
            if best_other is None
            else "supported"
            if si[hylear] > best_other
            else "contradicted"
            if si[hylear] < best_other
            else "not supported (tie)"
        )
        text = ", ".join(f"{m} {int(v)}{_si_range(t.loc[m])}" for m, v in si.sort_values(ascending=False).items())
        found.append(
            Finding(claim, HYLEAR, "all", verdict, None, None, None, None, f"SI [bootstrap 95 %] (no test): {text}")
        )
    claim = "HyLEAR has the best comfort"
    for other in others:
        if not has_hylear:
            found.append(_missing(claim, f"{HYLEAR} vs {other}", [HYLEAR]))
            break
        found.append(_compare_values(df, HYLEAR, other, "comfort", True, claim))
    claim = "HyLEAR trains fastest of the learners"
    labels = {m: resolve_label(df, m) for m in LEARNERS}
    learners = {m: t.loc[labels[m], "training_time_s"] for m in LEARNERS if labels[m] in t.index}
    known = {m: v for m, v in learners.items() if v is not None and np.isfinite(v)}
    if HYLEAR not in known or len(known) < 2:
        need = [m for m in LEARNERS if m not in known]
        found.append(_missing(claim, HYLEAR, need if HYLEAR not in known else [m for m in need if m != HYLEAR]))
    else:
        fastest = min(known, key=known.get)
        verdict = "supported" if fastest == HYLEAR else "contradicted"
        text = ", ".join(f"{m} {v / 3600:.2f} h" for m, v in sorted(known.items(), key=lambda kv: kv[1]))
        found.append(Finding(claim, HYLEAR, "all", verdict, None, None, None, None, f"training (no test): {text}"))
    claim = "HyLEAR decides far faster than the planners"
    for planner in PLANNERS:
        missing = [m for m in (HYLEAR, planner) if not _present(df, m)]
        if missing:
            found.append(_missing(claim, f"{HYLEAR} vs {planner}", missing))
        else:
            found.append(_compare_values(df, HYLEAR, planner, "exec_ms", False, claim, ratio_needed=FAR_FASTER))
    return pd.DataFrame([asdict(f) for f in found])


def _si_range(row) -> str:
    """`` [lo, hi]``, the SI's bootstrap interval of a Table 1 row (nothing for a table without one)."""
    lo, hi = row.get("SI_lo"), row.get("SI_hi")
    return "" if lo is None or pd.isna(lo) else f" [{int(lo)}, {int(hi)}]"


def render_findings(findings: pd.DataFrame, fmt: str = "md") -> str:
    """The findings as a Markdown table (``md``), CSV or JSON."""
    if fmt == "csv":
        return findings.to_csv(index=False, float_format="%.6g").rstrip("\n")
    if fmt == "json":
        return findings.to_json(orient="records", indent=2)
    head = ["claim", "comparison", "scope", "verdict", "p", "numbers"]
    rows = [
        [
            r["claim"],
            r["comparison"],
            str(r["scope"]),
            r["verdict"],
            "-" if r["p"] is None or not np.isfinite(r["p"]) else f"{r['p']:.3g}",
            r["numbers"],
        ]
        for _, r in findings.iterrows()
    ]
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(head)]
    line = lambda cells: "| " + " | ".join(c.ljust(w) for c, w in zip(cells, widths, strict=True)) + " |"  # noqa: E731
    return "\n".join([line(head), "|" + "|".join("-" * (w + 2) for w in widths) + "|", *map(line, rows)])
