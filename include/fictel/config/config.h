// A configuration tree loaded from YAML files, with dotted-key access that names the field in every
// error, and `--set key=value` overrides that may only change keys that already exist.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <fictel/math/types.h>

namespace fictel::config {

/// Thrown while loading or reading a configuration; the message names the offending key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  Config() = default;
  /// A copy is a deep one: yaml-cpp nodes are handles, and a copy that shared the tree would see
  /// (and make) every later change of the original.
  Config(const Config& other);
  Config& operator=(const Config& other);
  Config(Config&&) noexcept = default;
  Config& operator=(Config&&) noexcept = default;
  ~Config() = default;

  /// Loads a YAML file; `source` names it in errors.
  static Config loadFile(const std::string& path);
  /// Parses YAML text (for tests and embedded defaults).
  static Config parse(const std::string& yaml_text, const std::string& source = "<text>");

  /// Adds the top-level sections of `other`; a section present in both is an error.
  void merge(const Config& other);

  /// Writes every value of `other` over this tree (a user's file over a scenario): every key of
  /// `other` must already exist here, numbers stay numbers and booleans booleans, and a list
  /// replaces a list whole, at any length. Errors name the file and the key.
  void overlay(const Config& other);

  /// Overrides an existing scalar or sequence value from text, keeping its type: a number stays a
  /// finite number, a boolean a boolean, a sequence a sequence of the same length.
  void set(const std::string& key, const std::string& value_text);
  /// Parses "key=value" and calls set().
  void setAssignment(const std::string& assignment);

  bool has(const std::string& key) const;
  double number(const std::string& key) const;                         ///< finite number
  double positive(const std::string& key) const;                       ///< finite and > 0
  double nonNegative(const std::string& key) const;                    ///< finite and ≥ 0
  double inRange(const std::string& key, double lo, double hi) const;  ///< finite, lo ≤ v ≤ hi
  int integer(const std::string& key) const;
  bool flag(const std::string& key) const;
  std::string text(const std::string& key) const;
  Vec3 vec3(const std::string& key) const;
  JointVec joints(const std::string& key) const;  ///< exactly 7 finite numbers
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> texts(const std::string& key) const;  ///< a list of strings
  /// A list of rows, each exactly `columns` finite numbers (e.g. timed waypoints).
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t columns) const {
    return rows(key, columns, columns);
  }
  /// Rows of min_columns … max_columns finite numbers each (each row as long as written).
  std::vector<std::vector<double>> rows(const std::string& key, std::size_t min_columns,
                                        std::size_t max_columns) const;
  /// A file path, absolute: relative to the directory of the config file that set the value (so a
  /// user's file can name a model beside it), or to the working directory for set() and parse().
  std::string path(const std::string& key) const;
  /// Writes path(key) into the tree, so the dumped config names the file from anywhere.
  void resolvePath(const std::string& key);
  /// Removes a top-level key if present (a user's scenario file's `scenario:`).
  void erase(const std::string& key);
  /// A config holding only the top-level section `key` of this one (empty when absent): a
  /// scenario's own values for a section the defaults already define, to overlay them.
  Config section(const std::string& key) const;

  /// Every leaf key ("a.b.c"), sorted, for listing and for tests.
  std::vector<std::string> leafKeys() const;
  /// The whole tree as YAML text (written next to every run for reproducibility).
  std::string dump() const;

 private:
  YAML::Node lookup(const std::string& key) const;  // throws ConfigError("missing ...")
  YAML::Node root_{YAML::NodeType::Map};
  std::string source_ = "<empty>";
  // Leaf key → directory of the file that set its value (for path()); absent: the working dir.
  std::map<std::string, std::string> base_dirs_;
};

}  // namespace fictel::config
