// `fictel run bimanual-lift`: two Pandas squeeze a box between their hands, lift it off its
// pedestal, carry it round a circle while turning it, set it back down and let go — coordination
// and the relative Cartesian controller switched on and off online, on the simulation clock
// (docs/bimanual.md). The box is a MuJoCo body held by friction alone: the planned wrenches are
// what keep it in the hands.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fictel/config/param_loader.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/two_arm_log.h>
#include <fictel/scenarios/two_arm_rig.h>
#include <fictel/scenarios/two_arm_run.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

// Section `lift`: the script.
struct LiftScript {
  double mass = 0.2;            // [kg] declared to the MA
  double engage_s = 0.3;        // coordination and the relative term on
  double lift_s = 1.5;          // the lift starts (after the squeeze has faded in)
  double height = 0.05;         // [m]
  double move_s = 1.0;          // [s] each lift / set-down
  double circle_radius = 0.03;  // [m]
  double circle_hz = 0.25;
  double turn = 0.2;            // [rad] amplitude of the turn about z while circling
  double carry_s = 4.0;         // [s] on the circle
  double release_hold_s = 1.0;  // [s] set down, still coordinated, before letting go
  double duration = 11.0;
  double slip_limit = 0.003;  // [m] `held` is false beyond this slip in the hand
};

template <class P, class V>
requires params::Describes<P, LiftScript>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  v(p.mass, {"mass", "kg", kNonNegative, "the box's mass, declared to the two-arm MA"});
  v(p.engage_s, {"engage_s", "s", kNonNegative, "coordination and the relative term switch on"});
  v(p.lift_s, {"lift_s", "s", kNonNegative, "the lift starts"});
  v(p.height, {"height", "m", kNonNegative, "how high"});
  v(p.move_s, {"move_s", "s", kPositive, "each lift and set-down takes this"});
  v(p.circle_radius, {"circle_radius", "m", kNonNegative, "the carry's circle"});
  v(p.circle_hz, {"circle_hz", "Hz", kNonNegative, "its rate"});
  v(p.turn, {"turn", "rad", kNonNegative, "the box turns this much about z and back"});
  v(p.carry_s, {"carry_s", "s", kNonNegative, "time on the circle"});
  v(p.release_hold_s,
    {"release_hold_s", "s", kNonNegative, "set down, still held, before letting go"});
  v(p.duration, {"duration", "s", kPositive, "simulated"});
  v(p.slip_limit, {"slip_limit", "m", kPositive, "`held` is false beyond this slip in the hand"});
}

// Where the box is asked to be at t (object frame, world-aligned at the grasp centre).
math::Pose objectTarget(const LiftScript& s, const Vec3& c0, double t) {
  auto ramp = [](double x) { return x <= 0.0 ? 0.0 : x >= 1.0 ? 1.0 : x * x * (3.0 - 2.0 * x); };
  const double up = ramp((t - s.lift_s) / s.move_s);
  const double carry0 = s.lift_s + s.move_s, carry1 = carry0 + s.carry_s;
  const double down = ramp((t - carry1) / s.move_s);
  math::Pose x{c0 + Vec3(0.0, 0.0, s.height * (up - down)), Quat::Identity()};
  if (t > carry0 && t < carry1) {
    const double w = 2.0 * M_PI * s.circle_hz, tc = t - carry0;
    const double fade = ramp(tc / 0.5) * ramp((carry1 - t) / 0.5);  // onto and off the circle
    x.p += fade * s.circle_radius * Vec3(std::cos(w * tc) - 1.0, std::sin(w * tc), 0.0);
    x.q = Quat(Eigen::AngleAxisd(fade * s.turn * std::sin(w * tc), Vec3::UnitZ()));
  }
  return x;
}

std::vector<std::string> logColumns() {
  std::vector<std::string> cols{"time"};
  for (const char* c : {"box_x", "box_y", "box_z", "target_x", "target_y", "target_z", "box_turn",
                        "target_turn", "slip_mm", "grasp_drift_mm", "squeeze_left", "squeeze_right",
                        "up_left", "up_right", "relative_weight", "coordinated", "cycle_us"}) {
    cols.emplace_back(c);
  }
  appendTwoArmColumns(cols);
  return cols;
}

}  // namespace

nlohmann::json runBimanualLift(const config::Config& c, const ScenarioContext& ctx) {
  TwoArmRig rig(c);
  LiftScript script;
  {
    config::ParamLoader loader(c, "lift");
    describeParams(script, loader);
  }
  const std::string box_name = c.text("lift.object_body");
  const int box = mj_name2id(&rig.plant().model(), mjOBJ_BODY, box_name.c_str());
  if (box < 0) {
    throw config::ConfigError("config field 'lift.object_body': the scene has no body '" +
                              box_name + "'");
  }
  auto boxPose = [&] {
    const mjData& d = rig.plant().data();
    return math::Pose{
        Eigen::Map<const Vec3>(d.xpos + 3 * box),
        Quat(d.xquat[4 * box], d.xquat[4 * box + 1], d.xquat[4 * box + 2], d.xquat[4 * box + 3])};
  };
  const double release_s =
      script.lift_s + 2.0 * script.move_s + script.carry_s + script.release_hold_s;

  TwoArmRun run(c, ctx, rig, logColumns(), script.duration);
  sim::Recorder& rec = run.log();

  replica::BimanualCommand cmd = rig.holdCommand();
  const math::Pose box0 = boxPose();
  cmd.object = {script.mass, box0.p};
  math::Pose in_hand0;
  bool have_in_hand = false, ok = true;
  double max_slip = 0.0, max_drift = 0.0, max_rise = 0.0, sq_sum = 0.0, max_squeeze = 0.0;
  long tracked = 0;
  const math::Pose grasp0 = rig.tcp(0).inverse() * rig.tcp(1);

  for (std::size_t k = 0; k < run.cycles(); ++k) {
    if (stopRequested()) break;
    const double t = rig.plant().time();
    const bool held_phase = t >= script.engage_s && t < release_s;
    cmd.coordination = held_phase;
    cmd.relative_cartesian = held_phase;
    cmd.object_d = objectTarget(script, box0.p, t);
    // Independent again after the release: each arm holds where the two-arm MA left it.
    if (!held_phase && t >= release_s && rig.output().coordinated) {
      for (int h = 0; h < 2; ++h) {
        cmd.arm[h].x_d = rig.controller().coordination().output().arm[h].x_adapted;
      }
    }
    const std::array<robot::ArmState, 2> before = rig.states();
    ok = rig.step(cmd) && ok;
    if (ctx.live) ctx.live->tick(rig, cmd);
    const replica::BimanualControllerOutput& o = rig.output();

    const math::Pose b = boxPose();
    const math::Pose in_hand = rig.tcp(0).inverse() * b;
    if (t >= script.lift_s && !have_in_hand) {
      in_hand0 = in_hand;  // the grasp as the lift starts
      have_in_hand = true;
    }
    const double slip = have_in_hand && held_phase ? (in_hand.p - in_hand0.p).norm() : 0.0;
    const double drift = (rig.tcp(0).inverse() * rig.tcp(1)).p.norm() - grasp0.p.norm();
    const Vec3 err = b.p - cmd.object_d.p;
    if (held_phase && t >= script.lift_s) {
      max_slip = std::max(max_slip, slip);
      max_drift = std::max(max_drift, std::abs(drift));
      sq_sum += err.squaredNorm();
      ++tracked;
    }
    max_rise = std::max(max_rise, b.p.z() - box0.p.z());
    std::array<double, 2> squeeze{0.0, 0.0}, up{0.0, 0.0};
    for (int h = 0; h < 2; ++h) {
      const replica::BimanualArmOutput& a = o.coordination.arm[h];
      if (o.coordinated) {
        squeeze[h] = (a.x_adapted.q * Vec3::UnitZ()).dot(a.wrench.head<3>());
        up[h] = a.wrench[2];
      }
      max_squeeze = std::max(max_squeeze, squeeze[h]);
      run.metrics(h).addCycle(before[h], o.arm[h].tau, err.norm(), rig.lastCycleUs());
    }

    rec.beginRow();
    rec.push(t);
    rec.pushAll(b.p);
    rec.pushAll(cmd.object_d.p);
    rec.push(2.0 * std::atan2(b.q.z(), b.q.w()));
    rec.push(2.0 * std::atan2(cmd.object_d.q.z(), cmd.object_d.q.w()));
    rec.push(1e3 * slip);
    rec.push(1e3 * drift);
    rec.push(squeeze[0]);
    rec.push(squeeze[1]);
    rec.push(up[0]);
    rec.push(up[1]);
    rec.push(o.relative.weight);
    rec.push(o.coordinated ? 1.0 : 0.0);
    rec.push(rig.lastCycleUs());
    for (int h = 0; h < 2; ++h) pushArm(rec, before[h], o.arm[h].tau, rig.wrenchEstimate(h));
    rec.endRow();
    run.afterCycle(k, t);
    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[bimanual-lift] t = %5.1f / %.1f s  box z %+.1f mm", t,
                   script.duration, 1e3 * (b.p.z() - box0.p.z()));
    }
  }
  if (ctx.progress) std::fprintf(stderr, "\n");

  PlotSpec spec;
  spec.title = "fictel bimanual-lift: two arms squeeze, lift, carry and set down a box";
  spec.panels = {
      {"box height [m]", {{"box_z", "box z"}, {"target_z", "target z"}}},
      {"box in plane [m]",
       {{"box_x", "x"}, {"target_x", "target x"}, {"box_y", "y"}, {"target_y", "target y"}}},
      {"in the hands [mm]", {{"slip_mm", "slip"}, {"grasp_drift_mm", "hands apart"}}},
      {"planned hand force [N]",
       {{"squeeze_left", "squeeze L"},
        {"squeeze_right", "squeeze R"},
        {"up_left", "up L"},
        {"up_right", "up R"}}},
  };

  const math::Pose box_end = boxPose();
  const bool faulted = rig.plant().faulted(0) || rig.plant().faulted(1);
  nlohmann::json s;
  run.finish(spec, "bimanual-lift.png", ok, s);
  s["box_max_rise_m"] = max_rise;
  s["box_tracking_rms_m"] = tracked > 0 ? std::sqrt(sq_sum / static_cast<double>(tracked)) : 0.0;
  s["max_slip_m"] = max_slip;
  s["max_grasp_drift_m"] = max_drift;
  s["max_planned_squeeze_n"] = max_squeeze;
  s["box_final_offset_m"] = (box_end.p - box0.p).norm();
  // Held: the box rose with the hands (within 20 % of the lift) and never slipped beyond the
  // limit in them, and nothing faulted.
  s["held"] = !faulted && max_rise >= 0.8 * script.height && max_slip <= script.slip_limit;
  return s;
}

}  // namespace fictel::scenarios
