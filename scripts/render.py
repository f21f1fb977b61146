#!/usr/bin/env python3
"""Pictures of scenes and runs: top-down scenes, push paths, grasp poses, cost maps, arm motion.

    python3 scripts/render.py scene   SCENE...                      [--out FILE.png]
    python3 scripts/render.py push    SCENE [--run DIR (--key KEY | --seed K [--algorithm A])] [--out FILE.png]
    python3 scripts/render.py grasps  SCENE --run DIR [--seed K]     [--out FILE.png]
    python3 scripts/render.py costmap SCENE...                      [--out FILE.png]
    python3 scripts/render.py arm     SCENE --run DIR (--key KEY | --seed K [--algorithm A]) [--out FILE.png]
    python3 scripts/render.py drill   DIR                            [--out FILE.png]
    python3 scripts/render.py run     DIR [--out OUTDIR] [--scenes-dir scenes] [--max-scenes N]

Common options, before or after the kind: --bin, --dpi, --plain-lattice. Everything geometric
(world poses of the obstacles and of the robot's links along a trajectory, the object's pose per
waypoint, the start-cost map, the push path with its pushed sides and the hand's positions) comes from `pregrasp-bench geometry` (path: --bin, else $PGB_BIN, else
build/pregrasp-bench); this script only draws. Images are PNG of a fixed size (the figure size
in inches times --dpi, default 100), written to a temporary file and renamed. See scripts/README.md.

Exit codes: 0 success (`run`: also when pictures were skipped, with a note), 1 the binary failed
or an output file cannot be written, 2 bad input or usage. The pictures are drawn by pgb/render/
(one module per kind).
"""

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb.render import commands  # noqa: E402
from pgb.render.geometry import binary_path  # noqa: E402


def build_parser():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    # The common options go before or after the kind; after it they override.
    common = argparse.ArgumentParser(add_help=False)
    for parser, default in ((ap, None), (common, argparse.SUPPRESS)):
        parser.add_argument("--bin", default=default,
                            help="pregrasp-bench binary (default $PGB_BIN, else build/pregrasp-bench)")
        parser.add_argument("--dpi", type=float, default=100.0 if default is None else default,
                            help="pixels per inch (default 100)")
        parser.add_argument("--plain-lattice", action="store_true", default=False if default is None else default,
                            help="cost maps and pushes on the lattice not restricted to the arms' reach "
                                 "(default: as the run was made, else restricted, as configs/book.yaml)")
    sub = ap.add_subparsers(dest="kind", required=True)

    def add(name, help_text):
        p = sub.add_parser(name, help=help_text, parents=[common])
        p.add_argument("--out", help="output PNG (default out/render/<kind>_<scene>.png)")
        return p

    add("scene", "Fig. 4: scenes from above").add_argument("scenes", nargs="+")
    add("costmap", "the start-cost map u_R* as a heat map").add_argument("scenes", nargs="+")
    for name, h in (("push", "Fig. 5: a push path, the pushed sides, the hand's positions"),
                    ("arm", "the arm's transport: snapshots from above and from the side")):
        p = add(name, h)
        p.add_argument("scene")
        p.add_argument("--run", help="run directory (runs.jsonl)", required=(name == "arm"))
        p.add_argument("--key", help="the run's key")
        p.add_argument("--seed", type=int, help="else a run of this seed ...")
        p.add_argument("--algorithm", help="... and algorithm (default: a success, Reconfiguration CHOMP first)")
        if name == "arm":
            p.add_argument("--snapshots", type=int, default=5, help="waypoints drawn (default 5)")
    p = add("grasps", "Fig. 7: the grasp pose of each algorithm for one case")
    p.add_argument("scene")
    p.add_argument("--run", required=True, help="run directory (runs.jsonl)")
    p.add_argument("--seed", type=int, help="the case's seed (default the smallest)")
    p = add("drill", "the drill sweep on the scenes: o_s and o_τ of every weighting")
    p.add_argument("dir", help="run directory of drill runs (drill.jsonl)")
    p.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    p.add_argument("--cases", type=int, default=6, help="cases per scene (default 6)")
    p = sub.add_parser("run", help="every picture of a run directory", parents=[common])
    p.add_argument("dir")
    p.add_argument("--out", help="output directory (default DIR/figures)")
    p.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    p.add_argument("--max-scenes", type=int, default=3, help="scenes with push, grasp and arm pictures (default 3)")
    return ap


def main(argv=None):
    ap = build_parser()
    a = ap.parse_args(argv)
    if not a.dpi > 0:
        ap.error("--dpi: expected a positive number")
    return commands.render(a, binary_path(a.bin), a.dpi)


if __name__ == "__main__":
    sys.exit(main())
