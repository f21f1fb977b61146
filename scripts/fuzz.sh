#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/, clang, ASan + UBSan) in build-san/ (shared with
# scripts/sanitize.sh: scripts/san_build.sh) and runs
# each for a bounded time: the scene loader on a seed corpus made of the bundled scenes, the
# bad-scene test files and the hard inputs of tests/scene/hard_inputs/; the JSON readers
# (summary.json, runs.jsonl) on the committed summaries and tests/fuzz/run_records.jsonl; the
# world files' own readers (MoveIt .scene text, octomap data, mesh files through assimp) on the
# bundled and test .scene files, two small octrees and two meshes.
#   scripts/fuzz.sh                  60 s each
#   scripts/fuzz.sh SECONDS          another time limit
#   scripts/fuzz.sh SECONDS TARGET   one target: scene_loader_fuzz, json_readers_fuzz or
#                                    world_readers_fuzz
# A finding (crash, sanitizer report, an exception other than InputError, an InputError
# without file:line:column, a hang) stops the run with a non-zero exit code and leaves the
# input in build-san/artifacts/; once fixed, add it to tests/scene/hard_inputs/ (a scene) or
# to the tests of the reader (tests/bench_lib/).
# With two or more cores (PGB_JOBS) the targets run at once, each for its full time.
# The growing corpora stay in build-san/corpus/ and build-san/corpus-json/ between runs.
set -euo pipefail
cd "$(dirname "$0")/.."
TIME="${1:-60}"
ONLY="${2:-}"
JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
source scripts/san_build.sh
BUILD="$SAN_BUILD"
san_configure
cmake --build "$BUILD" -j"$JOBS" --target ${ONLY:-scene_loader_fuzz json_readers_fuzz world_readers_fuzz}
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Leaks inside assimp (mesh files) are its own: tests/fuzz/lsan.supp.
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0}"

fuzz_json() {
  local seeds="$BUILD/seeds-json"
  rm -rf "$seeds"
  mkdir -p "$seeds" "$BUILD/corpus-json" "$BUILD/artifacts"
  for f in results/*/summary.json; do cp "$f" "$seeds/summary_$(basename "$(dirname "$f")").json"; done
  cp tests/fuzz/run_records.jsonl "$seeds/"
  "$BUILD/json_readers_fuzz" -max_total_time="$TIME" -timeout=25 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1 \
    "$BUILD/corpus-json" "$seeds"
}

fuzz_scene() {
  local seeds="$BUILD/seeds"
  rm -rf "$seeds"
  mkdir -p "$seeds" "$BUILD/corpus" "$BUILD/artifacts"
  cp tests/scene/bad/*.yaml "$seeds/"
  for f in scenes/*.yaml; do
    sed 's#urdf: robots/#urdf: ../../../scenes/robots/#' "$f" >"$seeds/scene_$(basename "$f")"
  done
  sed 's#urdf: tiny_arm.urdf#urdf: ../good/tiny_arm.urdf#' tests/scene/good/book.yaml \
    >"$seeds/good_book.yaml"
  if compgen -G "tests/scene/hard_inputs/*.yaml" >/dev/null; then
    cp tests/scene/hard_inputs/*.yaml "$seeds/"
  fi
  "$BUILD/scene_loader_fuzz" -max_total_time="$TIME" -timeout=25 -rss_limit_mb=2048 \
    -max_len=8192 -dict=tests/fuzz/scene.dict -artifact_prefix="$BUILD/artifacts/" \
    -print_final_stats=1 "$BUILD/corpus" "$seeds"
}

fuzz_world() {
  local seeds="$BUILD/seeds-world"
  rm -rf "$seeds"
  mkdir -p "$seeds" "$BUILD/corpus-world" "$BUILD/artifacts"
  local n=0
  for f in tests/scene/*/worlds/*.scene scenes/examples/worlds/*.scene; do
    [ -f "$f" ] || continue
    { printf '\000'; head -c 60000 "$f"; } >"$seeds/scene_$n"
    n=$((n + 1))
  done
  # An octree of one occupied leaf below the root: binary (2 bits a child), then full (a float
  # and a byte of child bits a node).
  printf '\001\002\000' >"$seeds/octomap_binary"
  printf '\002\000\000\000\000\001\000\000\200\077\000' >"$seeds/octomap_full"
  # Mesh files: the tests' STL, and a tetrahedron as OBJ (reader byte 3, then the format byte).
  for f in tests/scene/good/worlds/packages/*/meshes/*.stl; do
    { printf '\003\000'; cat "$f"; } >"$seeds/mesh_stl_$(basename "$f")"
  done
  printf '\003\001v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' \
    >"$seeds/mesh_obj"
  "$BUILD/world_readers_fuzz" -max_total_time="$TIME" -timeout=25 -rss_limit_mb=2048 \
    -max_len=65536 -artifact_prefix="$BUILD/artifacts/" -print_final_stats=1 \
    "$BUILD/corpus-world" "$seeds"
}

case "$ONLY" in
  json_readers_fuzz) fuzz_json ;;
  scene_loader_fuzz) fuzz_scene ;;
  world_readers_fuzz) fuzz_world ;;
  *)
    if ((JOBS < 2)); then
      fuzz_json
      fuzz_scene
      fuzz_world
    else
      # Each target's output in its own log, printed when both are done.
      fuzz_json >"$BUILD/fuzz-json.log" 2>&1 &
      json=$!
      fuzz_scene >"$BUILD/fuzz-scene.log" 2>&1 &
      scene=$!
      fuzz_world >"$BUILD/fuzz-world.log" 2>&1 &
      world=$!
      rc_json=0
      rc_scene=0
      rc_world=0
      wait "$json" || rc_json=$?
      wait "$scene" || rc_scene=$?
      wait "$world" || rc_world=$?
      echo "---- json_readers_fuzz (exit $rc_json)" >&2
      tail -n 40 "$BUILD/fuzz-json.log" >&2
      echo "---- scene_loader_fuzz (exit $rc_scene)" >&2
      tail -n 40 "$BUILD/fuzz-scene.log" >&2
      echo "---- world_readers_fuzz (exit $rc_world)" >&2
      tail -n 40 "$BUILD/fuzz-world.log" >&2
      ((rc_json == 0 && rc_scene == 0 && rc_world == 0))
    fi
    ;;
esac
