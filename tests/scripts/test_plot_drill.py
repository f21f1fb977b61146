"""plot_drill.py: sweep table values from synthetic traces, a figure per scene, bad input."""

import csv
import json
import math
import os
import tempfile
import unittest

import support


def trace(key, scene, seed, beta_f, start, grasp, success=True):
    steps = [start, [(start[0] + grasp[0]) / 2, (start[1] + grasp[1]) / 2, start[2]], grasp]
    return {"key": key, "scene": scene, "seed": seed, "beta_f": beta_f, "beta_d": 20.0,
            "start": start, "grasp": grasp, "steps": steps,
            "seed_parts": {"u_f": 100.0, "u_d": 0.0, "total": 0.0},
            "parts": {"u_f": 40.0, "u_d": 0.1, "total": 2.0},
            "torque": {"feasible": True, "max_ratio": 0.4 + 0.1 * seed, "waypoint": 3,
                       "joint": 1, "torque": 40.0, "limit": 176.0},
            "seed_lift_ratio": 0.3, "lift_ratio": 0.1 + 0.1 * beta_f + 0.1 * seed,
            "arm_base": [0.0, 0.0, 0.8], "success": success,
            "status": "ok" if success else "collision"}


class PlotDrillTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, traces):
        with open(os.path.join(self.dir, "drill.jsonl"), "w", encoding="utf-8") as f:
            for t in traces:
                f.write(json.dumps(t) + "\n")

    def test_table_and_figure(self):
        self.write([
            trace("a", "drill_x", 0, 0.0, [0.6, 0.0, 0.0], [0.6, 0.0, 0.5]),
            trace("b", "drill_x", 1, 0.0, [0.8, 0.0, 0.0], [0.8, 0.0, -0.5], success=False),
            trace("c", "drill_x", 0, 1.0, [0.6, 0.0, 0.0], [0.3, 0.4, 1.0]),
            trace("d", "drill_x", 1, 1.0, [0.8, 0.0, 0.0], [0.5, 0.0, 0.0]),
        ])
        res = support.run_script("plot_drill.py", self.dir, "--derate", "0.25")
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(self.dir, "drill_sweep.csv"), encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 2)
        r0, r1 = rows
        self.assertEqual((r0["beta_f"], r0["success"], r0["runs"]), ("0", "1", "2"))
        self.assertAlmostEqual(float(r0["base_dist_start_m"]), 0.7, places=6)
        self.assertAlmostEqual(float(r0["base_dist_change_m"]), 0.0, places=6)
        self.assertAlmostEqual(float(r0["rotation_rad"]), 0.5, places=6)
        self.assertEqual(r0["closer_runs"], "0")
        # beta_f = 1: from 0.6 to 0.5 (hypot(0.3, 0.4)) and from 0.8 to 0.5.
        self.assertAlmostEqual(float(r1["base_dist_tau_m"]), 0.5, places=6)
        self.assertAlmostEqual(float(r1["base_dist_change_m"]), -0.2, places=6)
        self.assertAlmostEqual(float(r1["translation_m"]), (math.hypot(0.3, 0.4) + 0.3) / 2, places=6)
        self.assertEqual(r1["closer_runs"], "2")
        self.assertAlmostEqual(float(r1["max_torque_ratio"]), 0.5, places=6)
        self.assertEqual(r0["statuses"], "collision, ok")
        self.assertAlmostEqual(float(r0["lift_ratio_tau"]), 0.15, places=6)
        self.assertAlmostEqual(float(r1["lift_ratio_start"]), 0.3, places=6)
        # Within 0.25 of the limits: no lift at o_s; at o_tau seed 0 of beta_f = 0 (0.1), seed 1
        # (0.2), but only seed 0 of beta_f = 1 (0.2; seed 1: 0.3).
        self.assertEqual((r0["derated_ok_start"], r0["derated_ok_tau"]), ("0", "2"))
        self.assertEqual((r1["derated_ok_start"], r1["derated_ok_tau"]), ("0", "1"))
        png = os.path.join(self.dir, "fig9_drill_x.png")
        self.assertTrue(os.path.isfile(png))
        self.assertGreater(os.path.getsize(png), 1000)
        self.assertIn("| 1 | 20 | 2/2 |", open(os.path.join(self.dir, "drill_sweep.md")).read())

    def test_a_table_per_platform_and_the_lifts_made_feasible(self):
        # Platform "wam": seed 0 cannot be held at o_s (ratio 1.3); at beta_f = 1 its whole lift
        # is within the limits and the run succeeds, at beta_f = 0 it fails on torque. Seed 1 can
        # be held (0.9). Platform "iiwa": nothing infeasible.
        def wam(key, seed, beta_f, ratio, feasible):
            t = trace(key, "drill_w", seed, beta_f, [0.8, 0.0, 0.0], [0.6, 0.0, 0.0],
                      success=feasible)
            t.update(robot="wam", seed_lift_ratio=ratio, status="ok" if feasible else "torque")
            t["torque"]["feasible"] = feasible
            return t
        iiwa = trace("i", "drill_i", 0, 0.0, [0.6, 0.0, 0.0], [0.6, 0.0, 0.0])
        iiwa["robot"] = "iiwa"
        self.write([iiwa, wam("a", 0, 0.0, 1.3, False), wam("b", 1, 0.0, 0.9, True),
                    wam("c", 0, 1.0, 1.3, True), wam("d", 1, 1.0, 0.9, True)])
        res = support.run_script("plot_drill.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(self.dir, "drill_sweep.csv"), encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([(r["robot"], r["beta_f"]) for r in rows],
                         [("iiwa", "0"), ("wam", "0"), ("wam", "1")])
        got = [(r["infeasible_at_start"], r["infeasible_made_feasible"], r["infeasible_succeeded"])
               for r in rows]
        self.assertEqual(got, [("0", "0", "0"), ("1", "0", "0"), ("1", "1", "1")])
        md = open(os.path.join(self.dir, "drill_sweep.md"), encoding="utf-8").read()
        self.assertIn("wam (drill_w):", md)
        self.assertIn("iiwa (drill_i):", md)
        self.assertIn("| 1/2 | 1/1 | 1/1 |", md)

    def test_missing_and_bad_input(self):
        res = support.run_script("plot_drill.py", self.dir)
        self.assertEqual(res.returncode, 2)
        self.assertIn("drill.jsonl", res.stderr)
        with open(os.path.join(self.dir, "drill.jsonl"), "w", encoding="utf-8") as f:
            f.write('{"key": "a"}\n')
        res = support.run_script("plot_drill.py", self.dir)
        self.assertEqual(res.returncode, 2)
        self.assertIn("missing field", res.stderr)


if __name__ == "__main__":
    unittest.main()
