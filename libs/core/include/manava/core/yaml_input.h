// Strict YAML reading for every manava input file: typed accessors that throw InputError naming
// file, line, column, key path, what was expected and what was found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "manava/core/error.h"
#include "manava/core/math.h"

namespace manava {

/// A node of a YAML document plus where it came from. Cheap to copy (yaml-cpp nodes share).
/// Every accessor checks type and range and throws InputError on mismatch.
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string key_path, std::shared_ptr<const std::string> file);

  const std::string& path() const { return path_; }
  const std::string& file() const { return *file_; }
  SourceLocation location() const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool isNull() const { return !node_ || node_.IsNull(); }

  /// Member `key` of a mapping. @throws InputError when this is not a mapping or the key is absent.
  YamlValue at(std::string_view key) const;
  /// Member `key` if present (and not null).
  std::optional<YamlValue> find(std::string_view key) const;
  bool has(std::string_view key) const { return find(key).has_value(); }
  /// Element i of a sequence.
  YamlValue operator[](std::size_t i) const;
  /// Number of elements of a sequence. @throws InputError when this is not a sequence.
  std::size_t size() const;
  /// The mapping's keys in file order.
  std::vector<std::string> keys() const;
  /// Rejects keys outside `allowed` (the message lists the allowed ones).
  void allowOnly(std::initializer_list<std::string_view> allowed) const;

  std::string asString() const;
  bool asBool() const;
  /// A finite number. @throws InputError for non-numbers, NaN and infinities.
  double asDouble() const;
  /// A finite number > 0.
  double asPositive() const;
  /// A finite number >= 0.
  double asNonNegative() const;
  int asInt() const;
  /// A sequence of exactly `n` finite numbers.
  std::vector<double> asNumbers(std::size_t n) const;
  Vec3 asVec3() const;
  /// One of `choices`; the message lists them.
  std::string asEnum(std::initializer_list<std::string_view> choices) const;

  /// Throws InputError at this node.
  [[noreturn]] void fail(const std::string& expected, const std::string& got) const;
  InputIssue issue(const std::string& expected, const std::string& got) const;
  /// Short description of what this node holds, for "got ..." messages.
  std::string describe() const;

  const YAML::Node& raw() const { return node_; }

 private:
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
};

/// Parses a YAML file: one document, each key once per mapping, nesting (64 levels) and size
/// (2,000,000 nodes, aliases counted each time) bounded, as docs/cli.md says. @throws InputError for unreadable files
/// and syntax errors (with line).
YamlValue loadYamlFile(const std::filesystem::path& path);
/// Parses YAML text; `name` stands for the file in messages.
YamlValue parseYamlString(const std::string& text, const std::string& name);

}  // namespace manava
