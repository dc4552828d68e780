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

const YamlNode& null_node() {
  static const YamlNode node;
  return node;
}

const YamlNode& empty_map() {
  static const YamlNode node(YamlNode::Kind::kMap);
  return node;
}

int line_of(const YamlNode& node, int fallback) {
  if (node.is_null() || node.line() <= 0) return fallback;
  return node.line();
}

std::string describe_shape(const YamlNode& node) {
  if (node.is_scalar()) return "a text of " + std::to_string(node.text().size()) + " bytes";
  return describe(node);
}

std::string describe(const YamlNode& node) {
  switch (node.kind()) {
    case YamlNode::Kind::kMap:
      return "a map";
    case YamlNode::Kind::kSequence:
      return "a list of " + std::to_string(node.size());
    case YamlNode::Kind::kScalar:
      return "'" + brief(node.text()) + "'";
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

bool Reader::overridden(const std::string& key) const {
  if (!overrides_) return false;
  for (const auto& entry : *overrides_) {
    if (is_at_or_below(key, entry.first)) return true;
  }
  return false;
}

void Reader::fail(int line, const std::string& key, const std::string& what) const {
  throw error(line, key, what);
}

InputError Reader::error(int line, const std::string& key, const std::string& what) const {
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
    if (from) return InputError("--set", 0, key, what + " (from --set " + brief(*from) + ")");
  }
  return InputError(source_, line, key, what);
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
  if (!f.node->is_map()) {
    // at the top level the file may be anything: say what it is, never quote it
    const std::string got = f.path.empty() ? describe_shape(*f.node) : describe(*f.node);
    fail(f, "expected a map (keys " + list + "), got " + got);
  }
  std::map<std::string, int> seen;
  for (const auto& kv : f.node->entries()) {
    const int line = line_of(kv.first, f.line);
    if (!kv.first.is_scalar()) fail(line, f.path, "a key must be a plain name");
    const std::string& key = kv.first.text();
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
  if (!f.node->is_map()) return std::nullopt;
  for (const auto& kv : f.node->entries()) {
    if (kv.first.is_scalar() && kv.first.text() == key) {
      return Field{&kv.second, join(f.path, key), line_of(kv.first, f.line)};
    }
  }
  return std::nullopt;
}

std::vector<Field> Reader::elements(const Field& f) const {
  if (!f.node->is_sequence()) fail(f, "expected a list, got " + describe(*f.node));
  std::vector<Field> out;
  const std::vector<YamlNode>& items = f.node->items();
  out.reserve(items.size());
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.push_back({&items[i], f.path + "[" + std::to_string(i) + "]", line_of(items[i], f.line)});
  }
  return out;
}

double Reader::read_number(const Field& f, Sign sign) const {
  if (!f.node->is_scalar()) fail(f, "expected a number, got " + describe(*f.node));
  const std::string& text = f.node->text();
  if (f.node->is_text()) fail(f, "expected a number, got the string \"" + brief(text) + "\"");
  const std::string lower = to_lower(text);
  if (lower == ".nan" || lower == ".inf" || lower == "+.inf" || lower == "-.inf") {
    fail(f, "must be a finite number, got " + brief(text));
  }
  double x = 0.0;
  // from_chars takes no leading '+', which YAML allows
  const bool plus = text.starts_with('+') && text.size() > 1 && text[1] != '-' && text[1] != '+';
  const char* begin = text.data() + (plus ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec == std::errc::result_out_of_range) fail(f, "number out of range: " + brief(text));
  if (ec != std::errc() || ptr != end) {
    fail(f, "expected a number, got '" + brief(text) + "'");
  }
  if (!std::isfinite(x)) fail(f, "must be a finite number, got " + brief(text));
  if (std::abs(x) > kMaxInputMagnitude) {
    fail(f, "magnitude " + brief(text) + " beyond the limit of " +
                format_number(kMaxInputMagnitude) + " for input numbers");
  }
  if (sign == Sign::kPositive && !(x > 0.0)) fail(f, "must be > 0, got " + brief(text));
  if (sign == Sign::kNonNegative && x < 0.0) fail(f, "must be >= 0, got " + brief(text));
  return x;
}

std::uint64_t Reader::read_uint64(const Field& f) const {
  if (!f.node->is_scalar() || f.node->is_text()) {
    fail(f, "expected a non-negative integer, got " + describe(*f.node));
  }
  const std::string& text = f.node->text();
  const bool plus = text.starts_with('+');
  const char* begin = text.data() + (plus ? 1 : 0);
  const char* end = text.data() + text.size();
  std::uint64_t n = 0;
  const bool digits = begin != end && std::all_of(begin, end, [](char c) {
                        return std::isdigit(static_cast<unsigned char>(c));
                      });
  if (!digits) fail(f, "expected a non-negative integer, got '" + brief(text) + "'");
  const auto [ptr, ec] = std::from_chars(begin, end, n);
  if (ec == std::errc::result_out_of_range)
    fail(f, "integer out of range (64 bits): " + brief(text));
  if (ec != std::errc() || ptr != end) {
    fail(f, "expected a non-negative integer, got '" + brief(text) + "'");
  }
  return n;
}

bool Reader::read_bool(const Field& f) const {
  if (f.node->is_scalar() && !f.node->is_text()) {
    const std::string lower = to_lower(f.node->text());
    if (lower == "true") return true;
    if (lower == "false") return false;
  }
  fail(f, "expected true or false, got " + describe(*f.node));
}

std::string Reader::read_name(const Field& f) const {
  if (!f.node->is_scalar() || f.node->text().empty()) {
    fail(f, "expected a name, got " + describe(*f.node));
  }
  if (auto what = name_problem(f.node->text())) fail(f, *what);
  return f.node->text();
}

std::string Reader::read_text(const Field& f) const {
  if (f.node->is_null()) return "";
  if (!f.node->is_scalar()) fail(f, "expected text, got " + describe(*f.node));
  return f.node->text();
}

int Reader::read_choice(const Field& f, std::initializer_list<const char*> choices) const {
  return read_choice(f, choices.begin(), choices.size());
}

int Reader::read_choice(const Field& f, const char* const* choices, std::size_t n) const {
  std::vector<std::string> names(choices, choices + n);
  if (f.node->is_scalar()) {
    const auto it = std::find(names.begin(), names.end(), f.node->text());
    if (it != names.end()) return static_cast<int>(it - names.begin());
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  fail(f, "expected " + list + ", got " + describe(*f.node));
}

Eigen::VectorXd Reader::read_vector(const Field& f, int n, Sign sign) const {
  if (!f.node->is_sequence() || static_cast<int>(f.node->size()) != n) {
    fail(f, "expected a list of " + std::to_string(n) + " numbers, got " + describe(*f.node));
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
  if (!f.node->is_sequence() || f.node->size() != 3) {
    fail(f, "expected a diagonal [xx, yy, zz] or a 3x3 matrix, got " + describe(*f.node));
  }
  Mat3 A = Mat3::Zero();
  const std::vector<Field> rows = elements(f);
  if (rows[0].node->is_sequence()) {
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

YamlNode load_single_document(std::string_view text, const std::string& source,
                              const std::string& what) {
  std::vector<YamlNode> docs = parse_yaml(text, source);
  if (docs.empty() || docs[0].is_null()) {
    throw InputError(source, 0, "", "the " + what + " is empty");
  }
  for (std::size_t i = 1; i < docs.size(); ++i) {
    if (!docs[i].is_null()) {
      throw InputError(source, line_of(docs[i], 0), "", "more than one YAML document");
    }
  }
  return std::move(docs[0]);
}

}  // namespace uvms::detail
