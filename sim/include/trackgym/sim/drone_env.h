#pragma once
// DroneEnv: the TrackGym environment — one agent quadrotor with a forward
// RGB-D camera, a target drone and a scene — with Gymnasium's API meaning:
//
//   Observation Reset(seed);
//   StepResult  Step(action);   // terminated: the MDP ended (interception,
//                               // collision, geofence); truncated: cut from
//                               // outside (time limit, return cut-off)
//
// It knows nothing of transport or learning. The same seed and the same
// actions give bit-identical observations and rewards. One env per thread;
// not thread-safe. Throws std::runtime_error on construction when OSMesa or
// the config is unusable; Step() after an episode ended throws logic_error.

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "trackgym/common/wire_enums.h"
#include "trackgym/sim/camera.h"
#include "trackgym/sim/env_config.h"
#include "trackgym/sim/flight_controller.h"
#include "trackgym/sim/physics_world.h"
#include "trackgym/sim/reward.h"
#include "trackgym/sim/scene.h"
#include "trackgym/sim/target_drone.h"

namespace trackgym::sim {

// The paper's six discrete actions.
enum class Action : int { kUp = 0, kDown, kYawRight, kYawLeft, kForward, kBackward };
inline constexpr int kNumActions = 6;
const char* ActionName(int action);

// The paper's flight readings: velocity (body frame, 3), distance to target
// (1), signed distances to the six geofence planes: x−min, x_max−x, y−min,
// y_max−y, altitude, max−altitude. With env.observation.range_rate, the
// distance's change over the last step follows them.
inline constexpr int kFlightReadings = 10;
int VectorObservationSize(const EnvConfig& config);
// How many obstacles a complex scene generated at this curriculum level holds:
// scene.num_obstacles at max_level, curriculum.obstacles_step fewer per level
// below it, never fewer than none.
int NumObstaclesAtLevel(const EnvConfig& config, int level);

struct Observation {
  RgbdFrame camera;
  std::vector<float> vector;  // VectorObservationSize(config) readings
};

struct StepInfo {
  Termination termination = Termination::kNone;
  int step = 0;                 // steps taken in this episode
  double episode_return = 0;
  double distance = 0;          // m, agent to target
  double heading_deg = 0;       // signed, + = target to the left
  double altitude_gap = 0;      // m, target minus agent
  RewardTerms reward_terms;     // the shaping terms before shaping_scale (zero on terminal steps)
};

struct StepResult {
  Observation observation;
  double reward = 0;
  bool terminated = false;
  bool truncated = false;
  StepInfo info;
};

class DroneEnv {
 public:
  explicit DroneEnv(const EnvConfig& config);

  Observation Reset(uint64_t seed);
  // Same, with this scene instead of the generated one (custom scenes, tests).
  Observation Reset(uint64_t seed, const Scene& scene);
  StepResult Step(int action);

  // Takes effect at the next Reset(); clamped to [0, max_level].
  void set_curriculum_level(int level);
  int curriculum_level() const { return level_; }
  // Takes effect at the next Reset() and holds until changed: the target
  // hovers at its start whatever env.target.behavior says. The episode is
  // otherwise the one its seed gives (spawn, waypoints kept clear, scene).
  void set_target_hovers(bool hovers) { target_hovers_ = hovers; }
  bool target_hovers() const { return target_hovers_; }

  const EnvConfig& config() const { return config_; }
  RigidBodyState agent_state() const { return world_.agent_state(); }
  const TargetDrone& target() const { return target_; }
  const Scene& scene() const { return scene_; }
  StepInfo Measure() const;  // distance, heading and altitude gap now

 private:
  Observation ResetImpl(uint64_t seed, const Scene* scene);
  VelocitySetpoint SetpointFor(int action) const;
  Observation Observe();
  bool OutsideGeofence(const Eigen::Vector3d& p) const;

  EnvConfig config_;
  int level_;
  bool target_hovers_ = false;
  PhysicsWorld world_;
  RgbdCamera camera_;
  FlightController controller_;
  TargetDrone target_;
  std::unique_ptr<RewardFunction> reward_;
  Scene scene_;
  std::mt19937_64 rng_;
  int substeps_ = 1;
  int step_ = 0;
  double return_ = 0;
  double distance_ = 0;  // to the target after the last Reset or Step, for progress_reward
  double altitude_gap_ = 0;  // |altitude gap| then, for altitude_progress_reward
  double range_rate_ = 0;    // distance_ minus the one before it (0 after a Reset)
  bool done_ = true;
};

}  // namespace trackgym::sim
