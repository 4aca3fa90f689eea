#include <cmath>

#include <fictel/sim/joint_friction.h>

namespace fictel::sim {

JointVec SigmoidFriction::torque(const JointVec& qd) const {
  JointVec tau;
  for (int i = 0; i < kArmDof; ++i) {
    tau[i] = phi1[i] / (1.0 + std::exp(-phi2[i] * (qd[i] + phi3[i]))) -
             phi1[i] / (1.0 + std::exp(-phi2[i] * phi3[i]));
  }
  return tau;
}

std::string SigmoidFriction::validate() const {
  const auto check = [](const JointVec& v, const char* name) -> std::string {
    for (int i = 0; i < kArmDof; ++i) {
      if (!std::isfinite(v[i]) || v[i] < 0.0) {
        return std::string(name) + "[" + std::to_string(i) + "] must be finite and >= 0";
      }
    }
    return {};
  };
  if (auto e = check(phi1, "phi1"); !e.empty()) return e;
  if (auto e = check(phi2, "phi2"); !e.empty()) return e;
  if (!phi3.allFinite()) return "phi3 must be finite";
  return {};
}

SigmoidFriction SigmoidFriction::pandaGaz() {
  SigmoidFriction f;
  f.phi1 << 0.546, 0.872, 0.641, 1.279, 0.839, 0.303, 0.565;
  f.phi2 << 5.12, 9.07, 10.14, 5.59, 8.35, 17.13, 10.34;
  f.phi3 << 0.0395, 0.0259, -0.0461, 0.0362, 0.0262, -0.0210, 0.0036;
  return f;
}

}  // namespace fictel::sim
