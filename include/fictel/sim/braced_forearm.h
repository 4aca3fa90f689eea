// A patient's forearm strapped into a brace on the robot's tool (the rehabilitation scenario):
// a MuJoCo body with three slide joints and the forearm's mass (≈ 1.6 kg, REFERENCE §6), no
// collision geometry. Each step:
//
//   brace (straps + soft tissue) on the tool:  F_b = K_b·(p_f − p_t) + D_b·(v_f − v_t)
//   the patient's muscles on the forearm:      F_m = K_p·(p₀ + e(t) − p_f) + D_p·(ė(t) − v_f)
//                                              (|F_m| ≤ max_force: the patient's strength)
//   and the patient carries `support` of the forearm's weight (the rest hangs on the brace).
//
// p_f the brace point on the forearm, p_t the tool site, e(t) the patient's intended exercise
// (exercise_motion.h) from where the forearm started, K_p, D_p the patient's arm endpoint
// impedance (≈ 300 N/m relaxed, Burdet et al. 2001). The forearm's rotation at the elbow and the
// moments the brace transmits are left out: the scenario's figures are the forces (the paper's
// plots show ‖h_e‖ only). apply() never allocates, never throws.
#pragma once

#include <string>

#include <fictel/sim/arm_plant.h>
#include <fictel/sim/environment.h>
#include <fictel/sim/exercise_motion.h>
#include <fictel/sim/sim_error.h>

namespace fictel::sim {

struct BracedForearmParams {
  std::string body = "forearm";      ///< the forearm body (three slide joints x, y, z)
  std::string brace_site = "brace";  ///< on the forearm: where the brace holds it
  std::string tool_site = "ee";      ///< on the arm: the brace's mount
  double support = 0.9;              ///< share of the forearm's weight the patient carries, [0, 1]
  double stiffness = 300.0;          ///< K_p [N/m] > 0
  double damping = 15.0;             ///< D_p [N·s/m] ≥ 0
  double max_force_n = 60.0;         ///< [N] > 0: the patient's strength
  double brace_stiffness = 2000.0;   ///< K_b [N/m] > 0
  double brace_damping = 20.0;       ///< D_b [N·s/m] ≥ 0

  /// Empty when valid, else a message naming "<prefix>.<field>".
  std::string validate(const std::string& prefix) const;
};

class BracedForearm final : public Environment {
 public:
  /// Finds the body, its joints and the sites in the plant's model, puts the forearm's brace
  /// point on the tool (no force at the start) and keeps the intended exercise. Throws
  /// SimError naming what is missing or bad (prefix: the config section).
  BracedForearm(ArmPlant& plant, const BracedForearmParams& params, ExerciseMotion exercise,
                const std::string& prefix);

  void apply(ArmPlant& plant) override;
  Vec3 forceOnArm(int arm) const override { return arm == 0 ? brace_force_ : Vec3::Zero(); }

  double mass() const { return mass_; }
  const Vec3& bracePoint() const { return p_forearm_; }  ///< p_f at the last step [m]
  const Vec3& intended() const { return p_intended_; }   ///< p₀ + e(t) [m]
  const Vec3& muscleForce() const { return muscle_force_; }
  const BracedForearmParams& params() const { return params_; }

 private:
  BracedForearmParams params_;
  ExerciseMotion exercise_;
  int body_ = -1, brace_site_ = -1, tool_site_ = -1;
  double mass_ = 0.0;
  Vec3 p_start_ = Vec3::Zero();
  Vec3 p_forearm_ = Vec3::Zero(), p_intended_ = Vec3::Zero();
  Vec3 brace_force_ = Vec3::Zero(), muscle_force_ = Vec3::Zero();
};

}  // namespace fictel::sim
