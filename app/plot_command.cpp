// `uvms plot DIR [DIR2 ...] [--format png|pdf|svg] [--out OUTDIR] [--prefix PREFIX]` (design §8):
// figures like the paper's Figs. 5-9 from run directories. This side reads and checks every
// run's log.csv and summary.json, loads the run's model, computes the robot's geometry in Σ_I at
// the first and the last logged tick by forward kinematics, and hands it all to
// scripts/uvms_plot.py (matplotlib) as one small JSON file; the script knows no kinematics.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "json_output.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/error.hpp"
#include "uvms/model/state.hpp"
#include "uvms/scenario/run_log.hpp"

extern char** environ;

namespace uvms::app {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// the longest prefix: a file name has at most 255 bytes (NAME_MAX), the longest figure name
// (comparison_tips.png) and its temporary name's additions take fewer than 55
constexpr std::size_t kMaxPrefixBytes = 200;

constexpr const char* kNoMatplotlib =
    "uvms plot needs matplotlib: apt-get install python3-matplotlib (Debian's /usr/bin/python3 "
    "has Debian's packages)";

struct PlotOptions {
  std::vector<std::string> dirs;
  std::string format = "png";
  std::string out;
  std::string prefix;
};

// one run directory, read and checked
struct Run {
  fs::path dir;
  std::string log_path, summary_path;
  json summary;
  std::vector<std::string> header;
  std::vector<double> first, last;  // the first and the last data rows
  int rows = 0;
  // per column: the data row (0-based) of its first non-finite value (-1: none) and that value
  std::vector<int> first_bad_row;
  std::vector<double> first_bad_value;
  // the row before each row in which some column's first non-finite value lies: the last row
  // drawn if the figures stop there
  std::map<int, std::vector<double>> row_before;
};

// the most of a run's file uvms plot reads: a 40 s run's log.csv is about 1 MB
constexpr std::uintmax_t kMaxRunFileBytes = std::uintmax_t{512} << 20;

std::string read_text(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxRunFileBytes) {
    throw InputError(path, 0, "",
                     "is " + std::to_string(size) + " bytes, larger than the " +
                         std::to_string(kMaxRunFileBytes >> 20) + " MiB uvms plot reads");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", std::string("cannot read (") + std::strerror(errno) + ")");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? comma : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

// a number as `uvms run` writes it (%.17g, nan for an unfilled entry); nullopt if it is not one
std::optional<double> parse_number(std::string_view cell) {
  double x = 0.0;
  const char* end = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), end, x);
  if (ec != std::errc() || ptr != end || cell.empty()) return std::nullopt;
  return x;
}

// log.csv: a header of column names, then rows of as many numbers; keeps the first and last rows
void read_log(Run& run) {
  const std::string text = read_text(run.log_path);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      for (std::string_view c : split_cells(line)) run.header.emplace_back(c);
      if (run.header.front() != "t_s") {
        throw InputError(run.log_path, 1, "",
                         "not a log of `uvms run`: the header's first column is '" +
                             run.header.front().substr(0, 40) + "', expected t_s");
      }
      continue;
    }
    if (line.empty()) {
      throw InputError(run.log_path, line_no, "", "empty line inside the table");
    }
    const std::vector<std::string_view> cells = split_cells(line);
    if (cells.size() != run.header.size()) {
      throw InputError(run.log_path, line_no, "",
                       std::to_string(cells.size()) + " cells, but the header has " +
                           std::to_string(run.header.size()) + " columns");
    }
    std::vector<double> row(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> x = parse_number(cells[c]);
      if (!x) {
        throw InputError(run.log_path, line_no, "column " + run.header[c],
                         "'" + std::string(cells[c].substr(0, 40)) + "' is not a number");
      }
      row[c] = *x;
    }
    if (run.rows == 0) {
      run.first = row;
      run.first_bad_row.assign(row.size(), -1);
      run.first_bad_value.assign(row.size(), 0.0);
    }
    // a column's first nan or inf: remember the row before, where the figures may have to stop
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (std::isfinite(row[c]) || run.first_bad_row[c] >= 0) continue;
      run.first_bad_row[c] = run.rows;
      run.first_bad_value[c] = row[c];
      if (run.rows > 0 && !run.row_before.contains(run.rows)) run.row_before[run.rows] = run.last;
    }
    run.last = std::move(row);
    ++run.rows;
  }
  if (line_no == 0) throw InputError(run.log_path, 0, "", "empty file, expected a header row");
  if (run.rows == 0) throw InputError(run.log_path, 0, "", "no data rows after the header");
}

// summary.json as JSON; a syntax error is reported at its line, with a word on NaN and Infinity,
// which JSON does not have (`uvms run` writes null for a non-finite number)
json parse_summary(const std::string& path) {
  const std::string text = read_text(path);
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const std::size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
    const std::size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    // the token that failed, to recognise NaN and Infinity
    std::size_t token = at;
    while (token > 0 && std::isalpha(static_cast<unsigned char>(text[token - 1]))) --token;
    const std::string_view rest = std::string_view(text).substr(token);
    const bool non_finite = rest.starts_with("NaN") || rest.starts_with("nan") ||
                            rest.starts_with("Infinity") || rest.starts_with("inf");
    throw InputError(path, line, "",
                     "not valid JSON (column " + std::to_string(column) + ")" +
                         (non_finite ? ": JSON has no NaN or Infinity (`uvms run` writes null "
                                       "for a non-finite number)"
                                     : ""));
  } catch (const json::exception&) {
    // e.g. a number beyond a double's range: nlohmann gives no position
    throw InputError(path, 0, "",
                     "not valid JSON: a number beyond the range of a double, or another value "
                     "JSON cannot hold");
  }
}

Run read_run(const std::string& dir) {
  Run run;
  run.dir = dir;
  std::error_code ec;
  if (!fs::is_directory(run.dir, ec)) {
    throw InputError(dir, 0, "",
                     fs::exists(run.dir, ec) ? "not a directory (expected a run directory)"
                                             : "no such run directory");
  }
  run.log_path = (run.dir / "log.csv").string();
  run.summary_path = (run.dir / "summary.json").string();
  for (const std::string* p : {&run.log_path, &run.summary_path}) {
    if (!fs::is_regular_file(*p, ec)) {
      throw InputError(*p, 0, "", "missing (a run directory written by `uvms run` has it)");
    }
  }
  read_log(run);
  run.summary = parse_summary(run.summary_path);
  if (!run.summary.is_object()) {
    throw InputError(run.summary_path, 0, "", "not a JSON object (written by `uvms run`?)");
  }
  if (!run.summary.contains("bands") || !run.summary["bands"].is_object()) {
    throw InputError(run.summary_path, 0, "bands", "missing");
  }
  return run;
}

// the string at key `key` of `j`, or `fallback`
std::string string_at(const json& j, const char* key, const std::string& fallback = "") {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>()
                                                                : fallback;
}

// the run's model: a built-in name; a file relative to the scenario file (or to the current
// directory when an override gave it, as `uvms run` resolves it); otherwise the built-in robot,
// with a warning
Model load_run_model(const Run& run, std::string& model_name) {
  const json& settings = run.summary.value("settings", json());
  const std::string ref = string_at(settings, "model");
  const std::string source = string_at(settings, "source");
  if (ref.empty()) {
    model_name = "paper_uvms";
    return default_model();
  }
  const std::vector<std::string> builtins = builtin_model_names();
  fs::path path = ref;
  if (std::find(builtins.begin(), builtins.end(), ref) == builtins.end() && path.is_relative()) {
    bool from_override = false;
    if (settings.contains("overrides") && settings["overrides"].is_array()) {
      for (const json& o : settings["overrides"]) {
        std::string s = o.is_string() ? o.get<std::string>() : "";
        s.erase(std::remove(s.begin(), s.end(), ' '), s.end());
        from_override = from_override || s.rfind("model=", 0) == 0;
      }
    }
    if (!from_override && !source.empty() && !source.starts_with("<")) {
      path = fs::path(source).parent_path() / path;
    }
  }
  try {
    model_name = ref;
    return load_model(path.string());
  } catch (const InputError& e) {
    std::cerr << "uvms plot: warning: " << run.summary_path << ": cannot load the run's model "
              << "(" << e.what() << "); drawing the built-in paper_uvms\n";
    model_name = "paper_uvms";
    return default_model();
  }
}

// the last component of a directory path, also when it ends in '/' or is "."
std::string dir_name(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// the column index of `name` in the header, or -1
int find_column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

// what the script needs of one run: labels, bands, the columns per arm, the geometry
json describe_run(const Run& run) {
  std::string model_name;
  const Model model = load_run_model(run, model_name);

  // the columns `uvms run` writes for this model; the joint command unit from the header
  const RunLog rate(model, JointCommandUnit::kRate, 0.0, 1.0);
  const RunLog torque(model, JointCommandUnit::kTorque, 0.0, 1.0);
  const RunLog::Layout& l = rate.layout();
  const bool torque_mode = model.njoints() > 0 &&
                           find_column(run.header, rate.names()[l.cmd]) < 0 &&
                           find_column(run.header, torque.names()[l.cmd]) >= 0;
  const RunLog& names = torque_mode ? torque : rate;
  std::vector<int> drawn;  // every column a figure draws
  auto require = [&](int first, int count) {
    std::vector<int> out;
    for (int i = 0; i < count; ++i) {
      const std::string& name = names.names()[first + i];
      const int c = find_column(run.header, name);
      if (c < 0) {
        throw InputError(run.log_path, 1, "",
                         "missing column '" + name + "' (the columns `uvms run` writes for model " +
                             model_name + "; docs/scenario_format.md)");
      }
      out.push_back(c);
      drawn.push_back(c);
    }
    return out;
  };
  require(l.t, 1);
  require(l.thrust, 6);
  require(l.base_err, 6);
  const std::vector<int> base = require(l.base, 6);
  const std::vector<int> q = require(l.q, model.njoints());
  require(l.cmd, model.njoints());
  for (int a = 0; a < model.narms(); ++a) {
    require(l.tip_des[a], 3);
    require(l.tip[a], 3);
    require(l.tip_err[a], 3);
  }

  // a diverged run: the figures stop before the first nan or inf in a drawn column (the earliest
  // row, the leftmost column in it); nothing to draw if that is the first row
  const int t_col = find_column(run.header, "t_s");
  int rows = run.rows, bad_col = -1;
  for (int c : drawn) {
    const int r = run.first_bad_row[c];
    if (r >= 0 && (r < rows || (r == rows && c < bad_col))) {
      rows = r;
      bad_col = c;
    }
  }
  const std::vector<double>* last = &run.last;  // the last row drawn
  std::string cut_note;
  if (bad_col >= 0) {
    const double x = run.first_bad_value[bad_col];
    const std::string value = std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf";
    const int line = rows + 2;  // the header is line 1, data row 0 line 2
    if (rows == 0) {
      throw InputError(run.log_path, line, "column " + run.header[bad_col],
                       "'" + value + "' in the first data row: nothing finite to draw");
    }
    last = &run.row_before.at(rows);
    std::ostringstream t_last;
    t_last << (*last)[t_col];
    cut_note = " · up to t = " + t_last.str() + " s (diverged)";
    std::cerr << "uvms plot: warning: " << run.log_path << ":" << line << ": column "
              << run.header[bad_col] << ": " << value << ", the first non-finite value the figures "
              << "draw (the run diverged): drawing only what comes before it, " << rows << " of "
              << run.rows << " rows, t <= " << t_last.str() << " s\n";
  }

  // labels: "case1 · rac", "(torque)" in torque mode, then the other overrides
  const json& settings = run.summary.value("settings", json());
  const json controller = settings.is_object() ? settings.value("controller", json()) : json();
  const std::string type = string_at(controller, "type");
  const std::string joint_mode =
      controller.is_object() ? string_at(controller.value("rac", json()), "joint_mode") : "";
  // the scenario's name: `name` (scenario_to_json), `scenario` in runs written before
  std::string label_name = string_at(settings, "name");
  if (label_name.empty()) label_name = string_at(settings, "scenario");
  std::string label = label_name;
  if (label.empty()) label = dir_name(run.dir);
  if (!type.empty()) label += " · " + type;
  if (joint_mode == "torque") label += " (torque)";
  std::vector<std::string> extra;
  if (settings.is_object() && settings.contains("overrides") && settings["overrides"].is_array()) {
    for (const json& o : settings["overrides"]) {
      if (!o.is_string()) continue;
      std::string s = o.get<std::string>();
      std::string compact = s;
      compact.erase(std::remove(compact.begin(), compact.end(), ' '), compact.end());
      const bool in_label = compact.rfind("controller.type=", 0) == 0 ||
                            compact.rfind("controller.rac.joint_mode=", 0) == 0;
      if (!in_label) extra.push_back(s);
    }
  }
  std::string with_overrides = label;
  for (const std::string& o : extra) with_overrides += " · " + o;
  with_overrides += cut_note;
  const std::string controller_name = type == "rac"         ? "resolved acceleration control"
                                      : type == "kinematic" ? "kinematic baseline"
                                                            : type;

  // the bands as numbers: anything else (null where `uvms run` had NaN, a string) is not stated
  json bands = json::object();
  for (const auto& [key, value] : run.summary["bands"].items()) {
    const bool number = value.is_number() && std::isfinite(value.get<double>());
    bands[key] = number ? value : json(nullptr);
  }

  json arms = json::array();
  for (int a = 0; a < model.narms(); ++a) {
    const Arm& arm = model.arms[a];
    json joints = json::array(), cmd = json::array();
    for (int j = arm.first_joint; j < arm.first_joint + arm.njoints; ++j) {
      joints.push_back(model.joints[j].name);
      cmd.push_back(names.names()[l.cmd + j]);
    }
    arms.push_back({{"name", arm.name},
                    {"tag", rate.arm_tag(a)},
                    {"joints", joints},
                    {"cmd_columns", cmd},
                    {"tip_des_columns", json::array()},
                    {"tip_columns", json::array()},
                    {"tip_err_columns", json::array()}});
    for (int i = 0; i < 3; ++i) {
      arms.back()["tip_des_columns"].push_back(names.names()[l.tip_des[a] + i]);
      arms.back()["tip_columns"].push_back(names.names()[l.tip[a] + i]);
      arms.back()["tip_err_columns"].push_back(names.names()[l.tip_err[a] + i]);
    }
  }

  // the robot in Σ_I at the first and the last tick: vehicle box corners, every link's cylinder
  // from its joint point to its end, the end-tips
  Data data(model);
  State state(model);
  const Vec3 half = 0.5 * model.bodies[0].box;
  json frames = json::array();
  for (const std::vector<double>* row : {&run.first, last}) {
    const std::vector<double>& v = *row;
    state.r0 = Vec3(v[base[0]], v[base[1]], v[base[2]]);
    state.q0 = Eigen::Quaterniond(rpy_to_matrix(Vec3(v[base[3]], v[base[4]], v[base[5]])));
    for (int j = 0; j < model.njoints(); ++j) state.phi[j] = v[q[j]];
    forward_kinematics(model, data, state);
    json corners = json::array();
    for (int k = 0; k < 8; ++k) {
      const Vec3 c((k & 1) ? half.x() : -half.x(), (k & 2) ? half.y() : -half.y(),
                   (k & 4) ? half.z() : -half.z());
      corners.push_back(json_vector(Vec3(data.bodies[0].p + data.bodies[0].R * c)));
    }
    json links = json::array();
    for (int b = 1; b < model.nbodies(); ++b) {
      const BodyData& d = data.bodies[b];
      links.push_back({{"name", model.bodies[b].name},
                       {"arm", model.bodies[b].arm},
                       {"start", json_vector(d.p)},
                       {"end", json_vector(Vec3(d.p + d.R * model.bodies[b].tip))}});
    }
    json tips = json::array();
    for (int a = 0; a < model.narms(); ++a) tips.push_back(json_vector(data.tip_position[a]));
    frames.push_back({{"t_s", v[t_col]},
                      {"base_position", json_vector(state.r0)},
                      {"box_corners", corners},
                      {"links", links},
                      {"tips", tips}});
  }

  return {{"dir", run.dir.string()},
          {"log", run.log_path},
          {"summary", run.summary_path},
          {"rows", rows},  // the rows to draw: all, or those before the first non-finite one
          {"rows_in_log", run.rows},
          {"model", model_name},
          {"scenario", label_name},
          {"label", with_overrides},
          {"title", with_overrides + (controller_name.empty() ? "" : " — " + controller_name)},
          {"cmd_unit", torque_mode ? "N m" : "rad/s"},
          {"bands", bands},
          {"arms", arms},
          {"geometry", {{"box_edges_m", json_vector(model.bodies[0].box)}, {"frames", frames}}}};
}

// runs argv (argv[0] looked up on PATH if it has no '/'); stdout and stderr go to /dev/null when
// `quiet`; returns the exit code, or -1 if it could not be started or did not exit normally
int run_process(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// the first of $UVMS_PYTHON, /usr/bin/python3, python3 (PATH) that imports matplotlib
std::string find_python() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("UVMS_PYTHON"); env && *env) candidates.emplace_back(env);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  std::string tried;
  for (const std::string& python : candidates) {
    if (run_process({python, "-c", "import matplotlib"}, true) == 0) return python;
    tried += (tried.empty() ? "" : ", ") + python;
  }
  throw std::runtime_error(std::string(kNoMatplotlib) + "; tried " + tried);
}

// the plot script: $UVMS_PLOT_SCRIPT if set (it must exist: no other script is taken in its
// place), else the first that exists of the installed one beside the tool (<bin>/../share/uvms)
// and the one in the source tree this tool was configured from (UVMS_SOURCE_PLOT_SCRIPT, fixed
// by CMake, so that a build directory anywhere finds it)
std::string find_script() {
  std::error_code ec;
  if (const char* env = std::getenv("UVMS_PLOT_SCRIPT"); env && *env) {
    if (fs::is_regular_file(env, ec)) return fs::weakly_canonical(env, ec).string();
    throw std::runtime_error(std::string("UVMS_PLOT_SCRIPT=") + env +
                             ": no such file (it must name the plot script uvms_plot.py; unset "
                             "it to use the installed one)");
  }
  std::vector<fs::path> candidates;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path() / ".." / "share" / "uvms" / "uvms_plot.py");
#ifdef UVMS_SOURCE_PLOT_SCRIPT
  candidates.emplace_back(UVMS_SOURCE_PLOT_SCRIPT);
#endif
  std::string tried;
  for (const fs::path& p : candidates) {
    if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec).string();
    tried += (tried.empty() ? "" : ", ") + p.lexically_normal().string();
  }
  throw std::runtime_error("cannot find the plot script uvms_plot.py; tried " + tried +
                           " (set UVMS_PLOT_SCRIPT to its path)");
}

// --prefix is a plain file-name prefix: the figures go into the output directory and nowhere
// else, so no directory separator, no NUL byte, not "." or ".." (nor only dots), and short
// enough that the longest figure name (and its temporary name) stays a valid file name
void check_prefix(const std::string& prefix) {
  const std::string shown = prefix.size() > 40 ? prefix.substr(0, 40) + "... (" +
                                                     std::to_string(prefix.size()) + " bytes)"
                                               : prefix;
  std::string what;
  if (prefix.find('/') != std::string::npos || prefix.find('\\') != std::string::npos) {
    what = "contains a directory separator";
  } else if (prefix.find('\0') != std::string::npos) {
    what = "contains a NUL byte";
  } else if (!prefix.empty() && prefix.find_first_not_of('.') == std::string::npos) {
    what = "is only dots";
  } else if (prefix.size() > kMaxPrefixBytes) {
    what = "is longer than " + std::to_string(kMaxPrefixBytes) + " bytes";
  }
  if (what.empty()) return;
  std::string printable;
  for (char c : shown) {
    if (c == '\0') {
      printable += "\\0";
    } else {
      printable += static_cast<unsigned char>(c) < 0x20 ? '?' : c;
    }
  }
  throw InputError("--prefix", 0, "",
                   "'" + printable + "' " + what +
                       ": it must be a plain file-name prefix (no '/', '\\' or NUL byte, not "
                       "only dots, at most " +
                       std::to_string(kMaxPrefixBytes) +
                       " bytes); the figures go into --out, give the directory there");
}

// a temporary file removed when it goes out of scope
class TempFile {
 public:
  explicit TempFile(const std::string& text) {
    std::string pattern = (fs::temp_directory_path() / "uvms_plot_XXXXXX.json").string();
    const int fd = mkstemps(pattern.data(), 5);
    if (fd < 0) throw std::runtime_error("cannot create a temporary file: " + pattern);
    close(fd);
    path_ = pattern;
    std::ofstream out(path_, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path_);
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void plot(const PlotOptions& opt) {
  // every input is checked before anything runs
  check_prefix(opt.prefix);
  std::vector<Run> runs;
  for (const std::string& dir : opt.dirs) runs.push_back(read_run(dir));
  if (runs.size() > 1 && opt.out.empty()) {
    throw InputError("--out", 0, "",
                     "comparing " + std::to_string(runs.size()) +
                         " runs needs --out OUTDIR for the comparison figures");
  }
  json job = {{"format", opt.format}, {"runs", json::array()}};
  for (const Run& run : runs) job["runs"].push_back(describe_run(run));

  const std::string script = find_script();
  const std::string python = find_python();
  const std::string out = opt.out.empty() ? opt.dirs.front() : opt.out;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error("cannot create " + out + ": " + ec.message());

  const TempFile geometry(job.dump(1));
  std::vector<std::string> args = {python, script,     "--geometry", geometry.path(), "--out",
                                   out,    "--format", opt.format,   "--prefix",      opt.prefix};
  for (const std::string& dir : opt.dirs) args.push_back(dir);
  const int code = run_process(args, false);
  if (code != 0) {
    throw std::runtime_error(
        "the plot script failed (" +
        (code < 0 ? std::string("did not run") : "exit " + std::to_string(code)) + "): " + python +
        " " + script);
  }
}

}  // namespace

void add_plot(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "plot", "Figures like the paper's (Figs. 5-9) from run directories; several: comparisons");
  auto opt = std::make_shared<PlotOptions>();
  cmd->add_option("DIR", opt->dirs, "Run directories written by `uvms run` (log.csv, summary.json)")
      ->required();
  cmd->add_option("--format", opt->format, "Image format")
      ->check(CLI::IsMember({"png", "pdf", "svg"}))
      ->capture_default_str();
  cmd->add_option("--out", opt->out,
                  "Output directory (default with one DIR: DIR; required with several)");
  cmd->add_option("--prefix", opt->prefix,
                  "Prefix of the figure file names (e.g. case1_rac_): a plain file-name prefix, "
                  "no '/'");
  cmd->callback([opt]() { plot(*opt); });
}

}  // namespace uvms::app
