"""Reading runs.jsonl: torn last lines, malformed records, exit codes."""

import json
import os
import tempfile
import unittest

import support
import synth
from pgb import groups, records


def small_records():
    return synth.generate(rng_seed=5, scenes=2, seeds=3, protocols=("time_matched",))


class LoaderTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def test_torn_last_line_is_skipped_with_a_warning(self):
        recs = small_records()
        synth.write_dir(self.dir, recs, torn_tail='{"schema": 1, "key": "ab')
        warnings = []
        runs = records.load_runs(self.dir, warn_fn=warnings.append)
        self.assertEqual(len(runs), len(recs))
        self.assertEqual(len(warnings), 1)
        self.assertIn(f":{len(recs) + 1}:", warnings[0])
        self.assertIn("torn", warnings[0])
        for script in ("analyze.py", "plot.py"):
            res = support.run_script(script, self.dir)
            self.assertEqual(res.returncode, 0, res.stderr)
            self.assertIn("torn last line", res.stderr)

    def test_malformed_middle_line_exits_2_with_line_number(self):
        recs = small_records()
        synth.write_dir(self.dir, recs, raw_lines={4: '{"schema": 1, "key": '})
        with self.assertRaises(records.InputError) as ctx:
            records.load_runs(self.dir)
        self.assertIn("runs.jsonl:5:", str(ctx.exception))
        for script in ("analyze.py", "plot.py"):
            res = support.run_script(script, self.dir)
            self.assertEqual(res.returncode, 2, res.stdout + res.stderr)
            self.assertIn("runs.jsonl:5:", res.stderr)
            self.assertIn("invalid JSON", res.stderr)

    def test_invalid_record_exits_2_naming_line_and_field(self):
        recs = small_records()
        bad = dict(recs[2])
        del bad["success"]
        recs2 = dict(recs[6], alpha=1.5)
        synth.write_dir(self.dir, recs, raw_lines={2: json.dumps(bad)})
        res = support.run_script("analyze.py", self.dir)
        self.assertEqual(res.returncode, 2)
        self.assertIn("runs.jsonl:3:", res.stderr)
        self.assertIn("'success'", res.stderr)
        # a valid JSON last line that is not a valid record is an error too, not a torn line
        synth.write_dir(self.dir, recs[:6] + [recs2])
        res = support.run_script("analyze.py", self.dir)
        self.assertEqual(res.returncode, 2)
        self.assertIn("runs.jsonl:7:", res.stderr)
        self.assertIn("'alpha'", res.stderr)

    def test_field_checks(self):
        base = small_records()[0]
        cases = {
            "schema": dict(base, schema=2),
            "protocol": dict(base, protocol="random"),
            "status": dict(base, status="exploded"),
            "seed": dict(base, seed="3"),
            "cost.total": dict(base, success=True, cost={"total": None}),
            "time_s": dict(base, time_s=-1.0),
            "object": [1, 2, 3],
        }
        for name, obj in cases.items():
            with self.assertRaises(records.InputError, msg=name):
                records.parse_record(obj, "x:1", 1)
        ok = records.parse_record(dict(base, success=False, status="collision", cost=None), "x:1", 1)
        self.assertIsNone(ok.cost_total)

    def test_missing_file_and_empty_file(self):
        res = support.run_script("analyze.py", os.path.join(self.dir, "nothing"))
        self.assertEqual(res.returncode, 2)
        self.assertIn("cannot read", res.stderr)
        with open(os.path.join(self.dir, "runs.jsonl"), "w") as f:
            f.write("\n")
        res = support.run_script("analyze.py", self.dir)
        self.assertEqual(res.returncode, 2)
        self.assertIn("no run records", res.stderr)

    def test_repeated_key_keeps_the_last(self):
        recs = small_records()
        again = dict(recs[0], time_s=99.0)
        synth.write_dir(self.dir, recs + [again])
        warnings = []
        runs = records.load_runs(self.dir, warn_fn=warnings.append)
        self.assertEqual(len(runs), len(recs))
        self.assertEqual([r.time_s for r in runs if r.key == recs[0]["key"]], [99.0])
        self.assertEqual(len(warnings), 1)

    def test_best_run_per_case(self):
        recs = small_records()
        first = recs[0]
        worse = dict(first, key="k-worse", success=True, status="ok",
                     cost={"total": 1e6, "transport": None, "reconfiguration": None})
        fail = dict(first, key="k-fail", success=False, status="timeout", cost=None)
        synth.write_dir(self.dir, recs + [worse, fail])
        runs = records.load_runs(self.dir)
        best = groups.best_per_case(runs)
        chosen = best[first["algorithm"]][(first["scene"], first["seed"])]
        if first["success"]:
            self.assertEqual(chosen.key, first["key"])
        else:
            self.assertEqual(chosen.key, "k-worse")
        self.assertEqual(groups.repeated_cases(runs), 2)

    def test_manifest_fields(self):
        synth.write_dir(self.dir, small_records())
        fields = dict(records.manifest_fields(records.load_manifest(self.dir)))
        self.assertEqual(fields["git_sha"], "abc1234")
        self.assertEqual(fields["tool_version"], "0.1.0")
        with open(os.path.join(self.dir, "manifest.json"), "w") as f:
            f.write("{not json")
        warnings = []
        self.assertIsNone(records.load_manifest(self.dir, warn_fn=warnings.append))
        self.assertEqual(len(warnings), 1)

    def test_bad_usage_exits_2(self):
        self.assertEqual(support.run_script("analyze.py").returncode, 2)
        self.assertEqual(support.run_script("plot.py", self.dir, "--fig8-cases", "x").returncode, 2)


if __name__ == "__main__":
    unittest.main()
