#pragma once
// Where each YAML node came from (file position or --set override), and YAML nodes paired with their
// key path so that every message can say "FILE:LINE:COL: KEY.PATH: ...".
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace inundate::scenarios {

struct Location {
  int line = 0;               // 1-based; 0 for nodes put into the tree by an override
  int column = 0;             // 1-based
  std::string override_path;  // the --set path that produced the node, if it came from one
};

// The scenario text being read: its file name and the nodes that overrides put into its tree.
class Source {
 public:
  explicit Source(std::string file_name) : file_name_(std::move(file_name)) {}

  const std::string& file_name() const { return file_name_; }

  void record_override(const YAML::Node& node, const std::string& override_path);

  // The node's position; `fallback` for nodes without one (nulls, nodes built in memory).
  Location locate(const YAML::Node& node, const Location& fallback) const;

  [[noreturn]] void fail(const Location& where, const std::string& key_path, const std::string& message) const;

 private:
  std::string file_name_;
  std::vector<std::pair<YAML::Node, std::string>> overridden_;
};

// Parses YAML text; syntax errors become ScenarioError with the parser's position.
YAML::Node parse_yaml_text(const std::string& text, const Source& source);

// What a read needs besides the node: the source for messages and the scenario's dimension (2 or 3,
// 0 until `dimension` has been read).
struct ReadContext {
  const Source& source;
  int dimension = 0;
};

// A node of the tree with its dotted key path ("solver.cfl", "scene.tank.max.1").
class Value {
 public:
  Value(YAML::Node node, std::string path, const Location& fallback, const ReadContext& context);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const Location& where() const { return where_; }
  int line() const { return where_.line; }
  int dimension() const { return context_->dimension; }
  const ReadContext& context() const { return *context_; }

  bool is_null() const { return node_.IsNull(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }
  const std::string& scalar() const { return node_.Scalar(); }
  std::size_t size() const { return node_.size(); }

  // For "got ..." in messages: "'abc'", "a list of 3", "a map", "nothing".
  std::string describe() const;

  std::string child_path(std::string_view key) const;
  Value element(std::size_t index) const;
  std::vector<Value> elements() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  YAML::Node node_;
  std::string path_;
  Location where_;
  const ReadContext* context_;
};

}  // namespace inundate::scenarios
