#include <algorithm>
#include <cmath>
#include <cstdint>

#include <fictel/math/param_check.h>
#include <fictel/sim/bmode_image.h>

namespace fictel::sim {
namespace {

// A reproducible uniform number in (0, 1) from a lattice cell and a seed (splitmix64).
double hashUniform(std::int64_t a, std::int64_t b, std::uint64_t seed) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(a) +
                    0xBF58476D1CE4E5B9ull * static_cast<std::uint64_t>(b);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) / 9007199254740992.0;
}

// Rayleigh speckle with unit mean, constant over a resolution cell of the undeformed tissue.
double speckle(double x, double z, std::uint64_t seed) {
  constexpr double kLateralCell = 5e-4, kAxialCell = 2.5e-4;  // [m] a 7.5 MHz probe's
  const double u = hashUniform(static_cast<std::int64_t>(std::floor(x / kLateralCell)),
                               static_cast<std::int64_t>(std::floor(z / kAxialCell)), seed);
  return std::sqrt(-2.0 * std::log(u)) / 1.2533;  // Rayleigh(σ = 1) / its mean √(π/2)
}

}  // namespace

std::string BmodeParams::validate(const std::string& prefix) const {
  if (width_px < 8 || width_px > 4096) return prefix + ".width_px must be in [8, 4096]";
  if (height_px < 8 || height_px > 4096) return prefix + ".height_px must be in [8, 4096]";
  return params::checkFields(prefix, {{"depth_m", depth_m, true},
                                      {"frequency_mhz", frequency_mhz, true},
                                      {"attenuation_db_cm_mhz", attenuation_db_cm_mhz, false},
                                      {"tgc", tgc, false},
                                      {"dynamic_range_db", dynamic_range_db, true},
                                      {"couple_force_n", couple_force_n, false}});
}

GrayImage renderBmode(const GelPhantom& phantom, const PhantomContact& contact,
                      const BmodeParams& p) {
  GrayImage img;
  img.width = p.width_px;
  img.height = p.height_px;
  img.pixels.assign(static_cast<std::size_t>(p.width_px) * p.height_px, 0);
  const GelPhantomParams& g = phantom.params();
  const bool coupled = contact.in_contact && contact.normal_force_n >= p.couple_force_n;
  const double top = g.top_center_W.z();
  const double y = contact.probe_W.y();
  // Round-trip attenuation left after the gain [dB per m of depth].
  const double loss_db_m = 2.0 * p.attenuation_db_cm_mhz * p.frequency_mhz * 100.0 * (1.0 - p.tgc);
  const std::size_t layers = g.layers.size();
  // Compressed layer boundaries below the face (depth of each layer's bottom).
  std::array<double, GelPhantomParams::kMaxLayers + 1> bottom{};
  for (std::size_t i = 0; i < layers; ++i) {
    const double squashed =
        g.layers[i].thickness_m - (coupled ? contact.layer_compression_m[i] : 0.0);
    bottom[i + 1] = bottom[i] + std::max(squashed, 1e-6);
  }
  // Undeformed z of a screen depth d (inverse of the compression), and the layer it falls in.
  const auto undeformed = [&](double d, std::size_t* layer) {
    double z0 = top;
    for (std::size_t i = 0; i < layers; ++i) {
      if (d < bottom[i + 1]) {
        *layer = i;
        const double f = (d - bottom[i]) / (bottom[i + 1] - bottom[i]);
        return z0 - f * g.layers[i].thickness_m;
      }
      z0 -= g.layers[i].thickness_m;
    }
    *layer = layers;  // the table
    return z0 - (d - bottom[layers]);
  };
  const double dz = p.depth_m / p.height_px;
  const double dx = g.probe_length_m / p.width_px;
  for (int col = 0; col < p.width_px; ++col) {
    const double x = contact.probe_W.x() + (col + 0.5) * dx - 0.5 * g.probe_length_m;
    double shadow = 1.0;  // what passes the structures above (the table reflects everything)
    for (int row = 0; row < p.height_px; ++row) {
      const double d = (row + 0.5) * dz;
      double echo = 0.0;
      std::size_t layer = 0;
      const double z = undeformed(d, &layer);
      if (layer < layers) {
        echo = 0.08 * std::pow(2.2, static_cast<double>(layer));  // denser gel scatters more
      }
      for (std::size_t i = 1; i <= layers; ++i) {  // specular boundaries (the last: the table)
        const double line = std::exp(-std::pow((d - bottom[i]) / 4e-4, 2));
        echo += (i == layers ? 1.5 : 0.8) * line;
      }
      if (layer >= layers && d > bottom[layers] + 1e-3) shadow = std::min(shadow, 0.05);
      for (const PhantomInclusion& inc : g.inclusions) {
        const double dy = y - inc.center_W.y();
        if (std::abs(dy) >= inc.radius_m) continue;
        const double r = std::sqrt(inc.radius_m * inc.radius_m - dy * dy);  // its cut
        const double rho = std::hypot(x - inc.center_W.x(), z - inc.center_W.z());
        if (rho < r - 3e-4) {
          echo *= 0.04;  // fluid: anechoic
        } else if (rho < r + 3e-4) {
          echo += 0.7;  // its wall
        } else if (std::abs(x - inc.center_W.x()) < r && z < inc.center_W.z()) {
          echo *= 1.4;  // posterior enhancement: less attenuation through the fluid
        }
      }
      double intensity =
          echo * shadow * speckle(x, z, p.seed) * std::pow(10.0, -loss_db_m * d / 20.0);
      if (!coupled) intensity = 0.02 * speckle(x + 1.0, d, p.seed + 1);  // air: noise only
      const double db = 20.0 * std::log10(std::max(intensity, 1e-9));
      const double level = std::clamp((db + p.dynamic_range_db) / p.dynamic_range_db, 0.0, 1.0);
      img.pixels[static_cast<std::size_t>(row) * p.width_px + col] =
          static_cast<std::uint8_t>(std::lround(255.0 * level));
    }
  }
  return img;
}

}  // namespace fictel::sim
