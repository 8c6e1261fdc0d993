#!/usr/bin/env bash
# The acceptance run split over PROCS processes on this machine, as a cluster's array job would
# split it over nodes (docs/evaluation-at-scale.md): shard K of PROCS writes out/score/shard-K.jsonl
# (and its output to shard-K.txt), then the merge prints the summary of the whole range.
#   tools/score-parallel.sh PROCS [activa score options: --starts N --first-seed S --limit L ...]
set -euo pipefail
cd "$(dirname "$0")/.."
procs=${1:?usage: tools/score-parallel.sh PROCS [activa score options]}
shift
out=${ACTIVA_SCORE_OUT:-out/score}
mkdir -p "$out"
rm -f "$out"/shard-*.jsonl
pids=()
for ((k = 1; k <= procs; ++k)); do
  build/activa score "$@" --shard "$k/$procs" --jsonl "$out/shard-$k.jsonl" >"$out/shard-$k.txt" 2>&1 &
  pids+=($!)
done
status=0
for p in "${pids[@]}"; do wait "$p" || status=1; done
if ((status)); then
  echo "score-parallel: a shard failed; see $out/shard-*.txt" >&2
  exit 1
fi
build/activa score --merge "$out"/shard-*.jsonl
