#include <cmath>
#include <filesystem>

#include <fictel/scenarios/two_arm_run.h>

namespace fictel::scenarios {
namespace {

std::size_t cyclesOf(double duration, double dt) {
  return static_cast<std::size_t>(std::ceil(duration / dt));
}

std::string readyDir(const ScenarioContext& ctx) {
  ctx.ready();
  return ctx.out_dir;
}

}  // namespace

TwoArmRun::TwoArmRun(const config::Config& c, const ScenarioContext& ctx, const TwoArmRig& rig,
                     const std::vector<std::string>& columns, double duration)
    : ctx_(ctx),
      rig_(rig),
      dir_(readyDir(ctx)),
      cycles_(cyclesOf(duration, rig.dt())),
      rec_(columns, (std::filesystem::path(dir_) / "log.csv").string(),
           {.thin_every = plotThinning(cycles_),
            .thin_path = (std::filesystem::path(dir_) / "plot_data.csv").string()}),
      metrics_{RunMetrics(rig.plant().limits(), rig.dt()),
               RunMetrics(rig.plant().limits(), rig.dt())},
      snapshots_(c, ctx.snapshots, ctx.out_dir),
      wall0_(std::chrono::steady_clock::now()) {}

void TwoArmRun::afterCycle(std::size_t k, double t) {
  snapshots_.update(rig_.plant(), t);
  cycles_run_ = k + 1;
}

void TwoArmRun::finish(const PlotSpec& spec, const std::string& png, bool ok, nlohmann::json& s) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  rec_.close();
  const std::string data =
      rec_.thinned() ? (std::filesystem::path(dir_) / "plot_data.csv").string() : rec_.path();
  const std::string plot_error =
      ctx_.plot ? plotCsv(data, rec_.columns(), (std::filesystem::path(dir_) / png).string(), spec)
                : std::string();
  metrics_[0].writeTo(s["left"]);
  metrics_[1].writeTo(s["right"]);
  const double simulated = static_cast<double>(cycles_run_) * rig_.dt();
  s["sim_seconds"] = simulated;
  s["wall_seconds"] = wall;
  s["realtime_factor"] = simulated / wall;
  s["coordination_qp_failures"] = rig_.controller().coordination().output().failures;
  s["engage_failures"] = rig_.output().engage_failures;
  const sim::ArmPlant& p = rig_.plant();
  s["plant_fault"] = p.faulted(0) || p.faulted(1)
                         ? std::string(p.fault(p.faulted(0) ? 0 : 1).message())
                         : std::string();
  s["completed"] = ok && !interrupted();
  s["interrupted"] = interrupted();
  s["log_rows"] = rec_.rows();
  s["plot"] = plot_error.empty() && ctx_.plot ? png : "";
  if (!plot_error.empty()) s["plot_error"] = plot_error;
  snapshots_.writeTo(s);
}

}  // namespace fictel::scenarios
