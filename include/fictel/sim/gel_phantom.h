// A layered gelatin phantom under an ultrasound probe (the ultrasound scenario): a block of gel
// layers on a table, stiffer inclusions inside, and the probe's flat face at the tool site.
//
// The probe's indentation δ (the face below the block's top, inside its footprint) is shared by
// the layers in series; each is a gel column of thickness h_i and modulus E_i (E ≈ 3G, the
// gelatin figures of REFERENCE §6) under the probe's footprint spread by the gel,
//   k_i = E_i·A/h_i,   A = (L + s)(W + s),   F = k_i·δ_i / (1 − δ_i/h_i)
// (a column stiffens as it is squeezed toward no thickness), so F solves Σ δ_i(F) = δ. A
// Kelvin–Voigt viscosity η_i acts on the indentation rate, in series like the springs; the gel
// never pulls (F ≥ 0). An inclusion of modulus E_j raises the modulus of the layer it sits in by
// the share of the column it fills under the probe: E_i + (E_j − E_i)·min(1, 2r_j/h_i)·
// exp(−ρ²/(r_j + s/2)²), ρ its lateral distance from the probe's centre. Across the face the
// ultrasound gel's friction μ·F·tanh(|v_t|/v_s) opposes sliding. The probe's weight acts at its
// centre of mass above the face; the force on the tool (contact only) is what forceOnArm()
// reports. The probe's tilt is not modelled (its face is taken level). apply() never allocates.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {

struct PhantomLayer {
  double thickness_m = 0.02;    ///< h_i [m] > 0
  double youngs_pa = 6e3;       ///< E_i [Pa] > 0
  double viscosity_pa_s = 1.0;  ///< η_i [Pa·s] ≥ 0
};

struct PhantomInclusion {
  Vec3 center_W = Vec3::Zero();  ///< [m] world
  double radius_m = 0.008;       ///< r_j [m] > 0
  double youngs_pa = 2e5;        ///< E_j [Pa] > 0
};

struct GelPhantomParams {
  static constexpr std::size_t kMaxLayers = 4;
  static constexpr std::size_t kMaxInclusions = 8;
  std::string tool_site = "ee";              ///< the probe's face centre
  Vec3 top_center_W = Vec3::Zero();          ///< centre of the block's top face [m]
  double half_x_m = 0.1, half_y_m = 0.12;    ///< the footprint [m]
  std::vector<PhantomLayer> layers;          ///< top to bottom, 1…kMaxLayers
  std::vector<PhantomInclusion> inclusions;  ///< ≤ kMaxInclusions
  double probe_length_m = 0.04;      ///< L: along world x (the array: the image's lateral axis)
  double probe_width_m = 0.01;       ///< W: along world y (the scan direction)
  double probe_mass_kg = 0.25;       ///< probe and its vice
  double probe_com_height_m = 0.05;  ///< its centre of mass above the face [m]
  double spread_m = 0.02;            ///< s: how far the gel spreads the footprint's load [m] ≥ 0
  double friction = 0.1;             ///< μ (ultrasound gel) ≥ 0
  double slip_speed_m_s = 0.005;     ///< v_s > 0: the friction's regularisation

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix) const;
};

/// The phantom's state under the probe, for the B-mode image and the figures.
struct PhantomContact {
  bool in_contact = false;
  double indentation_m = 0.0;  ///< δ
  double normal_force_n = 0.0;
  std::array<double, GelPhantomParams::kMaxLayers> layer_compression_m{};  ///< δ_i
  Vec3 probe_W = Vec3::Zero();                                             ///< the face centre [m]
};

class GelPhantom final : public Environment {
 public:
  /// Throws SimError naming the bad field (prefix: the config section).
  GelPhantom(ArmPlant& plant, GelPhantomParams params, const std::string& prefix);

  void apply(ArmPlant& plant) override;
  Vec3 forceOnArm(int arm) const override { return arm == 0 ? force_ : Vec3::Zero(); }

  /// The normal force at indentation δ with the probe's centre at (x, y) (no rate) [N].
  double normalForce(double indentation_m, double x, double y) const;
  const PhantomContact& contact() const { return contact_; }
  const GelPhantomParams& params() const { return params_; }
  /// Layer i's modulus under a probe centred at (x, y), the inclusions counted [Pa].
  double layerModulus(std::size_t i, double x, double y) const;
  double totalThickness() const { return thickness_; }

 private:
  using LayerArray = std::array<double, GelPhantomParams::kMaxLayers>;
  // The layers' column stiffnesses k_i under a probe centred at (x, y).
  LayerArray columnStiffness(double x, double y) const;
  // Compression of every layer under force F; returns Σ δ_i and its derivative in F.
  double compression(double force, const LayerArray& k, double* slope, LayerArray* parts) const;
  // The normal force at indentation δ for stiffnesses k, and each layer's share of δ (parts).
  double solve(double indentation, const LayerArray& k, LayerArray* parts) const;

  GelPhantomParams params_;
  int tool_site_ = -1;
  double area_ = 0.0, thickness_ = 0.0;
  Vec3 force_ = Vec3::Zero();
  PhantomContact contact_;
};

}  // namespace fictel::sim
