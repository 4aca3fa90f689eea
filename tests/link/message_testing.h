// Random messages and bit-exact comparison for the link tests.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include <fictel/link/messages.h>

namespace fictel::link::testing {

inline bool sameBits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}
template <std::size_t N>
bool sameBits(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i) {
    if (!sameBits(a[i], b[i])) return false;
  }
  return true;
}

/// First differing field, or "" when every field is bit-identical.
inline std::string firstDifference(const Command& a, const Command& b) {
  if (a.header.protocol_version != b.header.protocol_version) return "protocol_version";
  if (a.header.sequence != b.header.sequence) return "sequence";
  if (!sameBits(a.header.send_time_s, b.header.send_time_s)) return "send_time_s";
  if (a.target_arms != b.target_arms) return "target_arms";
  if (a.mode != b.mode) return "mode";
  if (a.operator_state != b.operator_state) return "operator_state";
  if (!sameBits(a.k_h, b.k_h)) return "k_h";
  if (a.relative_cartesian != b.relative_cartesian) return "relative_cartesian";
  if (a.multi_arm_coordination != b.multi_arm_coordination) return "multi_arm_coordination";
  if (a.channel_passivity != b.channel_passivity) return "channel_passivity";
  for (std::size_t i = 0; i < a.arms.size(); ++i) {
    const ArmCommand& x = a.arms[i];
    const ArmCommand& y = b.arms[i];
    const std::string arm = "arms[" + std::to_string(i) + "].";
    if (!sameBits(x.p_W_ee_d, y.p_W_ee_d)) return arm + "p_W_ee_d";
    if (!sameBits(x.q_W_ee_d, y.q_W_ee_d)) return arm + "q_W_ee_d";
    if (!sameBits(x.v_W_ee_d, y.v_W_ee_d)) return arm + "v_W_ee_d";
    if (x.force.enabled != y.force.enabled) return arm + "force.enabled";
    if (x.force.axes != y.force.axes) return arm + "force.axes";
    if (!sameBits(x.force.h_d_W, y.force.h_d_W)) return arm + "force.h_d_W";
    if (x.interaction.load_compensation != y.interaction.load_compensation) return arm + "lc";
    if (x.interaction.postural_pd != y.interaction.postural_pd) return arm + "pd";
    if (x.interaction.dynamics_compensation != y.interaction.dynamics_compensation) {
      return arm + "dc";
    }
    if (!sameBits(x.channel_energy_j, y.channel_energy_j)) return arm + "channel_energy_j";
    if (!sameBits(x.wave_integral, y.wave_integral)) return arm + "wave_integral";
  }
  return "";
}

inline std::string firstDifference(const Feedback& a, const Feedback& b) {
  if (a.header.protocol_version != b.header.protocol_version) return "protocol_version";
  if (a.header.sequence != b.header.sequence) return "sequence";
  if (!sameBits(a.header.send_time_s, b.header.send_time_s)) return "send_time_s";
  if (a.active_arms != b.active_arms) return "active_arms";
  if (a.status != b.status) return "status";
  if (a.last_command_sequence != b.last_command_sequence) return "last_command_sequence";
  if (!sameBits(a.last_command_send_time_s, b.last_command_send_time_s)) {
    return "last_command_send_time_s";
  }
  for (std::size_t i = 0; i < a.arms.size(); ++i) {
    const ArmFeedback& x = a.arms[i];
    const ArmFeedback& y = b.arms[i];
    const std::string arm = "arms[" + std::to_string(i) + "].";
    if (!sameBits(x.h_e_W, y.h_e_W)) return arm + "h_e_W";
    if (!sameBits(x.p_W_ee, y.p_W_ee)) return arm + "p_W_ee";
    if (!sameBits(x.q_W_ee, y.q_W_ee)) return arm + "q_W_ee";
    if (x.status != y.status) return arm + "status";
    if (!sameBits(x.channel_energy_j, y.channel_energy_j)) return arm + "channel_energy_j";
    if (!sameBits(x.wave_integral, y.wave_integral)) return arm + "wave_integral";
  }
  return "";
}

class MessageGenerator {
 public:
  explicit MessageGenerator(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool coin() { return (rng_() & 1u) != 0; }
  std::uint64_t bits() { return rng_(); }
  template <std::size_t N>
  std::array<double, N> vec(double bound) {
    std::array<double, N> a{};
    for (double& v : a) v = uniform(-bound, bound);
    return a;
  }
  std::array<double, 4> quat() {
    std::normal_distribution<double> n(0.0, 1.0);
    std::array<double, 4> q{};
    double norm = 0.0;
    while (norm < 1e-3) {
      for (double& v : q) v = n(rng_);
      norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    }
    for (double& v : q) v /= norm;
    return q;
  }
  ArmMask armMask() { return static_cast<ArmMask>(1 + rng_() % kAllArms); }

  Command command() {
    Command m;
    m.header.sequence = rng_();
    m.header.send_time_s = uniform(0.0, 1e5);
    m.target_arms = armMask();
    m.mode = static_cast<TeleopMode>(rng_() % kTeleopModeCount);
    m.operator_state = static_cast<OperatorState>(rng_() % kOperatorStateCount);
    const auto pick = rng_() % 8;  // the closed interval's ends are valid and must survive
    m.k_h = pick == 0 ? 0.0 : pick == 1 ? 1.0 : uniform(0.0, 1.0);
    m.relative_cartesian = coin();
    m.multi_arm_coordination = coin();
    m.channel_passivity = static_cast<ChannelPassivity>(rng_() % kChannelPassivityCount);
    for (ArmCommand& a : m.arms) {
      a.p_W_ee_d = vec<3>(2.0);
      a.q_W_ee_d = quat();
      a.v_W_ee_d = vec<6>(3.0);
      a.force.enabled = coin();
      a.force.axes = static_cast<AxisMask>(rng_() % (kAllAxes + 1));
      a.force.h_d_W = vec<6>(50.0);
      a.interaction.load_compensation = coin();
      a.interaction.postural_pd = coin();
      a.interaction.dynamics_compensation = coin();
      a.channel_energy_j = uniform(0.0, 1e3);
      a.wave_integral = vec<3>(1e3);
    }
    return m;
  }

  Feedback feedback() {
    Feedback m;
    m.header.sequence = rng_();
    m.header.send_time_s = uniform(0.0, 1e5);
    m.active_arms = armMask();
    m.status = static_cast<std::uint32_t>(rng_()) & kKnownReplicaStatus;
    m.last_command_sequence = rng_();
    m.last_command_send_time_s = uniform(0.0, 1e5);
    for (ArmFeedback& a : m.arms) {
      a.h_e_W = vec<6>(100.0);
      a.p_W_ee = vec<3>(2.0);
      a.q_W_ee = quat();
      a.status = static_cast<std::uint32_t>(rng_()) & kKnownArmStatus;
      a.channel_energy_j = uniform(0.0, 1e3);
      a.wave_integral = vec<3>(1e3);
    }
    return m;
  }

  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

}  // namespace fictel::link::testing
