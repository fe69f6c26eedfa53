// The quadrotor and its cascaded controller, in ODE, without rendering.
#include <gtest/gtest.h>

#include <cmath>

#include "log_guard.h"
#include "trackgym/sim/flight_controller.h"
#include "trackgym/sim/physics_world.h"

namespace trackgym::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

class FlightTest : public testing::TrackGymTest {
 protected:
  FlightTest() : world_(physics_, vehicle_, 0.6), controller_(vehicle_, gains_) {}

  void Start(double yaw) {
    world_.ResetAgent({0, 0, 5}, yaw);
    controller_.Reset(yaw);
  }
  void Fly(const VelocitySetpoint& sp, double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / physics_.dt)); ++i) {
      world_.Step(controller_.Update(world_.agent_state(), sp, physics_.dt));
    }
  }

  PhysicsConfig physics_;
  QuadrotorConfig vehicle_;
  ControllerConfig gains_;
  PhysicsWorld world_;
  FlightController controller_;
};

TEST_F(FlightTest, HoverHoldsAltitudeWithin20cmFor10s) {
  Start(0.3);
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {  // 10 s at 500 Hz
    Fly({}, physics_.dt);
    worst = std::max(worst, std::abs(world_.agent_state().position.z() - 5.0));
  }
  EXPECT_LT(worst, 0.2);
  EXPECT_LT(world_.agent_state().position.head<2>().norm(), 0.2);
}

TEST_F(FlightTest, ForwardFliesAtTheCommandedSpeedAlongTheHeading) {
  const double yaw = 0.7;
  Start(yaw);
  VelocitySetpoint sp;
  sp.velocity = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0) * 2.0;
  Fly(sp, 3.0);  // settle
  const Eigen::Vector3d before = world_.agent_state().position;
  Fly(sp, 2.0);
  const Eigen::Vector3d moved = world_.agent_state().position - before;
  EXPECT_NEAR(moved.head<2>().norm() / 2.0, 2.0, 0.1);  // m/s
  EXPECT_NEAR(std::atan2(moved.y(), moved.x()), yaw, 0.03);
  EXPECT_NEAR(world_.agent_state().position.z(), 5.0, 0.2);
}

TEST_F(FlightTest, YawRateIs30DegreesPerSecond) {
  Start(0);
  VelocitySetpoint sp;
  sp.yaw_rate = 30 * kPi / 180;
  Fly(sp, 1.0);
  const double before = world_.agent_state().yaw();
  Fly(sp, 2.0);
  const double turned = WrapAngle(world_.agent_state().yaw() - before) * 180 / kPi;
  EXPECT_NEAR(turned / 2.0, 30.0, 1.0);
  EXPECT_LT(world_.agent_state().position.head<2>().norm(), 0.2) << "turns in place";
}

TEST_F(FlightTest, ClimbsAndDescendsAtTheCommandedRate) {
  Start(0);
  VelocitySetpoint sp;
  sp.velocity = Eigen::Vector3d(0, 0, 1.0);
  Fly(sp, 1.0);
  double z = world_.agent_state().position.z();
  Fly(sp, 2.0);
  EXPECT_NEAR((world_.agent_state().position.z() - z) / 2.0, 1.0, 0.05);
  sp.velocity = Eigen::Vector3d(0, 0, -1.0);
  Fly(sp, 1.0);
  z = world_.agent_state().position.z();
  Fly(sp, 2.0);
  EXPECT_NEAR((world_.agent_state().position.z() - z) / 2.0, -1.0, 0.05);
}

TEST_F(FlightTest, RotorThrustsStayWithinLimits) {
  Start(0);
  VelocitySetpoint sp;
  sp.velocity = Eigen::Vector3d(15, 0, 5);  // far beyond what the vehicle can do
  sp.yaw_rate = 3;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector4d cmd = controller_.Update(world_.agent_state(), sp, physics_.dt);
    ASSERT_GE(cmd.minCoeff(), 0.0);
    ASSERT_LE(cmd.maxCoeff(), vehicle_.max_rotor_thrust);
    world_.Step(cmd);
  }
  const Eigen::Vector3d up = world_.agent_state().orientation * Eigen::Vector3d::UnitZ();
  EXPECT_GT(up.z(), std::cos((gains_.max_tilt_deg + 10) * kPi / 180)) << "tilt limit holds";
}

}  // namespace
}  // namespace trackgym::sim
