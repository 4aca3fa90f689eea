#include <algorithm>
#include <array>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/operator_controls.h>

#include "rig_view_parts.h"

namespace fictel::console {

// The console's switches through the controls a recording replays (operator_controls.h), so the
// page and a replay change the rig the same way.
bool applySwitch(scenarios::TeleopRig& rig, const ConsoleInput& in, double force_target_N) {
  const scenarios::OperatorControls from = scenarios::controlsOf(rig);
  scenarios::OperatorControls to = from;
  const std::uint32_t bit = detail::controlBit(in.which);
  if ((bit & scenarios::kTwoArmControlBits) != 0) return false;  // a one-arm rig has no pair
  to.bits = in.on ? (to.bits | bit) : (to.bits & ~bit);
  if (in.which == ConsoleSwitch::kForceControl) to.force_target_N = force_target_N;
  return applyControls(rig, from, to).empty();
}

using detail::copy3;
using detail::copyQuat;

void fillFrame(const scenarios::TeleopRig& rig, const Vec3& intent_p,
               const scenarios::RealtimeLoop& loop, double force_target_N, std::uint64_t inputs,
               ConsoleFrame& f) {
  const auto& plant = rig.replica().plant();
  f.cycle = loop.cycles();
  f.time_s = rig.time();
  copyBodyPoses(plant.model(), plant.data(), f);
  const math::Pose& tcp = rig.replicaPose();
  copy3(tcp.p, f.tcp_p);
  copyQuat(tcp.q, f.tcp_q);
  const replica::GateOutput& gate = rig.gate();
  copy3(gate.x_d.p, f.target_p);
  copyQuat(gate.x_d.q, f.target_q);
  f.commanded_p = rig.master().command().arms[0].p_W_ee_d;
  detail::copyWrench(rig.replica().wrench(), f.wrench);
  detail::fillMasterSide(rig, rig.masterNode().linkEnd().feedbackIn(), intent_p, force_target_N, f);
  const auto& nlpd = rig.replica().controller().ic().params().nlpd.linear;
  f.fic_saturation_m = nlpd.saturation;
  f.fic_max_force_N = nlpd.max_force;
  f.tracking_error_m = (gate.x_d.p - tcp.p).norm();
  f.hold_reason = static_cast<std::uint8_t>(gate.reason);
  f.holding = gate.state != replica::GateState::kFollowing;
  const link::Feedback& fb = rig.lastFeedback();
  f.replica_status = fb.status;
  f.arm_status = fb.arms[0].status;
  f.plant_fault = (fb.arms[0].status & link::kArmPlantFault) != 0;
  f.fc_active = (fb.arms[0].status & link::kArmForceControlActive) != 0;
  f.load_compensation = gate.switches.load_compensation;
  f.postural_pd = gate.switches.postural;
  f.dynamics_compensation = gate.switches.dynamics_compensation;
  f.fc_enabled = rig.master().switches().force[0].enabled;
  detail::jointMargins(rig.replica().model().limits(), rig.replicaStateBefore().q, f.joint_margin);
  detail::trackingLag(rig.replicaNode().trackingMargin(), f.tracking_lag_s, f.weak_direction);
  detail::envelopeClearance(rig.replica().controller().params().ma.envelope, tcp.p,
                            f.envelope_clearance_m, f.envelope_nearest);
  f.arm_count = 1;
  f.qp_failures = static_cast<std::uint64_t>(rig.replica().output().ma.failures);
  f.deadline_misses = loop.deadlineMisses();
  f.cycle_work_max_us = loop.maxWork() * 1e6;
  f.inputs = inputs;
}

std::string sceneInfo(const scenarios::TeleopRig& rig, const std::string& scenario,
                      double drive_speed_m_s, double drive_rate_rad_s, double workspace_radius_m,
                      bool interactive) {
  const auto& nlpd = rig.replica().controller().ic().params().nlpd.linear;
  const double scale = rig.master().params().mapping.translation_scale;
  return nlohmann::json{
      {"scenario", scenario},
      {"interactive", interactive},
      {"period_s", kConsolePeriod_s},
      {"drive_speed_m_s", drive_speed_m_s},
      {"drive_rate_rad_s", drive_rate_rad_s},
      {"workspace_radius_m", workspace_radius_m},
      {"translation_scale", scale},
      {"fic_saturation_m", nlpd.saturation},
      {"fic_max_force_N", nlpd.max_force},
      {"delay_s", rig.linkConfig().delay_s},
      {"loss", rig.linkConfig().loss},
      {"feedback_hz", rig.linkConfig().feedback_hz},
      {"max_delay_s", scenarios::sizingDelay(rig.linkConfig()) - rig.linkConfig().jitter_s},
      {"switches",
       std::vector<std::string_view>(kSwitchNames.begin(), kSwitchNames.begin() + kOneArmSwitches)},
      {"arm_count", 1},
      {"arms",
       nlohmann::json::array(
           {{{"name", "arm"}, {"joint_bodies", detail::jointBodies(rig.replica().plant(), 0)}}})},
      {"envelope", detail::envelopeJson(rig.replica().controller().params().ma.envelope)},
      {"force_target_max_N", kMaxForceTarget_N}}
      .dump();
}

}  // namespace fictel::console
