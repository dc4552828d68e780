#!/usr/bin/env bash
# Sets up, builds and runs the main job: the paper's two experiments (case 1 and case 2) under
# resolved acceleration control, and the kinematic baseline on both for comparison. Each run
# writes log.csv and summary.json under results/ and prints its metrics beside the paper's bands;
# then `uvms plot` draws every run's figures (like the paper's Figs. 5-9) and, per case, the
# comparison of RAC with the baseline, all into results/figures/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
out=${UVMS_RESULTS_DIR:-results}
# the same configuration as scripts/test.sh, so the two share one build directory
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=ON -DUVMS_BUILD_BENCHMARKS=ON
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app
uvms="$build_dir/uvms"
# the plot script of this checkout, wherever the build directory is
export UVMS_PLOT_SCRIPT=${UVMS_PLOT_SCRIPT:-$PWD/scripts/uvms_plot.py}

"$uvms" model check | tail -n 8
for case in case1 case2; do
  echo
  "$uvms" run "$case" --out "$out/$case/rac"
  echo
  "$uvms" run "$case" --out "$out/$case/kinematic" --set controller.type=kinematic
done

# figures: <case>_<controller>_{vehicle,arms,robot3d}.png per run and
# <case>_rac_vs_kinematic_comparison_{tips,base}.png per case
figures="$out/figures"
echo
echo "Drawing the figures into $figures/"
for case in case1 case2; do
  for controller in rac kinematic; do
    "$uvms" plot "$out/$case/$controller" --out "$figures" --prefix "${case}_${controller}_" >/dev/null
  done
  "$uvms" plot "$out/$case/rac" "$out/$case/kinematic" --out "$figures" \
    --prefix "${case}_rac_vs_kinematic_" >/dev/null
done
echo
echo "Results (log.csv, summary.json per run) are in $out/."
echo "Figures (per run like the paper's Figs. 5-9, per case RAC vs the kinematic baseline) are in"
echo "$figures/."
