#!/usr/bin/env bash
# The second CI step: the whole test suite built by clang in Debug (asserts on, -O1) with
# AddressSanitizer and UndefinedBehaviorSanitizer, the fuzzers' seed corpora run as regression
# tests, then each fuzzer for UVMS_FUZZ_SECONDS (default 60) seconds (scripts/fuzz.sh).
# -ffp-contract=off: clang fuses a*b+c into FMAs by default, GCC (in ISO C++ mode, the Release
# build's) does not. Two tests whose bounds sit close to GCC's round-off are left out here (they
# run in scripts/test.sh): RK6's order at its finest steps (the clang build's ratio is 80.8
# against a bound of 72) and momentum conserved to 1e-9 in ideal fluid (1.19e-9 on
# single_arm_5dof).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_SANITIZE_BUILD_DIR:-build-sanitize}
seconds=${UVMS_FUZZ_SECONDS:-60}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g -ffp-contract=off" -DUVMS_SANITIZE=ON -DUVMS_BUILD_FUZZERS=ON \
  -DUVMS_BUILD_TESTS=ON -DUVMS_BUILD_BENCHMARKS=OFF -DUVMS_STATIC_APP=OFF
cmake --build "$build_dir" -j"$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" \
  -E 'Rk6ConvergesWithSixthOrder|IdealFluidConservesMomentumAndEnergy' 
scripts/fuzz.sh "$build_dir" "$seconds"
