#!/usr/bin/env bash
# uvms side by side with MuJoCo 4 and Pinocchio 4 as PyPI ships them (bench/README.md, "MuJoCo 4
# and Pinocchio 4"): installs the Debian packages (scripts/install-deps.sh), the pinned wheels
# mujoco-core and libpinocchio into the virtual environment .venv-bench (their C and C++
# libraries and headers; nothing of them is imported from Python), configures a build against
# them, builds bench/engines_bench.cpp (uvms_engines_bench) and runs it, after printing the machine,
# the compiler and whether the wheels' libraries use AVX.
#
# Usage: scripts/bench-engines.sh [BENCHMARK ARGS...]
#   default arguments: --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
#                      --benchmark_report_aggregates_only=true
#   UVMS_BUILD_DIR  the build directory (default build-engines)
#   UVMS_BENCH_VENV the virtual environment (default .venv-bench)
#
# A script of its own, not a part of scripts/mujoco-comparison.sh: that one reproduces the MuJoCo
# 2.2.2 figures from Debian's packages alone, and neither it nor CI (.ci/run, scripts/test.sh)
# should need PyPI; this one downloads about 150 MB of wheels.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh

mujoco_version=4.1.0
pinocchio_version=4.1.0
# Pinocchio's CMake package config requires urdfdom_headers' config, which the wheels libpinocchio
# depends on only at build time (cmeel-urdfdom's "build" extra)
urdfdom_headers_version=3.0.0
venv=${UVMS_BENCH_VENV:-.venv-bench}
build_dir=${UVMS_BUILD_DIR:-build-engines}

if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
# keeps the environment out of `git status` (Python 3.13's venv writes the same file itself)
printf '*\n' >"$venv/.gitignore"
"$venv/bin/python" -m pip install --disable-pip-version-check -q \
  "mujoco-core==$mujoco_version" "libpinocchio==$pinocchio_version" \
  "cmeel-urdfdom-headers==$urdfdom_headers_version"
site=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
mujoco_root=$site/mujoco                # libmujoco.so.4.1.0, include/mujoco/
pinocchio_root=$site/cmeel.prefix       # lib/libpinocchio_default.so, lib/cmake/pinocchio/, include/

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=OFF \
  -DUVMS_MUJOCO4_ROOT="$mujoco_root" -DUVMS_PINOCCHIO_ROOT="$pinocchio_root" >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target uvms_engines_bench

echo "== machine"
lscpu | grep -E '^(Model name|CPU\(s\)|Thread\(s\) per core|Core\(s\) per socket|CPU max MHz):' || true
simd=$(grep -o -w -E 'avx2|avx512f' /proc/cpuinfo | sort -u | tr '\n' ' ' || true)
echo "SIMD: ${simd:-neither avx2 nor avx512f}"
c++ --version | head -1
uptime
echo "== the wheels' libraries: instructions on 256-bit (ymm) and 512-bit (zmm) registers"
for lib in "$mujoco_root"/libmujoco.so.* "$pinocchio_root"/lib/libpinocchio_default.so; do
  disassembly=$(objdump -d --no-show-raw-insn "$lib")
  echo "$(basename "$lib"): ymm $(grep -c ymm <<<"$disassembly" || true)," \
    "zmm $(grep -c zmm <<<"$disassembly" || true)"
done

echo "== uvms, MuJoCo $mujoco_version and Pinocchio $pinocchio_version (one run)"
if [ $# -eq 0 ]; then
  set -- --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
    --benchmark_report_aggregates_only=true
fi
"$build_dir"/bench/uvms_engines_bench "$@"
