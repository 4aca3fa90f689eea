// What the one-arm and the two-arm views of a rig share (rig_view.cpp, two_arm_rig_view.cpp):
// copies into the frame's fixed arrays, an arm's residual ranges and envelope clearance, and
// the scene info's parts. The frame helpers never allocate.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/console/console_frame.h>
#include <fictel/console/console_input.h>
#include <fictel/master/master_controller.h>
#include <fictel/math/types.h>
#include <fictel/replica/tracking_margin.h>
#include <fictel/replica/workspace_envelope.h>
#include <fictel/robot/arm_state.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/sim/arm_plant.h>

namespace fictel::console::detail {

/// The control bit (scenarios/operator_controls.h) a switch of the page sets.
inline std::uint32_t controlBit(ConsoleSwitch which) {
  switch (which) {
    case ConsoleSwitch::kForceControl:
      return scenarios::kControlForce;
    case ConsoleSwitch::kLoadCompensation:
      return scenarios::kControlLoadCompensation;
    case ConsoleSwitch::kPosturalPd:
      return scenarios::kControlPosturalPd;
    case ConsoleSwitch::kDynamicsCompensation:
      return scenarios::kControlDynamicsCompensation;
    case ConsoleSwitch::kHapticFeedback:
      return scenarios::kControlHapticFeedback;
    case ConsoleSwitch::kLimitFeedback:
      return scenarios::kControlLimitFeedback;
    case ConsoleSwitch::kVelocityMode:
      return scenarios::kControlVelocityMode;
    case ConsoleSwitch::kCoordination:
      return scenarios::kControlCoordination;
    case ConsoleSwitch::kRelativeCartesian:
      return scenarios::kControlRelativeCartesian;
  }
  return 0;
}

template <std::size_t N>
void copy3(const Vec3& v, std::array<double, N>& out) {
  for (int i = 0; i < 3; ++i) out[static_cast<std::size_t>(i)] = v[i];
}

inline void copyQuat(const Quat& q, std::array<double, 4>& out) {
  out = {q.w(), q.x(), q.y(), q.z()};
}

inline void copyWrench(const Vec6& h, std::array<double, 6>& out) {
  for (int i = 0; i < 6; ++i) out[static_cast<std::size_t>(i)] = h[i];
}

/// Each joint's distance to its nearer limit over half its range, in [0, 1].
inline void jointMargins(const robot::JointLimits& lim, const JointVec& q,
                         std::array<float, 7>& out) {
  for (int i = 0; i < 7; ++i) {
    const double half = 0.5 * (lim.q_max[i] - lim.q_min[i]);
    const double margin = std::min(q[i] - lim.q_min[i], lim.q_max[i] - q[i]) / half;
    out[static_cast<std::size_t>(i)] = static_cast<float>(std::clamp(margin, 0.0, 1.0));
  }
}

inline void trackingLag(const replica::TrackingMargin& m, float& lag_s,
                        std::array<float, 6>& direction) {
  lag_s = static_cast<float>(m.lag_s);
  for (int i = 0; i < 6; ++i) {
    direction[static_cast<std::size_t>(i)] = static_cast<float>(m.direction[i]);
  }
}

/// The tool's clearance to the envelope's nearest boundary [m] and which it is (−1 the box,
/// k ≥ 0 forbidden sphere k, −2 no envelope: clearance 0).
inline void envelopeClearance(const replica::WorkspaceEnvelope& env, const Vec3& tool,
                              double& clearance_m, int& nearest_index) {
  nearest_index = -2;
  clearance_m = 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  if (env.box) {
    nearest = std::min((tool - env.box_min).minCoeff(), (env.box_max - tool).minCoeff());
    nearest_index = -1;
  }
  for (std::size_t k = 0; k < env.forbidden.size(); ++k) {
    const double d = (tool - env.forbidden[k].center).norm() - env.forbidden[k].radius;
    if (d < nearest) {
      nearest = d;
      nearest_index = static_cast<int>(k);
    }
  }
  if (nearest_index != -2) clearance_m = nearest;
}

/// An arm's view into the frame's own fields (arm 0's; a second arm stays in ConsoleFrame::arm1).
inline void putArm0(const ConsoleArmView& a, ConsoleFrame& f) {
  f.tcp_p = a.tcp_p;
  f.tcp_q = a.tcp_q;
  f.target_p = a.target_p;
  f.target_q = a.target_q;
  f.commanded_p = a.commanded_p;
  f.wrench = a.wrench;
  f.tracking_error_m = a.tracking_error_m;
  f.joint_margin = a.joint_margin;
  f.tracking_lag_s = a.tracking_lag_s;
  f.weak_direction = a.weak_direction;
  f.envelope_clearance_m = a.envelope_clearance_m;
  f.envelope_nearest = a.envelope_nearest;
  f.hold_reason = a.hold_reason;
  f.holding = a.holding;
  f.arm_status = a.arm_status;
  f.fc_active = a.fc_active;
}

/// What the master's side shows, of a one- or two-arm teleoperation rig: the device (the force
/// it renders, the handle, the grasp), where the hand wants the handle, the link's measured delay
/// and round trip (from the master's feedback receiver `fb_in`), K_H, the link as set, the
/// operator state and the master's switches.
template <class Rig, class FeedbackIn>
void fillMasterSide(const Rig& rig, const FeedbackIn& fb_in, const Vec3& intent_p,
                    double force_target_N, ConsoleFrame& f) {
  copy3(Vec3(rig.device().renderedWrench().template head<3>()), f.felt_force);
  copy3(rig.device().pose().p, f.handle_p);
  copy3(intent_p, f.intent_p);
  if (fb_in.hasMessage()) {
    f.one_way_delay_s = fb_in.monitor().lastLatency();
    f.round_trip_s = fb_in.monitor().lastArrivalTime() - fb_in.latest().last_command_send_time_s;
  }
  f.k_h = rig.master().command().k_h;
  f.grasp = rig.device().grasp();
  f.force_target_N = force_target_N;
  f.link_delay_s = rig.linkConfig().delay_s;
  f.link_loss = rig.linkConfig().loss;
  f.operator_state = static_cast<std::uint8_t>(rig.master().state());
  const master::MasterSwitches& s = rig.master().switches();
  f.haptic_feedback = s.haptic_feedback;
  f.limit_feedback = s.replica_limit_feedback;
  f.velocity_mode = s.mode == link::TeleopMode::kVelocity;
}

/// The MuJoCo body each of arm `arm`'s joints moves (the page tints it near a limit).
inline std::vector<int> jointBodies(const sim::ArmPlant& plant, int arm) {
  std::vector<int> bodies;
  for (const int j : plant.joints(arm).joint_id) bodies.push_back(plant.model().jnt_bodyid[j]);
  return bodies;
}

/// The safety envelope for the page to draw: {box: {min, max} or null, spheres: [{c, r}]}.
inline nlohmann::json envelopeJson(const replica::WorkspaceEnvelope& env) {
  const auto vec = [](const Vec3& v) { return std::array<double, 3>{v.x(), v.y(), v.z()}; };
  nlohmann::json spheres = nlohmann::json::array();
  for (const replica::ForbiddenSphere& s : env.forbidden) {
    spheres.push_back({{"c", vec(s.center)}, {"r", s.radius}});
  }
  return {{"box", env.box ? nlohmann::json{{"min", vec(env.box_min)}, {"max", vec(env.box_max)}}
                          : nlohmann::json(nullptr)},
          {"spheres", spheres}};
}

}  // namespace fictel::console::detail
