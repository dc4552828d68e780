#pragma once
// The exponential methods' step (Integrator::etdrk4, exprk4) and the quaternion rate shared with
// the Runge-Kutta methods. Internal header.

#include <Eigen/Geometry>

#include "uvms/simulation/integrator.hpp"

namespace uvms::detail {

// q̇ = ½ [0; ω] ⊗ q with ω in Σ_I, as Eigen's coefficient order (x, y, z, w)
inline Eigen::Vector4d quaternion_rate(const Eigen::Quaterniond& q, const Vec3& omega) {
  const Eigen::Quaterniond w(0.0, omega.x(), omega.y(), omega.z());
  return 0.5 * (w * q).coeffs();
}

// One step of an exponential method, Integrator::etdrk4 or exprk4 (integrator.hpp; the method is
// described in exponential_rk.cpp). Returns false, with nothing changed, if the inputs declare no
// damping or the mass matrix is not positive definite: the caller then takes an RK4 step.
bool exponential_rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work,
                         State& state, Eigen::VectorXd& aux, StageInputs& inputs, double h);

}  // namespace uvms::detail
