"""scripts/new_book_scenes.py: the scenes it writes load, are the same for the same seed, keep
the bundled table, shelf and goal, and keep their obstacles off the book's start."""

import math
import os
import re
import subprocess
import tempfile
import unittest

import support

BENCH = os.environ.get("PGB_BIN") or os.path.join(support.ROOT, "build", "pregrasp-bench")


def obstacles(text):
    """(id, x, y) of every obstacle but the table and the shelf."""
    out = []
    for m in re.finditer(r"- id: (\w+)\n.*\n\s+primitive_poses: \[\{position: \[([-\d.]+), "
                         r"([-\d.]+),", text):
        if m.group(1) not in ("table", "shelf"):
            out.append((m.group(1), float(m.group(2)), float(m.group(3))))
    return out


class NewScenesTest(unittest.TestCase):
    def test_scenes_load_and_repeat(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            for d in (a, b):
                res = support.run_script("new_book_scenes.py", "--count", 3, "--seed", 7,
                                         "--out", d)
                self.assertEqual(res.returncode, 0, res.stderr)
            names = sorted(os.listdir(a))
            self.assertEqual(names, ["newbook_01.yaml", "newbook_02.yaml", "newbook_03.yaml"])
            bundled = open(os.path.join(support.ROOT, "scenes", "book_01.yaml")).read()
            goal = bundled[bundled.index("goal:"):]
            for n in names:
                text = open(os.path.join(a, n)).read()
                self.assertEqual(text, open(os.path.join(b, n)).read())
                self.assertIn("- id: table", text)
                self.assertIn("- id: shelf", text)
                self.assertTrue(text.endswith(goal), n)
                m = re.search(r"start: \{x: ([-\d.]+), y: ([-\d.]+), theta", text)
                x, y = float(m.group(1)), float(m.group(2))
                obs = obstacles(text)
                self.assertGreaterEqual(len(obs), 1)
                for oid, ox, oy in obs:
                    self.assertRegex(oid, r"^(tall|mug)_\d+$")
                    self.assertGreaterEqual(math.hypot(ox - x, oy - y), 0.25 - 1e-3, (n, oid))
                if os.path.exists(BENCH):
                    # Exit 0 or 1 (a goal or insertion the obstacles block is a world, not an
                    # error); 2 would be a malformed scene.
                    res = subprocess.run([BENCH, "validate", os.path.join(a, n)],
                                         capture_output=True, text=True, timeout=120)
                    self.assertIn(res.returncode, (0, 1), res.stderr)

    def test_bad_arguments_exit_nonzero(self):
        with tempfile.TemporaryDirectory() as d:
            res = support.run_script("new_book_scenes.py", "--count", 0, "--out", d)
            self.assertNotEqual(res.returncode, 0)
            self.assertIn("--count", res.stderr)
            res = support.run_script("new_book_scenes.py", "--region", "1,0,0,1", "--out", d)
            self.assertNotEqual(res.returncode, 0)
            self.assertIn("--region", res.stderr)
            self.assertEqual(os.listdir(d), [])

    def test_region_keeps_the_obstacles_inside(self):
        with tempfile.TemporaryDirectory() as d:
            res = support.run_script("new_book_scenes.py", "--count", 4, "--seed", 2, "--region",
                                     "0.6,1.0,0.2,0.6", "--out", d)
            self.assertEqual(res.returncode, 0, res.stderr)
            for n in os.listdir(d):
                for oid, x, y in obstacles(open(os.path.join(d, n)).read()):
                    self.assertTrue(0.6 <= x <= 1.0 and 0.2 <= y <= 0.6, (n, oid, x, y))


if __name__ == "__main__":
    unittest.main()
