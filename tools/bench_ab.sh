#!/bin/bash
# Compares ubot binaries on one machine whose speed drifts (a VM): runs
# `ubot bench` (ours only) for each binary in turn, ROUNDS times, and prints
# each binary's median and best robot-steps/s over the rounds. Interleaving
# spreads the drift over every binary alike.
# usage: tools/bench_ab.sh ROUNDS ROBOT BINARY... [-- extra ubot bench options]
# (e.g. -- --batch 64 --threads 2)
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 ROUNDS ROBOT BINARY... [-- ubot bench options]" >&2
  exit 2
fi
rounds=$1 robot=$2
shift 2
bins=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do bins+=("$1"); shift; done
[ $# -gt 0 ] && shift
extra=("$@")
# Batch 20 on 1 thread unless the extra options say otherwise.
batch=(--batch 20) threads=(--threads 1)
for a in "${extra[@]}"; do
  [ "$a" = "--batch" ] && batch=()
  [ "$a" = "--threads" ] && threads=()
done
for _ in $(seq "$rounds"); do
  for b in "${bins[@]}"; do
    rate=$("$b" bench --robot "$robot" --controller two-joint-wave "${batch[@]}" "${threads[@]}" --seconds 10 \
      --repetitions 3 "${extra[@]}" | awk '$1 == "ours" && $2 ~ /^[0-9]+$/ {print $2}')
    echo "$b $rate"
  done
done | sort -k1,1 -k2,2n | awk '
  { rates[$1] = rates[$1] " " $2; n[$1]++ }
  END {
    for (b in rates) {
      k = split(substr(rates[b], 2), r, " ")
      printf "%s: median %d, best %d robot-steps/s over %d rounds\n", b, r[int((k + 1) / 2)], r[k], k
    }
  }'
