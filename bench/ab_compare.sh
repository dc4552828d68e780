#!/usr/bin/env bash
# Before/after comparison of two builds of a Google Benchmark program on a machine whose speed
# drifts (a shared virtual machine has faster and slower phases, ±10-30 %): runs A and B
# alternately ROUNDS times, each for --benchmark_min_time=0.3 s, and prints per benchmark the
# lowest and the mean of their times (ns). Only figures taken side by side like this compare.
# Usage: bench/ab_compare.sh BENCH_A BENCH_B [FILTER] [ROUNDS]
#   e.g. cp build/bench/uvms_bench /tmp/before; (change, rebuild);
#        bench/ab_compare.sh /tmp/before build/bench/uvms_bench 'BM_ForwardDynamics$|BM_Rk4Step' 8
set -euo pipefail
if [[ $# -lt 2 ]]; then
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
a=$1 b=$2 filter=${3:-.} rounds=${4:-8}
for _ in $(seq "$rounds"); do
  for bin in "$a" "$b"; do
    "$bin" --benchmark_filter="$filter" --benchmark_min_time=0.3 2>/dev/null |
      awk -v bin="$bin" '$1 ~ /^BM_/ { print bin, $1, $2 }'
  done
done | awk '{ key = $1 "  " $2; v = $3 + 0
              if (!(key in lo) || v < lo[key]) lo[key] = v; sum[key] += v; n[key]++ }
            END { for (k in lo) printf "%-70s min %8.0f   mean %8.0f\n", k, lo[k], sum[k] / n[k] }' |
  sort
