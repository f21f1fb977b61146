"""Loading and validation of pregrasp-bench run records.

A run directory written by ``pregrasp-bench run`` holds ``runs.jsonl`` (one JSON
object per run) and ``manifest.json``, and for drill scenes ``drill.jsonl``. This
module reads and checks them; groups.py groups the runs and stats.py computes the
statistics shared by ``analyze.py`` and ``plot.py``.

Bad input raises :class:`InputError`; the command-line scripts turn it into a
message on stderr and exit code 2 (:data:`EXIT_BAD_INPUT`).
"""

import json
import math
import os
import sys
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

SCHEMA_VERSION = 1
EXIT_OK = 0
EXIT_BAD_INPUT = 2

PROTOCOLS = ("single", "time_matched", "alpha_sweep", "equal_iterations")
STATUSES = ("ok", "collision", "joint_limits", "constraint", "goal", "unreachable",
            "push_arm", "torque", "numerical", "timeout", "error")
# Known algorithms in the order tables and figures list them; others follow by name.
ALGORITHM_ORDER = ("reconfiguration_chomp", "pregrasp_chomp", "startset_chomp", "best_of",
                   "pregrasp_rrtconnect", "startset_rrtconnect", "pregrasp_rrtstar")
ALGORITHM_LABELS = {
    "reconfiguration_chomp": "Reconfiguration CHOMP",
    "pregrasp_chomp": "Pre-Grasp CHOMP",
    "startset_chomp": "Start-Set CHOMP",
    "best_of": "best of Pre-Grasp/Start-Set",
    "pregrasp_rrtconnect": "Pre-Grasp RRT-Connect (OMPL)",
    "startset_rrtconnect": "Start-Set RRT-Connect (OMPL)",
    "pregrasp_rrtstar": "Pre-Grasp RRT* (OMPL)",
}
REFERENCE_ALGORITHM = "reconfiguration_chomp"
DEFAULT_BASELINE = "startset_chomp"
H1_PROTOCOL = "time_matched"

Case = Tuple[str, int]  # (scene, seed)


class InputError(Exception):
    """A malformed or unusable input; the scripts exit with EXIT_BAD_INPUT."""


@dataclass(frozen=True)
class Run:
    """One validated record of runs.jsonl (only the fields the analysis uses)."""
    line: int
    key: str
    scene: str
    task: str
    seed: int
    algorithm: str
    protocol: str
    alpha: float
    success: bool
    status: str
    message: str
    cost_total: Optional[float]
    cost_transport: Optional[float]
    cost_reconfiguration: Optional[float]
    iterations: Optional[int]
    time_s: float
    restarts: Optional[int]
    optimize_s: Optional[float]
    cost_map_s: Optional[float]
    validate_s: Optional[float]

    @property
    def case(self) -> Case:
        return (self.scene, self.seed)


def warn(message: str) -> None:
    print(f"warning: {message}", file=sys.stderr)


# --------------------------------------------------------------------------- loading

def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_number(v) -> bool:
    return (isinstance(v, (int, float)) and not isinstance(v, bool)
            and math.isfinite(float(v)))


def _optional_number(obj: dict, name: str, where: str) -> Optional[float]:
    if name not in obj or obj[name] is None:
        return None
    v = obj[name]
    if not _is_number(v):
        raise InputError(f"{where}: '{name}' must be a finite number or null, got {v!r}")
    return float(v)


def _require(obj: dict, name: str, where: str):
    if name not in obj:
        raise InputError(f"{where}: missing field '{name}'")
    return obj[name]


def parse_record(obj, where: str, line: int) -> Run:
    """Validates one decoded record; ``where`` prefixes error messages."""
    if not isinstance(obj, dict):
        raise InputError(f"{where}: a record must be a JSON object, got {type(obj).__name__}")
    schema = _require(obj, "schema", where)
    if schema != SCHEMA_VERSION:
        raise InputError(f"{where}: unsupported schema {schema!r} (this script reads {SCHEMA_VERSION})")
    strings = {}
    for name in ("key", "scene", "task", "algorithm", "protocol", "status"):
        v = _require(obj, name, where)
        if not isinstance(v, str) or not v:
            raise InputError(f"{where}: '{name}' must be a non-empty string, got {v!r}")
        strings[name] = v
    if strings["protocol"] not in PROTOCOLS:
        raise InputError(f"{where}: unknown protocol {strings['protocol']!r} "
                         f"(expected one of {', '.join(PROTOCOLS)})")
    if strings["status"] not in STATUSES:
        raise InputError(f"{where}: unknown status {strings['status']!r} "
                         f"(expected one of {', '.join(STATUSES)})")
    seed = _require(obj, "seed", where)
    if not _is_int(seed):
        raise InputError(f"{where}: 'seed' must be an integer, got {seed!r}")
    alpha = _require(obj, "alpha", where)
    if not _is_number(alpha) or not 0.0 <= float(alpha) <= 1.0:
        raise InputError(f"{where}: 'alpha' must be a number in [0, 1], got {alpha!r}")
    success = _require(obj, "success", where)
    if not isinstance(success, bool):
        raise InputError(f"{where}: 'success' must be true or false, got {success!r}")
    cost = obj.get("cost")
    if cost is None:
        cost = {}
    if not isinstance(cost, dict):
        raise InputError(f"{where}: 'cost' must be an object or null, got {cost!r}")
    total = _optional_number(cost, "total", where + ": cost")
    if success and total is None:
        raise InputError(f"{where}: 'success' is true but 'cost.total' is missing or null")
    time_s = _require(obj, "time_s", where)
    if not _is_number(time_s) or time_s < 0:
        raise InputError(f"{where}: 'time_s' must be a non-negative number, got {time_s!r}")
    iterations = obj.get("iterations")
    if iterations is not None and not _is_int(iterations):
        raise InputError(f"{where}: 'iterations' must be an integer, got {iterations!r}")
    restarts = obj.get("restarts")
    if restarts is not None and (not _is_int(restarts) or restarts < 0):
        raise InputError(f"{where}: 'restarts' must be a non-negative integer, got {restarts!r}")
    timing = obj.get("time")
    if timing is None:
        timing = {}
    if not isinstance(timing, dict):
        raise InputError(f"{where}: 'time' must be an object, got {timing!r}")
    message = obj.get("message", "")
    if message is None:
        message = ""
    return Run(
        line=line, key=strings["key"], scene=strings["scene"], task=strings["task"], seed=seed,
        algorithm=strings["algorithm"], protocol=strings["protocol"], alpha=float(alpha),
        success=success, status=strings["status"], message=str(message),
        cost_total=total,
        cost_transport=_optional_number(cost, "transport", where + ": cost"),
        cost_reconfiguration=_optional_number(cost, "reconfiguration", where + ": cost"),
        iterations=iterations, time_s=float(time_s), restarts=restarts,
        optimize_s=_optional_number(timing, "optimize_s", where + ": time"),
        cost_map_s=_optional_number(timing, "cost_map_s", where + ": time"),
        validate_s=_optional_number(timing, "validate_s", where + ": time"),
    )


def runs_path(run_dir: str) -> str:
    """runs.jsonl of a run directory (a path to the file itself is accepted too)."""
    if os.path.isfile(run_dir):
        return run_dir
    return os.path.join(run_dir, "runs.jsonl")


def load_runs(run_dir: str, warn_fn=warn) -> List[Run]:
    """Reads and validates runs.jsonl.

    Blank lines are ignored. A last line that is not valid JSON (a record torn by
    an interrupted write) is skipped with a warning; invalid JSON anywhere else, or
    a record that fails validation, raises InputError naming ``file:line``.
    Records with a repeated key: the last one is kept, with a warning.
    """
    path = runs_path(run_dir)
    try:
        with open(path, "r", encoding="utf-8") as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror or e}") from e
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text: {e}") from e
    numbered = [(i + 1, text) for i, text in enumerate(lines) if text.strip()]
    by_key: Dict[str, Run] = {}
    for index, (lineno, text) in enumerate(numbered):
        where = f"{path}:{lineno}"
        try:
            obj = json.loads(text)
        except json.JSONDecodeError as e:
            if index == len(numbered) - 1:
                warn_fn(f"{where}: skipping a torn last line (invalid JSON: {e.msg})")
                continue
            raise InputError(f"{where}: invalid JSON: {e.msg} (column {e.colno})") from e
        run = parse_record(obj, where, lineno)
        if run.key in by_key:
            warn_fn(f"{where}: key {run.key} repeats line {by_key[run.key].line}; keeping this one")
            del by_key[run.key]
        by_key[run.key] = run
    if not by_key:
        raise InputError(f"{path}: no run records")
    return sorted(by_key.values(), key=lambda r: r.line)


# The fields every drill trace (drill.jsonl) has; readers may ask for more.
DRILL_TRACE_FIELDS = ("key", "scene", "seed", "beta_f", "beta_d", "start", "grasp", "success")


def load_drill_traces(run_dir: str, fields: Sequence[str] = DRILL_TRACE_FIELDS,
                      hint: str = "a run directory of `pregrasp-bench run` with drill scenes") -> List[dict]:
    """The drill traces of a run directory (drill.jsonl), in file order.

    Blank lines are ignored; a repeated key keeps the last trace in the first one's
    place. Invalid JSON or a missing field raises InputError naming ``file:line``
    (and the field); so does a missing file (with ``hint``) or one without traces.
    """
    path = os.path.join(run_dir, "drill.jsonl")
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file ({hint})")
    traces: Dict[str, dict] = {}
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror or e}") from e
    except UnicodeDecodeError as e:
        raise InputError(f"{path}: not UTF-8 text: {e}") from e
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            t = json.loads(line)
        except json.JSONDecodeError as e:
            raise InputError(f"{path}:{n}: invalid JSON ({e})") from None
        if not isinstance(t, dict):
            raise InputError(f"{path}:{n}: expected a JSON object")
        for k in fields:
            if k not in t:
                raise InputError(f"{path}:{n}: {k}: missing field")
        traces[t["key"]] = t
    if not traces:
        raise InputError(f"{path}: no traces")
    return list(traces.values())


def load_manifest(run_dir: str, warn_fn=warn) -> Optional[dict]:
    """manifest.json of a run directory, or None when absent or unreadable (warning)."""
    if os.path.isfile(run_dir):
        run_dir = os.path.dirname(run_dir) or "."
    path = os.path.join(run_dir, "manifest.json")
    if not os.path.exists(path):
        return None
    try:
        with open(path, "r", encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        warn_fn(f"{path}: ignoring an unreadable manifest: {e}")
        return None
    if not isinstance(data, dict):
        warn_fn(f"{path}: ignoring a manifest that is not a JSON object")
        return None
    return data


MANIFEST_FIELDS = ("tool", "tool_version", "version", "git_sha", "git", "config_hash",
                   "config", "host", "date", "seed", "master_seed", "schema")


def manifest_fields(manifest: Optional[dict]) -> List[Tuple[str, str]]:
    """A few identifying fields of the manifest (top level or its 'context' block)."""
    if not manifest:
        return []
    sources = [manifest]
    if isinstance(manifest.get("context"), dict):
        sources.append(manifest["context"])
    out = []
    for name in MANIFEST_FIELDS:
        for src in sources:
            if name in src:
                v = src[name]
                if isinstance(v, (dict, list)):
                    text = json.dumps(v, sort_keys=True)
                    if len(text) > 80:
                        text = text[:77] + "..."
                else:
                    text = str(v)
                out.append((name, text))
                break
    return out
