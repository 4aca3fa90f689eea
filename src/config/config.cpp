#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fictel/config/config.h>

namespace fictel::config {
namespace {

std::vector<std::string> splitKey(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (part.empty()) throw ConfigError("config key '" + key + "' has an empty component");
    parts.push_back(part);
  }
  if (parts.empty()) throw ConfigError("empty config key");
  return parts;
}

bool isBoolText(const std::string& s) {
  return s == "true" || s == "false" || s == "True" || s == "False" || s == "on" || s == "off" ||
         s == "yes" || s == "no";
}

bool parsesAsNumber(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end != nullptr && *end == '\0';
}

// One path buffer grown and cut back along the walk (a string per leaf, none per level). Keys are
// scalars: parse(), set() and overlay() refuse any other (requirePlainTree).
void collectLeaves(const YAML::Node& n, std::string& path, std::vector<std::string>& out) {
  if (!n.IsMap()) {
    out.push_back(path);
    return;
  }
  const std::size_t length = path.size();
  for (const auto& kv : n) {
    if (length > 0) path += '.';
    path += kv.first.Scalar();
    collectLeaves(kv.second, path, out);
    path.resize(length);
  }
}

// YAML tags ("!x", "!!float") mean nothing to a config and do not survive the dump beside a run
// unchanged (found by fuzz_config_load: a tagged top-level map dumped as "!<!x>", read back
// differently). Untagged nodes report "?" (plain), "!" (quoted) or "" (null).
bool hasExplicitTag(const YAML::Node& n) {
  return !n.Tag().empty() && n.Tag() != "?" && n.Tag() != "!";
}

std::string shownPath(const std::string& path) {
  return path.empty() ? "<top level>" : path;
}

void refuseTag(const YAML::Node& n, const std::string& path, const std::string& source) {
  if (!hasExplicitTag(n)) return;
  throw ConfigError(source + ": '" + shownPath(path) + "' carries a YAML tag ('" + n.Tag() +
                    "'); config files take plain values");
}

// Every map key must be a plain name: YAML also allows a list, a map or null as a key ("? [a]: 1"),
// which no config field has and which the dotted-key code cannot name (it would throw yaml-cpp's
// own conversion error instead of a ConfigError). No node, key or value, carries a tag.
void requirePlainTree(const YAML::Node& n, const std::string& path, const std::string& source) {
  refuseTag(n, path, source);
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      requirePlainTree(n[i], path + "[" + std::to_string(i) + "]", source);
    }
    return;
  }
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) {
      throw ConfigError(source + ": a key in '" + shownPath(path) +
                        "' is not a name (a YAML list, map or null used as a key)");
    }
    const std::string& k = kv.first.Scalar();
    const std::string child = path.empty() ? k : path + "." + k;
    refuseTag(kv.first, child, source);
    requirePlainTree(kv.second, child, source);
  }
}

}  // namespace

Config::Config(const Config& other)
    : root_(YAML::Clone(other.root_)), source_(other.source_), base_dirs_(other.base_dirs_) {}

Config& Config::operator=(const Config& other) {
  if (this != &other) *this = Config(other);
  return *this;
}

Config Config::loadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  Config c = parse(ss.str(), path);
  const std::string dir = std::filesystem::absolute(path).parent_path().string();
  for (const std::string& key : c.leafKeys()) c.base_dirs_[key] = dir;
  return c;
}

Config Config::parse(const std::string& yaml_text, const std::string& source) {
  Config c;
  c.source_ = source;
  try {
    c.root_ = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": YAML error: " + e.what());
  }
  if (c.root_.IsNull()) c.root_ = YAML::Node(YAML::NodeType::Map);
  if (!c.root_.IsMap()) throw ConfigError(source + ": the top level must be a map of sections");
  requirePlainTree(c.root_, "", source);
  return c;
}

void Config::merge(const Config& other) {
  for (const auto& kv : other.root_) {
    const std::string k = kv.first.as<std::string>();
    if (root_[k]) {
      throw ConfigError("config section '" + k + "' is defined in both " + source_ + " and " +
                        other.source_);
    }
    root_[k] = YAML::Clone(kv.second);
  }
  base_dirs_.insert(other.base_dirs_.begin(), other.base_dirs_.end());
  source_ += " + " + other.source_;
}

YAML::Node Config::lookup(const std::string& key) const {
  // yaml-cpp's Node::operator= writes through to the tree; walk with reset() and const nodes.
  YAML::Node walk;
  walk.reset(root_);
  std::string path;
  for (const std::string& part : splitKey(key)) {
    path += (path.empty() ? "" : ".") + part;
    const YAML::Node& cur = walk;
    if (!cur.IsMap() || !cur[part]) {
      throw ConfigError("missing config field '" + path + "'" +
                        (path == key ? "" : " (needed for '" + key + "')"));
    }
    walk.reset(cur[part]);
  }
  return walk;
}

bool Config::has(const std::string& key) const {
  try {
    lookup(key);
    return true;
  } catch (const ConfigError&) {
    return false;
  }
}

double Config::number(const std::string& key) const {
  const YAML::Node n = lookup(key);
  double v = 0.0;
  if (!parsesAsNumber(n, v)) throw ConfigError("config field '" + key + "' must be a number");
  if (!std::isfinite(v)) throw ConfigError("config field '" + key + "' must be finite");
  return v;
}

double Config::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0.0)) {
    throw ConfigError("config field '" + key + "' must be > 0 (got " + std::to_string(v) + ")");
  }
  return v;
}

double Config::nonNegative(const std::string& key) const {
  const double v = number(key);
  if (v < 0.0) {
    throw ConfigError("config field '" + key + "' must be >= 0 (got " + std::to_string(v) + ")");
  }
  return v;
}

double Config::inRange(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) {
    throw ConfigError("config field '" + key + "' must be in [" + std::to_string(lo) + ", " +
                      std::to_string(hi) + "] (got " + std::to_string(v) + ")");
  }
  return v;
}

int Config::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 2e9) {
    throw ConfigError("config field '" + key + "' must be an integer");
  }
  return static_cast<int>(v);
}

bool Config::flag(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsScalar() || !isBoolText(n.Scalar())) {
    throw ConfigError("config field '" + key + "' must be true or false");
  }
  return n.as<bool>();
}

std::string Config::text(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsScalar()) throw ConfigError("config field '" + key + "' must be a string");
  return n.Scalar();
}

std::vector<double> Config::numbers(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsSequence()) throw ConfigError("config field '" + key + "' must be a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!parsesAsNumber(n[i], v) || !std::isfinite(v)) {
      throw ConfigError("config field '" + key + "[" + std::to_string(i) +
                        "]' must be a finite number");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Config::texts(const std::string& key) const {
  const YAML::Node n = lookup(key);
  if (!n.IsSequence()) throw ConfigError("config field '" + key + "' must be a list of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      throw ConfigError("config field '" + key + "[" + std::to_string(i) + "]' must be a string");
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

std::vector<std::vector<double>> Config::rows(const std::string& key, std::size_t min_columns,
                                              std::size_t max_columns) const {
  const YAML::Node n = lookup(key);
  if (!n.IsSequence()) throw ConfigError("config field '" + key + "' must be a list of rows");
  std::vector<std::vector<double>> out;
  for (std::size_t r = 0; r < n.size(); ++r) {
    const std::string row_key = key + "[" + std::to_string(r) + "]";
    if (!n[r].IsSequence() || n[r].size() < min_columns || n[r].size() > max_columns) {
      const std::string count =
          min_columns == max_columns
              ? std::to_string(min_columns)
              : std::to_string(min_columns) + " or " +
                    (max_columns == min_columns + 1 ? std::to_string(max_columns)
                                                    : "up to " + std::to_string(max_columns));
      throw ConfigError("config field '" + row_key + "' must have " + count + " numbers");
    }
    std::vector<double> row;
    for (std::size_t i = 0; i < n[r].size(); ++i) {
      double v = 0.0;
      if (!parsesAsNumber(n[r][i], v) || !std::isfinite(v)) {
        throw ConfigError("config field '" + row_key + "[" + std::to_string(i) +
                          "]' must be a finite number");
      }
      row.push_back(v);
    }
    out.push_back(std::move(row));
  }
  return out;
}

Vec3 Config::vec3(const std::string& key) const {
  const auto v = numbers(key);
  if (v.size() != 3) throw ConfigError("config field '" + key + "' must have 3 numbers");
  return Vec3(v[0], v[1], v[2]);
}

JointVec Config::joints(const std::string& key) const {
  const auto v = numbers(key);
  if (v.size() != kArmDof) throw ConfigError("config field '" + key + "' must have 7 numbers");
  JointVec q;
  for (int i = 0; i < kArmDof; ++i) q[i] = v[static_cast<std::size_t>(i)];
  return q;
}

namespace {

// The type rule shared by --set and --config: a number stays a finite number, a boolean a
// boolean, a scalar a scalar, a sequence a sequence (of the same length when `same_length`).
void checkReplacement(const std::string& key, const YAML::Node& old, const YAML::Node& value,
                      bool same_length, const std::string& shown) {
  double d = 0.0;
  if (old.IsMap()) {
    throw ConfigError("config key '" + key + "' is a section; set one of its fields instead");
  }
  if (old.IsScalar() && parsesAsNumber(old, d)) {
    if (!parsesAsNumber(value, d) || !std::isfinite(d)) {
      throw ConfigError("config key '" + key + "' needs a finite number, got '" + shown + "'");
    }
  } else if (old.IsScalar() && isBoolText(old.Scalar())) {
    if (!value.IsScalar() || !isBoolText(value.Scalar())) {
      throw ConfigError("config key '" + key + "' needs true or false, got '" + shown + "'");
    }
  } else if (old.IsSequence()) {
    if (!value.IsSequence()) {
      throw ConfigError("config key '" + key + "' needs a list, got '" + shown + "'");
    }
    // A vector keeps its length (a force has three components); a table (a list of rows, or an
    // empty list: no rows yet, e.g. teleop.force_control) takes any number of rows.
    const bool table = old.size() == 0 || old[0].IsSequence();
    if (same_length && !table && value.size() != old.size()) {
      throw ConfigError("config key '" + key + "' needs a list of " + std::to_string(old.size()) +
                        " values, got '" + shown + "'");
    }
  } else if (!value.IsScalar()) {
    throw ConfigError("config key '" + key + "' needs a single value, got '" + shown + "'");
  }
}

std::string shownValue(const YAML::Node& n) {
  YAML::Emitter em;
  em << YAML::Flow << n;
  return em.c_str();
}

// Writes `over` into `base` key by key; every key must already exist in `base`.
void overlayNode(YAML::Node base, const YAML::Node& over, const std::string& prefix,
                 const std::string& source) {
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    const YAML::Node& cur = base;
    if (!cur[k]) throw ConfigError(source + ": unknown config key '" + key + "'");
    YAML::Node old;
    old.reset(cur[k]);
    if (old.IsMap()) {
      if (!kv.second.IsMap()) {
        throw ConfigError(source + ": config key '" + key + "' is a section, not a value");
      }
      overlayNode(old, kv.second, key, source);
      continue;
    }
    try {
      checkReplacement(key, old, kv.second, false, shownValue(kv.second));
    } catch (const ConfigError& e) {
      throw ConfigError(source + ": " + e.what());
    }
    base[k] = YAML::Clone(kv.second);
  }
}

}  // namespace

void Config::overlay(const Config& other) {
  overlayNode(root_, other.root_, "", other.source_);
  for (const std::string& key : other.leafKeys()) {
    const auto it = other.base_dirs_.find(key);
    if (it != other.base_dirs_.end()) {
      base_dirs_[key] = it->second;
    } else {
      base_dirs_.erase(key);
    }
  }
  source_ += " + " + other.source_;
}

void Config::set(const std::string& key, const std::string& value_text) {
  const auto parts = splitKey(key);
  YAML::Node walk;
  walk.reset(root_);
  for (const std::string& part : parts) {
    const YAML::Node& cur = walk;
    if (!cur.IsMap() || !cur[part]) throw ConfigError("unknown config key '" + key + "'");
    if (&part != &parts.back()) walk.reset(cur[part]);
  }
  YAML::Node old = walk[parts.back()];
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("bad value for config key '" + key + "': " + e.what());
  }
  try {
    requirePlainTree(value, key, "--set");
  } catch (const ConfigError& e) {
    throw ConfigError("bad value for config key '" + key + "': " + e.what());
  }
  checkReplacement(key, old, value, true, value_text);
  walk[parts.back()] = value;
  base_dirs_.erase(key);  // a value typed on the command line: relative to the working directory
}

void Config::setAssignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("override '" + assignment + "' must have the form key=value");
  }
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

std::string Config::path(const std::string& key) const {
  const std::filesystem::path p(text(key));
  if (p.empty()) throw ConfigError("config field '" + key + "' must name a file");
  if (p.is_absolute()) return p.lexically_normal().string();
  const auto it = base_dirs_.find(key);
  const std::filesystem::path base =
      it != base_dirs_.end() ? std::filesystem::path(it->second) : std::filesystem::current_path();
  return (base / p).lexically_normal().string();
}

void Config::resolvePath(const std::string& key) {
  const std::string resolved = path(key);  // also checks that the key exists and is a scalar
  const auto parts = splitKey(key);
  YAML::Node walk;
  walk.reset(root_);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const YAML::Node& cur = walk;
    walk.reset(cur[parts[i]]);
  }
  walk[parts.back()] = resolved;
  base_dirs_.erase(key);
}

void Config::erase(const std::string& key) {
  const YAML::Node& root = root_;  // a const lookup adds no key
  if (!root[key]) return;
  root_.remove(key);
  for (auto it = base_dirs_.begin(); it != base_dirs_.end();) {
    it = it->first == key || it->first.rfind(key + ".", 0) == 0 ? base_dirs_.erase(it) : ++it;
  }
}

Config Config::section(const std::string& key) const {
  Config out;
  out.source_ = source_;
  const YAML::Node& root = root_;  // a const lookup adds no key
  if (!root[key]) return out;
  out.root_[key] = YAML::Clone(root[key]);
  for (const auto& [leaf, dir] : base_dirs_) {
    if (leaf == key || leaf.rfind(key + ".", 0) == 0) out.base_dirs_.emplace(leaf, dir);
  }
  return out;
}

std::vector<std::string> Config::leafKeys() const {
  std::vector<std::string> out;
  std::string path;
  collectLeaves(root_, path, out);
  std::sort(out.begin(), out.end());
  return out;
}

std::string Config::dump() const {
  YAML::Emitter em;
  em << root_;
  return std::string(em.c_str()) + "\n";
}

}  // namespace fictel::config
