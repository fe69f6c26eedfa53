#include "trackgym/sim/uniform.h"
#include "trackgym/sim/drone_env.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace trackgym::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCameraForwardOffset = 0.15;  // m ahead of the body centre


}  // namespace

const char* ActionName(int action) {
  static const char* names[kNumActions] = {"up", "down", "yaw_right", "yaw_left", "forward", "backward"};
  return action >= 0 && action < kNumActions ? names[action] : "invalid";
}

int VectorObservationSize(const EnvConfig& config) { return kFlightReadings + (config.observation.range_rate ? 1 : 0); }

int NumObstaclesAtLevel(const EnvConfig& config, int level) {
  const int levels_below_top = config.curriculum.max_level - std::clamp(level, 0, config.curriculum.max_level);
  return std::max(0, config.scene.num_obstacles - config.curriculum.obstacles_step * levels_below_top);
}

DroneEnv::DroneEnv(const EnvConfig& config)
    : config_(config),
      level_(config.curriculum.level),
      world_(config.physics, config.quadrotor, config.target.size),
      camera_(config.camera, config.target.size),
      controller_(config.quadrotor, config.controller),
      target_(config.target),
      reward_(MakeRewardFunction(config.reward)) {
  config_.Validate();
  substeps_ = std::max(1, static_cast<int>(std::lround(config.actions.control_period_s / config.physics.dt)));
}

void DroneEnv::set_curriculum_level(int level) {
  level_ = std::clamp(level, 0, config_.curriculum.max_level);
}

Observation DroneEnv::Reset(uint64_t seed) { return ResetImpl(seed, nullptr); }

Observation DroneEnv::Reset(uint64_t seed, const Scene& scene) { return ResetImpl(seed, &scene); }

Observation DroneEnv::ResetImpl(uint64_t seed, const Scene* scene) {
  rng_.seed(seed);
  const auto& c = config_.curriculum;
  const double yaw = Uniform(rng_, -kPi, kPi);
  const Eigen::Vector3d start(0, 0, config_.start_altitude);

  // Target spawn widens with the curriculum level.
  double max_distance = c.max_distance + c.distance_step * level_;
  const bool indoor = config_.scene.kind == "complex" && config_.scene.variant == "indoor";
  if (indoor) max_distance = std::min(max_distance, config_.scene.region_half_size - 3.0);
  const double min_distance = c.min_distance + c.min_distance_step * level_;
  const double distance = Uniform(rng_, std::min(min_distance, max_distance), max_distance);
  const double bearing_limit = std::min(180.0, c.bearing_deg + c.bearing_step_deg * level_) * kPi / 180;
  const double bearing = yaw + Uniform(rng_, -bearing_limit, bearing_limit);
  const double altitude_spread = c.altitude_offset + c.altitude_step * level_;
  const double ceiling = indoor ? config_.scene.room_height - 2.0 : config_.geofence.max_altitude - 5.0;
  const double altitude =
      std::clamp(start.z() + Uniform(rng_, -altitude_spread, altitude_spread), 1.5, ceiling);
  const Eigen::Vector3d target_start(distance * std::cos(bearing), distance * std::sin(bearing), altitude);
  target_.Reset(target_start, target_hovers_ ? 0.0 : config_.target.speed + c.speed_step * level_, rng_);

  KeepClear keep;
  keep.points = target_.waypoints();
  keep.points.push_back(start);
  SceneConfig scene_at_level = config_.scene;
  scene_at_level.num_obstacles = NumObstaclesAtLevel(config_, level_);
  scene_ = scene ? *scene : GenerateScene(scene_at_level, keep, rng_);

  world_.SetScene(scene_);
  world_.ResetAgent(start, yaw);
  world_.SetTargetPose(target_.position(), target_.yaw());
  camera_.SetScene(scene_);
  controller_.Reset(yaw);
  step_ = 0;
  return_ = 0;
  done_ = false;
  const StepInfo start_info = Measure();
  distance_ = start_info.distance;
  range_rate_ = 0;
  altitude_gap_ = std::abs(start_info.altitude_gap);
  return Observe();
}

VelocitySetpoint DroneEnv::SetpointFor(int action) const {
  const auto& a = config_.actions;
  const double yaw = world_.agent_state().yaw();
  const Eigen::Vector3d forward(std::cos(yaw), std::sin(yaw), 0);
  VelocitySetpoint sp;
  switch (static_cast<Action>(action)) {
    case Action::kUp: sp.velocity = Eigen::Vector3d(0, 0, a.vertical_speed); break;
    case Action::kDown: sp.velocity = Eigen::Vector3d(0, 0, -a.vertical_speed); break;
    case Action::kYawRight: sp.yaw_rate = -a.yaw_rate_deg * kPi / 180; break;
    case Action::kYawLeft: sp.yaw_rate = a.yaw_rate_deg * kPi / 180; break;
    case Action::kForward: sp.velocity = forward * a.forward_speed; break;
    case Action::kBackward: sp.velocity = -forward * a.backward_speed; break;
  }
  return sp;
}

StepInfo DroneEnv::Measure() const {
  const RigidBodyState s = world_.agent_state();
  const Eigen::Vector3d to_target = target_.position() - s.position;
  StepInfo info;
  info.distance = to_target.norm();
  info.heading_deg = WrapAngle(std::atan2(to_target.y(), to_target.x()) - s.yaw()) * 180 / kPi;
  info.altitude_gap = to_target.z();
  return info;
}

bool DroneEnv::OutsideGeofence(const Eigen::Vector3d& p) const {
  const double l = config_.geofence.xy_limit;
  return std::abs(p.x()) > l || std::abs(p.y()) > l || p.z() > config_.geofence.max_altitude;
}

StepResult DroneEnv::Step(int action) {
  if (done_) throw std::logic_error("DroneEnv::Step after the episode ended: call Reset()");
  if (action < 0 || action >= kNumActions) {
    throw std::invalid_argument("DroneEnv::Step: action " + std::to_string(action) + " not in [0, 6)");
  }
  const VelocitySetpoint setpoint = SetpointFor(action);
  const double dt = config_.physics.dt;
  Contact contact = Contact::kNone;
  for (int i = 0; i < substeps_ && contact == Contact::kNone; ++i) {
    world_.Step(controller_.Update(world_.agent_state(), setpoint, dt));
    target_.Advance(dt);
    world_.SetTargetPose(target_.position(), target_.yaw());
    contact = world_.AgentContact();
  }
  ++step_;

  StepResult result;
  result.info = Measure();
  const auto& r = config_.reward;
  // Terminations are decided on the state after the action.
  if (contact == Contact::kTarget || result.info.distance < r.intercept_distance) {
    result.info.termination = Termination::kIntercepted;
    result.reward = r.success_reward;
    result.terminated = true;
  } else if (contact != Contact::kNone) {
    result.info.termination = Termination::kCollision;
    result.reward = r.failure_reward;
    result.terminated = true;
  } else if (OutsideGeofence(world_.agent_state().position)) {
    result.info.termination = Termination::kGeofence;
    result.reward = r.failure_reward;
    result.terminated = true;
  } else {
    result.info.reward_terms = reward_->Compute(
        {result.info.distance, result.info.heading_deg, result.info.altitude_gap});
    result.reward = r.shaping_scale * result.info.reward_terms.total();
    if (r.clip_shaping_at_zero) result.reward = std::min(result.reward, 0.0);
  }
  result.reward += r.progress_reward * (distance_ - result.info.distance);
  result.reward += r.altitude_progress_reward * (altitude_gap_ - std::abs(result.info.altitude_gap));
  result.reward -= r.step_cost;
  range_rate_ = result.info.distance - distance_;
  distance_ = result.info.distance;
  altitude_gap_ = std::abs(result.info.altitude_gap);
  return_ += result.reward;
  if (!result.terminated) {
    if (return_ <= r.return_cutoff) {
      result.info.termination = Termination::kReturnCutoff;
      result.truncated = true;
    } else if (step_ >= config_.max_steps) {
      result.info.termination = Termination::kTimeLimit;
      result.truncated = true;
    }
  }
  result.info.step = step_;
  result.info.episode_return = return_;
  done_ = result.terminated || result.truncated;
  result.observation = Observe();
  return result;
}

Observation DroneEnv::Observe() {
  const RigidBodyState s = world_.agent_state();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = config_.camera.mount == "gimbal"
                      ? Eigen::AngleAxisd(s.yaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix()
                      : s.orientation.toRotationMatrix();
  pose.translation() = s.position + s.orientation * Eigen::Vector3d(kCameraForwardOffset, 0, 0);
  Observation obs;
  camera_.Render(pose, target_.position(), target_.yaw(), &obs.camera);

  const Eigen::Vector3d v_body = s.orientation.conjugate() * s.velocity;
  const double l = config_.geofence.xy_limit;
  const Eigen::Vector3d& p = s.position;
  obs.vector = {static_cast<float>(v_body.x()),
                static_cast<float>(v_body.y()),
                static_cast<float>(v_body.z()),
                static_cast<float>((target_.position() - p).norm()),
                static_cast<float>(p.x() + l),
                static_cast<float>(l - p.x()),
                static_cast<float>(p.y() + l),
                static_cast<float>(l - p.y()),
                static_cast<float>(p.z()),
                static_cast<float>(config_.geofence.max_altitude - p.z())};
  if (config_.observation.range_rate) obs.vector.push_back(static_cast<float>(range_rate_));
  return obs;
}

}  // namespace trackgym::sim
