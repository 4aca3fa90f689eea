#include <algorithm>
#include <cmath>
#include <limits>

#include <fictel/replica/workspace_envelope.h>

namespace fictel::replica {

std::string WorkspaceEnvelope::validate(std::string_view prefix) const {
  const std::string p(prefix);
  if (box) {
    for (int a = 0; a < 3; ++a) {
      const std::string i = "[" + std::to_string(a) + "]";
      if (!std::isfinite(box_min[a])) return p + ".workspace.min" + i + " must be finite";
      if (!std::isfinite(box_max[a])) return p + ".workspace.max" + i + " must be finite";
      if (!(box_min[a] < box_max[a])) {
        return p + ".workspace.min" + i + " must be below workspace.max" + i;
      }
    }
  }
  if (forbidden.size() > static_cast<std::size_t>(kMaxForbidden)) {
    return p + ".forbidden_spheres holds " + std::to_string(forbidden.size()) +
           " spheres; at most " + std::to_string(kMaxForbidden);
  }
  for (std::size_t k = 0; k < forbidden.size(); ++k) {
    const std::string row = p + ".forbidden_spheres[" + std::to_string(k) + "]";
    if (!forbidden[k].center.allFinite()) return row + " centre must be finite";
    if (!(std::isfinite(forbidden[k].radius) && forbidden[k].radius > 0.0)) {
      return row + " radius must be finite and > 0";
    }
  }
  if (!(std::isfinite(max_speed) && max_speed >= 0.0)) {
    return p + ".max_tool_speed_m_s must be finite and >= 0 (0: none)";
  }
  if (!(std::isfinite(max_angular_speed) && max_angular_speed >= 0.0)) {
    return p + ".max_tool_angular_speed_rad_s must be finite and >= 0 (0: none)";
  }
  return {};
}

double WorkspaceEnvelope::clearance(const Vec3& p) const {
  double c = std::numeric_limits<double>::infinity();
  if (box) c = std::min((p - box_min).minCoeff(), (box_max - p).minCoeff());
  for (const ForbiddenSphere& s : forbidden) c = std::min(c, (p - s.center).norm() - s.radius);
  return c;
}

}  // namespace fictel::replica
