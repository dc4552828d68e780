#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite (the README's test command): the C++ suite
# (ctest), then the Python package built by `pip install .` into a virtual environment (.venv,
# or $UVMS_VENV) and its pytest suite, cross-checked against the tool just built.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build_dir=${UVMS_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUVMS_BUILD_TESTS=ON -DUVMS_BUILD_BENCHMARKS=ON
cmake --build "$build_dir" -j"$(nproc)"
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)"

# the Python package, from PyPI's build tools (scikit-build-core, nanobind) and libraries
venv=${UVMS_VENV:-.venv}
if [ ! -x "$venv/bin/python" ]; then
  "${UVMS_PYTHON:-python3}" -m venv "$venv"
fi
"$venv/bin/python" -m pip install --quiet ".[test]"
UVMS_CLI="$(realpath "$build_dir")/uvms" "$venv/bin/python" -m pytest -q python/tests
