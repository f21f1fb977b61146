"""scripts/generated_set.py: the same arguments write the same scenes and seeds byte for byte,
every kept scene passes validate, the README lists what was kept and dropped, and the drawn
values stay in the documented ranges."""

import math
import os
import re
import subprocess
import tempfile
import unittest

import support

BENCH = os.environ.get("PGB_BIN") or os.path.join(support.ROOT, "build", "pregrasp-bench")


def files(d):
    out = {}
    for root, _, names in os.walk(d):
        for n in names:
            p = os.path.join(root, n)
            out[os.path.relpath(p, d)] = open(p).read()
    return out


@unittest.skipUnless(os.path.exists(BENCH), "needs build/pregrasp-bench")
class GeneratedSetTest(unittest.TestCase):
    def test_repeats_validates_and_stays_in_range(self):
        with tempfile.TemporaryDirectory() as a, tempfile.TemporaryDirectory() as b:
            for d in (a, b):
                res = support.run_script("generated_set.py", "--count", 4, "--seed", 11,
                                         "--out", d)
                self.assertEqual(res.returncode, 0, res.stderr)
            fa, fb = files(a), files(b)
            self.assertEqual(fa, fb)
            scenes = sorted(n for n in fa if re.match(r"gen_\d{3}\.yaml$", n))
            self.assertEqual(len(scenes), 4)
            readme = fa["README.md"]
            for n in scenes:
                self.assertIn("seeds/" + n, fa)
                self.assertIn("| %s |" % n[:-5], readme)
                text = fa[n]
                res = subprocess.run([BENCH, "validate", os.path.join(a, n)],
                                     capture_output=True, text=True, timeout=120)
                self.assertEqual(res.returncode, 0, res.stderr)
                m = re.search(r"dimensions: \[([\d.]+), ([\d.]+), 0.74\]\}\]\n"
                              r"      primitive_poses: \[\{position: \[([\d.]+), ([-\d.]+), 0.37\]",
                              text)
                depth, width, cx, cy = (float(g) for g in m.groups())
                self.assertTrue(0.6 <= depth <= 0.8 and 0.8 <= width <= 1.2, (depth, width))
                near = cx - depth / 2
                self.assertTrue(0.6 - 1e-3 <= near <= 0.75 + 1e-3, near)
                self.assertTrue(0.1 - 1e-3 <= cy <= 0.35 + 1e-3, cy)
                s = re.search(r"start: \{x: ([-\d.]+), y: ([-\d.]+), theta", text)
                x, y = float(s.group(1)), float(s.group(2))
                self.assertTrue(near + 0.07 - 1e-3 <= x <= min(near + 0.17, 0.82) + 1e-3, x)
                self.assertLessEqual(abs(y - cy), width / 2 - 0.15 + 1e-3)
                kinds = re.findall(r"- id: ([a-z_]+)_\d+\n", text)
                self.assertLessEqual(len(kinds), 6)
                for k in kinds:
                    self.assertIn(k, ("mug", "bottle", "can", "cereal_box", "tissue_box",
                                      "laptop", "lamp"))

    def test_bad_arguments_exit_nonzero(self):
        with tempfile.TemporaryDirectory() as d:
            res = support.run_script("generated_set.py", "--count", 0, "--out", d)
            self.assertNotEqual(res.returncode, 0)


if __name__ == "__main__":
    unittest.main()
