// A silicone skin pad on a tray, cut by a scalpel and held down by a hand (the paper's first
// experiment): the forces on the blade and on the palm, the pad's slip on the tray, and the
// incisions it records, with no MuJoCo in it (sim/cut_pad_scene.h puts it in the plant).
//
// Pad frame: the world's axes, origin at the pad's top surface centre, which slides in x, y with
// the pad. Depth δ = −z of a point.
//
// The blade is a straight edge inclined at θ to the surface, heading c (the scalpel's cutting
// direction, horizontal), lateral axis n = ẑ × c. Its tip first indents the surface
// (F = k_ind·δ + b·δ̇ up, the pad's local stiffness to a sharp point) until that force passes
// the puncture force: the blade is then in, an incision starts, and it stays in until the tip
// leaves the surface (or the pad). In the material, with engaged edge length L = δ/sin θ:
// - cutting: advancing the edge into uncut material (v·ê > 0, ê = sin θ·c − cos θ·ẑ, forward and
//   down) is resisted by the cutting force per edge length f_L (REFERENCE §6: 0.16–0.19 N/mm),
//   F = −f_L·L·tanh(v·ê / v₀)·ê; withdrawing along the slit is free;
// - lateral: the slit's walls hold the blade on the line it has cut: F = −E·L·y − b·L·ẏ with y
//   the blade's lateral offset from the slit's end; the slit's end follows the tip along c and
//   bends towards it over the steering length ℓ (a blade turns its cut gradually);
// - the tray under the pad stops the tip (k_floor beyond the pad's thickness).
// Where the tip runs through an earlier incision the pad is cut already: the cutting, lateral and
// puncture resistances there are `crossed_strength` times their values (a crossed incision
// weakens the pad).
//
// The palm (a flat square, the hand end-effector) presses the pad's top: Kelvin–Voigt,
// F = E·A/h·δ + b·δ̇, the pad's compression under it. The blade's pull on the pad slides it on the
// tray unless friction holds it: the tray's μ_t·(m g + F_palm + F_blade,down), and the palm's
// μ_h·F_palm (the hand holding it down). Held, the tray takes the pull first and the palm the rest;
// beyond both, the pad slides with the blade and drags under the palm.
//
// The incisions are kept as polylines (one per cut, pad frame) and as a grid of cells of
// incision_width_m marked with the cut that crossed them. Capacity is fixed at construction
// (max_cuts, max_points): step() never allocates, never throws.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fictel/math/param_table.h>
#include <fictel/math/types.h>

namespace fictel::sim {

using Vec2 = Eigen::Vector2d;

struct IncisionPadParams {
  Vec3 center = Vec3(0.55, 0.0, 0.11);  ///< [m] world, its top surface's centre at the start
  double size_x_m = 0.12;
  double size_y_m = 0.14;
  double thickness_m = 0.01;     ///< h
  double mass_kg = 0.18;         ///< m (silicone ≈ 1.07 g/cm³)
  double modulus_pa = 1.5e5;     ///< E (REFERENCE §6: Ecoflex 0.1 MPa, Dragon Skin 10 0.2 MPa)
  double cut_force_n_m = 170.0;  ///< f_L per metre of engaged edge (REFERENCE §6: 0.16–0.19 N/mm)
  double puncture_force_n = 2.0;   ///< the tip's indentation force that breaks the skin (ours)
  double blade_angle_rad = 0.785;  ///< θ, the edge's inclination to the surface
  double indent_stiffness_n_m = 1000.0;   ///< k_ind, the surface under the tip before puncture
  double indent_damping_ns_m = 2.0;       ///< b (indentation)
  double lateral_damping_ns_m2 = 2000.0;  ///< b per metre of edge (lateral)
  double steer_length_m = 0.004;          ///< ℓ
  double speed_scale_m_s = 0.002;         ///< v₀: the cutting force is full above this speed
  double crossed_strength = 0.3;          ///< what is left of the pad's resistance in an incision
  double incision_width_m = 0.001;        ///< the grid's cell
  double floor_stiffness_n_m = 5e4;       ///< the tray under the pad
  double tray_friction = 0.5;             ///< μ_t, pad on tray
  double palm_friction = 1.0;             ///< μ_h, palm on pad
  double palm_half_size_m = 0.02;         ///< the palm: a square of this half side
  double palm_damping_ns_m = 40.0;
  std::uint64_t max_cuts = 64;
  std::uint64_t max_points = 40000;  ///< over all cuts (one every incision_width_m / 4)

  std::string validate(const std::string& prefix) const;
};

template <class P, class V>
requires params::Describes<P, IncisionPadParams>
void describeParams(P& p, V& v) {
  using params::kNonNegative;
  using params::kPositive;
  const params::Bounds fraction{0.0, 1.0, false, false};
  const params::Bounds angle{0.05, 1.5, false, false};
  const params::Bounds count{1.0, 1e6, false, false};
  v(p.center, {"center", "m", params::kAnyFinite, "its top surface's centre at the start (world)"});
  v(p.size_x_m, {"size_x_m", "m", kPositive, "its extent along x"});
  v(p.size_y_m, {"size_y_m", "m", kPositive, "and along y"});
  v(p.thickness_m, {"thickness_m", "m", kPositive, "its thickness"});
  v(p.mass_kg, {"mass_kg", "kg", kPositive, "its mass"});
  v(p.modulus_pa, {"modulus_pa", "Pa", kPositive, "the silicone's Young's modulus"});
  v(p.cut_force_n_m,
    {"cut_force_n_m", "N/m", kNonNegative, "cutting force per metre of engaged blade edge"});
  v(p.puncture_force_n,
    {"puncture_force_n", "N", kPositive, "the tip's force that breaks the skin"});
  v(p.blade_angle_rad, {"blade_angle_rad", "rad", angle, "the edge's inclination to the surface"});
  v(p.indent_stiffness_n_m,
    {"indent_stiffness_n_m", "N/m", kPositive, "the surface under the tip before puncture"});
  v(p.indent_damping_ns_m, {"indent_damping_ns_m", "Ns/m", kNonNegative, "and its damping"});
  v(p.lateral_damping_ns_m2,
    {"lateral_damping_ns_m2", "Ns/m²", kNonNegative, "the slit's damping per metre of edge"});
  v(p.steer_length_m,
    {"steer_length_m", "m", kPositive, "the cut bends towards the blade over this length"});
  v(p.speed_scale_m_s,
    {"speed_scale_m_s", "m/s", kPositive, "the cutting force is full above this speed"});
  v(p.crossed_strength,
    {"crossed_strength", "", fraction, "the pad's resistance left in an earlier incision"});
  v(p.incision_width_m, {"incision_width_m", "m", kPositive, "an incision's width (grid cell)"});
  v(p.floor_stiffness_n_m, {"floor_stiffness_n_m", "N/m", kPositive, "the tray under the pad"});
  v(p.tray_friction, {"tray_friction", "", kNonNegative, "pad on tray"});
  v(p.palm_friction, {"palm_friction", "", kNonNegative, "palm on pad"});
  v(p.palm_half_size_m, {"palm_half_size_m", "m", kPositive, "the palm's half side"});
  v(p.palm_damping_ns_m, {"palm_damping_ns_m", "Ns/m", kNonNegative, "the pad under the palm"});
  v(p.max_cuts, {"max_cuts", "", count, "incisions recorded at most"});
  v(p.max_points, {"max_points", "", count, "incision points recorded at most (all cuts)"});
}

/// A tool's motion at the start of a step, world frame.
struct ToolPoint {
  Vec3 position = Vec3::Zero();  ///< the blade's tip, or the palm's centre [m]
  Vec3 velocity = Vec3::Zero();  ///< [m/s]
};

/// One incision: its points are points()[first, first + count).
struct Incision {
  std::size_t first = 0, count = 0;
  double start_s = 0.0, end_s = 0.0;  ///< puncture and withdrawal
  double peak_force_n = 0.0;          ///< |force on the blade| while in
  bool open = false;                  ///< the blade is still in
};

class IncisionPad {
 public:
  /// Validated params (validate() empty); allocates the record. g: gravity [m/s²] (world).
  IncisionPad(const IncisionPadParams& params, const Vec3& gravity);

  /// One step of dt [s] at time t [s]; heading: the blade's cutting direction (world, need not be
  /// horizontal or unit: its horizontal part is used; ignored when it has none).
  void step(const ToolPoint& blade, const Vec3& heading, const ToolPoint& palm, double t,
            double dt);

  const Vec3& forceOnBlade() const { return blade_force_; }  ///< [N] world
  const Vec3& forceOnPalm() const { return palm_force_; }    ///< [N] world
  bool bladeIn() const { return in_; }
  double engagedLength() const { return engaged_; }  ///< L [m]
  /// The pad's top centre now [m] world (it slides on the tray).
  Vec3 center() const { return p_.center + Vec3(slip_.x(), slip_.y(), 0.0); }
  const Vec2& slip() const { return slip_; }  ///< [m] from where it started
  double maxSlip() const { return max_slip_; }
  /// The pull the palm took this step [N] (the tray could not) and whether the pad slid.
  bool sliding() const { return sliding_; }
  bool crossing() const { return crossing_; }  ///< the tip is in an earlier incision

  std::size_t incisions() const { return cuts_used_; }
  const Incision& incision(std::size_t i) const { return cuts_[i]; }
  const std::vector<Vec2>& points() const { return points_; }  ///< capacity fixed; size = used
  /// The cut (1-based) that crossed the cell at pad-frame point r; 0 none (or off the pad).
  int cutAt(const Vec2& r) const;
  bool recordFull() const { return full_; }
  const IncisionPadParams& params() const { return p_; }

 private:
  bool onPad(const Vec2& r, double margin = 0.0) const;
  int cell(const Vec2& r) const;
  void record(const Vec2& r);
  void mark(const Vec2& a, const Vec2& b, int id);
  Vec3 bladeForce(const Vec3& r, const Vec3& v, const Vec2& c, double t);

  IncisionPadParams p_;
  Vec3 g_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint8_t> grid_;  // cut id (1-based, saturating at 255) per cell
  std::vector<Incision> cuts_;
  std::vector<Vec2> points_;
  std::size_t cuts_used_ = 0;
  bool full_ = false;

  bool in_ = false;
  double engaged_ = 0.0;
  Vec2 slit_end_ = Vec2::Zero();  // pad frame
  bool crossing_ = false;
  Vec2 slip_ = Vec2::Zero(), slip_velocity_ = Vec2::Zero();
  double max_slip_ = 0.0;
  bool sliding_ = false;
  Vec3 blade_force_ = Vec3::Zero(), palm_force_ = Vec3::Zero();
};

}  // namespace fictel::sim
