// Shared set-up of the motion-adaptation tests: the MuJoCo Panda, random states and targets, the
// static torque computed independently of the MA, and a model wrapper that can be corrupted.
#pragma once

#include <random>

#include <fictel/replica/load_compensation.h>
#include <fictel/replica/motion_adaptation.h>
#include <fictel/robot/mujoco_arm_model.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::replica::test {

inline const char* pandaPath() {
  return FICTEL_SOURCE_DIR "/models/panda.xml";
}

/// Uniform configuration inside [q_min + inset, q_max − inset].
inline JointVec randomQ(std::mt19937& rng, const robot::JointLimits& lim, double inset) {
  JointVec q;
  for (int i = 0; i < kArmDof; ++i) {
    std::uniform_real_distribution<double> u(lim.q_min[i] + inset, lim.q_max[i] - inset);
    q[i] = u(rng);
  }
  return q;
}

inline Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}

/// A pose offset from `x` by up to `dp` [m] and `dr` [rad] in random directions.
inline math::Pose randomNearbyPose(std::mt19937& rng, const math::Pose& x, double dp, double dr) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  math::Pose t;
  t.p = x.p + dp * u(rng) * randomUnit(rng);
  t.q = (math::quatExp(dr * u(rng) * randomUnit(rng)) * x.q).normalized();
  return t;
}

inline LoadParams payloadOf(double mass, const Vec3& com = Vec3(0.0, 0.0, 0.05)) {
  LoadParams p;
  p.payload_mass = mass;
  p.payload_com_flange = com;
  return p;
}

/// g(q) + the payload's holding torque, evaluated on `model` (updated here) with
/// loadCompensationTorque: independent of the MA's own static-torque code.
inline JointVec exactStaticTorque(robot::MujocoArmModel& model, const JointVec& q,
                                  const LoadParams* payload) {
  model.update(q, JointVec::Zero());
  JointVec tau = model.gravity();
  if (payload != nullptr && payload->payload_mass > 0.0) {
    const int flange = model.siteId("flange");
    Jacobian jf;
    model.siteJacobian(flange, jf);
    LoadParams only_payload = *payload;
    only_payload.include_arm = false;
    tau += loadCompensationTorque(only_payload, model, flange, jf);
  }
  return tau;
}

/// Forwards to a MujocoArmModel; `corrupt = true` makes gravity() NaN (a broken model state).
class CorruptibleModel final : public robot::ArmModel {
 public:
  explicit CorruptibleModel(const char* path) : inner_(path) {}
  void update(const JointVec& q, const JointVec& qd) override { inner_.update(q, qd); }
  int siteId(std::string_view name) const override { return inner_.siteId(name); }
  math::Pose sitePose(int site) const override { return inner_.sitePose(site); }
  void siteJacobian(int site, Jacobian& jac) const override { inner_.siteJacobian(site, jac); }
  const JointMat& massMatrix() const override { return inner_.massMatrix(); }
  const JointVec& bias() const override { return inner_.bias(); }
  const JointVec& gravity() const override { return corrupt ? nan_ : inner_.gravity(); }
  void gravityJacobian(JointMat& dg) const override { inner_.gravityJacobian(dg); }
  const robot::JointLimits& limits() const override { return inner_.limits(); }
  bool corrupt = false;

 private:
  robot::MujocoArmModel inner_;
  JointVec nan_ = JointVec::Constant(std::numeric_limits<double>::quiet_NaN());
};

}  // namespace fictel::replica::test
