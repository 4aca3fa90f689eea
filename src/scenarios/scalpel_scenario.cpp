// `fictel run scalpel`: the paper's first experiment, teleoperated (scenarios/two_arm_teleop_rig.h:
// one device, two arms, through the link). The left arm's hand holds a silicone skin pad down on
// its tray; the right arm's scalpel cuts it (sim/incision_pad.h: a force per engaged edge length,
// the slit's walls, puncture, a crossed incision weakens the pad; the pad slides on the tray unless
// held). The operator drives the hand first and presses it onto the pad, opens the grasp (no
// feedback), and the console switches the device to the scalpel arm: the hand keeps the target it
// was left, pressing. The operator then makes the cuts of `task.cuts`, turning the handle to each
// cut's heading — the last ones across the earlier incisions. Each arm's h_e is its joint-torque
// estimate (no F/T sensor, as in the paper). docs/bimanual.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <fictel/config/param_loader.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/two_arm_log.h>
#include <fictel/scenarios/two_arm_run.h>
#include <fictel/scenarios/two_arm_teleop_rig.h>
#include <fictel/sim/cut_pad_scene.h>
#include <fictel/sim/recorder.h>
#include <fictel/sim/sim_error.h>

namespace fictel::scenarios {
namespace {

// Section `task`: the operator's plan (the cuts are `task.cuts`).
struct ScalpelTask {
  double blade_tip_m = 0.0;
  double engage_s = 0.3;
  double press_s = 0.8;
  double press_duration_s = 1.5;
  double press_depth_m = 0.035;  // the handle pushed this far below the hand's start
  double relax_s = 2.6;          // the grasp opens: K_H to zero before the switch
  double switch_s = 3.0;         // the console gives the device to the scalpel arm
  double first_cut_s = 3.4;
  double grasp_pressing = 0.5;  // K_H ≈ 0.5 while pressing
  double grasp_cutting = 0.4;
  double approach_height_m = 0.012;
  double puncture_depth_m = 0.01;  // the operator pushes the blade this deep to get in
  double puncture_hold_s = 0.3;
  double cut_depth_m = 0.005;
  double cut_speed_m_s = 0.015;
  double travel_speed_m_s = 0.05;
  double end_hold_s = 1.0;
};

template <class P, class V>
requires params::Describes<P, ScalpelTask>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  const params::Bounds grasp{0.0, 1.0, false, false};
  v(p.blade_tip_m, {"blade_tip_m", "m", params::kAnyFinite, "the tip along the scalpel site's z"});
  v(p.engage_s, {"engage_s", "s", kNonNegative, "the operator engages"});
  v(p.press_s, {"press_s", "s", kNonNegative, "the operator starts pressing the hand down"});
  v(p.press_duration_s, {"press_duration_s", "s", kPositive, "over this long"});
  v(p.press_depth_m, {"press_depth_m", "m", kPositive, "the handle pushed this far down"});
  v(p.relax_s, {"relax_s", "s", kNonNegative, "the grasp opens (K_H to 0) before the switch"});
  v(p.switch_s, {"switch_s", "s", kNonNegative, "the console gives the device to the scalpel"});
  v(p.first_cut_s, {"first_cut_s", "s", kNonNegative, "the first cut's approach starts"});
  v(p.grasp_pressing, {"grasp_pressing", "", grasp, "the operator's grasp while pressing"});
  v(p.grasp_cutting, {"grasp_cutting", "", grasp, "and while cutting"});
  v(p.approach_height_m,
    {"approach_height_m", "m", kPositive, "the blade above the pad between cuts"});
  v(p.puncture_depth_m,
    {"puncture_depth_m", "m", kPositive, "the operator pushes the blade this deep to get in"});
  v(p.puncture_hold_s, {"puncture_hold_s", "s", kNonNegative, "and holds it there"});
  v(p.cut_depth_m, {"cut_depth_m", "m", kPositive, "the depth the operator cuts at"});
  v(p.cut_speed_m_s, {"cut_speed_m_s", "m/s", kPositive, "the stroke's speed"});
  v(p.travel_speed_m_s, {"travel_speed_m_s", "m/s", kPositive, "between cuts"});
  v(p.end_hold_s, {"end_hold_s", "s", kNonNegative, "the run goes on after the last cut"});
}

// One planned cut, pad frame: from `from`, along `dir`, `length` long; the handle turned `yaw`.
struct CutPlan {
  Vec2 from = Vec2::Zero(), dir = Vec2::UnitX();
  double length = 0.0, yaw = 0.0;
  double window_start = 0.0, draw_start = 0.0, draw_end = 0.0, window_end = 0.0;  // [s]
};

constexpr double kWristLimit = 1.05;  // [rad] the handle's turn kept inside the Sigma.7's 70°

std::vector<CutPlan> readCuts(const config::Config& c, const sim::IncisionPadParams& pad,
                              double heading0) {
  const auto rows = c.rows("task.cuts", 4);
  if (rows.empty()) throw config::ConfigError("config field 'task.cuts' must list the cuts");
  std::vector<CutPlan> cuts;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string field = "config field 'task.cuts[" + std::to_string(i) + "]";
    CutPlan k;
    k.from = Vec2(rows[i][0], rows[i][1]);
    k.dir = Vec2(std::cos(rows[i][2]), std::sin(rows[i][2]));
    k.length = rows[i][3];
    if (!(k.length > 0.0)) throw config::ConfigError(field + "[3]' (length) must be positive");
    for (const Vec2& e : {k.from, Vec2(k.from + k.length * k.dir)}) {
      if (std::abs(e.x()) > 0.5 * pad.size_x_m || std::abs(e.y()) > 0.5 * pad.size_y_m) {
        throw config::ConfigError(field + "' runs off the pad (" + std::to_string(pad.size_x_m) +
                                  " × " + std::to_string(pad.size_y_m) + " m about its centre)");
      }
    }
    k.yaw = std::remainder(rows[i][2] - heading0, 2.0 * M_PI);
    if (std::abs(k.yaw) > kWristLimit) {
      throw config::ConfigError(field + "[2]' (heading) turns the handle " + std::to_string(k.yaw) +
                                " rad from the blade's start, beyond " +
                                std::to_string(kWristLimit) + " (the device's wrist)");
    }
    cuts.push_back(k);
  }
  return cuts;
}

// The operator's hand: keyframes in the device frame, from the plan (positions relative to where
// the handle is when the device is switched to the scalpel, mapped back through T_M).
struct OperatorPlan {
  std::vector<sim::IntentKeyframe> frames;
  double end_s = 0.0;
};

OperatorPlan planOperator(const ScalpelTask& task, std::vector<CutPlan>& cuts, const Vec3& pad0,
                          const Vec3& blade0, const Mat3& R_WD, double scale) {
  OperatorPlan plan;
  const Mat3 R_DW = R_WD.transpose();
  const Vec3 press = R_DW * Vec3(0.0, 0.0, -task.press_depth_m) / scale;  // handle, left arm
  const auto key = [&](double t, const Vec3& p, double yaw, double grasp, std::uint32_t buttons) {
    sim::IntentKeyframe k;
    k.time_s = t;
    k.pose_D = {p, Quat(Eigen::AngleAxisd(yaw, R_DW * Vec3::UnitZ()))};
    k.grasp = grasp;
    k.buttons = buttons;
    // A step of no length (e.g. puncture_hold_s = 0) adds no keyframe: times must rise.
    if (!plan.frames.empty() && !(t > plan.frames.back().time_s)) return;
    plan.frames.push_back(k);
  };
  // Engage (grasp closed + button), press the hand down, open the grasp before the switch.
  key(0.0, Vec3::Zero(), 0.0, 1.0, 0);
  key(task.engage_s, Vec3::Zero(), 0.0, 1.0, 2);
  key(task.engage_s + 0.05, Vec3::Zero(), 0.0, 1.0, 0);
  key(task.press_s, Vec3::Zero(), 0.0, task.grasp_pressing, 0);
  key(task.press_s + task.press_duration_s, press, 0.0, task.grasp_pressing, 0);
  key(task.relax_s, press, 0.0, task.grasp_pressing, 0);
  key(task.relax_s + 0.3, press, 0.0, 0.1, 0);
  key(task.first_cut_s, press, 0.0, 0.1, 0);
  // The blade's targets (world) → handle positions: the handle at `press` when switched.
  const auto handle = [&](const Vec2& xy, double z) {
    const Vec3 target(pad0.x() + xy.x(), pad0.y() + xy.y(), pad0.z() + z);
    return Vec3(press + R_DW * (target - blade0) / scale);
  };
  double t = task.first_cut_s;
  Vec3 at = handle(Vec2(blade0.x() - pad0.x(), blade0.y() - pad0.y()), blade0.z() - pad0.z());
  for (CutPlan& k : cuts) {
    const Vec3 above = handle(k.from, task.approach_height_m);
    const double travel = std::max(0.8, (above - at).norm() * scale / task.travel_speed_m_s);
    k.window_start = t + travel;
    key(t + travel, above, k.yaw, task.grasp_cutting, 0);
    t += travel;
    key(t + 0.5, handle(k.from, -task.puncture_depth_m), k.yaw, task.grasp_cutting, 0);
    t += 0.5;
    key(t + task.puncture_hold_s, handle(k.from, -task.puncture_depth_m), k.yaw, task.grasp_cutting,
        0);
    t += task.puncture_hold_s;
    key(t + 0.2, handle(k.from, -task.cut_depth_m), k.yaw, task.grasp_cutting, 0);
    t += 0.2;
    k.draw_start = t;
    const Vec2 to = k.from + k.length * k.dir;
    t += k.length / task.cut_speed_m_s;
    key(t, handle(to, -task.cut_depth_m), k.yaw, task.grasp_cutting, 0);
    k.draw_end = t;
    key(t + 0.3, handle(to, task.approach_height_m), k.yaw, task.grasp_cutting, 0);
    t += 0.3;
    k.window_end = t;
    key(t + 0.2, handle(to, task.approach_height_m), k.yaw, task.grasp_cutting, 0);
    t += 0.2;
    at = handle(to, task.approach_height_m);
  }
  const Vec3 home =
      handle(Vec2(blade0.x() - pad0.x(), blade0.y() - pad0.y()), task.approach_height_m + 0.01);
  key(t + 1.0, home, 0.0, task.grasp_cutting, 0);
  plan.end_s = t + 1.0 + task.end_hold_s;
  return plan;
}

// What a cut's record says (its incisions, within its window).
struct CutResult {
  double deviation = 0.0, length = 0.0, contact = 0.0, peak_force = 0.0;
  int incisions = 0, crossings = 0;
};

void measureCut(const sim::IncisionPad& pad, const CutPlan& plan, CutResult& r) {
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < pad.incisions(); ++i) {
    const sim::Incision& cut = pad.incision(i);
    if (cut.start_s < plan.window_start || cut.start_s >= plan.window_end) continue;
    ++r.incisions;
    for (std::size_t j = 0; j < cut.count; ++j) {
      const Vec2& p = pad.points()[cut.first + j];
      if (j > 0) r.length += (p - pad.points()[cut.first + j - 1]).norm();
      pts.push_back(p);
    }
  }
  if (pts.size() < 2) return;
  // From the segment joining the incision's start and end points (the paper's measure).
  const Vec2 a = pts.front(), b = pts.back();
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  for (const Vec2& p : pts) {
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    r.deviation = std::max(r.deviation, (p - (a + s * ab)).norm());
  }
}

std::vector<std::string> logColumns() {
  std::vector<std::string> cols{"time"};
  for (const char* c :
       {"blade_force", "blade_fx", "blade_fy", "blade_fz", "blade_h_e", "palm_force", "palm_pull",
        "palm_h_e", "depth_mm", "blade_in", "crossing", "tip_x_mm", "tip_y_mm", "pad_slip_mm",
        "felt_force", "selected_arm", "sliding", "cycle_us"}) {
    cols.emplace_back(c);
  }
  appendTwoArmColumns(cols);
  return cols;
}

}  // namespace

nlohmann::json runScalpel(const config::Config& c, const ScenarioContext& ctx) {
  TwoArmTeleopRig teleop(c);
  TwoArmRig& rig = teleop.replica();
  ScalpelTask task;
  config::loadDeclared(c, "task", task);
  sim::CutPadSetup setup;
  config::loadDeclared(c, "pad", setup.pad);
  setup.blade_tip_m = task.blade_tip_m;
  const std::string site = c.text("interaction.control_site");
  setup.tool_sites = {"left_" + site, "right_" + site};
  std::unique_ptr<sim::CutPadScene> scene;
  try {
    scene = std::make_unique<sim::CutPadScene>(rig.plant(), setup, "pad");
  } catch (const sim::SimError& e) {
    throw config::ConfigError(e.what());
  }
  rig.plant().setEnvironment(scene.get());

  const Vec3 h0 = scene->bladeHeading();
  std::vector<CutPlan> cuts = readCuts(c, setup.pad, std::atan2(h0.y(), h0.x()));
  const master::TeleopMappingParams& mapping = teleop.master().params().mapping;
  const OperatorPlan plan =
      planOperator(task, cuts, setup.pad.center, scene->bladeTip(),
                   mapping.q_W_D.toRotationMatrix(), mapping.translation_scale);
  if (!(task.press_s + task.press_duration_s <= task.relax_s &&
        task.relax_s + 0.3 <= task.switch_s && task.switch_s < task.first_cut_s)) {
    throw config::ConfigError(
        "config field 'task': press_s + press_duration_s ≤ relax_s, relax_s + 0.3 ≤ switch_s < "
        "first_cut_s");
  }
  if (cuts.size() > setup.pad.max_cuts) {
    throw config::ConfigError("config field 'task.cuts': " + std::to_string(cuts.size()) +
                              " cuts, more than pad.max_cuts (" +
                              std::to_string(setup.pad.max_cuts) + ") can record");
  }
  if (plan.end_s > kMaxDuration_s) {
    throw config::ConfigError("config field 'task.cuts': the plan lasts " +
                              std::to_string(plan.end_s) + " s, beyond the longest run (" +
                              std::to_string(kMaxDuration_s) + " s)");
  }
  sim::KeyframeScript script;
  if (Status s = script.configure(plan.frames); !s.ok()) {
    throw config::ConfigError("config field 'task': the operator's plan: " + s.message());
  }
  if (!teleop.selectArms(0x01)) throw config::ConfigError("scalpel: cannot select the left arm");

  TwoArmRun run(c, ctx, rig, logColumns(), plan.end_s);
  sim::Recorder& rec = run.log();
  const sim::IncisionPad& pad = scene->pad();
  std::vector<CutResult> results(cuts.size());
  std::array<double, 2> peak_force{0.0, 0.0};
  double hold_sum = 0.0, hold_sq = 0.0, hold_min = 1e9;
  long hold_n = 0;
  double est_sq = 0.0, est_sum = 0.0;  // |h_e| from joint torques against the blade's true force
  long est_n = 0;
  bool switched = false, ok = true, was_crossing = false;
  std::size_t current = 0;
  int selected = 0;

  for (std::size_t k = 0; k < run.cycles(); ++k) {
    if (stopRequested()) break;
    const double t = rig.plant().time();
    if (!switched && t >= task.switch_s) {
      switched = teleop.selectArms(0x02);
      selected = 1;
    }
    ok = teleop.tick(script.at(t), {}) && ok;
    if (ctx.live) ctx.live->tick(teleop);
    const std::array<robot::ArmState, 2>& before = teleop.statesBefore();
    const replica::BimanualControllerOutput& o = rig.output();

    const Vec3 tip = scene->bladeTip() - pad.center();
    const Vec3& fb = pad.forceOnBlade();
    const Vec3& fp = pad.forceOnPalm();
    for (int h = 0; h < 2; ++h) {
      peak_force[h] = std::max(peak_force[h], rig.plant().contactForce(h).norm());
      run.metrics(h).addCycle(before[h], o.arm[h].tau, 0.0, rig.lastCycleUs());
    }
    while (current < cuts.size() && t >= cuts[current].window_end) ++current;
    if (current < cuts.size() && t >= cuts[current].window_start) {
      CutResult& r = results[current];
      r.peak_force = std::max(r.peak_force, fb.norm());
      if (t >= cuts[current].draw_start && t < cuts[current].draw_end && pad.bladeIn()) {
        r.contact += rig.dt();
      }
      if (pad.crossing() && !was_crossing) ++r.crossings;
    }
    was_crossing = pad.crossing();
    if (pad.bladeIn()) {
      const double e = rig.wrenchEstimate(1).head<3>().norm() - fb.norm();
      est_sum += e;
      est_sq += e * e;
      ++est_n;
    }
    if (t >= task.first_cut_s) {  // the hand holds the pad while the scalpel works
      hold_sum += fp.z();
      hold_sq += fp.z() * fp.z();
      hold_min = std::min(hold_min, fp.z());
      ++hold_n;
    }

    rec.beginRow();
    rec.push(t);
    rec.push(fb.norm());
    rec.pushAll(fb);
    rec.push(rig.wrenchEstimate(1).head<3>().norm());
    rec.push(fp.z());
    rec.push(fp.head<2>().norm());
    rec.push(rig.wrenchEstimate(0).z());
    rec.push(-1e3 * tip.z());
    rec.push(pad.bladeIn() ? 1.0 : 0.0);
    rec.push(pad.crossing() ? 1.0 : 0.0);
    rec.push(1e3 * tip.x());
    rec.push(1e3 * tip.y());
    rec.push(1e3 * pad.slip().norm());
    rec.push(teleop.master().wrench().head<3>().norm());
    rec.push(selected);
    rec.push(pad.sliding() ? 1.0 : 0.0);
    rec.push(rig.lastCycleUs());
    for (int h = 0; h < 2; ++h) pushArm(rec, before[h], o.arm[h].tau, rig.wrenchEstimate(h));
    rec.endRow();
    run.afterCycle(k, t);
    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[scalpel] t = %5.1f / %.1f s  cut %zu/%zu  incisions %zu", t,
                   plan.end_s, std::min(current + 1, cuts.size()), cuts.size(), pad.incisions());
    }
  }
  if (ctx.progress) std::fprintf(stderr, "\n");

  PlotSpec spec;
  spec.title = "fictel scalpel: a hand holds a silicone pad down, a scalpel cuts it (teleoperated)";
  spec.panels = {
      {"scalpel arm [N]",
       {{"blade_force", "|force on the blade| (true)"}, {"blade_h_e", "|h_e| from joint torques"}}},
      {"hand arm [N]",
       {{"palm_force", "palm pressing (true)"},
        {"palm_pull", "pad's pull on the palm"},
        {"palm_h_e", "h_e z from joint torques"}}},
      {"blade",
       {{"depth_mm", "tip depth [mm]"},
        {"blade_in", "in the pad"},
        {"crossing", "in an earlier incision"}}},
      {"operator",
       {{"felt_force", "|force on the handle| [N]"},
        {"selected_arm", "arm the device drives (0 hand, 1 scalpel)"},
        {"pad_slip_mm", "pad slid [mm]"}}},
  };
  nlohmann::json s;
  run.finish(spec, "scalpel.png", ok, s);

  // The incisions, from above (pad frame, mm), as the paper photographed them.
  const std::filesystem::path dir(ctx.out_dir);
  PathPlotSpec paths;
  paths.title = "fictel scalpel: the incisions seen from above (pad frame)";
  paths.x_label = "x [mm]";
  paths.y_label = "y [mm]";
  paths.x_lo = -500.0 * setup.pad.size_x_m;
  paths.x_hi = 500.0 * setup.pad.size_x_m;
  paths.y_lo = -500.0 * setup.pad.size_y_m;
  paths.y_hi = 500.0 * setup.pad.size_y_m;
  {
    std::ofstream csv(dir / "incisions.csv");
    csv << "incision,x_mm,y_mm\n";
    for (std::size_t i = 0; i < pad.incisions(); ++i) {
      const sim::Incision& cut = pad.incision(i);
      std::vector<std::pair<double, double>> path;
      for (std::size_t j = 0; j < cut.count; ++j) {
        const Vec2& p = pad.points()[cut.first + j];
        path.emplace_back(1e3 * p.x(), 1e3 * p.y());
        csv << i + 1 << "," << 1e3 * p.x() << "," << 1e3 * p.y() << "\n";
      }
      paths.paths.push_back(std::move(path));
      paths.labels.push_back(std::to_string(i + 1));
    }
  }
  const std::string cuts_error =
      ctx.plot ? plotPaths((dir / "cuts.png").string(), paths) : std::string();
  s["cuts_plot"] = ctx.plot && cuts_error.empty() ? "cuts.png" : "";
  if (!cuts_error.empty()) s["cuts_plot_error"] = cuts_error;
  s["files"] = ctx.plot && cuts_error.empty()
                   ? nlohmann::json::array({"incisions.csv", "cuts.gp", "cuts.png"})
                   : nlohmann::json::array({"incisions.csv"});

  nlohmann::json list = nlohmann::json::array();
  bool all_cut = true;
  double max_dev = 0.0;
  int crossings = 0;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    CutResult& r = results[i];
    measureCut(pad, cuts[i], r);
    const double draw = cuts[i].draw_end - cuts[i].draw_start;
    const double fraction = draw > 0.0 ? std::min(1.0, r.contact / draw) : 0.0;
    list.push_back({{"max_lateral_deviation_mm", 1e3 * r.deviation},
                    {"length_mm", 1e3 * r.length},
                    {"planned_length_mm", 1e3 * cuts[i].length},
                    {"contact_fraction", fraction},
                    {"peak_force_n", r.peak_force},
                    {"incisions", r.incisions},
                    {"crossed_incisions", r.crossings}});
    all_cut = all_cut && r.incisions == 1 && fraction >= 0.9;
    max_dev = std::max(max_dev, r.deviation);
    crossings += r.crossings;
  }
  s["cuts"] = list;
  s["incisions"] = pad.incisions();
  s["crossings"] = crossings;
  s["max_lateral_deviation_mm"] = 1e3 * max_dev;
  s["left"]["peak_force_n"] = peak_force[0];
  s["right"]["peak_force_n"] = peak_force[1];
  const double hold_mean = hold_n > 0 ? hold_sum / static_cast<double>(hold_n) : 0.0;
  const double hold_std =
      hold_n > 0
          ? std::sqrt(std::max(0.0, hold_sq / static_cast<double>(hold_n) - hold_mean * hold_mean))
          : 0.0;
  s["hold_force_n"] = hold_mean;
  s["hold_force_std_n"] = hold_std;
  s["hold_force_min_n"] = hold_n > 0 ? hold_min : 0.0;
  s["pad_max_slip_mm"] = 1e3 * pad.maxSlip();
  s["record_full"] = pad.recordFull();
  s["marks_drawn"] = scene->marksPlaced();
  // What the operator's feedback is made of while the blade is in: the joint-torque estimate.
  s["blade_estimate"]["bias_n"] = est_n > 0 ? est_sum / static_cast<double>(est_n) : 0.0;
  s["blade_estimate"]["rms_error_n"] = est_n > 0
                                           ? std::sqrt(est_sq / static_cast<double>(est_n))
                                           : 0.0;  // the incisions in the snapshots, 4 mm a mark
  const bool faulted = rig.plant().faulted(0) || rig.plant().faulted(1);
  // Stable: the whole plan ran, nothing faulted, every stroke made one incision and stayed in
  // the pad for ≥ 90 % of its draw, the pad did not slide (≤ 1 mm) and the hand held it down
  // steadily throughout (never under 1 N, σ under 20 % of its mean).
  s["stable"] = !run.interrupted() && !faulted && all_cut && pad.maxSlip() <= 1e-3 && hold_n > 0 &&
                hold_min >= 1.0 && hold_std <= 0.2 * hold_mean;
  return s;
}

}  // namespace fictel::scenarios
