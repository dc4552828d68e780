// The plant side (design §5-6): actuator and sensor settings, what the sensors report, and the
// Plant, whose step integrates the mechanics with the thrusters and servos in the loop.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>

#include "common.hpp"
#include "uvms/model/state.hpp"
#include "uvms/simulation/integrator.hpp"
#include "uvms/simulation/plant.hpp"
#include "uvms/simulation/sensors.hpp"
#include "uvms/simulation/settings.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

Integrator integrator_named(const std::string& name) {
  std::string names;
  for (std::size_t i = 0; i < kIntegratorNames.size(); ++i) {
    if (name == kIntegratorNames[i]) return static_cast<Integrator>(i);
    names += (i == 0 ? "'" : i + 1 == kIntegratorNames.size() ? " or '" : ", '");
    names += std::string(kIntegratorNames[i]) + "'";
  }
  throw nb::value_error(
      ("Plant.step: integrator must be " + names + ", got '" + name + "'").c_str());
}

}  // namespace

void bind_simulation(nb::module_& m) {
  nb::class_<ActuatorSettings>(m, "ActuatorSettings", "The plant's actuators (design §5).")
      .def(nb::init<>())
      .def_rw("thruster_time_constant", &ActuatorSettings::thruster_time_constant,
              "first-order thrust lag, s; 0 = none")
      .def_rw("servo_bandwidth_hz", &ActuatorSettings::servo_bandwidth_hz)
      .def_rw("servo_integral_hz", &ActuatorSettings::servo_integral_hz);

  nb::class_<SensorSettings>(m, "SensorSettings", "The plant's sensors (design §5).")
      .def(nb::init<>())
      .def_rw("tracker_rate_hz", &SensorSettings::tracker_rate_hz)
      .def_rw("tracker_latency", &SensorSettings::tracker_latency, "s")
      .def_rw("position_noise", &SensorSettings::position_noise, "σ, m")
      .def_rw("attitude_noise", &SensorSettings::attitude_noise, "σ, rad")
      .def_rw("encoder_resolution", &SensorSettings::encoder_resolution, "rad; 0 = ideal")
      .def_rw("velocity_filter_hz", &SensorSettings::velocity_filter_hz);

  nb::class_<Measurement>(m, "Measurement",
                          "What the sensors report at a controller tick (all a controller may "
                          "read): tracked pose, estimated base twist, encoder angles and servo "
                          "rates.")
      .def(nb::init<>())
      .def_rw("t", &Measurement::t, "time of the sample, s")
      .def_rw("tracker_time", &Measurement::tracker_time, "when the tracker sample was taken, s")
      .def_prop_rw(
          "base_position",
          [](nb::handle self) {
            return vector_view(nb::cast<Measurement&>(self).base_position, self);
          },
          [](Measurement& s, nb::handle v) {
            s.base_position = vec3_arg(v, "uvms.Measurement", "base_position");
          },
          "tracked r_0, Σ_I, m")
      .def_prop_rw(
          "base_rpy",
          [](nb::handle self) { return vector_view(nb::cast<Measurement&>(self).base_rpy, self); },
          [](Measurement& s, nb::handle v) {
            s.base_rpy = vec3_arg(v, "uvms.Measurement", "base_rpy");
          },
          "tracked ψ_0 = [roll, pitch, yaw], rad")
      .def_prop_rw(
          "base_velocity",
          [](nb::handle self) {
            return vector_view(nb::cast<Measurement&>(self).base_velocity, self);
          },
          [](Measurement& s, nb::handle v) {
            ArgHold keep;
            s.base_velocity = vector_arg(v, "uvms.Measurement", "base_velocity", 6, "6", keep);
          },
          "estimated [ṙ_0; ω_0], Σ_I")
      .def_prop_rw(
          "joint_angles",
          [](nb::handle self) {
            return vector_view(nb::cast<Measurement&>(self).joint_angles, self);
          },
          [](Measurement& s, nb::handle v) {
            ArgHold keep;
            const Eigen::Index n = nb::len(v);
            s.joint_angles = vector_arg(v, "uvms.Measurement", "joint_angles", n, "njoints", keep);
          },
          "encoder angles, rad")
      .def_prop_rw(
          "joint_velocities",
          [](nb::handle self) {
            return vector_view(nb::cast<Measurement&>(self).joint_velocities, self);
          },
          [](Measurement& s, nb::handle v) {
            ArgHold keep;
            const Eigen::Index n = nb::len(v);
            s.joint_velocities =
                vector_arg(v, "uvms.Measurement", "joint_velocities", n, "njoints", keep);
          },
          "servo-reported rates, rad/s")
      .def_rw("new_tracker_sample", &Measurement::new_tracker_sample);

  nb::class_<Plant>(m, "Plant",
                    "The robot in the water with its actuators and sensors (design §5): "
                    "thruster voltages and servo commands in, sensor readings out.")
      .def(
          "__init__",
          [](Plant* p, const PyModel& model, const State& initial, nb::handle actuators,
             nb::handle sensors, nb::handle current, std::uint64_t seed) {
            const Vec3 c = current.is_none() ? Vec3(model.environment.current)
                                             : vec3_arg(current, "uvms.Plant", "current");
            new (p) Plant(model, settings_arg<ActuatorSettings>(actuators),
                          settings_arg<SensorSettings>(sensors), initial, c, seed);
          },
          "model"_a, "initial"_a, "actuators"_a = nb::none(), "sensors"_a = nb::none(),
          "current"_a = nb::none(), "seed"_a = 1,
          "the plant at `initial`, time 0 (current: the model's when None)")
      .def(
          "step",
          [](Plant& p, double h, const std::string& integrator) {
            const Integrator method = integrator_named(integrator);
            if (!(h > 0.0)) throw nb::value_error("Plant.step: h must be > 0");
            nb::gil_scoped_release r;
            p.step(h, method);
          },
          "h"_a, "integrator"_a = "rk4",
          "one step of h seconds (releases the GIL: threads may step other plants)")
      .def_prop_ro("time", &Plant::time, "s")
      .def_prop_ro(
          "state", [](const Plant& p) { return State(p.state()); }, "a copy")
      .def_prop_ro(
          "model", [](const Plant& p) { return PyModel(p.model()); }, "a copy")
      .def_prop_ro(
          "measurement", [](const Plant& p) { return Measurement(p.sensors().measurement()); },
          "the sensors' last sample (a copy)")
      .def_prop_ro(
          "applied_input", [](const Plant& p) { return Eigen::VectorXd(p.applied_input()); },
          "u at the start of the last step (a copy)")
      .def_prop_ro(
          "thrusts", [](const Plant& p) { return Eigen::VectorXd(p.thrusters().thrusts()); },
          "present thrust of each thruster, N (a copy)")
      .def(
          "set_voltages",
          [](Plant& p, nb::handle v) {
            ArgHold keep;
            p.thrusters().set_voltages(vector_arg(v, "Plant.set_voltages", "voltages",
                                                  p.thrusters().size(), "nthrusters", keep));
          },
          "voltages"_a, "thruster amplifier voltages, V, held until changed")
      .def(
          "set_velocity_commands",
          [](Plant& p, nb::handle v) {
            ArgHold keep;
            p.servos().set_velocity_commands(vector_arg(v, "Plant.set_velocity_commands", "rates",
                                                        p.model().njoints(), "njoints", keep));
          },
          "rates"_a, "joint servo rate commands, rad/s (velocity mode)")
      .def(
          "set_torque_commands",
          [](Plant& p, nb::handle v) {
            ArgHold keep;
            p.servos().set_torque_commands(vector_arg(v, "Plant.set_torque_commands", "torques",
                                                      p.model().njoints(), "njoints", keep));
          },
          "torques"_a, "joint torque commands, N m (torque mode)")
      .def_prop_ro("refined_steps", &Plant::refined_steps);
}

}  // namespace uvms::python
