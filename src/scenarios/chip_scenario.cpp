// `fictel run chip`: the paper's bimanual experiment, teleoperated (scenarios/two_arm_teleop_rig.h:
// one device, both arms, through the link). Two Pandas with soft tactile domes
// (sim/tactile_dome.h) take a potato chip from someone's fingers — the console switches the left
// arm's FC on first (its dome closes onto the chip until it presses contact_force_n), then the
// right's — hold it coordinated with the squeeze closed on the domes' readings while the fingers
// let go, yield when the user pushes it (an admittance on the object, the FC on the domes'
// readings) and carry it where the operator moves the handle (impedance), on the simulation clock
// (docs/bimanual.md). The domes are the arms' h_e (the instrumented end-effector): the FCs track
// them and the operator feels them. The chip (1.5 g) breaks above 2 N of squeeze. The run
// compares the squeeze the domes report with what each arm's joint torques say (the paper found
// the latter unreliable at these forces).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fictel/config/param_loader.h>
#include <fictel/replica/force_control.h>
#include <fictel/replica/grasp_closing.h>
#include <fictel/replica/squeeze_control.h>
#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/teleop_script.h>
#include <fictel/scenarios/trajectory.h>
#include <fictel/scenarios/two_arm_log.h>
#include <fictel/scenarios/two_arm_run.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>
#include <fictel/sim/held_chip.h>
#include <fictel/sim/recorder.h>
#include <fictel/sim/sim_error.h>

namespace fictel::scenarios {
namespace {

// Section `task`: the script and the domes' calibration.
struct ChipTask {
  double left_scale_error = 0.04;
  double right_scale_error = -0.03;
  double left_contact_s = 0.5;
  double right_contact_s = 2.0;
  double contact_force_n = 0.3;
  double engage_s = 4.0;
  double release_holder_s = 5.0;
  double push_s = 6.0;
  double push_duration_s = 4.0;
  Vec3 push_force = Vec3(0.3, 0.0, 0.15);
  bool squeeze_control = true;
  double squeeze_n = 1.0;
  bool admittance = true;
  double admittance_settle_s = 1.0;
  double carry_s = 11.5;
  double carry_end_s = 19.5;
  double duration = 21.0;
};

template <class P, class V>
requires params::Describes<P, ChipTask>
void describeParams(P& p, V& v) {
  using params::kAnyFinite;
  using params::kNonNegative;
  using params::kPositive;
  const params::Bounds calibration{-0.5, 0.5, false, false};
  v(p.left_scale_error, {"left_scale_error", "", calibration, "the left dome's calibration error"});
  v(p.right_scale_error, {"right_scale_error", "", calibration, "the right dome's"});
  v(p.left_contact_s, {"left_contact_s", "s", kNonNegative, "the left arm's FC switched on"});
  v(p.right_contact_s, {"right_contact_s", "s", kNonNegative, "the right arm's FC switched on"});
  v(p.contact_force_n,
    {"contact_force_n", "N", kNonNegative, "each FC closes its dome onto the chip to this"});
  v(p.engage_s, {"engage_s", "s", kNonNegative, "coordination and the relative term on"});
  v(p.release_holder_s, {"release_holder_s", "s", kNonNegative, "the fingers let go"});
  v(p.push_s, {"push_s", "s", kNonNegative, "the user pushes the chip"});
  v(p.push_duration_s, {"push_duration_s", "s", kPositive, "for this long"});
  v(p.push_force, {"push_force", "N", kAnyFinite, "the push at its peak"});
  v(p.squeeze_control,
    {"squeeze_control",
     "",
     {},
     "the squeeze closed on the domes' readings (off: the planned wrench alone)"});
  v(p.squeeze_n, {"squeeze_n", "N", kNonNegative, "the squeeze the loop holds"});
  v(p.admittance, {"admittance", "", {}, "the pair yields to the push (off: impedance alone)"});
  v(p.admittance_settle_s,
    {"admittance_settle_s", "s", kNonNegative, "the admittance stays on after the push"});
  v(p.carry_s, {"carry_s", "s", kNonNegative, "the operator's carry starts (for the metric)"});
  v(p.carry_end_s, {"carry_end_s", "s", kNonNegative, "and ends"});
  v(p.duration, {"duration", "s", kPositive, "simulated"});
}

double bump(double t, double start, double length) {
  const double s = (t - start) / length;
  return s <= 0.0 || s >= 1.0 ? 0.0 : std::pow(std::sin(M_PI * s), 2);
}

std::vector<std::string> logColumns() {
  std::vector<std::string> cols{"time"};
  for (const char* c :
       {"chip_x",       "chip_y",          "chip_z",        "target_x",     "target_y",
        "target_z",     "squeeze_left",    "squeeze_right", "tactile_left", "tactile_right",
        "joint_left",   "joint_right",     "push_x",        "push_z",       "admittance_x",
        "admittance_z", "relative_err_mm", "coordinated",   "chip_broken",  "break_force",
        "closing_mm",   "squeeze_target",  "cycle_us"}) {
    cols.emplace_back(c);
  }
  appendTwoArmColumns(cols);
  return cols;
}

// Error statistics of one force estimate against the truth.
struct EstimateError {
  double sum = 0.0, sq = 0.0;
  long n = 0;
  void add(double estimate, double truth) {
    sum += estimate - truth;
    sq += (estimate - truth) * (estimate - truth);
    ++n;
  }
  void writeTo(nlohmann::json& j) const {
    j["bias_n"] = n > 0 ? sum / static_cast<double>(n) : 0.0;
    j["rms_error_n"] = n > 0 ? std::sqrt(sq / static_cast<double>(n)) : 0.0;
  }
};

}  // namespace

nlohmann::json runChip(const config::Config& c, const ScenarioContext& ctx) {
  refuseControls(c, "chip");
  TwoArmTeleopRig teleop(c);
  TwoArmRig& rig = teleop.replica();
  const sim::KeyframeScript script = readKeyframeScript(c);
  ChipTask task;
  config::loadDeclared(c, "task", task);
  sim::HeldChipSetup setup;
  config::loadDeclared(c, "chip", setup.chip);
  config::loadDeclared(c, "tactile", setup.dome);
  setup.scale_error = {task.left_scale_error, task.right_scale_error};
  const std::string site = c.text("interaction.control_site");
  setup.tool_sites = {"left_" + site, "right_" + site};
  std::unique_ptr<sim::HeldChip> chip;
  try {
    chip = std::make_unique<sim::HeldChip>(rig.plant(), setup, "chip");
  } catch (const sim::SimError& e) {
    throw config::ConfigError(e.what());
  }
  rig.plant().setEnvironment(chip.get());

  // The object's admittance: the FC on the sum of the domes' readings (the user's push on the
  // chip, once the squeeze cancels), x and z, asking for no force but the chip's weight.
  replica::ForceControlParams fc_params;
  config::loadDeclared(c, "force_control", fc_params);
  fc_params.max_force_n = std::min(fc_params.max_force_n, forceControlCeiling(c));
  fc_params.max_offset_m = c.positive("safety.force_control_reach_m");
  replica::ForceControl admittance;
  if (Status s = admittance.configure(fc_params, rig.dt(), "force_control"); !s.ok()) {
    throw config::ConfigError(s.message());
  }
  if (Status s = admittance.reset(); !s.ok()) throw config::ConfigError(s.message());
  const Vec3 gravity = Eigen::Map<const Vec3>(rig.plant().model().opt.gravity);
  // The squeeze: closed on the mean of the two domes' readings, by closing the grasp.
  replica::SqueezeControlParams sq_params;
  config::loadDeclared(c, "squeeze_control", sq_params);
  // The object's own limit caps what the loop may ask, as the planned wrenches are capped.
  sq_params.max_force_n = std::min(sq_params.max_force_n,
                                   rig.controller().params().coordination.contact.max_normal_force);
  replica::SqueezeControl squeeze;
  if (Status s = squeeze.configure(sq_params, rig.dt()); !s.ok()) {
    throw config::ConfigError(s.message());
  }

  const double dt = rig.dt();
  TwoArmRun run(c, ctx, rig, logColumns(), task.duration);
  sim::Recorder& rec = run.log();

  // Each arm's FC closes its dome onto the chip along the line from where it starts.
  const Vec3 chip0 = chip->chip().position();
  std::array<Vec3, 2> approach_dir;
  for (int h = 0; h < 2; ++h) approach_dir[h] = (chip0 - chip->domeCenter(h)).normalized();
  const std::array<double, 2> contact_s{task.left_contact_s, task.right_contact_s};
  std::array<bool, 2> fc_on{false, false};
  bool engaged = false;

  TwoArmReplicaInputs in;
  in.object = {setup.chip.mass_kg, chip0};
  std::array<Vec6, 2> sensed{Vec6::Zero(), Vec6::Zero()};  // the domes: the arms' h_e
  in.sensed_wrench = &sensed;
  math::Pose rel0;
  bool have_rel0 = false, ok = true;
  double max_felt_push = 0.0;  // along the push, on the operator's handle
  double max_rel_err = 0.0, max_push_follow = 0.0, carry_sq = 0.0, max_planned = 0.0;
  long carry_n = 0;
  std::array<double, 2> peak_force{0.0, 0.0};
  std::array<EstimateError, 2> tactile_err, joint_err;  // per arm
  double quiet_sum = 0.0, quiet_sq = 0.0;
  long quiet_n = 0;
  Vec3 object_prev = teleop.deviceObjectTarget().p;
  double broken_at = -1.0;
  const double push_end = task.push_s + task.push_duration_s;
  const double carry_end = task.carry_end_s;

  for (std::size_t k = 0; k < run.cycles(); ++k) {
    if (stopRequested()) break;
    const double t = rig.plant().time();
    // The console: each arm's FC on in turn (the asymmetric first contact), then coordination
    // and the relative term (the FCs give way to the two-arm MA).
    master::MasterSwitches sw = teleop.master().switches();
    bool changed = false;
    for (int h = 0; h < 2; ++h) {
      if (!fc_on[h] && !engaged && t >= contact_s[h]) {
        link::ForceControlCommand& f = sw.force[static_cast<std::size_t>(h)];
        f.enabled = true;
        f.axes = 0b111;  // all three: it closes along its approach line, holds still across it
        for (int i = 0; i < 3; ++i) f.h_d_W[i] = task.contact_force_n * approach_dir[h][i];
        fc_on[h] = changed = true;
      }
    }
    if (!engaged && t >= task.engage_s) {
      for (auto& f : sw.force) f.enabled = false;
      sw.multi_arm_coordination = sw.relative_cartesian = true;
      engaged = changed = true;
    }
    if (changed) teleop.setSwitches(sw);
    if (t >= task.release_holder_s && chip->chip().held()) chip->releaseHolder();
    const Vec3 push = bump(t, task.push_s, task.push_duration_s) * task.push_force;
    chip->setPush(push);
    for (int h = 0; h < 2; ++h) sensed[h].head<3>() = chip->reading(h);

    // The object's admittance on the device's target: the user's push moves it.
    const bool coordinated = rig.output().coordinated;
    const Vec3 device_target = teleop.deviceObjectTarget().p;
    replica::ForceControlInput fin;
    fin.enabled = task.admittance && coordinated && t >= task.push_s &&
                  t < push_end + task.admittance_settle_s;
    fin.axes = 0b101;  // x and z: the squeeze axis y is the domes' own
    fin.h_d_W.head<3>() = -setup.chip.mass_kg * gravity;
    fin.h_e_W.head<3>() = chip->reading(0) + chip->reading(1);
    fin.p_d_W = device_target;
    fin.v_d_W = (device_target - object_prev) / dt;
    fin.tool_W = 0.5 * (rig.tcp(0).p + rig.tcp(1).p);
    object_prev = device_target;
    in.object_offset = admittance.update(fin).offset_W;
    const replica::ForceControlOutput& fo = admittance.output();
    const double seen = 0.5 * (chip->reading(0).dot(chip->chip().contact(0).normal) +
                               chip->reading(1).dot(chip->chip().contact(1).normal));
    in.grasp_closing =
        squeeze.update(task.squeeze_control && coordinated, task.squeeze_n, seen).closing;

    ok = teleop.tick(script.at(t), in) && ok;
    if (ctx.live) ctx.live->tick(teleop);
    const std::array<robot::ArmState, 2>& before = teleop.statesBefore();
    const replica::BimanualCommand& cmd = teleop.replicaCommand();
    const replica::BimanualControllerOutput& o = rig.output();

    const sim::ChipBetweenDomes& ch = chip->chip();
    if (ch.broken() && broken_at < 0.0) broken_at = t;
    const math::Pose rel = rig.tcp(0).inverse() * rig.tcp(1);
    if (o.coordinated && !have_rel0) {
      rel0 = rel;
      have_rel0 = true;
    }
    if (o.coordinated) {
      for (int h = 0; h < 2; ++h) {
        const replica::BimanualArmOutput& a = o.coordination.arm[h];
        max_planned =
            std::max(max_planned, (a.x_adapted.q * Vec3::UnitZ()).dot(a.wrench.head<3>()));
      }
    }
    // Against the grasp as asked: taken at the switch, closed by the squeeze loop.
    const double rel_err = have_rel0 && o.coordinated
                               ? (rel.p - replica::closedGrasp(rel0, cmd.grasp_closing).p).norm()
                               : 0.0;
    max_rel_err = std::max(max_rel_err, rel_err);
    std::array<double, 2> truth{}, tactile{}, joint{};
    for (int h = 0; h < 2; ++h) {
      const Vec3& n = ch.contact(h).normal;  // along which the chip pushes dome h
      truth[h] = ch.contact(h).force_on_dome.dot(n);
      tactile[h] = chip->reading(h).dot(n);
      joint[h] = rig.wrenchEstimate(h).head<3>().dot(n);
      peak_force[h] = std::max(peak_force[h], rig.plant().contactForce(h).norm());
      run.metrics(h).addCycle(before[h], o.arm[h].tau, (ch.position() - cmd.object_d.p).norm(),
                              rig.lastCycleUs());
    }
    // Held by the domes alone, settled: where the estimates are compared and the squeeze's
    // steadiness is judged.
    const bool held_alone = !ch.broken() && t >= task.release_holder_s + 0.5;
    if (held_alone) {
      for (int h = 0; h < 2; ++h) {
        tactile_err[h].add(tactile[h], truth[h]);
        joint_err[h].add(joint[h], truth[h]);
      }
    }
    if (held_alone && t < task.push_s) {
      quiet_sum += ch.squeeze();
      quiet_sq += ch.squeeze() * ch.squeeze();
      ++quiet_n;
    }
    if (t >= task.push_s && t < push_end + task.admittance_settle_s &&
        task.push_force.norm() > 0.0) {
      max_push_follow =
          std::max(max_push_follow, (ch.position() - chip0).dot(task.push_force.normalized()));
      max_felt_push = std::max(
          max_felt_push, teleop.master().wrench().head<3>().dot(task.push_force.normalized()));
    }
    if (t >= task.carry_s && t < carry_end) {
      carry_sq += (ch.position() - cmd.object_d.p).squaredNorm();
      ++carry_n;
    }

    rec.beginRow();
    rec.push(t);
    rec.pushAll(ch.position());
    rec.pushAll(cmd.object_d.p);
    rec.push(truth[0]);
    rec.push(truth[1]);
    rec.push(tactile[0]);
    rec.push(tactile[1]);
    rec.push(joint[0]);
    rec.push(joint[1]);
    rec.push(push.x());
    rec.push(push.z());
    rec.push(fo.offset_W.x());
    rec.push(fo.offset_W.z());
    rec.push(1e3 * rel_err);
    rec.push(o.coordinated ? 1.0 : 0.0);
    rec.push(ch.broken() ? 1.0 : 0.0);
    rec.push(setup.chip.break_force_n);
    rec.push(1e3 * cmd.grasp_closing);
    rec.push(task.squeeze_control && o.coordinated ? task.squeeze_n : 0.0);
    rec.push(rig.lastCycleUs());
    for (int h = 0; h < 2; ++h) pushArm(rec, before[h], o.arm[h].tau, rig.wrenchEstimate(h));
    rec.endRow();
    run.afterCycle(k, t);
    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[chip] t = %5.1f / %.1f s  squeeze %.2f N%s", t, task.duration,
                   ch.squeeze(), ch.broken() ? "  BROKEN" : "");
    }
  }
  if (ctx.progress) std::fprintf(stderr, "\n");

  PlotSpec spec;
  spec.title = "fictel chip: two arms with tactile domes hold, yield with and carry a potato chip";
  spec.panels = {
      {"squeeze [N]",
       {{"joint_left", "from joint torques L"},
        {"joint_right", "from joint torques R"},
        {"tactile_left", "dome L"},
        {"tactile_right", "dome R"},
        {"squeeze_left", "true L"},
        {"squeeze_right", "true R"},
        {"squeeze_target", "asked"},
        {"break_force", "the chip breaks"}}},
      {"chip [m]",
       {{"chip_x", "x"}, {"target_x", "target x"}, {"chip_z", "z"}, {"target_z", "target z"}}},
      {"push [N], admittance [m]",
       {{"push_x", "push x"},
        {"push_z", "push z"},
        {"admittance_x", "offset x"},
        {"admittance_z", "offset z"}}},
      {"grasp [mm]",
       {{"relative_err_mm", "hands' relative position from the grasp asked"},
        {"closing_mm", "closing asked by the squeeze loop"}}},
  };

  const sim::ChipBetweenDomes& ch = chip->chip();
  const bool faulted = rig.plant().faulted(0) || rig.plant().faulted(1);
  const double midpoint_gap =
      (ch.position() - 0.5 * (chip->domeCenter(0) + chip->domeCenter(1))).norm();
  const double quiet_mean = quiet_n > 0 ? quiet_sum / static_cast<double>(quiet_n) : 0.0;
  const double quiet_std = quiet_n > 0
                               ? std::sqrt(std::max(0.0, quiet_sq / static_cast<double>(quiet_n) -
                                                             quiet_mean * quiet_mean))
                               : 0.0;
  nlohmann::json s;
  run.finish(spec, "chip.png", ok, s);
  s["left"]["peak_force_n"] = peak_force[0];
  s["right"]["peak_force_n"] = peak_force[1];
  s["chip_intact"] = !ch.broken();
  s["chip_broken_at_s"] = broken_at;
  s["max_squeeze_force_n"] = ch.maxSqueeze();
  s["max_planned_squeeze_n"] = max_planned;
  s["hold_squeeze_n"] = quiet_mean;
  s["hold_squeeze_std_n"] = quiet_std;
  s["relative_pose_error_mm"] = 1e3 * max_rel_err;
  s["push_followed_mm"] = 1e3 * max_push_follow;
  s["felt_push_n"] = max_felt_push;
  s["carry_tracking_rms_mm"] =
      carry_n > 0 ? 1e3 * std::sqrt(carry_sq / static_cast<double>(carry_n)) : 0.0;
  s["chip_off_grasp_mm"] = 1e3 * midpoint_gap;
  for (int h = 0; h < 2; ++h) {
    const char* arm = h == 0 ? "left" : "right";
    tactile_err[h].writeTo(s["squeeze_estimate"]["tactile"][arm]);
    joint_err[h].writeTo(s["squeeze_estimate"]["joint_torque"][arm]);
  }
  // Stable: the whole script ran (a run stopped early has shown nothing of the hold), nothing
  // faulted, the chip is whole and still between the domes at the end (within 5 mm of their
  // midpoint), and the hold was steady (squeeze σ under 10 % of its strength).
  s["stable"] = !run.interrupted() && quiet_n > 0 && !faulted && !ch.broken() &&
                midpoint_gap < 0.005 && quiet_std < 0.1 * setup.chip.break_force_n;
  return s;
}

}  // namespace fictel::scenarios
