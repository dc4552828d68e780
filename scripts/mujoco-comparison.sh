#!/usr/bin/env bash
# Reproduces every figure of bench/README.md's "MuJoCo comparison": the machine and compiler, the
# cross-check's largest relative errors, the side-by-side benchmark against MuJoCo, the
# whole-process time of a 40 s closed-loop case 1 run, and the integration-step study.
# Usage: scripts/mujoco-comparison.sh   (UVMS_BUILD_DIR selects the build directory, default build)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_WITH_MUJOCO=ON >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app uvms_tests uvms_mujoco_tests uvms_mujoco_bench \
  uvms_step_study

echo "== machine"
lscpu | grep -E '^(Model name|CPU\(s\)|Thread\(s\) per core|Core\(s\) per socket):'
c++ --version | head -1
uptime

echo "== cross-check against MuJoCo (largest relative errors over 100 states)"
"$build_dir"/tests/uvms_mujoco_tests | grep -E '^\[ max rel \]|PASSED|FAILED'

echo "== forward dynamics and RK4 step against mj_forward and mj_step"
"$build_dir"/bench/uvms_mujoco_bench --benchmark_repetitions=10 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true

echo "== whole process: uvms run case1 --quiet (40 s closed loop)"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
if command -v hyperfine >/dev/null; then
  hyperfine -N --warmup 2 --runs 15 "$build_dir/uvms run case1 --quiet --out $out"
else
  for _ in 1 2 3 4 5; do /usr/bin/time -f '%e s wall, %U s user' \
    "$build_dir"/uvms run case1 --quiet --out "$out" >/dev/null; done
fi

echo "== step study: end-tips against a 10x finer step, closed loop and replayed"
"$build_dir"/bench/uvms_step_study case1
"$build_dir"/bench/uvms_step_study case1 --set integrator=rk6 --steps 0.0025,0.005,0.00625,0.01
"$build_dir"/bench/uvms_step_study case2 --steps 0.001,0.0025,0.005,0.01
"$build_dir"/tests/uvms_tests --gtest_filter='*DefaultStep*' | grep -E '^\[ step|OK|FAILED|Failure'
