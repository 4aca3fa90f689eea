// A synthetic B-mode ultrasound image of the phantom's slice under the probe (the ultrasound
// scenario's "monitor"): the slice along the probe's array (world x) at the probe's y, from its
// face down to depth_m. What a sonographer relies on once in contact:
// - the layers as the probe compresses them (each thinner by its compression δ_i), their
//   boundaries as bright specular lines, the table under the block as a bright line and shadow;
// - the inclusions cut by the slice as fluid-filled (anechoic) discs with a bright rim and
//   posterior enhancement, displaced with their layer;
// - speckle fixed to the tissue (seeded by the undeformed position, so it moves as the gel is
//   pressed), depth attenuation at the probe's frequency with part of it compensated (TGC), and
//   log compression to 8 bits;
// - no image without acoustic coupling: out of contact (or under couple_force_n) the screen shows
//   only noise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fictel/sim/gel_phantom.h>

namespace fictel::sim {

struct BmodeParams {
  int width_px = 256;                  ///< lateral pixels across the probe's length
  int height_px = 320;                 ///< depth pixels
  double depth_m = 0.07;               ///< imaging depth [m]
  double frequency_mhz = 7.5;          ///< a linear probe's centre frequency
  double attenuation_db_cm_mhz = 0.5;  ///< soft tissue / gelatin, one way
  double tgc = 0.8;                    ///< share of the round-trip attenuation the gain compensates
  double dynamic_range_db = 45.0;      ///< log compression
  double couple_force_n = 0.5;         ///< below this contact force there is no acoustic coupling
  std::uint64_t seed = 7;

  std::string validate(const std::string& prefix) const;
};

struct GrayImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  ///< row-major, top row (the probe's face) first
  std::uint8_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

/// Renders the slice under the probe in the phantom's current contact state.
GrayImage renderBmode(const GelPhantom& phantom, const PhantomContact& contact,
                      const BmodeParams& params);

}  // namespace fictel::sim
