#!/usr/bin/env python3
"""Write new book scenes: the bundled robot, table, shelf, goal and constraint surface of
scenes/book_01.yaml, with obstacles and a book start drawn at random.

Each scene gets 1 to --max-obstacles obstacles on the table (tall boxes and mugs, as in the
bundled scenes), none within 0.25 m of the book's start, and the book's start anywhere on the
table at least 0.15 m from its edges, at any heading. The scenes model a world; nothing is
placed to help or hinder an algorithm. Draws come from random.Random(--seed), so the same
arguments write the same files.

    scripts/new_book_scenes.py --count 8 --seed 3 --out /tmp/new_scenes
    mkdir -p /tmp/new_scenes/seeds
    for f in /tmp/new_scenes/*.yaml; do
      build/pregrasp-bench seeds "$f" --out /tmp/new_scenes/seeds/$(basename "$f")
    done
    build/pregrasp-bench run /tmp/new_scenes/*.yaml --out /tmp/new_runs

(`run` looks for seeds/<name>.yaml beside each scene.)
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import book_scenes  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-obstacles", type=int, default=4)
    ap.add_argument("--prefix", default="newbook")
    ap.add_argument("--region", default=None,
                    help="x0,x1,y0,y1: where the obstacles stand (default: the whole table)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if a.count < 1 or a.max_obstacles < 1:
        sys.exit("error: --count and --max-obstacles must be >= 1")
    region = None
    if a.region:
        try:
            region = tuple(float(v) for v in a.region.split(","))
        except ValueError:
            region = ()
        if len(region) != 4 or region[0] >= region[1] or region[2] >= region[3]:
            sys.exit(f"error: --region: expected x0,x1,y0,y1 with x0 < x1 and y0 < y1, got {a.region}")
    book_scenes.write_scenes(a.out, a.count, a.seed, a.prefix, a.max_obstacles, region)


if __name__ == "__main__":
    main()
