#pragma once
// ActorService: the loop of one actor of a cluster, over an ActorLink.
//  - before the first episode, waits up to actor.wait_for_weights_s for the
//    learner's weights and then as long again for a replay server that
//    acknowledges experience; without either it warns and goes on (initial
//    network, no flow control);
//  - plays episodes (EpisodeRunner) with ε from its Ape-X schedule, each
//    seeded from actor.seed, the actor id and the episode count
//    (run_seeds.h), at the newest curriculum level published or, for
//    actor.lower_level_share of them, an easier one (episode_level.h), and
//    for actor.hovering_target_share of them with the target hovering
//    (episode_target.h);
//  - before every action applies the newest weights waiting, if newer than
//    the ones it acts with (WeightsFollower: versions within one learner
//    incarnation, any version of a new learner); weights that do not fit the
//    network are logged and refused;
//  - sends each completed sequence, waiting while the replay server's flow
//    control holds it back, and each finished episode's result;
//  - every actor.status_period_s a status heartbeat (ProcessStatus counters:
//    env steps and their rate, episodes, successes, sequences, weights
//    version/applied/skipped/latency, ε, curriculum level, ms per step in the
//    network and in the env, seconds held back, dropped samples), also
//    while it waits for weights or the replay server.
// Episode ids are unique across restarts of an actor id (they start from the
// wall clock), so the replay server never mistakes a new episode's frames for
// stored ones. Run() blocks until `stop` (after the current step; the
// unfinished episode is dropped) or options.max_episodes; call it once, from
// one thread. Construction throws on a config the env or network refuses.

#include <chrono>
#include <cstdint>
#include <string>

#include "trackgym/actor/actor_link.h"
#include "trackgym/actor/episode_runner.h"
#include "trackgym/actor/weights_follower.h"
#include "trackgym/common/application.h"
#include "trackgym/policy/epsilon_schedule.h"

namespace trackgym::actor {

struct ActorServiceOptions {
  int actor_id = 0;
  int num_actors = 1;        // for the Ape-X ε of this actor
  int64_t max_episodes = 0;  // 0: until stopped
};

class ActorService {
 public:
  ActorService(const EpisodeConfig& config, ActorServiceOptions options, ActorLink* link);

  // Returns the process exit code (0).
  int Run(const StopToken& stop);

  const std::string& instance() const { return instance_; }  // "actor-<id>"
  int64_t episodes() const { return episodes_; }
  uint64_t weights_version() const { return followed_.version(); }
  int curriculum_level() const { return level_; }

 private:
  using Clock = std::chrono::steady_clock;

  bool WaitForFirstWeights(const StopToken& stop);
  bool WaitForReplayServer(const StopToken& stop);
  bool ApplyNewestWeights(std::chrono::milliseconds wait);
  void FollowCurriculum();
  bool Publish(std::vector<msg::Sequence>&& sequences, const StopToken& stop);
  bool RunEpisode(const StopToken& stop);
  void PublishResult(uint64_t episode_id, const sim::StepResult& step);
  void MaybePublishStatus();  // when a status period has passed
  void PublishStatus();

  EpisodeConfig config_;
  ActorServiceOptions options_;
  std::string instance_;
  ActorLink* link_;
  EpisodeRunner runner_;
  policy::EpsilonSchedule epsilon_;
  int level_;
  uint64_t next_episode_id_;
  WeightsFollower followed_;  // which weights are newer than the ones acted with
  uint64_t weights_applied_ = 0;
  uint64_t weights_skipped_ = 0;
  double weights_latency_ms_ = 0;
  int64_t status_steps_ = 0;
  int64_t episodes_ = 0;
  int64_t successes_ = 0;
  int64_t sequences_ = 0;
  double blocked_s_ = 0;
  Clock::time_point start_, last_status_;
};

}  // namespace trackgym::actor
