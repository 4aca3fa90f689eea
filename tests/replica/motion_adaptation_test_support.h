// Shared set-up of the motion-adaptation tests: the MuJoCo Panda, random states and targets, the
// static torque computed independently of the MA, and a model wrapper that can be corrupted.
#pragma once

#include <limits>
#include <memory>
#include <random>
#include <string_view>
#include <utility>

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

/// g(q) + the payload's holding torque, evaluated on `model` (computed here into `data`) with
/// loadCompensationTorque: independent of the MA's own static-torque code.
inline JointVec exactStaticTorque(const robot::MujocoArmModel& model, robot::ArmData& data,
                                  const JointVec& q, const LoadParams* payload) {
  model.compute(q, JointVec::Zero(), data);
  JointVec tau = data.gravity();
  if (payload != nullptr && payload->payload_mass > 0.0) {
    const int flange = model.siteId("flange");
    Jacobian jf;
    data.siteJacobian(flange, jf);
    LoadParams only_payload = *payload;
    only_payload.include_arm = false;
    tau += loadCompensationTorque(only_payload, data, flange, jf);
  }
  return tau;
}

/// Forwards to a MujocoArmModel; while `corrupt` is set, every ArmData it made reports a NaN
/// ∂g/∂q (a broken model: the MA's static-torque constraint becomes non-finite), from the next
/// query on, as a fault would appear between two cycles.
class CorruptibleModel final : public robot::ArmModel {
 public:
  explicit CorruptibleModel(const char* path) : inner_(path) {}
  robot::ArmData makeData() const override {
    robot::ArmData data(this, std::make_unique<Workspace>(inner_.makeData(), corrupt));
    compute(JointVec::Zero(), JointVec::Zero(), data);
    return data;
  }
  void compute(const JointVec& q, const JointVec& qd,
               robot::ArmData& data) const noexcept override {
    robot::ArmData& inner = static_cast<Workspace&>(data.workspace()).inner;
    inner_.compute(q, qd, inner);
    data.terms() = inner.terms();
  }
  int siteId(std::string_view name) const override { return inner_.siteId(name); }
  const robot::JointLimits& limits() const override { return inner_.limits(); }
  bool corrupt = false;

 private:
  struct Workspace final : robot::ArmWorkspace {
    Workspace(robot::ArmData data, const bool& corrupt_flag)
        : inner(std::move(data)), corrupt(corrupt_flag) {}
    math::Pose sitePose(int site) const noexcept override { return inner.sitePose(site); }
    void siteJacobian(int site, Jacobian& jac) const noexcept override {
      inner.siteJacobian(site, jac);
    }
    void gravityJacobian(JointMat& dg) const noexcept override {
      inner.gravityJacobian(dg);
      if (corrupt) dg.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
    robot::ArmData inner;
    const bool& corrupt;
  };
  robot::MujocoArmModel inner_;
};

}  // namespace fictel::replica::test
