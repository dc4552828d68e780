// A YAML document as a tree of nodes, built from libyaml's events (src/io/yaml_document.hpp).
#include "yaml_document.hpp"

#include <yaml.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>

#include "../model/checks.hpp"
#include "uvms/model/error.hpp"

namespace uvms::detail {

YamlNode YamlNode::scalar(std::string text, bool is_text, int line) {
  YamlNode node(Kind::kScalar, line);
  node.text_ = std::move(text);
  node.is_text_ = is_text;
  return node;
}

const YamlNode* YamlNode::find(std::string_view key) const {
  for (const auto& [k, v] : entries_) {
    if (k.is_scalar() && k.text() == key) return &v;
  }
  return nullptr;
}

YamlNode* YamlNode::find(std::string_view key) {
  return const_cast<YamlNode*>(std::as_const(*this).find(key));
}

void YamlNode::set(const std::string& key, YamlNode value) {
  if (YamlNode* v = find(key)) {
    *v = std::move(value);
    return;
  }
  entries_.emplace_back(scalar(key, false), std::move(value));
}

void YamlNode::remove(std::string_view key) {
  std::erase_if(entries_,
                [&](const auto& kv) { return kv.first.is_scalar() && kv.first.text() == key; });
}

std::string brief(std::string_view text) { return shortened(text, 40); }

namespace {

constexpr std::string_view kCoreTag = "tag:yaml.org,2002:";
constexpr std::string_view kStrTag = "tag:yaml.org,2002:str";
constexpr std::string_view kNullTag = "tag:yaml.org,2002:null";

// "!!str" for a core-schema tag, else the tag as written
std::string shown_tag(std::string_view tag) {
  if (tag.starts_with(kCoreTag)) return brief("!!" + std::string(tag.substr(kCoreTag.size())));
  return brief(tag);
}

// one open list or map while its events arrive
struct Frame {
  YamlNode* node;
  std::string path;             // dotted key path, for messages
  bool awaiting_value = false;  // a map whose last key still waits for its value
  std::string anchor;           // the anchor on this node, recorded when it closes
  std::size_t first_node = 0;   // node count before it opened
  int height = 1;               // levels of nesting below and including it, so far
};

// an anchored node, kept for its aliases
struct Anchored {
  YamlNode node;
  std::size_t nodes;  // nodes in it
  int height;         // its nesting depth
};

class Builder {
 public:
  explicit Builder(const std::string& source) : source_(source) {}

  std::vector<YamlNode> run(std::string_view text) {
    yaml_parser_t parser;
    if (!yaml_parser_initialize(&parser)) fail(0, "", "out of memory for the YAML parser");
    const std::unique_ptr<yaml_parser_t, decltype(&yaml_parser_delete)> guard(&parser,
                                                                              yaml_parser_delete);
    yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
    while (true) {
      yaml_event_t event;
      if (!yaml_parser_parse(&parser, &event)) syntax_error(parser, text);
      const std::unique_ptr<yaml_event_t, decltype(&yaml_event_delete)> event_guard(
          &event, yaml_event_delete);
      if (event.type == YAML_STREAM_END_EVENT) break;
      handle(event);
    }
    return std::move(docs_);
  }

 private:
  [[noreturn]] void fail(int line, const std::string& key, const std::string& what) const {
    throw InputError(source_, line, key, what);
  }

  [[noreturn]] void syntax_error(const yaml_parser_t& parser, std::string_view text) const {
    std::string what = "YAML syntax error: ";
    what += parser.problem ? parser.problem : "unreadable YAML";
    if (parser.error == YAML_READER_ERROR) {
      // bad bytes (not UTF-8, control characters): the reader decodes ahead of the parser, so
      // the line comes from the offset and no key is known yet
      const std::size_t offset = std::min<std::size_t>(parser.problem_offset, text.size());
      const auto newlines = std::count(text.begin(), text.begin() + offset, '\n');
      fail(static_cast<int>(newlines) + 1, "",
           what + " (byte " + std::to_string(parser.problem_value) + " at offset " +
               std::to_string(offset) + ")");
    }
    if (parser.context) {
      what += std::string(" (") + parser.context + " at line " +
              std::to_string(parser.context_mark.line + 1) + ")";
    }
    fail(static_cast<int>(parser.problem_mark.line) + 1, current_path(), what);
  }

  // the key path where the next node goes
  std::string current_path() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    if (top.node->is_sequence()) return top.path + "[" + std::to_string(top.node->size()) + "]";
    if (top.awaiting_value) {
      const YamlNode& key = top.node->entries().back().first;
      const std::string name = key.is_scalar() ? key.text() : "<key>";
      return top.path.empty() ? name : top.path + "." + name;
    }
    return top.path;
  }

  // refuses a tag outside the core schema, and one that contradicts the node's kind
  void check_tag(const yaml_char_t* raw, YamlNode::Kind kind, int line) const {
    if (raw == nullptr) return;
    const std::string_view tag(reinterpret_cast<const char*>(raw));
    if (tag == "!") return;  // the non-specific tag
    static const std::map<std::string_view, YamlNode::Kind> core = {
        {"str", YamlNode::Kind::kScalar},   {"int", YamlNode::Kind::kScalar},
        {"float", YamlNode::Kind::kScalar}, {"bool", YamlNode::Kind::kScalar},
        {"null", YamlNode::Kind::kScalar},  {"seq", YamlNode::Kind::kSequence},
        {"map", YamlNode::Kind::kMap}};
    const auto it = tag.starts_with(kCoreTag) ? core.find(tag.substr(kCoreTag.size())) : core.end();
    if (it == core.end()) {
      fail(line, current_path(),
           "unsupported YAML tag '" + shown_tag(tag) +
               "' (uvms reads plain data: only the core schema's !!str, !!int, !!float, !!bool, "
               "!!null, !!seq and !!map are allowed)");
    }
    if (it->second != kind) {
      fail(line, current_path(), "the tag '" + shown_tag(tag) + "' does not fit this value");
    }
  }

  void count_nodes(std::size_t n, int line) {
    nodes_ += n;
    if (nodes_ > kMaxYamlNodes) {
      fail(line, current_path(),
           "more than " + std::to_string(kMaxYamlNodes) +
               " YAML nodes (aliases included): refused as too large");
    }
  }

  void check_depth(int extra, int line) const {
    if (static_cast<int>(stack_.size()) + extra > kMaxYamlDepth) {
      fail(line, current_path(),
           "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels of maps and lists");
    }
  }

  // puts `node` where the open list or map expects its next node; returns where it lies
  YamlNode* add(YamlNode node, int line) {
    if (stack_.empty()) {
      docs_.push_back(std::move(node));
      return &docs_.back();
    }
    Frame& top = stack_.back();
    if (top.node->is_sequence()) {
      top.node->items().push_back(std::move(node));
      return &top.node->items().back();
    }
    auto& entries = top.node->entries();
    if (!top.awaiting_value) {
      if (node.is_scalar() && node.text().size() > kMaxYamlKeyLength) {
        fail(line, top.path,
             "a key of " + std::to_string(node.text().size()) + " bytes ('" + brief(node.text()) +
                 "'): keys are at most " + std::to_string(kMaxYamlKeyLength) + " bytes");
      }
      entries.emplace_back(std::move(node), YamlNode());
      top.awaiting_value = true;
      return &entries.back().first;
    }
    entries.back().second = std::move(node);
    top.awaiting_value = false;
    return &entries.back().second;
  }

  // the height of the innermost open node grows to hold a child of `height`
  void note_height(int height) {
    if (!stack_.empty()) stack_.back().height = std::max(stack_.back().height, height + 1);
  }

  void open(YamlNode::Kind kind, const yaml_char_t* tag, const yaml_char_t* anchor, int line) {
    check_depth(1, line);
    check_tag(tag, kind, line);
    count_nodes(1, line);
    const std::string path = current_path();
    YamlNode* node = add(YamlNode(kind, line), line);
    stack_.push_back(
        {node, path, false, anchor ? reinterpret_cast<const char*>(anchor) : "", nodes_ - 1, 1});
  }

  void close() {
    const Frame frame = std::move(stack_.back());
    stack_.pop_back();
    if (!frame.anchor.empty()) {
      // the kept copy counts against the budget too
      const std::size_t n = nodes_ - frame.first_node;
      count_nodes(n, frame.node->line());
      anchors_[frame.anchor] = {*frame.node, n, frame.height};
    }
    note_height(frame.height);
  }

  void handle(const yaml_event_t& event) {
    const int line = static_cast<int>(event.start_mark.line) + 1;
    switch (event.type) {
      case YAML_SCALAR_EVENT: {
        const auto& s = event.data.scalar;
        check_tag(s.tag, YamlNode::Kind::kScalar, line);
        count_nodes(1, line);
        const std::string text(reinterpret_cast<const char*>(s.value), s.length);
        const std::string_view tag = s.tag ? reinterpret_cast<const char*>(s.tag) : "";
        const bool is_text = s.style != YAML_PLAIN_SCALAR_STYLE || tag == "!" || tag == kStrTag;
        const bool is_null = (!is_text && (text.empty() || text == "~" || text == "null" ||
                                           text == "Null" || text == "NULL")) ||
                             tag == kNullTag;
        YamlNode node =
            is_null ? YamlNode(YamlNode::Kind::kNull, line) : YamlNode::scalar(text, is_text, line);
        if (s.anchor) {
          count_nodes(1, line);
          anchors_[reinterpret_cast<const char*>(s.anchor)] = {node, 1, 0};
        }
        add(std::move(node), line);
        note_height(0);
        break;
      }
      case YAML_SEQUENCE_START_EVENT:
        open(YamlNode::Kind::kSequence, event.data.sequence_start.tag,
             event.data.sequence_start.anchor, line);
        break;
      case YAML_MAPPING_START_EVENT:
        open(YamlNode::Kind::kMap, event.data.mapping_start.tag, event.data.mapping_start.anchor,
             line);
        break;
      case YAML_SEQUENCE_END_EVENT:
      case YAML_MAPPING_END_EVENT:
        close();
        break;
      case YAML_ALIAS_EVENT: {
        const std::string name = reinterpret_cast<const char*>(event.data.alias.anchor);
        const auto it = anchors_.find(name);
        if (it == anchors_.end()) {
          fail(line, current_path(), "alias *" + brief(name) + " names no anchor given before it");
        }
        check_depth(it->second.height, line);
        count_nodes(it->second.nodes, line);
        YamlNode copy = it->second.node;
        const int height = it->second.height;
        add(std::move(copy), line);
        note_height(height);
        break;
      }
      case YAML_DOCUMENT_START_EVENT:
        anchors_.clear();
        break;
      default:  // stream start, document end
        break;
    }
  }

  const std::string& source_;
  std::vector<YamlNode> docs_;
  std::vector<Frame> stack_;
  std::map<std::string, Anchored> anchors_;
  std::size_t nodes_ = 0;
};

}  // namespace

std::vector<YamlNode> parse_yaml(std::string_view text, const std::string& source) {
  return Builder(source).run(text);
}

}  // namespace uvms::detail
