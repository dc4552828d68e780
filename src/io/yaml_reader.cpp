// Strict YAML reading shared by the model and scenario loaders (src/io/yaml_reader.hpp).
#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

#include "../model/checks.hpp"
#include "uvms/model/error.hpp"

namespace uvms::detail {

namespace {

constexpr double kUnitTolerance = 1e-6;  // |‖n‖ − 1| allowed for axes and directions
constexpr double kDegToRad = std::numbers::pi / 180.0;

// `key` is `prefix` or lies below it (`prefix.x`, `prefix[i]`)
bool is_at_or_below(const std::string& key, const std::string& prefix) {
  if (!key.starts_with(prefix)) return false;
  return key.size() == prefix.size() || key[prefix.size()] == '.' || key[prefix.size()] == '[';
}

}  // namespace

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

int line_of(const YAML::Node& node, int fallback) {
  if (!node.IsDefined() || node.IsNull()) return fallback;
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

bool is_string(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size());
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    default:
      return "nothing (empty value)";
  }
}

std::string to_lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join_list(const std::vector<std::string>& items) {
  std::string list;
  for (const std::string& item : items) list += (list.empty() ? "" : ", ") + item;
  return list;
}

void Reader::fail(int line, const std::string& key, const std::string& what) const {
  // a value from an override: name the override, not the file
  if (overrides_) {
    const std::string* from = nullptr;
    std::size_t longest = 0;
    for (const auto& [path, text] : *overrides_) {
      if (is_at_or_below(key, path) && (from == nullptr || path.size() >= longest)) {
        from = &text;
        longest = path.size();
      }
    }
    if (from) throw InputError("--set", 0, key, what + " (from --set " + *from + ")");
  }
  throw InputError(source_, line, key, what);
}

void Reader::require_keys(const Field& f, std::initializer_list<const char*> allowed) const {
  require_keys(f, std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

void Reader::require_keys(const Field& f, const std::vector<std::string>& allowed) const {
  require_keys(f, std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

void Reader::require_keys(const Field& f, const std::vector<std::string_view>& allowed) const {
  std::string list;
  for (std::string_view key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
  if (!f.node.IsMap()) fail(f, "expected a map (keys " + list + "), got " + describe(f.node));
  std::map<std::string, int> seen;
  for (const auto& kv : f.node) {
    const int line = line_of(kv.first, f.line);
    if (!kv.first.IsScalar()) fail(line, f.path, "a key must be a plain name");
    const std::string& key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      fail(line, join(f.path, key), "unknown key (allowed here: " + list + ")");
    }
    if (auto [it, fresh] = seen.emplace(key, line); !fresh) {
      fail(line, join(f.path, key),
           "duplicate key (first given at line " + std::to_string(it->second) + ")");
    }
  }
}

std::optional<Field> Reader::find(const Field& f, const std::string& key) const {
  for (const auto& kv : f.node) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) {
      return Field{kv.second, join(f.path, key), line_of(kv.first, f.line)};
    }
  }
  return std::nullopt;
}

std::vector<Field> Reader::elements(const Field& f) const {
  if (!f.node.IsSequence()) fail(f, "expected a list, got " + describe(f.node));
  std::vector<Field> out;
  for (std::size_t i = 0; i < f.node.size(); ++i) {
    const YAML::Node element = f.node[i];
    out.push_back({element, f.path + "[" + std::to_string(i) + "]", line_of(element, f.line)});
  }
  return out;
}

double Reader::read_number(const Field& f, Sign sign) const {
  if (!f.node.IsScalar()) fail(f, "expected a number, got " + describe(f.node));
  const std::string& text = f.node.Scalar();
  if (is_string(f.node)) fail(f, "expected a number, got the string \"" + text + "\"");
  const std::string lower = to_lower(text);
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf") {
    fail(f, "must be a finite number, got " + text);
  }
  double x = 0.0;
  // from_chars takes no leading '+', which YAML allows
  const bool plus = text.starts_with('+') && text.size() > 1 && text[1] != '-' && text[1] != '+';
  const char* begin = text.data() + (plus ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec == std::errc::result_out_of_range) fail(f, "number out of range: " + text);
  if (ec != std::errc() || ptr != end) {
    fail(f, "expected a number, got '" + text + "'");
  }
  if (!std::isfinite(x)) fail(f, "must be a finite number, got " + text);
  if (sign == Sign::kPositive && !(x > 0.0)) fail(f, "must be > 0, got " + text);
  if (sign == Sign::kNonNegative && x < 0.0) fail(f, "must be >= 0, got " + text);
  return x;
}

std::uint64_t Reader::read_uint64(const Field& f) const {
  if (!f.node.IsScalar() || is_string(f.node)) {
    fail(f, "expected a non-negative integer, got " + describe(f.node));
  }
  const std::string& text = f.node.Scalar();
  const bool plus = text.starts_with('+');
  const char* begin = text.data() + (plus ? 1 : 0);
  const char* end = text.data() + text.size();
  std::uint64_t n = 0;
  const bool digits = begin != end && std::all_of(begin, end, [](char c) {
                        return std::isdigit(static_cast<unsigned char>(c));
                      });
  if (!digits) fail(f, "expected a non-negative integer, got '" + text + "'");
  const auto [ptr, ec] = std::from_chars(begin, end, n);
  if (ec == std::errc::result_out_of_range) fail(f, "integer out of range (64 bits): " + text);
  if (ec != std::errc() || ptr != end) {
    fail(f, "expected a non-negative integer, got '" + text + "'");
  }
  return n;
}

bool Reader::read_bool(const Field& f) const {
  if (f.node.IsScalar() && !is_string(f.node)) {
    const std::string lower = to_lower(f.node.Scalar());
    if (lower == "true") return true;
    if (lower == "false") return false;
  }
  fail(f, "expected true or false, got " + describe(f.node));
}

std::string Reader::read_name(const Field& f) const {
  if (!f.node.IsScalar() || f.node.Scalar().empty()) {
    fail(f, "expected a name, got " + describe(f.node));
  }
  return f.node.Scalar();
}

std::string Reader::read_text(const Field& f) const {
  if (f.node.IsNull()) return "";
  if (!f.node.IsScalar()) fail(f, "expected text, got " + describe(f.node));
  return f.node.Scalar();
}

int Reader::read_choice(const Field& f, std::initializer_list<const char*> choices) const {
  std::vector<std::string> names(choices.begin(), choices.end());
  if (f.node.IsScalar()) {
    const auto it = std::find(names.begin(), names.end(), f.node.Scalar());
    if (it != names.end()) return static_cast<int>(it - names.begin());
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  fail(f, "expected " + list + ", got " + describe(f.node));
}

Eigen::VectorXd Reader::read_vector(const Field& f, int n, Sign sign) const {
  if (!f.node.IsSequence() || static_cast<int>(f.node.size()) != n) {
    fail(f, "expected a list of " + std::to_string(n) + " numbers, got " + describe(f.node));
  }
  Eigen::VectorXd v(n);
  const std::vector<Field> items = elements(f);
  for (int i = 0; i < n; ++i) v[i] = read_number(items[i], sign);
  return v;
}

Vec3 Reader::read_unit(const Field& f) const {
  const Vec3 n = read_vec3(f);
  if (std::abs(n.norm() - 1.0) > kUnitTolerance) {
    fail(f, "must be a unit vector, has norm " + format_number(n.norm()));
  }
  return n.normalized();
}

Mat3 Reader::read_inertia(const Field& f, bool definite) const {
  if (!f.node.IsSequence() || f.node.size() != 3) {
    fail(f, "expected a diagonal [xx, yy, zz] or a 3x3 matrix, got " + describe(f.node));
  }
  Mat3 A = Mat3::Zero();
  const std::vector<Field> rows = elements(f);
  if (rows[0].node.IsSequence()) {
    for (int i = 0; i < 3; ++i) A.row(i) = read_vec3(rows[i]).transpose();
  } else {
    A.diagonal() = read_vec3(f);
  }
  if (auto what = symmetric_problem(A, definite)) fail(f, "matrix " + *what);
  return A;
}

std::optional<Eigen::VectorXd> Reader::read_angles(const Field& f, const std::string& key,
                                                   int n) const {
  const std::optional<Field> rad = find(f, key);
  const std::optional<Field> deg = find(f, key + "_deg");
  if (rad && deg) fail(*deg, "give either " + key + " or " + key + "_deg, not both");
  if (rad) return read_vector(*rad, n);
  if (deg) return Eigen::VectorXd(read_vector(*deg, n) * kDegToRad);
  return std::nullopt;
}

std::optional<double> Reader::read_angle(const Field& f, const std::string& key, Sign sign) const {
  const std::optional<Field> rad = find(f, key);
  const std::optional<Field> deg = find(f, key + "_deg");
  if (rad && deg) fail(*deg, "give either " + key + " or " + key + "_deg, not both");
  if (rad) return read_number(*rad, sign);
  if (deg) return read_number(*deg, sign) * kDegToRad;
  return std::nullopt;
}

YAML::Node load_single_document(std::string_view text, const std::string& source,
                                const std::string& what) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                     "YAML syntax error: " + e.msg);
  }
  if (docs.empty() || docs[0].IsNull())
    throw InputError(source, 0, "", "the " + what + " is empty");
  for (std::size_t i = 1; i < docs.size(); ++i) {
    if (!docs[i].IsNull()) {
      throw InputError(source, line_of(docs[i], 0), "", "more than one YAML document");
    }
  }
  return docs[0];
}

}  // namespace uvms::detail
