"""Statistics of pgb.stats against hand-computed values and independent formulas."""

import math
import unittest

import numpy as np
from scipy import stats

import support  # noqa: F401  (puts scripts/ on sys.path)
from pgb import stats as pgb_stats


class WilsonTest(unittest.TestCase):
    def test_hand_computed_8_of_10(self):
        # p = 0.8, n = 10, z = 1.959964: denom = 1 + z^2/n = 1.384146,
        # centre = (0.8 + 0.192073) / 1.384146 = 0.716740,
        # half = z sqrt(0.016 + 0.0096036) / 1.384146 = 0.226578  ->  [0.4902, 0.9433]
        lo, hi = pgb_stats.wilson_interval(8, 10)
        self.assertAlmostEqual(lo, 0.4902, places=4)
        self.assertAlmostEqual(hi, 0.9433, places=4)

    def test_hand_computed_edges(self):
        lo, hi = pgb_stats.wilson_interval(0, 10)      # upper = z^2/n / (1 + z^2/n) = 0.2775
        self.assertEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.2775, places=4)
        lo, hi = pgb_stats.wilson_interval(10, 10)
        self.assertAlmostEqual(lo, 0.7225, places=4)
        self.assertEqual(hi, 1.0)
        lo, hi = pgb_stats.wilson_interval(50, 100)    # 0.5 -/+ 0.0962
        self.assertAlmostEqual(lo, 0.4038, places=4)
        self.assertAlmostEqual(hi, 0.5962, places=4)

    def test_against_scipy(self):
        for k, n in [(1, 3), (17, 40), (101, 126), (62, 126)]:
            ci = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
            lo, hi = pgb_stats.wilson_interval(k, n)
            self.assertAlmostEqual(lo, ci.low, places=9)
            self.assertAlmostEqual(hi, ci.high, places=9)

    def test_empty(self):
        self.assertTrue(all(math.isnan(v) for v in pgb_stats.wilson_interval(0, 0)))


class PairedTTest(unittest.TestCase):
    def test_manual_formula(self):
        rng = np.random.default_rng(3)
        x = rng.normal(10, 1, 51)
        y = x - rng.normal(1.2, 0.5, 51)
        d = x - y
        t_manual = d.mean() / (d.std(ddof=1) / math.sqrt(d.size))
        p_manual = 2 * stats.t.sf(abs(t_manual), d.size - 1)
        pt = pgb_stats.paired_t(x, y)
        self.assertEqual(pt.df, 50)
        self.assertEqual(pt.n, 51)
        self.assertAlmostEqual(pt.t, t_manual, places=9)
        self.assertAlmostEqual(pt.p, p_manual, places=12)
        self.assertAlmostEqual(pt.mean_diff, d.mean(), places=12)

    def test_report_format(self):
        self.assertEqual(pgb_stats.format_t(pgb_stats.PairedT(51, 50, 1.0, 16.5849, 1e-20)), "t(50) = 16.58, p < 0.001")
        self.assertEqual(pgb_stats.format_t(pgb_stats.PairedT(10, 9, 1.0, -2.1234, 0.0626)), "t(9) = -2.12, p = 0.063")
        self.assertIn("n/a", pgb_stats.format_t(pgb_stats.paired_t([1.0], [2.0])))

    def test_degenerate(self):
        pt = pgb_stats.paired_t([1.0, 2.0, 3.0], [0.0, 1.0, 2.0])  # constant difference
        self.assertTrue(math.isnan(pt.t))
        self.assertEqual(pt.df, 2)


class McNemarTest(unittest.TestCase):
    def test_against_binomtest(self):
        for b, c in [(0, 0), (1, 0), (5, 5), (13, 2), (2, 13), (53, 11), (30, 41), (0, 9)]:
            expected = 1.0 if b + c == 0 else stats.binomtest(b, b + c, 0.5).pvalue
            self.assertAlmostEqual(pgb_stats.mcnemar_exact(b, c), expected, places=12, msg=f"b={b} c={c}")


class MeansTest(unittest.TestCase):
    def test_improvement(self):
        self.assertAlmostEqual(pgb_stats.improvement_pct(88.0, 100.0), 12.0)
        self.assertAlmostEqual(pgb_stats.improvement_pct(110.0, 100.0), -10.0)
        self.assertTrue(math.isnan(pgb_stats.improvement_pct(1.0, 0.0)))

    def test_mean_ci(self):
        v = [1.0, 2.0, 4.0, 7.0]
        m, lo, hi = pgb_stats.mean_ci(v)
        half = stats.t.ppf(0.975, 3) * np.std(v, ddof=1) / 2.0
        self.assertAlmostEqual(m, 3.5)
        self.assertAlmostEqual(lo, 3.5 - half)
        self.assertAlmostEqual(hi, 3.5 + half)
        self.assertEqual(pgb_stats.mean_ci([2.0]), (2.0, 2.0, 2.0))


if __name__ == "__main__":
    unittest.main()


class SignFlipTest(unittest.TestCase):
    def test_hand_computed(self):
        # [1, 2, 3]: the 8 sign patterns give |sum| 6, 4, 2, 0, 0, 2, 4, 6; |sum| >= 6 twice.
        self.assertAlmostEqual(pgb_stats.sign_flip_test([1, 2, 3]), 2 / 8)
        # [1, 2, 3, 4]: only all + and all - reach 10.
        self.assertAlmostEqual(pgb_stats.sign_flip_test([1, 2, 3, 4]), 2 / 16)
        # One scene that differs: every pattern has the same |sum|.
        self.assertEqual(pgb_stats.sign_flip_test([0, 0, -0.1, 0]), 1.0)
        self.assertEqual(pgb_stats.sign_flip_test([]), 1.0)

    def _scipy(self, d):
        res = stats.permutation_test((np.asarray(d),), lambda x: np.mean(x), vectorized=False,
                                     permutation_type="samples", n_resamples=np.inf,
                                     alternative="two-sided")
        return float(res.pvalue)

    def test_exact_against_scipy(self):
        rng = np.random.default_rng(3)
        d = rng.normal(0.2, 1.0, size=10)
        self.assertAlmostEqual(pgb_stats.sign_flip_test(d), self._scipy(d), places=10)

    def test_monte_carlo_against_scipy_exact(self):
        rng = np.random.default_rng(4)
        d = rng.normal(0.35, 1.0, size=18)  # above SIGN_FLIP_EXACT_MAX: random patterns
        self.assertGreater(d.size, pgb_stats.SIGN_FLIP_EXACT_MAX)
        self.assertAlmostEqual(pgb_stats.sign_flip_test(d), self._scipy(d), delta=0.01)


class ClusterBootstrapTest(unittest.TestCase):
    def test_two_clusters_by_hand(self):
        # Scene A: the reference succeeds in both cases and the other in neither; scene B: both
        # fail twice. Resamples AA, AB, BA, BB give 1, 1/2, 1/2, 0 (probabilities 1/4, 1/2,
        # 1/4): the 2.5 and 97.5 percentiles are 0 and 1, the estimate 1/2.
        est, lo, hi = pgb_stats.success_difference_clustered([([1, 1], [0, 0]), ([0, 0], [0, 0])])
        self.assertEqual((est, lo, hi), (0.5, 0.0, 1.0))

    def test_one_case_per_cluster_is_the_case_bootstrap(self):
        rng = np.random.default_rng(5)
        a = rng.normal(10.0, 2.0, size=40)
        b = rng.normal(11.0, 2.0, size=40)
        est, lo, hi = pgb_stats.cost_ratio_clustered([([x], [y]) for x, y in zip(a, b)])
        self.assertAlmostEqual(est, a.mean() / b.mean())
        ref = stats.bootstrap((a, b), lambda x, y: np.mean(x) / np.mean(y), paired=True,
                              vectorized=False, n_resamples=4000, method="percentile",
                              random_state=np.random.default_rng(6)).confidence_interval
        self.assertAlmostEqual(lo, ref.low, delta=0.01)
        self.assertAlmostEqual(hi, ref.high, delta=0.01)

    def test_clusters_widen_the_interval(self):
        # Twelve scenes of ten cases each, every case of a scene alike: the scene, not the case,
        # is the unit, and the interval is that of twelve trials, not of 120.
        rng = np.random.default_rng(7)
        scenes = [([int(v)] * 10, [0] * 10) for v in rng.integers(0, 2, size=12)]
        _, lo, hi = pgb_stats.success_difference_clustered(scenes)
        flat = [([x], [y]) for a, b in scenes for x, y in zip(a, b)]
        _, flo, fhi = pgb_stats.success_difference_clustered(flat)
        self.assertGreater(hi - lo, 2.5 * (fhi - flo))

    def test_seeded(self):
        c = [([1, 0, 1], [0, 0, 1]), ([1, 1], [1, 0]), ([0], [1]), ([1, 1, 1], [0, 1, 1])]
        self.assertEqual(pgb_stats.success_difference_clustered(c),
                         pgb_stats.success_difference_clustered(c))
