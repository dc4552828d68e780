#!/usr/bin/env bash
# Runs the paper's two cases under RAC, its variants and the kinematic baseline, and prints a
# Markdown table of the metrics beside the paper's bands (docs/results.md is its output).
# Usage: scripts/results-table.sh [BUILD_DIR]   (needs a built uvms; scripts/reproduce-paper.sh builds one)
set -euo pipefail
cd "$(dirname "$0")/.."
uvms=${1:-build}/uvms
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

row() {  # row LABEL CASE [--set ...]
  local label=$1 case=$2
  shift 2
  "$uvms" run "$case" --out "$tmp/run" --quiet "$@" >/dev/null
  python3 - "$label" "$case" "$tmp/run/summary.json" <<'PY'
import json, sys
label, case, path = sys.argv[1:4]
s = json.load(open(path))
cells = []
for c in s["checks"]:
    mark = " ✗" if c["status"] == "fail" else ""
    cells.append("%.4f%s" % (c["value"], mark))
sat = s["saturation_s"]
print("| %s | %s | %s | %.2f / %.2f |" % (case, label, " | ".join(cells),
      sum(sat["thrusters"].values()), sum(sat["joints"].values())))
PY
}

header() {
  echo "| case | controller | base pos. (m) | base att. (rad) | tip R (m) | tip R, t ≥ 20 s | tip L (m) | tip L, t ≥ 20 s | saturated s (thrusters / joints) |"
  echo "|---|---|---|---|---|---|---|---|---|"
}

echo "### RAC, its variants and the baseline (max abs error per axis, worst axis; ✗ = beyond the paper's band)"
echo
header
for c in case1 case2; do
  row "RAC (default)" "$c"
  row "RAC, eq. 18 as printed (wdot_term=false)" "$c" --set controller.rac.wdot_term=false
  row "RAC, ṡ by momentum difference" "$c" --set controller.rac.sdot_estimator=momentum_difference
  row "RAC, momentum difference filtered at 1 Hz" "$c" --set controller.rac.sdot_estimator=momentum_difference --set controller.rac.momentum_filter_hz=1
  row "RAC, start_trimmed=false" "$c" --set controller.rac.start_trimmed=false
  row "RAC, joint torque mode" "$c" --set controller.rac.joint_mode=torque
  row "RAC, computation delay of one period" "$c" --set controller.delay=0.05
  row "RAC, model added mass and drag ×0.7" "$c" --set controller.added_mass_scale=0.7 --set controller.drag_scale=0.7
  row "RAC, model added mass and drag ×1.3" "$c" --set controller.added_mass_scale=1.3 --set controller.drag_scale=1.3
  row "kinematic baseline" "$c" --set controller.type=kinematic
done
echo
echo "### RAC against tracker noise (σ per axis; the default is 0.5 mm and 0.0005 rad)"
echo
header
for c in case1 case2; do
  for a in 0 0.0005 0.001 0.002; do row "attitude σ = $a rad" "$c" --set sensors.attitude_noise=$a; done
  for p in 0 0.001 0.002; do row "position σ = $p m" "$c" --set sensors.position_noise=$p; done
done
echo
echo "Bands (design §7): case 1 base position 0.05 m, attitude 0.1 rad; case 2 attitude 0.04 rad,"
echo "base position not stated; both cases tips 0.03 m over the run and 0.01 m for t ≥ 20 s."
