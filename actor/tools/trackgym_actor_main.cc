// trackgym-actor: one simulator process of a training cluster. Runs the
// environment with its own copy of the Q-network (one LibTorch thread),
// epsilon-greedy; publishes fixed-length experience sequences and episode
// results; applies the newest weights the learner broadcasts and follows the
// curriculum level it publishes.
//
//   trackgym-actor --config run/config.yaml --actor-id 0 --num-actors 2
//                  [--discovery HOST:PORT] [--max-episodes N] [--set key=value]
//
// Stops on SIGINT/SIGTERM (after the current step) or after --max-episodes.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <torch/torch.h>

#include <chrono>
#include <optional>

#include "trackgym/actor/episode_runner.h"
#include "trackgym/policy/epsilon_schedule.h"
#include "trackgym/actor/run_seeds.h"
#include "trackgym/actor/weights_follower.h"
#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/process_status.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"
#include "trackgym/config/trackgym_config.h"
#include "trackgym/policy/weights_message.h"

namespace trackgym::actor {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

class ActorApp : public Application {
 public:
  ActorApp(const TrackGymConfig& config, int actor_id, int num_actors, int64_t max_episodes)
      : config_(config),
        actor_id_(actor_id),
        max_episodes_(max_episodes),
        instance_("actor-" + std::to_string(actor_id)),
        runner_(config, actor_id, ExplorationSeed(config.actor.seed, actor_id)),
        epsilon_(config.actor.epsilon_options(), actor_id, num_actors),
        participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-" + instance_, SecurityRole::kActor)),
        experience_(participant_),
        results_(participant_, topics::kEpisodeResults),
        status_(participant_, topics::kStatus),
        weights_(participant_, topics::kWeights, [](const msg::Weights& w) { return ValidateWeights(w); }, 2),
        curriculum_(participant_, topics::kCurriculum,
                    [](const msg::Curriculum& c) { return ValidateCurriculum(c); }, 4),
        level_(config.env.curriculum.level),
        // Unique across restarts of this actor id, so that the replay server
        // never mistakes frames of a new episode for stored ones.
        next_episode_id_(static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::seconds>(
                             std::chrono::system_clock::now().time_since_epoch())
                                                    .count())
                         << 24) {}

  int run() override {
    start_ = last_status_ = Clock::now();
    if (!WaitForFirstWeights()) {
      if (stop_.stopped()) return 0;
      spdlog::warn("{}: no weights within {} s; acting with its initial network", instance_,
                   config_.actor.wait_for_weights_s);
    }
    if (!WaitForReplayServer()) {
      if (stop_.stopped()) return 0;
      spdlog::warn("{}: no replay server acknowledges experience within {} s; publishing without flow control",
                   instance_, config_.actor.wait_for_weights_s);
    }
    const auto acting_start = Clock::now();
    while (!stop_.stopped() && (max_episodes_ == 0 || episodes_ < max_episodes_)) {
      if (!RunEpisode()) break;
    }
    const double acting_s = Seconds(Clock::now() - acting_start);
    PublishStatus();
    // The last sequences reach the server unless its rate limiter holds them back.
    (void)experience_.WaitForAcknowledgments(2s);
    spdlog::info("{}: {} episodes, {} env steps in {:.1f} s ({:.1f} env steps/s), {} sequences ({:.1f} s publishing), "
                 "weights version {} ({} applied)",
                 instance_, episodes_, runner_.env_steps(), acting_s,
                 static_cast<double>(runner_.env_steps()) / std::max(acting_s, 1e-9), sequences_, blocked_s_, followed_.version(),
                 weights_applied_);
    return 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  bool WaitForFirstWeights() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(config_.actor.wait_for_weights_s));
    while (!stop_.stopped() && Clock::now() < deadline) {
      if (ApplyNewestWeights(100ms)) return true;
    }
    return false;
  }

  // Experience written before the replay server's acknowledgements are heard
  // is not flow-controlled (a fast simulator wrote a hundred sequences in
  // the half second between the first weights and that match).
  bool WaitForReplayServer() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(config_.actor.wait_for_weights_s));
    while (!stop_.stopped() && Clock::now() < deadline) {
      if (experience_.WaitForAcknowledgingReader(100ms).ok()) return true;
    }
    return false;
  }

  // Applies the newest weights waiting (none: false, after `wait`).
  bool ApplyNewestWeights(std::chrono::milliseconds wait) {
    std::optional<msg::Weights> newest;
    msg::Weights w;
    if (weights_.Take(wait, &w).ok()) newest = std::move(w);
    while (weights_.Take(0ms, &w).ok()) newest = std::move(w);
    if (!newest || !followed_.IsNewer(newest->learner_incarnation(), newest->version())) return false;
    const uint64_t incarnation = newest->learner_incarnation();
    const uint64_t version = newest->version();
    const uint64_t published_ns = newest->publish_time_ns();
    const uint64_t newest_step = newest->learner_step();
    if (Status s = runner_.policy().LoadWeights(policy::FromWeightsMessage(std::move(*newest))); !s.ok()) {
      spdlog::error("{}: refused weights version {}: {}", instance_, version, s.ToString());
      return false;
    }
    if (followed_.IsAnotherLearner(incarnation)) {
      spdlog::info("{}: weights version {} of a new learner replace version {} of the previous one", instance_,
                   version, followed_.version());
    }
    weights_skipped_ += followed_.Applied(incarnation, version) ? 1 : 0;
    ++weights_applied_;
    weights_latency_ms_ = static_cast<double>(policy::SystemTimeNs() - published_ns) / 1e6;
    if (weights_applied_ == 1) {
      spdlog::info("{}: acting with weights version {} from update {}", instance_, version, newest_step);
    }
    spdlog::debug("{}: applied weights version {} ({:.1f} ms after publishing)", instance_, version,
                  weights_latency_ms_);
    return true;
  }

  void FollowCurriculum() {
    msg::Curriculum c;
    while (curriculum_.Take(0ms, &c).ok()) {
      if (static_cast<int>(c.level()) != level_) {
        spdlog::info("{}: curriculum level {} -> {}", instance_, level_, c.level());
        level_ = static_cast<int>(c.level());
      }
    }
  }

  // False when publishing stopped for good (shutdown).
  bool Publish(std::vector<msg::Sequence>&& sequences) {
    const auto start = Clock::now();
    for (auto& s : sequences) {
      while (true) {
        const Status status = experience_.Publish(s, 1000ms);
        if (status.ok()) break;
        if (stop_.stopped()) return false;
        if (status.code() != StatusCode::kTimeout) {
          spdlog::error("{}: {}", instance_, status.ToString());
          return false;
        }
      }
      ++sequences_;
    }
    blocked_s_ += Seconds(Clock::now() - start);
    return true;
  }

  bool RunEpisode() {
    FollowCurriculum();
    runner_.env().set_curriculum_level(level_);
    const uint64_t episode_id = next_episode_id_++;
    EpisodeHooks hooks;
    hooks.before_act = [this] {
      ApplyNewestWeights(0ms);
      return followed_.version();
    };
    hooks.publish = [this](std::vector<msg::Sequence>&& sequences) { return Publish(std::move(sequences)); };
    hooks.keep_going = [this] {
      if (Clock::now() - last_status_ >= std::chrono::duration<double>(config_.actor.status_period_s)) PublishStatus();
      return !stop_.stopped();
    };
    const std::optional<sim::StepResult> last =
        runner_.Run(episode_id, EpisodeSeed(config_.actor.seed, actor_id_, static_cast<uint64_t>(episodes_)),
                    epsilon_.Value(runner_.env_steps()), hooks);
    if (!last) return false;
    PublishResult(episode_id, *last);
    return true;
  }

  void PublishResult(uint64_t episode_id, const sim::StepResult& step) {
    ++episodes_;
    const bool success = step.info.termination == Termination::kIntercepted;
    successes_ += success ? 1 : 0;
    msg::EpisodeResult r;
    r.schema_version(msg::WIRE_SCHEMA_VERSION);
    r.actor_id(static_cast<uint32_t>(actor_id_));
    r.episode_id(episode_id);
    r.episode_return(step.info.episode_return);
    r.steps(static_cast<uint32_t>(step.info.step));
    r.success(success);
    r.termination(static_cast<uint8_t>(step.info.termination));
    r.weights_version(followed_.version());
    r.curriculum_level(static_cast<uint32_t>(runner_.env().curriculum_level()));
    if (Status s = results_.Write(r, 1000ms); !s.ok()) spdlog::warn("{}: episode result: {}", instance_, s.ToString());
  }

  void PublishStatus() {
    const auto now = Clock::now();
    const double period = Seconds(now - last_status_);
    const double steps_per_s = period > 0 ? static_cast<double>(runner_.env_steps() - status_steps_) / period : 0;
    last_status_ = now;
    status_steps_ = runner_.env_steps();
    const double steps = static_cast<double>(std::max<int64_t>(runner_.env_steps(), 1));
    const Counters counters{{"env_steps", static_cast<double>(runner_.env_steps())},
                            {"env_steps_per_s", steps_per_s},
                            {"episodes", static_cast<double>(episodes_)},
                            {"successes", static_cast<double>(successes_)},
                            {"sequences", static_cast<double>(sequences_)},
                            {"weights_version", static_cast<double>(followed_.version())},
                            {"weights_applied", static_cast<double>(weights_applied_)},
                            {"weights_skipped", static_cast<double>(weights_skipped_)},
                            {"weights_latency_ms", weights_latency_ms_},
                            {"epsilon", epsilon_.Value(runner_.env_steps())},
                            {"curriculum_level", static_cast<double>(level_)},
                            {"act_ms_per_step", 1000 * runner_.act_seconds() / steps},
                            {"env_ms_per_step", 1000 * runner_.env_seconds() / steps},
                            {"blocked_s", blocked_s_},
                            {"dropped_samples", static_cast<double>(weights_.counters().rejected +
                                                                    curriculum_.counters().rejected)}};
    (void)status_.Write(MakeProcessStatus("actor", instance_, Seconds(now - start_), counters), 500ms);
  }

  TrackGymConfig config_;
  int actor_id_;
  int64_t max_episodes_;
  std::string instance_;
  EpisodeRunner runner_;
  policy::EpsilonSchedule epsilon_;
  std::shared_ptr<DdsParticipant> participant_;
  ExperiencePublisher experience_;
  TopicWriter<msg::EpisodeResult> results_;
  TopicWriter<msg::ProcessStatus> status_;
  TopicReader<msg::Weights> weights_;
  TopicReader<msg::Curriculum> curriculum_;
  StopToken stop_;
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

}  // namespace
}  // namespace trackgym::actor

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::KeepFreedMemoryForReuse();
  std::string config_path, discovery;
  std::vector<std::string> overrides;
  int actor_id = 0, num_actors = 1;
  int64_t max_episodes = 0;
  CLI::App cli("TrackGym actor: simulator + local Q-network, publishing experience over DDS");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set env.scene.kind=complex");
  cli.add_option("--actor-id", actor_id, "this actor's index in [0, num-actors)")->check(CLI::NonNegativeNumber);
  cli.add_option("--num-actors", num_actors, "actors in the cluster (Ape-X epsilons)")->check(CLI::PositiveNumber);
  cli.add_option("--discovery", discovery, "HOST:PORT of a Fast DDS discovery server (transport.discovery_server)");
  cli.add_option("--max-episodes", max_episodes, "stop after this many episodes (0: until stopped)");
  CLI11_PARSE(cli, argc, argv);
  if (actor_id >= num_actors) {
    std::fprintf(stderr, "trackgym-actor: --actor-id %d must be below --num-actors %d\n", actor_id, num_actors);
    return 2;
  }
  return trackgym::RunMain("trackgym-actor", [&] {
    if (!discovery.empty()) overrides.push_back("transport.discovery_server=" + discovery);
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::TrackGymConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-actor-" + std::to_string(actor_id));
    torch::set_num_threads(1);
    trackgym::actor::ActorApp app(config, actor_id, num_actors, max_episodes);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
