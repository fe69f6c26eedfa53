#include "trackgym/actor/actor_service.h"

#include <spdlog/spdlog.h>

#include <optional>

#include "trackgym/actor/episode_level.h"
#include "trackgym/actor/episode_target.h"
#include "trackgym/actor/run_seeds.h"
#include "trackgym/common/process_status.h"
#include "trackgym/policy/weights_message.h"

namespace trackgym::actor {

namespace {

using namespace std::chrono_literals;

double Seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

std::chrono::steady_clock::duration SecondsDuration(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

uint64_t FirstEpisodeId() {
  const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::seconds>(since_epoch).count()) << 24;
}

}  // namespace

ActorService::ActorService(const EpisodeConfig& config, ActorServiceOptions options, ActorLink* link)
    : config_(config),
      options_(options),
      instance_("actor-" + std::to_string(options.actor_id)),
      link_(link),
      runner_(config, options.actor_id, ExplorationSeed(config.actor.seed, options.actor_id)),
      epsilon_(config.actor.epsilon_options(), options.actor_id, options.num_actors),
      level_(config.env.curriculum.level),
      next_episode_id_(FirstEpisodeId()) {}

int ActorService::Run(const StopToken& stop) {
  start_ = last_status_ = Clock::now();
  if (!WaitForFirstWeights(stop)) {
    if (stop.stopped()) return 0;
    spdlog::warn("{}: no weights within {} s; acting with its initial network", instance_,
                 config_.actor.wait_for_weights_s);
  }
  if (!WaitForReplayServer(stop)) {
    if (stop.stopped()) return 0;
    spdlog::warn("{}: no replay server acknowledges experience within {} s; publishing without flow control",
                 instance_, config_.actor.wait_for_weights_s);
  }
  const auto acting_start = Clock::now();
  while (!stop.stopped() && (options_.max_episodes == 0 || episodes_ < options_.max_episodes)) {
    if (!RunEpisode(stop)) break;
  }
  const double acting_s = Seconds(Clock::now() - acting_start);
  PublishStatus();
  // The last sequences reach the server unless its rate limiter holds them back.
  (void)link_->WaitForAcknowledgments(2s);
  spdlog::info("{}: {} episodes, {} env steps in {:.1f} s ({:.1f} env steps/s), {} sequences ({:.1f} s publishing), "
               "weights version {} ({} applied)",
               instance_, episodes_, runner_.env_steps(), acting_s,
               static_cast<double>(runner_.env_steps()) / std::max(acting_s, 1e-9), sequences_, blocked_s_,
               followed_.version(), weights_applied_);
  return 0;
}

bool ActorService::WaitForFirstWeights(const StopToken& stop) {
  const auto deadline = Clock::now() + SecondsDuration(config_.actor.wait_for_weights_s);
  while (!stop.stopped() && Clock::now() < deadline) {
    if (ApplyNewestWeights(100ms)) return true;
    MaybePublishStatus();
  }
  return false;
}

// Experience written before the replay server's acknowledgements are heard
// is not flow-controlled (a fast simulator wrote a hundred sequences in the
// half second between the first weights and that match).
bool ActorService::WaitForReplayServer(const StopToken& stop) {
  const auto deadline = Clock::now() + SecondsDuration(config_.actor.wait_for_weights_s);
  while (!stop.stopped() && Clock::now() < deadline) {
    if (link_->ReplayServerFound(100ms)) return true;
    MaybePublishStatus();
  }
  return false;
}

bool ActorService::ApplyNewestWeights(std::chrono::milliseconds wait) {
  std::optional<msg::Weights> newest;
  msg::Weights w;
  if (link_->TakeWeights(wait, &w).ok()) newest = std::move(w);
  while (link_->TakeWeights(0ms, &w).ok()) newest = std::move(w);
  if (!newest || !followed_.IsNewer(newest->learner_incarnation(), newest->version())) return false;
  const uint64_t incarnation = newest->learner_incarnation();
  const uint64_t version = newest->version();
  const uint64_t published_ns = newest->publish_time_ns();
  const uint64_t newest_step = newest->learner_step();
  if (Status s = runner_.LoadWeights(policy::FromWeightsMessage(std::move(*newest))); !s.ok()) {
    spdlog::error("{}: refused weights version {}: {}", instance_, version, s.ToString());
    return false;
  }
  if (followed_.IsAnotherLearner(incarnation)) {
    spdlog::info("{}: weights version {} of a new learner replace version {} of the previous one", instance_, version,
                 followed_.version());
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

void ActorService::FollowCurriculum() {
  msg::Curriculum c;
  while (link_->TakeCurriculum(&c)) {
    if (static_cast<int>(c.level()) != level_) {
      spdlog::info("{}: curriculum level {} -> {}", instance_, level_, c.level());
      level_ = static_cast<int>(c.level());
    }
  }
}

// False when publishing stopped for good (shutdown or a failing link).
bool ActorService::Publish(std::vector<msg::Sequence>&& sequences, const StopToken& stop) {
  const auto start = Clock::now();
  for (auto& s : sequences) {
    while (true) {
      const Status status = link_->PublishSequence(s, 1000ms);
      if (status.ok()) break;
      if (stop.stopped()) return false;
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

bool ActorService::RunEpisode(const StopToken& stop) {
  FollowCurriculum();
  const uint64_t episode_seed = EpisodeSeed(config_.actor.seed, options_.actor_id, static_cast<uint64_t>(episodes_));
  runner_.env().set_curriculum_level(EpisodeLevel(level_, config_.actor.lower_level_share, episode_seed));
  runner_.env().set_target_hovers(EpisodeTargetHovers(config_.actor.hovering_target_share, episode_seed));
  const uint64_t episode_id = next_episode_id_++;
  EpisodeHooks hooks;
  hooks.before_act = [this] {
    ApplyNewestWeights(0ms);
    return followed_.version();
  };
  hooks.publish = [this, &stop](std::vector<msg::Sequence>&& sequences) {
    return Publish(std::move(sequences), stop);
  };
  hooks.keep_going = [this, &stop] {
    MaybePublishStatus();
    return !stop.stopped();
  };
  const std::optional<sim::StepResult> last =
      runner_.Run(episode_id, episode_seed, epsilon_.Value(runner_.env_steps()), hooks);
  if (!last) return false;
  PublishResult(episode_id, *last);
  return true;
}

void ActorService::PublishResult(uint64_t episode_id, const sim::StepResult& step) {
  ++episodes_;
  const bool success = step.info.termination == Termination::kIntercepted;
  successes_ += success ? 1 : 0;
  msg::EpisodeResult r;
  r.schema_version(msg::EPISODE_RESULT_SCHEMA_VERSION);
  r.actor_id(static_cast<uint32_t>(options_.actor_id));
  r.episode_id(episode_id);
  r.episode_return(step.info.episode_return);
  r.steps(static_cast<uint32_t>(step.info.step));
  r.success(success);
  r.termination(static_cast<uint8_t>(step.info.termination));
  r.weights_version(followed_.version());
  r.curriculum_level(static_cast<uint32_t>(runner_.env().curriculum_level()));
  r.target_hovered(runner_.env().target_hovers());
  if (Status s = link_->PublishEpisodeResult(r); !s.ok()) {
    spdlog::warn("{}: episode result: {}", instance_, s.ToString());
  }
}

void ActorService::MaybePublishStatus() {
  if (Clock::now() - last_status_ >= SecondsDuration(config_.actor.status_period_s)) PublishStatus();
}

void ActorService::PublishStatus() {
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
                          {"dropped_samples", static_cast<double>(link_->rejected_samples())}};
  link_->PublishStatus(MakeProcessStatus("actor", instance_, Seconds(now - start_), counters));
}

}  // namespace trackgym::actor
