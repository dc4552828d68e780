#pragma once
// Helpers shared by the physics tests: seeded random states and inputs.

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"

namespace uvms::test {

/// Uniform in [lo, hi].
inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline Vec3 random_vec3(std::mt19937& rng, double scale) {
  return {uniform(rng, -scale, scale), uniform(rng, -scale, scale), uniform(rng, -scale, scale)};
}

/// A random unit quaternion (uniform on SO(3)).
inline Eigen::Quaterniond random_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

/// A random state: base within 1 m of the origin in any attitude, joint angles in [−π, π],
/// speeds of 0.3 m/s, 0.5 rad/s (base) and 1 rad/s (joints) per component at most.
inline State random_state(const Model& model, std::mt19937& rng, double speed_scale = 1.0) {
  State s(model);
  s.r0 = random_vec3(rng, 1.0);
  s.q0 = random_quaternion(rng);
  for (int j = 0; j < model.njoints(); ++j) s.phi[j] = uniform(rng, -M_PI, M_PI);
  s.zeta.head<3>() = speed_scale * random_vec3(rng, 0.3);
  s.zeta.segment<3>(3) = speed_scale * random_vec3(rng, 0.5);
  for (int j = 0; j < model.njoints(); ++j) s.zeta[6 + j] = speed_scale * uniform(rng, -1.0, 1.0);
  return s;
}

/// A random input u = [f_0; τ_0; τ_m]: 20 N, 5 N m on the base, and on each joint at most the
/// torque that gives its own link alone 2 rad/s² (2 M_jj at M's state; 1 N m if M is empty), so
/// that light distal links do not spin up to rates no fixed step resolves.
inline Eigen::VectorXd random_input(const Model& model, std::mt19937& rng,
                                    const Eigen::MatrixXd& M = Eigen::MatrixXd()) {
  Eigen::VectorXd u(model.nv());
  u.head<3>() = random_vec3(rng, 20.0);
  u.segment<3>(3) = random_vec3(rng, 5.0);
  for (int j = 0; j < model.njoints(); ++j) {
    const double scale = M.size() ? 2.0 * M(6 + j, 6 + j) : 1.0;
    u[6 + j] = scale * uniform(rng, -1.0, 1.0);
  }
  return u;
}

/// The state moved by dt along its own velocity, kinematically (ω in Σ_I acts on the left of
/// the attitude): for finite differences of positions and attitudes.
inline State advance(const State& s, double dt) {
  State out = s;
  out.r0 += dt * s.zeta.head<3>();
  const Vec3 w = s.zeta.segment<3>(3) * dt;
  if (w.norm() > 0) {
    out.q0 = Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * s.q0;
  }
  out.phi += dt * s.zeta.tail(s.zeta.size() - 6);
  return out;
}

/// ‖a − b‖ / max(‖b‖, floor): relative error with a floor for vanishing references.
template <class A, class B>
double relative_error(const A& a, const B& b, double floor = 1e-12) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

}  // namespace uvms::test
