#pragma once
/// \file
/// The plant (design §0, §5, §6): the hydrodynamic multibody simulation of eq. 1-15 with its
/// thrusters, joint servos and sensors. It owns its own Model copy (the controller has another),
/// its Data and State, and advances them by fixed RK4 steps with the actuator outputs held over
/// each step.

#include <Eigen/Core>
#include <cstdint>

#include "uvms/math/types.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"
#include "uvms/model/state.hpp"
#include "uvms/simulation/integrator.hpp"
#include "uvms/simulation/sensors.hpp"
#include "uvms/simulation/servos.hpp"
#include "uvms/simulation/settings.hpp"
#include "uvms/simulation/thrusters.hpp"

namespace uvms {

class Plant {
 public:
  /// Copies the model with its water current set to `current` (Σ_I, m/s) and starts at
  /// `initial` at time 0. The servo gains use the joint inertias M(6+j, 6+j) at the initial
  /// configuration, and the servos start settled: their integrals hold the static joint torques
  /// (gravity and buoyancy) of the initial configuration at rest, so that a robot started at rest
  /// with zero commands is held where it is. The sensors take their first sample of the initial
  /// state at t = 0. Throws InputError for an invalid model and std::invalid_argument for a
  /// state of the wrong size or bad settings.
  Plant(const Model& model, const ActuatorSettings& actuators, const SensorSettings& sensors,
        const State& initial, const Vec3& current, std::uint64_t seed);

  /// One step of length h: u_0 from the present thrusts at the present attitude and the joint
  /// torques from the servos at the present joint rates, both held over the step; RK4; the
  /// thrust lag and the time advance; then the sensors sample the new state. Allocates nothing.
  void step(double h);

  double time() const { return time_; }  ///< s
  const State& state() const { return state_; }
  const Model& model() const { return model_; }
  const Data& data() const { return data_; }
  ThrusterBank& thrusters() { return thrusters_; }
  const ThrusterBank& thrusters() const { return thrusters_; }
  JointServos& servos() { return servos_; }
  const JointServos& servos() const { return servos_; }
  const Sensors& sensors() const { return sensors_; }
  /// The input u = [f_0; τ_0; τ_m] of the last step (Σ_I, τ_0 about r_0), nv; zero before the
  /// first step.
  const Eigen::VectorXd& applied_input() const { return u_; }

 private:
  Model model_;
  Data data_;
  State state_;
  Rk4Workspace work_;
  ThrusterBank thrusters_;
  JointServos servos_;
  Sensors sensors_;
  Eigen::VectorXd u_;
  double time_ = 0.0;
};

}  // namespace uvms
