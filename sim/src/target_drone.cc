#include "trackgym/sim/uniform.h"
#include "trackgym/sim/target_drone.h"

#include <cmath>

namespace trackgym::sim {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void TargetDrone::Reset(const Eigen::Vector3d& start, double speed, std::mt19937_64& rng) {
  position_ = start;
  speed_ = speed;
  yaw_ = Uniform(rng, -kPi, kPi);
  waypoints_.assign(1, start);
  next_ = 0;
  if (config_.behavior == "patrol") {
    const double heading = Uniform(rng, -kPi, kPi);
    const Eigen::Vector3d half(std::cos(heading) * config_.patrol_half_length,
                               std::sin(heading) * config_.patrol_half_length, 0);
    waypoints_ = {start + half, start - half};
  } else if (config_.behavior == "random_waypoints") {
    for (int i = 0; i < 8; ++i) {
      const double r = Uniform(rng, 2, 3 * config_.patrol_half_length), a = Uniform(rng, -kPi, kPi);
      waypoints_.push_back(start + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), Uniform(rng, -1, 1)));
      waypoints_.back().z() = std::max(waypoints_.back().z(), 1.5);
    }
  }
}

void TargetDrone::Advance(double dt) {
  if (waypoints_.size() < 2 || speed_ <= 0) return;
  double budget = speed_ * dt;
  // Bounded: coincident waypoints must not spin forever.
  for (size_t hops = 0; budget > 0 && hops <= 2 * waypoints_.size(); ++hops) {
    const Eigen::Vector3d to_next = waypoints_[next_] - position_;
    const double distance = to_next.norm();
    if (distance <= budget) {
      position_ = waypoints_[next_];
      budget -= distance;
      next_ = (next_ + 1) % waypoints_.size();
    } else {
      position_ += to_next / distance * budget;
      yaw_ = std::atan2(to_next.y(), to_next.x());
      budget = 0;
    }
  }
}

}  // namespace trackgym::sim
