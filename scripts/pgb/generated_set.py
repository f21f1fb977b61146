"""generated_set.py's work: the generated benchmark set of book scenes.

Each scene is scenes/book_01.yaml's robot, shelf, book, goal and computed constraint surface
with a table and its top drawn at random, as real table tops vary:

* the table: 0.6-0.8 m deep and 0.8-1.2 m wide (0.74 m high, the shelf's goal fixed), its near
  edge 0.60-0.75 m in front of the robot and its centre 0.10-0.35 m to the robot's left (the
  placements where the right hand has a graspable edge, scenes/README.md "Where the table
  stands");
* the book's start: its centre 0.07-0.17 m behind the near edge and within 0.82 m of the robot
  (where a hand can stand behind it and push it towards the robot), at least 0.15 m from the
  table's left and right edges, at any heading;
* 0 to 6 household objects of real sizes (HOUSEHOLD), anywhere on the table top at any yaw,
  apart from each other and at least 0.2 m clear of the book's footprint.

Draws come from random.Random(seed), one candidate after another; a candidate is kept or dropped
only on its geometry (`pregrasp-bench validate`), never on a run's outcome.
"""

import math
import random
import re

from .book_scenes import template_text

TOP_Z = 0.74
BOOK_HALF_DIAGONAL = 0.5 * math.hypot(0.26, 0.22)

# name: (primitives as (type, dimensions, (dx, dy, dz) of the primitive's centre from the object's
# footprint centre at the table top, tilt about x in rad)), real sizes in m.
HOUSEHOLD = {
    "mug": [("cylinder", (0.10, 0.045), (0, 0, 0.05), 0.0)],
    "bottle": [("cylinder", (0.26, 0.035), (0, 0, 0.13), 0.0)],
    "can": [("cylinder", (0.122, 0.033), (0, 0, 0.061), 0.0)],
    "cereal_box": [("box", (0.19, 0.07, 0.29), (0, 0, 0.145), 0.0)],
    "tissue_box": [("box", (0.24, 0.12, 0.09), (0, 0, 0.045), 0.0)],
    # An open laptop: the base, and the screen upright along its back edge.
    "laptop": [("box", (0.33, 0.23, 0.02), (0, 0, 0.01), 0.0),
               ("box", (0.33, 0.01, 0.22), (0, 0.11, 0.13), 0.0)],
    # A desk lamp: a round base, a pole and a shade at its top.
    "lamp": [("cylinder", (0.02, 0.08), (0, 0, 0.01), 0.0),
             ("cylinder", (0.40, 0.01), (0, 0, 0.22), 0.0),
             ("cylinder", (0.15, 0.10), (0, 0, 0.455), 0.0)],
}


def footprint_radius(kind):
    """The radius of a circle about the footprint centre that holds the object's footprint."""
    r = 0.0
    for shape, dims, (dx, dy, _), _ in HOUSEHOLD[kind]:
        if shape == "box":
            r = max(r, math.hypot(abs(dx) + dims[0] / 2, abs(dy) + dims[1] / 2))
        else:
            r = max(r, math.hypot(dx, dy) + dims[1])
    return r


def table_draw(rng):
    depth, width = rng.uniform(0.6, 0.8), rng.uniform(0.8, 1.2)
    near, cy = rng.uniform(0.60, 0.75), rng.uniform(0.10, 0.35)
    return {"depth": depth, "width": width, "cx": near + depth / 2, "cy": cy, "near": near}


def book_start(rng, t):
    x0, x1 = t["near"] + 0.07, min(t["near"] + 0.17, 0.82)
    y0, y1 = t["cy"] - t["width"] / 2 + 0.15, t["cy"] + t["width"] / 2 - 0.15
    return rng.uniform(x0, x1), rng.uniform(y0, y1), rng.uniform(-math.pi, math.pi)


def objects(rng, t, start):
    """The household objects as YAML lines (collision objects), and their kinds."""
    taken = [(start[0], start[1], BOOK_HALF_DIAGONAL + 0.2)]
    lines, kinds = [], []
    for i in range(rng.randint(0, 6)):
        kind = rng.choice(sorted(HOUSEHOLD))
        r = footprint_radius(kind)
        xa, xb = t["cx"] - t["depth"] / 2 + r + 0.02, t["cx"] + t["depth"] / 2 - r - 0.02
        ya, yb = t["cy"] - t["width"] / 2 + r + 0.02, t["cy"] + t["width"] / 2 - r - 0.02
        for _ in range(200):
            x, y = rng.uniform(xa, xb), rng.uniform(ya, yb)
            if all(math.hypot(x - tx, y - ty) >= r + tr for tx, ty, tr in taken):
                break
        else:
            continue  # no room left for it on this table
        yaw = rng.uniform(-math.pi, math.pi)
        taken.append((x, y, r))
        kinds.append(kind)
        c, s = math.cos(yaw), math.sin(yaw)
        qz, qw = math.sin(yaw / 2), math.cos(yaw / 2)
        prims, poses = [], []
        for shape, dims, (dx, dy, dz), _ in HOUSEHOLD[kind]:
            prims.append("{type: %s, dimensions: [%s]}" % (shape, ", ".join("%g" % d for d in dims)))
            px, py = x + c * dx - s * dy, y + s * dx + c * dy
            poses.append("{position: [%.4f, %.4f, %.4f], orientation: [0, 0, %.7f, %.7f]}"
                         % (px, py, TOP_Z + dz, qz, qw))
        lines += ["    - id: %s_%d" % (kind, i),
                  "      primitives: [%s]" % ", ".join(prims),
                  "      primitive_poses: [%s]" % ", ".join(poses)]
    return lines, kinds


def scene_text(template, rng, name):
    """One candidate scene: its YAML text and a one-line description."""
    t = table_draw(rng)
    start = book_start(rng, t)
    extra, kinds = objects(rng, t, start)
    text = re.sub(r"(?m)^name: .*$", "name: " + name, template)
    table = re.compile(r"(?m)^(    - id: table\n      primitives: \[\{type: box, dimensions: )"
                       r"\[[^\]]*\](\}\]\n      primitive_poses: \[\{position: )\[[^\]]*\]")
    if not table.search(text):
        raise SystemExit("generated_set.py: the template's table is no longer written as expected")
    text = table.sub(lambda m: "%s[%.3f, %.3f, 0.74]%s[%.4f, %.4f, 0.37]" % (
        m.group(1), t["depth"], t["width"], m.group(2), t["cx"], t["cy"]), text, count=1)
    text = re.sub(r"(?m)^  start: \{.*\}$",
                  "  start: {x: %.4f, y: %.4f, theta: %.4f}" % start, text)
    head, tail = text.split("support: table", 1)
    what = ("table %.2f x %.2f m, near edge %.2f m, centre y %.2f m; %s"
            % (t["depth"], t["width"], t["near"], t["cy"],
               ", ".join(kinds) if kinds else "no objects"))
    header = "# Generated by scripts/generated_set.py: " + what + ".\n"
    return header + head.rstrip("\n") + "\n" + "".join(l + "\n" for l in extra) + \
        "support: table" + tail, what


def candidates(out_dir, seed):
    """(index, text, description) of candidate scenes, one after another, forever."""
    template = template_text(out_dir)
    rng = random.Random(seed)
    k = 0
    while True:
        k += 1
        text, what = scene_text(template, rng, "gen_%03d" % k)
        yield k, text, what
