// Validation messages of the master module: "<prefix>.<field> (<value>) <requirement>".
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include <fictel/math/types.h>

namespace fictel::master::detail {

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

/// "" when q is finite and unit within 1e-9.
inline std::string checkUnitQuaternion(std::string_view prefix, const char* field, const Quat& q) {
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1.0) > 1e-9) {
    return fieldMessage(prefix, field, q.norm(), "(norm) must be a finite unit quaternion");
  }
  return {};
}

}  // namespace fictel::master::detail
