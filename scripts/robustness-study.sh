#!/usr/bin/env bash
# The robustness study (issue 13; docs/robustness.md is its output): every campaign of
# campaigns/robustness/ swept by `uvms sweep` into results/robustness/<name> (15 000 runs, 10-20
# minutes on 2 cores), the figures drawn by `uvms plot` into docs/figures/robustness/,
# then docs/robustness.md and the README's results table written by scripts/robustness_report.py
# from the campaign.json files.
# Usage: scripts/robustness-study.sh [--fresh] [BUILD_DIR]
#   A sweep resumes what its folder holds (an interrupted study goes on where it stopped);
#   --fresh removes results/robustness first, as after a change to the simulation or the
#   controllers. Needs a built uvms (scripts/reproduce-paper.sh builds one) and matplotlib for
#   the figures (Debian's python3-matplotlib; scripts/install-deps.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
fresh=0
if [[ ${1:-} == --fresh ]]; then
  fresh=1
  shift
fi
uvms=${1:-build}/uvms
[[ -x $uvms ]] || { echo "robustness-study: $uvms is not built (scripts/reproduce-paper.sh builds it)" >&2; exit 2; }
results=results/robustness
figures=docs/figures/robustness
((fresh)) && rm -rf "$results"
mkdir -p "$results" "$figures"

start=$SECONDS
for campaign in campaigns/robustness/*.yaml; do
  name=$(basename "$campaign" .yaml)
  t0=$SECONDS
  "$uvms" sweep "$campaign" --out "$results/$name" --keep-logs worst:3 --quiet >/dev/null
  echo "robustness-study: $name in $((SECONDS - t0)) s" >&2
done
echo "robustness-study: every campaign in $((SECONDS - start)) s" >&2

# the figures the report shows: the pass rates against each factor, the maps of the model-error
# grids, the metric distributions at the defaults
rm -f "$figures"/*.png
for dir in "$results"/*/; do
  name=$(basename "$dir")
  tmp=$(mktemp -d)
  "$uvms" plot "$dir" --out "$tmp" --prefix "${name}_"
  case $name in
    *_defaults) keep=(campaign_metrics) ;;
    *_model_error) keep=(campaign_map_1) ;;
    *) keep=(campaign_pass_rates) ;;
  esac
  for k in "${keep[@]}"; do mv "$tmp/${name}_$k.png" "$figures/"; done
  rm -rf "$tmp"
done

python3 scripts/robustness_report.py "$results" docs/robustness.md --readme README.md \
  --figures "$figures"
echo "robustness-study: wrote docs/robustness.md, the README's results table and $figures/" >&2
