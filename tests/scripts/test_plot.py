"""plot.py: PNG files of the expected pixel size; absent protocols are skipped."""

import os
import tempfile
import unittest

import support
import synth


class PlotTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def check_png(self, path, size):
        self.assertTrue(os.path.isfile(path), path)
        self.assertGreater(os.path.getsize(path), 1000)
        self.assertEqual(support.png_size(path), size)

    def test_both_figures(self):
        synth.write_dir(self.dir, synth.generate(rng_seed=4, scenes=3, seeds=5))
        res = support.run_script("plot.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)
        figs = os.path.join(self.dir, "figures")
        self.check_png(os.path.join(figs, "fig6_book.png"), (1200, 400))
        self.check_png(os.path.join(figs, "fig8_book.png"), (600, 450))
        # The failure modes, and the forest plot: a row per scene (three) and the pooled row.
        self.check_png(os.path.join(figs, "failures_book.png"), (800, 400))
        self.check_png(os.path.join(figs, "forest_book.png"), (700, 260))
        self.assertIn("forest_book.png (3 scenes, pooled", res.stdout)

    def test_dpi_out_and_all_successes(self):
        synth.write_dir(self.dir, synth.generate(rng_seed=4, scenes=2, seeds=4))
        out = os.path.join(self.dir, "elsewhere")
        res = support.run_script("plot.py", self.dir, "--out", out, "--dpi", "50", "--fig8-cases", "all")
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(os.path.join(out, "fig6_book.png"), (600, 200))
        self.check_png(os.path.join(out, "fig8_book.png"), (300, 225))

    def test_two_tasks_no_cost_map(self):
        recs = synth.generate(rng_seed=6, scenes=2, seeds=3, protocols=("time_matched",))
        recs += synth.generate(rng_seed=7, scenes=2, seeds=3, protocols=("time_matched",), task="drill")
        for r in recs:
            r.pop("time", None)
        synth.write_dir(self.dir, recs)
        res = support.run_script("plot.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)
        for task in ("book", "drill"):
            self.check_png(os.path.join(self.dir, "figures", f"fig6_{task}.png"), (1200, 400))
            self.assertIn(f"skipping Fig. 8 for {task}", res.stdout)

    def test_missing_protocols_are_skipped(self):
        synth.write_dir(self.dir, synth.generate(rng_seed=8, scenes=2, seeds=3, protocols=("single",)))
        res = support.run_script("plot.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn("skipping Fig. 6 for book: no time_matched runs", res.stdout)
        self.assertIn("skipping Fig. 8 for book: no alpha_sweep runs", res.stdout)
        self.assertEqual(os.listdir(os.path.join(self.dir, "figures")), [])
        # the protocol of Fig. 6 can be chosen
        res = support.run_script("plot.py", self.dir, "--h1-protocol", "single")
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(os.path.join(self.dir, "figures", "fig6_book.png"), (1200, 400))

    def test_no_common_success(self):
        recs = synth.generate(rng_seed=9, scenes=1, seeds=3, protocols=("time_matched", "alpha_sweep"),
                              success_p={"reconfiguration_chomp": 1.0, "pregrasp_chomp": 0.0,
                                         "startset_chomp": 1.0, "best_of": 1.0})
        synth.write_dir(self.dir, recs)
        res = support.run_script("plot.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(os.path.join(self.dir, "figures", "fig6_book.png"), (1200, 400))
        self.check_png(os.path.join(self.dir, "figures", "fig8_book.png"), (600, 450))
        res = support.run_script("analyze.py", self.dir)
        self.assertEqual(res.returncode, 0, res.stderr)


if __name__ == "__main__":
    unittest.main()
