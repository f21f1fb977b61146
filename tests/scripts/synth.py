"""Synthetic run directories in the runs.jsonl schema, for the script tests."""

import hashlib
import json
import os

import numpy as np

ALGORITHMS = ("reconfiguration_chomp", "pregrasp_chomp", "startset_chomp", "best_of")
FAILURES = ("collision", "unreachable", "push_arm", "joint_limits")


def run_key(*parts) -> str:
    return hashlib.sha1("/".join(map(str, parts)).encode()).hexdigest()[:16]


def record(scene, seed, algorithm, protocol, alpha, success, total, time_s, *, task="book",
           status=None, transport=None, reconfiguration=None, restarts=None, cost_map_s=None,
           iterations=100):
    rec = {
        "schema": 1,
        "key": run_key(task, scene, seed, algorithm, protocol, alpha),
        "scene": scene, "task": task, "seed": seed, "algorithm": algorithm,
        "protocol": protocol, "alpha": alpha, "success": success,
        "status": status or ("ok" if success else "collision"),
        "message": "" if success else "synthetic failure",
        "cost": {"total": total if success else None,
                 "transport": transport if success else None,
                 "reconfiguration": reconfiguration if success else None},
        "grasp_pose": {"x": 0.5, "y": -0.3, "theta": 0.1},
        "trajectory": [[0.0] * 7, [0.1] * 7],
        "push_path": [[0.2, 0.0, 0.0], [0.5, -0.3, 0.1]],
        "iterations": iterations,
        "time_s": time_s,
    }
    if restarts is not None:
        rec["restarts"] = restarts
    if cost_map_s is not None:
        rec["time"] = {"optimize_s": time_s - cost_map_s - 0.01, "cost_map_s": cost_map_s,
                       "validate_s": 0.01}
    return rec


def generate(rng_seed=1, scenes=9, seeds=14, protocols=("time_matched", "single", "alpha_sweep"),
             alphas=(0.0, 0.25, 0.5, 0.75, 1.0), success_p=None, task="book"):
    """A list of records with the paper's shape: Reconfiguration CHOMP succeeds more
    often, costs less and is slower (it builds a cost map)."""
    rng = np.random.default_rng(rng_seed)
    success_p = success_p or {"reconfiguration_chomp": 0.8, "pregrasp_chomp": 0.55,
                              "startset_chomp": 0.5, "best_of": 0.65}
    cost_scale = {"reconfiguration_chomp": 0.88, "pregrasp_chomp": 1.05, "startset_chomp": 1.0,
                  "best_of": 0.95}
    base_time = {"reconfiguration_chomp": 3.9, "pregrasp_chomp": 3.3, "startset_chomp": 3.1,
                 "best_of": 6.4}
    out = []
    for protocol in protocols:
        palphas = alphas if protocol == "alpha_sweep" else (0.5,)
        for alpha in palphas:
            for s in range(1, scenes + 1):
                scene = f"{task}_{s:02d}"
                for seed in range(seeds):
                    base = 10.0 + rng.uniform(0, 5)
                    budget = None
                    for alg in ALGORITHMS:
                        ok = bool(rng.random() < success_p[alg])
                        trans = base * cost_scale[alg] * (1.0 + 0.02 * rng.standard_normal()) * (1 - 0.3 * alpha)
                        reconf = 2.0 * (0.5 + alpha) * cost_scale[alg] * (1.0 + 0.05 * rng.standard_normal())
                        total = alpha * reconf + (1 - alpha) * trans
                        t = base_time[alg] * (1.0 + 0.05 * rng.standard_normal())
                        cm = 0.6 * (1 + 0.05 * rng.standard_normal()) if alg == "reconfiguration_chomp" else None
                        if alg == "reconfiguration_chomp":
                            budget = t
                        restarts = None
                        if protocol == "time_matched":
                            restarts = 0 if alg == "reconfiguration_chomp" else int(budget // t)
                        status = None if ok else FAILURES[int(rng.integers(len(FAILURES)))]
                        out.append(record(scene, seed, alg, protocol, alpha, ok, total, t, task=task,
                                          status=status, transport=trans, reconfiguration=reconf,
                                          restarts=restarts, cost_map_s=cm))
    return out


def write_dir(path, records, manifest=True, torn_tail=None, raw_lines=None):
    """Writes path/runs.jsonl (and manifest.json); torn_tail appends a partial line;
    raw_lines = {index: text} replaces the given record lines by raw text."""
    os.makedirs(path, exist_ok=True)
    lines = [json.dumps(r) for r in records]
    for i, text in (raw_lines or {}).items():
        lines[i] = text
    with open(os.path.join(path, "runs.jsonl"), "w") as f:
        for line in lines:
            f.write(line + "\n")
        if torn_tail is not None:
            f.write(torn_tail)
    if manifest:
        with open(os.path.join(path, "manifest.json"), "w") as f:
            json.dump({"tool": "pregrasp-bench", "tool_version": "0.1.0", "git_sha": "abc1234",
                       "config_hash": "deadbeef", "schema": 1, "config": {"scenes": "book_*"}}, f)
    return path
