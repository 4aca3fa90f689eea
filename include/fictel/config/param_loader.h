// Loads a parameter struct from a configuration through the struct's own declarations
// (describeParams, math/param_table.h): every declared key is required, typed and checked
// against its bounds, and an error names the key, the bound and the unit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/config/config.h>
#include <fictel/math/param_table.h>

namespace fictel::config {

class ParamLoader {
 public:
  ParamLoader(const Config& c, std::string_view prefix) : c_(c), paths_(prefix) {}
  void enter(const char* key) { paths_.enter(key); }
  void leave() { paths_.leave(); }

  void operator()(double& v, const params::Info& info);
  void operator()(JointVec& v, const params::Info& info);
  void operator()(Vec3& v, const params::Info& info);
  void operator()(bool& v, const params::Info& info);
  void operator()(std::string& v, const params::Info& info);
  void operator()(std::uint64_t& v, const params::Info& info);
  template <class E>
  void operator()(const params::Choice<E>& c, const params::Info& info) {
    const std::string key = paths_.path(info.key);
    if (skip(key, info)) return;
    const std::string read = c_.text(key);
    for (const auto& n : c.names) {
      if (read == n.name) {
        c.value = n.value;
        return;
      }
    }
    throw ConfigError("config field '" + key + "' must be " + c.alternatives() + ", got '" + read +
                      "'");
  }

 private:
  /// An optional key the config leaves out keeps the struct's value.
  bool skip(const std::string& key, const params::Info& info) const {
    return info.optional && !c_.has(key);
  }
  double checked(const std::string& key, double v, const params::Info& info) const;
  const Config& c_;
  params::PathStack paths_;
};

/// Reads every declared parameter of `p` from section `prefix` of `c` (ConfigError naming the
/// key on a missing, mistyped or out-of-bounds value); fields the declarations leave out keep
/// their values.
template <class Struct>
void loadDeclared(const Config& c, std::string_view prefix, Struct& p) {
  ParamLoader loader(c, prefix);
  describeParams(p, loader);
}

}  // namespace fictel::config
