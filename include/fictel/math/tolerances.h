// The tolerances every module shares, named once with where they come from and what margin they
// leave, so that "unit quaternion" means the same thing in the codec, the gate, the configs and
// the controllers.
#pragma once

namespace fictel::math {

/// A quaternion a module is handed as a rotation: |‖q‖ − 1| ≤ this. A quaternion normalised in
/// single precision (a wire format, a device SDK, a hand-typed config with 8 digits) lands within
/// ≈ 1e-7 of 1; 1e-6 accepts it with a 10× margin, yet is tight enough that the rotation it
/// encodes is off by < 1e-6 rad and no controller needs to renormalise.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

/// A quaternion measured by a device driver, which fictel normalises itself: |‖q‖ − 1| < this.
/// Looser than kUnitQuaternionTolerance because the value is renormalised before use; a norm this
/// far from 1 is a corrupt reading, not rounding.
inline constexpr double kDeviceQuaternionTolerance = 1e-3;

/// Below this norm a quaternion holds no direction to normalise (zero, or a corrupted sample):
/// it is refused, never normalised into an arbitrary rotation. Far above the double-precision
/// floor (1e-150 would still normalise), far below any quaternion a sensor or a filter produces.
inline constexpr double kDegenerateQuaternionNorm = 1e-6;

/// A rotation matrix given in a configuration: ‖R Rᵀ − I‖_F ≤ this and det R > 0. Matrices built
/// from a unit quaternion in double are orthonormal to ≈ 1e-15.
inline constexpr double kRotationMatrixTolerance = 1e-9;

}  // namespace fictel::math
