// Field rules shared by encode (refuse to send) and decode (refuse to accept).
#include <cmath>
#include <cstddef>
#include <string>

#include <fictel/link/codec.h>

#include "field_names.h"

namespace fictel::link {
namespace {

constexpr CodecStatus kOk{};

template <std::size_t N>
CodecStatus checkBounded(const std::array<double, N>& a, double bound, const char* field) {
  for (const double v : a) {
    if (!std::isfinite(v)) return {CodecError::kNonFinite, field};
  }
  for (const double v : a) {
    if (std::abs(v) > bound) return {CodecError::kOutOfRange, field};
  }
  return kOk;
}

CodecStatus checkUnitQuaternion(const std::array<double, 4>& q, const char* field) {
  for (const double v : q) {
    if (!std::isfinite(v)) return {CodecError::kNonFinite, field};
  }
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  // Written so that a NaN norm (cannot happen after the finiteness check) would also fail.
  if (!(std::abs(norm - 1.0) <= kUnitQuaternionTolerance)) {
    return {CodecError::kNotUnitQuaternion, field};
  }
  return kOk;
}

CodecStatus checkEnergy(double e, const char* field) {
  if (!std::isfinite(e)) return {CodecError::kNonFinite, field};
  if (e < 0.0 || e > kMaxChannelEnergy_j) return {CodecError::kOutOfRange, field};
  return kOk;
}

CodecStatus checkHeader(const MessageHeader& h, const char* version_field, const char* time_field) {
  if (h.protocol_version != kProtocolVersion) return {CodecError::kBadVersion, version_field};
  if (!std::isfinite(h.send_time_s)) return {CodecError::kNonFinite, time_field};
  if (h.send_time_s < 0.0) return {CodecError::kOutOfRange, time_field};
  return kOk;
}

bool validArmMask(ArmMask m) {
  return m != 0 && (m & ~kAllArms) == 0;
}

CodecStatus validateArm(const ArmCommand& arm, const fields::ArmCommandNames& names) {
  if (auto s = checkBounded(arm.p_W_ee_d, kMaxAbsPosition_m, names.p_W_ee_d); !s.ok()) return s;
  if (auto s = checkUnitQuaternion(arm.q_W_ee_d, names.q_W_ee_d); !s.ok()) return s;
  if (auto s = checkBounded(arm.v_W_ee_d, kMaxAbsTwist, names.v_W_ee_d); !s.ok()) return s;
  if (auto s = checkBounded(arm.force.h_d_W, kMaxAbsWrench, names.h_d_W); !s.ok()) return s;
  if ((arm.force.axes & ~kAllAxes) != 0) return {CodecError::kOutOfRange, names.force_axes};
  if (auto s = checkEnergy(arm.channel_energy_j, names.channel_energy_j); !s.ok()) return s;
  if (auto s = checkBounded(arm.wave_integral, kMaxAbsWaveIntegral, names.wave_integral); !s.ok()) {
    return s;
  }
  return kOk;
}

CodecStatus validateArm(const ArmFeedback& arm, const fields::ArmFeedbackNames& names) {
  if (auto s = checkBounded(arm.h_e_W, kMaxAbsWrench, names.h_e_W); !s.ok()) return s;
  if (auto s = checkBounded(arm.p_W_ee, kMaxAbsPosition_m, names.p_W_ee); !s.ok()) return s;
  if (auto s = checkUnitQuaternion(arm.q_W_ee, names.q_W_ee); !s.ok()) return s;
  if ((arm.status & ~kKnownArmStatus) != 0) return {CodecError::kOutOfRange, names.status};
  if (auto s = checkEnergy(arm.channel_energy_j, names.channel_energy_j); !s.ok()) return s;
  if (auto s = checkBounded(arm.wave_integral, kMaxAbsWaveIntegral, names.wave_integral); !s.ok()) {
    return s;
  }
  return kOk;
}

}  // namespace

CodecStatus validate(const Command& msg) {
  if (auto s =
          checkHeader(msg.header, "command.header.protocol_version", "command.header.send_time_s");
      !s.ok()) {
    return s;
  }
  if (!validArmMask(msg.target_arms)) return {CodecError::kOutOfRange, "command.target_arms"};
  if (static_cast<std::uint8_t>(msg.mode) >= kTeleopModeCount) {
    return {CodecError::kBadEnum, "command.mode"};
  }
  if (static_cast<std::uint8_t>(msg.operator_state) >= kOperatorStateCount) {
    return {CodecError::kBadEnum, "command.operator_state"};
  }
  if (static_cast<std::uint8_t>(msg.channel_passivity) >= kChannelPassivityCount) {
    return {CodecError::kBadEnum, "command.channel_passivity"};
  }
  if (!std::isfinite(msg.k_h)) return {CodecError::kNonFinite, "command.k_h"};
  if (msg.k_h < 0.0 || msg.k_h > 1.0) return {CodecError::kOutOfRange, "command.k_h"};
  for (int i = 0; i < kMaxArms; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (auto s = validateArm(msg.arms[idx], fields::kArmCommand[idx]); !s.ok()) return s;
  }
  return kOk;
}

CodecStatus validate(const Feedback& msg) {
  if (auto s = checkHeader(msg.header, "feedback.header.protocol_version",
                           "feedback.header.send_time_s");
      !s.ok()) {
    return s;
  }
  if (!validArmMask(msg.active_arms)) return {CodecError::kOutOfRange, "feedback.active_arms"};
  if ((msg.status & ~kKnownReplicaStatus) != 0) {
    return {CodecError::kOutOfRange, "feedback.status"};
  }
  if (!std::isfinite(msg.last_command_send_time_s)) {
    return {CodecError::kNonFinite, "feedback.last_command_send_time_s"};
  }
  if (msg.last_command_send_time_s < 0.0) {
    return {CodecError::kOutOfRange, "feedback.last_command_send_time_s"};
  }
  for (int i = 0; i < kMaxArms; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (auto s = validateArm(msg.arms[idx], fields::kArmFeedback[idx]); !s.ok()) return s;
  }
  return kOk;
}

const char* toString(CodecError error) {
  switch (error) {
    case CodecError::kOk:
      return "ok";
    case CodecError::kBufferTooSmall:
      return "buffer too small";
    case CodecError::kTruncated:
      return "truncated";
    case CodecError::kBadMagic:
      return "bad magic";
    case CodecError::kBadLength:
      return "bad length";
    case CodecError::kBadChecksum:
      return "bad checksum";
    case CodecError::kBadVersion:
      return "unsupported version";
    case CodecError::kBadType:
      return "bad message type";
    case CodecError::kNonFinite:
      return "non-finite value";
    case CodecError::kOutOfRange:
      return "value out of range";
    case CodecError::kNotUnitQuaternion:
      return "quaternion not unit";
    case CodecError::kBadEnum:
      return "enum value out of range";
  }
  return "unknown codec error";
}

std::string describe(const CodecStatus& status) {
  if (status.ok()) return "ok";
  return std::string(toString(status.error)) + " in " + status.field;
}

}  // namespace fictel::link
