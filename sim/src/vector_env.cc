#include "trackgym/sim/vector_env.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace trackgym::sim {

VectorEnv::VectorEnv(const EnvConfig& config, int num_envs) : config_(config), workers_(std::max(num_envs, 0)) {
  if (num_envs < 1) throw std::invalid_argument("VectorEnv needs at least 1 env, got " + std::to_string(num_envs));
  {
    std::lock_guard<std::mutex> lock(mu_);
    pending_ = num_envs;  // each worker counts down once its env is built
  }
  for (int i = 0; i < num_envs; ++i) workers_[i].thread = std::thread([this, i] { Serve(i); });
  std::unique_lock<std::mutex> lock(mu_);
  work_done_.wait(lock, [this] { return pending_ == 0; });
  for (Worker& w : workers_) {
    if (!w.error) continue;
    stopping_ = true;
    lock.unlock();
    work_ready_.notify_all();
    for (Worker& joined : workers_) joined.thread.join();
    std::rethrow_exception(w.error);
  }
}

VectorEnv::~VectorEnv() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stopping_ = true;
  }
  work_ready_.notify_all();
  for (Worker& w : workers_) {
    if (w.thread.joinable()) w.thread.join();
  }
}

void VectorEnv::Serve(int index) {
  Worker& self = workers_[index];
  std::unique_ptr<DroneEnv> env;
  try {
    env = std::make_unique<DroneEnv>(config_);  // its GL context is made on the thread that uses it
  } catch (...) {
    self.error = std::current_exception();
  }
  uint64_t seen = 0;
  {
    std::lock_guard<std::mutex> lock(mu_);
    --pending_;
  }
  work_done_.notify_all();
  if (!env) return;
  while (true) {
    std::function<void(int, DroneEnv&)> job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      work_ready_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
    }
    try {
      job(index, *env);
    } catch (...) {
      self.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      --pending_;
    }
    work_done_.notify_all();
  }
}

void VectorEnv::RunOnAll(const std::function<void(int, DroneEnv&)>& job) {
  std::unique_lock<std::mutex> lock(mu_);
  job_ = job;
  pending_ = size();
  ++generation_;
  work_ready_.notify_all();
  work_done_.wait(lock, [this] { return pending_ == 0; });
  for (Worker& w : workers_) {
    if (w.error) std::rethrow_exception(std::exchange(w.error, nullptr));
  }
}

void VectorEnv::Reset(uint64_t seed, const Batch& out) {
  seed_ = seed;
  RunOnAll([&](int i, DroneEnv& env) {
    workers_[i].episodes = 0;
    ResetOne(i, seed + static_cast<uint64_t>(i), &env, out);
  });
}

void VectorEnv::ResetOne(int index, uint64_t seed, DroneEnv* env, const Batch& out) {
  Write(env->Reset(seed), index, config_, out);
  WriteInfo(env->Measure(), index, out);
  workers_[index].needs_reset = false;
  if (out.reward) out.reward[index] = 0;
  if (out.terminated) out.terminated[index] = false;
  if (out.truncated) out.truncated[index] = false;
}

void VectorEnv::Step(const int* actions, const Batch& out) {
  for (int i = 0; i < size(); ++i) {
    if (actions[i] < 0 || actions[i] >= kNumActions) {
      throw std::invalid_argument("action " + std::to_string(actions[i]) + " of env " + std::to_string(i) +
                                  " is outside [0, " + std::to_string(kNumActions) + ")");
    }
  }
  RunOnAll([&](int i, DroneEnv& env) {
    Worker& w = workers_[i];
    if (w.needs_reset) {
      ++w.episodes;
      ResetOne(i, seed_ + static_cast<uint64_t>(i) + w.episodes * static_cast<uint64_t>(size()), &env, out);
      return;
    }
    const StepResult r = env.Step(actions[i]);
    Write(r.observation, i, config_, out);
    WriteInfo(r.info, i, out);
    w.needs_reset = r.terminated || r.truncated;
    if (out.reward) out.reward[i] = r.reward;
    if (out.terminated) out.terminated[i] = r.terminated;
    if (out.truncated) out.truncated[i] = r.truncated;
  });
}

void VectorEnv::Write(const Observation& observation, int index, const EnvConfig& config, const Batch& out) {
  const size_t pixels = static_cast<size_t>(config.camera.height) * static_cast<size_t>(config.camera.width);
  const size_t row = static_cast<size_t>(index);
  if (out.depth) std::copy(observation.camera.depth.begin(), observation.camera.depth.end(), out.depth + row * pixels);
  if (out.rgb) std::copy(observation.camera.rgb.begin(), observation.camera.rgb.end(), out.rgb + row * pixels * 3);
  if (out.vector) {
    std::copy(observation.vector.begin(), observation.vector.end(), out.vector + row * observation.vector.size());
  }
}

void VectorEnv::WriteInfo(const StepInfo& info, int index, const Batch& out) {
  if (out.termination) out.termination[index] = static_cast<uint8_t>(info.termination);
  if (out.step) out.step[index] = info.step;
  if (out.episode_return) out.episode_return[index] = info.episode_return;
  if (out.distance) out.distance[index] = info.distance;
  if (out.heading_deg) out.heading_deg[index] = info.heading_deg;
  if (out.altitude_gap) out.altitude_gap[index] = info.altitude_gap;
}

}  // namespace trackgym::sim
