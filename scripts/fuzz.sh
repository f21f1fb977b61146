#!/usr/bin/env bash
# Builds the libFuzzer target of the scene loader (tests/fuzz/, clang, ASan + UBSan) in
# build-fuzz/ and runs it for a bounded time on a seed corpus made of the bundled scenes,
# the bad-scene test files and the hard inputs of tests/scene/hard_inputs/.
#   scripts/fuzz.sh            60 s
#   scripts/fuzz.sh SECONDS    another time limit
# A finding (crash, sanitizer report, an exception other than InputError, an InputError
# without file:line:column, a hang) stops the run with a non-zero exit code and leaves the
# input in build-fuzz/artifacts/; once fixed, add it to tests/scene/hard_inputs/.
# The growing corpus stays in build-fuzz/corpus/ between runs.
set -euo pipefail
cd "$(dirname "$0")/.."
TIME="${1:-60}"
JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
BUILD=build-fuzz

cmake -S . -B "$BUILD" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DPGB_FUZZ=ON -DPGB_BUILD_TESTS=OFF \
  -DPGB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$BUILD" -j"$JOBS" --target scene_loader_fuzz

# Seeds. The fuzz target resolves relative URDF paths against tests/scene/bad/, where
# the bad-scene files work as they are; the other scenes get their URDF paths rewritten.
SEEDS="$BUILD/seeds"
rm -rf "$SEEDS"
mkdir -p "$SEEDS" "$BUILD/corpus" "$BUILD/artifacts"
cp tests/scene/bad/*.yaml "$SEEDS/"
for f in scenes/*.yaml; do
  sed 's#urdf: robots/#urdf: ../../../scenes/robots/#' "$f" >"$SEEDS/scene_$(basename "$f")"
done
sed 's#urdf: tiny_arm.urdf#urdf: ../good/tiny_arm.urdf#' tests/scene/good/book.yaml >"$SEEDS/good_book.yaml"
if compgen -G "tests/scene/hard_inputs/*.yaml" >/dev/null; then
  cp tests/scene/hard_inputs/*.yaml "$SEEDS/"
fi

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
"$BUILD/scene_loader_fuzz" -max_total_time="$TIME" -timeout=25 -rss_limit_mb=2048 \
  -max_len=8192 -dict=tests/fuzz/scene.dict -artifact_prefix="$BUILD/artifacts/" \
  -print_final_stats=1 "$BUILD/corpus" "$SEEDS"
