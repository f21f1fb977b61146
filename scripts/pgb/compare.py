"""compare_runs.py's work: the records of two run directories compared by key, timings aside;
runs.csv without its timing columns and summary.json without its timing fields. Standard
library only."""

import csv
import json
import os
import sys

TIMING_COLUMNS = ("time_s", "optimize_s", "cost_map_s", "validate_s")


def keyed_records(d):
    """The records of d/runs.jsonl by key, without time_s and time (a repeated key is printed)."""
    out = {}
    with open(os.path.join(d, "runs.jsonl")) as f:
        for n, line in enumerate(f, 1):
            if not line.strip():
                continue
            r = json.loads(line)
            r.pop("time_s", None)
            r.pop("time", None)
            if r["key"] in out:
                print(f"{d}/runs.jsonl:{n}: key {r['key']} repeats")
            out[r["key"]] = r
    return out


def csv_rows(d):
    """The rows of d/runs.csv without the timing columns."""
    with open(os.path.join(d, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for c in TIMING_COLUMNS:
            row.pop(c, None)
    return rows


def summary(d):
    """d/summary.json without the groups' time_mean_s and time_median_s."""
    with open(os.path.join(d, "summary.json")) as f:
        s = json.load(f)
    for g in s.get("groups", {}).values():
        g.pop("time_mean_s", None)
        g.pop("time_median_s", None)
    return s


def compare(a, b):
    """Prints what differs between run directories a and b; returns the exit code (0: nothing
    does, 1: something does, 2: unreadable input)."""
    try:
        ra, rb = keyed_records(a), keyed_records(b)
        ca, cb = csv_rows(a), csv_rows(b)
        sa, sb = summary(a), summary(b)
    except (OSError, ValueError, KeyError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    bad = 0
    for k in sorted(set(ra) - set(rb)):
        print(f"only in {a}: {k}")
        bad += 1
    for k in sorted(set(rb) - set(ra)):
        print(f"only in {b}: {k}")
        bad += 1
    for k in sorted(set(ra) & set(rb)):
        if ra[k] != rb[k]:
            fields = sorted(f for f in set(ra[k]) | set(rb[k]) if ra[k].get(f) != rb[k].get(f))
            print(f"{k} ({ra[k]['scene']} seed {ra[k]['seed']} {ra[k]['algorithm']}): "
                  f"{', '.join(fields)} differ")
            bad += 1
    if ca != cb:
        print("runs.csv differs beyond the timing columns")
        bad += 1
    if sa != sb:
        print("summary.json differs beyond the timings")
        bad += 1
    ok = sum(1 for r in ra.values() if r["success"])
    print(f"{len(ra)} and {len(rb)} records ({ok} successful in {a}); "
          f"{len(set(ra) & set(rb))} common keys; {'identical' if not bad else f'{bad} differences'}"
          " apart from timings")
    return 0 if not bad else 1
