"""`pregrasp-bench geometry`: the world poses, maps, pushes and trajectories the pictures draw."""

import json
import os
import subprocess
import tempfile

from .. import ROOT
from ..records import InputError

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2


class ToolError(Exception):
    """The binary is missing or failed, or an output file cannot be written (exit 1)."""


def binary_path(arg=None):
    return arg or os.environ.get("PGB_BIN") or os.path.join(ROOT, "build", "pregrasp-bench")


def geometry(binary, scenes, *options, plain_lattice=False):
    """Runs `pregrasp-bench geometry SCENE... OPTIONS --out tmp`; returns one dict per scene."""
    scenes = [scenes] if isinstance(scenes, str) else list(scenes)
    for scene in scenes:
        if not os.path.isfile(scene):
            raise InputError(f"{scene}: no such scene file")
    if not (os.path.isfile(binary) and os.access(binary, os.X_OK)):
        raise ToolError(f"{binary}: no pregrasp-bench binary (build it, or give --bin / PGB_BIN)")
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "geometry.json")
        cmd = [binary, "geometry", *scenes, *map(str, options), "--out", out]
        if plain_lattice:
            cmd.append("--plain-lattice")
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode == EXIT_BAD_INPUT:
            raise InputError(res.stderr.strip() or f"{' '.join(cmd)}: exit 2")
        if not os.path.isfile(out):
            raise ToolError(f"{' '.join(cmd)}: exit {res.returncode}: {res.stderr.strip()}")
        with open(out, encoding="utf-8") as f:
            g = json.load(f)
    return g["scenes"] if len(scenes) > 1 else [g]
