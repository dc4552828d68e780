// `uvms run [SCENARIO] [--out DIR] [--set KEY=VALUE]...` (design §8): runs a scenario, writes
// DIR/log.csv and DIR/summary.json, and prints the metrics beside the paper's bands. A missed
// band is a result, not an error: the exit code is 0 unless the scenario is invalid.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "uvms/scenario/csv_stream.hpp"
#include "uvms/scenario/runner.hpp"
#include "uvms/scenario/scenario.hpp"

namespace uvms::app {
namespace {

struct RunOptions {
  std::string scenario = "case1";
  std::string out;
  std::vector<std::string> overrides;
  bool quiet = false;
};

const char* name_of(ControllerSettings::Type t) {
  return t == ControllerSettings::Type::kRac ? "rac" : "kinematic";
}

// the settings that shape the result, for summary.json
nlohmann::json settings_json(const Scenario& sc, const RunOptions& opt) {
  const ControllerSettings& c = sc.controller;
  const RacSettings& r = c.rac;
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["source"] = sc.source;
  j["model"] = sc.model_ref;
  j["overrides"] = opt.overrides;
  j["duration_s"] = sc.duration;
  j["step_s"] = sc.step;
  j["integrator"] = std::string(integrator_name(sc.integrator));
  j["seed"] = sc.seed;
  j["current_m_s"] = {sc.current.x(), sc.current.y(), sc.current.z()};
  j["controller"] = {
      {"type", name_of(c.type)},    {"period_s", c.period},
      {"delay_s", c.delay},         {"added_mass_scale", c.added_mass_scale},
      {"drag_scale", c.drag_scale},
  };
  if (c.type == ControllerSettings::Type::kRac) {
    j["controller"]["rac"] = {
        {"sdot_estimator",
         r.sdot_estimator == RacSettings::SdotEstimator::kModel ? "model" : "momentum_difference"},
        {"momentum_filter_hz", r.momentum_filter_hz},
        {"wdot_term", r.wdot_term},
        {"sr_threshold", r.sr_threshold},
        {"sr_damping", r.sr_damping},
        {"clamp_base", r.clamp_base},
        {"joint_mode", r.joint_mode == RacSettings::JointMode::kVelocity ? "velocity" : "torque"},
        {"gamma", std::vector<double>(r.gamma.data(), r.gamma.data() + r.gamma.size())},
        {"lambda", std::vector<double>(r.lambda.data(), r.lambda.data() + r.lambda.size())},
        {"task_weights",
         std::vector<double>(r.task_weights.data(), r.task_weights.data() + r.task_weights.size())},
    };
  } else {
    const KinematicSettings& k = c.kinematic;
    j["controller"]["kinematic"] = {
        {"kp", std::vector<double>(k.kp.data(), k.kp.data() + 6)},
        {"kd", std::vector<double>(k.kd.data(), k.kd.data() + 6)},
        {"joint_gain", k.joint_gain},
    };
  }
  const SensorSettings& s = sc.sensors;
  j["sensors"] = {{"tracker_rate_hz", s.tracker_rate_hz},
                  {"tracker_latency_s", s.tracker_latency},
                  {"position_noise_m", s.position_noise},
                  {"attitude_noise_rad", s.attitude_noise},
                  {"encoder_resolution_rad", s.encoder_resolution},
                  {"velocity_filter_hz", s.velocity_filter_hz}};
  const ActuatorSettings& a = sc.actuators;
  j["actuators"] = {{"thruster_time_constant_s", a.thruster_time_constant},
                    {"dead_band", a.dead_band == ActuatorSettings::DeadBand::kNearest ? "nearest"
                                  : a.dead_band == ActuatorSettings::DeadBand::kZero  ? "zero"
                                                                                      : "edge"},
                    {"servo_bandwidth_hz", a.servo_bandwidth_hz},
                    {"servo_integral_hz", a.servo_integral_hz}};
  return j;
}

void run(const RunOptions& opt) {
  const Scenario sc = load_scenario(opt.scenario, opt.overrides);
  const std::string out = opt.out.empty() ? "runs/" + sc.name : opt.out;
  std::filesystem::create_directories(out);

  if (!opt.quiet) {
    std::cerr << "uvms run: " << sc.name << " (" << sc.source << "), controller "
              << name_of(sc.controller.type) << ", " << sc.duration << " s\n";
  }
  // progress on a terminal only: a line rewritten in place
  const bool show_progress = !opt.quiet && isatty(fileno(stderr));
  const auto start = std::chrono::steady_clock::now();
  // log.csv is written while the run goes on, by a thread of its own
  std::unique_ptr<CsvStream> csv;
  const RunLog log = run_scenario(
      sc,
      [&](double t) {
        if (show_progress) std::fprintf(stderr, "\r  t = %5.1f / %.1f s", t, sc.duration);
      },
      [&](const RunLog& l, int row) {
        if (!csv) csv = std::make_unique<CsvStream>(out + "/log.csv", l.names());
        csv->push(l.row(row));
      });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (show_progress) std::fprintf(stderr, "\r  t = %5.1f / %.1f s\n", sc.duration, sc.duration);

  if (csv) {
    csv->finish();
  } else {
    log.write_csv(out + "/log.csv");
  }
  const RunSummary summary = log.summarize(sc.bands, settings_json(sc, opt).dump());
  summary.write_json(out + "/summary.json");

  std::cout << sc.name << ": "
            << (sc.controller.type == ControllerSettings::Type::kRac
                    ? "resolved acceleration control"
                    : "kinematic baseline")
            << (opt.overrides.empty() ? "" : " with overrides");
  for (const std::string& o : opt.overrides) std::cout << " " << o;
  std::cout << "\n";
  summary.print_table(std::cout);
  std::printf(
      "wrote %s/log.csv (%d rows) and %s/summary.json; %.3f s of computing, %.0fx real time\n",
      out.c_str(), log.rows(), out.c_str(), wall, sc.duration / wall);
}

}  // namespace

void add_run(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "run", "Run a scenario (file or built-in case1, case2); write log.csv and summary.json");
  auto opt = std::make_shared<RunOptions>();
  cmd->add_option("SCENARIO", opt->scenario, "Scenario file (YAML) or built-in name")
      ->capture_default_str();
  cmd->add_option("--out", opt->out, "Output directory (default: runs/<scenario name>)");
  cmd->add_option("--set", opt->overrides,
                  "Override a scenario value, KEY=VALUE (e.g. controller.rac.wdot_term=false)")
      ->expected(1)
      ->take_all();
  cmd->add_flag("--quiet", opt->quiet, "No progress on standard error");
  cmd->callback([opt]() { run(*opt); });
}

}  // namespace uvms::app
