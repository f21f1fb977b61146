"""scripts/robustness.py: the H1 table of a sweep, counted by hand on a small example."""

import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import robustness  # noqa: E402
import synth  # noqa: E402

SCRIPT = os.path.join(HERE, "..", "..", "scripts", "robustness.py")


def point(path, outcomes, scene_of=lambda i: "s0", status_of=lambda alg, i: None):
    """outcomes: {algorithm: [(success, total) per case]}, cases <scene_of(i)>/i."""
    recs = []
    for alg, cases in outcomes.items():
        for i, (ok, total) in enumerate(cases):
            recs.append(synth.record(scene_of(i), i, alg, "single", 0.5, ok, total, 0.1,
                                     transport=total, reconfiguration=0.0,
                                     status=None if ok else status_of(alg, i)))
    synth.write_dir(path, recs)


class Robustness(unittest.TestCase):
    def test_counts_gap_mcnemar_and_costs_by_hand(self):
        with tempfile.TemporaryDirectory() as d:
            # 4 cases: R succeeds in 0, 1, 2; S in 1, 2, 3; both in 1, 2 (costs 10, 20 vs 12, 24).
            point(os.path.join(d, "a"), {
                "reconfiguration_chomp": [(True, 5.0), (True, 10.0), (True, 20.0), (False, 0)],
                "pregrasp_chomp": [(True, 1.0), (False, 0), (False, 0), (False, 0)],
                "startset_chomp": [(False, 0), (True, 12.0), (True, 24.0), (True, 9.0)],
                "best_of": [(True, 1.0), (True, 12.0), (True, 24.0), (True, 9.0)],
            })
            with open(os.path.join(d, "sweep.json"), "w") as f:
                json.dump({"points": [{"name": "x=1", "dir": "a", "overrides": {}}]}, f)
            rows = list(robustness.point_rows(d))
            self.assertEqual([(n, p) for n, p, _ in rows], [(os.path.basename(d) + ": x=1", "single")])
            s = robustness.summarize(rows[0][2])
            self.assertEqual(s["n"], 4)
            self.assertEqual(s["ok"], {"reconfiguration_chomp": 3, "pregrasp_chomp": 1,
                                       "startset_chomp": 3, "best_of": 4})
            self.assertEqual(s["gap"], 0.0)
            self.assertEqual(s["discordant"], (1, 1))
            self.assertAlmostEqual(s["p"], 1.0)  # 2 P[X <= 1], X ~ B(2, 1/2) = 1.5, capped at 1
            self.assertEqual(s["both"], 2)
            self.assertAlmostEqual(s["cost_r"], 15.0)
            self.assertAlmostEqual(s["cost_s"], 18.0)
            out = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            # One scene: every resample is the one scene, so the interval is the estimate.
            self.assertEqual(s["scenes"], 1)
            self.assertEqual(s["gap_ci"], (0.0, 0.0))
            self.assertIn(": x=1 | single | 1 | 4 | 3 | 1 | 3 | 4 | 0 | +0.0 [+0.0, +0.0] |",
                          out.stdout)
            self.assertIn("15.00 vs 18.00 (-16.7 %, 2 cases)", out.stdout)

    def test_two_scenes_bound_the_clustered_interval_and_unreachable_is_counted(self):
        with tempfile.TemporaryDirectory() as d:
            # Scene a (cases 0-3): R 4/4, S 1/4 (its 3 failures unreachable); scene b (4-7): R
            # 2/4, S 2/4. Per scene the gaps are +75 and 0 points; any resample of the two
            # scenes lies between them, and the pooled gap is +37.5.
            r = [(True, 1.0)] * 4 + [(True, 1.0), (True, 1.0), (False, 0), (False, 0)]
            st = [(True, 1.0)] + [(False, 0)] * 3 + [(True, 1.0), (False, 0), (True, 1.0), (False, 0)]
            point(os.path.join(d, "a"),
                  {"reconfiguration_chomp": r, "pregrasp_chomp": r, "startset_chomp": st, "best_of": r},
                  scene_of=lambda i: "a" if i < 4 else "b",
                  status_of=lambda alg, i: "unreachable" if alg == "startset_chomp" and i < 4 else None)
            with open(os.path.join(d, "sweep.json"), "w") as f:
                json.dump({"points": [{"name": "x=1", "dir": "a", "overrides": {}}]}, f)
            s = robustness.summarize(list(robustness.point_rows(d))[0][2])
            self.assertEqual(s["scenes"], 2)
            self.assertAlmostEqual(s["gap"], 37.5)
            lo, hi = s["gap_ci"]
            self.assertGreaterEqual(lo, 0.0 - 1e-9)
            self.assertLessEqual(hi, 75.0 + 1e-9)
            self.assertLess(lo, 37.5)
            self.assertGreater(hi, 37.5)
            self.assertEqual(s["s_unreachable"], 3)

    def test_a_run_directory_is_one_labelled_point(self):
        with tempfile.TemporaryDirectory() as d:
            point(os.path.join(d, "run"), {
                "reconfiguration_chomp": [(True, 5.0), (False, 0)],
                "pregrasp_chomp": [(True, 1.0), (True, 2.0)],
                "startset_chomp": [(False, 0), (False, 0)],
                "best_of": [(True, 1.0), (True, 2.0)],
            })
            out = subprocess.run([sys.executable, SCRIPT, "--runs", "main run=" + os.path.join(d, "run")],
                                 capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("| main run | single | 1 | 2 | 1 | 2 | 0 | 2 | 0 | +50.0 [+50.0, +50.0] |",
                          out.stdout)
            bad = subprocess.run([sys.executable, SCRIPT, "--runs", os.path.join(d, "run")],
                                 capture_output=True, text=True)
            self.assertEqual(bad.returncode, 2)
            self.assertIn("LABEL=RUNS", bad.stderr)
            none = subprocess.run([sys.executable, SCRIPT], capture_output=True, text=True)
            self.assertEqual(none.returncode, 2)

    def test_a_directory_without_an_index_is_bad_input(self):
        with tempfile.TemporaryDirectory() as d:
            out = subprocess.run([sys.executable, SCRIPT, d], capture_output=True, text=True)
            self.assertEqual(out.returncode, 2)
            self.assertIn("sweep.json", out.stderr)


if __name__ == "__main__":
    unittest.main()
