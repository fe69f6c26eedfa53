#include "trackgym/sim/flight_controller.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "trackgym/sim/rotor_allocation.h"

namespace trackgym::sim {

namespace {
constexpr double kGravity = 9.81;
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d Vee(const Eigen::Matrix3d& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }
}  // namespace

double RigidBodyState::yaw() const {
  const Eigen::Vector3d forward = orientation * Eigen::Vector3d::UnitX();
  return std::atan2(forward.y(), forward.x());
}

double WrapAngle(double radians) {
  double a = std::fmod(radians + kPi, 2 * kPi);
  if (a <= 0) a += 2 * kPi;
  return a - kPi;
}

Eigen::Matrix4d RotorAllocation(const QuadrotorConfig& c) {
  const double l = c.arm_length / std::sqrt(2.0);
  const double k = c.yaw_torque_coefficient;
  // Columns: rotors 0 FL (+x,+y), 1 RL (−x,+y), 2 RR (−x,−y), 3 FR (+x,−y).
  // τx = Σ y_i f_i, τy = −Σ x_i f_i, τz = Σ s_i k f_i.
  Eigen::Matrix4d a;
  a << 1, 1, 1, 1,
       l, l, -l, -l,
       -l, l, l, -l,
       k, -k, k, -k;
  return a;
}

FlightController::FlightController(const QuadrotorConfig& vehicle, const ControllerConfig& gains)
    : vehicle_(vehicle),
      gains_(gains),
      allocation_inverse_(RotorAllocation(vehicle).inverse()),
      inertia_(vehicle.inertia_xx, vehicle.inertia_yy, vehicle.inertia_zz) {}

void FlightController::Reset(double yaw) { yaw_setpoint_ = yaw; }

Eigen::Vector4d FlightController::Update(const RigidBodyState& state,
                                         const VelocitySetpoint& setpoint, double dt) {
  // Velocity loop → desired acceleration (horizontal part saturated).
  const Eigen::Vector3d error = setpoint.velocity - state.velocity;
  Eigen::Vector3d accel(gains_.velocity_gain_xy * error.x(), gains_.velocity_gain_xy * error.y(),
                        gains_.velocity_gain_z * error.z());
  const double horizontal = accel.head<2>().norm();
  if (horizontal > gains_.max_accel_xy) accel.head<2>() *= gains_.max_accel_xy / horizontal;
  // Drag is known to the controller as a feed-forward, like a hover-thrust estimate.
  accel += vehicle_.linear_drag / vehicle_.mass * setpoint.velocity;
  accel.z() += kGravity;
  accel.z() = std::max(accel.z(), 0.2 * kGravity);

  // Thrust direction with the tilt limit.
  Eigen::Vector3d b3 = accel.normalized();
  const double max_tilt = gains_.max_tilt_deg * kPi / 180.0;
  if (std::acos(std::clamp(b3.z(), -1.0, 1.0)) > max_tilt) {
    const Eigen::Vector2d dir = b3.head<2>().normalized();
    b3 = Eigen::Vector3d(std::sin(max_tilt) * dir.x(), std::sin(max_tilt) * dir.y(), std::cos(max_tilt));
  }

  // Integrated yaw set-point, never more than ~0.5 rad ahead of the vehicle.
  yaw_setpoint_ = WrapAngle(yaw_setpoint_ + setpoint.yaw_rate * dt);
  const double yaw_lead = WrapAngle(yaw_setpoint_ - state.yaw());
  if (std::abs(yaw_lead) > 0.5) yaw_setpoint_ = WrapAngle(state.yaw() + std::copysign(0.5, yaw_lead));

  const Eigen::Vector3d heading(std::cos(yaw_setpoint_), std::sin(yaw_setpoint_), 0);
  const Eigen::Vector3d b2 = b3.cross(heading).normalized();
  Eigen::Matrix3d desired;
  desired.col(0) = b2.cross(b3);
  desired.col(1) = b2;
  desired.col(2) = b3;

  // Attitude loop (SO(3) error) → body-rate set-point, with yaw-rate feed-forward.
  const Eigen::Matrix3d r = state.orientation.toRotationMatrix();
  const Eigen::Vector3d attitude_error = 0.5 * Vee(desired.transpose() * r - r.transpose() * desired);
  Eigen::Vector3d rate_setpoint(-gains_.attitude_gain * attitude_error.x(),
                                -gains_.attitude_gain * attitude_error.y(),
                                -gains_.yaw_gain * attitude_error.z());
  rate_setpoint += r.transpose() * Eigen::Vector3d(0, 0, setpoint.yaw_rate);

  // Rate loop → torques.
  const Eigen::Vector3d rate_error = rate_setpoint - state.angular_velocity;
  const Eigen::Vector3d angular_accel(gains_.rate_gain_xy * rate_error.x(),
                                      gains_.rate_gain_xy * rate_error.y(),
                                      gains_.rate_gain_z * rate_error.z());
  const Eigen::Vector3d omega = state.angular_velocity;
  const Eigen::Vector3d torque =
      inertia_.cwiseProduct(angular_accel) + omega.cross(inertia_.cwiseProduct(omega));

  // Collective thrust: the desired acceleration projected on the current body z.
  const double thrust = vehicle_.mass * accel.dot(r.col(2));

  // Mixing with saturation: first without yaw, then as much yaw as fits.
  const double f_max = vehicle_.max_rotor_thrust;
  const Eigen::Vector4d without_yaw = allocation_inverse_ * Eigen::Vector4d(thrust, torque.x(), torque.y(), 0);
  const Eigen::Vector4d yaw_part = allocation_inverse_ * Eigen::Vector4d(0, 0, 0, torque.z());
  double yaw_scale = 1.0;
  for (int i = 0; i < 4; ++i) {
    const double f = without_yaw[i] + yaw_part[i];
    if (f > f_max && yaw_part[i] > 0) {
      yaw_scale = std::min(yaw_scale, std::max(0.0, (f_max - without_yaw[i]) / yaw_part[i]));
    } else if (f < 0 && yaw_part[i] < 0) {
      yaw_scale = std::min(yaw_scale, std::max(0.0, -without_yaw[i] / yaw_part[i]));
    }
  }
  Eigen::Vector4d rotors = without_yaw + yaw_scale * yaw_part;
  return rotors.cwiseMax(0.0).cwiseMin(f_max);
}

}  // namespace trackgym::sim
