// A light, brittle chip (a potato crisp: ≈ 1.5 g, breaks above ≈ 2 N, REFERENCE §6) held between
// two tactile domes (sim/tactile_dome.h), one on each arm's tool: its motion and the contact
// forces, with no MuJoCo in it (sim/held_chip.h puts it in the plant).
//
// The chip is a thin rigid plate of half-thickness t whose face normal n stays fixed in the world
// (it translates, never turns: two opposed point contacts leave it free to pivot, and what the
// scenario measures is forces and positions). A dome on the side σ = ±1 of the plate (σ = sign of
// (c − p)·n at the start) presses it δ = R + t − σ·(c − p)·n where its centre c, within the chip's
// radius; the force on the chip is −σ·n·F_n plus the skin's stick, capped by μ·F_n.
//
// Before the hands hold it the chip rests in a holder (someone's fingers): a spring to where it
// started, at most holder_max_force, until released. The user may push it (setPush). The squeeze,
// min(F_n,left, F_n,right), breaks the chip beyond break_force_n: it is out of the task from then
// on (it stays where it broke and touches nothing).
//
// The chip is 1.5 g against domes of ≈ 1 kN/m: its own frequency (≈ 160 Hz) is too fast for an
// explicit 1 ms step, so each step() integrates it in `substeps` steps, the domes moving at their
// step-start velocities. step() never allocates, never throws.
#pragma once

#include <array>
#include <string>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>
#include <fictel/sim/tactile_dome.h>

namespace fictel::sim {

struct ChipParams {
  double mass_kg = 0.0015;
  double half_thickness_m = 0.001;  ///< t
  double radius_m = 0.025;  ///< a dome farther than this from its centre (in its plane) misses it
  double break_force_n = 2.0;   ///< the squeeze it breaks at
  Vec3 normal = Vec3::UnitY();  ///< n, its face normal (world), normalised on use
  double holder_stiffness_n_m = 300.0;
  double holder_damping_ns_m = 1.0;
  double holder_max_force_n = 1.0;  ///< the holder lets it slip beyond this
  std::uint64_t substeps = 10;      ///< per step()

  std::string validate(const std::string& prefix) const;
};

template <class P, class V>
requires params::Describes<P, ChipParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  v(p.mass_kg, {"mass_kg", "kg", kPositive, "the chip's mass"});
  v(p.half_thickness_m, {"half_thickness_m", "m", kPositive, "half its thickness"});
  v(p.radius_m, {"radius_m", "m", kPositive, "its extent: a dome beyond it misses the chip"});
  v(p.break_force_n, {"break_force_n", "N", kPositive, "it breaks above this squeeze"});
  v(p.normal, {"normal", "", params::kAnyFinite, "its face normal (world; it does not turn)"});
  v(p.holder_stiffness_n_m,
    {"holder_stiffness_n_m", "N/m", kNonNegative, "the holder keeps it where it started"});
  v(p.holder_damping_ns_m, {"holder_damping_ns_m", "Ns/m", kNonNegative, "and damps it"});
  v(p.holder_max_force_n, {"holder_max_force_n", "N", kNonNegative, "with at most this force"});
  v(p.substeps, {"substeps", "", params::Bounds{1.0, 1000.0, false, false},
                 "integration steps of the chip per plant step"});
}

/// One dome's motion over the coming step, world frame.
struct DomeMotion {
  Vec3 center = Vec3::Zero();            ///< c [m]
  Vec3 velocity = Vec3::Zero();          ///< ċ [m/s]
  Vec3 angular_velocity = Vec3::Zero();  ///< ω [rad/s] (the contact point moves by ω × r)
};

/// One dome's contact at the end of a step.
struct DomeContact {
  bool touching = false;
  double depth = 0.0;                 ///< δ [m] (≤ 0: apart)
  double normal_force = 0.0;          ///< F_n [N]
  Vec3 normal = Vec3::Zero();         ///< along which the chip pushes the dome (σ·n)
  Vec3 shear = Vec3::Zero();          ///< the skin's stretch u [m]
  Vec3 point = Vec3::Zero();          ///< where the force acts [m]
  Vec3 force_on_dome = Vec3::Zero();  ///< [N] averaged over the step (what the arm felt)
};

class ChipBetweenDomes {
 public:
  /// The chip at `start`, the domes' centres at `domes` (their sides of the chip are taken from
  /// these), in `gravity` [m/s²]. Params must be valid (validate()).
  ChipBetweenDomes(const ChipParams& chip, const TactileDomeParams& dome, const Vec3& start,
                   const std::array<Vec3, 2>& domes, const Vec3& gravity);

  void step(const std::array<DomeMotion, 2>& domes, double dt) noexcept;

  void releaseHolder() { held_ = false; }
  void setPush(const Vec3& force) { push_ = force; }  ///< the user's hand on the chip [N]

  const Vec3& position() const { return p_; }
  const Vec3& velocity() const { return v_; }
  const Vec3& start() const { return start_; }
  const Vec3& normal() const { return n_; }
  const DomeContact& contact(int h) const { return contact_[h]; }
  bool held() const { return held_; }
  bool broken() const { return broken_; }
  double squeeze() const { return squeeze_; }         ///< min(F_n) at the step's end [N]
  double maxSqueeze() const { return max_squeeze_; }  ///< over every substep so far [N]
  /// Kinetic energy and the energy stored in the domes' skin (normal and shear) [J].
  double energy() const;
  const ChipParams& params() const { return chip_; }
  const TactileDomeParams& dome() const { return dome_; }

 private:
  ChipParams chip_;
  TactileDomeParams dome_;
  Vec3 n_, start_, gravity_;
  std::array<double, 2> side_{-1.0, 1.0};
  Vec3 p_, v_ = Vec3::Zero(), push_ = Vec3::Zero();
  std::array<DomeContact, 2> contact_{};
  bool held_ = true, broken_ = false;
  double squeeze_ = 0.0, max_squeeze_ = 0.0;
};

}  // namespace fictel::sim
