"""The run records the pictures show: runs.jsonl read leniently, a run picked by key, seed or
algorithm, a scene's file, and how the run's lattice was made."""

import json
import os
import sys
from collections import OrderedDict

from .. import ROOT
from ..records import InputError
from .draw import ALGORITHM_ORDER


def read_records(run_dir):
    """Records of DIR/runs.jsonl (a torn last line is skipped; a repeated key keeps the last)."""
    path = run_dir if run_dir.endswith(".jsonl") else os.path.join(run_dir, "runs.jsonl")
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file (the run directory must hold runs.jsonl)")
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    recs = OrderedDict()
    numbered = [(i + 1, s) for i, s in enumerate(lines) if s.strip()]
    for k, (n, s) in enumerate(numbered):
        try:
            r = json.loads(s)
        except json.JSONDecodeError as e:
            if k == len(numbered) - 1:
                print(f"warning: {path}:{n}: skipping a torn last line", file=sys.stderr)
                continue
            raise InputError(f"{path}:{n}: invalid JSON ({e})") from None
        for field in ("key", "scene", "seed", "algorithm", "status"):
            if field not in r:
                raise InputError(f"{path}:{n}: {field}: missing field")
        recs[r["key"]] = r
    return list(recs.values())


def find_record(records, run_dir, key=None, seed=None, algorithm=None, scene=None, need_trajectory=False):
    if key is not None:
        for r in records:
            if r["key"] == key:
                return r
        raise InputError(f"{run_dir}: no run with key {key}")
    cands = [r for r in records if (scene is None or r["scene"] == scene) and (seed is None or r["seed"] == seed)
             and (algorithm is None or r["algorithm"] == algorithm)
             and (not need_trajectory or r.get("trajectory"))]
    if not cands:
        what = ", ".join(f"{k} {v}" for k, v in (("scene", scene), ("seed", seed), ("algorithm", algorithm))
                         if v is not None)
        raise InputError(f"{run_dir}: no run with {what or 'a trajectory'}"
                         + (" and a trajectory" if need_trajectory and what else ""))
    # Prefer successes, then the canonical algorithm order.
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}
    cands.sort(key=lambda r: (not r.get("success", False), order.get(r["algorithm"], 99), r["seed"]))
    return cands[0]


def scene_file(name, scenes_dir=None, run_dir=None):
    """The YAML file of a scene name: SCENES_DIR/<name>.yaml, or one named in the run's manifest."""
    cands = []
    if scenes_dir:
        cands.append(os.path.join(scenes_dir, name + ".yaml"))
    if run_dir:
        m = os.path.join(run_dir, "manifest.json")
        if os.path.isfile(m):
            try:
                with open(m, encoding="utf-8") as f:
                    man = json.load(f)
                files = list(man.get("argv", [])) + list((man.get("config") or {}).get("scenes", []))
                for a in files:
                    if isinstance(a, str) and os.path.basename(a) == name + ".yaml":
                        cands += [a, os.path.join(ROOT, a)]
            except (OSError, ValueError):
                pass
    cands.append(os.path.join(ROOT, "scenes", name + ".yaml"))
    for c in cands:
        if os.path.isfile(c):
            return c
    return None


def manifest_plain_lattice(run_dir):
    """True when the run's configuration did not restrict the lattice to the arms' reach."""
    m = os.path.join(run_dir, "manifest.json")
    try:
        with open(m, encoding="utf-8") as f:
            cfg = json.load(f).get("config") or {}
        return cfg.get("arm_aware_push") is False
    except (OSError, ValueError, AttributeError):
        return False


def pick_record(rs):
    """The run a scene's push and arm pictures show: a success with a push path and a trajectory,
    Reconfiguration CHOMP first; else any run with a trajectory; else None."""
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}

    def rank(r):
        return (not r.get("success", False), not (r.get("push_path") and len(r["push_path"]) > 1),
                order.get(r["algorithm"].split("/")[0], 99), r["seed"], r["algorithm"])

    cands = [r for r in rs if r.get("trajectory")]
    return sorted(cands, key=rank)[0] if cands else None
