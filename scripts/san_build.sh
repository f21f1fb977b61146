# Sourced by scripts/sanitize.sh and scripts/fuzz.sh: the one instrumented build both use.
# build-san/: clang, -O1 with line tables, AddressSanitizer + UndefinedBehaviorSanitizer on
# every object (PGB_FUZZ, which also adds libFuzzer's coverage hooks and the fuzz targets of
# tests/fuzz/), with the test suite; no benchmarks. Either script builds what it needs and
# reuses what the other built.
SAN_BUILD=build-san
san_configure() {
  cmake -S . -B "$SAN_BUILD" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DPGB_FUZZ=ON -DPGB_BUILD_TESTS=ON \
    -DPGB_BUILD_BENCHMARKS=OFF >/dev/null
}
