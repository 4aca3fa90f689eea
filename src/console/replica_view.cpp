#include <nlohmann/json.hpp>

#include <fictel/console/replica_view.h>
#include <fictel/console/rig_view.h>
#include <fictel/console/scene_json.h>
#include <fictel/replica/tracking_margin.h>

#include "rig_view_parts.h"

namespace fictel::console {

using detail::copy3;
using detail::copyQuat;

namespace {

// One arm of a replica without a link: its controller, its measured pose and h_e, its target.
void fillArm(const replica::ArmController& ac, const robot::JointLimits& limits,
             const robot::ArmState& state, const math::Pose& tcp, const Vec6& wrench,
             const math::Pose& target, ConsoleArmView& a) {
  copy3(tcp.p, a.tcp_p);
  copyQuat(tcp.q, a.tcp_q);
  copy3(target.p, a.target_p);
  copyQuat(target.q, a.target_q);
  copy3(target.p, a.commanded_p);
  detail::copyWrench(wrench, a.wrench);
  a.tracking_error_m = (target.p - tcp.p).norm();
  detail::jointMargins(limits, state.q, a.joint_margin);
  Jacobian J;
  ac.icData().siteJacobian(ac.ic().controlSite(), J);
  detail::trackingLag(replica::trackingMargin(J, ac.params().ma), a.tracking_lag_s,
                      a.weak_direction);
  detail::envelopeClearance(ac.params().ma.envelope, tcp.p, a.envelope_clearance_m,
                            a.envelope_nearest);
  a.hold_reason = 0;
  a.holding = false;
  a.arm_status = 0;
  a.fc_active = false;
}

void fillCommon(const sim::ArmPlant& plant, const replica::InteractionController& ic,
                const replica::InteractionSwitches& switches, const scenarios::RealtimeLoop& loop,
                ConsoleFrame& f) {
  f.cycle = loop.cycles();
  copyBodyPoses(plant.model(), plant.data(), f);
  const auto& nlpd = ic.params().nlpd.linear;
  f.fic_saturation_m = nlpd.saturation;
  f.fic_max_force_N = nlpd.max_force;
  f.load_compensation = switches.load_compensation;
  f.postural_pd = switches.postural;
  f.dynamics_compensation = switches.dynamics_compensation;
  f.deadline_misses = loop.deadlineMisses();
  f.cycle_work_max_us = loop.maxWork() * 1e6;
}

nlohmann::json infoJson(const std::string& scenario, const replica::InteractionController& ic,
                        const replica::WorkspaceEnvelope& envelope, nlohmann::json arms) {
  const auto& nlpd = ic.params().nlpd.linear;
  const int count = static_cast<int>(arms.size());
  return {{"scenario", scenario},
          {"interactive", false},
          {"operator", false},
          {"period_s", kConsolePeriod_s},
          {"fic_saturation_m", nlpd.saturation},
          {"fic_max_force_N", nlpd.max_force},
          {"switches", nlohmann::json::array()},
          {"arm_count", count},
          {"arms", std::move(arms)},
          {"envelope", detail::envelopeJson(envelope)},
          {"workspace_radius_m", 0.07},
          {"delay_s", 0.0},
          {"loss", 0.0},
          {"max_delay_s", 0.0}};
}

}  // namespace

void fillFrame(const scenarios::ReplicaRig& rig, const replica::ArmCommand& command,
               const scenarios::RealtimeLoop& loop, ConsoleFrame& f) {
  const replica::ArmController& ac = rig.controller();
  fillCommon(rig.plant(), ac.ic(), command.switches, loop, f);
  f.time_s = rig.state().time;
  ConsoleArmView a;
  fillArm(ac, rig.model().limits(), rig.state(), rig.output().ic.x, rig.wrench(), command.x_d, a);
  detail::putArm0(a, f);
  f.plant_fault = rig.plant().faulted(0);
  f.arm_count = 1;
  f.qp_failures = static_cast<std::uint64_t>(rig.output().ma.failures);
}

void fillFrame(const scenarios::TwoArmRig& rig, const replica::BimanualCommand& command,
               const scenarios::RealtimeLoop& loop, ConsoleFrame& f) {
  const replica::BimanualController& bc = rig.controller();
  fillCommon(rig.plant(), bc.arm(0).ic(), command.arm[0].switches, loop, f);
  f.time_s = rig.plant().state(0).time;
  const std::array<robot::ArmState, 2> states = rig.states();
  ConsoleArmView left;
  for (int h = 0; h < 2; ++h) {
    const auto k = static_cast<std::size_t>(h);
    // Coordinated, each hand's target is where the object's target puts it.
    const math::Pose& target =
        rig.output().coordinated ? bc.coordination().output().arm[k].x_target : command.arm[k].x_d;
    fillArm(bc.arm(h), rig.model(h).limits(), states[k], rig.tcp(h), rig.wrenchEstimate(h), target,
            h == 0 ? left : f.arm1);
  }
  detail::putArm0(left, f);
  f.plant_fault = rig.plant().faulted(0) || rig.plant().faulted(1);
  f.arm_count = 2;
  f.qp_failures =
      static_cast<std::uint64_t>(rig.output().arm[0].ma.failures + rig.output().arm[1].ma.failures +
                                 bc.coordination().output().failures);
  ConsoleTwoArmView& t = f.two_arm;
  t.coordination = command.coordination;
  t.relative_cartesian = command.relative_cartesian;
  t.coordinated = rig.output().coordinated;
  t.selected_arms = 0;
  copy3(command.object_d.p, t.object_target_p);
  t.relative_error_m = rig.output().relative.pose_error.head<3>().norm();
}

std::string sceneInfo(const scenarios::ReplicaRig& rig, const std::string& scenario) {
  const replica::ArmController& ac = rig.controller();
  return infoJson(scenario, ac.ic(), ac.params().ma.envelope,
                  nlohmann::json::array(
                      {{{"name", "arm"}, {"joint_bodies", detail::jointBodies(rig.plant(), 0)}}}))
      .dump();
}

std::string sceneInfo(const scenarios::TwoArmRig& rig, const std::string& scenario) {
  const replica::BimanualController& bc = rig.controller();
  return infoJson(scenario, bc.arm(0).ic(), bc.arm(0).params().ma.envelope,
                  nlohmann::json::array(
                      {{{"name", "left"}, {"joint_bodies", detail::jointBodies(rig.plant(), 0)}},
                       {{"name", "right"}, {"joint_bodies", detail::jointBodies(rig.plant(), 1)}}}))
      .dump();
}

}  // namespace fictel::console
