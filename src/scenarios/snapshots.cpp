#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <utility>

#include <fictel/scenarios/png_writer.h>
#include <fictel/scenarios/snapshots.h>

namespace fictel::scenarios {

Snapshots::Snapshots(const config::Config& c, bool enabled, std::string out_dir)
    : dir_(std::move(out_dir)) {
  if (!c.has("snapshots")) return;
  const std::vector<double> times = c.numbers("snapshots.times_s");
  width_ = c.integer("snapshots.width_px");
  height_ = c.integer("snapshots.height_px");
  if (width_ < 16 || width_ > 4096 || height_ < 16 || height_ > 4096) {
    throw config::ConfigError(
        "config field 'snapshots.width_px' / 'snapshots.height_px' must be in [16, 4096]");
  }
  camera_.lookat = c.vec3("snapshots.camera.lookat");
  camera_.distance_m = c.positive("snapshots.camera.distance_m");
  camera_.azimuth_deg = c.number("snapshots.camera.azimuth_deg");
  camera_.elevation_deg = c.inRange("snapshots.camera.elevation_deg", -90.0, 90.0);
  if (enabled) times_ = times;
  std::sort(times_.begin(), times_.end());
}

Snapshots::~Snapshots() = default;

void Snapshots::update(const sim::ArmPlant& plant, double t) {
  for (; next_ < times_.size() && times_[next_] <= t; ++next_) {
    if (!error_.empty()) continue;
    if (!renderer_) {
      renderer_ = sim::OffscreenRenderer::create(plant.model(), width_, height_, &error_);
      if (!renderer_) continue;
    }
    if (!renderer_->render(plant.data(), camera_, rgb_, &error_, plant.environment())) continue;
    char name[64];
    std::snprintf(name, sizeof name, "snapshot_%06.2fs.png", times_[next_]);
    writeRgbPng((std::filesystem::path(dir_) / name).string(), width_, height_, rgb_);
    taken_.push_back({{"time_s", t}, {"file", name}});
  }
}

void Snapshots::writeTo(nlohmann::json& s) const {
  s["snapshots"] = taken_;
  if (!error_.empty()) s["snapshot_error"] = error_;
}

}  // namespace fictel::scenarios
