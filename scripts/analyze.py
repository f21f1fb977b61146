#!/usr/bin/env python3
"""Tables and statistics from a pregrasp-bench run directory.

    python3 scripts/analyze.py DIR [--out OUTDIR] [--baseline-algorithm startset_chomp]

Reads DIR/runs.jsonl (and DIR/manifest.json when present) and writes, for each
task, protocol and (for alpha_sweep) alpha, Markdown and CSV tables to OUTDIR
(default DIR/tables), plus OUTDIR/summary.md. See scripts/README.md; the work is
done by pgb/analysis.py and pgb/tables.py.

Exit codes: 0 success, 2 bad input or usage, 1 an output file cannot be written.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import analysis, records  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Tables and statistics from a pregrasp-bench run directory.")
    parser.add_argument("dir", metavar="DIR", help="run directory holding runs.jsonl")
    parser.add_argument("--out", metavar="OUTDIR", help="output directory (default DIR/tables)")
    parser.add_argument("--baseline-algorithm", default=records.DEFAULT_BASELINE,
                        help="algorithm the time t-test and the paper comparison use as baseline "
                             "(default %(default)s)")
    parser.add_argument("--h1-protocol", default=records.H1_PROTOCOL, choices=records.PROTOCOLS,
                        help="protocol compared with the paper's H1 figures (default %(default)s)")
    args = parser.parse_args(argv)
    return analysis.analyze(args.dir, args.out, args.baseline_algorithm, args.h1_protocol)


if __name__ == "__main__":
    sys.exit(main())
