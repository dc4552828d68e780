#!/usr/bin/env bash
# Regenerates the figures the README shows (docs/figures/*.png): both of the paper's cases under
# resolved acceleration control (vehicle, arms, robot3d) and RAC against the kinematic baseline
# (end-tip errors), with the default scenarios and seed. The runs are deterministic, so the same
# matplotlib version gives the same images. Run from anywhere; writes only docs/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
# the same configuration as scripts/test.sh, so the two share one build directory
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=ON -DUVMS_BUILD_BENCHMARKS=ON
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app
uvms="$build_dir/uvms"
export UVMS_PLOT_SCRIPT=${UVMS_PLOT_SCRIPT:-$PWD/scripts/uvms_plot.py}

runs=$(mktemp -d)
trap 'rm -rf "$runs"' EXIT
figures=docs/figures
mkdir -p "$figures"
for case in case1 case2; do
  "$uvms" run "$case" --quiet --out "$runs/$case/rac" >/dev/null
  "$uvms" run "$case" --quiet --out "$runs/$case/kinematic" --set controller.type=kinematic >/dev/null
  "$uvms" plot "$runs/$case/rac" --out "$figures" --prefix "${case}_rac_"
  "$uvms" plot "$runs/$case/rac" "$runs/$case/kinematic" --out "$runs/$case/cmp" >/dev/null
  cp "$runs/$case/cmp/comparison_tips.png" "$figures/${case}_rac_vs_kinematic_comparison_tips.png"
  echo "wrote $figures/${case}_rac_vs_kinematic_comparison_tips.png"
done
