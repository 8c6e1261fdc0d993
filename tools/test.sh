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
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
# The Manager's pages in Debian's chromium against build/activa (skipped, saying why, only where
# no browser could be installed); screenshots in build/web-test-results/.
bash tools/web-test.sh
# The sanitizer builds (tools/sanitizer_flags.sh): ASan + UBSan with clang, which holds the
# fuzz targets too; ThreadSanitizer with gcc.
source tools/sanitizer_flags.sh
cmake -S . -B build-asan "${asan_fuzz_flags[@]}"
cmake --build build-asan -j"$jobs"
# All but the acceptance run (twenty whole seeded games, 30 s in Release and about ten times that
# under ASan): it measures how well the player plays, and every path it takes is run by the
# shorter closed-loop tests here too.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^Acceptance\.'

cmake -S . -B build-tsan "${sanitizer_flags[@]}" -DACTIVA_TSAN=ON
cmake --build build-tsan -j"$jobs" --target activa_manager_tests activa_behavior_tests activa_runner_tests
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tools/tsan.supp
build-tsan/tests/activa_manager_tests
build-tsan/tests/activa_behavior_tests --gtest_filter='*Reload*'
build-tsan/tests/activa_runner_tests --gtest_filter='Host.*'  # the file watcher's thread
# Every kind of file, datagram and request from a user or the network, fuzzed for a short
# bounded time (libFuzzer, in build-asan/), from a fixed seed so that CI repeats itself: a
# regression shows here. tools/fuzz.sh with a longer time is the real search.
ACTIVA_FUZZ_BUILD=build-asan ACTIVA_FUZZ_SEED=${ACTIVA_FUZZ_SEED:-1} bash tools/fuzz.sh "${ACTIVA_FUZZ_SECONDS:-20}"
