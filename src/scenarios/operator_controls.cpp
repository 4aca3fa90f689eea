#include <algorithm>
#include <cmath>

#include <fictel/scenarios/operator_controls.h>

namespace fictel::scenarios {
namespace {

constexpr std::uint32_t kPressBits = kControlStop | kControlStopReset;

bool on(std::uint32_t bits, std::uint32_t bit) {
  return (bits & bit) != 0;
}

// STOP or Reset where its bit rises, then the link where delay or loss differ (either rig).
template <class Rig>
std::string pressesAndLink(Rig& rig, const OperatorControls& from, const OperatorControls& to) {
  if (on(to.bits, kControlStop) && !on(from.bits, kControlStop)) rig.requestStop();
  if (on(to.bits, kControlStopReset) && !on(from.bits, kControlStopReset)) {
    rig.requestStopReset();
  }
  if (to.delay_s != from.delay_s || to.loss != from.loss) {
    return rig.setLinkImpairment(to.delay_s, to.loss);
  }
  return {};
}

// The master's own switches (not per arm) that differ between the two, taken from `to`.
void takeMasterSwitches(std::uint32_t changed, std::uint32_t to, master::MasterSwitches& s) {
  const auto take = [&](std::uint32_t bit, bool& field) {
    if (on(changed, bit)) field = on(to, bit);
  };
  take(kControlHapticFeedback, s.haptic_feedback);
  take(kControlLimitFeedback, s.replica_limit_feedback);
  take(kControlCoordination, s.multi_arm_coordination);
  take(kControlRelativeCartesian, s.relative_cartesian);
  if (on(changed, kControlVelocityMode)) {
    s.mode =
        on(to, kControlVelocityMode) ? link::TeleopMode::kVelocity : link::TeleopMode::kPosition;
  }
}

}  // namespace

link::ForceControlCommand forceCommand(bool enabled, double push_N) {
  link::ForceControlCommand fc;
  fc.enabled = enabled;
  fc.axes = 1u << 2;
  fc.h_d_W = {0.0, 0.0, -push_N, 0.0, 0.0, 0.0};
  return fc;
}

OperatorControls controlsOf(const TeleopRig& rig) {
  const master::MasterSwitches& s = rig.master().switches();
  const auto& terms = s.interaction[0];
  OperatorControls c;
  const auto set = [&c](bool b, std::uint32_t bit) {
    if (b) c.bits |= bit;
  };
  set(s.force[0].enabled, kControlForce);
  set(terms.load_compensation, kControlLoadCompensation);
  set(terms.postural_pd, kControlPosturalPd);
  set(terms.dynamics_compensation, kControlDynamicsCompensation);
  set(s.haptic_feedback, kControlHapticFeedback);
  set(s.replica_limit_feedback, kControlLimitFeedback);
  set(s.mode == link::TeleopMode::kVelocity, kControlVelocityMode);
  c.force_target_N = std::max(0.0, -s.force[0].h_d_W[2]);
  c.delay_s = rig.linkConfig().delay_s;
  c.loss = rig.linkConfig().loss;
  return c;
}

std::string applyControls(TeleopRig& rig, const OperatorControls& from,
                          const OperatorControls& to) {
  if ((to.bits & kTwoArmControlBits) != 0) {
    return "a two-arm control (coordination, the relative term, an arm selection) in a one-arm "
           "run";
  }
  const std::uint32_t changed = (from.bits ^ to.bits) & ~kPressBits;
  const bool push_changed = on(to.bits, kControlForce) && to.force_target_N != from.force_target_N;
  if (changed != 0 || push_changed) {
    master::MasterSwitches s = rig.master().switches();
    auto& terms = s.interaction[0];
    const auto take = [&](std::uint32_t bit, bool& field) {
      if (on(changed, bit)) field = on(to.bits, bit);
    };
    if (on(changed, kControlForce) || push_changed) {
      s.force[0] = forceCommand(on(to.bits, kControlForce), to.force_target_N);
    }
    take(kControlLoadCompensation, terms.load_compensation);
    take(kControlPosturalPd, terms.postural_pd);
    take(kControlDynamicsCompensation, terms.dynamics_compensation);
    takeMasterSwitches(changed, to.bits, s);
    if (!rig.setSwitches(s)) return "the master refused the switches";
  }
  return pressesAndLink(rig, from, to);
}

OperatorControls controlsOf(const TwoArmTeleopRig& rig) {
  const master::MasterSwitches& s = rig.master().switches();
  // As asked (applied at the master's next update); coordination moves both arms.
  const link::ArmMask selected =
      s.multi_arm_coordination ? link::kAllArms : rig.master().requestedArms();
  const auto& terms = s.interaction[0];
  OperatorControls c;
  const auto set = [&c](bool b, std::uint32_t bit) {
    if (b) c.bits |= bit;
  };
  for (std::size_t h = 0; h < 2; ++h) {
    if ((selected & (1u << h)) == 0 || !s.force[h].enabled) continue;
    set(true, kControlForce);
    c.force_target_N = std::max(0.0, -s.force[h].h_d_W[2]);
  }
  set(terms.load_compensation, kControlLoadCompensation);
  set(terms.postural_pd, kControlPosturalPd);
  set(terms.dynamics_compensation, kControlDynamicsCompensation);
  set(s.haptic_feedback, kControlHapticFeedback);
  set(s.replica_limit_feedback, kControlLimitFeedback);
  set(s.mode == link::TeleopMode::kVelocity, kControlVelocityMode);
  set(s.multi_arm_coordination, kControlCoordination);
  set(s.relative_cartesian, kControlRelativeCartesian);
  set((selected & 1u) != 0, kControlArmLeft);
  set((selected & 2u) != 0, kControlArmRight);
  c.delay_s = rig.linkConfig().delay_s;
  c.loss = rig.linkConfig().loss;
  return c;
}

std::string applyControls(TwoArmTeleopRig& rig, const OperatorControls& from,
                          const OperatorControls& to) {
  const auto arms = static_cast<link::ArmMask>((on(to.bits, kControlArmLeft) ? 1u : 0u) |
                                               (on(to.bits, kControlArmRight) ? 2u : 0u));
  if (arms == 0) return "no arm selected (kControlArmLeft, kControlArmRight)";
  const std::uint32_t changed = (from.bits ^ to.bits) & ~kPressBits;
  // The selection first: the FC below acts on the arms `to` selects. Coordination moves the
  // object with both hands: switched on, it selects both; a single arm is refused while it is on.
  if (on(to.bits, kControlCoordination) && arms != link::kAllArms) {
    return "a single arm selected while coordination is on";
  }
  if (on(changed, kControlArmLeft | kControlArmRight | kControlCoordination) &&
      arms != rig.master().requestedArms() && !rig.selectArms(arms)) {
    return "the master refused the arm selection";
  }
  const bool push_changed = on(to.bits, kControlForce) && to.force_target_N != from.force_target_N;
  if (changed != 0 || push_changed) {
    master::MasterSwitches s = rig.master().switches();
    const auto take = [&](std::uint32_t bit, bool& field) {
      if (on(changed, bit)) field = on(to.bits, bit);
    };
    for (std::size_t h = 0; h < 2; ++h) {
      if ((on(changed, kControlForce) || push_changed) && (arms & (1u << h)) != 0) {
        s.force[h] = forceCommand(on(to.bits, kControlForce), to.force_target_N);
      }
      auto& terms = s.interaction[h];
      take(kControlLoadCompensation, terms.load_compensation);
      take(kControlPosturalPd, terms.postural_pd);
      take(kControlDynamicsCompensation, terms.dynamics_compensation);
    }
    takeMasterSwitches(changed, to.bits, s);
    if (!rig.setSwitches(s)) return "the master refused the switches";
  }
  return pressesAndLink(rig, from, to);
}

ControlsTrack::ControlsTrack(const config::Config& c) {
  const auto rows = c.rows("teleop.keyframes", 6, 11);
  const bool with_controls = !rows.empty() && rows.front().size() == 11;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const std::string field = "config field 'teleop.keyframes[" + std::to_string(i) + "]";
    if ((r.size() == 11) != with_controls) {
      throw config::ConfigError(field + "' has " + std::to_string(r.size()) +
                                " numbers: with the controls columns (11) every row has them");
    }
    if (!with_controls) continue;
    const auto bad = [&](int column, const char* what) {
      return config::ConfigError(field + "[" + std::to_string(column) + "]' (" + what + ")");
    };
    if (!(r[7] >= 0.0 && r[7] <= kControlBitsMask) || r[7] != std::floor(r[7])) {
      throw bad(7, "controls must be an integer in [0, 8191]");
    }
    if (!(r[8] >= 0.0 && r[8] <= kMaxControlForce_N)) {
      throw bad(8, "fc_N must be in [0, 100] N");
    }
    if (!(r[9] >= 0.0 && r[9] <= kMaxControlDelay_s)) throw bad(9, "delay_s must be in [0, 30] s");
    if (!(r[10] >= 0.0 && r[10] <= 1.0)) throw bad(10, "loss must be in [0, 1]");
    // The times are the keyframe script's (checked there: in order).
    rows_.push_back({r[0], {static_cast<std::uint32_t>(r[7]), r[8], r[9], r[10]}});
  }
}

void refuseControls(const config::Config& c, const std::string& run) {
  if (ControlsTrack(c).empty()) return;
  throw config::ConfigError(
      "config field 'teleop.keyframes' carries a console's controls "
      "(11 columns), which " +
      run + " does not replay: fictel run free-space|contact|contact-hold|bimanual-teleop does");
}

double ControlsTrack::maxDelay() const {
  double d = 0.0;
  for (const Row& r : rows_) d = std::max(d, r.controls.delay_s);
  return d;
}

void ControlsTrack::apply(TeleopRig& rig, double t) {
  applyTo(rig, t);
}

void ControlsTrack::apply(TwoArmTeleopRig& rig, double t) {
  applyTo(rig, t);
}

template <class Rig>
void ControlsTrack::applyTo(Rig& rig, double t) {
  if (rows_.empty() || rows_.front().time_s > t) return;
  std::size_t now = next_;
  while (now < rows_.size() && rows_[now].time_s <= t) ++now;
  if (now == next_) return;  // still the row applied last
  next_ = now;
  const std::size_t row = now - 1;
  if (!started_) {
    // The first row is where the session started: the run's own switches and link stand (a
    // replay with --set keeps them); only a press in it is applied. Later rows apply the
    // operator's changes.
    started_ = true;
    applied_ = rows_.front().controls;
    applied_.bits &= ~kPressBits;
  }
  const OperatorControls& to = rows_[row].controls;
  const bool press = (to.bits & ~applied_.bits & kPressBits) != 0;
  if (press || ((to.bits ^ applied_.bits) & ~kPressBits) != 0 || to.delay_s != applied_.delay_s ||
      to.loss != applied_.loss ||
      ((to.bits & kControlForce) != 0 && to.force_target_N != applied_.force_target_N)) {
    ++changes_;
  }
  const std::string refused = applyControls(rig, applied_, to);
  if (!refused.empty()) {
    throw config::ConfigError("config field 'teleop.keyframes[" + std::to_string(row) +
                              "]' (controls): " + refused);
  }
  applied_ = rows_[row].controls;
}

}  // namespace fictel::scenarios
