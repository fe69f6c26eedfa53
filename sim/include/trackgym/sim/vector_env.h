#pragma once
// VectorEnv: n DroneEnvs stepped together, each on a thread of its own
// (EnvPool-style), writing straight into the caller's batch buffers.
//
//   VectorEnv envs(config, 4);
//   VectorEnv::Batch batch = ...;   // pointers to n-row buffers
//   envs.Reset(seed, batch);        // env i: episode seed seed + i
//   envs.Step(actions, batch);      // every env one step, in parallel
//
// Auto-reset, "next step" (Gymnasium ≥ 1.0 and EnvPool): the step that ends
// an env's episode returns its last observation with terminated/truncated
// set; the next Step() resets that env (its action is ignored) and returns
// the first observation of its next episode with reward 0 and both flags
// false. Env i's k-th episode after Reset(seed) uses seed seed + i + k·n, so
// every env sees its own episodes and a VectorEnv equals n single DroneEnvs
// reset with those seeds.
//
// Reset() and Step() block until every env is done; call them from one
// thread at a time (any thread). An exception thrown by an env (e.g. OpenGL)
// is rethrown by the call, after all envs have finished the step. Actions
// outside [0, kNumActions) throw std::invalid_argument before any env steps.
// The destructor joins the threads. Construction throws what a DroneEnv's
// construction throws.

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "trackgym/sim/drone_env.h"

namespace trackgym::sim {

class VectorEnv {
 public:
  // Row i of each buffer belongs to env i; any pointer may be null (not written).
  struct Batch {
    float* depth = nullptr;         // n × height × width, metres
    uint8_t* rgb = nullptr;         // n × height × width × 3
    float* vector = nullptr;        // n × VectorObservationSize(config)
    double* reward = nullptr;       // n
    bool* terminated = nullptr;     // n
    bool* truncated = nullptr;      // n
    uint8_t* termination = nullptr; // n, Termination
    int32_t* step = nullptr;        // n, steps taken in the episode
    double* episode_return = nullptr;
    double* distance = nullptr;     // m, agent to target
    double* heading_deg = nullptr;
    double* altitude_gap = nullptr;
  };

  VectorEnv(const EnvConfig& config, int num_envs);
  ~VectorEnv();
  VectorEnv(const VectorEnv&) = delete;
  VectorEnv& operator=(const VectorEnv&) = delete;

  void Reset(uint64_t seed, const Batch& out);
  void Step(const int* actions, const Batch& out);

  int size() const { return static_cast<int>(workers_.size()); }
  const EnvConfig& config() const { return config_; }

 private:
  struct Worker {
    std::thread thread;
    bool needs_reset = true;
    uint64_t episodes = 0;  // since the last Reset(seed)
    std::exception_ptr error;
  };

  void Serve(int index);
  void RunOnAll(const std::function<void(int, DroneEnv&)>& job);
  void ResetOne(int index, uint64_t seed, DroneEnv* env, const Batch& out);
  static void Write(const Observation& observation, int index, const EnvConfig& config, const Batch& out);
  static void WriteInfo(const StepInfo& info, int index, const Batch& out);

  EnvConfig config_;
  std::vector<Worker> workers_;
  std::mutex mu_;
  std::condition_variable work_ready_;
  std::condition_variable work_done_;
  std::function<void(int, DroneEnv&)> job_;  // guarded by mu_
  uint64_t generation_ = 0;                  // guarded by mu_; +1 per job
  int pending_ = 0;                          // guarded by mu_
  bool stopping_ = false;                    // guarded by mu_
  uint64_t seed_ = 0;
};

}  // namespace trackgym::sim
