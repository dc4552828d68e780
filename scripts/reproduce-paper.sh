#!/usr/bin/env bash
# Sets up, builds and runs the main job: the paper's two experiments (case 1 and case 2) under
# resolved acceleration control, and the kinematic baseline on both for comparison. Each run
# writes log.csv and summary.json under results/ and prints its metrics beside the paper's bands.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
out=${UVMS_RESULTS_DIR:-results}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=OFF -DUVMS_BUILD_BENCHMARKS=OFF
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app
uvms="$build_dir/uvms"

"$uvms" model check | tail -n 8
for case in case1 case2; do
  echo
  "$uvms" run "$case" --out "$out/$case/rac"
  echo
  "$uvms" run "$case" --out "$out/$case/kinematic" --set controller.type=kinematic
done
echo
echo "Results (log.csv, summary.json per run) are in $out/."
