#!/usr/bin/env bash
# Instruction counts (valgrind --tool=callgrind, "Ir": instructions executed) of one forward
# dynamics and one RK4 step on the paper's robot, and of one whole `uvms run case1` process
# (bench/README.md, "Instruction counts"). Unlike times, they do not move with the machine's
# load, so that a change can be judged on a busy machine; they do depend on the compiler and on
# the instructions -march=native picks, which the script prints. (Debian 12's valgrind 3.19
# decodes no AVX-512: on a CPU with it, give a build with -DUVMS_NATIVE=OFF in UVMS_BUILD_DIR.)
#
# One call: uvms_callgrind_probe runs N and then 2N calls over bench/plant_fixture.hpp's 64
# states; the difference of the two counts over N is the count of one call, with the program's
# start, the fixture and the exit taken out.
#
# Usage: bench/callgrind_counts.sh   (UVMS_BUILD_DIR selects the build directory, default build;
#        CALLGRIND_N the N, default 6400: 100 times each state)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh >/dev/null
if ! command -v valgrind >/dev/null; then
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends valgrind
fi
build_dir=${UVMS_BUILD_DIR:-build}
n=${CALLGRIND_N:-6400}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"$(nproc)" --target uvms_app uvms_callgrind_probe

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# the total count of a command, from callgrind's "Collected : N" line
ir() {
  valgrind --tool=callgrind --callgrind-out-file="$work/callgrind.out" "$@" 2>"$work/log" >/dev/null ||
    { cat "$work/log" >&2; exit 1; }
  sed -n 's/^==[0-9]*== Collected : \([0-9]*\)$/\1/p' "$work/log"
}

echo "== build and machine"
valgrind --version
c++ --version | head -1
grep -m1 '^model name' /proc/cpuinfo
echo "-march=native is $(c++ -march=native -Q --help=target 2>/dev/null | awk '$1 == "-march=" {print $2}')"
grep -E '^(CMAKE_BUILD_TYPE|UVMS_NATIVE):' "$build_dir/CMakeCache.txt"

echo "== instructions per call (Ir(2N) - Ir(N)) / N, N = $n"
probe=$build_dir/bench/uvms_callgrind_probe
for what in fd rk4; do
  a=$(ir "$probe" "$what" "$n")
  b=$(ir "$probe" "$what" $((2 * n)))
  label=$([ "$what" = fd ] && echo "forward_dynamics (full hydrodynamics)" || echo "rk4_step (h = 1 ms)")
  echo "$label: $(((b - a) / n)) Ir per call (Ir($n) = $a, Ir($((2 * n))) = $b)"
done

echo "== whole process"
echo "uvms run case1 --quiet: $(ir "$build_dir"/uvms run case1 --quiet --out "$work/case1") Ir"
# with the error-state Kalman filter in the loop (docs/navigation.md, "Speed"): the IMU alone,
# then with the DVL and the depth sensor
eskf=(--set sensors.imu.enabled=true --set estimator.type=eskf)
echo "uvms run case1 --quiet, estimator eskf: $(ir "$build_dir"/uvms run case1 --quiet --out "$work/eskf" "${eskf[@]}") Ir"
echo "uvms run case1 --quiet, estimator eskf with DVL and depth: $(ir "$build_dir"/uvms run case1 --quiet --out "$work/eskf_all" "${eskf[@]}" --set sensors.dvl.enabled=true --set sensors.depth.enabled=true) Ir"
# the exponential integrator at twice RK4's default step (docs/simulation.md)
echo "uvms run case1 --quiet, etdrk4 at h = 12.5 ms: $(ir "$build_dir"/uvms run case1 --quiet --out "$work/etd" --set integrator=etdrk4 --set step=0.0125) Ir"
echo "uvms --version (start and exit alone): $(ir "$build_dir"/uvms --version) Ir"
