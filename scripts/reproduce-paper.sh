#!/usr/bin/env bash
# Sets up, builds and runs the main job: the paper's robot and experiments.
# The controller and the experiments (cases 1 and 2, with figures) are not in this version yet;
# until they are, this validates the paper's robot and prints its derived quantities
# (masses, buoyancy, trim, initial end-tip positions).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=OFF -DUVMS_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app
"$build_dir"/uvms model check
