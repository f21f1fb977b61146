"""analyze.py's work: the tables of every group written as CSV and Markdown, and summary.md
with the manifest, the groups, the comparison with the paper's H1 figures and every table."""

import math
import os
import sys
from typing import List

from . import groups, records, stats
from .table import fnum, fpct
from .tables import alpha_table, comparison, group_tables

PAPER = {
    "success": "+29%",
    "cost": "12% lower",
    "cost_t": "t(50) = 16.58, p < 0.001",
    "time_t": "t(50) = 36.03, p < 0.001",
}


def paper_comparison(by_group, baseline: str, h1_protocol: str) -> List[str]:
    ref = records.REFERENCE_ALGORITHM
    out = ["## Comparison with the paper (H1, Sec. VI-A1)", ""]
    out.append(f"Ours: protocol `{h1_protocol}`, {ref} against {baseline}; "
               "cost and time on the cases where both succeed.")
    out.append("")
    h1 = [(k, rs) for k, rs in by_group.items() if k.protocol == h1_protocol]
    if not h1:
        out.append(f"No `{h1_protocol}` runs: comparison not available.")
        return out + [""]
    for key, runs in h1:
        best = groups.best_per_case(runs)
        if ref not in best or baseline not in best:
            out.append(f"{key.title()}: needs both {ref} and {baseline}; not available.")
            out.append("")
            continue
        cmp = comparison(best, ref, baseline)
        c, n = cmp["counts"], cmp["paired_cases"]
        rr = (c["both"] + c["ref_only"]) / n if n else math.nan
        br = (c["both"] + c["other_only"]) / n if n else math.nan
        diff = 100 * (rr - br)
        rel = 100 * (rr - br) / br if br > 0 else math.nan
        rm, om = stats.mean_sd(cmp["ref_cost"])[0], stats.mean_sd(cmp["other_cost"])[0]
        imp = stats.improvement_pct(rm, om)
        cs = cmp["common"]
        time_t = stats.paired_t([best[ref][x].time_s for x in cs], [best[baseline][x].time_s for x in cs])
        rel_text = f", relative {rel:+.1f}%" if math.isfinite(rel) else ""
        ours_success = (f"{diff:+.1f} percentage points ({fpct(100 * rr)} vs {fpct(100 * br)}, "
                        f"n = {n}{rel_text}; McNemar {stats.format_p(cmp['mcnemar_p'])})") if n else "n/a"
        if math.isfinite(imp):
            ours_cost = f"{abs(imp):.1f}% {'lower' if imp >= 0 else 'higher'} ({fnum(rm)} vs {fnum(om)})"
        else:
            ours_cost = "n/a"
        out += [f"### {key.title()}", "",
                "| measure | paper | ours |", "|---|---|---|",
                f"| success rate | {PAPER['success']} | {ours_success} |",
                f"| cost (both succeed) | {PAPER['cost']} | {ours_cost} |",
                f"| cost t-test | {PAPER['cost_t']} | {cmp['cost_t'].report()} |",
                f"| time t-test | {PAPER['time_t']} | {time_t.report()} |", ""]
    out.append("The paper's +29% does not say whether it is relative or in percentage points; "
               "both are given for ours.")
    return out + [""]


def write_summary(path, run_dir, manifest, runs, warnings, by_group, tables_by_group, baseline, h1_protocol):
    lines = ["# pregrasp-bench results", ""]
    lines.append(f"Run directory: `{run_dir}`; {len(runs)} records.")
    fields = records.manifest_fields(manifest)
    if fields:
        lines += ["", "| manifest | value |", "|---|---|"]
        lines += [f"| {k} | `{v}` |" for k, v in fields]
    if warnings:
        lines += ["", f"Warnings ({len(warnings)}):", ""] + [f"* {w}" for w in warnings]
    lines += ["", "| task | protocol | alpha | runs | algorithms |", "|---|---|---|---|---|"]
    for key, rs in by_group.items():
        algs = ", ".join(groups.order_algorithms({r.algorithm for r in rs}))
        lines.append(f"| {key.task} | {key.protocol} | {'' if key.alpha is None else f'{key.alpha:g}'} "
                     f"| {len(rs)} | {algs} |")
    lines += [""] + paper_comparison(by_group, baseline, h1_protocol)
    for key, tables in tables_by_group:
        lines += [f"## {key.title()}", ""]
        reduced = groups.repeated_cases(by_group[key]) if key in by_group else 0
        if reduced:
            lines += [f"{reduced} runs repeat a (case, algorithm) and were reduced to the best run.", ""]
        for t in tables:
            if t.name == "budget":
                # The per-case listing is long: the summary keeps the overview.
                lines += [f"### {t.title}", ""] + t.notes + ["", f"Per case: `{key.prefix()}_budget.csv`.", ""]
                continue
            lines.append(t.markdown(level=3))
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines).rstrip() + "\n")


def analyze(path: str, out: str, baseline: str, h1_protocol: str) -> int:
    """Reads the runs of ``path`` (a run directory or its runs.jsonl) and writes the tables and
    summary.md into ``out`` (default DIR/tables); returns the exit code."""
    warnings: List[str] = []

    def collect(msg):
        warnings.append(msg)
        records.warn(msg)

    try:
        runs = records.load_runs(path, warn_fn=collect)
    except records.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return records.EXIT_BAD_INPUT
    manifest = records.load_manifest(path, warn_fn=collect)
    run_dir = path if os.path.isdir(path) else (os.path.dirname(path) or ".")
    outdir = out or os.path.join(run_dir, "tables")
    if not any(r.algorithm == baseline for r in runs):
        collect(f"baseline algorithm {baseline} has no runs")

    by_group = groups.split_groups(runs)
    tables_by_group = [(key, group_tables(key, rs, baseline)) for key, rs in by_group.items()]
    try:
        os.makedirs(outdir, exist_ok=True)
        written = write_tables(outdir, runs, tables_by_group)
        write_summary(os.path.join(outdir, "summary.md"), path, manifest, runs, warnings, by_group,
                      tables_by_group, baseline, h1_protocol)
    except OSError as e:
        print(f"error: cannot write to {outdir}: {e}", file=sys.stderr)
        return 1
    print(f"{len(runs)} runs, {len(by_group)} groups: wrote {written + 1} files to {outdir}")
    return records.EXIT_OK


def write_tables(outdir: str, runs, tables_by_group) -> int:
    """Every group's tables, then per task the cost against α (appended to tables_by_group for
    the summary); returns the number of files written."""
    written = 0
    for key, tables in tables_by_group:
        for t in tables:
            t.write(outdir, key.prefix())
            written += 2
    for task in sorted({r.task for r in runs if r.protocol == "alpha_sweep"}):
        t = alpha_table([r for r in runs if r.task == task], task)
        t.write(outdir, f"{task}_alpha_sweep")
        tables_by_group.append((groups.GroupKey(task, "alpha_sweep", None), [t]))
        written += 2
    return written
