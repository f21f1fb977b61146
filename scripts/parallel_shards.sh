#!/usr/bin/env bash
# A batch in shards with GNU parallel, then merged: on one machine, or on several sharing
# the source directory (PGB_PARALLEL_ARGS="--sshloginfile nodes --workdir $PWD").
#
#   scripts/parallel_shards.sh [SHARDS [OUT]] [-- RUN ARGS...]
#   scripts/parallel_shards.sh 4 out/book -- --config configs/book.yaml --protocol single
#
# Runs `pregrasp-bench run scenes/book_*.yaml RUN_ARGS --shard I/SHARDS --out OUT/shard-I --resume`
# for I = 0 .. SHARDS-1 (at most PGB_PARALLEL_JOBS at once, default 2, each with
# --jobs PGB_JOBS_PER_SHARD, default 1), then `pregrasp-bench merge OUT/shard-* --out
# OUT/merged`. Re-running it after a failure or an interruption continues every shard
# (--resume); remove OUT/merged first. Without GNU parallel, xargs -P runs the shards (local
# only). Settings: PGB_SCENES (default scenes/book_*.yaml), PGB_BIN (default build/pregrasp-bench).
set -euo pipefail
cd "$(dirname "$0")/.."

SHARDS=4
OUT=out/shards
if [[ $# -gt 0 && "$1" != "--" ]]; then SHARDS="$1"; shift; fi
if [[ $# -gt 0 && "$1" != "--" ]]; then OUT="$1"; shift; fi
if [[ $# -gt 0 && "$1" == "--" ]]; then shift; fi
BIN="${PGB_BIN:-build/pregrasp-bench}"
read -r -a SCENES <<<"$(echo ${PGB_SCENES:-scenes/book_*.yaml})"
PAR="${PGB_PARALLEL_JOBS:-2}"
PER="${PGB_JOBS_PER_SHARD:-1}"
mkdir -p "$OUT"

if command -v parallel >/dev/null; then
  # shellcheck disable=SC2086
  seq 0 $((SHARDS - 1)) | parallel -q --jobs "$PAR" --halt soon,fail=1 --line-buffer \
    ${PGB_PARALLEL_ARGS:-} \
    "$BIN" run "${SCENES[@]}" "$@" --shard "{}/$SHARDS" --out "$OUT/shard-{}" --resume \
    --jobs "$PER" --quiet
else
  seq 0 $((SHARDS - 1)) | xargs -P "$PAR" -I{} \
    "$BIN" run "${SCENES[@]}" "$@" --shard "{}/$SHARDS" --out "$OUT/shard-{}" --resume \
    --jobs "$PER" --quiet
fi

dirs=()
for ((i = 0; i < SHARDS; i++)); do dirs+=("$OUT/shard-$i"); done
"$BIN" merge "${dirs[@]}" --out "$OUT/merged"
