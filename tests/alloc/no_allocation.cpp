// The step functions allocate nothing after construction (house style "Real-time paths").
// This program replaces the global operator new with a counting one, so it is built apart
// from the other tests.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "test_models.hpp"
#include "test_util.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/dynamics/mass_matrix.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/momentum/momentum.hpp"
#include "uvms/simulation/integrator.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace uvms {
namespace {

class NoAllocation : public ::testing::TestWithParam<std::string> {};

TEST_P(NoAllocation, PlantStepFunctionsAllocateNothing) {
  const Model model = test::load_test_model(GetParam());
  Data data(model);
  Rk4Workspace work(model);
  std::mt19937 rng(30);
  State state = test::random_state(model, rng);
  const Eigen::VectorXd u = test::random_input(model, rng);
  const Eigen::VectorXd zeta_dot = Eigen::VectorXd::Zero(model.nv());
  Mat6 A;
  Eigen::MatrixXd B(6, model.arms.empty() ? 0 : model.arms[0].njoints);

  const long before = g_allocations.load();
  for (int k = 0; k < 10; ++k) {
    forward_dynamics(model, data, state, u);
    inverse_dynamics(model, data, state, zeta_dot);
    mass_matrix(model, data);
    momentum_matrices(model, data);
    momentum(model, data);
    external_forces(model, data);
    if (!model.arms.empty()) arm_jacobians(model, data, 0, A, B);
    rk4_step(model, data, work, state, u, 1e-3);
  }
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0);

  // the counter works: building a workspace allocates
  const long before_data = g_allocations.load();
  { Data another(model); }
  EXPECT_GT(g_allocations.load() - before_data, 0);
}

INSTANTIATE_TEST_SUITE_P(AllModels, NoAllocation, ::testing::ValuesIn(test::test_model_names()));

}  // namespace
}  // namespace uvms
