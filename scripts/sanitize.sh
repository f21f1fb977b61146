#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer and UndefinedBehaviorSanitizer (clang, -O1 with
# line tables, in build-san/, which scripts/fuzz.sh shares: scripts/san_build.sh) and runs it
# with CTest. Any report fails the test that triggers it. Reports from third-party code only are suppressed by the files
# in scripts/sanitizers/ (each entry says why); project code is never suppressed.
#   scripts/sanitize.sh                     every test but the slow ones below
#   PGB_SANITIZE_ALL=1 scripts/sanitize.sh  every test
# Left out by default (each takes 25-140 s under the sanitizers against 0.3-3 s in Release,
# and runs code the other tests run too: CHOMP and the runner on the HERB book scene):
# Transport.StartSetChompOnTheBookSeedsStaysOnTheSurface, Runner.* and Jobs.* (the batch
# runner on book scenes, each building the arm's reach map), DrillRun.* (drill runs),
# Baselines.* and */EveryRrtConnect.* (the OMPL baselines on a book scene), cli_*
# (whole batches through the binary; they run in Release in scripts/test.sh),
# Seeds.SampledStartsHoldTheObjectOnTheSurfaceAndRoundTrip and
# BadSeedsTable.CommittedSeedFilesLoad (nine scene contexts), and
# PushArm.ReachMapDoesNotDependOnTheThreadCount and PushArm.ReachMapHasABitForEachOf64Headings
# (the reach map built twice, and once at 64 headings: 9 s and 4 s in Release, more
# than 7 min under clang's sanitizers; the other PushArm tests run the same code on fewer cells),
# BookDescent.* (every bundled book case, twice) and SurfaceFeasibility.* (the arm-feasible
# push to every cell of book scenes' surfaces, with the reach map),
# ComputedSurface.EqualsTheEdgeStretchesFoundByBruteForceIk and
# ComputedSurface.AReachableSurfaceRunsThroughTheBoxAGraspableOneDoesNot (some 400 IK problems
# of 24 restarts each, the second twice; the reachable surface's checks run under the
# sanitizers in CollisionCheckerTest.AttachedContacts*), ReachableSurface.* (a book scene's
# surface feasibility and pushes, three times) and
# GeometryJson.AReachableSurfaceWritesWhereTheBoxOccupiesIt (that scene's reachable surface), and IncludedWorlds.SeedFilesFitTheScenes (the example scenes' contexts, each
# computing its constraint surface by IK: 2 min under the sanitizers),
# GeometryJson.TheMapIsZeroAtTheStartAndNoMoreThanTheCheapestGraspablePush,
# GeometryJson.APushIsAChainFromTheStartToTheTargetWhoseLengthsAddUp and
# Geometry.SeveralScenesAreWrittenInTheirOrder (a book scene's lattice and surface, or two scene
# contexts: about 2 min each; the geometry JSON's other tests run under the sanitizers), and
# ArmPushPlanner.* (book_04's reach map, surface and every graspable cell's followed push, twice:
# 17 s in Release), and Cli.WorldsThatBlockTheTaskExitWithCode1NamingWhatBlocks (the binary
# computing three scenes' surfaces: 3 s in Release, 3 min under the sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
JOBS="${PGB_JOBS:-$(nproc 2>/dev/null || echo 2)}"
SUPP="$PWD/scripts/sanitizers"
source scripts/san_build.sh
BUILD="$SAN_BUILD"
san_configure
cmake --build "$BUILD" -j"$JOBS"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:detect_invalid_pointer_pairs=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$SUPP/ubsan.supp"
export LSAN_OPTIONS="suppressions=$SUPP/lsan.supp:print_suppressions=0"
# The tests run by binary, each binary in PGB_SANITIZE_SHARDS gtest shards (default 1), JOBS
# processes at a time: one process per test (as CTest runs them) would build a scene's context,
# distance fields and reach map again for every test, which under the sanitizers is most of
# the time. So would every shard: with 2 shards, test_tasks and test_export each built the book
# context twice (about 40 and 57 s each time). The slow tests above are left out by gtest's
# negative filter.
SLOW='IncludedWorlds.SeedFilesFitTheScenes:ComputedSurface.EqualsTheEdgeStretchesFoundByBruteForceIk:ComputedSurface.TheGapSearchKeepsEverySampleAndLeavesOnlyGapsTheWorldMakes:ComputedSurface.AReachableSurfaceRunsThroughTheBoxAGraspableOneDoesNot:ReachableSurface.*:GeometryJson.AReachableSurfaceWritesWhereTheBoxOccupiesIt:Transport.StartSetChompOnTheBookSeedsStaysOnTheSurface:PushArm.ReachMapDoesNotDependOnTheThreadCount:PushArm.ReachMapHasABitForEachOf64Headings:Runner.*:Jobs.*:DrillRun.*:Baselines.*:*EveryRrtConnect.*:Seeds.SampledStartsHoldTheObjectOnTheSurfaceAndRoundTrip:BadSeedsTable.CommittedSeedFilesLoad:BookDescent.*:SurfaceFeasibility.*:GeometryJson.TheMapIsZeroAtTheStartAndNoMoreThanTheCheapestGraspablePush:GeometryJson.APushIsAChainFromTheStartToTheTargetWhoseLengthsAddUp:Geometry.SeveralScenesAreWrittenInTheirOrder:ArmPushPlanner.*:Cli.WorldsThatBlockTheTaskExitWithCode1NamingWhatBlocks'
FILTER="-$SLOW"
if [[ "${PGB_SANITIZE_ALL:-0}" == "1" ]]; then FILTER='*'; fi
SHARDS="${PGB_SANITIZE_SHARDS:-1}"
LOGS="$BUILD/sanitize-logs"
rm -rf "$LOGS"
mkdir -p "$LOGS"
export FILTER SHARDS LOGS
run_shard() {
  local bin="$1" index="$2" log
  log="$LOGS/$(basename "$bin").$index.log"
  local t0=$SECONDS rc=0
  GTEST_TOTAL_SHARDS="$SHARDS" GTEST_SHARD_INDEX="$index" timeout 1800 "$bin" \
    --gtest_filter="$FILTER" --gtest_brief=1 >"$log" 2>&1 || rc=$?
  echo "$rc" >"$log.rc"
  echo "sanitize: $(basename "$bin") shard $index/$SHARDS: exit $rc, $((SECONDS - t0)) s" >&2
}
export -f run_shard
# The longest under the sanitizers (1-2 min each) first, so that no core idles at the end.
FIRST="test_tasks test_chomp test_export"
for bin in $(printf "$BUILD/tests/%s\n" $FIRST) "$BUILD"/tests/test_*; do
  [[ -f "$bin" && -x "$bin" ]] || continue
  for ((i = 0; i < SHARDS; ++i)); do echo "$bin $i"; done
done | awk '!seen[$0]++' | xargs -P "$JOBS" -L 1 bash -c 'run_shard "$@"' _
passed=0
failed=0
status=0
for log in "$LOGS"/*.log; do
  p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) tests\{0,1\}\..*/\1/p' "$log" | tail -1)
  f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) tests\{0,1\}, listed below:.*/\1/p' "$log" | tail -1)
  passed=$((passed + ${p:-0}))
  failed=$((failed + ${f:-0}))
  if [[ "$(cat "$log.rc")" != "0" ]]; then
    status=1
    echo "---- $log (exit $(cat "$log.rc"))" >&2
    tail -n 60 "$log" >&2
  fi
done
echo "sanitize: $passed passed, $failed failed"
exit "$status"
