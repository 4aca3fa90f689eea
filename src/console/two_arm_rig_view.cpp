#include <algorithm>
#include <array>

#include <nlohmann/json.hpp>

#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/console/two_arm_rig_view.h>
#include <fictel/link/message_conversions.h>
#include <fictel/link/messages.h>
#include <fictel/scenarios/operator_controls.h>

#include "rig_view_parts.h"

namespace fictel::console {

using detail::copy3;
using detail::copyQuat;

// Through the controls a recording replays (operator_controls.h), so the page and a replay
// change the rig the same way.
bool applySwitch(scenarios::TwoArmTeleopRig& rig, const ConsoleInput& in, double force_target_N) {
  const scenarios::OperatorControls from = scenarios::controlsOf(rig);
  scenarios::OperatorControls to = from;
  const std::uint32_t bit = detail::controlBit(in.which);
  to.bits = in.on ? (to.bits | bit) : (to.bits & ~bit);
  if (in.which == ConsoleSwitch::kForceControl) to.force_target_N = force_target_N;
  if (in.which == ConsoleSwitch::kCoordination && in.on) {
    to.bits |= scenarios::kControlArmLeft | scenarios::kControlArmRight;
  }
  return scenarios::applyControls(rig, from, to).empty();
}

bool applyArmSelection(scenarios::TwoArmTeleopRig& rig, std::uint8_t arms) {
  const scenarios::OperatorControls from = scenarios::controlsOf(rig);
  scenarios::OperatorControls to = from;
  to.bits &= ~(scenarios::kControlArmLeft | scenarios::kControlArmRight);
  if ((arms & 1u) != 0) to.bits |= scenarios::kControlArmLeft;
  if ((arms & 2u) != 0) to.bits |= scenarios::kControlArmRight;
  return scenarios::applyControls(rig, from, to).empty();
}

namespace {

// Arm h as the console shows it.
void fillArm(const scenarios::TwoArmTeleopRig& rig, int h, ConsoleArmView& a) {
  const auto k = static_cast<std::size_t>(h);
  const math::Pose tcp = rig.replica().tcp(h);
  copy3(tcp.p, a.tcp_p);
  copyQuat(tcp.q, a.tcp_q);
  const replica::GateOutput& gate = rig.gate(h);
  // Coordinated, each hand's target is where the object's target puts it, not its own command.
  const math::Pose& target =
      rig.replica().output().coordinated
          ? rig.replica().controller().coordination().output().arm[k].x_target
          : gate.x_d;
  copy3(target.p, a.target_p);
  copyQuat(target.q, a.target_q);
  a.commanded_p = rig.master().command().arms[k].p_W_ee_d;
  // h_e as the feedback carries it (the joint-torque estimate, or a sensor's: the chip's domes).
  a.wrench = rig.lastFeedback().arms[k].h_e_W;
  a.tracking_error_m = (target.p - tcp.p).norm();
  detail::jointMargins(rig.replica().model(h).limits(), rig.statesBefore()[k].q, a.joint_margin);
  detail::trackingLag(rig.trackingMargin(h), a.tracking_lag_s, a.weak_direction);
  detail::envelopeClearance(rig.replica().controller().arm(h).params().ma.envelope, tcp.p,
                            a.envelope_clearance_m, a.envelope_nearest);
  a.hold_reason = static_cast<std::uint8_t>(gate.reason);
  a.holding = gate.state != replica::GateState::kFollowing;
  a.arm_status = rig.lastFeedback().arms[k].status;
  a.fc_active = (a.arm_status & link::kArmForceControlActive) != 0;
}

}  // namespace

void fillFrame(const scenarios::TwoArmTeleopRig& rig, const Vec3& intent_p,
               const scenarios::RealtimeLoop& loop, double force_target_N, std::uint64_t inputs,
               ConsoleFrame& f) {
  const sim::ArmPlant& plant = rig.replica().plant();
  f.cycle = loop.cycles();
  f.time_s = rig.time();
  copyBodyPoses(plant.model(), plant.data(), f);

  // Arm 0 in the frame's own fields, arm 1 in arm1.
  ConsoleArmView left;
  fillArm(rig, 0, left);
  fillArm(rig, 1, f.arm1);
  detail::putArm0(left, f);

  detail::fillMasterSide(rig, rig.masterEnd().feedbackIn(), intent_p, force_target_N, f);
  const auto& nlpd = rig.replica().controller().arm(0).ic().params().nlpd.linear;
  f.fic_saturation_m = nlpd.saturation;
  f.fic_max_force_N = nlpd.max_force;
  f.replica_status = rig.lastFeedback().status;
  f.plant_fault = plant.faulted(0) || plant.faulted(1);
  const replica::InteractionSwitches& ic = rig.gate(0).switches;
  f.load_compensation = ic.load_compensation;
  f.postural_pd = ic.postural;
  f.dynamics_compensation = ic.dynamics_compensation;
  const master::MasterSwitches& s = rig.master().switches();
  const link::ArmMask selected = rig.master().selectedArms();
  f.fc_enabled = (link::armSelected(selected, 0) && s.force[0].enabled) ||
                 (link::armSelected(selected, 1) && s.force[1].enabled);

  f.arm_count = 2;
  const replica::BimanualControllerOutput& out = rig.replica().output();
  f.qp_failures =
      static_cast<std::uint64_t>(out.arm[0].ma.failures + out.arm[1].ma.failures +
                                 rig.replica().controller().coordination().output().failures);
  ConsoleTwoArmView& t = f.two_arm;
  t.coordination = s.multi_arm_coordination;
  t.relative_cartesian = s.relative_cartesian;
  t.coordinated = rig.replica().output().coordinated;
  t.selected_arms = selected;
  copy3(rig.replicaCommand().object_d.p, t.object_target_p);
  t.relative_error_m = rig.replica().output().relative.pose_error.head<3>().norm();

  f.deadline_misses = loop.deadlineMisses();
  f.cycle_work_max_us = loop.maxWork() * 1e6;
  f.inputs = inputs;
}

std::string sceneInfo(const scenarios::TwoArmTeleopRig& rig, const std::string& scenario,
                      double drive_speed_m_s, double drive_rate_rad_s, double workspace_radius_m,
                      bool interactive) {
  const auto& nlpd = rig.replica().controller().arm(0).ic().params().nlpd.linear;
  const sim::ArmPlant& plant = rig.replica().plant();
  return nlohmann::json{
      {"scenario", scenario},
      {"interactive", interactive},
      {"period_s", kConsolePeriod_s},
      {"drive_speed_m_s", drive_speed_m_s},
      {"drive_rate_rad_s", drive_rate_rad_s},
      {"workspace_radius_m", workspace_radius_m},
      {"translation_scale", rig.master().params().mapping.translation_scale},
      {"fic_saturation_m", nlpd.saturation},
      {"fic_max_force_N", nlpd.max_force},
      {"delay_s", rig.linkConfig().delay_s},
      {"loss", rig.linkConfig().loss},
      {"feedback_hz", rig.linkConfig().feedback_hz},
      {"max_delay_s", scenarios::sizingDelay(rig.linkConfig()) - rig.linkConfig().jitter_s},
      {"switches", kSwitchNames},
      {"arm_count", 2},
      {"arms", nlohmann::json::array(
                   {{{"name", "left"}, {"joint_bodies", detail::jointBodies(plant, 0)}},
                    {{"name", "right"}, {"joint_bodies", detail::jointBodies(plant, 1)}}})},
      {"envelope", detail::envelopeJson(rig.replica().controller().arm(0).params().ma.envelope)},
      {"force_target_max_N", kMaxForceTarget_N}}
      .dump();
}

}  // namespace fictel::console
