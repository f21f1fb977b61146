#!/usr/bin/env python3
"""One Markdown page of a run directory: its manifest, run counts, tables and figures.

    python3 scripts/report.py DIR [--out FILE.md] [--bin build/pregrasp-bench] [--scenes-dir scenes]
                                  [--no-render] [--max-scenes 3] [--dpi 100]

Makes what the run directory supports and links it from DIR/report.md (or --out): the tables of
analyze.py (DIR/tables) and Fig. 6 / Fig. 8 of plot.py (DIR/figures) when DIR holds runs.jsonl;
the drill sweep tables and Fig. 9 of plot_drill.py when it holds drill.jsonl; the pictures of
render.py (scenes, cost maps, push paths, grasp poses, arm motion; DIR/figures); and tables and
figures already in the directory (a committed result without runs.jsonl). What cannot be made
(no runs.jsonl, no successful run, no scene file, no binary) gets a note in the page instead.
Works for any run directory: `run` (every protocol, book and drill scenes), `merge`, a shard,
an interrupted run, a directory whose runs all failed. See scripts/README.md.

Exit codes: 0 a page was written (notes included), 1 it could not be written, 2 bad usage
(DIR is not a directory, or holds none of runs.jsonl, runs.csv, summary.json, drill.jsonl).
"""

import argparse
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter, OrderedDict
from contextlib import redirect_stdout, redirect_stderr

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from pgb.records import InputError  # noqa: E402
from pgb.render.costmap import fig_costmap  # noqa: E402
from pgb.render.draw import ALGORITHM_ORDER  # noqa: E402
from pgb.render.geometry import ToolError, binary_path, geometry  # noqa: E402
from pgb.render.run import render_run  # noqa: E402
from pgb.render.runs import manifest_plain_lattice, scene_file  # noqa: E402
from pgb.render.scene import fig_scene  # noqa: E402

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2

CAPTIONS = [
    ("fig6_", "Fig. 6 (H1): success rate with Wilson 95 % intervals, cost on the common successes, planning time."),
    ("fig8_", "Fig. 8 (H2): total cost against α, mean and 95 % CI."),
    ("fig9_", "Fig. 9: the drill's start o_s (green), the optimiser's steps and o_τ per weighting."),
    ("drill_sweep", "The drill sweep on the scenes: o_s and o_τ of every weighting, seen from above."),
    ("scenes", "The scenes from above (Fig. 4): table, obstacles, the robot's fixed parts, the object's start "
               "(green), the goal (purple) and the constraint surface (red, dashed)."),
    ("cost_maps", "The start-cost map u_R* (least over headings, m of pushing); grey: not reachable by pushing; "
                  "black: obstacle cells; star: o*."),
    ("push_", "Push path (Fig. 5): the book every 4 cm coloured by the pushed side, the contact as a thick "
              "line, the hand's box at the start of every segment, the push arm's hand positions (x)."),
    ("grasps_", "Grasp poses o_τ each algorithm chose for one case (Fig. 7) on the cost map, with their push "
                "paths; dotted: a failed run."),
    ("arm_", "The transport: the arm's links and the carried object at a few waypoints (light to dark), from "
             "above and from the side."),
]


def caption(name):
    for prefix, text in CAPTIONS:
        if name.startswith(prefix):
            return text
    return ""


def run_script(name, *args):
    """Runs a sibling script with this interpreter; returns (exit code, stdout + stderr)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    res = subprocess.run([sys.executable, os.path.join(HERE, name), *map(str, args)],
                         capture_output=True, text=True, env=env)
    return res.returncode, (res.stdout + res.stderr).strip()


def read_manifest(d):
    path = os.path.join(d, "manifest.json")
    if not os.path.isfile(path):
        return None, "no manifest.json"
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f), None
    except (OSError, ValueError) as e:
        return None, f"manifest.json unreadable ({e})"


def short(v, n=100):
    s = v if isinstance(v, str) else json.dumps(v, sort_keys=True)
    return s if len(s) <= n else s[: n - 3] + "..."


def run_rows(d):
    """Scalar fields of every run: runs.jsonl when present (torn last line skipped), else runs.csv."""
    path = os.path.join(d, "runs.jsonl")
    if os.path.isfile(path):
        rows = OrderedDict()
        with open(path, encoding="utf-8") as f:
            lines = [s for s in f.read().split("\n") if s.strip()]
        for i, s in enumerate(lines):
            try:
                r = json.loads(s)
            except ValueError:
                if i == len(lines) - 1:
                    continue
                return None, f"runs.jsonl: line {i + 1} is not valid JSON"
            rows[r.get("key", i)] = {k: r.get(k) for k in ("scene", "seed", "algorithm", "protocol", "alpha",
                                                            "success", "status")}
        return list(rows.values()), "runs.jsonl"
    path = os.path.join(d, "runs.csv")
    if os.path.isfile(path):
        with open(path, encoding="utf-8", newline="") as f:
            rows = [dict(r, success=(r.get("success") == "true")) for r in csv.DictReader(f)]
        return rows, "runs.csv"
    return [], None


def status_table(rows):
    algs = list(OrderedDict((str(r["algorithm"]), None) for r in rows))
    order = {a: i for i, a in enumerate(ALGORITHM_ORDER)}
    algs.sort(key=lambda a: (order.get(a, 99), a))
    statuses = sorted({str(r["status"]) for r in rows}, key=lambda s: (s != "ok", s))
    out = ["| algorithm | runs | successes | " + " | ".join(statuses) + " |",
           "|---|---|---|" + "---|" * len(statuses)]
    for a in algs:
        rs = [r for r in rows if str(r["algorithm"]) == a]
        c = Counter(str(r["status"]) for r in rs)
        ok = sum(1 for r in rs if r["success"] in (True, "true"))
        out.append(f"| {a} | {len(rs)} | {ok} | " + " | ".join(str(c.get(s, 0)) for s in statuses) + " |")
    return "\n".join(out)


def demote(md, levels=1):
    """Markdown with its headings one level deeper, the first H1 dropped, and a manifest table
    (the page has its own) left out."""
    out, dropped, in_manifest = [], False, False
    for line in md.splitlines():
        if line.startswith("# ") and not dropped:
            dropped = True
            continue
        if line.startswith("| manifest |"):
            in_manifest = True
        if in_manifest:
            in_manifest = line.startswith("|")
            if in_manifest:
                continue
        if line.startswith("#"):
            line = "#" * levels + line
        out.append(line)
    return "\n".join(out).strip()


def figures_in(d, rel_to):
    found = []
    for sub in ("", "figures"):
        p = os.path.join(d, sub)
        if os.path.isdir(p):
            for name in sorted(os.listdir(p)):
                if name.endswith(".png"):
                    found.append(os.path.relpath(os.path.join(p, name), rel_to))
    order = [c[0] for c in CAPTIONS]

    def key(f):
        b = os.path.basename(f)
        return (next((i for i, o in enumerate(order) if b.startswith(o)), len(order)), b)

    return sorted(OrderedDict((f, None) for f in found), key=key)


def write_atomic(path, text):
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".report-", suffix=".md", dir=d)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir", metavar="DIR", help="run directory")
    ap.add_argument("--out", help="the page (default DIR/report.md); figures go to DIR/figures")
    ap.add_argument("--bin", help="pregrasp-bench binary (default $PGB_BIN, else build/pregrasp-bench)")
    ap.add_argument("--scenes-dir", help="where SCENE.yaml files are (default: the manifest's, then scenes/)")
    ap.add_argument("--no-render", action="store_true", help="no render.py pictures (they need the binary)")
    ap.add_argument("--max-scenes", type=int, default=3, help="scenes with push, grasp and arm pictures")
    ap.add_argument("--dpi", type=float, default=100.0)
    a = ap.parse_args(argv)
    d = a.dir
    if not os.path.isdir(d):
        print(f"error: {d}: no such run directory", file=sys.stderr)
        return EXIT_BAD_INPUT
    has = {f: os.path.isfile(os.path.join(d, f)) for f in ("runs.jsonl", "runs.csv", "summary.json", "drill.jsonl")}
    if not any(has.values()):
        print(f"error: {d}: not a run directory (none of runs.jsonl, runs.csv, summary.json, drill.jsonl)",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    page = os.path.abspath(a.out or os.path.join(d, "report.md"))
    page_dir = os.path.dirname(page)
    figs = os.path.join(d, "figures")
    notes = []

    # --- tables and the statistics figures
    rows, source = run_rows(d)
    if rows is None:
        notes.append(source)
        rows = []
    protocols = sorted({str(r["protocol"]) for r in rows if r.get("protocol")})
    if has["runs.jsonl"]:
        # H1 (the paper comparison, Fig. 6) from time_matched runs, else from the first protocol there is.
        h1 = "time_matched" if "time_matched" in protocols else (protocols[0] if protocols else "time_matched")
        rc, out = run_script("analyze.py", d, "--out", os.path.join(d, "tables"), "--h1-protocol", h1)
        if rc != 0:
            notes.append(f"analyze.py failed (exit {rc}): {out.splitlines()[-1] if out else ''}")
        rc, out = run_script("plot.py", d, "--out", figs, "--h1-protocol", h1, "--dpi", a.dpi)
        if rc != 0:
            notes.append(f"plot.py failed (exit {rc}): {out.splitlines()[-1] if out else ''}")
        else:
            notes += [line for line in out.splitlines() if line.startswith("skipping")]
    elif has["drill.jsonl"]:
        notes.append("no runs.jsonl: the drill's tables and figures come from drill.jsonl; the arm pictures, "
                     "which need the records' trajectories, are left out")
    elif has["runs.csv"] or has["summary.json"]:
        notes.append("no runs.jsonl: the tables and Fig. 6 / Fig. 8 are the ones committed with the directory "
                     "(if any), and the pictures that need run records (push paths, grasp poses, arm motion) "
                     "are left out")
    if has["drill.jsonl"]:
        drill_out = d if any(n.startswith("fig9_") for n in os.listdir(d)) else figs
        rc, out = run_script("plot_drill.py", d, "--out", drill_out)
        if rc != 0:
            notes.append(f"plot_drill.py failed (exit {rc}): {out.splitlines()[-1] if out else ''}")

    # --- pictures
    if not a.no_render:
        binary = binary_path(a.bin)
        if not os.path.isfile(binary):
            notes.append(f"no pictures of scenes and runs: {binary} not found (build it, or give --bin)")
        else:
            buf_out, buf_err = io.StringIO(), io.StringIO()
            try:
                with redirect_stdout(buf_out), redirect_stderr(buf_err):
                    files, rnotes = render_run(binary, d, figs, a.dpi, a.scenes_dir, a.max_scenes)
                notes += rnotes
                if has["runs.csv"] and not has["runs.jsonl"]:
                    # Scenes of a committed directory without records: the scenes and cost maps.
                    names = list(OrderedDict((str(r["scene"]), None) for r in rows))
                    scene_files = [scene_file(n, a.scenes_dir, d) for n in names]
                    scene_files = [f for f in scene_files if f]
                    book = [f for f, n in zip(scene_files, names) if n.startswith("book")]
                    plain = manifest_plain_lattice(d)
                    if book:
                        geos = geometry(binary, book, "--map", plain_lattice=plain)
                        fig_scene(geos, os.path.join(figs, "scenes.png"), a.dpi)
                        fig_costmap(geos, os.path.join(figs, "cost_maps.png"), a.dpi)
                    elif scene_files:
                        fig_scene(geometry(binary, scene_files), os.path.join(figs, "scenes.png"),
                                         a.dpi)
            except (InputError, ToolError) as e:
                notes.append(f"render.py: {e}")

    # --- the page
    man, man_note = read_manifest(d)
    title = os.path.basename(os.path.normpath(d))
    L = [f"# Report: `{title}`", ""]
    L.append(f"Run directory `{d}`; made by `scripts/report.py`.")
    L.append("")
    if man:
        L += ["| manifest | value |", "|---|---|"]
        for k in ("tool", "tool_version", "git_sha", "command_line", "config_hash", "host", "cpu", "date",
                  "master_seed", "jobs", "shard", "complete", "experiment"):
            if k in man:
                L.append(f"| {k} | `{short(man[k])}` |")
        if "merged_from" in man:
            L.append(f"| merged_from | {len(man['merged_from'])} directories |")
        L.append("")
        if man.get("complete") is False:
            notes.append("the run was interrupted (`complete: false`): the tables cover the runs that finished")
        sh = man.get("shard") or {}
        if isinstance(sh, dict) and sh.get("count", 1) > 1:
            notes.append(f"a shard ({sh.get('index')}/{sh.get('count')}): only its cases are here")
    else:
        notes.append(man_note)
    L.append("## Runs")
    L.append("")
    if rows:
        ok = sum(1 for r in rows if r["success"] in (True, "true"))
        L.append(f"{len(rows)} runs (from `{source}`), {ok} successful; protocols: "
                 f"{', '.join(protocols) or 'n/a'}. Statuses per algorithm:")
        L.append("")
        L.append(status_table(rows))
        if ok == 0:
            notes.append("no run succeeded: cost tables and cost figures have nothing to show")
    else:
        L.append("No run records.")
    L.append("")
    if notes:
        L.append("## Notes")
        L.append("")
        L += [f"* {n}" for n in notes if n]
        L.append("")
    L.append("## Tables")
    L.append("")
    summary = os.path.join(d, "tables", "summary.md")
    tables_found = False
    if os.path.isfile(summary):
        with open(summary, encoding="utf-8") as f:
            L.append(demote(f.read(), 1))
        L.append("")
        tables_found = True
    for p in (os.path.join(d, "drill_sweep.md"), os.path.join(figs, "drill_sweep.md")):
        if os.path.isfile(p):
            with open(p, encoding="utf-8") as f:
                L += ["### Drill sweep", "", demote(f.read(), 2), ""]
            tables_found = True
            break
    if not tables_found:
        L += ["No tables (analyze.py needs runs.jsonl; plot_drill.py needs drill.jsonl).", ""]
    L.append("## Figures")
    L.append("")
    found = figures_in(d, page_dir)
    if not found:
        L += ["No figures.", ""]
    for f in found:
        b = os.path.basename(f)
        L += [f"### {b}", "", f"![{b}]({f})", ""]
        c = caption(b)
        if c:
            L += [c, ""]
    try:
        write_atomic(page, "\n".join(L).rstrip() + "\n")
    except OSError as e:
        print(f"error: {page}: cannot write ({e})", file=sys.stderr)
        return EXIT_FAILED
    print(page)
    for n in notes:
        if n:
            print(f"note: {n}")
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
