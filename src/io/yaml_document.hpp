#pragma once
/// \file
/// A YAML document as a tree of nodes, parsed by libyaml (private to the library). The loaders
/// read only plain YAML data: maps, lists and scalars, with anchors and aliases. Everything that
/// could make a hostile file expensive is bounded and refused with an InputError naming the
/// source, the line and the key path: nesting deeper than kMaxYamlDepth, more than kMaxYamlNodes
/// nodes (aliases included), keys longer than kMaxYamlKeyLength, and tags outside YAML's core
/// schema. Building the tree is iterative: no recursion follows the file's nesting.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace uvms::detail {

inline constexpr int kMaxYamlDepth = 64;                // nested maps and lists
inline constexpr std::size_t kMaxYamlNodes = 1u << 18;  // aliases and anchors included
inline constexpr std::size_t kMaxYamlKeyLength = 256;   // bytes

/// One node: null, a scalar, a list or a map (entries in file order, duplicates kept so that
/// the reader can name both lines).
class YamlNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMap };

  YamlNode() = default;
  explicit YamlNode(Kind kind, int line = 0) : kind_(kind), line_(line) {}

  /// A scalar; `is_text` for a quoted, block or !!str scalar (text even if it looks like a number).
  static YamlNode scalar(std::string text, bool is_text, int line = 0);

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::kNull; }
  bool is_scalar() const { return kind_ == Kind::kScalar; }
  bool is_sequence() const { return kind_ == Kind::kSequence; }
  bool is_map() const { return kind_ == Kind::kMap; }

  /// The scalar's text (empty for the other kinds).
  const std::string& text() const { return text_; }
  /// A quoted, block or !!str scalar.
  bool is_text() const { return is_text_; }
  /// 1-based line where the node starts in its source; 0 for a node made in code.
  int line() const { return line_; }

  /// Elements of a list, or entries of a map.
  std::size_t size() const { return is_map() ? entries_.size() : items_.size(); }
  std::vector<YamlNode>& items() { return items_; }
  const std::vector<YamlNode>& items() const { return items_; }
  std::vector<std::pair<YamlNode, YamlNode>>& entries() { return entries_; }
  const std::vector<std::pair<YamlNode, YamlNode>>& entries() const { return entries_; }

  /// The value of the first entry whose key is the scalar `key`, in a map; else nullptr.
  const YamlNode* find(std::string_view key) const;
  YamlNode* find(std::string_view key);
  /// Sets `key` to `value` in a map (replacing the first entry of that key, or appending one).
  void set(const std::string& key, YamlNode value);
  /// Removes every entry of `key` from a map.
  void remove(std::string_view key);

 private:
  Kind kind_ = Kind::kNull;
  bool is_text_ = false;
  int line_ = 0;
  std::string text_;
  std::vector<YamlNode> items_;
  std::vector<std::pair<YamlNode, YamlNode>> entries_;
};

/// A text from an input for a message: at most 40 printable bytes, then its size (a message
/// never echoes a file's contents).
std::string brief(std::string_view text);

/// The documents of `text`, in order (an empty or comment-only text has none). Throws
/// InputError naming `source` for a syntax error (with its line) and for the limits above.
std::vector<YamlNode> parse_yaml(std::string_view text, const std::string& source);

}  // namespace uvms::detail
