// The scene's snapshots at chosen instants (section `snapshots`: times_s, width_px, height_px and
// a camera), rendered headless (sim/offscreen_renderer.h) into snapshot_<t>s.png beside the log.
// The renderer is made at the first instant; where there is no EGL display the run goes on and
// its summary says why there are no snapshots.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <fictel/config/config.h>
#include <fictel/sim/arm_plant.h>
#include <fictel/sim/offscreen_renderer.h>

namespace fictel::scenarios {

class Snapshots {
 public:
  /// Reads `snapshots` (none when absent or !enabled); throws config::ConfigError naming a bad
  /// field.
  Snapshots(const config::Config& c, bool enabled, std::string out_dir);
  ~Snapshots();
  /// Takes the snapshots due by simulated time t.
  void update(const sim::ArmPlant& plant, double t);
  /// `snapshots`: [{time_s, file}], and `snapshot_error` if rendering was not possible.
  void writeTo(nlohmann::json& s) const;

 private:
  std::vector<double> times_;
  std::size_t next_ = 0;
  int width_ = 640, height_ = 480;
  sim::SnapshotCamera camera_;
  std::string dir_;
  std::unique_ptr<sim::OffscreenRenderer> renderer_;
  std::string error_;
  nlohmann::json taken_ = nlohmann::json::array();
  std::vector<std::uint8_t> rgb_;
};

}  // namespace fictel::scenarios
