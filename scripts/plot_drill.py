#!/usr/bin/env python3
"""Figures and tables of the drill experiment (paper §VI-B, Fig. 9).

Reads DIR/drill.jsonl, written by ``pregrasp-bench run`` for drill scenes (one trace per run:
the drill's initial pose o_s, o_tau after every CHOMP iteration, the cost parts
and the torque check; lib/experiment/drill.h), and the scene files named in
DIR/manifest.json for the table and the drill's footprint.

    /usr/bin/python3 scripts/plot_drill.py DIR [--out OUTDIR] [--cases N] [--derate F]

Writes, into OUTDIR (default DIR):

* ``fig9_<scene>.png``: top-down views as the paper's Fig. 9, one panel per case
  (at most N cases per scene, default 6): the robot's pedestal and arm bases,
  the table, the drill at o_s (green), the optimizer's steps of o_tau (small dots)
  and the final o_tau (outline) for each weighting (one colour per weighting);
* ``drill_sweep.md`` and ``drill_sweep.csv``: per weighting, over all cases:
  success, the planar distance from the holding arm's base (joint 1 axis) at o_s
  and at o_tau, the translation |o_tau - o_s|, the rotation |theta_tau - theta_s|,
  u_f at o_s and at o_tau, the largest torque ratio max_j |tau_j| / effort_j at the
  lift (the trajectory's first waypoint) at o_s and at o_tau, and of the whole
  trajectory; with ``--derate F``, how many lifts at o_s and at o_tau would stay
  within F times the effort limits (a post-hoc reading of the same ratios).

The work is done by pgb/drill.py.

Exit codes: 0 success, 2 bad input (message on stderr).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import drill  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", help="run directory of `pregrasp-bench run` with drill scenes")
    ap.add_argument("--out", help="output directory (default DIR)")
    ap.add_argument("--cases", type=int, default=6, help="cases per scene in the figures")
    ap.add_argument("--derate", type=float, help="also count lifts within this share of the limits")
    a = ap.parse_args(argv)
    return drill.plot_drill(a.dir, a.out, a.cases, a.derate)


if __name__ == "__main__":
    sys.exit(main())
