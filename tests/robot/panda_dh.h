// Closed-form forward kinematics of the Panda from the manufacturer's modified (Craig) DH table,
// written independently of the MJCF so the tests can check the model against it.
#pragma once

#include <array>
#include <cmath>
#include <random>

#include <fictel/math/types.h>
#include <fictel/robot/panda_limits.h>

namespace fictel::testing {

struct DhRow {
  double a, d, alpha;
};
// Rows 1..7 and the flange (REFERENCE.md §5).
inline constexpr std::array<DhRow, 8> kPandaDh{{{0.0, 0.333, 0.0},
                                                {0.0, 0.0, -M_PI / 2},
                                                {0.0, 0.316, M_PI / 2},
                                                {0.0825, 0.0, M_PI / 2},
                                                {-0.0825, 0.384, -M_PI / 2},
                                                {0.0, 0.0, M_PI / 2},
                                                {0.088, 0.0, M_PI / 2},
                                                {0.0, 0.107, 0.0}}};

/// T_{i−1,i} = Rot_x(α) · Trans_x(a) · Rot_z(θ) · Trans_z(d).
inline Eigen::Isometry3d dhLink(const DhRow& row, double theta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(row.alpha, Vec3::UnitX()));
  t.translate(Vec3(row.a, 0.0, 0.0));
  t.rotate(Eigen::AngleAxisd(theta, Vec3::UnitZ()));
  t.translate(Vec3(0.0, 0.0, row.d));
  return t;
}

/// World pose of DH frame `k` (1..7 = link frames, 8 = flange) for a base at the world origin.
inline Eigen::Isometry3d dhFrame(const JointVec& q, int k) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < k; ++i) t = t * dhLink(kPandaDh[i], i < kArmDof ? q[i] : 0.0);
  return t;
}

/// Uniform random configuration strictly inside the Panda's joint range.
inline JointVec randomConfiguration(std::mt19937& rng, double margin = 0.05) {
  JointVec q;
  for (int i = 0; i < kArmDof; ++i) {
    std::uniform_real_distribution<double> u(robot::panda::kQMin[i] + margin,
                                             robot::panda::kQMax[i] - margin);
    q[i] = u(rng);
  }
  return q;
}

inline JointVec randomVelocity(std::mt19937& rng, double scale = 1.0) {
  JointVec qd;
  for (int i = 0; i < kArmDof; ++i) {
    std::uniform_real_distribution<double> u(-scale * robot::panda::kQdMax[i],
                                             scale * robot::panda::kQdMax[i]);
    qd[i] = u(rng);
  }
  return qd;
}

inline const char* pandaModelPath() {
  return FICTEL_SOURCE_DIR "/models/panda.xml";
}

}  // namespace fictel::testing
