// `fictel run reach`: the foundation's main job. One simulated Panda tracks minimum-jerk moves
// between scripted waypoints with the FIC interaction controller, takes an external push, and
// returns. Everything runs on the simulation clock, so the log is reproducible bit for bit.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include <fictel/scenarios/plot.h>
#include <fictel/scenarios/replica_rig.h>
#include <fictel/scenarios/run_metrics.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/snapshots.h>
#include <fictel/scenarios/trajectory.h>
#include <fictel/sim/recorder.h>

namespace fictel::scenarios {
namespace {

constexpr double kPushSettle_s = 0.3;  // the arm has yielded and the estimate settled by then

std::vector<std::string> logColumns() {
  std::vector<std::string> cols{"time"};
  for (const char* prefix : {"q", "qd", "tau"}) {
    for (int i = 1; i <= kArmDof; ++i) cols.push_back(prefix + std::to_string(i));
  }
  for (const char* c :
       {"x", "y", "z", "x_d", "y_d", "z_d", "rot_err", "fx", "fy", "fz", "mx", "my", "mz", "f_norm",
        "push_fx", "push_fy", "push_fz", "err_norm", "fic_f_norm"}) {
    cols.emplace_back(c);
  }
  return cols;
}

MinJerkTrajectory readTrajectory(const config::Config& c, const math::Pose& start) {
  std::vector<Waypoint> wps{{0.0, start}};
  const auto rows = c.rows("reach.waypoints", 7);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (!(r[0] > wps.back().time)) {
      throw config::ConfigError("config field 'reach.waypoints[" + std::to_string(i) +
                                "][0]' (time) must increase and be > 0");
    }
    Waypoint w;
    w.time = r[0];
    w.pose.p = start.p + Vec3(r[1], r[2], r[3]);
    w.pose.q = (math::quatExp(Vec3(r[4], r[5], r[6])) * start.q).normalized();
    wps.push_back(w);
  }
  return MinJerkTrajectory(std::move(wps));
}

}  // namespace

nlohmann::json runReach(const config::Config& c, const ScenarioContext& ctx) {
  ReplicaRig rig(c);
  const double duration = c.positive("reach.duration");
  const MinJerkTrajectory traj = readTrajectory(c, rig.startPose());
  const std::string push_site_name = c.text("reach.push.site");
  const int push_site = rig.plant().siteId(push_site_name);
  if (push_site < 0) {
    throw config::ConfigError("config field 'reach.push.site': no site '" + push_site_name + "'");
  }
  const double push_start = c.nonNegative("reach.push.start");
  const double push_end = push_start + c.nonNegative("reach.push.duration");
  const Vec3 push_force = c.vec3("reach.push.force");

  const double dt = rig.dt();
  const auto cycles = static_cast<std::size_t>(std::ceil(duration / dt));
  const std::filesystem::path dir(ctx.out_dir);
  // Streamed: the file holds every row up to the last flush (docs/logs.md).
  ctx.ready();  // the configuration is checked: the directory and config.yaml now
  const std::string plot_data = (dir / "plot_data.csv").string();  // a long run's figure
  sim::Recorder rec(logColumns(), (dir / "log.csv").string(),
                    {.thin_every = plotThinning(cycles), .thin_path = plot_data});
  RunMetrics metrics(rig.plant().limits(), dt);
  Snapshots snapshots(c, ctx.snapshots, ctx.out_dir);
  std::size_t cycles_run = 0;
  replica::ArmCommand cmd = rig.holdCommand();
  double max_push_displacement = 0.0;
  double push_h_e_error = 0.0;  // largest |h_e − push| once the push has settled [N]
  bool ok = true;

  const auto wall0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < cycles; ++k) {
    if (stopRequested()) break;  // SIGINT / SIGTERM: stop here, report what ran
    const double t = rig.state().time;
    traj.sample(t, cmd.x_d, cmd.twist_d);
    const bool pushing = t >= push_start && t < push_end;
    Vec6 push = Vec6::Zero();
    if (pushing) push.head<3>() = push_force;
    rig.plant().setExternalWrench(push_site, push);

    const robot::ArmState before = rig.state();
    ok = rig.step(cmd) && ok;
    if (ctx.live) ctx.live->tick(rig, cmd);
    snapshots.update(rig.plant(), t);
    const replica::InteractionOutput& o = rig.output().ic;
    const Vec6 error = math::poseError(cmd.x_d, o.x);  // to the operator's command, not MA's
    const double err = error.head<3>().norm();
    if (t >= push_start && t < push_end + 1.0) {
      max_push_displacement = std::max(max_push_displacement, err);
    }
    metrics.addCycle(before, o.tau, err, rig.lastCycleUs());
    // h_e at the state `before`: the observer's estimate from this step's update, or the F/T
    // reading that came with that state (plant.sensors.wrench_source).
    const Vec6& h_e =
        rig.wrenchSource() == WrenchSource::kObserver ? rig.wrench() : before.wrench_flange;
    if (t >= push_start + kPushSettle_s && t < push_end) {
      push_h_e_error = std::max(push_h_e_error, (h_e.head<3>() - push.head<3>()).norm());
    }

    rec.beginRow();
    rec.push(t);
    rec.pushAll(before.q);
    rec.pushAll(before.qd);
    rec.pushAll(o.tau);
    rec.pushAll(o.x.p);
    rec.pushAll(cmd.x_d.p);
    rec.push(error.tail<3>().norm());
    rec.pushAll(h_e);
    rec.push(h_e.head<3>().norm());
    rec.pushAll(push.head<3>());
    rec.push(err);
    rec.push(o.wrench_nlpd.head<3>().norm());
    rec.endRow();
    cycles_run = k + 1;

    if (ctx.progress && k % 1000 == 0) {
      std::fprintf(stderr, "\r[reach] t = %5.1f / %.1f s  error %.1f mm", t, duration, 1e3 * err);
    }
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (ctx.progress) std::fprintf(stderr, "\n");

  const bool interrupted = cycles_run < cycles;
  rec.close();  // every row is in log.csv (throws if the disk refused some)
  PlotSpec spec;
  spec.title = rig.maEnabled() ? "fictel reach: motion adaptation + FIC interaction controller"
                               : "fictel reach: FIC interaction controller (no MA)";
  spec.panels = {
      {"position [m]",
       {{"x", "x"}, {"x_d", "x_d"}, {"y", "y"}, {"y_d", "y_d"}, {"z", "z"}, {"z_d", "z_d"}}},
      {"error [m], [rad]", {{"err_norm", "|p_d - p|"}, {"rot_err", "|log(R_d R^T)|"}}},
      {"force [N]",
       {{"f_norm",
         rig.wrenchSource() == WrenchSource::kObserver ? "|h_e| (observer)" : "|h_e| (F/T sensor)"},
        {"fic_f_norm", "|f_FIC|"},
        {"push_fy", "push f_y"}}},
      {"torque [Nm]", {{"tau1", "tau1"}, {"tau2", "tau2"}, {"tau4", "tau4"}, {"tau6", "tau6"}}},
  };
  const std::string plot_error = ctx.plot
                                     ? plotCsv(rec.thinned() ? plot_data : rec.path(),
                                               rec.columns(), (dir / "reach.png").string(), spec)
                                     : std::string();

  nlohmann::json s;
  metrics.writeTo(s);
  s["sim_seconds"] = static_cast<double>(cycles_run) * dt;
  s["wall_seconds"] = wall;
  s["realtime_factor"] = static_cast<double>(cycles_run) * dt / wall;
  s["push_max_displacement_m"] = max_push_displacement;
  s["h_e_source"] = rig.wrenchSource() == WrenchSource::kObserver ? "observer" : "ft";
  s["push_h_e_error_n"] = push_h_e_error;
  s["final_error_m"] = math::poseError(cmd.x_d, rig.output().ic.x).head<3>().norm();
  s["ma_enabled"] = rig.maEnabled();
  s["qp_failures"] = rig.output().ma.failures;
  s["plant_fault"] = rig.plant().faulted() ? std::string(rig.plant().fault().message()) : "";
  s["completed"] = ok && !interrupted;
  s["interrupted"] = interrupted;
  s["log_rows"] = rec.rows();
  s["plot"] = plot_error.empty() && ctx.plot ? "reach.png" : "";
  if (!plot_error.empty()) s["plot_error"] = plot_error;
  snapshots.writeTo(s);
  return s;
}

}  // namespace fictel::scenarios
