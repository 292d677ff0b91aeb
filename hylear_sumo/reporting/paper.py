"""The paper's Table 1 (Gupta & Klusch, HyLEAR; shared/paper/hylear.md), to show beside ours.

Measured on CARLA-CTS1 on an NVIDIA DGX-1; means over its scenarios. Not comparable number for
number (another simulator, another scene grid, comfort from the planned path's risk, exec on a GPU
server): the comparison is of the ranking of the methods, which the claims (``reporting.claims``) test.
"""

from __future__ import annotations

import pandas as pd

#: method label here -> (SI, crash %, near-miss %, TTG s, comfort, training days, exec ms); None: N/A.
PAPER_TABLE1: dict[str, tuple] = {
    "navsac-p": (1, 21.44, 9.24, 17.57, 0.262, 10, 60.29),
    "is-despot-p": (1, 21.01, 6.05, 16.20, 0.689, None, 259.56),
    "a2c-cadrl-p": (0, 25.14, 11.47, 14.26, 1.010, 4, 58.57),
    "hyleap": (4, 19.26, 7.41, 16.16, 0.803, 5, 215.80),
    "hylear": (5, 19.88, 8.49, 15.86, 1.064, 3, 71.50),
}
COLUMNS = ("SI", "crash_pct", "near_miss_pct", "ttg", "comfort", "training_days", "exec_ms")


def paper_table() -> pd.DataFrame:
    """The paper's Table 1 as a frame, one row per method (our labels), SI of 12 scenarios."""
    rows = [{"method": m, **dict(zip(COLUMNS, v, strict=True))} for m, v in PAPER_TABLE1.items()]
    return pd.DataFrame(rows)


def paper_method(label: str) -> str:
    """The paper's row a label of ours stands for: the method itself, or a learned method run from
    given weights only (``navsac-p:weights=…``); a label with other options has no paper row."""
    name, _, options = label.partition(":")
    return name if not options or (options.startswith("weights=") and ";" not in options) else label


def beside(ours: pd.DataFrame) -> pd.DataFrame:
    """Our Table 1 (``metrics.table.table1``) and the paper's, side by side for the methods of either."""
    mine = ours.set_index("method")
    paper = paper_table().set_index("method")
    matched = {paper_method(m) for m in mine.index} & set(paper.index)
    rows = []
    for m in list(dict.fromkeys([*mine.index, *(p for p in paper.index if p not in matched)])):
        key = paper_method(m) if m in mine.index else m
        r = {"method": m}
        for col, ours_col in (
            ("SI", "SI"),
            ("crash_pct", "crash_pct"),
            ("near_miss_pct", "near_miss_pct"),
            ("ttg", "ttg"),
            ("comfort", "comfort"),
            ("exec_ms", "exec_ms"),
        ):
            r[f"{col} (ours)"] = mine.loc[m, ours_col] if m in mine.index else None
            r[f"{col} (paper)"] = paper.loc[key, col] if key in paper.index else None
        rows.append(r)
    return pd.DataFrame(rows)


def render_beside(ours: pd.DataFrame) -> str:
    """:func:`beside` as a Markdown table (ours / paper in each cell)."""
    from hylear_sumo.reporting.table import fmt_number, markdown_table

    side = beside(ours)
    names = (("SI", 0), ("crash_pct", 2), ("near_miss_pct", 2), ("ttg", 2), ("comfort", 2), ("exec_ms", 2))
    head = ["method", "SI", "crash %", "near-miss %", "TTG s", "comfort", "exec ms"]
    head = [head[0]] + [f"{h} ours / paper" for h in head[1:]]
    body = []
    for _, r in side.iterrows():
        cells = [r["method"]]
        for name, digits in names:
            a, b = r[f"{name} (ours)"], r[f"{name} (paper)"]
            cells.append(f"{fmt_number(_float(a), digits)} / {fmt_number(_float(b), digits)}")
        body.append(cells)
    return markdown_table(head, body)


def _float(v):
    try:
        return None if v is None or pd.isna(v) else float(v)
    except (TypeError, ValueError):
        return None
