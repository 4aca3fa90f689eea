// Parameter validation shared by every module's validate(): messages of the form
// "<prefix>.<field> (<value>) <requirement>", so a bad value is always reported by name.
// For configure time only (builds strings); never called on the 1 kHz path.
#pragma once

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>

#include <fictel/math/tolerances.h>
#include <fictel/math/types.h>

namespace fictel::params {

inline std::string join(std::string_view prefix, std::string_view child) {
  std::string s(prefix);
  s += '.';
  s += child;
  return s;
}

inline std::string fieldMessage(std::string_view prefix, const char* field, double value,
                                const char* requirement) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%.*s.%s (%g) %s", static_cast<int>(prefix.size()), prefix.data(),
                field, value, requirement);
  return buf;
}

/// "" when value is finite and > 0 (strict) or ≥ 0, else the message.
inline std::string checkNonNegative(std::string_view prefix, const char* field, double value,
                                    bool strictly_positive) {
  if (!std::isfinite(value)) return fieldMessage(prefix, field, value, "must be finite");
  if (strictly_positive && !(value > 0.0)) {
    return fieldMessage(prefix, field, value, "must be positive");
  }
  if (!strictly_positive && value < 0.0) return fieldMessage(prefix, field, value, "must be >= 0");
  return {};
}

/// One scalar field for checkFields().
struct Field {
  const char* name;
  double value;
  bool strictly_positive;  ///< > 0 when true, ≥ 0 otherwise
};

/// The first failing field's message (checkNonNegative), or "" when all pass.
inline std::string checkFields(std::string_view prefix, std::initializer_list<Field> fields) {
  for (const Field& f : fields) {
    if (auto err = checkNonNegative(prefix, f.name, f.value, f.strictly_positive); !err.empty()) {
      return err;
    }
  }
  return {};
}

/// "" when q is finite and unit within kUnitQuaternionTolerance.
inline std::string checkUnitQuaternion(std::string_view prefix, const char* field, const Quat& q) {
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > math::kUnitQuaternionTolerance) {
    return fieldMessage(prefix, field, q.norm(), "(norm) must be a finite unit quaternion");
  }
  return {};
}

}  // namespace fictel::params
