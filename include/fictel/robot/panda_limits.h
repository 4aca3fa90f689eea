// Franka Emika Panda hardware limits, from the manufacturer's datasheet (robot and interface
// specifications). The values are those in ../shared/design/REFERENCE.md §5.
#pragma once

#include <fictel/math/types.h>

namespace fictel::robot::panda {

inline const JointVec kQMin = (JointVec() << -2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175,
                               -2.8973)
                                  .finished();  // [rad]
inline const JointVec kQMax =
    (JointVec() << 2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973).finished();  // [rad]
inline const JointVec kQdMax =
    (JointVec() << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();  // [rad/s]
inline const JointVec kQddMax =
    (JointVec() << 15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0).finished();  // [rad/s²]
inline const JointVec kTauMax =
    (JointVec() << 87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0).finished();  // [Nm]
inline constexpr double kTauRateMax = 1000.0;      // [Nm/s], the one hard condition in torque mode
inline constexpr double kControlPeriod = 1e-3;     // [s], 1 kHz
inline constexpr double kCartesianSpeedMax = 1.7;  // [m/s]
inline constexpr double kCartesianAngularSpeedMax = 2.5;  // [rad/s]

/// A common home pose with the elbow bent and the flange pointing down.
inline const JointVec kHome =
    (JointVec() << 0.0, 0.0, 0.0, -1.5707963267948966, 0.0, 1.5707963267948966, 0.7853981633974483)
        .finished();

}  // namespace fictel::robot::panda
