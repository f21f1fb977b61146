"""A table written both as CSV (raw values, full precision) and as Markdown (formatted), and the
number formatting of analyze.py's tables."""

import csv
import math
import os
from typing import List, Optional, Sequence


def fnum(x, digits: int = 4) -> str:
    """A number for Markdown: 4 significant digits, 'n/a' for missing/nan."""
    if x is None:
        return "n/a"
    if isinstance(x, float) and not math.isfinite(x):
        return "n/a"
    if isinstance(x, int):
        return str(x)
    return f"{x:.{digits}g}"


def fpct(x, digits: int = 1) -> str:
    if x is None or not math.isfinite(x):
        return "n/a"
    return f"{x:.{digits}f}%"


def csv_value(x):
    if x is None:
        return ""
    if isinstance(x, float):
        return "" if not math.isfinite(x) else repr(x)
    return x


class Table:
    """A table written both as CSV (raw values) and Markdown (formatted)."""

    def __init__(self, name: str, title: str, columns: Sequence[str]):
        self.name, self.title, self.columns = name, title, list(columns)
        self.rows: List[list] = []       # raw values for CSV
        self.md_rows: List[list] = []    # strings for Markdown
        self.notes: List[str] = []
        self.md_columns: Optional[List[str]] = None  # Markdown's own columns when they differ

    def add(self, raw: Sequence, md: Optional[Sequence[str]] = None) -> None:
        self.rows.append(list(raw))
        self.md_rows.append(list(md) if md is not None else [fnum(v) if not isinstance(v, str) else v
                                                             for v in raw])

    def markdown(self, level: int = 2) -> str:
        out = [f"{'#' * level} {self.title}", ""]
        if not self.rows:
            out.append("(no data)")
        else:
            cols = self.md_columns or self.columns
            out.append("| " + " | ".join(cols) + " |")
            out.append("|" + "|".join("---" for _ in cols) + "|")
            for r in self.md_rows:
                out.append("| " + " | ".join(r) + " |")
        for n in self.notes:
            out += ["", n]
        return "\n".join(out) + "\n"

    def write(self, outdir: str, prefix: str) -> None:
        base = os.path.join(outdir, f"{prefix}_{self.name}")
        with open(base + ".csv", "w", newline="", encoding="utf-8") as f:
            w = csv.writer(f)
            w.writerow(self.columns)
            for r in self.rows:
                w.writerow([csv_value(v) for v in r])
        with open(base + ".md", "w", encoding="utf-8") as f:
            f.write(self.markdown(level=1))
