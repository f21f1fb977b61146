#!/usr/bin/env python3
"""Command-line tests of `pregrasp-bench run` at scale and of `pregrasp-bench merge`.

Each test runs a small batch (book_01 and book_02, three seeds each, a short CHOMP) and
compares its records with those of an uninterrupted run, timings aside:

  kill_resume     SIGKILL mid-run, a torn last line added, then --resume
  interrupt_int   SIGINT mid-run: exit 130, outputs of the completed cases, then --resume
  interrupt_term  the same with SIGTERM
  shards_merge    three shards merged equal the unsharded run; a missing shard, a repeated
                  shard and a shard of another configuration
  jobs            --jobs 1 and --jobs 2 write the same runs.csv and summary.json
  time_limit      --time-limit 1e-6: every run times out and the batch completes
  usage           a directory that holds runs needs --resume; bad --jobs, --shard; --out a
                  file; a runs.jsonl that is a directory or holds deeply nested JSON
  resume_guard    --resume refuses a directory made with another config, an edited scene,
                  an edited seed file or another build (unless --allow-version-change), and
                  writes nothing then
  lock            a second run into the --out of a running one exits 2 at once
  input_memory    validate of a large legal scene stays within 20 times its size in memory
  sweep           a 2 x 2 grid: one run directory per point, each point's options in its
                  records and manifest, sweep.json; a bad grid value exits 2, runs nothing
  time_matched    every algorithm of a case restarts until the slowest first run's time
                  has passed: time_s >= that budget, restarts recorded
  single_runs     `optimize --config` writes, for three cases, the record `run` wrote, and
                  `push --config` the pushing cost and path of a reconfiguration record, with
                  push, push_arm and context options set in the config
  drill           book and drill scenes in one batch: a run per weighting on the drill
                  scene with its trace, drill.jsonl, the same records for 1 and 2 jobs and
                  for two shards merged; time_matched with a drill scene exits 2

  reference       makes the uninterrupted run in --ref DIR, which the tests above then compare
                  with (each makes its own when DIR holds none)

Usage: batch_cli.py --bin build/pregrasp-bench [--ref DIR] TEST (run from the source directory).
"""

import argparse
import csv
import glob
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SCENES = ["scenes/book_01.yaml", "scenes/book_02.yaml"]
# The arms' reach map at 10 cm (5 cm by default): the batch machinery is under test here, and the
# map is built again by every process.
CONFIG = """\
chomp:
  n_points: 31
  max_iterations: 30
max_seeds: 3
push_arm:
  reach_map_resolution_m: 0.1
"""
RUNS = 2 * 3 * 4  # scenes x seeds x algorithms
TIMING_COLUMNS = {"time_s", "optimize_s", "cost_map_s", "validate_s"}

BIN = None
TMP = None
REF = None  # --ref: the uninterrupted run made once by the `reference` test (a CTest fixture)


def fail(message):
    print("FAIL: " + message, file=sys.stderr)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def config_file():
    """CONFIG's file: beside --ref when given (the config's path is part of a run's inputs, so
    every test compares with the reference through the same file), else in this test's TMP."""
    path = os.path.join(os.path.dirname(REF) if REF else TMP, "cli_config.yaml")
    if not os.path.exists(path) or open(path).read() != CONFIG:
        tmp = f"{path}.{os.getpid()}"
        with open(tmp, "w") as f:
            f.write(CONFIG)
        os.replace(tmp, path)  # tests running at once see the whole file or none
    return path


def run_args(out, *extra):
    return [BIN, "run", *SCENES, "--config", config_file(), "--out", out, *extra]


def run(out, *extra, expect=0):
    p = subprocess.run(run_args(out, *extra), capture_output=True, text=True)
    if p.returncode != expect:
        fail(f"{' '.join(run_args(out, *extra))}: exit {p.returncode}, expected {expect}\n"
             f"{p.stderr}")
    return p


def log_lines(out):
    """Lines of runs.jsonl; every one complete (newline-terminated) and valid JSON."""
    path = os.path.join(out, "runs.jsonl")
    with open(path, "rb") as f:
        data = f.read()
    check(data == b"" or data.endswith(b"\n"), f"{path}: the last line is not terminated")
    lines = data.decode().splitlines()
    for i, line in enumerate(lines, 1):
        try:
            json.loads(line)
        except ValueError:
            fail(f"{path}:{i}: not a complete JSON record: {line[:60]}")
    return lines


def without_timings(record):
    r = dict(record)
    r.pop("time_s", None)
    r.pop("time", None)
    return r


def records(out):
    """key -> record without timings; every key once."""
    out_records = {}
    for line in log_lines(out):
        r = json.loads(line)
        check(r["key"] not in out_records, f"{out}: key {r['key']} appears twice")
        out_records[r["key"]] = without_timings(r)
    return out_records


def csv_rows(out):
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    for row in rows:
        for c in TIMING_COLUMNS:
            row.pop(c)
    return rows


def summary(out):
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    for g in s["groups"].values():
        g.pop("time_mean_s", None)
        g.pop("time_median_s", None)
    return s


def manifest(out):
    with open(os.path.join(out, "manifest.json")) as f:
        return json.load(f)


def reference():
    """The uninterrupted run: --ref's when the `reference` test has made it, else made here."""
    if REF and os.path.exists(os.path.join(REF, "manifest.json")):
        ref = REF
    else:
        ref = os.path.join(TMP, "ref")
        run(ref, "--jobs", "2", "--quiet")
    recs = records(ref)
    check(len(recs) == RUNS, f"reference: {len(recs)} runs, expected {RUNS}")
    return ref, recs


def same_as_reference(out, ref, ref_records, what):
    got = records(out)
    check(set(got) == set(ref_records),
          f"{what}: keys differ from the uninterrupted run "
          f"({len(set(ref_records) - set(got))} missing, {len(set(got) - set(ref_records))} extra)")
    for k, r in ref_records.items():
        check(got[k] == r, f"{what}: record {k} ({r['scene']} seed {r['seed']} {r['algorithm']}) "
                           f"differs from the uninterrupted run")
    check(csv_rows(out) == csv_rows(ref), f"{what}: runs.csv differs beyond the timing columns")
    check(summary(out) == summary(ref), f"{what}: summary.json differs beyond the timings")


def start_and_wait(out, min_lines, *extra):
    """Starts a run and returns the process once runs.jsonl has min_lines lines."""
    p = subprocess.Popen(run_args(out, *extra), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    path = os.path.join(out, "runs.jsonl")
    deadline = time.time() + 120
    while time.time() < deadline:
        if p.poll() is not None:
            fail(f"the run ended (exit {p.returncode}) before it could be stopped; make the test "
                 f"batch longer\n{p.stderr.read()}")
        try:
            with open(path, "rb") as f:
                if f.read().count(b"\n") >= min_lines:
                    return p
        except FileNotFoundError:
            pass
        time.sleep(0.005)
    p.kill()
    fail("no records within 120 s")


def test_kill_resume():
    ref, ref_records = reference()
    out = os.path.join(TMP, "killed")
    p = start_and_wait(out, 2, "--jobs", "2", "--quiet")
    p.send_signal(signal.SIGKILL)
    p.wait()
    p.stderr.close()
    done = len(log_lines(out))
    check(0 < done < RUNS, f"killed after {done} of {RUNS} runs: expected mid-run")
    # A write cut short: half a record with no newline.
    with open(os.path.join(out, "runs.jsonl")) as f:
        first = f.readline()
    with open(os.path.join(out, "runs.jsonl"), "a") as f:
        f.write(first[: len(first) // 2])
    # Without --resume the directory is refused.
    p2 = run(out, "--quiet", expect=2)
    check("--resume" in p2.stderr, f"the refusal does not mention --resume: {p2.stderr}")
    p3 = run(out, "--jobs", "2", "--quiet", "--resume")
    check("dropping a torn last line" in p3.stderr, f"no warning about the torn line: {p3.stderr}")
    same_as_reference(out, ref, ref_records, "kill -9 and --resume")
    check(manifest(out)["complete"] is True, "manifest: complete is not true after the resume")
    print(f"ok: killed after {done} of {RUNS} runs; resumed to the uninterrupted records")


def test_interrupt(sig):
    ref, ref_records = reference()
    out = os.path.join(TMP, "interrupted")
    p = start_and_wait(out, 1, "--jobs", "2")
    p.send_signal(sig)
    _, err = p.communicate(timeout=300)
    check(p.returncode == 130, f"exit {p.returncode} after {sig.name}, expected 130\n{err}")
    check("interrupted:" in err and "--resume" in err, f"no interruption notice: {err}")
    recs = records(out)
    check(len(recs) < RUNS, f"all {RUNS} runs were made: the signal came too late")
    # The cases in flight were finished: every case has all four runs.
    by_case = {}
    for r in recs.values():
        by_case.setdefault((r["scene"], r["seed"]), []).append(r["algorithm"])
    for case, algs in by_case.items():
        check(sorted(algs) == sorted(["reconfiguration_chomp", "pregrasp_chomp",
                                      "startset_chomp", "best_of"]),
              f"case {case} is incomplete after {sig.name}: {algs}")
    rows = csv_rows(out)
    check(len(rows) == len(recs), f"runs.csv has {len(rows)} rows for {len(recs)} records")
    check(sum(g["runs"] for g in summary(out)["groups"].values()) == len(recs),
          "summary.json does not count the completed runs")
    check(manifest(out)["complete"] is False, "manifest: complete is not false")
    run(out, "--jobs", "2", "--quiet", "--resume")
    same_as_reference(out, ref, ref_records, f"{sig.name} and --resume")
    print(f"ok: {sig.name} after {len(by_case)} cases; exit 130; resumed to the uninterrupted "
          f"records")


def merge(*dirs, out, expect):
    p = subprocess.run([BIN, "merge", *dirs, "--out", out], capture_output=True, text=True)
    if p.returncode != expect:
        fail(f"merge {' '.join(dirs)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
    return p


def test_shards_merge():
    ref, ref_records = reference()
    shards = []
    counts = []
    for i in range(3):
        d = os.path.join(TMP, f"shard{i}")
        run(d, "--shard", f"{i}/3", "--jobs", "1", "--quiet")
        counts.append(len(records(d)))
        shards.append(d)
    check(sum(counts) == RUNS, f"shards hold {counts} runs, {RUNS} in all expected")
    for c in counts:
        check(c % 4 == 0, f"a shard holds {c} runs: cases were split ({counts})")
    merged = os.path.join(TMP, "merged")
    p = merge(*shards, out=merged, expect=0)
    check(f"{RUNS} runs of {RUNS} expected, 0 missing" in p.stderr, p.stderr)
    same_as_reference(merged, ref, ref_records, "three shards merged")
    m = manifest(merged)
    check(m["complete"] is True and len(m["merged_from"]) == 3, "merged manifest")
    # The merged runs.jsonl is in the canonical order, the same as the reference's runs.csv.
    keys = [json.loads(line)["key"] for line in log_lines(merged)]
    check(keys == [r["key"] for r in csv_rows(ref)], "merged runs.jsonl is not in canonical order")

    # A shard left out: exit 1, the missing shard and runs named; the directory is written.
    p = merge(shards[0], shards[1], out=os.path.join(TMP, "partial"), expect=1)
    check("missing: shard 2/3" in p.stderr and f"{counts[2]} missing" in p.stderr, p.stderr)
    check(os.path.exists(os.path.join(TMP, "partial", "summary.json")), "partial merge not written")
    # A shard given twice: duplicates reported, identical apart from timings.
    p = merge(shards[0], shards[0], shards[1], shards[2], out=os.path.join(TMP, "dup"), expect=0)
    check(f"{counts[0]} duplicates (0 conflicting)" in p.stderr, p.stderr)
    check("shard 0/3 is given 2 times" in p.stderr, p.stderr)
    # Another configuration: refused, nothing written.
    other = os.path.join(TMP, "other")
    run(other, "--shard", "2/3", "--alpha", "0.3", "--quiet")
    bad = os.path.join(TMP, "bad")
    p = merge(shards[0], shards[1], other, out=bad, expect=2)
    check("config_hash" in p.stderr and "cannot be merged" in p.stderr, p.stderr)
    check(not os.path.exists(bad), "a refused merge wrote its output")
    # Another content of a scene (a shard run after an edit): refused, nothing written.
    edited = os.path.join(TMP, "edited_shard")
    shutil.copytree(shards[2], edited)
    m = manifest(edited)
    m["scene_files"][0]["hash"] = "0123456789abcdef"
    with open(os.path.join(edited, "manifest.json"), "w") as f:
        json.dump(m, f)
    p = merge(shards[0], shards[1], edited, out=bad, expect=2)
    check("scene_files: the scenes differ" in p.stderr and "0123456789abcdef" in p.stderr,
          p.stderr)
    check(not os.path.exists(bad), "a refused merge wrote its output")
    # A run of another batch appended to a shard's log: refused naming its line, nothing written.
    mixed = os.path.join(TMP, "mixed_shard")
    shutil.copytree(shards[2], mixed)
    with open(os.path.join(mixed, "runs.jsonl"), "a") as f:
        f.write(log_lines(other)[0] + "\n")
    p = merge(shards[0], shards[1], mixed, out=bad, expect=2)
    check(f"mixed_shard/runs.jsonl:{counts[2] + 1}: expected a run of this directory's batch"
          in p.stderr and "a run of another batch" in p.stderr, p.stderr)
    check(not os.path.exists(bad), "a refused merge wrote its output")
    # Into a directory that holds runs: refused.
    p = merge(shards[0], out=merged, expect=2)
    print(f"ok: shards of {counts} runs merged to the unsharded records")


def test_jobs():
    ref, ref_records = reference()
    one = os.path.join(TMP, "one")
    run(one, "--jobs", "1", "--quiet")
    same_as_reference(one, ref, ref_records, "--jobs 1 against --jobs 2")
    print("ok: --jobs 1 and --jobs 2 give the same runs.csv and summary.json")


def test_time_limit():
    out = os.path.join(TMP, "limited")
    run(out, "--time-limit", "1e-6", "--jobs", "2", "--quiet")
    recs = records(out)
    check(len(recs) == RUNS, f"{len(recs)} runs, expected {RUNS}")
    statuses = {r["status"] for r in recs.values()}
    check(statuses == {"timeout"}, f"statuses {statuses}, expected timeout only")
    check(all(r["options"]["run_time_limit_s"] == 1e-6 for r in recs.values()),
          "the limit is not echoed in the options")
    print(f"ok: {RUNS} timeout records, the batch completed")


def test_usage():
    out = os.path.join(TMP, "usage")
    for bad, what in ((["--jobs", "-1"], "--jobs: expected a number >= 1, got -1"),
                      (["--jobs", "0"], "--jobs: expected a number >= 1, got 0"),
                      (["--shard", "3/3"], "--shard"), (["--shard", "x"], "--shard"),
                      (["--time-limit", "-1"], "--time-limit"),
                      (["--time-limit", "nan"],
                       "--time-limit: expected seconds >= 0 (0 = no limit), got nan")):
        p = run(out, *bad, expect=2)
        check(what in p.stderr, f"{bad}: {p.stderr}")
        check(not os.path.exists(out), f"{bad}: created {out}")
    # An empty path (an unset shell variable) is bad usage, not the defaults.
    for argv in (["run", SCENES[0], "--config", "", "--out", out],
                 ["run", SCENES[0], "--out", ""],
                 ["validate", SCENES[0], "--config", ""],
                 ["sweep", "configs/sweep_example.yaml", "--out", ""]):
        p = subprocess.run([BIN, *argv], capture_output=True, text=True)
        check(p.returncode == 2 and "expected a path, got an empty string" in p.stderr,
              f"{argv}: exit {p.returncode}, {p.stderr}")
        check(not os.path.exists(out), f"{argv}: created {out}")
    # seeds --out naming a directory: bad usage before any sampling, nothing left behind.
    os.makedirs(os.path.join(TMP, "seeds_dir"), exist_ok=True)
    p = subprocess.run([BIN, "seeds", SCENES[0], "--count", "1", "--out",
                        os.path.join(TMP, "seeds_dir")], capture_output=True, text=True)
    check(p.returncode == 2 and "--out: expected a file to write, got a directory" in p.stderr,
          f"seeds --out DIR: exit {p.returncode}, {p.stderr}")
    check(os.listdir(os.path.join(TMP, "seeds_dir")) == [] and
          not os.path.exists(os.path.join(TMP, "seeds_dir.tmp")), "seeds --out DIR left files")
    # Bad scenes among good ones, read on two threads: exit 2, the first bad file in the
    # order given is named, nothing is written.
    bad_a = "tests/scene/bad/bad_frame_id.yaml"
    bad_b = "tests/scene/bad/bad_operation.yaml"
    for files in ([SCENES[0], bad_a, SCENES[1], bad_b], [bad_b, SCENES[0], bad_a]):
        p = subprocess.run([BIN, "run", *files, "--config", config_file(), "--out", out,
                            "--jobs", "2", "--quiet"], capture_output=True, text=True)
        first = next(f for f in files if "/bad/" in f)
        check(p.returncode == 2 and first in p.stderr and
              [f for f in (bad_a, bad_b) if f != first][0] not in p.stderr,
              f"bad scenes {files}: exit {p.returncode}, {p.stderr}")
        check(not os.path.exists(out), f"bad scenes {files}: created {out}")
    p = subprocess.run([BIN, "merge", os.path.join(TMP, "nothing"), "--out",
                        os.path.join(TMP, "m")], capture_output=True, text=True)
    check(p.returncode == 2 and "manifest" in p.stderr, f"merge of nothing: {p.stderr}")
    # --out naming a regular file: bad usage (exit 2), the file untouched.
    afile = os.path.join(TMP, "afile")
    with open(afile, "w") as f:
        f.write("x")
    p = run(afile, expect=2)
    check(f"{afile}: --out: expected a directory, got a regular file" in p.stderr, p.stderr)
    p = subprocess.run([BIN, "merge", os.path.join(TMP, "nothing"), "--out", afile],
                       capture_output=True, text=True)
    check(p.returncode == 2 and "--out: expected a directory" in p.stderr, f"merge: {p.stderr}")
    with open(afile) as f:
        check(f.read() == "x", "--out file was changed")
    # A run directory whose runs.jsonl is a directory is no empty log; one whose runs.jsonl
    # holds deeply nested JSON is refused naming the line (it once overflowed the stack).
    ref, _ = reference()
    for name, make in (("log_is_dir", lambda path: os.mkdir(path)),
                       ("log_is_deep", lambda path: open(path, "a").write(
                           "[" * 1000000 + "]" * 1000000 + "\n"))):
        d = os.path.join(TMP, name)
        shutil.copytree(ref, d)
        log = os.path.join(d, "runs.jsonl")
        if name == "log_is_dir":
            os.remove(log)
        make(log)
        expected = (f"{log}: expected a regular file, got a directory" if name == "log_is_dir"
                    else f"{log}:{RUNS + 1}:65: expected JSON nested at most 64 levels deep")
        p = merge(d, out=os.path.join(TMP, name + "_merged"), expect=2)
        check(expected in p.stderr, f"merge {name}: {p.stderr}")
        check(not os.path.exists(os.path.join(TMP, name + "_merged")), f"merge {name} wrote")
        if name == "log_is_deep":
            before = open(log).read()
            p = run(d, "--resume", "--quiet", expect=2)
            check(expected in p.stderr, f"resume {name}: {p.stderr}")
            check(open(log).read() == before, f"resume {name} changed runs.jsonl")
            check(not os.path.exists(os.path.join(d, ".lock")), "the lock file was left")
    print("ok: bad usage exits 2 and writes nothing")


def test_resume_guard():
    # A copy of the scenes, so that one can be edited.
    scenes_dir = os.path.join(TMP, "scenes")
    shutil.copytree("scenes", scenes_dir)
    scenes = [os.path.join(scenes_dir, os.path.basename(s)) for s in SCENES]

    def go(out, *extra, expect=0):
        args = [BIN, "run", *scenes, "--config", config_file(), "--out", out, "--quiet", *extra]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != expect:
            fail(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
        return p

    out = os.path.join(TMP, "guarded")
    go(out)
    files = {f: open(os.path.join(out, f), "rb").read()
             for f in ("runs.jsonl", "runs.csv", "summary.json", "manifest.json")}
    m = manifest(out)
    check([s["name"] for s in m["scene_files"]] == ["book_01", "book_02"], f"{m['scene_files']}")
    for s in m["scene_files"]:
        check(all(len(s[k]) == 16 for k in ("hash", "urdf_hash", "seeds_hash", "content_hash")),
              f"scene_files: {s}")

    def unchanged(what):
        for f, data in files.items():
            check(open(os.path.join(out, f), "rb").read() == data, f"{what}: {f} changed")
        check(not os.path.exists(os.path.join(out, ".lock")), f"{what}: the lock file was left")

    # The same inputs: nothing new to run.
    go(out, "--resume")
    check(len(log_lines(out)) == RUNS, "a resume of a complete batch added runs")
    files["manifest.json"] = open(os.path.join(out, "manifest.json"), "rb").read()
    files["runs.csv"] = open(os.path.join(out, "runs.csv"), "rb").read()
    files["summary.json"] = open(os.path.join(out, "summary.json"), "rb").read()
    # Another configuration: refused, the differing field named.
    p = go(out, "--resume", "--alpha", "0.3", expect=2)
    check("config_hash:" in p.stderr and "config.alpha: 0.5 there, 0.3 now" in p.stderr,
          p.stderr)
    unchanged("another config")
    # The book's start moved in a scene: refused, the scene named.
    scene = scenes[0]
    text = open(scene).read()
    with open(scene, "w") as f:
        f.write(text.replace("start: {x: 0.8,", "start: {x: 0.81,"))
    check(open(scene).read() != text, "the scene was not edited")
    p = go(out, "--resume", expect=2)
    check(f"scene book_01: scene file {scene}: content hash" in p.stderr, p.stderr)
    unchanged("an edited scene")
    # The edited scene's runs get other keys.
    other = os.path.join(TMP, "edited")
    go(other)
    check(not set(records(other)) & {k for k, r in records(out).items()
                                     if r["scene"] == "book_01"},
          "an edited scene kept the keys of its runs")
    with open(scene, "w") as f:
        f.write(text)
    # A run of another batch appended to the log: refused naming its line, nothing written.
    foreign = next(line for line in open(os.path.join(other, "runs.jsonl"))
                   if json.loads(line)["scene"] == "book_01")
    with open(os.path.join(out, "runs.jsonl"), "a") as f:
        f.write(foreign)
    p = go(out, "--resume", expect=2)
    check(f"runs.jsonl:{RUNS + 1}: expected a run of this batch" in p.stderr and
          "a run of another batch" in p.stderr, p.stderr)
    with open(os.path.join(out, "runs.jsonl"), "wb") as f:
        f.write(files["runs.jsonl"])
    unchanged("a run of another batch")
    # An edited seed file: refused.
    seeds = os.path.join(scenes_dir, "seeds", "book_02.yaml")
    seeds_text = open(seeds).read()
    with open(seeds, "w") as f:
        f.write(seeds_text + "\n# edited\n")
    p = go(out, "--resume", expect=2)
    check(f"scene book_02: seed file {seeds}: content hash" in p.stderr, p.stderr)
    unchanged("an edited seed file")
    with open(seeds, "w") as f:
        f.write(seeds_text)
    # Another build: refused unless --allow-version-change, which lists the earlier build.
    m = manifest(out)
    m["git_sha"] = "0123456789ab"
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(m, f)
    files["manifest.json"] = open(os.path.join(out, "manifest.json"), "rb").read()
    p = go(out, "--resume", expect=2)
    check("git_sha: 0123456789ab there," in p.stderr and "--allow-version-change" in p.stderr,
          p.stderr)
    unchanged("another build")
    p = go(out, "--resume", "--allow-version-change")
    check("warning:" in p.stderr and "0123456789ab" in p.stderr, p.stderr)
    m = manifest(out)
    check([b["git_sha"] for b in m.get("earlier_builds", [])] == ["0123456789ab"],
          f"earlier_builds: {m.get('earlier_builds')}")
    check(m["git_sha"] != "0123456789ab", "the manifest kept the old build")
    # Runs but no manifest: what made them cannot be told.
    os.remove(os.path.join(out, "manifest.json"))
    p = go(out, "--resume", expect=2)
    check("manifest.json: --resume: expected the manifest of the runs" in p.stderr, p.stderr)
    print("ok: --resume refused another config, an edited scene and seed file, another build")


def test_lock():
    out = os.path.join(TMP, "locked")
    # All nine book scenes, so that the first run is still running when the second has
    # read its scenes (every scene's setup comes before the lock).
    scenes = sorted(glob.glob("scenes/book_*.yaml"))
    runs = len(scenes) * 3 * 4
    args = [BIN, "run", *scenes, "--config", config_file(), "--out", out]
    first = subprocess.Popen(args + ["--jobs", "1", "--quiet"], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
    log = os.path.join(out, "runs.jsonl")
    deadline = time.time() + 300
    while not (os.path.exists(log) and os.path.getsize(log) > 0):
        check(first.poll() is None and time.time() < deadline, "the first run wrote no record")
        time.sleep(0.01)
    t0 = time.time()
    p = subprocess.run(args + ["--resume", "--quiet"], capture_output=True, text=True)
    took = time.time() - t0
    check(p.returncode == 2, f"second run: exit {p.returncode}\n{p.stderr}")
    check(f"{out}: in use by another pregrasp-bench process (pid {first.pid} on " in p.stderr,
          p.stderr)
    check(took < 60, f"the second run took {took:.0f} s to give up")
    _, err = first.communicate(timeout=900)
    check(first.returncode == 0, f"first run: exit {first.returncode}\n{err}")
    recs = records(out)  # every key once
    check(len(recs) == runs, f"{len(recs)} runs, expected {runs}")
    check(not os.path.exists(os.path.join(out, ".lock")), "the lock file was left")
    print(f"ok: the second run exited 2 after {took:.1f} s; {runs} runs, each key once")


def test_input_memory():
    # A large legal scene: the book_01 scene with many allowed collision pairs.
    text = open("scenes/book_01.yaml").read().replace("urdf: robots/",
                                                      "urdf: " + os.path.abspath("scenes/robots") + "/")
    check("allowed_collisions:" not in text, "book_01 already has allowed_collisions")
    pair = "  - [book, table]\n"
    scene = os.path.join(TMP, "big.yaml")
    with open(scene, "w") as f:
        f.write(text + "allowed_collisions:\n" + pair * (8_000_000 // len(pair)))
    size = os.path.getsize(scene)
    # Measured in a child of its own, so that nothing else counts.
    code = ("import resource, subprocess, sys; "
            "p = subprocess.run(sys.argv[1:], capture_output=True); "
            "print(p.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    p = subprocess.run([sys.executable, "-c", code, BIN, "validate", scene], capture_output=True,
                       text=True)
    rc, kib = (int(x) for x in p.stdout.split())
    check(rc in (0, 1), f"validate: exit {rc}")
    ratio = kib * 1024 / size
    check(ratio <= 20, f"validate of {size} bytes peaked at {kib} KiB: {ratio:.1f} times the size")
    # Over the bound: refused before it is parsed, naming the file.
    p = subprocess.run([BIN, "--max-input-mb", "4", "validate", scene], capture_output=True,
                       text=True)
    check(p.returncode == 2 and f"{scene}: expected an input file of at most 4 MiB, got {size} "
          "bytes" in p.stderr, f"{p.returncode} {p.stderr}")
    print(f"ok: validate of {size / 1e6:.1f} MB peaked at {kib / 1024:.0f} MiB ({ratio:.1f}x)")


def test_sweep():
    base = config_file()
    sweep = os.path.join(TMP, "sweep.yaml")
    scenes = ", ".join(os.path.abspath(s) for s in SCENES[:1])
    with open(sweep, "w") as f:
        f.write(f"scenes: [{scenes}]\nconfig: {base}\nprotocol: equal_iterations\n"
                "grid:\n  alpha: [0.25, 0.75]\n  chomp.lambda: [50, 200]\n")
    out = os.path.join(TMP, "sweep_out")
    p = subprocess.run([BIN, "sweep", sweep, "--out", out, "--jobs", "2", "--quiet"],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"sweep: exit {p.returncode}\n{p.stderr}")
    with open(os.path.join(out, "sweep.json")) as f:
        index = json.load(f)
    names = [pt["name"] for pt in index["points"]]
    check(names == ["alpha=0.25,chomp.lambda=50", "alpha=0.25,chomp.lambda=200",
                    "alpha=0.75,chomp.lambda=50", "alpha=0.75,chomp.lambda=200"], f"{names}")
    keys = set()
    for pt in index["points"]:
        d = os.path.join(out, pt["dir"])
        recs = records(d)
        check(len(recs) == 3 * 4, f"{pt['name']}: {len(recs)} runs")
        alpha, lam = float(pt["overrides"]["alpha"]), float(pt["overrides"]["chomp.lambda"])
        for r in recs.values():
            check(r["alpha"] == alpha and r["options"]["chomp"]["lambda"] == lam,
                  f"{pt['name']}: a record has alpha {r['alpha']}, "
                  f"lambda {r['options']['chomp']['lambda']}")
            check(r["protocol"] == "equal_iterations", r["protocol"])
        keys |= set(recs)
        with open(os.path.join(d, "manifest.json")) as f:
            m = json.load(f)
        check(m["sweep"]["point"] == pt["name"], f"manifest of {pt['name']}: {m.get('sweep')}")
    check(len(keys) == 4 * 12, f"{len(keys)} distinct run keys over the points, expected 48")
    # The sweep's directory is its own: the same sweep continues with --resume; another grid,
    # a second sweep without --resume and a plain run into it are refused, the index untouched.
    index_text = open(os.path.join(out, "sweep.json")).read()
    p = subprocess.run([BIN, "sweep", sweep, "--out", out, "--resume", "--quiet"],
                       capture_output=True, text=True)
    check(p.returncode == 0, f"sweep --resume: exit {p.returncode}\n{p.stderr}")
    other = os.path.join(TMP, "sweep_other.yaml")
    with open(other, "w") as f:
        f.write(f"scenes: [{scenes}]\nconfig: {base}\nprotocol: equal_iterations\n"
                "grid:\n  alpha: [0.5]\n")
    for argv, what in (([BIN, "sweep", other, "--out", out, "--resume"], "another grid's"),
                       ([BIN, "sweep", sweep, "--out", out], "already holds a sweep"),
                       ([BIN, "run", SCENES[0], "--config", base, "--out", out],
                        "got a sweep directory")):
        p = subprocess.run(argv, capture_output=True, text=True)
        check(p.returncode == 2 and what in p.stderr, f"{argv}: exit {p.returncode}, {p.stderr}")
        check(open(os.path.join(out, "sweep.json")).read() == index_text,
              f"{argv}: sweep.json changed")
    with open(sweep, "a") as f:
        f.write("  chomp.max_iterations: [10, -3]\n")
    bad = os.path.join(TMP, "sweep_bad")
    p = subprocess.run([BIN, "sweep", sweep, "--out", bad], capture_output=True, text=True)
    check(p.returncode == 2 and "sweep.yaml:7:" in p.stderr and
          "grid.chomp.max_iterations[1]" in p.stderr, f"bad sweep: {p.returncode} {p.stderr}")
    check(not os.path.exists(bad), "a bad sweep wrote its directory")
    print("ok: 4 sweep points, each with its own options; a bad value named and nothing run")


def test_time_matched():
    out = os.path.join(TMP, "tm")
    run(out, "--protocol", "time_matched", "--jobs", "2", "--quiet")
    raw = [json.loads(line) for line in log_lines(out)]
    check(len(raw) == RUNS, f"{len(raw)} runs, expected {RUNS}")
    cases = {}
    for r in raw:
        check(r["protocol"] == "time_matched", r["protocol"])
        cases.setdefault((r["scene"], r["seed"]), {})[r["algorithm"]] = r
    restarts = 0
    for case, by in cases.items():
        base = [by[a] for a in ("reconfiguration_chomp", "pregrasp_chomp", "startset_chomp")]
        # Every algorithm runs until the budget B (the slowest first run) has passed, so each
        # total time is >= B; one without restarts took its first run's time, which is <= B.
        unrestarted = [b["time_s"] for b in base if b["restarts"] == 0]
        if unrestarted:
            check(min(b["time_s"] for b in base) >= max(unrestarted),
                  f"{case}: an algorithm stopped before the slowest first run's time")
        restarts += sum(b["restarts"] for b in base)
        bo = by["best_of"]
        check(bo["restarts"] == 0 and abs(bo["time_s"] - by["pregrasp_chomp"]["time_s"] -
                                          by["startset_chomp"]["time_s"]) < 1e-9,
              f"{case}: best_of time")
    check(restarts > 0, "no algorithm restarted on any case")
    print(f"ok: {len(cases)} time-matched cases, {restarts} restarts in all")


DRILL_CONFIG = CONFIG + """\
drill:
  chomp: {n_points: 31, max_iterations: 30}
  beta_f: [0.0, 1.0]
  beta_d: 20.0
"""


# CONFIG ends in its push_arm map.
SINGLE_CONFIG = CONFIG.replace("max_seeds: 3", "max_seeds: 2") + """\
  ik_attempts: 6
push:
  pusher_friction: 0.6
  unreachable_penalty_per_m: 12.0
context:
  goal_attempts: 15
  ik:
    restarts: 25
"""


def test_single_runs():
    config = os.path.join(TMP, "single.yaml")
    with open(config, "w") as f:
        f.write(SINGLE_CONFIG)
    out = os.path.join(TMP, "runs")
    cmd = [BIN, "run", SCENES[0], "--config", config, "--out", out, "--quiet"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    check(p.returncode == 0, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr}")
    by_case = {(r["seed"], r["algorithm"]): r for r in records(out).values()}
    opts = next(iter(by_case.values()))["options"]
    check(opts["push"]["pusher_friction"] == 0.6 and opts["push_arm"]["ik_attempts"] == 6 and
          opts["context"]["ik"]["restarts"] == 25 and opts["context"]["goal_attempts"] == 15,
          f"the config's push, push_arm and context options are not in the records: {opts}")
    with open(os.path.join(out, "manifest.json")) as f:
        m = json.load(f)
    check(m["config"]["push"]["unreachable_penalty_per_m"] == 12.0,
          "the manifest's config lacks the push options")
    for seed, algorithm in [(0, "reconfiguration_chomp"), (1, "pregrasp_chomp"),
                            (1, "startset_chomp")]:
        path = os.path.join(TMP, f"optimize_{seed}_{algorithm}.json")
        cmd = [BIN, "optimize", SCENES[0], "--seed", str(seed), "--algorithm", algorithm,
               "--config", config, "--out", path]
        p = subprocess.run(cmd, capture_output=True, text=True)
        check(p.returncode == 0, f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr}")
        with open(path) as f:
            got = without_timings(json.load(f))
        want = by_case[(seed, algorithm)]
        diff = sorted(k for k in set(got) | set(want) if got.get(k) != want.get(k))
        check(not diff, f"optimize seed {seed} {algorithm}: fields {diff} differ from run's record")
    rec = by_case[(0, "reconfiguration_chomp")]
    g = rec["grasp_pose"]
    path = os.path.join(TMP, "push.json")
    cmd = [BIN, "push", SCENES[0], "--config", config, "--out", path,
           f"--to={g['x']!r},{g['y']!r},{g['theta']!r}"]
    p = subprocess.run(cmd, capture_output=True, text=True)
    with open(path) as f:
        push = json.load(f)
    follows = push.get("push_arm", {}).get("feasible", False)
    check(p.returncode == (0 if follows else 1),
          f"push: exit {p.returncode} with the arm {'following' if follows else 'not following'}"
          f" the push\n{p.stderr}")
    check(("no arm can follow" in p.stderr) == (push["reachable"] and not follows),
          f"push: stderr does not say whether the arm can follow: {p.stderr}")
    check(push["cost_m"] * 100.0 == rec["cost"]["reconfiguration"],
          f"push --config: cost {push['cost_m']} m, the record's {rec['cost']['reconfiguration']}")
    if rec["push_path"]:
        check([w[:3] for w in push["push_path"]] == rec["push_path"],
              "push --config: the push path differs from the record's")


def test_drill():
    config = os.path.join(TMP, "drill.yaml")
    with open(config, "w") as f:
        f.write(DRILL_CONFIG.replace("max_seeds: 3", "max_seeds: 2"))
    scenes = ["scenes/book_01.yaml", "scenes/drill_01.yaml"]

    def go(out, *extra, expect=0):
        args = [BIN, "run", *scenes, "--config", config, "--out", out, "--quiet", *extra]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != expect:
            fail(f"{' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stderr}")
        return p

    two = os.path.join(TMP, "two")
    go(two, "--jobs", "2")
    recs = records(two)
    book = [r for r in recs.values() if r["task"] == "book"]
    drill = [r for r in recs.values() if r["task"] == "drill"]
    check(len(book) == 2 * 4, f"{len(book)} book runs, expected 8")
    check(len(drill) == 2 * 2, f"{len(drill)} drill runs, expected 4 (2 seeds x 2 weightings)")
    check(sorted({r["algorithm"] for r in drill}) ==
          ["reconfiguration_chomp/beta_f=0.0/beta_d=20.0",
           "reconfiguration_chomp/beta_f=1.0/beta_d=20.0"],
          f"drill algorithms {sorted({r['algorithm'] for r in drill})}")
    for r in drill:
        # The drill map's options over the drill's defaults (the book's without the start cap).
        check(r["options"]["chomp"]["n_points"] == 31 and
              r["options"]["chomp"]["max_start_step_m"] == 0,
              f"drill run {r['key']} did not use the drill map's CHOMP options")
        check(len(r["drill"]["steps"]) == r["iterations"] + 1, "a drill trace lacks steps")
        check(r["alpha"] == 0.5 and r["protocol"] == "single", "drill record alpha/protocol")
    for r in book:
        check("drill" not in r and "drill" not in r["options"], "a book record carries drill data")
    # drill.jsonl: the traces, in the canonical (runs.csv) order.
    with open(os.path.join(two, "drill.jsonl")) as f:
        traces = [json.loads(line) for line in f]
    order = [row["key"] for row in csv_rows(two) if row["task"] == "drill"]
    check([t["key"] for t in traces] == order, "drill.jsonl is not in the records' order")
    check(all(t == recs[t["key"]]["drill"] for t in traces), "drill.jsonl differs from the records")
    # One job, and two shards merged, give the same records.
    one = os.path.join(TMP, "one")
    go(one, "--jobs", "1")
    same_as_reference(one, two, recs, "mixed batch, --jobs 1 against --jobs 2")
    shards = [os.path.join(TMP, f"s{i}") for i in range(2)]
    for i, d in enumerate(shards):
        go(d, "--shard", f"{i}/2", "--jobs", "1")
    merged = os.path.join(TMP, "merged")
    merge(*shards, out=merged, expect=0)
    same_as_reference(merged, two, recs, "mixed batch, two shards merged")
    with open(os.path.join(merged, "drill.jsonl")) as f:
        check([json.loads(line) for line in f] == traces, "merged drill.jsonl differs")
    # --resume of a complete batch runs nothing new.
    p = go(two, "--resume")
    check(len(log_lines(two)) == len(recs), "--resume of a complete batch added runs")
    # Time matching is defined by the book's algorithms: refused, nothing written.
    bad = os.path.join(TMP, "tm")
    p = go(bad, "--protocol", "time_matched", expect=2)
    check("drill_01.yaml" in p.stderr and "time_matched" in p.stderr, p.stderr)
    check(not os.path.exists(bad), "a refused batch wrote its directory")
    print(f"ok: {len(book)} book and {len(drill)} drill runs; jobs, shards and resume agree")


def test_reference():
    check(REF, "reference: --ref DIR is required")
    shutil.rmtree(REF, ignore_errors=True)
    os.makedirs(os.path.dirname(os.path.abspath(REF)), exist_ok=True)
    run(REF, "--jobs", "2", "--quiet")
    check(len(records(REF)) == RUNS, f"reference: expected {RUNS} runs")
    print(f"ok: the uninterrupted run of {RUNS} runs in {REF}")


TESTS = {
    "reference": test_reference,
    "kill_resume": test_kill_resume,
    "interrupt_int": lambda: test_interrupt(signal.SIGINT),
    "interrupt_term": lambda: test_interrupt(signal.SIGTERM),
    "shards_merge": test_shards_merge,
    "jobs": test_jobs,
    "time_limit": test_time_limit,
    "usage": test_usage,
    "resume_guard": test_resume_guard,
    "lock": test_lock,
    "input_memory": test_input_memory,
    "sweep": test_sweep,
    "time_matched": test_time_matched,
    "single_runs": test_single_runs,
    "drill": test_drill,
}


def main():
    global BIN, TMP, REF
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--ref", help="directory of the uninterrupted run (made by `reference`)")
    ap.add_argument("test", choices=sorted(TESTS))
    args = ap.parse_args()
    BIN = os.path.abspath(args.bin)
    REF = os.path.abspath(args.ref) if args.ref else None
    TMP = tempfile.mkdtemp(prefix=f"pgb_cli_{args.test}_")
    try:
        TESTS[args.test]()
    finally:
        shutil.rmtree(TMP, ignore_errors=True)


if __name__ == "__main__":
    main()
