#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test twice: a normal Release build (build/)
# and an AddressSanitizer + UBSan build (build-asan/); then the tests of what crosses threads
# (the Manager's server hands commands and snapshots to the control loop; the file watcher
# stages reloads) a third time under ThreadSanitizer (build-tsan/, only the targets they need);
# the Manager's web pages in chromium against build/; and the fuzz targets (built in
# build-asan/) for 20 s each. Exits non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
jobs=$(nproc)
# ctest starts the longest tests first when it knows their costs from an earlier run, so that no
# minute-long game is left alone on one core at the end. A fresh clone starts from the costs
# recorded in tools/ctest-costs/ (names no longer there are ignored; later runs keep their own).
seed_costs() {
  mkdir -p "$1/Testing/Temporary"
  [ -s "$1/Testing/Temporary/CTestCostData.txt" ] || cp "tools/ctest-costs/$2.txt" "$1/Testing/Temporary/CTestCostData.txt"
}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
seed_costs build release
ctest --test-dir build --output-on-failure -j"$jobs"
# The Manager's pages in Debian's chromium against build/activa (skipped, saying why, only where
# no browser could be installed); screenshots in build/web-test-results/.
bash tools/web-test.sh
# The sanitizer builds (tools/sanitizer_flags.sh): ASan + UBSan with clang, which holds the
# fuzz targets too; ThreadSanitizer with gcc.
source tools/sanitizer_flags.sh
cmake -S . -B build-asan "${asan_fuzz_flags[@]}"
cmake --build build-asan -j"$jobs"
seed_costs build-asan asan
# All but the acceptance run (twenty whole seeded games, 30 s in Release and about ten times that
# under ASan): it measures how well the player plays, and every path it takes is run by the
# shorter closed-loop tests here too. Likewise the four-shard merge (ScoreMerge: sixteen short
# games, 150 s under ASan), whose records' reading ScoreLines tests here.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^(Acceptance|ScoreMerge)\.'

cmake -S . -B build-tsan "${sanitizer_flags[@]}" -DACTIVA_TSAN=ON
cmake --build build-tsan -j"$jobs" --target activa_manager_tests activa_behavior_tests activa_runner_tests
seed_costs build-tsan tsan
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp
# Through ctest, by the binaries' area labels, so both cores run them.
ctest --test-dir build-tsan --output-on-failure -j"$jobs" -L '^manager$' --no-tests=error
ctest --test-dir build-tsan --output-on-failure -j"$jobs" -L '^behavior$' -R Reload --no-tests=error
ctest --test-dir build-tsan --output-on-failure -j"$jobs" -L '^runner$' -R '^Host\.' --no-tests=error  # the file watcher's thread
# Every kind of file, datagram and request from a user or the network, fuzzed for a short
# bounded time (libFuzzer, in build-asan/), from a fixed seed so that CI repeats itself: a
# regression shows here. tools/fuzz.sh with a longer time is the real search.
ACTIVA_FUZZ_BUILD=build-asan ACTIVA_FUZZ_SEED=${ACTIVA_FUZZ_SEED:-1} bash tools/fuzz.sh "${ACTIVA_FUZZ_SECONDS:-20}"
