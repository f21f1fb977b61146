"""render.py and report.py on a small real run: PNGs of the expected pixel size that are not
blank, a report page whose figure links resolve, the geometry JSON's push sides, and graceful
notes for directories without records, with failed runs only, of the drill, and of book and
drill runs together."""

import json
import os
import re
import shutil
import subprocess
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

import support

BIN = os.environ.get("PGB_BIN") or os.path.join(support.ROOT, "build", "pregrasp-bench")
SMALL_CONFIG = os.path.join(support.ROOT, "tests", "scripts", "small_book.yaml")
BOOK_01 = os.path.join(support.ROOT, "scenes", "book_01.yaml")
BOOK_02 = os.path.join(support.ROOT, "scenes", "book_02.yaml")
NEAR_BOX = os.path.join(support.ROOT, "tests", "tasks", "computed_surface", "near_box.yaml")


def pixels_of(path, hex_colour, tolerance=12):
    """How many pixels of the PNG are within `tolerance` (0-255, per channel) of the colour."""
    want = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    px = (np.asarray(mpimg.imread(path))[..., :3] * 255).astype(int).reshape(-1, 3)
    return int(np.sum(np.all(np.abs(px - want) <= tolerance, axis=1)))


def distinct_colours(path):
    img = mpimg.imread(path)
    px = (np.asarray(img)[..., :3] * 255).astype(np.uint8).reshape(-1, 3)
    return len(np.unique(px, axis=0))


class RenderTest(unittest.TestCase):
    """One small run (book_01, seed 0, 30 iterations, every algorithm) shared by the tests."""

    @classmethod
    def setUpClass(cls):
        if not os.access(BIN, os.X_OK):
            raise AssertionError(f"{BIN}: no pregrasp-bench binary; build it (scripts/setup.sh) or set PGB_BIN")
        cls.tmp = tempfile.TemporaryDirectory()
        cls.run_dir = os.path.join(cls.tmp.name, "run")
        res = subprocess.run([BIN, "run", BOOK_01, "--config", SMALL_CONFIG, "--protocol", "equal_iterations",
                              "--out", cls.run_dir, "--jobs", "2", "--quiet"],
                             capture_output=True, text=True, cwd=support.ROOT, timeout=300)
        if res.returncode != 0:
            raise AssertionError(f"the small run failed: {res.stderr}")
        with open(os.path.join(cls.run_dir, "runs.jsonl"), encoding="utf-8") as f:
            cls.records = [json.loads(line) for line in f if line.strip()]

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def render(self, *args):
        return support.run_script("render.py", "--bin", BIN, *args)

    def check_png(self, path, size, min_colours=20):
        self.assertTrue(os.path.isfile(path), path)
        self.assertGreater(os.path.getsize(path), 5000, path)
        self.assertEqual(support.png_size(path), size, path)
        self.assertGreater(distinct_colours(path), min_colours, f"{path} looks blank")

    def out(self, name):
        return os.path.join(self.tmp.name, "pictures", name)

    def key_of(self, algorithm):
        return next(r["key"] for r in self.records if r["algorithm"] == algorithm)

    def test_scene_grid(self):
        path = self.out("scenes.png")
        res = self.render("scene", BOOK_01, BOOK_02, "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (800, 400))  # two cells of 4 x 4 in at 100 dpi
        self.assertEqual([n for n in os.listdir(os.path.dirname(path)) if n.startswith(".render-")], [])

    def test_occupied_stretches_of_a_reachable_surface_are_drawn_apart(self):
        # near_box.yaml asks for the paper's surface, on which its box stands: its occupied
        # stretch is drawn in its own colour; book_01's graspable surface has none.
        from pgb.render import draw
        reach, grasp = self.out("near_box.png"), self.out("book_01.png")
        for scene, path in ((NEAR_BOX, reach), (BOOK_01, grasp)):
            res = self.render("scene", scene, "--out", path)
            self.assertEqual(res.returncode, 0, res.stderr)
        self.assertGreater(pixels_of(reach, draw.OCCUPIED_COLOR), 50)
        self.assertEqual(pixels_of(grasp, draw.OCCUPIED_COLOR), 0)

    def test_single_scene_and_dpi(self):
        path = self.out("scene_50dpi.png")
        res = self.render("--dpi", "50", "scene", BOOK_01, "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (300, 300))

    def test_push_of_a_run(self):
        path = self.out("push.png")
        res = self.render("push", BOOK_01, "--run", self.run_dir, "--key", self.key_of("reconfiguration_chomp"),
                          "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (800, 600))

    def test_grasps_and_costmap(self):
        path = self.out("grasps.png")
        res = self.render("grasps", BOOK_01, "--run", self.run_dir, "--seed", "0", "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (1200, 600))
        path = self.out("costmap.png")
        # the lattice of the small run: not restricted to the arms' reach (that map takes about 10 s)
        res = self.render("costmap", BOOK_01, "--plain-lattice", "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (700, 560))

    def test_arm(self):
        path = self.out("arm.png")
        res = self.render("arm", BOOK_01, "--run", self.run_dir, "--algorithm", "pregrasp_chomp", "--out", path)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_png(path, (1200, 600))

    def test_geometry_push_sides(self):
        """The contact of every push sample lies on the object's face opposite to the motion,
        between the object's centre and the hand's box."""
        gpath = os.path.join(self.tmp.name, "g.json")
        res = subprocess.run([BIN, "geometry", BOOK_01, "--push", "--run", self.run_dir, "--key",
                              self.key_of("reconfiguration_chomp"), "--out", gpath],
                             capture_output=True, text=True, cwd=support.ROOT)
        self.assertIn(res.returncode, (0, 1), res.stderr)
        with open(gpath, encoding="utf-8") as f:
            g = json.load(f)
        push = g["push"]
        self.assertTrue(push["reachable"])
        self.assertGreater(len(push["samples"]), 2)
        size = g["object"]["size"]
        for s in push["samples"]:
            x, y, th = s["object"]
            (ax, ay), (bx, by) = s["contact"]
            mx, my = (ax + bx) / 2, (ay + by) / 2
            # the midpoint, in the object frame, sits on the face of the side's axis
            lx = np.cos(th) * (mx - x) + np.sin(th) * (my - y)
            ly = -np.sin(th) * (mx - x) + np.cos(th) * (my - y)
            axis, sign = {"+x": (0, -1), "-x": (0, 1), "+y": (1, -1), "-y": (1, 1)}[s["side"]]
            self.assertAlmostEqual((lx, ly)[axis], sign * size[axis] / 2, places=6)
            self.assertAlmostEqual((lx, ly)[1 - axis], 0.0, places=6)
            hx, hy = s["hand"][0], s["hand"][1]
            self.assertLess(np.hypot(hx - mx, hy - my), np.hypot(hx - x, hy - y))
        # the record's own push path ends where the drawn one does
        end = push["samples"][-1]["object"]
        rec_end = g["record"]["push_path"][-1]
        self.assertAlmostEqual(end[0], rec_end[0], places=6)
        self.assertAlmostEqual(end[1], rec_end[1], places=6)

    def test_bad_input(self):
        res = self.render("push", BOOK_01, "--run", os.path.join(self.tmp.name, "missing"), "--out",
                          self.out("never.png"))
        self.assertEqual(res.returncode, 2)
        self.assertIn("runs.jsonl", res.stderr)
        self.assertFalse(os.path.exists(self.out("never.png")))
        res = self.render("arm", BOOK_01, "--run", self.run_dir, "--key", "nokey", "--out", self.out("never.png"))
        self.assertEqual(res.returncode, 2)
        self.assertIn("no run with key nokey", res.stderr)
        res = support.run_script("render.py", "--bin", os.path.join(self.tmp.name, "nobin"), "scene", BOOK_01,
                                 "--out", self.out("never.png"))
        self.assertEqual(res.returncode, 1)
        self.assertFalse(os.path.exists(self.out("never.png")))

    def check_report(self, directory, *extra):
        res = support.run_script("report.py", directory, "--bin", BIN, *extra)
        self.assertEqual(res.returncode, 0, res.stderr + res.stdout)
        page = os.path.join(directory, "report.md")
        with open(page, encoding="utf-8") as f:
            text = f.read()
        links = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
        for link in links:
            self.assertTrue(os.path.isfile(os.path.join(directory, link)), link)
        return text, links

    def test_report_of_the_run(self):
        d = os.path.join(self.tmp.name, "report_run")
        shutil.copytree(self.run_dir, d)
        text, links = self.check_report(d, "--max-scenes", "1")
        for name in ("scenes.png", "cost_maps.png", "push_book_01.png", "grasps_book_01.png", "arm_book_01.png"):
            self.assertIn(f"figures/{name}", links)
        self.check_png(os.path.join(d, "figures", "arm_book_01.png"), (1200, 600))
        self.assertIn("## Tables", text)
        self.assertIn("Success rate", text)
        self.assertIn("| reconfiguration_chomp |", text)

    def test_report_failed_only_and_missing_scene(self):
        """The small run's records turned into failures, plus runs of a scene without a file."""
        d = os.path.join(self.tmp.name, "failed")
        os.makedirs(d)
        shutil.copy(os.path.join(self.run_dir, "manifest.json"), d)
        with open(os.path.join(d, "runs.jsonl"), "w", encoding="utf-8") as f:
            for r in self.records:
                r = dict(r, success=False, status="collision", message="collision (test)")
                r["cost"] = dict(r["cost"], total=None)
                f.write(json.dumps(r) + "\n")
                f.write(json.dumps(dict(r, scene="nowhere", key=r["key"][:-2] + "ff")) + "\n")
        text, links = self.check_report(d, "--max-scenes", "2")
        self.assertIn("no run succeeded", text)
        self.assertIn("nowhere: scene file not found", text)
        self.assertIn("figures/grasps_book_01.png", links)
        self.assertIn("figures/arm_book_01.png", links)

    def test_report_without_records_and_of_the_drill(self):
        d = os.path.join(self.tmp.name, "committed")
        os.makedirs(d)
        for f in ("runs.csv", "summary.json", "manifest.json"):
            shutil.copy(os.path.join(support.ROOT, "results", "book", f), d)
        shutil.copytree(os.path.join(support.ROOT, "results", "book", "tables"), os.path.join(d, "tables"))
        text, _ = self.check_report(d, "--no-render")
        self.assertIn("no runs.jsonl", text)
        self.assertIn("Success rate", text)
        d = os.path.join(self.tmp.name, "drill")
        os.makedirs(d)
        for f in ("drill.jsonl", "manifest.json", "runs.csv", "summary.json"):
            shutil.copy(os.path.join(support.ROOT, "results", "drill", "beta_d", f), d)
        text, links = self.check_report(d)
        self.assertIn("figures/drill_sweep.png", links)
        # The six committed drill scenes: two rows of three, each row 450 px.
        self.check_png(os.path.join(d, "figures", "drill_sweep.png"), (1200, 900))
        self.assertIn("Drill sweep", text)

    def test_report_of_book_and_drill_runs(self):
        """One directory with book and drill runs (drill.jsonl beside runs.jsonl)."""
        d = os.path.join(self.tmp.name, "mixed")
        res = subprocess.run([BIN, "run", BOOK_01, os.path.join(support.ROOT, "scenes", "drill_01.yaml"),
                              "--config", SMALL_CONFIG, "--protocol", "equal_iterations", "--out", d, "--quiet"],
                             capture_output=True, text=True, cwd=support.ROOT, timeout=300)
        self.assertEqual(res.returncode, 0, res.stderr)
        text, links = self.check_report(d)
        for name in ("scenes.png", "cost_maps.png", "drill_sweep.png", "arm_book_01.png", "arm_drill_01.png"):
            self.assertIn(f"figures/{name}", links)
        self.check_png(os.path.join(d, "figures", "scenes.png"), (800, 400))
        self.check_png(os.path.join(d, "figures", "arm_drill_01.png"), (1200, 600))
        self.assertIn("Drill sweep", text)

    def test_report_bad_usage(self):
        empty = os.path.join(self.tmp.name, "empty")
        os.makedirs(empty)
        res = support.run_script("report.py", empty)
        self.assertEqual(res.returncode, 2)
        self.assertIn("not a run directory", res.stderr)
        self.assertEqual(os.listdir(empty), [])


if __name__ == "__main__":
    unittest.main()


class DrillWeightingTest(unittest.TestCase):
    """The drill picture names the Start-Set row (β_f = β_d = 0) apart from Reconfiguration
    CHOMP's β_f = 0, and takes the fixed weight of its title from the Reconfiguration rows."""

    def test_labels_and_fixed_weight(self):
        import sys
        sys.path.insert(0, os.path.join(support.ROOT, "scripts"))
        from pgb.render.drill import sweep_axis, weight_label
        beta_f = [(0.0, 0.0), (0.0, 20.0), (0.3, 20.0), (1.0, 20.0)]  # Start-Set first
        vary_f, fixed = sweep_axis(beta_f)
        self.assertTrue(vary_f)
        self.assertEqual(fixed, "β_d = 20")
        labels = [weight_label(f, d, vary_f) for f, d in beta_f]
        self.assertEqual(labels, ["Start-Set (no start cost)", "β_f = 0", "β_f = 0.3", "β_f = 1"])
        beta_d = [(0.3, 0.0), (0.3, 5.0), (0.3, 20.0)]  # β_d = 0 with β_f > 0: Reconfiguration
        vary_f, fixed = sweep_axis(beta_d)
        self.assertFalse(vary_f)
        self.assertEqual(fixed, "β_f = 0.3")
        self.assertEqual(weight_label(0.3, 0.0, vary_f), "β_d = 0")
