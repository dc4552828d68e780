// Loading the inputs: the paper's model and case 1's scenario (which loads the model again) from
// their YAML text, as `uvms run case1` does before its first step.
#include <benchmark/benchmark.h>

#include "uvms/io/model_io.hpp"
#include "uvms/scenario/scenario.hpp"

namespace {

void BM_LoadModelPaperUvms(benchmark::State& state) {
  for (auto _ : state) {
    uvms::Model model = uvms::load_model("paper_uvms");
    benchmark::DoNotOptimize(model);
  }
}
BENCHMARK(BM_LoadModelPaperUvms)->Unit(benchmark::kMicrosecond);

void BM_LoadScenarioCase1(benchmark::State& state) {
  for (auto _ : state) {
    uvms::Scenario sc = uvms::load_scenario("case1");
    benchmark::DoNotOptimize(sc);
  }
}
BENCHMARK(BM_LoadScenarioCase1)->Unit(benchmark::kMicrosecond);

}  // namespace
