#!/usr/bin/env python3
"""Compares the records of two run directories, timings aside.

    python3 scripts/compare_runs.py DIR_A DIR_B

Records are matched by key (the order of runs.jsonl lines does not matter); every field but
``time_s`` and ``time`` must be equal. Also compares runs.csv without its timing columns
(row order included) and summary.json without ``time_mean_s`` / ``time_median_s``. Prints
what differs; exit 0 when nothing does, 1 otherwise, 2 on unreadable input.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import compare  # noqa: E402


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    return compare.compare(*sys.argv[1:])


if __name__ == "__main__":
    sys.exit(main())
