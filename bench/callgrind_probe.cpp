// N calls of forward_dynamics (`fd`) or rk4_step (`rk4`, h = 1 ms) on the paper's robot, over the
// 64 random states and inputs of bench/plant_fixture.hpp in turn, and nothing else: for counting
// instructions under valgrind --tool=callgrind, where two runs of N and 2N calls differ by N calls
// exactly (bench/callgrind_counts.sh, bench/README.md "Instruction counts").
// Usage: uvms_callgrind_probe fd|rk4 N
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "plant_fixture.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/simulation/integrator.hpp"

int main(int argc, char** argv) {
  const std::string what = argc == 3 ? argv[1] : "";
  const long n = argc == 3 ? std::atol(argv[2]) : -1;
  if ((what != "fd" && what != "rk4") || n < 0) {
    std::fprintf(stderr, "usage: uvms_callgrind_probe fd|rk4 N\n");
    return 2;
  }
  uvms::bench::PlantFixture f;
  const int states = uvms::bench::kStates;
  if (what == "fd") {
    for (long i = 0; i < n; ++i) {
      const long k = i % states;
      benchmark::DoNotOptimize(
          uvms::forward_dynamics(f.model, f.data, f.states[k], f.inputs[k]).data());
    }
  } else {
    uvms::State s(f.model);
    for (long i = 0; i < n; ++i) {
      const long k = i % states;
      s = f.states[k];
      uvms::rk4_step(f.model, f.data, f.work, s, f.inputs[k], 1e-3);
      benchmark::DoNotOptimize(s.zeta.data());
    }
  }
  return 0;
}
