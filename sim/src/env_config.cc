#include "trackgym/sim/env_config.h"

#include <cmath>
#include <string>

#include "trackgym/common/config_error.h"

namespace trackgym::sim {

namespace {

std::string Str(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void Positive(double v, const char* key) {
  ConfigCheck(std::isfinite(v) && v > 0, key, Str(v), "must be a positive number");
}

void OneOf(const std::string& v, const char* key, std::initializer_list<const char*> options) {
  std::string list;
  for (const char* o : options) {
    if (v == o) return;
    list += (list.empty() ? "" : ", ") + std::string(o);
  }
  throw ConfigError(key, v, "must be one of " + list);
}

}  // namespace

void PhysicsConfig::Validate() const {
  ConfigCheck(dt > 0 && dt <= 0.01, "dt", Str(dt), "must be in (0, 0.01] s (physics at >= 100 Hz)");
}

void QuadrotorConfig::Validate() const {
  Positive(mass, "mass");
  Positive(arm_length, "arm_length");
  Positive(inertia_xx, "inertia_xx");
  Positive(inertia_yy, "inertia_yy");
  Positive(inertia_zz, "inertia_zz");
  ConfigCheck(4 * max_rotor_thrust > mass * 9.81 * 1.2, "max_rotor_thrust", Str(max_rotor_thrust),
              "four rotors must lift at least 1.2 times the weight");
  Positive(motor_time_constant, "motor_time_constant");
  Positive(yaw_torque_coefficient, "yaw_torque_coefficient");
  ConfigCheck(linear_drag >= 0, "linear_drag", Str(linear_drag), "must be >= 0");
  ConfigCheck(angular_drag >= 0, "angular_drag", Str(angular_drag), "must be >= 0");
  Positive(collision_radius, "collision_radius");
}

void ControllerConfig::Validate() const {
  Positive(velocity_gain_xy, "velocity_gain_xy");
  Positive(velocity_gain_z, "velocity_gain_z");
  Positive(max_accel_xy, "max_accel_xy");
  ConfigCheck(max_tilt_deg > 0 && max_tilt_deg < 80, "max_tilt_deg", Str(max_tilt_deg),
              "must be in (0, 80)");
  Positive(attitude_gain, "attitude_gain");
  Positive(yaw_gain, "yaw_gain");
  Positive(rate_gain_xy, "rate_gain_xy");
  Positive(rate_gain_z, "rate_gain_z");
}

void ActionConfig::Validate() const {
  Positive(control_period_s, "control_period_s");
  Positive(forward_speed, "forward_speed");
  Positive(backward_speed, "backward_speed");
  Positive(vertical_speed, "vertical_speed");
  Positive(yaw_rate_deg, "yaw_rate_deg");
}

void CameraConfig::Validate() const {
  ConfigCheck(width >= 8 && width <= 4096, "width", std::to_string(width), "must be in [8, 4096]");
  ConfigCheck(height >= 8 && height <= 4096, "height", std::to_string(height),
              "must be in [8, 4096]");
  ConfigCheck(horizontal_fov_deg > 10 && horizontal_fov_deg < 170, "horizontal_fov_deg",
              Str(horizontal_fov_deg), "must be in (10, 170)");
  Positive(near_clip, "near_clip");
  ConfigCheck(max_depth > near_clip, "max_depth", Str(max_depth), "must exceed near_clip");
  ConfigCheck(supersampling >= 1 && supersampling <= 8, "supersampling", std::to_string(supersampling),
              "must be in [1, 8]");
  OneOf(mount, "mount", {"body", "gimbal"});
}

void SceneConfig::Validate() const {
  OneOf(kind, "kind", {"basic", "complex"});
  OneOf(variant, "variant", {"outdoor", "indoor"});
  ConfigCheck(num_obstacles >= 0 && num_obstacles <= 1000, "num_obstacles",
              std::to_string(num_obstacles), "must be in [0, 1000]");
  ConfigCheck(region_half_size >= 15, "region_half_size", Str(region_half_size), "must be >= 15 m");
  ConfigCheck(room_height >= 4, "room_height", Str(room_height), "must be >= 4 m");
}

void TargetConfig::Validate() const {
  OneOf(behavior, "behavior", {"hover", "patrol", "random_waypoints"});
  ConfigCheck(speed >= 0 && speed <= 20, "speed", Str(speed), "must be in [0, 20] m/s");
  Positive(patrol_half_length, "patrol_half_length");
  ConfigCheck(size >= 0.1 && size <= 5, "size", Str(size), "must be in [0.1, 5] m");
}

void CurriculumConfig::Validate() const {
  ConfigCheck(max_level >= 0, "max_level", std::to_string(max_level), "must be >= 0");
  ConfigCheck(level >= 0 && level <= max_level, "level", std::to_string(level),
              "must be in [0, max_level]");
  Positive(min_distance, "min_distance");
  ConfigCheck(max_distance >= min_distance, "max_distance", Str(max_distance),
              "must be >= min_distance");
  ConfigCheck(distance_step >= 0, "distance_step", Str(distance_step), "must be >= 0");
  ConfigCheck(min_distance_step >= 0 && min_distance_step <= distance_step, "min_distance_step",
              Str(min_distance_step), "must be in [0, distance_step]");
  ConfigCheck(bearing_deg >= 0 && bearing_deg <= 180, "bearing_deg", Str(bearing_deg),
              "must be in [0, 180]");
  ConfigCheck(bearing_step_deg >= 0, "bearing_step_deg", Str(bearing_step_deg), "must be >= 0");
  ConfigCheck(altitude_offset >= 0, "altitude_offset", Str(altitude_offset), "must be >= 0");
  ConfigCheck(altitude_step >= 0, "altitude_step", Str(altitude_step), "must be >= 0");
  ConfigCheck(speed_step >= 0, "speed_step", Str(speed_step), "must be >= 0");
  ConfigCheck(obstacles_step >= 0 && obstacles_step <= 1000, "obstacles_step", std::to_string(obstacles_step),
              "must be in [0, 1000]");
}

void RewardConfig::Validate() const {
  OneOf(kind, "kind", {"cascade", "cascade_reference", "no_cascade"});
  ConfigCheck(phi > 0 && phi <= 2, "phi", Str(phi), "must be in (0, 2]");
  ConfigCheck(stage3_distance > 0 && stage3_distance <= stage2_distance, "stage3_distance",
              Str(stage3_distance), "must be in (0, stage2_distance]");
  Positive(intercept_distance, "intercept_distance");
  ConfigCheck(return_cutoff < 0, "return_cutoff", Str(return_cutoff), "must be negative");
  ConfigCheck(shaping_scale > 0 && shaping_scale <= 1, "shaping_scale", Str(shaping_scale),
              "must be in (0, 1]");
  ConfigCheck(progress_reward >= 0 && progress_reward <= 100, "progress_reward", Str(progress_reward),
              "must be in [0, 100]");
  ConfigCheck(altitude_progress_reward >= 0 && altitude_progress_reward <= 100, "altitude_progress_reward",
              Str(altitude_progress_reward), "must be in [0, 100]");
  // At 1 per step a crash (−100) already beats flying on for 100 steps at γ = 0.99.
  ConfigCheck(step_cost >= 0 && step_cost < 1, "step_cost", Str(step_cost), "must be in [0, 1)");
}

void GeofenceConfig::Validate() const {
  ConfigCheck(xy_limit >= 20, "xy_limit", Str(xy_limit), "must be >= 20 m");
  ConfigCheck(max_altitude >= 5, "max_altitude", Str(max_altitude), "must be >= 5 m");
}

void EnvConfig::Validate() const {
  ValidateSection("physics", physics);
  ValidateSection("quadrotor", quadrotor);
  ValidateSection("controller", controller);
  ValidateSection("actions", actions);
  ValidateSection("camera", camera);
  ValidateSection("scene", scene);
  ValidateSection("target", target);
  ValidateSection("curriculum", curriculum);
  ValidateSection("reward", reward);
  ValidateSection("geofence", geofence);
  ConfigCheck(actions.control_period_s >= physics.dt, "actions.control_period_s",
              Str(actions.control_period_s), "must be at least one physics step");
  ConfigCheck(max_steps > 0, "max_steps", std::to_string(max_steps), "must be > 0");
  ConfigCheck(start_altitude > quadrotor.collision_radius && start_altitude < geofence.max_altitude,
              "start_altitude", Str(start_altitude), "must be above ground and below the geofence");
}

}  // namespace trackgym::sim
