// A soft tactile dome on a robot's tool, like the TacTip the paper mounts for the chip (a camera
// inside a silicone dome tracks the pins on its skin): the contact law the dome exerts on what it
// touches, and the force its own software reports.
//
// Contact (Hunt–Crossley, REFERENCE §6): a sphere of radius R pressed δ into a flat, rigid face
//   F_n = k·δ^{3/2}·(1 + α·δ̇),   k = (4/3)·E*·√R,   F_n ≥ 0
// (Hertz's law with the damping growing with the contact, so the force is continuous at first
// touch). Tangentially the skin sticks with a stiffness k_t until the friction cone μ·F_n caps it
// (an elasto-plastic stick: the skin's shear u, ‖k_t·u‖ ≤ μ·F_n).
//
// Sensing: the dome's software infers the force from the pins' displacement, that is from the
// deformation (δ, u) it sees, through its calibration: F̂_n = k·(1 + scale_error)·δ̂^{3/2},
// F̂_t = k_t·(1 + scale_error)·û, with δ̂ = δ + noise, û = u + noise, sampled at the camera's
// frame rate and held between frames. It sees no damping force: a fast press reads low, as a real
// TacTip's does.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>

namespace fictel::sim {

struct TactileDomeParams {
  double radius_m = 0.02;              ///< R [m]: the dome (a TacTip is 40 mm across)
  double modulus_pa = 4.0e4;           ///< E* [Pa]: the skin over its gel, as one contact modulus
  double damping_s_m = 1.0;            ///< α [s/m] of Hunt–Crossley
  double friction = 1.0;               ///< μ of the silicone skin
  double shear_stiffness_n_m = 800.0;  ///< k_t [N/m] of the skin's stick
  double shear_damping_ns_m = 0.2;     ///< [N·s/m] on the slip rate while stuck
  double offset_m = 0.0;  ///< [m] the dome's centre along the tool's z from the tool site
  // What the dome's software reports.
  double frame_rate_hz = 60.0;    ///< the camera's frame rate: the reading holds in between
  double depth_noise_m = 2.0e-5;  ///< σ of the seen deformation δ̂ [m] (pin tracking)
  double shear_noise_m = 2.0e-5;  ///< σ of the seen shear û [m], per axis
  double scale_error = 0.0;       ///< calibration error of this dome (0.05: reads 5 % high)
  std::uint64_t seed = 1;         ///< its noise stream (HeldChip: dome h draws from seed + h)

  double stiffness() const;  ///< k = (4/3)·E*·√R [N/m^{3/2}]
  std::string validate(const std::string& prefix) const;
};

template <class P, class V>
requires params::Describes<P, TactileDomeParams>
void describeParams(P& p, V& v) {
  using params::kAnyFinite;
  using params::kNonNegative;
  using params::kPositive;
  v(p.radius_m, {"radius_m", "m", kPositive, "R: the dome's radius"});
  v(p.modulus_pa, {"modulus_pa", "Pa", kPositive, "E*: its contact modulus (skin over gel)"});
  v(p.damping_s_m, {"damping_s_m", "s/m", kNonNegative, "α: F_n = k·δ^1.5·(1 + α·δ̇)"});
  v(p.friction, {"friction", "", kNonNegative, "μ of the skin on what it holds"});
  v(p.shear_stiffness_n_m, {"shear_stiffness_n_m", "N/m", kPositive, "k_t: the skin's stick"});
  v(p.shear_damping_ns_m, {"shear_damping_ns_m", "Ns/m", kNonNegative, "on the stuck slip rate"});
  v(p.offset_m, {"offset_m", "m", kAnyFinite, "its centre along the tool z from the tool site"});
  v(p.frame_rate_hz, {"frame_rate_hz", "Hz", kPositive, "the camera's rate (reading held)"});
  v(p.depth_noise_m, {"depth_noise_m", "m", kNonNegative, "σ of the deformation it sees"});
  v(p.shear_noise_m, {"shear_noise_m", "m", kNonNegative, "σ of the shear it sees, per axis"});
  v(p.scale_error, {"scale_error", "", params::Bounds{-0.5, 0.5, false, false},
                    "its calibration error (0.05 reads 5 % high)"});
  v(p.seed, {"seed", "", kNonNegative, "the readings' noise stream"});
}

/// The normal force [N] of a dome pressed `depth` [m] at `rate` [m/s] (both > 0 pressing in).
double domeNormalForce(const TactileDomeParams& p, double depth, double rate);

/// What one dome's software reports: the force on the dome [N, world], refreshed at the camera's
/// frame rate. update() never allocates, never throws.
class TactileReading {
 public:
  TactileReading(const TactileDomeParams& params, std::uint64_t seed);
  /// `t` [s] the simulation time; `depth` δ [m] (≤ 0: no contact); `normal` the unit normal
  /// along which the face pushes the dome (world); `shear` the skin's stretch u [m] (world, in
  /// the face's plane): how far the face has dragged the skin, which pulls the dome by k_t·u.
  const Vec3& update(double t, double depth, const Vec3& normal, const Vec3& shear) noexcept;
  const Vec3& force() const { return force_; }  ///< the last reading [N], on the dome, world

 private:
  TactileDomeParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  double next_frame_ = 0.0;
  Vec3 force_ = Vec3::Zero();
};

}  // namespace fictel::sim
