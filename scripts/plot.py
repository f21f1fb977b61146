#!/usr/bin/env python3
"""Figures in the manner of the paper's Fig. 6 and Fig. 8 from a run directory.

    python3 scripts/plot.py DIR [--out OUTDIR] [--dpi 100] [--h1-protocol time_matched]
                                [--fig8-cases common|all]

Writes, per task, OUTDIR/fig6_<task>.png (H1: success rate, cost on common
successes, planning time) and OUTDIR/fig8_<task>.png (H2: total cost vs alpha).
A figure whose protocol has no runs is skipped with a message. OUTDIR defaults
to DIR/figures. See scripts/README.md; the figures are drawn by pgb/figures.py.

Exit codes: 0 success (also when figures were skipped), 2 bad input or usage,
1 an output file cannot be written.
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import figures, records  # noqa: E402


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description="Fig. 6 and Fig. 8 from a pregrasp-bench run directory.")
    parser.add_argument("dir", metavar="DIR", help="run directory holding runs.jsonl")
    parser.add_argument("--out", metavar="OUTDIR", help="output directory (default DIR/figures)")
    parser.add_argument("--dpi", type=float, default=100.0,
                        help="resolution; Fig. 6 is 12 x 4 in, Fig. 8 is 6 x 4.5 in (default %(default)s)")
    parser.add_argument("--h1-protocol", default=records.H1_PROTOCOL, choices=records.PROTOCOLS,
                        help="protocol Fig. 6 shows (default %(default)s)")
    parser.add_argument("--fig8-cases", default="common", choices=("common", "all"),
                        help="Fig. 8 over the cases where all algorithms succeed at each alpha "
                             "(common, default) or over every successful run (all)")
    args = parser.parse_args(argv)
    if not args.dpi > 0:
        parser.error("--dpi must be positive")
    return figures.plot(args.dir, args.out, args.dpi, args.h1_protocol, args.fig8_cases == "common")


if __name__ == "__main__":
    sys.exit(main())
