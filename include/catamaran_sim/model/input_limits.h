/// \file input_limits.h
/// \brief The largest magnitude of each component of an input accepted by `simulate` (the
/// scenario's initial state and external wrench) and by the nodes (their input topics): a finite
/// value beyond it is refused as out of range. No boat of this size meets such values, and
/// they would overflow the models into non-finite output.
#pragma once

namespace catamaran_sim {
namespace model {

constexpr double kMaxPosition = 1e7;               ///< position in the world [m]
constexpr double kMaxSpeed = 1e3;                  ///< linear velocity [m/s]
constexpr double kMaxRate = 1e3;                   ///< angular velocity [rad/s]
constexpr double kMaxAttitude = 6.283185307179586; ///< an angle of the attitude, 2 pi [rad]
constexpr double kMaxAcceleration = 1e4;           ///< linear acceleration [m/s^2]
constexpr double kMaxAngularAcceleration = 1e5;    ///< angular acceleration [rad/s^2]
constexpr double kMaxWindSpeed = 200.0;            ///< air velocity (true or apparent) [m/s]
constexpr double kMaxCurrentSpeed = 50.0;          ///< water velocity [m/s]
constexpr double kMaxForce = 1e7;                  ///< force of a wrench [N]
constexpr double kMaxTorque = 1e7;                 ///< moment of a wrench [N m]
constexpr double kUnitQuaternionTolerance = 1e-3;  ///< accepted | |q| - 1 | of an orientation

}  // namespace model
}  // namespace catamaran_sim
