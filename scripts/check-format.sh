#!/usr/bin/env bash
# Fails if any tracked C++ file differs from clang-format-14's layout (.clang-format: Google
# base, 100 columns). Fix with: clang-format-14 -i FILE...
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh > /dev/null
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
if ! clang-format-14 --dry-run --Werror "${files[@]}"; then
  echo "check-format: the files above are not clang-formatted (clang-format-14 -i FILE...)" >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
