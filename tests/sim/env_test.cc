// DroneEnv end to end: physics, camera, rewards and terminations together.
#include "trackgym/sim/drone_env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "log_guard.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/sim/scripted_pursuit.h"

namespace trackgym::sim {
namespace {

using testing::TrackGymTest;

class EnvTest : public TrackGymTest {};

bool SameObservation(const Observation& a, const Observation& b) {
  return a.camera.rgb == b.camera.rgb &&
         std::memcmp(a.camera.depth.data(), b.camera.depth.data(), a.camera.depth.size() * 4) == 0 &&
         a.vector == b.vector;
}

TEST_F(EnvTest, SameSeedAndActionsGiveBitIdenticalEpisodes) {
  EnvConfig config;
  config.scene.kind = "complex";
  DroneEnv a(config), b(config);
  ASSERT_TRUE(SameObservation(a.Reset(11), b.Reset(11)));
  for (int t = 0; t < 15; ++t) {
    const int action = (t * 7) % kNumActions;
    const StepResult ra = a.Step(action), rb = b.Step(action);
    ASSERT_TRUE(SameObservation(ra.observation, rb.observation)) << "step " << t;
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_EQ(ra.terminated, rb.terminated);
    if (ra.terminated || ra.truncated) break;
  }
  DroneEnv c(config);
  EXPECT_FALSE(SameObservation(c.Reset(12), a.Reset(11))) << "another seed, another episode";
}

TEST_F(EnvTest, StepRewardEqualsTheCascadeEquationAtTheNewState) {
  EnvConfig config;
  DroneEnv env(config);
  env.Reset(3);
  const auto reward = MakeRewardFunction(config.reward);
  for (int t = 0; t < 5; ++t) {
    const StepResult r = env.Step(static_cast<int>(Action::kYawLeft));
    ASSERT_FALSE(r.terminated);
    const RewardTerms expected = reward->Compute({r.info.distance, r.info.heading_deg, r.info.altitude_gap});
    EXPECT_DOUBLE_EQ(r.reward, expected.total());
    const StepInfo now = env.Measure();
    EXPECT_DOUBLE_EQ(r.info.distance, now.distance);
    EXPECT_EQ(r.observation.vector[3], static_cast<float>(now.distance));
  }
}

TEST_F(EnvTest, ShapingScaleMultipliesTheStepRewardButNotTheTerminalOnes) {
  EnvConfig config;
  config.reward.shaping_scale = 0.1;
  DroneEnv env(config);
  env.Reset(3);
  const auto reward = MakeRewardFunction(config.reward);
  const StepResult r = env.Step(static_cast<int>(Action::kYawLeft));
  ASSERT_FALSE(r.terminated);
  const RewardTerms expected = reward->Compute({r.info.distance, r.info.heading_deg, r.info.altitude_gap});
  EXPECT_DOUBLE_EQ(r.reward, 0.1 * expected.total());
  EXPECT_NE(expected.total(), 0.0);

  StepResult last;
  do last = env.Step(static_cast<int>(Action::kDown));
  while (!last.terminated && !last.truncated);
  ASSERT_EQ(last.info.termination, Termination::kCollision) << "flying down ends on the ground";
  EXPECT_EQ(last.reward, config.reward.failure_reward);
}

TEST_F(EnvTest, ClippedShapingNeverPaysForStayingNearTheTarget) {
  EnvConfig config;
  config.reward.shaping_scale = 0.1;
  config.curriculum.min_distance = 3;  // stage 3 (< 6 m), where the bonuses can outweigh the distance term
  config.curriculum.max_distance = 4;
  config.curriculum.bearing_deg = 0;
  config.curriculum.altitude_offset = 0;
  EnvConfig clipped = config;
  clipped.reward.clip_shaping_at_zero = true;
  DroneEnv plain(config), capped(clipped);
  plain.Reset(5, Scene{});
  capped.Reset(5, Scene{});
  int positive_steps = 0;
  for (int t = 0; t < 12; ++t) {  // a full turn on the spot: every heading, one altitude
    const StepResult a = plain.Step(static_cast<int>(Action::kYawLeft));
    const StepResult b = capped.Step(static_cast<int>(Action::kYawLeft));
    ASSERT_FALSE(a.terminated || b.terminated);
    ASSERT_EQ(a.info.distance, b.info.distance) << "the cap changes rewards, not the flight";
    EXPECT_EQ(b.reward, std::min(a.reward, 0.0)) << "step " << t;
    positive_steps += a.reward > 0;
  }
  EXPECT_GT(positive_steps, 0) << "the unclipped cascade pays for circling next to the target";
}

TEST_F(EnvTest, ProgressRewardPaysForEachMetreOfApproachOnEveryStep) {
  EnvConfig config;
  config.reward.shaping_scale = 0.1;
  config.reward.progress_reward = 2.0;
  config.curriculum.bearing_deg = 0;  // straight ahead: flying forward intercepts
  DroneEnv env(config);
  env.Reset(4, Scene{});
  const double start_distance = env.Measure().distance;
  const auto reward = MakeRewardFunction(config.reward);
  double previous = start_distance;
  double progress_sum = 0;
  StepResult r;
  do {
    r = env.Step(static_cast<int>(Action::kForward));
    const double progress = 2.0 * (previous - r.info.distance);
    const double base = r.terminated ? config.reward.success_reward
                                     : 0.1 * reward->Compute({r.info.distance, r.info.heading_deg,
                                                              r.info.altitude_gap}).total();
    EXPECT_NEAR(r.reward, base + progress, 1e-12) << "step " << r.info.step;
    progress_sum += progress;
    previous = r.info.distance;
  } while (!r.terminated && !r.truncated);
  ASSERT_EQ(r.info.termination, Termination::kIntercepted);
  EXPECT_GT(r.reward, config.reward.success_reward) << "the last metre counts too";
  EXPECT_NEAR(progress_sum, 2.0 * (start_distance - r.info.distance), 1e-9) << "telescopes";
  EXPECT_GT(progress_sum, 2.0 * (config.curriculum.min_distance - config.reward.intercept_distance) - 1.0);

  env.Reset(4, Scene{});
  const StepResult away = env.Step(static_cast<int>(Action::kBackward));
  EXPECT_LT(away.reward, 0.1 * reward->Compute({away.info.distance, away.info.heading_deg,
                                                 away.info.altitude_gap}).total())
      << "flying away is paid for";
}

TEST_F(EnvTest, StepCostIsPaidOnEveryStepTheTerminalOneToo) {
  EnvConfig config;
  config.reward.shaping_scale = 0.1;
  config.reward.progress_reward = 1.0;
  config.reward.clip_shaping_at_zero = true;
  config.curriculum.bearing_deg = 0;  // straight ahead: flying forward intercepts
  EnvConfig costly = config;
  costly.reward.step_cost = 0.4;
  DroneEnv free_env(config);
  DroneEnv costly_env(costly);
  free_env.Reset(4, Scene{});
  costly_env.Reset(4, Scene{});
  double free_return = 0;
  double costly_return = 0;
  StepResult a;
  StepResult b;
  int steps = 0;
  do {
    a = free_env.Step(static_cast<int>(Action::kForward));
    b = costly_env.Step(static_cast<int>(Action::kForward));
    ++steps;
    ASSERT_EQ(a.info.distance, b.info.distance) << "the cost changes rewards, not the flight";
    EXPECT_NEAR(b.reward, a.reward - 0.4, 1e-12) << "step " << steps;
    free_return += a.reward;
    costly_return += b.reward;
  } while (!a.terminated && !a.truncated);
  ASSERT_EQ(b.info.termination, Termination::kIntercepted);
  EXPECT_NEAR(costly_return, free_return - 0.4 * steps, 1e-9) << "an episode pays per step it lasts";
}

TEST_F(EnvTest, AltitudeProgressRewardPaysForEachMetreTheAltitudeGapShrank) {
  EnvConfig config;
  config.reward.shaping_scale = 0.1;
  config.reward.progress_reward = 1.0;
  config.reward.altitude_progress_reward = 2.0;
  config.curriculum.min_distance = 20;  // out of reach while climbing
  config.curriculum.max_distance = 25;
  config.curriculum.altitude_offset = 4;
  DroneEnv env(config);
  const auto reward = MakeRewardFunction(config.reward);
  int episodes_with_a_gap = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    env.Reset(seed, Scene{});
    const StepInfo start = env.Measure();
    if (std::abs(start.altitude_gap) < 2.5) continue;  // the climb must not cross the target
    ++episodes_with_a_gap;
    const Action toward = start.altitude_gap > 0 ? Action::kUp : Action::kDown;
    double previous_distance = start.distance;
    double previous_gap = std::abs(start.altitude_gap);
    double altitude_sum = 0;
    for (int t = 0; t < 4; ++t) {
      const StepResult r = env.Step(static_cast<int>(toward));
      ASSERT_FALSE(r.terminated || r.truncated);
      const double gap = std::abs(r.info.altitude_gap);
      const double altitude_progress = 2.0 * (previous_gap - gap);
      const double base = 0.1 * reward->Compute({r.info.distance, r.info.heading_deg,
                                                 r.info.altitude_gap}).total();
      EXPECT_NEAR(r.reward, base + (previous_distance - r.info.distance) + altitude_progress, 1e-12)
          << "seed " << seed << " step " << r.info.step;
      EXPECT_GT(altitude_progress, 0) << "climbing toward the target is paid for";
      altitude_sum += altitude_progress;
      previous_distance = r.info.distance;
      previous_gap = gap;
    }
    EXPECT_NEAR(altitude_sum, 2.0 * (std::abs(start.altitude_gap) - previous_gap), 1e-9) << "telescopes";
    EXPECT_GT(altitude_sum, 2.0 * 4 * 0.5 * config.actions.vertical_speed * config.actions.control_period_s)
        << "a climb is paid about 1 per step, like flying forward with progress_reward 1";

    env.Reset(seed, Scene{});
    const StepResult away = env.Step(static_cast<int>(toward == Action::kUp ? Action::kDown : Action::kUp));
    EXPECT_LT(away.reward, 0.1 * reward->Compute({away.info.distance, away.info.heading_deg,
                                                   away.info.altitude_gap}).total())
        << "climbing away from the target costs";
  }
  EXPECT_GE(episodes_with_a_gap, 2) << "the seeds give targets above or below the start";
}

TEST_F(EnvTest, TheRangeRateReadingSaysWhetherAClimbBroughtTheTargetCloser) {
  EnvConfig paper;
  paper.curriculum.min_distance = 4;  // near, so a climb changes the distance clearly
  paper.curriculum.max_distance = 5;
  paper.curriculum.altitude_offset = 4;
  EnvConfig with_rate = paper;
  with_rate.observation.range_rate = true;
  ASSERT_EQ(VectorObservationSize(paper), kFlightReadings);
  ASSERT_EQ(VectorObservationSize(with_rate), kFlightReadings + 1);
  DroneEnv without(paper), with(with_rate);
  int episodes_with_a_gap = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Observation a = without.Reset(seed, Scene{}), b = with.Reset(seed, Scene{});
    ASSERT_EQ(a.vector.size(), size_t{kFlightReadings});
    ASSERT_EQ(b.vector.size(), size_t{kFlightReadings + 1});
    EXPECT_EQ(b.vector.back(), 0.0f) << "no change before the first step";
    const double gap = with.Measure().altitude_gap;
    if (std::abs(gap) < 2.5) continue;  // the climb must not reach the target
    ++episodes_with_a_gap;
    const Action toward = gap > 0 ? Action::kUp : Action::kDown;
    const Action away = gap > 0 ? Action::kDown : Action::kUp;
    for (const Action action : {toward, away}) {
      const Observation start = without.Reset(seed, Scene{});
      with.Reset(seed, Scene{});
      float distance = start.vector[3];
      for (int t = 0; t < 2; ++t) {
        const StepResult ra = without.Step(static_cast<int>(action)), rb = with.Step(static_cast<int>(action));
        ASSERT_FALSE(rb.terminated || rb.truncated) << "seed " << seed;
        ASSERT_TRUE(std::equal(ra.observation.vector.begin(), ra.observation.vector.end(),
                               rb.observation.vector.begin()))
            << "the paper's ten readings are unchanged";
        const float rate = rb.observation.vector.back();
        EXPECT_NEAR(rate, rb.observation.vector[3] - distance, 1e-5) << "the distance's change over the step";
        if (action == toward) {
          EXPECT_LT(rate, -0.05) << "seed " << seed << ": climbing toward the target";
        } else {
          EXPECT_GT(rate, 0.05) << "seed " << seed << ": climbing away from it";
        }
        distance = rb.observation.vector[3];
      }
    }
  }
  EXPECT_GE(episodes_with_a_gap, 2) << "the seeds give targets above or below the start";
}

// The row where the sky ends, the median over the frame's columns (an
// obstacle may stand in some of them).
int HorizonRow(const RgbdFrame& frame, double max_depth) {
  std::vector<int> rows;
  for (int x = 0; x < frame.width; ++x) {
    int y = 0;
    while (y < frame.height && frame.depth[y * frame.width + x] >= 0.999 * max_depth) ++y;
    rows.push_back(y);
  }
  std::nth_element(rows.begin(), rows.begin() + rows.size() / 2, rows.end());
  return rows[rows.size() / 2];
}

TEST_F(EnvTest, AGimbalHoldsTheViewLevelWhereABodyMountedCameraTiltsWithTheAirframe) {
  EnvConfig body_config;
  body_config.curriculum.min_distance = 40;  // nothing near: the test watches the horizon
  body_config.curriculum.max_distance = 50;
  EnvConfig gimbal_config = body_config;
  gimbal_config.camera.mount = "gimbal";
  DroneEnv body(body_config);
  DroneEnv gimbal(gimbal_config);
  const Observation body_start = body.Reset(7);
  const Observation gimbal_start = gimbal.Reset(7);
  EXPECT_TRUE(SameObservation(body_start, gimbal_start)) << "hovering level, both mounts see the same";
  const double max_depth = body_config.camera.max_depth;
  const int level_row = HorizonRow(body_start.camera, max_depth);
  ASSERT_GT(level_row, 0);
  ASSERT_LT(level_row, body_config.camera.height);
  // The first step forward pitches the airframe nose down while it speeds up.
  const StepResult b = body.Step(static_cast<int>(Action::kForward));
  const StepResult g = gimbal.Step(static_cast<int>(Action::kForward));
  ASSERT_EQ(b.info.distance, g.info.distance) << "the mount changes the view, not the flight";
  EXPECT_LT(HorizonRow(b.observation.camera, max_depth), level_row - 5) << "the body-mounted view tilts down";
  EXPECT_NEAR(HorizonRow(g.observation.camera, max_depth), level_row, 1) << "the gimbal's stays level";
  EXPECT_EQ(b.observation.vector, g.observation.vector) << "the flight readings do not depend on the mount";
}

TEST_F(EnvTest, ForwardActionMovesAboutSpeedTimesPeriod) {
  EnvConfig config;
  config.curriculum.min_distance = 30;  // keep the target out of reach
  config.curriculum.max_distance = 40;
  DroneEnv env(config);
  env.Reset(5, Scene{});
  const Eigen::Vector3d start = env.agent_state().position;
  const double yaw = env.agent_state().yaw();
  for (int t = 0; t < 6; ++t) ASSERT_FALSE(env.Step(static_cast<int>(Action::kForward)).terminated);
  const Eigen::Vector3d moved = env.agent_state().position - start;
  const double expected = 6 * config.actions.control_period_s * config.actions.forward_speed;
  EXPECT_NEAR(moved.head<2>().norm(), expected, 0.15 * expected) << "includes the acceleration lag";
  EXPECT_NEAR(std::atan2(moved.y(), moved.x()), yaw, 0.05);
}

TEST_F(EnvTest, HittingAnObstacleEndsTheEpisodeWithMinus100) {
  EnvConfig config;
  DroneEnv env(config);
  env.Reset(7, Scene{});
  const double yaw = env.agent_state().yaw();
  Scene wall;
  Obstacle o;
  o.center = Eigen::Vector3d(4 * std::cos(yaw), 4 * std::sin(yaw), 5);
  o.size = Eigen::Vector3d(1, 20, 10);
  o.yaw = yaw;
  wall.obstacles.push_back(o);
  env.Reset(7, wall);  // same seed: same start, now with a wall 4 m ahead
  StepResult r;
  for (int t = 0; t < 10 && !r.terminated; ++t) r = env.Step(static_cast<int>(Action::kForward));
  ASSERT_TRUE(r.terminated);
  EXPECT_EQ(r.info.termination, Termination::kCollision);
  EXPECT_EQ(r.reward, -100);
  EXPECT_LE(r.info.step, 5);
  EXPECT_THROW(env.Step(0), std::logic_error);
}

TEST_F(EnvTest, ObstaclesGrowInNumberWithTheCurriculumLevelUpToTheScenesCount) {
  EnvConfig config;
  config.scene.kind = "complex";
  config.scene.num_obstacles = 12;
  config.curriculum.max_level = 3;
  EXPECT_EQ(NumObstaclesAtLevel(config, 0), 12);  // by default every level has them all
  config.curriculum.obstacles_step = 5;
  EXPECT_EQ(NumObstaclesAtLevel(config, 3), 12);
  EXPECT_EQ(NumObstaclesAtLevel(config, 2), 7);
  EXPECT_EQ(NumObstaclesAtLevel(config, 1), 2);
  EXPECT_EQ(NumObstaclesAtLevel(config, 0), 0);
  EXPECT_EQ(NumObstaclesAtLevel(config, 9), 12);  // levels clamp as set_curriculum_level() clamps them

  DroneEnv env(config);
  env.set_curriculum_level(0);
  env.Reset(11);
  EXPECT_TRUE(env.scene().obstacles.empty());
  env.set_curriculum_level(2);
  env.Reset(11);
  EXPECT_GE(env.scene().obstacles.size(), 7u);  // an obstacle is one piece or more (a gate: three)
  env.set_curriculum_level(3);
  env.Reset(11);
  EXPECT_GE(env.scene().obstacles.size(), 12u);
}

TEST_F(EnvTest, AHoveringTargetEpisodeIsTheMovingOneWithTheTargetHeldAtItsStart) {
  EnvConfig config;
  config.scene.kind = "complex";
  config.scene.num_obstacles = 12;
  config.target.behavior = "random_waypoints";
  config.target.speed = 1.1;
  config.curriculum.min_distance = 20;  // out of reach for the 10 steps below
  config.curriculum.max_distance = 25;
  DroneEnv moving(config);
  DroneEnv hovering(config);
  hovering.set_target_hovers(true);
  moving.Reset(5);
  hovering.Reset(5);
  const Eigen::Vector3d start = hovering.target().position();
  EXPECT_EQ(moving.target().position(), start) << "the same spawn";
  EXPECT_EQ(moving.target().waypoints(), hovering.target().waypoints()) << "the same path kept clear";
  ASSERT_EQ(moving.scene().obstacles.size(), hovering.scene().obstacles.size());
  for (size_t i = 0; i < moving.scene().obstacles.size(); ++i) {
    EXPECT_EQ(moving.scene().obstacles[i].center, hovering.scene().obstacles[i].center) << "the same scene";
  }
  for (int t = 0; t < 10; ++t) {
    ASSERT_FALSE(hovering.Step(static_cast<int>(Action::kYawLeft)).terminated);
    ASSERT_FALSE(moving.Step(static_cast<int>(Action::kYawLeft)).terminated) << "step " << t;
  }
  EXPECT_EQ(hovering.target().position(), start) << "it hovers";
  EXPECT_GT((moving.target().position() - start).norm(), 4.0) << "1.1 m/s for 5 s";

  hovering.set_target_hovers(false);
  hovering.Reset(5);
  for (int t = 0; t < 10; ++t) hovering.Step(static_cast<int>(Action::kYawLeft));
  EXPECT_EQ(hovering.target().position(), moving.target().position()) << "until it is switched off";
}

TEST_F(EnvTest, LeavingTheGeofenceEndsTheEpisodeWithMinus100) {
  EnvConfig config;
  config.geofence.max_altitude = 8;
  DroneEnv env(config);
  env.Reset(9, Scene{});
  StepResult r;
  for (int t = 0; t < 20 && !r.terminated; ++t) r = env.Step(static_cast<int>(Action::kUp));
  ASSERT_TRUE(r.terminated);
  EXPECT_EQ(r.info.termination, Termination::kGeofence);
  EXPECT_EQ(r.reward, -100);
  EXPECT_GT(env.agent_state().position.z(), 8.0) << "checked on the state after the action";
}

TEST_F(EnvTest, TimeLimitTruncates) {
  EnvConfig config;
  config.max_steps = 3;
  DroneEnv env(config);
  env.Reset(1, Scene{});
  StepResult r;
  for (int t = 0; t < 3; ++t) r = env.Step(static_cast<int>(Action::kYawLeft));
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminated);
  EXPECT_EQ(r.info.termination, Termination::kTimeLimit);
}

TEST_F(EnvTest, ReturnCutoffTruncatesOnceTheReturnReachesIt) {
  EnvConfig config;
  config.reward.kind = "no_cascade";
  config.reward.return_cutoff = -5;
  DroneEnv env(config);
  env.Reset(1, Scene{});
  StepResult r;
  while (!r.truncated && !r.terminated) r = env.Step(static_cast<int>(Action::kYawLeft));
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.info.termination, Termination::kReturnCutoff);
  EXPECT_LE(r.info.episode_return, -5);
  EXPECT_GT(r.info.episode_return - r.reward, -5);
}

TEST_F(EnvTest, ScriptedPursuitInterceptsWithPlus100) {
  EnvConfig config;
  DroneEnv env(config);
  int successes = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    env.Reset(seed);
    StepResult r;
    while (!r.terminated && !r.truncated) r = env.Step(ScriptedPursuitAction(env));
    if (r.info.termination == Termination::kIntercepted) {
      ++successes;
      EXPECT_EQ(r.reward, 100);
      EXPECT_LT(r.info.distance, 2.0 + 0.5);
    }
  }
  EXPECT_GE(successes, 9);
}

TEST_F(EnvTest, ObservationVectorHoldsVelocityDistanceAndGeofence) {
  EnvConfig config;
  DroneEnv env(config);
  const Observation obs = env.Reset(2, Scene{});
  EXPECT_NEAR(obs.vector[0], 0, 1e-6);
  EXPECT_FLOAT_EQ(obs.vector[4], 200.0f);  // x − (−200) at x = 0
  EXPECT_FLOAT_EQ(obs.vector[5], 200.0f);
  EXPECT_FLOAT_EQ(obs.vector[8], 5.0f);    // altitude
  EXPECT_FLOAT_EQ(obs.vector[9], 95.0f);   // to the ceiling of the geofence
  EXPECT_EQ(obs.camera.width, 128);
  EXPECT_EQ(obs.camera.height, 45);
}

TEST_F(EnvTest, BadEnvConfigNamesTheKey) {
  try {
    LoadConfigFromYaml<EnvConfig>(YAML::Load("reward: {kind: cascade_v2}"), "inline");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "reward.kind");
    EXPECT_EQ(e.value(), "cascade_v2");
  }
  try {
    LoadConfigFromYaml<EnvConfig>(YAML::Load("curriculum: {distance_step: 2, min_distance_step: 3}"), "inline");
    FAIL() << "a minimum that overtakes the maximum was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "curriculum.min_distance_step");
  }
  EXPECT_EQ(ConfigToYaml(LoadConfigFromYaml<EnvConfig>(YAML::Load(ConfigToYaml(EnvConfig{})), "rt")),
            ConfigToYaml(EnvConfig{}));
}

}  // namespace
}  // namespace trackgym::sim
