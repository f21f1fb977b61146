#!/usr/bin/env python3
"""One Markdown page of a run directory: its manifest, run counts, tables and figures.

    python3 scripts/report.py DIR [--out FILE.md] [--bin build/pregrasp-bench] [--scenes-dir scenes]
                                  [--no-render] [--max-scenes 3] [--dpi 100]

Makes what the run directory supports and links it from DIR/report.md (or --out): the tables of
analyze.py (DIR/tables) and Fig. 6 / Fig. 8 of plot.py (DIR/figures) when DIR holds runs.jsonl;
the drill sweep tables and Fig. 9 of plot_drill.py when it holds drill.jsonl; the pictures of
render.py (scenes, cost maps, push paths, grasp poses, arm motion; DIR/figures); and tables and
figures already in the directory (a committed result without runs.jsonl). What cannot be made
(no runs.jsonl, no successful run, no scene file, no binary) gets a note in the page instead.
Works for any run directory: `run` (every protocol, book and drill scenes), `merge`, a shard,
an interrupted run, a directory whose runs all failed. See scripts/README.md.

The page is made by pgb/report.py.

Exit codes: 0 a page was written (notes included), 1 it could not be written, 2 bad usage
(DIR is not a directory, or holds none of runs.jsonl, runs.csv, summary.json, drill.jsonl).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import report  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", metavar="DIR", help="run directory")
    ap.add_argument("--out", help="the page (default DIR/report.md); figures go to DIR/figures")
    ap.add_argument("--bin", help="pregrasp-bench binary (default $PGB_BIN, else build/pregrasp-bench)")
    ap.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    ap.add_argument("--no-render", action="store_true", help="no render.py pictures (they need the binary)")
    ap.add_argument("--max-scenes", type=int, default=3, help="scenes with push, grasp and arm pictures")
    ap.add_argument("--dpi", type=float, default=100.0)
    a = ap.parse_args(argv)
    return report.make_report(a.dir, a.out, a.bin, a.scenes_dir, a.no_render, a.max_scenes, a.dpi)


if __name__ == "__main__":
    sys.exit(main())
