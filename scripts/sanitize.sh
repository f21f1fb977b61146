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
# ComputedSurface.EqualsTheEdgeStretchesFoundByBruteForceIk (some 400 IK problems of 24
# restarts each) and IncludedWorlds.SeedFilesFitTheScenes (the example scenes' contexts, each
# computing its constraint surface by IK: 2 min under the sanitizers),
# GeometryJson.TheMapIsZeroAtTheStartAndNoMoreThanTheCheapestGraspablePush,
# GeometryJson.APushIsAChainFromTheStartToTheTargetWhoseLengthsAddUp and
# Geometry.SeveralScenesAreWrittenInTheirOrder (a book scene's lattice and surface, or two scene
# contexts: about 2 min each; the geometry JSON's other tests run under the sanitizers), and
# ArmPushPlanner.* (book_04's reach map, surface and every graspable cell's followed push, twice:
# 17 s in Release).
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
EXCLUDE=()
SLOW='^(IncludedWorlds\.SeedFilesFitTheScenes|ComputedSurface\.EqualsTheEdgeStretchesFoundByBruteForceIk|Transport\.StartSetChompOnTheBookSeedsStaysOnTheSurface|PushArm\.ReachMapDoesNotDependOnTheThreadCount|PushArm\.ReachMapHasABitForEachOf64Headings|Runner\..*|Jobs\..*|DrillRun\..*|Baselines\..*|.*EveryRrtConnect\..*|cli_.*|Seeds\.SampledStartsHoldTheObjectOnTheSurfaceAndRoundTrip|BadSeedsTable\.CommittedSeedFilesLoad|BookDescent\..*|SurfaceFeasibility\..*|GeometryJson\.TheMapIsZeroAtTheStartAndNoMoreThanTheCheapestGraspablePush|GeometryJson\.APushIsAChainFromTheStartToTheTargetWhoseLengthsAddUp|Geometry\.SeveralScenesAreWrittenInTheirOrder|ArmPushPlanner\..*)$'
if [[ "${PGB_SANITIZE_ALL:-0}" != "1" ]]; then EXCLUDE=(-E "$SLOW"); fi
(cd "$BUILD" && ctest --output-on-failure -j"$JOBS" "${EXCLUDE[@]}")
