// `fictel run bimanual-teleop`: one haptic device drives two Pandas through the delayed link
// (scenarios/two_arm_teleop_rig.h). The operator engages; the console switches coordination and
// the relative term on; the hands squeeze the box (the two-arm MA's planned squeeze); the operator
// lifts it, carries it round and sets it down, feeling its weight through the link.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fictel/config/param_loader.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/teleop_script.h>
#include <fictel/scenarios/two_arm_log.h>
#include <fictel/scenarios/two_arm_run.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

std::vector<std::string> logColumns() {
  std::vector<std::string> cols{"time"};
  for (const char* c :
       {"box_x", "box_y", "box_z", "target_x", "target_y", "target_z", "slip_mm", "coordinated",
        "holding", "felt_x", "felt_y", "felt_z", "he_sum_z", "k_h", "cycle_us"}) {
    cols.emplace_back(c);
  }
  appendTwoArmColumns(cols);
  return cols;
}

}  // namespace

nlohmann::json runBimanualTeleop(const config::Config& c, const ScenarioContext& ctx) {
  // A console session's controls (fictel console bimanual-teleop --record): replayed in the
  // cycles they were made; they own the switches then (the script's coordinate_s does not act).
  ControlsTrack controls(c);
  TwoArmTeleopRig rig(c, controls.maxDelay() + c.number("link.jitter_s"));
  const sim::KeyframeScript script = readKeyframeScript(c);
  const double duration = c.positive("teleop.duration");
  const double coordinate_s = c.nonNegative("teleop.coordinate_s");
  const double lift = c.nonNegative("teleop.lift_m");
  const double slip_limit = c.positive("teleop.slip_limit");
  // The operator is still over the last settle_s: so must the object's target and what the hands
  // feel be. A ring there (the bilateral loop through the set-down box) is not stable.
  const double settle_s = c.positive("teleop.settle_s");
  const double ripple_limit_m = c.positive("teleop.ripple_limit_m");
  // The settle window must see the replica after the operator's last move has crossed the link
  // and back: else a delayed set-down would be judged as a ring.
  {
    const double last_move = script.keyframes().back().time_s;
    const LinkConfig l = readLinkConfig(c);
    const double need = last_move + 2.0 * (l.delay_s + l.jitter_s) + 1.0 + settle_s;
    if (duration < need) {
      throw config::ConfigError("config field 'teleop.duration' (" + std::to_string(duration) +
                                " s) must cover the last keyframe, a round trip, 1 s and "
                                "teleop.settle_s: at least " +
                                std::to_string(need) + " s");
    }
  }
  TwoArmReplicaInputs in;
  in.object = readCarriedObject(c, rig.replica());
  const mjModel& m = rig.replica().plant().model();
  const int box = mj_name2id(&m, mjOBJ_BODY, c.text("teleop.object_body").c_str());
  auto boxPose = [&] {
    const mjData& d = rig.replica().plant().data();
    return math::Pose{
        Eigen::Map<const Vec3>(d.xpos + 3 * box),
        Quat(d.xquat[4 * box], d.xquat[4 * box + 1], d.xquat[4 * box + 2], d.xquat[4 * box + 3])};
  };
  const math::Pose box0 = boxPose();

  const sim::ArmPlant& plant = rig.replica().plant();
  TwoArmRun run(c, ctx, rig.replica(), logColumns(), duration);
  sim::Recorder& rec = run.log();

  bool switched = false, ok = true, have_in_hand = false;
  double still_since = 0.0;  // the operator's intent has not moved since
  double max_felt = 0.0;
  const LinkConfig& link = rig.linkConfig();
  math::Pose in_hand0;
  double max_slip = 0.0, max_rise = 0.0, sq_sum = 0.0, felt_sum = 0.0, he_sum = 0.0;
  long tracked = 0, felt_n = 0;
  Vec3 settle_lo = Vec3::Constant(1e9), settle_hi = Vec3::Constant(-1e9);
  double he_lo = 1e9, he_hi = -1e9;
  for (std::size_t k = 0; k < run.cycles(); ++k) {
    if (stopRequested()) break;
    const double t = rig.time();
    controls.apply(rig, t);
    if (controls.empty() && !switched && t >= coordinate_s) {  // the console
      master::MasterSwitches s = rig.master().switches();
      s.multi_arm_coordination = true;
      s.relative_cartesian = true;
      rig.setSwitches(s);
      switched = true;
    }
    const sim::OperatorIntent intent = script.at(t);
    ok = rig.tick(intent, in) && ok;
    if (ctx.live) ctx.live->tick(rig);
    const replica::BimanualControllerOutput& o = rig.replica().output();
    const replica::BimanualCommand& cmd = rig.replicaCommand();

    const math::Pose b = boxPose();
    const math::Pose in_hand = rig.replica().tcp(0).inverse() * b;
    const double rise = b.p.z() - box0.p.z();
    // The grasp as the box leaves its pedestal: slip is measured from there.
    if (!have_in_hand && o.coordinated && rise > 0.002) {
      in_hand0 = in_hand;
      have_in_hand = true;
    }
    const double slip = have_in_hand && o.coordinated ? (in_hand.p - in_hand0.p).norm() : 0.0;
    max_slip = std::max(max_slip, slip);
    max_rise = std::max(max_rise, rise);
    const Vec3 err = b.p - cmd.object_d.p;
    if (have_in_hand) {
      sq_sum += err.squaredNorm();
      ++tracked;
    }
    const Vec3 felt = rig.master().wrench().head<3>();
    max_felt = std::max(max_felt, felt.norm());
    const double he_z = rig.replica().wrenchEstimate(0)[2] + rig.replica().wrenchEstimate(1)[2];
    // What the operator feels while the box is held up and the handle is still (whatever the
    // delay: the replica's motion comes a link later).
    if (intent.twist_D.head<3>().norm() > 1e-9) still_since = t;
    const bool settled = t - still_since > 2.0 * (link.delay_s + link.jitter_s) + 0.5;
    if (rise > 0.8 * lift && settled && rig.replica().output().coordinated) {
      felt_sum += felt.z();
      he_sum += he_z;
      ++felt_n;
    }
    if (t >= duration - settle_s) {
      settle_lo = settle_lo.cwiseMin(cmd.object_d.p);
      settle_hi = settle_hi.cwiseMax(cmd.object_d.p);
      he_lo = std::min(he_lo, he_z);
      he_hi = std::max(he_hi, he_z);
    }
    for (int h = 0; h < 2; ++h) {
      run.metrics(h).addCycle(rig.statesBefore()[h], o.arm[h].tau, err.norm(),
                              rig.replica().lastCycleUs());
    }
    rec.beginRow();
    rec.push(t);
    rec.pushAll(b.p);
    rec.pushAll(cmd.object_d.p);
    rec.push(1e3 * slip);
    rec.push(o.coordinated ? 1.0 : 0.0);
    rec.push(rig.gate(0).state == replica::GateState::kHolding ? 1.0 : 0.0);
    rec.pushAll(felt);
    rec.push(he_z);
    rec.push(rig.master().command().k_h);
    rec.push(rig.replica().lastCycleUs());
    for (int h = 0; h < 2; ++h) {
      pushArm(rec, rig.statesBefore()[h], o.arm[h].tau, rig.replica().wrenchEstimate(h));
    }
    rec.endRow();
    run.afterCycle(k, t);
    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[bimanual-teleop] t = %5.1f / %.1f s  box z %+.1f mm", t, duration,
                   1e3 * rise);
    }
  }
  if (ctx.progress) std::fprintf(stderr, "\n");

  PlotSpec spec;
  spec.title = "fictel bimanual-teleop: one device carries a box with two arms through the link";
  spec.panels = {
      {"box height [m]", {{"box_z", "box z"}, {"target_z", "target z (from the device)"}}},
      {"box in plane [m]",
       {{"box_x", "x"}, {"target_x", "target x"}, {"box_y", "y"}, {"target_y", "target y"}}},
      {"felt [N]",
       {{"felt_z", "handle force z"}, {"he_sum_z", "Σ h_e z (replica)"}, {"k_h", "K_H"}}},
      {"in the hands [mm]", {{"slip_mm", "slip"}}},
  };

  const bool faulted = plant.faulted(0) || plant.faulted(1);
  nlohmann::json s;
  run.finish(spec, "bimanual-teleop.png", ok, s);
  s["link"] = {{"delay_s", rig.linkConfig().delay_s},
               {"loss", rig.linkConfig().loss},
               {"feedback_hz", rig.linkConfig().feedback_hz}};
  s["box_max_rise_m"] = max_rise;
  s["box_tracking_rms_m"] = tracked > 0 ? std::sqrt(sq_sum / static_cast<double>(tracked)) : 0.0;
  s["max_slip_m"] = max_slip;
  s["box_final_offset_m"] = (boxPose().p - box0.p).norm();
  s["felt_force_z_n"] = felt_n > 0 ? felt_sum / static_cast<double>(felt_n) : 0.0;
  s["max_felt_force_n"] = max_felt;
  s["replica_he_sum_z_n"] = felt_n > 0 ? he_sum / static_cast<double>(felt_n) : 0.0;
  s["coordinated_at_end"] = rig.replica().output().coordinated;
  if (!controls.empty()) {
    s["operator_controls"] = {{"rows", controls.rows()}, {"changes", controls.changes()}};
  }
  const double ripple = settle_hi.x() >= settle_lo.x() ? (settle_hi - settle_lo).norm() : 0.0;
  s["settle_target_ripple_m"] = ripple;
  s["settle_he_ripple_n"] = he_hi >= he_lo ? he_hi - he_lo : 0.0;
  s["held"] = !faulted && max_rise >= 0.8 * lift && max_slip <= slip_limit;
  s["stable"] = s["held"].get<bool>() && !run.interrupted() && ripple <= ripple_limit_m;
  return s;
}

}  // namespace fictel::scenarios
