// `fictel run free-space` and `fictel run contact`: closed-loop bilateral teleoperation through a
// delayed, lossy link (teleop_rig.h). A scripted operator makes the engage gesture, then moves the
// handle a few cm with the grasp half closed (K_H ≈ 0.5). In `contact` the tool is pressed onto a
// stiff surface and into a soft block, and the operator feels h_e through the delayed feedback.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <fictel/scenarios/operator_controls.h>
#include <fictel/scenarios/phase_metrics.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/teleop_log_row.h>
#include <fictel/scenarios/teleop_metrics.h>
#include <fictel/scenarios/teleop_operator.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/scenarios/teleop_run.h>
#include <fictel/scenarios/teleop_script.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

// The log row of this cycle, from the rig after its tick. p_prev: the TCP position one cycle
// before (for the speed).
TeleopLogRow logRow(const TeleopRig& rig, const TeleopOperator& op, double t, const Vec3& p0,
                    const Vec3& p_prev, double dt) {
  const master::MasterController& m = rig.master();
  const ReplicaRig& replica = rig.replica();
  TeleopLogRow r;
  r.time = t;
  r.contact_force_n = replica.plant().contactForce().norm();  // ground truth
  r.h_e_norm = replica.wrench().head<3>().norm();             // what the master is sent
  r.device_force_n = m.wrench().head<3>().norm();
  r.x = rig.replicaPose().p;
  r.x_d = m.mapping().desired(0).p;
  r.x_r = rig.gate().x_d.p;                     // the command as the replica has it: delayed
  const robot::ArmState& st = replica.state();  // after the step
  r.q = st.q;
  r.tau_cmd = replica.output().tau;
  r.tau_meas = st.tau_measured;
  r.ft = st.wrench_flange;
  r.k_h = m.diagnostics().feedback.k_h;
  r.kh_h_e_n = r.k_h * r.h_e_norm;
  r.gate = rig.gate().state == replica::GateState::kFollowing ? 1.0 : 0.0;
  r.op_state = static_cast<double>(m.state());
  r.err_norm = (r.x_r - r.x).norm();
  r.err_undelayed = (r.x_d - r.x).norm();
  r.tcp_speed = (r.x - p_prev).norm() / dt;
  r.e_replica = rig.replicaKineticEnergy();
  r.e_nlpd = rig.nlpdEnergy();
  r.e_device = rig.deviceKineticEnergy();
  r.e_total = r.e_replica + r.e_nlpd + r.e_device;
  r.fb_age = m.diagnostics().feedback_age_s;
  const master::LocalModelState& lm = m.diagnostics().feedback.local_model;
  r.model_plane = lm.has_plane ? 1.0 : 0.0;
  r.model_depth_m = lm.penetration_m;
  r.dx_d = r.x_d - p0;  // relative to the start pose, for the figure
  r.dx = r.x - p0;
  r.fc_active = rig.forceControl().output().active() ? 1.0 : 0.0;
  r.fc_offset = rig.forceControl().output().offset_W;
  r.k_eff = replica.controller().ic().nlpd().linear().effectiveStiffness();
  if (op.reactive()) {
    r.op_push_n = op.reactiveOperator().perceivedPush();
    r.op_lean_m = op.reactiveOperator().lean().norm();
    r.op_grip = op.reactiveOperator().grip();
  }
  return r;
}

TeleopRunSpec runSpec(const config::Config& c, const TeleopRig& rig,
                      const sim::KeyframeScript& script, double dt) {
  TeleopRunSpec spec;
  spec.dt = dt;
  spec.duration_s = c.positive("teleop.duration");
  spec.delay_s = rig.linkConfig().delay_s;
  spec.last_keyframe_s = script.keyframes().back().time_s;
  std::vector<double> kt, kx, ky, kz;
  for (const sim::IntentKeyframe& f : script.keyframes()) {
    kt.push_back(f.time_s);
    kx.push_back(f.pose_D.p.x());
    ky.push_back(f.pose_D.p.y());
    kz.push_back(f.pose_D.p.z());
  }
  spec.still = stillIntervals(kt, kx, ky, kz, spec.criteria.min_still_s);
  // A still script is no still loop when a patient moves the tool, the hand guides an exercise or
  // leans to a force goal: no holds are judged then (the phases are, phase_metrics.h).
  const bool leans = c.has("teleop.force_goals") && !c.rows("teleop.force_goals", 6).empty() &&
                     c.flag("teleop.operator.enabled");
  if (c.has("patient") || c.has("teleop.guidance") || leans) spec.still.clear();
  spec.device_force_limit_n = rig.device().limits().max_force_N;
  spec.f_max_n = c.positive("interaction.nlpd.linear.max_force");
  return spec;
}

// The run's figure: command, replica position, forces, energy. Returns gnuplot's error, if any.
std::string plotTeleopRun(const TeleopRig& rig, const char* name, const std::string& verdict,
                          const std::string& csv, const std::vector<std::string>& columns,
                          const std::string& png, const std::vector<PlotPanel>& panels) {
  PlotSpec spec;
  char title[200];
  std::snprintf(title, sizeof title,
                "fictel %s: one-way delay %g s, feedback %g Hz, loss %g, %s feedback: %s", name,
                rig.linkConfig().delay_s, rig.linkConfig().feedback_hz, rig.linkConfig().loss,
                master::feedbackMethodName(rig.master().params().feedback.method), verdict.c_str());
  spec.title = title;
  spec.panels = {
      {"master command x_d - x_0 [m]", {{"dx_d", "x_d"}, {"dy_d", "y_d"}, {"dz_d", "z_d"}}},
      {"replica position x - x_0 [m]", {{"dx", "x"}, {"dy", "y"}, {"dz", "z"}}},
      {"force [N]",
       {{"contact_force_n", "|F| contact (true)"},
        {"kh_h_e_n", "K_H |h_e|"},
        {"device_force_n", "|f| device (felt)"}}},
      {"energy [J]", {{"e_total", "E total"}, {"e_nlpd", "E NLPD"}}},
  };
  if (!panels.empty()) spec.panels = panels;
  return plotCsv(csv, columns, png, spec);
}

// What the rig counted: the link, the gate, the master's feedback, the device, the QP.
void writeRigSummary(nlohmann::json& s, const TeleopRig& rig) {
  s["feedback_method"] = master::feedbackMethodName(rig.master().params().feedback.method);
  s["h_e_source"] = rig.replica().wrenchSource() == WrenchSource::kObserver ? "observer" : "ft";
  s["link"] = {{"delay_s", rig.linkConfig().delay_s},
               {"jitter_s", rig.linkConfig().jitter_s},
               {"loss", rig.linkConfig().loss},
               {"feedback_hz", rig.linkConfig().feedback_hz}};
  const auto counters = [](const link::ChannelCounters& k) {
    return nlohmann::json{{"sent", k.sent},
                          {"delivered", k.delivered},
                          {"lost", k.lost},
                          {"dropped_rate_limit", k.dropped_rate_limit},
                          {"dropped_overflow", k.dropped_overflow}};
  };
  s["command_link"] = counters(rig.commandWire().counters());
  s["feedback_link"] = counters(rig.feedbackWire().counters());
  s["gate_holds"] = rig.gateHolds();
  s["master_feedback_messages"] = rig.master().counters().feedback_messages;
  s["master_feedback_faults"] = rig.master().counters().feedback_faults;
  s["master_lag_lookups_missed"] = rig.master().counters().lag_lookups_missed;
  s["device_force_saturations"] = rig.device().counters().force_saturations;
  // Ticks on which C_M clipped the rendered wrench to the device limits (the device never sees
  // more).
  s["feedback_saturated_ticks"] = rig.master().virtualFeedback().counters().saturations;
  s["qp_failures"] = rig.replica().output().ma.failures;
}

// Everything a run's verdict and summary are made of, fed one cycle at a time: the metric
// observers, each fixed in size up front (no allocation in the loop).
class TeleopObservers {
 public:
  TeleopObservers(const config::Config& c, const ScenarioContext& ctx, const TeleopRig& rig,
                  const TeleopRunSpec& spec, double dt)
      : metrics_(rig.replica().plant().limits(), dt),
        teleop_(spec),
        phases_(readPhases(c), dt),
        snapshots_(c, ctx.snapshots, ctx.out_dir) {}

  void observe(const TeleopRig& rig, const TeleopLogRow& row, double t) {
    const ReplicaRig& replica = rig.replica();
    const double h_e_error = (replica.wrench().head<3>() - replica.plant().contactForce()).norm();
    teleop_.add(row, h_e_error, replica.plant().faulted());
    phases_.add(t, row.contact_force_n, row.h_e_norm);
    snapshots_.update(replica.plant(), t);
    metrics_.addCycle(rig.replicaStateBefore(), row.tau_cmd, row.err_norm, replica.lastCycleUs());
  }
  std::size_t cycles() const { return teleop_.cycles(); }

  /// The verdict: the run's metrics, then a limit cycle within a phase or what the scenario's
  /// own finish() refuses (its summary fields go to `own`).
  TeleopMetrics::Verdict verdict(const TeleopMetrics::End& end, const TeleopExtras& extras,
                                 nlohmann::json& own) const {
    TeleopMetrics::Verdict v = teleop_.verdict(metrics_, end);
    std::vector<std::string> reasons = phases_.reasons();
    if (extras.finish) extras.finish(own, reasons);
    if (!reasons.empty() && !end.interrupted) {
      v.reasons.insert(v.reasons.end(), reasons.begin(), reasons.end());
      if (v.verdict != "no teleoperation") v.verdict = "unstable";
    }
    return v;
  }

  void writeTo(nlohmann::json& s, const TeleopMetrics::End& end,
               const TeleopMetrics::Verdict& v) const {
    metrics_.writeTo(s);
    teleop_.writeTo(s, metrics_, end);  // over metrics' tracking_rms_m: the delayed one
    s["verdict"] = v.verdict;
    s["stable"] = v.stable();
    s["unstable_reasons"] = v.reasons;
    if (!phases_.empty()) phases_.writeTo(s);
  }
  void writeSnapshotsTo(nlohmann::json& s) const { snapshots_.writeTo(s); }

 private:
  RunMetrics metrics_;
  TeleopMetrics teleop_;
  PhaseMetrics phases_;
  Snapshots snapshots_;
};

// Applies the FC rows of teleop.force_control whose time has come.
class ForceControlSchedule {
 public:
  explicit ForceControlSchedule(const config::Config& c) : events_(readForceControlEvents(c)) {}
  void apply(TeleopRig& rig, double t) {
    for (; next_ < events_.size() && events_[next_].time_s <= t; ++next_) {
      if (!rig.setForceControl(events_[next_].command)) {
        throw config::ConfigError("config field 'teleop.force_control[" + std::to_string(next_) +
                                  "]' is not a valid FC command");
      }
    }
  }

 private:
  std::vector<ForceControlEvent> events_;
  std::size_t next_ = 0;
};

}  // namespace

nlohmann::json runTeleop(const config::Config& c, const ScenarioContext& ctx, const char* name,
                         const TeleopExtras& extras) {
  // A recorded console session's controls (its link changes: the link is sized for them).
  ControlsTrack controls(c);
  TeleopRig rig(c, controls.empty() ? 0.0 : controls.maxDelay() + c.number("link.jitter_s"));
  const double dt = 1e-3;
  TeleopOperator op(c, dt);
  const TeleopRunSpec run_spec = runSpec(c, rig, op.script(), dt);
  TeleopObservers observers(c, ctx, rig, run_spec, dt);
  ForceControlSchedule fc_schedule(c);
  const double duration = run_spec.duration_s;
  const auto cycles = static_cast<std::size_t>(std::ceil(duration / dt));
  // Sweeps may keep every n-th row only: the metrics see every cycle either way.
  const std::size_t log_every = std::max<std::size_t>(ctx.log_every, 1);
  const std::size_t log_rows = (cycles + log_every - 1) / log_every;
  const std::filesystem::path dir(ctx.out_dir);
  // Streamed: the file holds every row up to the last flush (docs/logs.md).
  ctx.ready();  // the configuration is checked: the directory and config.yaml now
  const std::string plot_data = (dir / "plot_data.csv").string();  // a long run's figure
  sim::Recorder rec(TeleopLogRow::columns(), (dir / "log.csv").string(),
                    {.thin_every = plotThinning(log_rows), .thin_path = plot_data});
  bool ok = true;

  const Vec3 p0 = rig.replica().startPose().p;
  Vec3 p_prev = p0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < cycles; ++k) {
    if (stopRequested()) break;  // SIGINT / SIGTERM: stop here, report what ran
    const double t = rig.time();
    fc_schedule.apply(rig, t);
    controls.apply(rig, t);
    ok = rig.tick(op.intent(t, rig)) && ok;
    const TeleopLogRow row = logRow(rig, op, t, p0, p_prev, dt);
    p_prev = row.x;
    observers.observe(rig, row, t);
    if (extras.after_tick) extras.after_tick(rig, t);
    if (ctx.live) ctx.live->tick(rig);
    if (k % log_every == 0) row.writeTo(rec);
    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[%s] t = %5.1f / %.1f s  error %.1f mm  |F contact| %.1f N", name, t,
                   duration, 1e3 * row.err_norm, row.contact_force_n);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (ctx.progress) std::fprintf(stderr, "\n");

  const bool interrupted = observers.cycles() < cycles;
  rec.close();  // every row is in log.csv (throws if the disk refused some)
  const bool fault = rig.replica().plant().faulted();
  const TeleopMetrics::End end{.faulted = fault,
                               .interrupted = interrupted,
                               .simulator_overflows = rig.replica().plant().simulatorOverflows()};
  nlohmann::json own = nlohmann::json::object();
  const TeleopMetrics::Verdict verdict = observers.verdict(end, extras, own);

  const std::string png = std::string(name) + ".png";
  const std::string plot_error =
      ctx.plot ? plotTeleopRun(rig, name, verdict.verdict, rec.thinned() ? plot_data : rec.path(),
                               rec.columns(), (dir / png).string(), extras.panels)
               : std::string();

  nlohmann::json s;
  observers.writeTo(s, end, verdict);
  s.update(own);
  observers.writeSnapshotsTo(s);
  writeRigSummary(s, rig);
  if (!controls.empty()) {
    s["operator_controls"] = {{"rows", controls.rows()}, {"changes", controls.changes()}};
  }
  s["final_error_m"] = (rig.master().mapping().desired(0).p - rig.replicaPose().p).norm();
  s["plant_fault"] = fault ? std::string(rig.replica().plant().fault().message()) : "";
  s["completed"] = ok && !interrupted;
  s["interrupted"] = interrupted;
  s["log_rows"] = rec.rows();
  s["log_every_cycles"] = log_every;
  s["wall_seconds"] = wall;
  s["realtime_factor"] = observers.cycles() * dt / wall;
  s["plot"] = plot_error.empty() && ctx.plot ? png : "";
  if (!plot_error.empty()) s["plot_error"] = plot_error;
  return s;
}

nlohmann::json runFreeSpace(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "free-space");
}

nlohmann::json runContact(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "contact");
}

nlohmann::json runContactHold(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "contact-hold");
}

nlohmann::json runRehab(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "rehab");
}

}  // namespace fictel::scenarios
