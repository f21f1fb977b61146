#!/usr/bin/env python3
"""Write a large world for timing the loader, the distance field and the collision checker: a
MoveIt .scene file of --boxes small boxes (1-3 cm, axis-aligned) scattered over a room beyond
the bundled table (x 1.5-4.5 m, y -1.5-1.5 m, z 0-1.5 m in HERB's frame, out of the arms'
reach), and a copy of scenes/examples/book_08_moveit.yaml that includes it. Draws come from
random.Random(--seed), so the same arguments write the same files.

    scripts/large_world.py --boxes 300000 --out /tmp/large
    build/pregrasp-bench validate /tmp/large/book_large.yaml --max-input-mb 64

(The .scene file of 300 000 boxes is about 29 MB: above validate's default input bound.)
"""

import argparse
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
EXAMPLE = os.path.join(HERE, "..", "scenes", "examples", "book_08_moveit.yaml")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--boxes", type=int, default=300000, help="number of boxes (default 300000)")
    ap.add_argument("--seed", type=int, default=3, help="random seed (default 3)")
    ap.add_argument("--out", required=True, help="directory to write into (made if missing)")
    args = ap.parse_args()
    if args.boxes < 1:
        ap.error("--boxes: expected at least 1")
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.out, "worlds"), exist_ok=True)
    lines = ["large clutter"]
    for i in range(args.boxes):
        a = rng.uniform(0.01, 0.03)
        x, y, z = rng.uniform(1.5, 4.5), rng.uniform(-1.5, 1.5), rng.uniform(0.0, 1.5)
        lines += [
            "* b%d" % i, "0 0 0", "0 0 0 1", "1", "box",
            "%.4f %.4f %.4f" % (a, a, a), "%.4f %.4f %.4f" % (x, y, z), "0 0 0 1", "0.5 0.5 0.5 1",
            "0",
        ]
    lines.append(".")
    with open(os.path.join(args.out, "worlds", "large.scene"), "w") as f:
        f.write("\n".join(lines) + "\n")
    # The example scene, its robot path made absolute, including the large world in place of
    # its clutter (at the world's origin: no offset).
    with open(EXAMPLE) as f:
        scene = f.read()
    robot = os.path.normpath(os.path.join(os.path.dirname(EXAMPLE), "..", "robots", "herb.urdf"))
    scene = scene.replace("urdf: ../robots/herb.urdf", "urdf: " + robot)
    scene = scene.replace("file: worlds/book_08_clutter.scene", "file: worlds/large.scene")
    scene = scene.replace("offset: {position: [1.0, 0.25, 0.74]}", "offset: {position: [0, 0, 0]}")
    scene = scene.replace("name: book_08_moveit", "name: book_large")
    for needle in ("worlds/large.scene", "book_large", robot, "offset: {position: [0, 0, 0]}"):
        if needle not in scene:
            raise SystemExit("large_world.py: %s no longer has the lines this script replaces" % EXAMPLE)
    with open(os.path.join(args.out, "book_large.yaml"), "w") as f:
        f.write(scene)
    print(os.path.join(args.out, "book_large.yaml"))


if __name__ == "__main__":
    main()
