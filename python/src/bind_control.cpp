// The controller side (design §4, §7): settings, end-tip trajectories, commands, the inverse
// thrust curve and allocation, the built-in RAC and kinematic controllers, and the adapter that
// lets the C++ runner call a controller written in Python.
#include "bind_control.hpp"

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>
#include <vector>

#include "uvms/control/inverse_thrust.hpp"
#include "uvms/control/kinematic_controller.hpp"
#include "uvms/control/rac_controller.hpp"
#include "uvms/control/thruster_allocation.hpp"
#include "uvms/control/trajectory.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

template <class E, std::size_t N>
E enum_named(const std::array<const char*, N>& names, const std::string& s, const char* what) {
  std::string list;
  for (std::size_t i = 0; i < N; ++i) {
    if (s == names[i]) return static_cast<E>(i);
    list += (i ? ", " : "") + std::string("'") + names[i] + "'";
  }
  throw nb::value_error(
      (std::string(what) + " must be one of " + list + ", got '" + s + "'").c_str());
}

template <class E, std::size_t N>
std::string enum_name(const std::array<const char*, N>& names, E e) {
  return names[static_cast<std::size_t>(e)];
}

// a settings vector property: a copy out; in, any length (the controller checks it against the
// task when it is built)
template <class S>
void vector_setting(nb::class_<S>& c, const char* name, Eigen::VectorXd S::*member,
                    const char* doc) {
  c.def_prop_rw(
      name, [member](const S& s) { return Eigen::VectorXd(s.*member); },
      [member, name](S& s, nb::handle v) {
        ArgHold keep;
        s.*member = vector_arg(v, "uvms settings", name, nb::len(v), "the task size", keep);
      },
      doc);
}

}  // namespace

const ControlCommand& PythonController::update(const Measurement& m, int k, double t) {
  nb::gil_scoped_acquire gil;
  nb::object result;
  try {
    result = tick_(k, t, Measurement(m));
  } catch (nb::python_error& e) {
    // kept for the Python side to re-raise with its traceback once the run is over
    error_ = nb::borrow(e.value());
    nb::object tb = e.traceback();
    if (tb.is_valid() && !tb.is_none()) PyException_SetTraceback(error_.ptr(), tb.ptr());
    throw std::runtime_error(nb::cast<std::string>(nb::type_name(e.type())) + ": " +
                             nb::cast<std::string>(nb::str(e.value())));
  }
  ControlCommand* c = nullptr;
  if (!nb::try_cast(result, c) || c == nullptr) {
    throw std::runtime_error("tick() must return a uvms.ControlCommand, got a " +
                             nb::cast<std::string>(nb::type_name(result.type())));
  }
  if (c->voltages.size() != cmd_.voltages.size() || c->joint.size() != cmd_.joint.size()) {
    throw std::runtime_error("tick() returned a command for " + std::to_string(c->joint.size()) +
                             " joints and " + std::to_string(c->voltages.size()) +
                             " thrusters; the model has " + std::to_string(cmd_.joint.size()) +
                             " and " + std::to_string(cmd_.voltages.size()));
  }
  if (c->joint_torque != cmd_.joint_torque) {
    throw std::runtime_error(std::string("tick() returned joint ") +
                             (c->joint_torque ? "torques" : "rates") + " but the scenario's " +
                             "controller.rac.joint_mode asks for " +
                             (cmd_.joint_torque ? "torques" : "rates"));
  }
  cmd_.joint = c->joint;
  cmd_.voltages = c->voltages;
  cmd_.thrusts = c->thrusts.size() == cmd_.thrusts.size() ? c->thrusts : cmd_.thrusts;
  cmd_.base_wrench = c->base_wrench;
  if (c->thruster_saturated.size() == cmd_.thruster_saturated.size()) {
    cmd_.thruster_saturated = c->thruster_saturated;
  }
  cmd_.cond_W = c->cond_W;
  cmd_.events = c->events;
  return cmd_;
}

void bind_control(nb::module_& m) {
  nb::class_<TrajectorySettings>(m, "TrajectorySettings",
                                 "Straight end-tip paths from the initial tips by `displacement`")
      .def(nb::init<>())
      .def_prop_rw(
          "time_law",
          [](const TrajectorySettings& s) {
            return enum_name(TrajectorySettings::kTimeLawNames, s.time_law);
          },
          [](TrajectorySettings& s, const std::string& v) {
            s.time_law = enum_named<TrajectorySettings::TimeLaw>(TrajectorySettings::kTimeLawNames,
                                                                 v, "time_law");
          })
      .def_rw("start", &TrajectorySettings::start, "s")
      .def_rw("duration", &TrajectorySettings::duration, "s")
      .def_rw("displacement", &TrajectorySettings::displacement, "Δp per arm, Σ_I, m");

  nb::class_<TipTrajectory>(m, "TipTrajectory", "The end-tips' desired paths p_d(t) per arm.")
      .def(
          "__init__",
          [](TipTrajectory* p, nb::handle initial_tips, nb::handle settings) {
            std::vector<Vec3> tips;
            for (nb::handle tip : initial_tips) {
              tips.push_back(vec3_arg(tip, "uvms.TipTrajectory", "initial_tips[i]"));
            }
            new (p) TipTrajectory(std::move(tips), settings_arg<TrajectorySettings>(settings));
          },
          "initial_tips"_a, "settings"_a)
      .def_prop_ro("narms", &TipTrajectory::narms)
      .def("position", &TipTrajectory::position, "arm"_a, "t"_a)
      .def("velocity", &TipTrajectory::velocity, "arm"_a, "t"_a)
      .def("acceleration", &TipTrajectory::acceleration, "arm"_a, "t"_a)
      .def(
          "initial", [](const TipTrajectory& p, int a) { return Vec3(p.initial(a)); }, "arm"_a)
      .def("target", &TipTrajectory::target, "arm"_a);

  nb::class_<RacSettings> rac(m, "RacSettings", "Resolved acceleration control (eq. 16-19).");
  rac.def(nb::init<>());
  vector_setting(rac, "gamma", &RacSettings::gamma, "Γ of eq. 19, 6 + 6 narms");
  vector_setting(rac, "lambda_", &RacSettings::lambda, "Λ of eq. 18 (`lambda` in files)");
  vector_setting(rac, "task_weights", &RacSettings::task_weights, "row weights of W");
  rac.def_prop_rw(
         "sdot_estimator",
         [](const RacSettings& s) {
           return enum_name(RacSettings::kSdotEstimatorNames, s.sdot_estimator);
         },
         [](RacSettings& s, const std::string& v) {
           s.sdot_estimator = enum_named<RacSettings::SdotEstimator>(
               RacSettings::kSdotEstimatorNames, v, "sdot_estimator");
         })
      .def_prop_rw(
          "joint_mode",
          [](const RacSettings& s) {
            return enum_name(RacSettings::kJointModeNames, s.joint_mode);
          },
          [](RacSettings& s, const std::string& v) {
            s.joint_mode =
                enum_named<RacSettings::JointMode>(RacSettings::kJointModeNames, v, "joint_mode");
          })
      .def_rw("momentum_filter_hz", &RacSettings::momentum_filter_hz)
      .def_rw("wdot_term", &RacSettings::wdot_term)
      .def_rw("sr_threshold", &RacSettings::sr_threshold)
      .def_rw("sr_damping", &RacSettings::sr_damping)
      .def_rw("clamp_base", &RacSettings::clamp_base)
      .def_rw("max_base_speed", &RacSettings::max_base_speed)
      .def_rw("max_base_rate", &RacSettings::max_base_rate)
      .def_rw("max_base_accel", &RacSettings::max_base_accel)
      .def_rw("max_base_angular_accel", &RacSettings::max_base_angular_accel)
      .def_rw("start_trimmed", &RacSettings::start_trimmed);

  nb::class_<KinematicSettings>(m, "KinematicSettings", "The kinematic baseline (design §7).")
      .def(nb::init<>())
      .def_rw("kp", &KinematicSettings::kp)
      .def_rw("kd", &KinematicSettings::kd)
      .def_rw("joint_gain", &KinematicSettings::joint_gain);

  nb::class_<ControllerSettings>(m, "ControllerSettings",
                                 "The controller and its own model (docs/scenario_format.md)")
      .def(nb::init<>())
      .def_prop_rw(
          "type",
          [](const ControllerSettings& s) {
            return enum_name(ControllerSettings::kTypeNames, s.type);
          },
          [](ControllerSettings& s, const std::string& v) {
            s.type =
                enum_named<ControllerSettings::Type>(ControllerSettings::kTypeNames, v, "type");
          })
      .def_prop_rw(
          "dead_band",
          [](const ControllerSettings& s) {
            return enum_name(ControllerSettings::kDeadBandNames, s.dead_band);
          },
          [](ControllerSettings& s, const std::string& v) {
            s.dead_band = enum_named<ControllerSettings::DeadBand>(
                ControllerSettings::kDeadBandNames, v, "dead_band");
          })
      .def_rw("period", &ControllerSettings::period, "T, s")
      .def_rw("delay", &ControllerSettings::delay, "s")
      .def_rw("added_mass_scale", &ControllerSettings::added_mass_scale)
      .def_rw("drag_scale", &ControllerSettings::drag_scale)
      .def_rw("rac", &ControllerSettings::rac)
      .def_rw("kinematic", &ControllerSettings::kinematic);

  nb::class_<ControlEvents>(m, "ControlEvents", "A tick's numerical events (RunStatus counts).")
      .def(nb::init<>())
      .def_rw("sr_damped", &ControlEvents::sr_damped)
      .def_rw("sr_svd", &ControlEvents::sr_svd)
      .def_rw("base_limited", &ControlEvents::base_limited)
      .def_rw("ik_unconverged", &ControlEvents::ik_unconverged);

  nb::class_<ControlCommand>(m, "ControlCommand",
                             "One tick's output: joint servo commands and thruster voltages "
                             "(what the plant acts on: joint, joint_torque, voltages), and what "
                             "the log records of the controller (joint, cond_W, "
                             "thruster_saturated) or the run status counts (events). Arrays are "
                             "writable views.")
      .def(nb::init<int, int>(), "njoints"_a, "nthrusters"_a, "zero commands")
      .def_prop_rw(
          "joint",
          [](nb::handle self) { return vector_view(nb::cast<ControlCommand&>(self).joint, self); },
          [](ControlCommand& c, nb::handle v) {
            ArgHold keep;
            c.joint =
                vector_arg(v, "uvms.ControlCommand", "joint", c.joint.size(), "njoints", keep);
          },
          "joint servo commands: rates, rad/s, or torques, N m (joint_torque)")
      .def_rw("joint_torque", &ControlCommand::joint_torque)
      .def_prop_rw(
          "voltages",
          [](nb::handle self) {
            return vector_view(nb::cast<ControlCommand&>(self).voltages, self);
          },
          [](ControlCommand& c, nb::handle v) {
            ArgHold keep;
            c.voltages = vector_arg(v, "uvms.ControlCommand", "voltages", c.voltages.size(),
                                    "nthrusters", keep);
          },
          "thruster amplifier voltages, V")
      .def_prop_ro(
          "thrusts",
          [](nb::handle self) {
            return vector_view(nb::cast<ControlCommand&>(self).thrusts, self);
          },
          "thrusts the allocation chose, N (after clamping to each range)")
      .def_prop_ro(
          "base_wrench",
          [](nb::handle self) {
            return vector_view(nb::cast<ControlCommand&>(self).base_wrench, self);
          },
          "demanded u_0 = [f_0; τ_0], Σ_I")
      .def_prop_rw(
          "thruster_saturated",
          [](const ControlCommand& c) {
            std::vector<bool> out;
            for (char f : c.thruster_saturated) out.push_back(f != 0);
            return out;
          },
          [](ControlCommand& c, const std::vector<bool>& flags) {
            if (flags.size() != c.thruster_saturated.size()) {
              throw nb::value_error(("uvms.ControlCommand: thruster_saturated must have "
                                     "nthrusters = " +
                                     std::to_string(c.thruster_saturated.size()) + " entries")
                                        .c_str());
            }
            for (std::size_t i = 0; i < flags.size(); ++i) c.thruster_saturated[i] = flags[i];
          },
          "per thruster: the allocation hit its range (the log's sat_<thruster> columns)")
      .def_rw("cond_W", &ControlCommand::cond_W)
      .def_rw("events", &ControlCommand::events);

  m.def(
      "thrust_to_voltage",
      [](const ThrustCurve& curve, double thrust, const std::string& dead_band) {
        return thrust_to_voltage(curve, thrust,
                                 enum_named<ControllerSettings::DeadBand>(
                                     ControllerSettings::kDeadBandNames, dead_band, "dead_band"));
      },
      "curve"_a, "thrust"_a, "dead_band"_a = "nearest",
      "the inverse thrust curve: the voltage for a thrust, N (docs/simulation.md)");

  nb::class_<ThrusterAllocation>(m, "ThrusterAllocation",
                                 "Vehicle wrench → thrusts → voltages (design §4)")
      .def(
          "__init__",
          [](ThrusterAllocation* a, const PyModel& model, const std::string& dead_band) {
            new (a) ThrusterAllocation(
                model, enum_named<ControllerSettings::DeadBand>(ControllerSettings::kDeadBandNames,
                                                                dead_band, "dead_band"));
          },
          "model"_a, "dead_band"_a = "nearest")
      .def(
          "allocate",
          [](const ThrusterAllocation& a, nb::handle u0, nb::handle R, ControlCommand& cmd) {
            ArgHold keep;
            const Vec6 w = vector_arg(u0, "ThrusterAllocation.allocate", "u0", 6, "6", keep);
            a.allocate(w, mat3_arg(R, "ThrusterAllocation.allocate", "R_I0"), cmd);
          },
          "u0"_a, "R_I0"_a, "cmd"_a,
          "writes cmd.thrusts, cmd.voltages and cmd.thruster_saturated for u_0 (Σ_I) at "
          "attitude R_I0")
      .def("wrench", &ThrusterAllocation::wrench, "thrusts"_a, "R_I0"_a)
      .def_prop_ro("nthrusters", &ThrusterAllocation::nthrusters);

  nb::class_<Controller>(m, "NativeController", nb::is_weak_referenceable(),
                         "A controller implemented in C++ (the runner calls it directly)");

  nb::class_<RacController, Controller>(m, "RacController", nb::is_weak_referenceable(),
                                        "Digital resolved acceleration control (eq. 16-19)")
      .def(
          "__init__",
          [](RacController* c, const PyModel& model, nb::handle settings,
             const TipTrajectory& trajectory, nb::handle base_position, nb::handle base_rpy) {
            new (c) RacController(model, settings_arg<ControllerSettings>(settings), trajectory,
                                  vec3_arg(base_position, "RacController", "base_position"),
                                  vec3_arg(base_rpy, "RacController", "base_rpy"));
          },
          "model"_a, "settings"_a, "trajectory"_a, "base_position"_a, "base_rpy"_a)
      .def("update", &RacController::update, "measurement"_a, "k"_a, "t"_a,
           nb::rv_policy::reference_internal,
           "the command for tick k (the same object each tick, overwritten)")
      .def(
          "tick",
          [](RacController& c, int k, double t, const Measurement& m) -> const ControlCommand& {
            return c.update(m, k, t);
          },
          "k"_a, "t"_a, "measurement"_a, nb::rv_policy::reference_internal)
      .def_prop_ro("ntask", &RacController::ntask)
      .def_prop_ro("task", [](const RacController& c) { return Eigen::VectorXd(c.task()); })
      .def_prop_ro("task_error",
                   [](const RacController& c) { return Eigen::VectorXd(c.task_error()); })
      .def_prop_ro("task_jacobian",
                   [](const RacController& c) { return Eigen::MatrixXd(c.task_jacobian()); })
      .def_prop_ro(
          "desired_task_velocity",
          [](const RacController& c) { return Eigen::VectorXd(c.desired_task_velocity()); })
      .def_prop_ro(
          "resolved_acceleration",
          [](const RacController& c) { return Eigen::VectorXd(c.resolved_acceleration()); })
      .def_prop_ro("momentum_rate", [](const RacController& c) { return Vec6(c.momentum_rate()); })
      .def_prop_ro("model", [](const RacController& c) { return PyModel(c.model()); });

  nb::class_<KinematicController, Controller>(m, "KinematicController", nb::is_weak_referenceable(),
                                              "The kinematic baseline (design §7)")
      .def(
          "__init__",
          [](KinematicController* c, const PyModel& model, nb::handle settings,
             const TipTrajectory& trajectory, nb::handle base_position, nb::handle base_rpy) {
            new (c)
                KinematicController(model, settings_arg<ControllerSettings>(settings), trajectory,
                                    vec3_arg(base_position, "KinematicController", "base_position"),
                                    vec3_arg(base_rpy, "KinematicController", "base_rpy"));
          },
          "model"_a, "settings"_a, "trajectory"_a, "base_position"_a, "base_rpy"_a)
      .def("update", &KinematicController::update, "measurement"_a, "k"_a, "t"_a,
           nb::rv_policy::reference_internal)
      .def(
          "tick",
          [](KinematicController& c, int k, double t,
             const Measurement& m) -> const ControlCommand& { return c.update(m, k, t); },
          "k"_a, "t"_a, "measurement"_a, nb::rv_policy::reference_internal)
      .def(
          "inverse_kinematics",
          [](KinematicController& c, double t, nb::handle phi) {
            Eigen::VectorXd x = nb::cast<Eigen::VectorXd>(phi);
            const bool converged = c.inverse_kinematics(t, x);
            return nb::make_tuple(converged, x);
          },
          "t"_a, "phi"_a, "(converged, joint angles) putting the tips on their paths at t");

  m.def(
      "controller_model",
      [](const PyModel& plant, nb::handle s) {
        return PyModel(controller_model(plant, settings_arg<ControllerSettings>(s)));
      },
      "plant_model"_a, "settings"_a, "the controller's own model (added mass and drag scaled)");
}

}  // namespace uvms::python
