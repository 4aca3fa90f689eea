// Fixed-size Eigen types used across fictel. Fixed sizes keep the 1 kHz loop allocation-free.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fictel {

inline constexpr int kArmDof = 7;

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;  // twist [v; ω] or wrench [f; τ]: linear part first
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Quat = Eigen::Quaterniond;
using JointVec = Eigen::Matrix<double, kArmDof, 1>;
using JointMat = Eigen::Matrix<double, kArmDof, kArmDof>;
using Jacobian = Eigen::Matrix<double, 6, kArmDof>;  // rows: linear [m/s], angular [rad/s], world

}  // namespace fictel
