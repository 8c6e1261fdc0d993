#!/usr/bin/env bash
# Fuzzes every kind of file and datagram activa reads from a user or the network (fuzz/*.cpp):
# builds the libFuzzer targets with clang, ASan and UBSan (in $ACTIVA_FUZZ_BUILD, default
# build-fuzz/; tools/test.sh uses its build-asan/, configured the same) and runs each for SECONDS
# (default 60) from its seed folders and its regression inputs. A crash, a hang
# (-timeout) or a memory blow-up (-rss_limit_mb) stops that target and leaves the input in
# BUILD/findings/TARGET/; copy it to fuzz/regressions/TARGET/ to keep it as a test (every
# build replays those with ctest). Prints executions per target; exits non-zero on a finding.
#   tools/fuzz.sh [SECONDS] [TARGET...]
# ACTIVA_FUZZ_SEED=N makes the search repeat itself (the same inputs in the same order; how far
# it gets in SECONDS still depends on the machine); unset, every run searches anew.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
jobs=$(nproc)
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ is missing (apt-get install clang libclang-rt-14-dev; tools/install-deps.sh does it)" >&2
  exit 1
fi
source tools/sanitizer_flags.sh
build=${ACTIVA_FUZZ_BUILD:-build-fuzz}
cmake -S . -B "$build" "${asan_fuzz_flags[@]}" >/dev/null
cmake --build "$build" -j"$jobs" --target activa_fuzzers
targets=("$@")
if ((${#targets[@]} == 0)); then
  read -r -a targets < "$build"/fuzz/targets.txt
fi
# One target: its run, then its line of results in $build/fuzz_TARGET.result.
fuzz_one() {
  local t=$1 corpus=$build/corpus/$1 findings=$build/findings/$1 log=$build/fuzz_$1.log result seeds runs cov
  mkdir -p "$corpus" "$findings"
  read -r -a seeds < "$build/fuzz/seeds_$t.txt"
  # New inputs go to the first folder (the build's corpus); the seeds are only read.
  if "$build"/fuzz/fuzz_"$t" "$corpus" "${seeds[@]}" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$findings/" ${ACTIVA_FUZZ_SEED:+-seed=$ACTIVA_FUZZ_SEED} \
       >"$log" 2>&1; then
    result=ok
  else
    result="FINDING (see $log and $findings/)"
  fi
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo '?')
  printf 'fuzz %-16s %8s executions in %s s, coverage %s: %s\n' "$t" "$runs" "$secs" "$cov" "$result" \
    >"$build/fuzz_$t.result"
}
# One target per core at a time: each is single-threaded, and CI's time is bounded.
for t in "${targets[@]}"; do
  rm -f "$build/fuzz_$t.result"
  fuzz_one "$t" &
  while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done
done
wait
status=0
for t in "${targets[@]}"; do
  if [ -s "$build/fuzz_$t.result" ]; then
    cat "$build/fuzz_$t.result"
    grep -q ': ok$' "$build/fuzz_$t.result" || status=1
  else
    echo "fuzz $t: no result (the run did not finish)"
    status=1
  fi
done
exit $status
