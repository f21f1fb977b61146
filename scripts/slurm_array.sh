#!/usr/bin/env bash
# A batch as a Slurm job array: one shard per array task, then a merge job that starts once
# every task has succeeded. Run from the source directory (build/ built, the scenes there):
#
#   PGB_SHARDS=8 PGB_OUT=out/book scripts/slurm_array.sh submit
#
# submits `sbatch --array=0-7 scripts/slurm_array.sh shard` and a merge job depending on it
# (afterok). Array task I runs
#   pregrasp-bench run $PGB_SCENES $PGB_RUN_ARGS --shard I/8 --out $PGB_OUT/shard-I --resume
#       --jobs $SLURM_CPUS_PER_TASK --quiet
# (--resume: a requeued or re-submitted task continues its shard), and the merge job
#   pregrasp-bench merge $PGB_OUT/shard-0 ... $PGB_OUT/shard-7 --out $PGB_OUT/merged
# which exits 1 when a shard or run is missing. Shard indices count from 0, as Slurm's
# array task ids do here.
#
# Settings (environment, passed on to the jobs):
#   PGB_SHARDS    number of shards / array tasks (default 8)
#   PGB_OUT       directory of the shard directories and of merged/ (default out/slurm)
#   PGB_SCENES    scene files (default scenes/book_*.yaml)
#   PGB_RUN_ARGS  more arguments of `run`, e.g. "--config configs/book.yaml --protocol single"
#   PGB_BIN       the binary (default build/pregrasp-bench)
#   PGB_SBATCH_ARGS  more arguments of both sbatch calls, e.g. "--partition=short --account=x"
#
#SBATCH --job-name=pgb-shard
#SBATCH --cpus-per-task=4
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=pgb-%x-%A_%a.out
set -euo pipefail
SCRIPT="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"
# Batch jobs run a copy of this script from Slurm's spool directory: work where it was submitted.
cd "${SLURM_SUBMIT_DIR:-$(dirname "$0")/..}"

SHARDS="${PGB_SHARDS:-8}"
OUT="${PGB_OUT:-out/slurm}"
SCENES="${PGB_SCENES:-scenes/book_*.yaml}"
RUN_ARGS="${PGB_RUN_ARGS:-}"
BIN="${PGB_BIN:-build/pregrasp-bench}"
export PGB_SHARDS="$SHARDS" PGB_OUT="$OUT" PGB_SCENES="$SCENES" PGB_RUN_ARGS="$RUN_ARGS" PGB_BIN="$BIN"

case "${1:-}" in
  submit)
    # shellcheck disable=SC2086
    array=$(sbatch --parsable --export=ALL --array="0-$((SHARDS - 1))" ${PGB_SBATCH_ARGS:-} \
      "$SCRIPT" shard)
    # shellcheck disable=SC2086
    sbatch --export=ALL --dependency="afterok:${array%%;*}" --job-name=pgb-merge \
      --cpus-per-task=1 --output=pgb-merge-%j.out ${PGB_SBATCH_ARGS:-} "$SCRIPT" merge
    echo "submitted: array job ${array%%;*} ($SHARDS shards) and its merge into $OUT/merged"
    ;;
  shard)
    i="${SLURM_ARRAY_TASK_ID:?shard: not in a Slurm array task (SLURM_ARRAY_TASK_ID unset)}"
    mkdir -p "$OUT"
    # shellcheck disable=SC2086
    exec "$BIN" run $SCENES $RUN_ARGS --shard "$i/$SHARDS" --out "$OUT/shard-$i" --resume \
      --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet
    ;;
  merge)
    dirs=()
    for ((i = 0; i < SHARDS; i++)); do dirs+=("$OUT/shard-$i"); done
    exec "$BIN" merge "${dirs[@]}" --out "$OUT/merged"
    ;;
  *)
    echo "usage: $0 submit | shard | merge (see the comment at the top)" >&2
    exit 2
    ;;
esac
