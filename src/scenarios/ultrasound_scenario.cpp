// `fictel run ultrasound`: the sonographer leans the probe onto the gel phantom by feel, holds and
// scans a line (configs/scenarios/ultrasound.yaml). Beyond the teleoperation run's own figures:
// contact_fraction, force_rms_error_n and max_force_n over the scan, the B-mode images at the
// chosen instants, and a figure of the forces, the tracking error and the replica's stiffness.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <fictel/scenarios/phase_metrics.h>
#include <fictel/scenarios/png_writer.h>
#include <fictel/scenarios/scenario.h>
#include <fictel/scenarios/teleop_run.h>
#include <fictel/sim/bmode_image.h>
#include <fictel/sim/gel_phantom.h>

namespace fictel::scenarios {
namespace {

sim::BmodeParams readBmode(const config::Config& c) {
  sim::BmodeParams p;
  p.width_px = c.integer("ultrasound.bmode.width_px");
  p.height_px = c.integer("ultrasound.bmode.height_px");
  p.depth_m = c.positive("ultrasound.bmode.depth_m");
  p.frequency_mhz = c.positive("ultrasound.bmode.frequency_mhz");
  p.attenuation_db_cm_mhz = c.nonNegative("ultrasound.bmode.attenuation_db_cm_mhz");
  p.tgc = c.inRange("ultrasound.bmode.tgc", 0.0, 1.0);
  p.dynamic_range_db = c.positive("ultrasound.bmode.dynamic_range_db");
  p.couple_force_n = c.nonNegative("ultrasound.bmode.couple_force_n");
  const int seed = c.integer("ultrasound.bmode.seed");
  if (seed < 0) throw config::ConfigError("config field 'ultrasound.bmode.seed' must be >= 0");
  p.seed = static_cast<std::uint64_t>(seed);
  if (std::string err = p.validate("ultrasound.bmode"); !err.empty()) {
    throw config::ConfigError(err);
  }
  return p;
}

// The scan's figures, accumulated cycle by cycle from the true probe force.
struct ScanMetrics {
  double start_s = 0.0, end_s = 0.0, target_n = 0.0, threshold_n = 1.0;
  long cycles = 0, contact_cycles = 0;
  double err2 = 0.0, max_force = 0.0, max_scan_force = 0.0;
  double k_min = std::numeric_limits<double>::infinity(), k_max = 0.0;

  void add(double t, double force, double k_eff) {
    max_force = std::max(max_force, force);
    if (t < start_s || t >= end_s) return;
    ++cycles;
    if (force > threshold_n) ++contact_cycles;
    err2 += (force - target_n) * (force - target_n);
    max_scan_force = std::max(max_scan_force, force);
    k_min = std::min(k_min, k_eff);
    k_max = std::max(k_max, k_eff);
  }
};

}  // namespace

nlohmann::json runUltrasound(const config::Config& c, const ScenarioContext& ctx) {
  const sim::BmodeParams bmode = readBmode(c);
  std::vector<double> times = c.numbers("ultrasound.bmode.times_s");
  std::sort(times.begin(), times.end());
  ScanMetrics scan;
  scan.target_n = c.positive("ultrasound.target_force_n");
  scan.threshold_n = c.positive("ultrasound.contact_threshold_n");
  bool has_scan = false;
  for (const PhaseSpan& p : readPhases(c)) {
    if (p.name == "scan") {
      scan.start_s = p.start_s;
      scan.end_s = p.end_s;
      has_scan = true;
    }
  }
  if (!has_scan) throw config::ConfigError("config field 'teleop.phases.names' needs a 'scan'");
  const double ceiling = c.nonNegative("safety.max_contact_force_n");
  if (!(ceiling > 0.0)) {
    throw config::ConfigError(
        "config field 'safety.max_contact_force_n' must be set (> 0) for "
        "the ultrasound scan: the clinical ceiling");
  }
  const std::filesystem::path dir(ctx.out_dir);
  nlohmann::json images = nlohmann::json::array();
  std::size_t next_image = 0;

  TeleopExtras extras;
  extras.after_tick = [&](const TeleopRig& rig, double t) {
    const double force = rig.replica().plant().contactForce().norm();
    scan.add(t, force, rig.replica().controller().ic().nlpd().linear().effectiveStiffness());
    const auto* phantom = dynamic_cast<const sim::GelPhantom*>(rig.replica().environment());
    for (; next_image < times.size() && times[next_image] <= t; ++next_image) {
      if (phantom == nullptr) continue;
      const sim::GrayImage img = sim::renderBmode(*phantom, phantom->contact(), bmode);
      char name[64];
      std::snprintf(name, sizeof name, "bmode_%06.2fs.png", times[next_image]);
      writeGrayPng((dir / name).string(), img.width, img.height, img.pixels);
      images.push_back({{"time_s", t},
                        {"file", name},
                        {"in_contact", phantom->contact().in_contact},
                        {"probe_force_n", phantom->contact().normal_force_n},
                        {"indentation_m", phantom->contact().indentation_m},
                        {"probe_y_m", phantom->contact().probe_W.y()}});
    }
  };
  extras.finish = [&](nlohmann::json& s, std::vector<std::string>& reasons) {
    const double n = static_cast<double>(std::max<long>(scan.cycles, 1));
    s["contact_fraction"] = static_cast<double>(scan.contact_cycles) / n;
    s["force_rms_error_n"] = std::sqrt(scan.err2 / n);
    s["target_force_n"] = scan.target_n;
    s["max_force_n"] = scan.max_force;
    s["max_scan_force_n"] = scan.max_scan_force;
    s["clinical_ceiling_n"] = ceiling;
    s["scan_k_eff_min_n_m"] = scan.cycles > 0 ? scan.k_min : 0.0;
    s["scan_k_eff_max_n_m"] = scan.k_max;
    s["bmode_images"] = images;
    if (scan.max_force > ceiling) reasons.emplace_back("probe force above the clinical ceiling");
  };
  extras.panels = {
      {"force [N]",
       {{"contact_force_n", "|F| probe (true)"},
        {"kh_h_e_n", "K_H |h_e|"},
        {"device_force_n", "|f| device (felt)"}}},
      {"tracking error [m]", {{"err_norm", "|x_r - x| (delayed command)"}}},
      {"replica stiffness [N/m]", {{"k_eff", "FIC effective stiffness"}}},
      {"x - x_0 [m]", {{"dy", "y (scan)"}, {"dz", "z (depth)"}, {"dz_d", "z_d"}}},
  };
  return runTeleop(c, ctx, "ultrasound", extras);
}

}  // namespace fictel::scenarios
