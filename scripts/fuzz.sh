#!/usr/bin/env bash
# Runs each libFuzzer harness (fuzz/) for a bounded time from its seed corpus, under the
# sanitizers it was built with, and fails on any finding (crash, sanitizer report, uncaught
# exception, an input slower than 10 s, more than 2 GB of memory). New inputs go to a scratch
# folder, never into the repository; a failing input is saved as BUILD/fuzz-artifacts/NAME-*
# and should be added to fuzz/corpus/NAME/ as a regression test.
#
#   scripts/fuzz.sh BUILD_DIR [SECONDS_EACH]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS_EACH]}
seconds=${2:-60}
artifacts="$build_dir/fuzz-artifacts"
mkdir -p "$artifacts"
status=0
for name in model scenario state mjcf; do
  fuzzer="$build_dir/fuzz/uvms_fuzz_$name"
  [ -x "$fuzzer" ] || { echo "fuzz: $fuzzer is not built (configure with -DUVMS_BUILD_FUZZERS=ON)" >&2; exit 1; }
  scratch=$(mktemp -d)
  echo "fuzz: $name for ${seconds} s"
  if ! "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix="$artifacts/$name-" -print_final_stats=1 \
      "$scratch" "fuzz/corpus/$name" > "$artifacts/$name.log" 2>&1; then
    echo "fuzz: $name FAILED; the input is in $artifacts, the log in $artifacts/$name.log" >&2
    tail -40 "$artifacts/$name.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added" "$artifacts/$name.log" \
      | sed "s/^/fuzz: $name /"
  fi
  rm -rf "$scratch"
done
exit $status
