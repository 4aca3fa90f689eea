// `fictel run free-space` and `fictel run contact`: closed-loop bilateral teleoperation through a
// delayed, lossy link (teleop_rig.h). A scripted operator makes the engage gesture, then moves the
// handle a few cm with the grasp half closed (K_H ≈ 0.5). In `contact` the tool is pressed onto a
// stiff surface and into a soft block, and the operator feels h_e through the delayed feedback.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <fictel/scenarios/hold_metrics.h>
#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_rig.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

constexpr double kEnergyWindow_s = 3.0;
constexpr double kContactOn_N = 2.0, kContactOff_N = 1.0, kContactRelease_s = 0.05;

// The teleop log (docs/teleop_log.md): all numeric, one row per 1 ms cycle.
std::vector<std::string> logColumns() {
  std::vector<std::string> c{"time",     "contact_force_n",
                             "h_e_norm", "device_force_n",
                             "x",        "y",
                             "z",        "x_d",
                             "y_d",      "z_d",
                             "x_r",      "y_r",
                             "z_r"};
  for (const char* stem : {"q", "tau_cmd", "tau_meas"}) {
    for (int i = 1; i <= kArmDof; ++i) c.push_back(stem + std::to_string(i));
  }
  for (const char* n : {"ft_fx",    "ft_fy",         "ft_fz",     "ft_mx",       "ft_my",
                        "ft_mz",    "k_h",           "kh_h_e_n",  "gate",        "op_state",
                        "err_norm", "err_undelayed", "tcp_speed", "e_replica",   "e_nlpd",
                        "e_device", "e_total",       "fb_age",    "model_plane", "model_depth_m",
                        "dx_d",     "dy_d",          "dz_d",      "dx",          "dy",
                        "dz"}) {
    c.emplace_back(n);
  }
  return c;
}

/// Rows [time s, x, y, z (handle position in the device frame, m), grasp 0…1, buttons bits].
sim::KeyframeScript readScript(const config::Config& c) {
  const auto rows = c.rows("teleop.keyframes", 6);
  std::vector<sim::IntentKeyframe> frames;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    sim::IntentKeyframe k;
    k.time_s = r[0];
    k.pose_D.p = Vec3(r[1], r[2], r[3]);
    k.grasp = r[4];
    if (!(r[5] >= 0.0) || r[5] != std::floor(r[5])) {
      throw config::ConfigError("config field 'teleop.keyframes[" + std::to_string(i) +
                                "][5]' (buttons) must be a non-negative integer");
    }
    k.buttons = static_cast<std::uint32_t>(r[5]);
    frames.push_back(k);
  }
  sim::KeyframeScript script;
  const std::string err = script.configure(std::move(frames));
  if (!err.empty()) throw config::ConfigError("config field 'teleop.keyframes': " + err);
  return script;
}

// Peak-to-peak of a signal over [t0, t1], accumulated as the rows come (same comparisons, same
// order as a pass over the whole log).
struct PeakToPeak {
  double t0 = 0.0, t1 = 0.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  void add(double t, double v) {
    if (t < t0 || t > t1) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double value() const { return hi >= lo ? hi - lo : 0.0; }
};

// The last rows of (time, value), enough to cover a window before the end that is only known
// when the run stops (its memory is fixed: the window's length over the timestep).
class TailBuffer {
 public:
  TailBuffer(double window_s, double dt)
      : t_(static_cast<std::size_t>(std::ceil(window_s / dt)) + 16), v_(t_.size()) {}
  void add(double t, double v) {
    t_[head_] = t;
    v_[head_] = v;
    head_ = (head_ + 1) % t_.size();
    count_ = std::min(count_ + 1, t_.size());
  }
  double peakToPeak(double t0, double t1) const {
    PeakToPeak p{t0, t1};
    for (std::size_t i = 0; i < count_; ++i) {  // oldest first
      const std::size_t j = (head_ + t_.size() - count_ + i) % t_.size();
      p.add(t_[j], v_[j]);
    }
    return p.value();
  }

 private:
  std::vector<double> t_, v_;
  std::size_t head_ = 0, count_ = 0;
};

nlohmann::json runTeleop(const config::Config& c, const ScenarioContext& ctx, const char* name) {
  TeleopRig rig(c);
  const double duration = c.positive("teleop.duration");
  const sim::KeyframeScript script = readScript(c);
  const double device_force_limit = rig.device().limits().max_force_N;
  const double f_max = c.positive("interaction.nlpd.linear.max_force");

  const double dt = 1e-3;
  const auto cycles = static_cast<std::size_t>(std::ceil(duration / dt));
  const double delay = rig.linkConfig().delay_s;
  const std::filesystem::path dir(ctx.out_dir);
  // Streamed: the file holds every row up to the last flush (docs/logs.md).
  ctx.ready();  // the configuration is checked: the directory and config.yaml now
  const std::string plot_data = (dir / "plot_data.csv").string();  // a long run's figure
  sim::Recorder rec(logColumns(), (dir / "log.csv").string(),
                    {.thin_every = plotThinning(cycles), .thin_path = plot_data});
  RunMetrics metrics(rig.replica().plant().limits(), dt);

  std::vector<double> kt, kx, ky, kz;
  for (const sim::IntentKeyframe& f : script.keyframes()) {
    kt.push_back(f.time_s);
    kx.push_back(f.pose_D.p.x());
    ky.push_back(f.pose_D.p.y());
    kz.push_back(f.pose_D.p.z());
  }
  // Everything the verdict needs is accumulated during the run, in memory fixed up front:
  // - the energy's first window after engagement (online; [delay, delay + 3 s] as well, for a run
  //   that never engages), its last window (the last 3 s of rows);
  PeakToPeak energy_first_unengaged{delay, delay + kEnergyWindow_s}, energy_first;
  TailBuffer energy_tail(kEnergyWindow_s, dt);
  // - the holds: only the samples inside the script's still windows;
  const HoldCriteria criteria;
  HoldSampler hold_samples(stillIntervals(kt, kx, ky, kz, criteria.min_still_s), delay, criteria,
                           static_cast<double>(cycles) * dt, dt);
  // - the peak contact force from 0.5 s after the first contact on, until a fault (braked, the
  //   arm is no longer controlled: the fault is the verdict).
  double peak_after_impact = 0.0;
  double t_last_row = 0.0;
  std::size_t cycles_run = 0;
  double engage_time = -1.0, max_contact = 0.0, max_dev_force = 0.0, sum_dev_f2 = 0.0;
  double sum_err2 = 0.0, sum_err2_undelayed = 0.0, first_contact_s = -1.0, fault_s = -1.0;
  long engaged_cycles = 0, followed_cycles = 0;
  double h_e_err2_contact = 0.0, h_e_err2_free = 0.0;
  long h_e_contact_cycles = 0, h_e_free_cycles = 0;
  bool ok = true;
  int contact_episodes = 0;
  ContactHysteresis episodes{kContactOn_N, kContactOff_N, kContactRelease_s};

  const Vec3 p0 = rig.replica().startPose().p;
  Vec3 p_prev = p0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < cycles; ++k) {
    if (stopRequested()) break;  // SIGINT / SIGTERM: stop here, report what ran
    const double t = rig.time();
    ok = rig.tick(script.at(t)) && ok;
    if (fault_s < 0.0 && rig.replica().plant().faulted()) fault_s = t;
    const master::MasterController& m = rig.master();
    if (engage_time < 0.0 && m.state() == link::OperatorState::kEnabled) {
      engage_time = t;
      // The first window starts when the engagement reaches the replica (one delay later).
      energy_first.t0 = engage_time + delay;
      energy_first.t1 = energy_first.t0 + kEnergyWindow_s;
    }

    const math::Pose& x_d = m.mapping().desired(0);
    const math::Pose& x_r = rig.gate().x_d;  // the command as the replica has it: delayed
    const bool following = rig.gate().state == replica::GateState::kFollowing;
    const Vec3 p = rig.replicaPose().p;
    const double err = (x_r.p - p).norm();
    const double err_undelayed = (x_d.p - p).norm();
    const robot::ArmState& st = rig.replica().state();                   // after the step
    const double h_e = rig.replica().wrench().head<3>().norm();          // what the master is sent
    const double contact = rig.replica().plant().contactForce().norm();  // ground truth
    // How well h_e (the observer by default) matches the true contact force, in contact and free.
    const double h_e_error =
        (rig.replica().wrench().head<3>() - rig.replica().plant().contactForce()).norm();
    if (contact > kContactOn_N) {
      h_e_err2_contact += h_e_error * h_e_error;
      ++h_e_contact_cycles;
    } else if (contact == 0.0) {
      h_e_err2_free += h_e_error * h_e_error;
      ++h_e_free_cycles;
    }
    const double dev_f = m.wrench().head<3>().norm();
    const double k_h = m.diagnostics().feedback.k_h;
    const double speed = (p - p_prev).norm() / dt;
    p_prev = p;
    max_contact = std::max(max_contact, contact);
    if (first_contact_s < 0.0 && contact > kContactOn_N) first_contact_s = t;
    // Contact episodes with hysteresis: on above 2 N, off after 50 ms below 1 N (an impact's
    // rebound of a few ms is not a new episode). Two presses give two; a tool bouncing on the
    // surface (delay-driven) gives more.
    contact_episodes += episodes.step(contact, dt) == ContactHysteresis::Event::kMade;
    max_dev_force = std::max(max_dev_force, dev_f);
    sum_dev_f2 += dev_f * dev_f;
    if (engage_time >= 0.0) {
      sum_err2_undelayed += err_undelayed * err_undelayed;
      ++engaged_cycles;
    }
    if (following) {
      sum_err2 += err * err;
      ++followed_cycles;
    }
    metrics.addCycle(rig.replicaStateBefore(), rig.replica().output().tau, err,
                     rig.replica().lastCycleUs());

    const double e_rep = rig.replicaKineticEnergy(), e_nlpd = rig.nlpdEnergy();
    const double e_dev = rig.deviceKineticEnergy();
    const master::LocalModelState& lm = m.diagnostics().feedback.local_model;
    rec.beginRow();
    rec.push(t);
    rec.push(contact);
    rec.push(h_e);
    rec.push(dev_f);
    rec.pushAll(p);
    rec.pushAll(x_d.p);
    rec.pushAll(x_r.p);
    rec.pushAll(st.q);
    rec.pushAll(rig.replica().output().tau);
    rec.pushAll(st.tau_measured);
    rec.pushAll(st.wrench_flange);
    rec.push(k_h);
    rec.push(k_h * h_e);
    rec.push(following ? 1.0 : 0.0);
    rec.push(static_cast<double>(m.state()));
    rec.push(err);
    rec.push(err_undelayed);
    rec.push(speed);
    rec.push(e_rep);
    rec.push(e_nlpd);
    rec.push(e_dev);
    rec.push(e_rep + e_nlpd + e_dev);
    rec.push(m.diagnostics().feedback_age_s);
    rec.push(lm.has_plane ? 1.0 : 0.0);
    rec.push(lm.penetration_m);
    rec.pushAll(Vec3(x_d.p - p0));  // relative to the start pose, for the figure
    rec.pushAll(Vec3(p - p0));
    rec.endRow();

    const double e_total = e_rep + e_nlpd + e_dev;
    if (engage_time >= 0.0) energy_first.add(t, e_total);
    energy_first_unengaged.add(t, e_total);
    energy_tail.add(t, e_total);
    hold_samples.add(t, contact, dev_f, k_h * h_e, speed);
    if (first_contact_s >= 0.0 && !(fault_s >= 0.0 && t >= fault_s) && t >= first_contact_s + 0.5) {
      peak_after_impact = std::max(peak_after_impact, contact);
    }
    t_last_row = t;
    cycles_run = k + 1;

    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[%s] t = %5.1f / %.1f s  error %.1f mm  |F contact| %.1f N", name, t,
                   duration, 1e3 * err, contact);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (ctx.progress) std::fprintf(stderr, "\n");

  const bool interrupted = cycles_run < cycles;
  rec.close();  // every row is in log.csv (throws if the disk refused some)

  // Energy growth: peak-to-peak of the total energy over the last window against the first
  // window after engagement. A passive loop with the operator at rest at the end only loses
  // energy, so the ratio stays ≤ 1; a delay-driven oscillation makes it grow.
  const double t_end = static_cast<double>(cycles_run) * dt;
  const double ptp_first =
      engage_time < 0.0 ? energy_first_unengaged.value() : energy_first.value();
  const double ptp_last = energy_tail.peakToPeak(t_end - kEnergyWindow_s, t_end);
  const double ratio = ptp_last / std::max(ptp_first, 1e-6);
  const bool fault = rig.replica().plant().faulted();
  // The ratio only means "energy keeps oscillating with the operator at rest" when the last
  // window starts after the last scripted move has gone to the replica and back (two delays).
  const double t_rest = script.keyframes().back().time_s + 2.0 * delay;
  const bool window_valid = t_end - kEnergyWindow_s >= t_rest;

  // Holds and still windows from the script, on the true contact force.
  const HoldReport holds = hold_samples.report(cycles_run > 0 ? t_last_row : 0.0);
  const double peak_limit = std::min(1.2 * f_max, 70.0);

  std::vector<std::string> reasons;
  if (followed_cycles == 0) reasons.emplace_back("no command reached the replica");
  if (fault) reasons.emplace_back("plant fault");
  // The energy ratio means something only with the end window after the operator came to rest.
  if (window_valid && !(ratio <= 1.0)) reasons.emplace_back("energy still oscillating at the end");
  if (max_dev_force > device_force_limit + 1e-9) reasons.emplace_back("device force limit");
  if (metrics.limitViolations() > 0) reasons.emplace_back("joint limit violations");
  if (holds.bounces_during_hold > 0) reasons.emplace_back("bounces during a hold");
  if (holds.min_within_band < criteria.min_within_band) {
    reasons.emplace_back("hold force outside ±30 % of its median");
  }
  if (holds.oscillation_index > criteria.max_oscillation) reasons.emplace_back("force oscillation");
  if (holds.still_speed_rms_m_s > criteria.max_still_speed) {
    reasons.emplace_back("tool moving while the operator is still");
  }
  if (peak_after_impact > peak_limit) reasons.emplace_back("contact force peak after impact");
  std::string verdict;
  if (followed_cycles == 0) {
    verdict = "no teleoperation";
  } else if (!reasons.empty()) {
    verdict = "unstable";
  } else if (!window_valid || holds.skipped_too_short > 0 || engage_time < 0.0) {
    verdict = "too short";
  } else {
    verdict = "stable";
  }
  // Stopped by a signal: the metrics are those of what ran, the verdict is no verdict.
  if (interrupted) verdict = "interrupted";
  const bool stable = verdict == "stable";

  PlotSpec spec;
  char title[200];
  std::snprintf(title, sizeof title,
                "fictel %s: one-way delay %g s, feedback %g Hz, loss %g, %s feedback: %s", name,
                delay, rig.linkConfig().feedback_hz, rig.linkConfig().loss,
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
  const std::string png = std::string(name) + ".png";
  const std::string plot_error = ctx.plot ? plotCsv(rec.thinned() ? plot_data : rec.path(),
                                                    rec.columns(), (dir / png).string(), spec)
                                          : std::string();

  nlohmann::json s;
  metrics.writeTo(s);
  s["verdict"] = verdict;
  s["stable"] = stable;
  s["unstable_reasons"] = reasons;
  s["feedback_method"] = master::feedbackMethodName(rig.master().params().feedback.method);
  s["h_e_source"] = rig.replica().wrenchSource() == WrenchSource::kObserver ? "observer" : "ft";
  s["h_e_error_rms_contact_n"] =
      h_e_contact_cycles > 0 ? std::sqrt(h_e_err2_contact / static_cast<double>(h_e_contact_cycles))
                             : 0.0;
  s["h_e_error_rms_free_n"] =
      h_e_free_cycles > 0 ? std::sqrt(h_e_err2_free / static_cast<double>(h_e_free_cycles)) : 0.0;
  // Against the command the replica had (delayed by the link), while it followed commands.
  s["tracking_rms_m"] =
      followed_cycles > 0 ? std::sqrt(sum_err2 / static_cast<double>(followed_cycles)) : 0.0;
  s["tracking_rms_undelayed_m"] =
      engaged_cycles > 0 ? std::sqrt(sum_err2_undelayed / static_cast<double>(engaged_cycles))
                         : 0.0;
  s["force_feedback_rms_n"] =
      std::sqrt(sum_dev_f2 / static_cast<double>(std::max<std::size_t>(cycles_run, 1)));
  s["max_device_force_n"] = max_dev_force;
  s["max_contact_force_n"] = max_contact;
  s["max_contact_force_after_impact_n"] = peak_after_impact;
  s["contact_force_peak_limit_n"] = peak_limit;
  s["contact_episodes"] = contact_episodes;
  holds.writeTo(s);
  s["transparent"] = holds.transparent(criteria);
  s["energy_first_ptp_j"] = ptp_first;
  s["energy_last_ptp_j"] = ptp_last;
  s["energy_growth_ratio"] = ratio;
  s["energy_window_after_rest"] = window_valid;
  s["engage_time_s"] = engage_time;
  s["final_error_m"] = (rig.master().mapping().desired(0).p - rig.replicaPose().p).norm();
  s["plant_fault"] = fault ? std::string(rig.replica().plant().fault().message()) : "";
  s["completed"] = ok && !interrupted;
  s["interrupted"] = interrupted;
  s["log_rows"] = rec.rows();
  s["link"] = {{"delay_s", delay},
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
  s["sim_seconds"] = t_end;
  s["wall_seconds"] = wall;
  s["realtime_factor"] = t_end / wall;
  s["plot"] = plot_error.empty() && ctx.plot ? png : "";
  if (!plot_error.empty()) s["plot_error"] = plot_error;
  return s;
}

}  // namespace

nlohmann::json runFreeSpace(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "free-space");
}

nlohmann::json runContact(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "contact");
}

nlohmann::json runContactHold(const config::Config& c, const ScenarioContext& ctx) {
  return runTeleop(c, ctx, "contact-hold");
}

}  // namespace fictel::scenarios
