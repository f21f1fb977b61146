"""analyze.py end to end: its CSV numbers against independent computations."""

import csv
import math
import os
import tempfile
import unittest

import numpy as np
from scipy import stats

import support
import synth

REF = "reconfiguration_chomp"
BASE = "startset_chomp"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def known_records():
    """10 cases (2 scenes x 5 seeds), time_matched, with hand-chosen outcomes:
    Reconfiguration CHOMP succeeds on cases 0-7, Start-Set CHOMP on 2, 3, 4, 5, 8."""
    recs = []
    ref_cost = {2: 8.0, 3: 9.0, 4: 10.0, 5: 11.0}
    base_cost = {2: 10.0, 3: 10.0, 4: 12.0, 5: 12.0, 8: 20.0}
    ref_time = [4.0, 4.1, 4.3, 4.2, 4.6, 4.4, 4.0, 4.1, 4.2, 4.3]
    base_time = [3.0, 3.1, 3.0, 3.3, 3.1, 3.2, 3.0, 3.0, 3.1, 3.2]
    for i in range(10):
        scene, seed = f"book_{i // 5 + 1:02d}", i % 5
        ok = i <= 7
        recs.append(synth.record(scene, seed, REF, "time_matched", 0.5, ok, ref_cost.get(i, 7.0),
                                 ref_time[i], restarts=0, cost_map_s=0.5,
                                 status=None if ok else "unreachable"))
        ok = i in base_cost
        recs.append(synth.record(scene, seed, BASE, "time_matched", 0.5, ok, base_cost.get(i),
                                 base_time[i], restarts=1, status=None if ok else "push_arm"))
    return recs


class KnownDataTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        synth.write_dir(cls.tmp.name, known_records())
        cls.res = support.run_script("analyze.py", cls.tmp.name)
        cls.out = os.path.join(cls.tmp.name, "tables")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def table(self, name):
        return read_csv(os.path.join(self.out, f"book_time_matched_{name}.csv"))

    def test_exit_code(self):
        self.assertEqual(self.res.returncode, 0, self.res.stderr)

    def test_success(self):
        rows = {r["algorithm"]: r for r in self.table("success")}
        self.assertEqual((rows[REF]["n"], rows[REF]["successes"]), ("10", "8"))
        self.assertAlmostEqual(float(rows[REF]["wilson_lo"]), 0.4902, places=4)
        self.assertAlmostEqual(float(rows[REF]["wilson_hi"]), 0.9433, places=4)
        self.assertEqual(rows[BASE]["successes"], "5")

    def test_cost_on_common_successes(self):
        (row,) = self.table("cost")
        self.assertEqual(row["n_pairs"], "4")
        self.assertAlmostEqual(float(row["reference_mean"]), 9.5)
        self.assertAlmostEqual(float(row["other_mean"]), 11.0)
        self.assertAlmostEqual(float(row["improvement_pct"]), 100 * 1.5 / 11.0)
        d = np.array([10.0, 10.0, 12.0, 12.0]) - np.array([8.0, 9.0, 10.0, 11.0])
        t = d.mean() / (d.std(ddof=1) / 2.0)
        self.assertAlmostEqual(float(row["t"]), t, places=9)
        self.assertEqual(row["df"], "3")
        self.assertAlmostEqual(float(row["p"]), 2 * stats.t.sf(t, 3), places=9)
        self.assertEqual(row["report"], f"t(3) = {t:.2f}, p = {2 * stats.t.sf(t, 3):.3f}")

    def test_mcnemar(self):
        (row,) = self.table("paired_success")
        self.assertEqual([row[k] for k in ("both_succeed", "reference_only", "other_only", "both_fail")],
                         ["4", "4", "1", "1"])
        self.assertAlmostEqual(float(row["mcnemar_p"]), stats.binomtest(4, 5, 0.5).pvalue, places=12)
        self.assertAlmostEqual(float(row["mcnemar_p"]), 0.375, places=12)
        self.assertAlmostEqual(float(row["difference_pp"]), 30.0)
        self.assertAlmostEqual(float(row["relative_pct"]), 60.0)

    def test_time(self):
        rows = {r["algorithm"]: r for r in self.table("time")}
        ref_time = [4.0, 4.1, 4.3, 4.2, 4.6, 4.4, 4.0, 4.1, 4.2, 4.3]
        self.assertAlmostEqual(float(rows[REF]["mean_s"]), np.mean(ref_time))
        self.assertAlmostEqual(float(rows[REF]["median_s"]), np.median(ref_time))
        self.assertAlmostEqual(float(rows[REF]["cost_map_mean_s"]), 0.5)
        (row,) = self.table("time_test")
        x, y = np.array([4.3, 4.2, 4.6, 4.4]), np.array([3.0, 3.3, 3.1, 3.2])
        d = x - y
        self.assertEqual(row["n_pairs"], "4")
        self.assertAlmostEqual(float(row["t"]), d.mean() / (d.std(ddof=1) / 2.0), places=9)

    def test_budget(self):
        rows = self.table("budget")
        self.assertEqual(len(rows), 10)
        self.assertEqual([float(r["budget_s"]) for r in rows],
                         [4.0, 4.1, 4.3, 4.2, 4.6, 4.4, 4.0, 4.1, 4.2, 4.3])

    def test_failures(self):
        rows = {r["status"]: r for r in self.table("failures")}
        self.assertEqual(rows["unreachable"][REF], "2")
        self.assertEqual(rows["push_arm"][BASE], "5")
        self.assertEqual(rows["total"][REF], "2")

    def test_failures_by_scene(self):
        rows = self.table("failures_by_scene")
        # Summed over scenes, each algorithm's counts are those of the failure table.
        totals = {r["status"]: r for r in self.table("failures")}
        for alg in (REF, BASE):
            mine = [r for r in rows if r["algorithm"] == alg]
            for status in ("unreachable", "push_arm"):
                self.assertEqual(sum(int(r[status]) for r in mine), int(totals[status][alg]))
            failed = sum(int(r[k]) for r in mine
                         for k in ("unreachable", "push_arm", "collision", "other"))
            self.assertEqual(failed, int(totals["total"][alg]))

    def test_summary(self):
        with open(os.path.join(self.out, "summary.md")) as f:
            text = f.read()
        self.assertIn("t(50) = 16.58", text)
        self.assertIn("t(50) = 36.03", text)
        self.assertIn("+30.0 percentage points", text)
        self.assertIn("13.6% lower", text)
        self.assertIn("abc1234", text)  # manifest echoed
        self.assertTrue(os.path.exists(os.path.join(self.out, "book_time_matched_cost.md")))


class BaselineOptionTest(unittest.TestCase):
    def test_baseline_algorithm(self):
        with tempfile.TemporaryDirectory() as d:
            synth.write_dir(d, known_records())
            out = os.path.join(d, "t")
            res = support.run_script("analyze.py", d, "--out", out, "--baseline-algorithm", REF)
            self.assertEqual(res.returncode, 0, res.stderr)
            (row,) = read_csv(os.path.join(out, "book_time_matched_time_test.csv"))
            self.assertEqual((row["algorithm"], row["baseline"]), (BASE, REF))
            self.assertLess(float(row["t"]), 0)  # Start-Set CHOMP is faster
            res = support.run_script("analyze.py", d, "--out", out, "--baseline-algorithm", "nope")
            self.assertEqual(res.returncode, 0)
            self.assertIn("baseline algorithm nope has no runs", res.stderr)


class OmplBaselineTablesTest(unittest.TestCase):
    """The baselines table pairs each OMPL baseline with its CHOMP counterpart; the common-cost
    table uses the cases where every algorithm succeeds."""

    def test_counterparts_and_common_cost(self):
        recs = []
        # 6 cases; pregrasp_chomp succeeds on all, pregrasp_rrtconnect on 0-4 at twice the
        # cost plus i, reconfiguration_chomp on 1-5.
        for i in range(6):
            scene, seed = "book_01", i
            recs.append(synth.record(scene, seed, "pregrasp_chomp", "single", 0.5, True,
                                     10.0 + i, 1.0 + 0.1 * i, transport=12.0, reconfiguration=8.0))
            recs.append(synth.record(scene, seed, "pregrasp_rrtconnect", "single", 0.5, i <= 4,
                                     2 * (10.0 + i) + i, 0.5, transport=30.0, reconfiguration=8.0,
                                     status=None if i <= 4 else "timeout"))
            recs.append(synth.record(scene, seed, REF, "single", 0.5, i >= 1, 9.0 + i, 2.0,
                                     transport=11.0, reconfiguration=7.0))
        with tempfile.TemporaryDirectory() as d:
            synth.write_dir(d, recs)
            out = os.path.join(d, "t")
            res = support.run_script("analyze.py", d, "--out", out)
            self.assertEqual(res.returncode, 0, res.stderr)
            (row,) = read_csv(os.path.join(out, "book_single_baselines.csv"))
            self.assertEqual((row["baseline"], row["chomp"]), ("pregrasp_rrtconnect", "pregrasp_chomp"))
            self.assertEqual(row["n_pairs"], "6")
            self.assertAlmostEqual(float(row["baseline_rate"]), 5 / 6)
            self.assertAlmostEqual(float(row["chomp_rate"]), 1.0)
            self.assertEqual(row["n_common"], "5")
            b = np.array([2 * (10.0 + i) + i for i in range(5)])
            c = np.array([10.0 + i for i in range(5)])
            self.assertAlmostEqual(float(row["cost_ratio"]), b.mean() / c.mean(), places=12)
            t = stats.ttest_rel(b, c)
            self.assertAlmostEqual(float(row["cost_t"]), t.statistic, places=9)
            self.assertAlmostEqual(float(row["cost_p"]), t.pvalue, places=9)
            self.assertAlmostEqual(float(row["time_ratio"]), 0.5 / np.mean([1.0 + 0.1 * i for i in range(5)]),
                                   places=12)
            common = {r["algorithm"]: r for r in read_csv(os.path.join(out, "book_single_common_cost.csv"))}
            self.assertEqual(common[REF]["n"], "4")  # cases 1-4
            self.assertAlmostEqual(float(common["pregrasp_rrtconnect"]["ratio_to_reference"]),
                                   np.mean([3 * i + 20.0 for i in range(1, 5)]) / np.mean([9.0 + i for i in range(1, 5)]),
                                   places=12)


class RandomDataTest(unittest.TestCase):
    """Synthetic data with all protocols: every pairwise number against numpy/scipy."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.records = synth.generate(rng_seed=11, scenes=4, seeds=8)
        synth.write_dir(cls.tmp.name, cls.records)
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.res = support.run_script("analyze.py", cls.tmp.name, "--out", cls.out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def by_case(self, protocol, alpha=None):
        out = {}
        for r in self.records:
            if r["protocol"] == protocol and (alpha is None or r["alpha"] == alpha):
                out.setdefault(r["algorithm"], {})[(r["scene"], r["seed"])] = r
        return out

    def check_group(self, prefix, groups):
        cost = {r["other"]: r for r in read_csv(os.path.join(self.out, f"{prefix}_cost.csv"))}
        paired = {r["other"]: r for r in read_csv(os.path.join(self.out, f"{prefix}_paired_success.csv"))}
        success = {r["algorithm"]: r for r in read_csv(os.path.join(self.out, f"{prefix}_success.csv"))}
        for alg, per in groups.items():
            k = sum(r["success"] for r in per.values())
            ci = stats.binomtest(k, len(per)).proportion_ci(method="wilson")
            self.assertEqual(int(success[alg]["successes"]), k)
            self.assertAlmostEqual(float(success[alg]["wilson_lo"]), ci.low, places=9)
            self.assertAlmostEqual(float(success[alg]["wilson_hi"]), ci.high, places=9)
            if alg == REF:
                continue
            ref = groups[REF]
            cs = sorted(c for c in per if per[c]["success"] and ref[c]["success"])
            x = np.array([per[c]["cost"]["total"] for c in cs])
            y = np.array([ref[c]["cost"]["total"] for c in cs])
            d = x - y
            row = cost[alg]
            self.assertEqual(int(row["n_pairs"]), len(cs))
            self.assertAlmostEqual(float(row["t"]), d.mean() / (d.std(ddof=1) / math.sqrt(d.size)), places=8)
            self.assertAlmostEqual(float(row["improvement_pct"]), 100 * (x.mean() - y.mean()) / x.mean(), places=9)
            self.assertAlmostEqual(float(row["reference_sd"]), y.std(ddof=1), places=9)
            b = sum(ref[c]["success"] and not per[c]["success"] for c in per)
            c_ = sum(per[c]["success"] and not ref[c]["success"] for c in per)
            self.assertAlmostEqual(float(paired[alg]["mcnemar_p"]), stats.binomtest(b, b + c_).pvalue, places=12)

    def test_exit_code(self):
        self.assertEqual(self.res.returncode, 0, self.res.stderr)

    def test_time_matched_and_single(self):
        self.check_group("book_time_matched", self.by_case("time_matched"))
        self.check_group("book_single", self.by_case("single"))

    def test_each_alpha(self):
        for a in (0.0, 0.25, 0.5, 0.75, 1.0):
            self.check_group(f"book_alpha_sweep_alpha{a:g}", self.by_case("alpha_sweep", a))

    def test_cost_vs_alpha(self):
        rows = read_csv(os.path.join(self.out, "book_alpha_sweep_cost_vs_alpha.csv"))
        self.assertEqual(len(rows), 5 * 4)
        groups = self.by_case("alpha_sweep", 0.75)
        cs = [c for c in groups[REF] if all(groups[a][c]["success"] for a in groups)]
        vals = [groups[REF][c]["cost"]["total"] for c in cs]
        (row,) = [r for r in rows if float(r["alpha"]) == 0.75 and r["algorithm"] == REF]
        self.assertEqual(int(row["n"]), len(cs))
        self.assertAlmostEqual(float(row["mean"]), np.mean(vals), places=9)
        half = stats.t.ppf(0.975, len(vals) - 1) * np.std(vals, ddof=1) / math.sqrt(len(vals))
        self.assertAlmostEqual(float(row["ci95_hi"]), np.mean(vals) + half, places=9)

    def test_paper_comparison_is_computed(self):
        with open(os.path.join(self.out, "summary.md")) as f:
            text = f.read()
        row = [r for r in read_csv(os.path.join(self.out, "book_time_matched_cost.csv")) if r["other"] == BASE][0]
        self.assertIn(f"| cost t-test | t(50) = 16.58, p < 0.001 | {row['report']} |", text)
        self.assertIn(f"{float(row['improvement_pct']):.1f}% lower", text)


class MissingProtocolTest(unittest.TestCase):
    def test_single_only(self):
        with tempfile.TemporaryDirectory() as d:
            synth.write_dir(d, synth.generate(rng_seed=2, scenes=2, seeds=4, protocols=("single",)),
                            manifest=False)
            res = support.run_script("analyze.py", d)
            self.assertEqual(res.returncode, 0, res.stderr)
            files = os.listdir(os.path.join(d, "tables"))
            self.assertIn("book_single_success.csv", files)
            self.assertFalse([f for f in files if "alpha_sweep" in f or "time_matched" in f])
            with open(os.path.join(d, "tables", "summary.md")) as f:
                self.assertIn("No `time_matched` runs: comparison not available.", f.read())


if __name__ == "__main__":
    unittest.main()
