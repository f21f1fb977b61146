#!/usr/bin/env python3
"""Write the generated benchmark set of book scenes: --count scenes that pass `validate`, each
with 14 seeds, from candidates drawn one after another from --seed (scripts/pgb/generated_set.py
says what varies: the table's size and placement, the book's start, 0-6 household objects).

A candidate is kept when `pregrasp-bench validate` accepts it (exit 0: the goal reachable, the
insertion feasible, a graspable pose on the surface) and `pregrasp-bench seeds` writes its
seeds; otherwise it is dropped, and OUT/README.md lists it with the reason. Nothing about a run's
outcome is looked at. The same arguments write the same files, byte for byte:

    scripts/generated_set.py                     # scenes/generated/, 100 scenes, seed 2013
    build/pregrasp-bench run scenes/generated/*.yaml --out out/generated

(`run` finds each scene's seeds in seeds/<name>.yaml beside it.)
"""

import argparse
import glob
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pgb import generated_set  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))


def first_line(text):
    for line in text.splitlines():
        if line.strip():
            return line.strip()
    return ""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--count", type=int, default=100, help="scenes to keep (default 100)")
    ap.add_argument("--seed", type=int, default=2013, help="generator seed (default 2013)")
    ap.add_argument("--out", default=os.path.join(ROOT, "scenes", "generated"),
                    help="directory (default scenes/generated); its gen_*.yaml are replaced")
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "pregrasp-bench"),
                    help="the pregrasp-bench binary (default build/pregrasp-bench)")
    ap.add_argument("--max-candidates", type=int, default=0,
                    help="give up after this many candidates (default 3 x --count)")
    args = ap.parse_args()
    if args.count < 1:
        ap.error("--count: expected at least 1")
    if not os.path.exists(args.bench):
        ap.error("--bench: no binary at %s (build first: scripts/setup.sh)" % args.bench)
    limit = args.max_candidates or 3 * args.count
    out = args.out
    os.makedirs(os.path.join(out, "seeds"), exist_ok=True)
    for old in glob.glob(os.path.join(out, "gen_*.yaml")) + glob.glob(
            os.path.join(out, "seeds", "gen_*.yaml")):
        os.remove(old)
    kept, dropped = [], []
    for k, text, what in generated_set.candidates(out, args.seed):
        if len(kept) >= args.count or k > limit:
            break
        name = "gen_%03d" % k
        path = os.path.join(out, name + ".yaml")
        with open(path, "w") as f:
            f.write(text)
        v = subprocess.run([args.bench, "validate", path], capture_output=True, text=True)
        reason = None
        if v.returncode != 0:
            # An error on stderr (malformed, or a world that blocks the surface), else the
            # part of validate's line that says what is not possible.
            notes = [p.strip() for p in first_line(v.stdout).split(";") if "NOT" in p]
            reason = first_line(v.stderr) or (notes[0] if notes else first_line(v.stdout))
        else:
            s = subprocess.run([args.bench, "seeds", path, "--count", "14", "--out",
                                os.path.join(out, "seeds", name + ".yaml")],
                               capture_output=True, text=True)
            if s.returncode != 0:
                reason = "seeds: " + (first_line(s.stderr) or "exit %d" % s.returncode)
        if reason is None:
            kept.append((name, what))
            print(path, flush=True)
        else:
            os.remove(path)
            seeds = os.path.join(out, "seeds", name + ".yaml")
            if os.path.exists(seeds):
                os.remove(seeds)
            dropped.append((name, what, reason.replace(ROOT + os.sep, "")))
            print("dropped %s: %s" % (name, reason), file=sys.stderr, flush=True)
    write_readme(out, args, kept, dropped)
    if len(kept) < args.count:
        sys.exit("generated_set.py: only %d of %d scenes after %d candidates"
                 % (len(kept), args.count, limit))


def write_readme(out, args, kept, dropped):
    lines = [
        "# The generated book scenes",
        "",
        "Written by `scripts/generated_set.py --count %d --seed %d` (the defaults write this "
        "directory; what varies: `scripts/pgb/generated_set.py`). %d scenes kept of %d "
        "candidates; each has 14 seeds in `seeds/`. They are not part of the main job "
        "(`scenes/*.yaml`)." % (args.count, args.seed, len(kept), len(kept) + len(dropped)),
        "",
        "## Kept",
        "",
        "| scene | table and objects |",
        "|---|---|",
    ]
    lines += ["| %s | %s |" % (n, w) for n, w in kept]
    lines += ["", "## Dropped (on `validate` or `seeds`, never on a run)", ""]
    if dropped:
        lines += ["| candidate | table and objects | why |", "|---|---|---|"]
        lines += ["| %s | %s | %s |" % (n, w, r.replace("|", "\\|")) for n, w, r in dropped]
    else:
        lines.append("None.")
    with open(os.path.join(out, "README.md"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
