// Passivity layers on the master's feedback port, the classical peers of the local-model feedback
// (REFERENCE §4). Both wrap the direct force f = K_H·S·h_e that the handle would render and watch
// the energy it exchanges with the handle, E = Σ −f·v·Δt (absorbed by the feedback element, v the
// handle velocity):
//
// - kTdpa, the time-domain passivity observer/controller (Ryu, Kwon, Hannaford 2004), one-port
//   form on the master port: whenever E would go negative — the delayed feedback has returned more
//   energy than it took — a damper α = −E/(|v|²Δt) is added along v, so E ≥ 0 always.
// - kTank, an energy tank (Ferraguti et al. 2015; Franken et al. 2011): the same ledger, started at
//   tank_initial_j and capped at tank_max_j (what the feedback absorbs beyond the cap is
//   dissipated, so no energy is banked for a later burst); the active part of f is cut so the tank
//   never drops below tank_floor_j.
//
// update() never allocates and never throws; the damper is clipped to max_damping (a device's
// renderable damping), so the ledger may dip below its bound only when the clip binds (counted).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include <fictel/math/param_table.h>
#include <fictel/math/status.h>
#include <fictel/math/types.h>

namespace fictel::master {

enum class PassivityLayerKind : std::uint8_t { kTdpa, kTank };

struct PassivityLayerParams {
  double tank_initial_j = 0.05;  ///< [J] ≥ floor: the tank's energy at start (kTank)
  double tank_max_j = 0.2;       ///< [J] > floor: its capacity (kTank)
  double tank_floor_j = 0.0;     ///< [J] ≥ 0 (kTank)
  double max_damping = 30.0;     ///< [N·s/m] > 0: the largest damper the layer adds

  std::string validate(std::string_view prefix = "passivity") const;
};

/// The passivity layer's parameters (math/param_table.h); floor < initial ≤ max is validate()'s.
template <class P, class V>
requires params::Describes<P, PassivityLayerParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kOptional;
  v(p.tank_initial_j, {"tank_initial_j", "J", kNonNegative, "tank: energy at start", kOptional});
  v(p.tank_max_j, {"tank_max_j", "J", params::kPositive, "tank: capacity", kOptional});
  v(p.tank_floor_j, {"tank_floor_j", "J", kNonNegative, "tank: never drops below", kOptional});
  v(p.max_damping,
    {"max_damping", "Ns/m", params::kPositive, "the largest damper the layer adds", kOptional});
}

class PassivityLayer {
 public:
  Status configure(PassivityLayerKind kind, const PassivityLayerParams& params, double dt,
                   std::string_view prefix = "passivity");
  void reset();
  /// The force to render [N] for the direct force f and the handle velocity v [m/s] (same frame).
  Vec3 update(const Vec3& f, const Vec3& v);

  /// The ledger E [J]: the observed energy (kTdpa) or the tank's level (kTank).
  double energy() const { return energy_; }
  double lowestEnergy() const { return lowest_; }
  std::uint64_t clippedTicks() const { return clipped_; }
  PassivityLayerKind kind() const { return kind_; }

 private:
  PassivityLayerKind kind_ = PassivityLayerKind::kTdpa;
  PassivityLayerParams params_{};
  double dt_ = 1e-3;
  double energy_ = 0.0, lowest_ = 0.0;
  std::uint64_t clipped_ = 0;
};

}  // namespace fictel::master
