#pragma once
// EnvConfig: everything that defines a TrackGym environment, as plain
// structs with defaults (the `env` section of a run's YAML file).
//
// Defaults and why:
// - physics at 500 Hz (dt 2 ms) with a ~1 kg quadrotor (F450-class inertia,
//   6.5 N per rotor: thrust/weight 2.65, 20 ms motor lag);
// - each action is held for 0.5 s: forward/backward at 2 m/s (1 m per step),
//   up/down at 1 m/s, yaw at the paper's 30°/s (15° per step). At level 0 the
//   target is 6–12 m ahead, ~10–25 steps away; at the top curriculum level
//   up to ~60 m and behind the agent: 60–150 steps, the range of the paper's
//   successful interceptions (32–127 steps);
// - a 300-step time limit (the reference code had none).

#include <string>

namespace trackgym::sim {

struct PhysicsConfig {
  double dt = 0.002;  // s; ODE step and controller rate
  template <typename A> void Serialize(A* a) { a->Visit("dt", &dt); }
  void Validate() const;
};

struct QuadrotorConfig {
  double mass = 1.0;                    // kg
  double arm_length = 0.17;             // m, centre to rotor
  double inertia_xx = 0.0082;           // kg m²
  double inertia_yy = 0.0082;
  double inertia_zz = 0.0149;
  double max_rotor_thrust = 6.5;        // N per rotor
  double motor_time_constant = 0.02;    // s, first-order lag
  double yaw_torque_coefficient = 0.016;  // N m of reaction torque per N of thrust
  double linear_drag = 0.25;            // N per m/s
  double angular_drag = 0.002;          // N m per rad/s
  double collision_radius = 0.3;        // m, sphere used for collisions
  template <typename A> void Serialize(A* a) {
    a->Visit("mass", &mass);
    a->Visit("arm_length", &arm_length);
    a->Visit("inertia_xx", &inertia_xx);
    a->Visit("inertia_yy", &inertia_yy);
    a->Visit("inertia_zz", &inertia_zz);
    a->Visit("max_rotor_thrust", &max_rotor_thrust);
    a->Visit("motor_time_constant", &motor_time_constant);
    a->Visit("yaw_torque_coefficient", &yaw_torque_coefficient);
    a->Visit("linear_drag", &linear_drag);
    a->Visit("angular_drag", &angular_drag);
    a->Visit("collision_radius", &collision_radius);
  }
  void Validate() const;
};

struct ControllerConfig {
  double velocity_gain_xy = 2.5;  // 1/s: acceleration per m/s of velocity error
  double velocity_gain_z = 4.0;
  double max_accel_xy = 5.0;      // m/s²
  double max_tilt_deg = 35.0;
  double attitude_gain = 8.0;     // 1/s: body rate per rad of attitude error
  double yaw_gain = 3.0;          // 1/s
  double rate_gain_xy = 18.0;     // 1/s: angular acceleration per rad/s of rate error
  double rate_gain_z = 8.0;
  template <typename A> void Serialize(A* a) {
    a->Visit("velocity_gain_xy", &velocity_gain_xy);
    a->Visit("velocity_gain_z", &velocity_gain_z);
    a->Visit("max_accel_xy", &max_accel_xy);
    a->Visit("max_tilt_deg", &max_tilt_deg);
    a->Visit("attitude_gain", &attitude_gain);
    a->Visit("yaw_gain", &yaw_gain);
    a->Visit("rate_gain_xy", &rate_gain_xy);
    a->Visit("rate_gain_z", &rate_gain_z);
  }
  void Validate() const;
};

struct ActionConfig {
  double control_period_s = 0.5;  // each action is held this long
  double forward_speed = 2.0;     // m/s
  double backward_speed = 2.0;
  double vertical_speed = 1.0;
  double yaw_rate_deg = 30.0;     // the paper's 30°/s
  template <typename A> void Serialize(A* a) {
    a->Visit("control_period_s", &control_period_s);
    a->Visit("forward_speed", &forward_speed);
    a->Visit("backward_speed", &backward_speed);
    a->Visit("vertical_speed", &vertical_speed);
    a->Visit("yaw_rate_deg", &yaw_rate_deg);
  }
  void Validate() const;
};

struct CameraConfig {
  int width = 128;   // 128×45 trains fast; the paper's 256×90 works too
  int height = 45;
  double horizontal_fov_deg = 90.0;
  double near_clip = 0.1;   // m
  double max_depth = 100.0; // m; farther (and sky) reads as max_depth
  // Each pixel is rendered as supersampling × supersampling samples: its
  // colour is their mean (what a real sensor's pixel integrates), its depth
  // the nearest sample's. At 1 a pixel shows what its centre hits, so the
  // target, 8 cm tall seen edge-on, shows in the first frame of 36% of
  // basic episodes 10–15 m away and of 2–4% beyond 15 m (docs/simulator.md).
  int supersampling = 1;
  // body: fixed to the airframe, so every change of speed tilts the view
  // (12–16° at an action change, against the 45-row frame's ±19.4°, then
  // 3.4° in steady forward flight), and where the target sits in the frame
  // says little about whether it is above or below. gimbal: a two-axis
  // gimbal, as on most camera drones, holds the camera level; it turns with
  // the yaw only.
  std::string mount = "body";  // body | gimbal
  template <typename A> void Serialize(A* a) {
    a->Visit("width", &width);
    a->Visit("height", &height);
    a->Visit("horizontal_fov_deg", &horizontal_fov_deg);
    a->Visit("near_clip", &near_clip);
    a->Visit("max_depth", &max_depth);
    a->Visit("supersampling", &supersampling);
    a->Visit("mount", &mount);
  }
  void Validate() const;
};

struct ObservationConfig {
  // Appends the range rate, d_t − d_{t−1} in m per step (0 after a reset),
  // to the flight readings. The distance alone does not say whether the
  // target is above or below once it has left the frame; its change over a
  // climb does, and an LSTM did not learn to take that difference itself
  // (docs/table1.md, session 35). Off: the paper's ten readings.
  bool range_rate = false;
  template <typename A> void Serialize(A* a) { a->Visit("range_rate", &range_rate); }
};

struct SceneConfig {
  std::string kind = "basic";      // basic | complex
  std::string variant = "outdoor"; // complex only: outdoor | indoor
  int num_obstacles = 40;          // complex only
  double region_half_size = 40.0;  // m; complex obstacles / indoor room half width
  double room_height = 12.0;       // m; indoor only
  template <typename A> void Serialize(A* a) {
    a->Visit("kind", &kind);
    a->Visit("variant", &variant);
    a->Visit("num_obstacles", &num_obstacles);
    a->Visit("region_half_size", &region_half_size);
    a->Visit("room_height", &room_height);
  }
  void Validate() const;
};

struct TargetConfig {
  std::string behavior = "hover";  // hover | patrol | random_waypoints
  double speed = 0.0;              // m/s at curriculum level 0
  double patrol_half_length = 5.0; // m
  double size = 0.6;               // m, rotor tip to rotor tip
  template <typename A> void Serialize(A* a) {
    a->Visit("behavior", &behavior);
    a->Visit("speed", &speed);
    a->Visit("patrol_half_length", &patrol_half_length);
    a->Visit("size", &size);
  }
  void Validate() const;
};

// The target's spawn distance, bearing and speed widen with the level, and
// the obstacles can grow in number with it.
struct CurriculumConfig {
  int level = 0;
  int max_level = 6;
  double min_distance = 6.0;       // m at level 0
  double max_distance = 12.0;      // m at level 0
  double distance_step = 8.0;      // m added to max_distance per level
  double min_distance_step = 0.0;  // m added to min_distance per level
  double bearing_deg = 20.0;       // ± around the agent's heading at level 0
  double bearing_step_deg = 30.0;  // added per level (up to 180)
  double altitude_offset = 1.0;    // ± m at level 0
  double altitude_step = 1.0;      // added per level
  double speed_step = 0.3;         // m/s added to the target speed per level
  // Complex scenes: each level below max_level has this many obstacles fewer
  // (at least none), so max_level has scene.num_obstacles. 0: every level has
  // them all.
  int obstacles_step = 0;
  template <typename A> void Serialize(A* a) {
    a->Visit("level", &level);
    a->Visit("max_level", &max_level);
    a->Visit("min_distance", &min_distance);
    a->Visit("max_distance", &max_distance);
    a->Visit("distance_step", &distance_step);
    a->Visit("min_distance_step", &min_distance_step);
    a->Visit("bearing_deg", &bearing_deg);
    a->Visit("bearing_step_deg", &bearing_step_deg);
    a->Visit("altitude_offset", &altitude_offset);
    a->Visit("altitude_step", &altitude_step);
    a->Visit("speed_step", &speed_step);
    a->Visit("obstacles_step", &obstacles_step);
  }
  void Validate() const;
};

struct RewardConfig {
  std::string kind = "cascade";  // cascade | cascade_reference | no_cascade
  double phi = 0.4;
  double stage2_distance = 10.0; // heading bonus within this distance
  double stage3_distance = 6.0;  // altitude bonus within this distance
  double intercept_distance = 2.0;
  double success_reward = 100.0;
  double failure_reward = -100.0;
  double return_cutoff = -300.0;  // the episode ends once its return reaches this
  // Multiplies the per-step shaping reward (not the terminal ±100). At 1 (the
  // paper) and γ = 0.99, ending an episode by a crash (−100) is worth more
  // than flying on at −2 per step (≈ −200), and hovering next to the target
  // at ≈ +2 per step beats intercepting it; below ~0.4 neither pays.
  double shaping_scale = 1.0;
  // Caps the scaled shaping reward of each step at 0. Within stage 3 the
  // heading and altitude bonuses outweigh the distance term, so circling
  // next to the target earns a steady positive reward without ever
  // intercepting it (a policy learned exactly that, docs/results.md run 9);
  // capped, the shaping still ranks states but no state is worth staying in.
  bool clip_shaping_at_zero = false;
  // Reward per metre the distance to the target shrank during the step, on
  // every step (terminal ones too), so an episode's sum is
  // progress_reward · (d_start − d_end): potential-based shaping (Ng, Harada
  // & Russell 1999; Φ = −d, undiscounted, so at γ < 1 it also pulls gently
  // towards the target) that pays for nothing but approaching and tells the
  // agent early which way the target is. 0 = the paper.
  double progress_reward = 0.0;
  // Reward per metre the altitude gap |z_target − z_agent| shrank during the
  // step, on every step: potential-based too (Φ = −|Δz|), so it sums to
  // altitude_progress_reward · (|Δz_start| − |Δz_end|). The distance term pays
  // little for a climb (climbing 0.5 m with the target 10 m ahead and 3 m
  // above shortens the distance by 0.13 m, flying forward by 0.95 m), so a
  // policy never learned which way to climb (docs/table1.md, session 33).
  // 0 = the paper.
  double altitude_progress_reward = 0.0;
  // Subtracted from every step's reward, terminal ones too, so an episode
  // pays step_cost per step it lasts. The time limit truncates (the learner
  // bootstraps), so without it waiting for a moving target to come close
  // costs only the capped shaping, ~0.15 per step, ≈ −15 at γ = 0.99
  // against −100 for a crash, and the progress term pays the same for the
  // target's approach as for the agent's: a complex-stage policy learned to
  // wait (docs/table1.md, session 37). 0 = the paper.
  double step_cost = 0.0;
  template <typename A> void Serialize(A* a) {
    a->Visit("kind", &kind);
    a->Visit("phi", &phi);
    a->Visit("stage2_distance", &stage2_distance);
    a->Visit("stage3_distance", &stage3_distance);
    a->Visit("intercept_distance", &intercept_distance);
    a->Visit("success_reward", &success_reward);
    a->Visit("failure_reward", &failure_reward);
    a->Visit("return_cutoff", &return_cutoff);
    a->Visit("shaping_scale", &shaping_scale);
    a->Visit("clip_shaping_at_zero", &clip_shaping_at_zero);
    a->Visit("progress_reward", &progress_reward);
    a->Visit("altitude_progress_reward", &altitude_progress_reward);
    a->Visit("step_cost", &step_cost);
  }
  void Validate() const;
};

struct GeofenceConfig {
  double xy_limit = 200.0;     // x, y in [-limit, limit]
  double max_altitude = 100.0; // the paper's −100 in NED z
  template <typename A> void Serialize(A* a) {
    a->Visit("xy_limit", &xy_limit);
    a->Visit("max_altitude", &max_altitude);
  }
  void Validate() const;
};

struct EnvConfig {
  PhysicsConfig physics;
  QuadrotorConfig quadrotor;
  ControllerConfig controller;
  ActionConfig actions;
  CameraConfig camera;
  ObservationConfig observation;
  SceneConfig scene;
  TargetConfig target;
  CurriculumConfig curriculum;
  RewardConfig reward;
  GeofenceConfig geofence;
  int max_steps = 300;          // time limit (truncation)
  double start_altitude = 5.0;  // m
  template <typename A> void Serialize(A* a) {
    a->Visit("physics", &physics);
    a->Visit("quadrotor", &quadrotor);
    a->Visit("controller", &controller);
    a->Visit("actions", &actions);
    a->Visit("camera", &camera);
    a->Visit("observation", &observation);
    a->Visit("scene", &scene);
    a->Visit("target", &target);
    a->Visit("curriculum", &curriculum);
    a->Visit("reward", &reward);
    a->Visit("geofence", &geofence);
    a->Visit("max_steps", &max_steps);
    a->Visit("start_altitude", &start_altitude);
  }
  void Validate() const;
};

}  // namespace trackgym::sim
