"""scripts/large_world.py: the scene it writes loads and validates with the bundled robot and
table, holds the number of boxes asked for, and is the same for the same seed."""

import os
import subprocess
import tempfile
import unittest

import support

BENCH = os.environ.get("PGB_BIN") or os.path.join(support.ROOT, "build", "pregrasp-bench")


class LargeWorldTest(unittest.TestCase):
    def test_world_loads_and_repeats(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            for d in (a, b):
                res = support.run_script("large_world.py", "--boxes", 200, "--seed", 5, "--out", d)
                self.assertEqual(res.returncode, 0, res.stderr)
            world = open(os.path.join(a, "worlds", "large.scene")).read()
            self.assertEqual(world, open(os.path.join(b, "worlds", "large.scene")).read())
            self.assertEqual(world.count("\n* b"), 200)
            scene = os.path.join(a, "book_large.yaml")
            if os.path.exists(BENCH):
                res = subprocess.run([BENCH, "validate", scene], capture_output=True, text=True,
                                     timeout=120)
                self.assertEqual(res.returncode, 0, res.stderr)
                # The bundled example's table and shelf, and the 200 boxes.
                self.assertIn("202 collision objects", res.stdout)

    def test_bad_arguments_exit_nonzero(self):
        with tempfile.TemporaryDirectory() as d:
            res = support.run_script("large_world.py", "--boxes", 0, "--out", d)
            self.assertNotEqual(res.returncode, 0)


if __name__ == "__main__":
    unittest.main()
