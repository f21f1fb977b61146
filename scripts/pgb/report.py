"""report.py's work: one Markdown page of a run directory with its manifest, run counts, tables
and figures, made by running analyze.py, plot.py and plot_drill.py and drawing the pictures of
render.py; what cannot be made is a note on the page."""

import csv
import io
import json
import os
import subprocess
import sys
import tempfile
from collections import Counter, OrderedDict
from contextlib import redirect_stderr, redirect_stdout

from . import SCRIPTS_DIR
from .records import InputError
from .render.costmap import fig_costmap
from .render.draw import ALGORITHM_ORDER
from .render.geometry import ToolError, binary_path, geometry
from .render.run import render_run
from .render.runs import manifest_plain_lattice, scene_file
from .render.scene import fig_scene

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
RUN_FILES = ("runs.jsonl", "runs.csv", "summary.json", "drill.jsonl")
MANIFEST_KEYS = ("tool", "tool_version", "git_sha", "command_line", "config_hash", "host", "cpu", "date",
                 "master_seed", "jobs", "shard", "complete", "experiment")

CAPTIONS = [
    ("fig6_", "Fig. 6 (H1): success rate with Wilson 95 % intervals, cost on the common successes, planning time."),
    ("fig8_", "Fig. 8 (H2): total cost against α, mean and 95 % CI."),
    ("failures_", "Failure modes: per algorithm the failed cases (the best run of each) by status."),
    ("forest_", "H1 by scene: each scene's success difference Reconfiguration − Start-Set CHOMP with a "
                "95 % bootstrap interval over its cases, and the pooled scene-clustered estimate."),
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
    """Runs a script of scripts/ with this interpreter; returns (exit code, stdout + stderr)."""
    env = dict(os.environ, MPLBACKEND="Agg")
    res = subprocess.run([sys.executable, os.path.join(SCRIPTS_DIR, name), *map(str, args)],
                         capture_output=True, text=True, env=env)
    return res.returncode, (res.stdout + res.stderr).strip()


def run_step(name, notes, *args):
    """run_script, with a note naming the script and its last line of output when it fails."""
    rc, out = run_script(name, *args)
    if rc != 0:
        notes.append(f"{name} failed (exit {rc}): {out.splitlines()[-1] if out else ''}")
    return rc, out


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


def make_tables(d, figs, has, rows, protocols, dpi, notes):
    """analyze.py and plot.py when d holds runs.jsonl, plot_drill.py when it holds drill.jsonl;
    what they skip or why they are not run is a note."""
    if has["runs.jsonl"]:
        # H1 (the paper comparison, Fig. 6) from time_matched runs, else from the first protocol there is.
        h1 = "time_matched" if "time_matched" in protocols else (protocols[0] if protocols else "time_matched")
        run_step("analyze.py", notes, d, "--out", os.path.join(d, "tables"), "--h1-protocol", h1)
        rc, out = run_step("plot.py", notes, d, "--out", figs, "--h1-protocol", h1, "--dpi", dpi)
        if rc == 0:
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
        run_step("plot_drill.py", notes, d, "--out", drill_out)


def committed_scene_pictures(binary, d, figs, rows, scenes_dir, dpi):
    """Scenes of a committed directory without records (runs.csv only): the scenes and, for book
    scenes, the cost maps."""
    names = list(OrderedDict((str(r["scene"]), None) for r in rows))
    scene_files = [scene_file(n, scenes_dir, d) for n in names]
    scene_files = [f for f in scene_files if f]
    book = [f for f, n in zip(scene_files, names) if n.startswith("book")]
    plain = manifest_plain_lattice(d)
    if book:
        geos = geometry(binary, book, "--map", plain_lattice=plain)
        fig_scene(geos, os.path.join(figs, "scenes.png"), dpi)
        fig_costmap(geos, os.path.join(figs, "cost_maps.png"), dpi)
    elif scene_files:
        fig_scene(geometry(binary, scene_files), os.path.join(figs, "scenes.png"), dpi)


def make_pictures(bin_arg, d, figs, has, rows, scenes_dir, max_scenes, dpi, notes):
    """render.py's pictures of d (their output kept off the console); what cannot be drawn is a
    note."""
    binary = binary_path(bin_arg)
    if not os.path.isfile(binary):
        notes.append(f"no pictures of scenes and runs: {binary} not found (build it, or give --bin)")
        return
    buf_out, buf_err = io.StringIO(), io.StringIO()
    try:
        with redirect_stdout(buf_out), redirect_stderr(buf_err):
            files, rnotes = render_run(binary, d, figs, dpi, scenes_dir, max_scenes)
        notes += rnotes
        if has["runs.csv"] and not has["runs.jsonl"]:
            committed_scene_pictures(binary, d, figs, rows, scenes_dir, dpi)
    except (InputError, ToolError) as e:
        notes.append(f"render.py: {e}")


def manifest_lines(man, notes):
    """The manifest table (an interrupted run or a shard is a note)."""
    L = ["| manifest | value |", "|---|---|"]
    for k in MANIFEST_KEYS:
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
    return L


def runs_lines(rows, source, protocols, notes):
    """The runs section: counts, protocols and the statuses per algorithm."""
    L = ["## Runs", ""]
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
    return L


def tables_lines(d, figs):
    """The tables section: tables/summary.md and drill_sweep.md, demoted under the page's headings."""
    L = ["## Tables", ""]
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
    return L


def figures_lines(d, page_dir):
    """The figures section: every PNG of d and d/figures with its caption."""
    L = ["## Figures", ""]
    found = figures_in(d, page_dir)
    if not found:
        L += ["No figures.", ""]
    for f in found:
        b = os.path.basename(f)
        L += [f"### {b}", "", f"![{b}]({f})", ""]
        c = caption(b)
        if c:
            L += [c, ""]
    return L


def page_lines(d, page_dir, figs, rows, source, protocols, notes):
    """The whole page: title, manifest, runs, notes, tables and figures."""
    man, man_note = read_manifest(d)
    title = os.path.basename(os.path.normpath(d))
    L = [f"# Report: `{title}`", ""]
    L.append(f"Run directory `{d}`; made by `scripts/report.py`.")
    L.append("")
    if man:
        L += manifest_lines(man, notes)
    else:
        notes.append(man_note)
    L += runs_lines(rows, source, protocols, notes)
    if notes:
        L.append("## Notes")
        L.append("")
        L += [f"* {n}" for n in notes if n]
        L.append("")
    return L + tables_lines(d, figs) + figures_lines(d, page_dir)


def make_report(d, out=None, bin_arg=None, scenes_dir=None, no_render=False, max_scenes=3, dpi=100.0):
    """Makes what run directory d supports and writes the page (default d/report.md); prints the
    page's path and the notes. Returns the exit code."""
    if not os.path.isdir(d):
        print(f"error: {d}: no such run directory", file=sys.stderr)
        return EXIT_BAD_INPUT
    has = {f: os.path.isfile(os.path.join(d, f)) for f in RUN_FILES}
    if not any(has.values()):
        print(f"error: {d}: not a run directory (none of runs.jsonl, runs.csv, summary.json, drill.jsonl)",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    page = os.path.abspath(out or os.path.join(d, "report.md"))
    figs = os.path.join(d, "figures")
    notes = []
    rows, source = run_rows(d)
    if rows is None:
        notes.append(source)
        rows = []
    protocols = sorted({str(r["protocol"]) for r in rows if r.get("protocol")})
    make_tables(d, figs, has, rows, protocols, dpi, notes)
    if not no_render:
        make_pictures(bin_arg, d, figs, has, rows, scenes_dir, max_scenes, dpi, notes)
    L = page_lines(d, os.path.dirname(page), figs, rows, source, protocols, notes)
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
