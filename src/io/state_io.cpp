// State files (JSON) for `uvms dynamics --state` (design §8): q = (r_0, ^I R_0, φ) and
// ζ = [ṙ_0; ω_0; φ̇] (eq. 15), with an optional input u.
#include "uvms/io/state_io.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "../model/checks.hpp"
#include "text_file.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/error.hpp"
#include "yaml_document.hpp"

namespace uvms {

namespace {

using nlohmann::json;

constexpr double kUnitTolerance = 1e-6;  // |‖q‖ − 1| allowed for the quaternion
constexpr double kDegToRad = std::numbers::pi / 180.0;

// 1-based line of the position `byte` (1-based, as nlohmann reports it) in `text`
int line_at(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
}

// the top-level keys of a JSON object in order of appearance, duplicates kept, with their lines
// (nlohmann::json keeps no positions, and keeps only the last of duplicate keys)
std::vector<std::pair<std::string, int>> top_level_keys(std::string_view text) {
  std::vector<std::pair<std::string, int>> keys;
  int depth = 0;
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      --depth;
    } else if (c == '"') {
      // a string; it is a key if a ':' follows
      const std::size_t start = i + 1;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\') ++i;
      }
      const std::string_view s = text.substr(start, std::min(i, text.size()) - start);
      std::size_t k = i + 1;
      while (k < text.size() &&
             (text[k] == ' ' || text[k] == '\t' || text[k] == '\r' || text[k] == '\n')) {
        ++k;
      }
      if (depth == 1 && k < text.size() && text[k] == ':') keys.emplace_back(s, line);
    }
  }
  return keys;
}

std::string describe(const json& j) {
  if (j.is_string()) return "the string \"" + detail::brief(j.get<std::string>()) + "\"";
  if (j.is_array()) return "an array of " + std::to_string(j.size());
  return std::string(j.is_object() ? "an " : "a ") + j.type_name();
}

/// Reads the keys of one state object; errors name the source, the key and its line.
class StateReader {
 public:
  StateReader(const std::string& source, std::string_view text, const json& root)
      : source_(source), root_(root), keys_(top_level_keys(text)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_, line(key), key, what);
  }

  /// Checks that every key is in `allowed` and given once.
  void require_keys(std::initializer_list<const char*> allowed) const {
    std::string list;
    for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
    for (const auto& item : root_.items()) {
      const std::string& key = item.key();
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
        fail(key, "unknown key (allowed: " + list + ")");
      }
    }
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      for (std::size_t k = 0; k < i; ++k) {
        if (keys_[k].first == keys_[i].first) {
          throw InputError(
              source_, keys_[i].second, keys_[i].first,
              "duplicate key (first given at line " + std::to_string(keys_[k].second) + ")");
        }
      }
    }
  }

  bool has(const std::string& key) const { return root_.contains(key); }

  /// Exactly one of `keys` must be given; returns it.
  std::string one_of(std::initializer_list<const char*> keys) const {
    std::vector<std::string> given;
    std::string list;
    for (const char* key : keys) {
      list += (list.empty() ? "" : ", ") + std::string(key);
      if (has(key)) given.emplace_back(key);
    }
    if (given.empty()) fail(*keys.begin(), "missing required key (give one of " + list + ")");
    if (given.size() > 1) fail(given[1], "give only one of " + list);
    return given[0];
  }

  /// The array under the required `key`, of n finite numbers; scaled by `scale`.
  Eigen::VectorXd read_vector(const std::string& key, int n, double scale = 1.0) const {
    if (!has(key)) fail(key, "missing required key");
    const json& j = root_.at(key);
    if (!j.is_array() || static_cast<int>(j.size()) != n) {
      fail(key, "expected an array of " + std::to_string(n) + " numbers, got " + describe(j));
    }
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
      const std::string at = key + "[" + std::to_string(i) + "]";
      if (!j[i].is_number()) fail(at, "expected a number, got " + describe(j[i]));
      v[i] = j[i].get<double>();
      if (!std::isfinite(v[i])) fail(at, "must be a finite number");
      if (std::abs(v[i]) > detail::kMaxInputMagnitude) {
        fail(at, "magnitude " + detail::format_number(v[i]) + " beyond the limit of " +
                     detail::format_number(detail::kMaxInputMagnitude) + " for input numbers");
      }
    }
    return v * scale;
  }

 private:
  // line of a top-level key or of the top-level key of `key[i]`; 0 if not found
  int line(const std::string& key) const {
    const std::string top = key.substr(0, key.find('['));
    for (const auto& [k, l] : keys_) {
      if (k == top) return l;
    }
    return 0;
  }

  const std::string& source_;
  const json& root_;
  std::vector<std::pair<std::string, int>> keys_;
};

// the JSON document of `text`; syntax errors name the source and the line, never a library's
// text, and quote at most a short piece of the input
json parse_json(std::string_view json_text, const std::string& source) {
  try {
    return json::parse(json_text);
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    if (const auto pos = what.find("] "); what.starts_with("[json.exception") && pos != what.npos) {
      what = what.substr(pos + 2);
    }
    // the token nlohmann quotes ("last read: '...'") may be long: quote a short piece of it
    if (const auto last = what.find("last read: '"); last != what.npos) {
      const std::size_t from = last + 12, to = what.rfind('\'');
      if (to != what.npos && to >= from) {
        what = what.substr(0, from) + detail::brief(what.substr(from, to - from)) + "'";
      }
    }
    throw InputError(source, line_at(json_text, e.byte), "", "JSON syntax error: " + what);
  } catch (const json::exception& e) {
    // e.g. "number overflow parsing '1e999'": no position, so find the quoted token
    const std::string what = e.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = what.rfind('\'');
    int line = 0;
    std::string token;
    if (open != what.npos && close > open) {
      token = what.substr(open + 1, close - open - 1);
      const std::size_t at = json_text.find(token);
      if (at != json_text.npos) line = line_at(json_text, at + 1);
    }
    throw InputError(source, line, "",
                     "bad number '" + detail::brief(token) + "' (beyond the range of a double)");
  }
}

}  // namespace

State parse_state(std::string_view json_text, const std::string& source, const Model& model,
                  Eigen::VectorXd* u_out) {
  // syntax
  const json root = parse_json(json_text, source);
  if (!root.is_object()) {
    throw InputError(source, 1, "", "expected a JSON object, got " + describe(root));
  }

  // keys
  const StateReader r(source, json_text, root);
  r.require_keys({"base_position", "base_quaternion", "base_rpy", "base_rpy_deg", "joint_angles",
                  "joint_angles_deg", "joint_velocities", "base_velocity", "u"});
  const int nj = model.njoints();
  State state;
  state.r0 = r.read_vector("base_position", 3);

  // attitude: a unit quaternion [w, x, y, z] or roll-pitch-yaw
  const std::string attitude = r.one_of({"base_quaternion", "base_rpy", "base_rpy_deg"});
  if (attitude == "base_quaternion") {
    const Eigen::Vector4d q = r.read_vector(attitude, 4);
    if (std::abs(q.norm() - 1.0) > kUnitTolerance) {
      r.fail(attitude, "must be a unit quaternion, has norm " + detail::format_number(q.norm()));
    }
    state.q0 = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  } else {
    const Vec3 rpy = r.read_vector(attitude, 3, attitude == "base_rpy_deg" ? kDegToRad : 1.0);
    state.q0 = Eigen::Quaterniond(rpy_to_matrix(rpy));
  }

  // joints and velocities
  const std::string angles = r.one_of({"joint_angles", "joint_angles_deg"});
  state.phi = r.read_vector(angles, nj, angles == "joint_angles_deg" ? kDegToRad : 1.0);
  state.zeta.resize(6 + nj);
  state.zeta.head<6>() = r.read_vector("base_velocity", 6);
  state.zeta.tail(nj) = r.read_vector("joint_velocities", nj);

  // input
  if (r.has("u")) {
    const Eigen::VectorXd u = r.read_vector("u", 6 + nj);
    if (u_out) *u_out = u;
  } else if (u_out) {
    *u_out = Eigen::VectorXd::Zero(6 + nj);
  }
  return state;
}

State load_state(const std::string& path, const Model& model, Eigen::VectorXd* u_out) {
  return parse_state(detail::read_text_file(path, "state file"), path, model, u_out);
}

Eigen::VectorXd parse_input(std::string_view json_text, const std::string& source,
                            const Model& model) {
  const json root = parse_json(json_text, source);
  const int nv = model.nv();
  // a bare array, or an object with the one key u
  const json wrapped = root.is_object() ? root : json{{"u", root}};
  const StateReader r(source, root.is_object() ? json_text : std::string_view(), wrapped);
  r.require_keys({"u"});
  return r.read_vector("u", nv);
}

Eigen::VectorXd load_input(const std::string& path, const Model& model) {
  return parse_input(detail::read_text_file(path, "u file"), path, model);
}

}  // namespace uvms
