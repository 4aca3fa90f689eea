// Why a simulated arm stopped: the safety checks of the Panda in torque mode (command validity,
// torque and torque-rate limits, joint position and velocity reflexes), as a latched record.
#pragma once

#include <array>
#include <string_view>

namespace fictel::sim {

enum class FaultKind {
  kNone,
  kNonFiniteTorque,  ///< a commanded torque is NaN or ±Inf
  kTorqueLimit,      ///< |τ_i| > τ_max,i
  kTorqueRateLimit,  ///< |τ_i − τ_i,last| / Δt > τ̇_max
  kPositionLimit,    ///< q_i outside [q_min,i, q_max,i] (reflex)
  kVelocityLimit,    ///< |q̇_i| > q̇_max,i (reflex)
  kCommandCount,     ///< step() got a different number of commands than the plant has arms
  kCollision,        ///< the (filtered) contact force on the arm exceeds its threshold (reflex)
};

/// Latched at the first violation; stays until the plant is rebuilt, like a real robot's error
/// that needs an operator's recovery. Holds its message in place (no allocation).
struct PlantFault {
  FaultKind kind = FaultKind::kNone;
  int joint = 0;                   ///< 1-based joint number (0 when not joint-specific)
  double value = 0.0;              ///< offending value [Nm, Nm/s, rad or rad/s]
  double limit = 0.0;              ///< the limit it broke
  double time = 0.0;               ///< [s] simulation time of the step that faulted
  std::array<char, 192> reason{};  ///< e.g. "joint 3 torque rate 1520 Nm/s exceeds 1000 Nm/s"

  bool active() const { return kind != FaultKind::kNone; }
  std::string_view message() const { return std::string_view(reason.data()); }
};

}  // namespace fictel::sim
