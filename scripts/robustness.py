#!/usr/bin/env python3
"""H1 across the points of one or more sweeps: a Markdown table of success and cost per point.

    python3 scripts/robustness.py [SWEEP_DIR ...] [--runs LABEL=RUNS ...] [--out FILE.md]

Each SWEEP_DIR is a directory written by `pregrasp-bench sweep` (its sweep.json lists the
points, each a run directory); each --runs adds one point of its own, LABEL, from a run
directory or a runs.jsonl file (e.g. the main experiments' runs beside a sweep's other points). Per point and protocol the table gives the book cases, the
successes of Reconfiguration, Pre-Grasp and Start-Set CHOMP and best-of, Start-Set's
`unreachable` failures (a start no push reaches: on the paper's reachable surface, one an
obstacle occupies), H1's success gap (Reconfiguration - Start-Set, in points of the cases)
with its scene-clustered 95 % interval (cluster bootstrap, pgb.stats) and the exact McNemar p
of the paired cases (which counts cases as independent), and the mean total cost of
Reconfiguration against Start-Set on the cases both solve.

Exit codes: 0 success, 2 bad input or usage, 1 the output cannot be written.
"""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import records, stats  # noqa: E402

ALGORITHMS = ("reconfiguration_chomp", "pregrasp_chomp", "startset_chomp", "best_of")


def point_rows(sweep_dir: str):
    """(point name, protocol, runs) per point of a sweep directory, in the index's order."""
    index_path = os.path.join(sweep_dir, "sweep.json")
    try:
        with open(index_path, "r", encoding="utf-8") as f:
            index = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise records.InputError(f"{index_path}: cannot read the sweep index: {e}") from e
    for p in index.get("points", []):
        runs = [r for r in records.load_runs(os.path.join(sweep_dir, p["dir"])) if r.task == "book"]
        protocols = sorted({r.protocol for r in runs})
        for protocol in protocols:
            # The sweep's directory names it: points of two sweeps may share a name.
            label = f"{os.path.basename(os.path.normpath(sweep_dir))}: {p['name']}"
            yield label, protocol, [r for r in runs if r.protocol == protocol]


def labelled_rows(spec: str):
    """(label, protocol, runs) per protocol of the runs named by LABEL=RUNS."""
    label, sep, path = spec.rpartition("=")  # a label may hold "=", as a point name does
    if not sep or not label or not path:
        raise records.InputError(f"--runs {spec!r}: expected LABEL=RUNS (a run directory or runs.jsonl)")
    runs = [r for r in records.load_runs(path) if r.task == "book"]
    for protocol in sorted({r.protocol for r in runs}):
        yield label, protocol, [r for r in runs if r.protocol == protocol]


def summarize(runs):
    """The table row's numbers for one point's runs of one protocol."""
    by = {a: {(r.scene, r.seed): r for r in runs if r.algorithm == a} for a in ALGORITHMS}
    cases = sorted(set().union(*[set(v) for v in by.values()]))
    n = len(cases)
    ok = {a: sum(1 for c in cases if c in by[a] and by[a][c].success) for a in ALGORITHMS}
    rec, sset = by["reconfiguration_chomp"], by["startset_chomp"]
    b = sum(1 for c in cases if c in rec and c in sset and rec[c].success and not sset[c].success)
    c_ = sum(1 for c in cases if c in rec and c in sset and sset[c].success and not rec[c].success)
    both = [c for c in cases if c in rec and c in sset and rec[c].success and sset[c].success]
    paired = [c for c in cases if c in rec and c in sset]
    scenes = sorted({c[0] for c in paired})
    clusters = [([int(rec[c].success) for c in paired if c[0] == sc],
                 [int(sset[c].success) for c in paired if c[0] == sc]) for sc in scenes]
    _, lo, hi = stats.success_difference_clustered(clusters)
    cost_r = sum(rec[c].cost_total for c in both) / len(both) if both else float("nan")
    cost_s = sum(sset[c].cost_total for c in both) / len(both) if both else float("nan")
    return {
        "n": n,
        "ok": ok,
        "gap": 100.0 * (ok["reconfiguration_chomp"] - ok["startset_chomp"]) / n if n else float("nan"),
        "p": stats.mcnemar_exact(b, c_),
        "discordant": (b, c_),
        "both": len(both),
        "scenes": len(scenes),
        "gap_ci": (100.0 * lo, 100.0 * hi),
        "s_unreachable": sum(1 for c in cases if c in sset and sset[c].status == "unreachable"),
        "cost_r": cost_r,
        "cost_s": cost_s,
    }


def table(sweep_dirs, labelled=()) -> str:
    lines = [
        "| point | protocol | scenes | cases | Reconfiguration | Pre-Grasp | Start-Set | best-of | "
        "Start-Set unreachable | H1 gap R − S (points) [scene-clustered 95 %] | "
        "McNemar p (R only / S only) | cost R vs S (both succeed) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    points = [row for d in sweep_dirs for row in point_rows(d)]
    points += [row for spec in labelled for row in labelled_rows(spec)]
    if not points:
        raise records.InputError("no points: give a sweep directory or --runs LABEL=RUNS")
    for name, protocol, runs in points:
        s = summarize(runs)
        ok = s["ok"]
        diff = (100.0 * (s["cost_r"] / s["cost_s"] - 1.0)) if s["both"] else float("nan")
        lines.append(
            f"| {name} | {protocol} | {s['scenes']} | {s['n']} | {ok['reconfiguration_chomp']} | "
            f"{ok['pregrasp_chomp']} | {ok['startset_chomp']} | {ok['best_of']} | "
            f"{s['s_unreachable']} | {s['gap']:+.1f} [{s['gap_ci'][0]:+.1f}, {s['gap_ci'][1]:+.1f}] | "
            f"{stats.format_p(s['p'])} ({s['discordant'][0]} / "
            f"{s['discordant'][1]}) | {s['cost_r']:.2f} vs {s['cost_s']:.2f} ({diff:+.1f} %, "
            f"{s['both']} cases) |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="H1 across the points of sweeps.")
    parser.add_argument("dirs", metavar="SWEEP_DIR", nargs="*", help="directories of pregrasp-bench sweep")
    parser.add_argument("--runs", metavar="LABEL=RUNS", action="append", default=[],
                        help="one more point: a run directory or runs.jsonl, named LABEL")
    parser.add_argument("--out", metavar="FILE", help="write the table here (default: standard output)")
    args = parser.parse_args(argv)
    try:
        text = table(args.dirs, args.runs)
    except records.InputError as e:
        print(f"robustness.py: {e}", file=sys.stderr)
        return 2
    if not args.out:
        sys.stdout.write(text)
        return 0
    try:
        with open(args.out, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as e:
        print(f"robustness.py: {args.out}: cannot write: {e.strerror or e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
