// Scenarios and runs: uvms.load_scenario, and uvms._run, which runs a scenario in the C++ runner
// with its own controller, a built-in one, or one written in Python, and returns the RunResult
// (the log's columns as NumPy views, the summary, and save(), which writes the files uvms run
// writes).
#include <nanobind/stl/string.h>
#include <nanobind/stl/unique_ptr.h>
#include <nanobind/stl/vector.h>

#include <atomic>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bind_control.hpp"
#include "common.hpp"
#include "uvms/scenario/run_files.hpp"
#include "uvms/scenario/run_log.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

// a finished run: the log (every row), its summary and, when a Python controller raised or
// Ctrl-C stopped the run, what was raised
struct RunResult {
  RunLog log;
  RunSummary summary;
  std::string name;
  nb::object error;
};

RunResult run(const Scenario& sc, nb::handle controller, bool progress) {
  const bool torque = sc.controller.type == ControllerSettings::Type::kRac &&
                      sc.controller.rac.joint_mode == RacSettings::JointMode::kTorque;
  std::unique_ptr<Controller> own;
  std::unique_ptr<PythonController> python;
  Controller* c = nullptr;
  if (controller.is_none()) {
    own = make_controller(sc);
    c = own.get();
  } else if (nb::try_cast(controller, c) && c != nullptr) {
    // a built-in controller, called directly
  } else if (nb::hasattr(controller, "tick")) {
    python =
        std::make_unique<PythonController>(controller.attr("tick"), sc.model.njoints(),
                                           static_cast<int>(sc.model.thrusters.size()), torque);
    c = python.get();
  } else {
    throw nb::type_error(("uvms.run: controller must be a uvms.Controller (a tick(k, t, "
                          "measurement) method), a built-in controller or None, got a " +
                          nb::cast<std::string>(nb::type_name(controller.type())))
                             .c_str());
  }
  // Ctrl-C: Python's signal handler only sets a flag; look at it every few ticks
  std::atomic<bool> stop{false};
  nb::object interrupt;
  const double duration = sc.duration;
  auto on_progress = [&](double t) {
    nb::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupt = take_raised_exception();
      stop = true;
    }
    if (progress) PySys_WriteStderr("\r  t = %5.1f / %.1f s", t, duration);
  };
  RunResult r{[&] {
                nb::gil_scoped_release release;
                return run_scenario(sc, *c, on_progress, {}, RunLog::Rows::kAll, &stop);
              }(),
              RunSummary{}, sc.name, nb::none()};
  if (progress) PySys_WriteStderr("\n");
  r.summary = r.log.summarize(sc.bands, scenario_to_json(sc));
  if (python && !python->error().is_none()) r.error = python->error();
  if (interrupt.is_valid()) r.error = interrupt;
  return r;
}

nb::object json_loads(const std::string& text) {
  return nb::module_::import_("json").attr("loads")(text);
}

}  // namespace

void bind_scenario(nb::module_& m) {
  nb::class_<Bands>(m, "Bands", "The paper's bands; a negative value: not stated")
      .def(nb::init<>())
      .def_rw("base_position", &Bands::base_position)
      .def_rw("base_attitude", &Bands::base_attitude)
      .def_rw("tip_position", &Bands::tip_position)
      .def_rw("tip_position_late", &Bands::tip_position_late)
      .def_rw("late_after", &Bands::late_after);

  nb::class_<Scenario>(m, "Scenario",
                       "A whole experiment (docs/scenario_format.md): load one with "
                       "uvms.load_scenario(name_or_path, overrides). Its settings are read-only "
                       "here (give overrides to change them), except `model` and `seed`.")
      .def_ro("name", &Scenario::name)
      .def_ro("description", &Scenario::description)
      .def_ro("source", &Scenario::source)
      .def_prop_rw(
          "model", [](const Scenario& s) { return PyModel(s.model); },
          [](Scenario& s, const PyModel& model) {
            validate(model);
            if (model.thrusters.empty() || model.njoints() != s.model.njoints() ||
                model.narms() != s.model.narms()) {
              throw nb::value_error(
                  "Scenario.model: the new model must have thrusters and the scenario's arms "
                  "and joints (its initial state and trajectories are sized for them)");
            }
            s.model = model;
            s.model.environment.current = s.current;  // as the loader does
          },
          "the plant's model, from which the scenario's own controller also builds its model "
          "(make_controller, controller_model): a copy; assign a model of the same arms and "
          "joints, whose current becomes the scenario's. To give the plant a model the "
          "controller does not know, run with a controller made before the assignment")
      .def_rw("seed", &Scenario::seed, "every random number comes from it")
      .def_ro("duration", &Scenario::duration, "s")
      .def_ro("step", &Scenario::step, "h, s")
      .def_prop_ro("integrator",
                   [](const Scenario& s) { return std::string(integrator_name(s.integrator)); })
      .def_ro("current", &Scenario::current, "Σ_I, m/s")
      .def_ro("base_position", &Scenario::base_position)
      .def_ro("base_rpy", &Scenario::base_rpy)
      .def_ro("joint_angles", &Scenario::joint_angles)
      .def_prop_ro("trajectory", [](const Scenario& s) { return s.trajectory; })
      .def_prop_ro("controller", [](const Scenario& s) { return s.controller; })
      .def_prop_ro("actuators", [](const Scenario& s) { return s.actuators; })
      .def_prop_ro("sensors", [](const Scenario& s) { return s.sensors; })
      .def_prop_ro("bands", [](const Scenario& s) { return s.bands; })
      .def_ro("warnings", &Scenario::warnings)
      .def_ro("overrides", &Scenario::overrides)
      .def(
          "settings", [](const Scenario& s) { return json_loads(scenario_to_json(s)); },
          "every setting as it runs (summary.json's `settings`), as a dict")
      .def(
          "initial_state", [](const Scenario& s) { return initial_state(s); },
          "the plant's state at t = 0")
      .def(
          "tip_trajectory", [](const Scenario& s) { return tip_trajectory(s); },
          "the end-tips' desired paths")
      .def(
          "make_controller", [](const Scenario& s) { return make_controller(s); },
          "the scenario's built-in controller (RacController or KinematicController)");

  m.def(
      "_load_scenario",
      [](const std::string& name_or_path, const std::vector<std::string>& overrides) {
        return load_scenario(name_or_path, overrides);
      },
      "name_or_path"_a, "overrides"_a);
  m.def("builtin_scenario_names", &builtin_scenario_names);

  nb::class_<RunResult>(m, "RunResult", "A finished run: log, summary, files")
      .def_ro("name", &RunResult::name, "the scenario's name")
      .def_prop_ro("columns", [](const RunResult& r) { return r.log.names(); })
      .def_prop_ro("rows", [](const RunResult& r) { return r.log.rows(); })
      .def_prop_ro(
          "array",
          [](nb::handle self) {
            RunResult& r = nb::cast<RunResult&>(self);
            const std::size_t shape[2] = {static_cast<std::size_t>(r.log.rows()),
                                          static_cast<std::size_t>(r.log.columns())};
            return nb::ndarray<nb::numpy, const double>(r.log.row(0), 2, shape, self).cast();
          },
          "the log, rows × columns (a read-only view)")
      .def_prop_ro(
          "summary", [](const RunResult& r) { return json_loads(r.summary.json()); },
          "summary.json as a dict")
      .def_prop_ro("summary_json", [](const RunResult& r) { return r.summary.json(); })
      .def_prop_ro(
          "passed", [](const RunResult& r) { return r.summary.passed(); }, "every stated band met")
      .def_prop_ro("completed", [](const RunResult& r) { return r.log.status().completed(); })
      .def(
          "_take_error",
          [](RunResult& r) {
            nb::object e = r.error;
            r.error = nb::none();  // no cycle result → error → traceback → frame → result
            return e;
          },
          "what a Python controller raised, or Ctrl-C, or None (handed over once)")
      .def(
          "table",
          [](const RunResult& r) {
            std::ostringstream out;
            r.summary.print_table(out);
            return out.str();
          },
          "the metrics beside the paper's bands, as uvms run prints them")
      .def(
          "save",
          [](const RunResult& r, const std::string& dir) {
            RunFiles files(dir);
            const bool partial = !r.log.status().completed();
            r.log.write_csv(files.log_temp());
            files.commit(r.summary.json(), partial);
            return nb::make_tuple(files.log_path(partial), files.summary_path(partial));
          },
          "dir"_a,
          "writes log.csv and summary.json (log.partial.csv and summary.partial.json for a run "
          "that stopped early) into dir, as uvms run does; returns their paths");

  m.def("_run", &run, "scenario"_a, "controller"_a = nb::none(), "progress"_a = false);
}

}  // namespace uvms::python
