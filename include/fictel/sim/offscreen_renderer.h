// Snapshots of the simulated scene without a display: MuJoCo's renderer on an EGL context of
// Mesa's surfaceless platform (software rasterised when there is no GPU), into MuJoCo's offscreen
// buffer. For the figures of a run, never the 1 kHz loop: a frame takes tens of ms.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include <fictel/math/types.h>
#include <fictel/sim/environment.h>

namespace fictel::sim {

struct SnapshotCamera {
  Vec3 lookat = Vec3(0.45, 0.0, 0.45);  ///< [m] world
  double distance_m = 1.5;
  double azimuth_deg = 135.0;
  double elevation_deg = -20.0;
};

class OffscreenRenderer {
 public:
  /// A renderer for `model`'s scenes, width × height pixels; nullptr and *error set when there
  /// is no EGL display or OpenGL context to be had.
  static std::unique_ptr<OffscreenRenderer> create(const mjModel& model, int width, int height,
                                                   std::string* error);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Renders `data` (of the model it was made for) from `camera`: RGB rows, top first. False
  /// (and *error) if the context cannot be made current.
  /// `decor`: an environment that draws into the scene too (Environment::decorate), or null.
  bool render(const mjData& data, const SnapshotCamera& camera, std::vector<std::uint8_t>& rgb,
              std::string* error, const Environment* decor = nullptr);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OffscreenRenderer() = default;
  struct Egl;
  std::unique_ptr<Egl> egl_;
  mjModel* model_ = nullptr;  // a copy: the offscreen size is the model's
  mjvScene scene_{};
  mjrContext context_{};
  mjvOption option_{};
  int width_ = 0, height_ = 0;
};

}  // namespace fictel::sim
