// ActorService over an in-process ActorLink: the newest weights of a learner
// and any of a new one, refused weights, the curriculum level, flow control
// holding sequences back, shutdown while held back, a failing link, the
// status heartbeat. Real ODE, OSMesa and LibTorch; no DDS.
#include "trackgym/actor/actor_service.h"

#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <thread>

#include "log_guard.h"
#include "tiny_config.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/policy/network_weights.h"
#include "trackgym/policy/q_network.h"
#include "trackgym/policy/weights_message.h"
#include "trackgym/run/run_config.h"

namespace trackgym::actor {
namespace {

using namespace std::chrono_literals;

// The cluster as an actor sees it, in memory: weights and curricula are
// handed over when the test feeds them (or a hook does, when an episode
// result arrives); everything sent is recorded.
class InProcessLink : public ActorLink {
 public:
  void Feed(msg::Weights weights) {
    std::lock_guard<std::mutex> lock(mu_);
    weights_.push_back(std::move(weights));
  }
  void Feed(msg::Curriculum curriculum) {
    std::lock_guard<std::mutex> lock(mu_);
    curricula_.push_back(std::move(curriculum));
  }
  // Called with each episode result, after it is recorded.
  std::function<void(const msg::EpisodeResult&)> on_result = [](const msg::EpisodeResult&) {};
  // What PublishSequence answers; Ok records the sequence.
  std::function<Status()> publish_answer = [] { return Status::Ok(); };
  bool replay_server = true;

  bool ReplayServerFound(std::chrono::milliseconds timeout) override {
    if (!replay_server) std::this_thread::sleep_for(timeout);
    return replay_server;
  }
  Status PublishSequence(const msg::Sequence& sequence, std::chrono::milliseconds) override {
    Status answer = publish_answer();
    std::lock_guard<std::mutex> lock(mu_);
    ++publish_calls_;
    if (answer.ok()) sequences_.push_back(sequence);
    return answer;
  }
  Status WaitForAcknowledgments(std::chrono::milliseconds) override { return Status::Ok(); }
  Status TakeWeights(std::chrono::milliseconds timeout, msg::Weights* weights) override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!weights_.empty()) {
        *weights = std::move(weights_.front());
        weights_.pop_front();
        return Status::Ok();
      }
    }
    std::this_thread::sleep_for(timeout);
    return Status::Timeout("no weights");
  }
  bool TakeCurriculum(msg::Curriculum* curriculum) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (curricula_.empty()) return false;
    *curriculum = std::move(curricula_.front());
    curricula_.pop_front();
    return true;
  }
  Status PublishEpisodeResult(const msg::EpisodeResult& result) override {
    {
      std::lock_guard<std::mutex> lock(mu_);
      results_.push_back(result);
    }
    on_result(result);
    return Status::Ok();
  }
  void PublishStatus(const msg::ProcessStatus& status) override {
    std::lock_guard<std::mutex> lock(mu_);
    statuses_.push_back(status);
  }
  uint64_t rejected_samples() const override { return 0; }

  std::vector<msg::Sequence> sequences() const { return Copy(sequences_); }
  std::vector<msg::EpisodeResult> results() const { return Copy(results_); }
  std::vector<msg::ProcessStatus> statuses() const { return Copy(statuses_); }
  int publish_calls() const {
    std::lock_guard<std::mutex> lock(mu_);
    return publish_calls_;
  }

 private:
  template <typename M> std::vector<M> Copy(const std::vector<M>& sent) const {
    std::lock_guard<std::mutex> lock(mu_);
    return sent;
  }

  mutable std::mutex mu_;
  std::deque<msg::Weights> weights_;
  std::deque<msg::Curriculum> curricula_;
  std::vector<msg::Sequence> sequences_;
  std::vector<msg::EpisodeResult> results_;
  std::vector<msg::ProcessStatus> statuses_;
  int publish_calls_ = 0;
};

run::RunConfig TinyConfig() {
  run::RunConfig c = testing::TinyConfig();
  c.actor.wait_for_weights_s = 0.3;
  c.actor.status_period_s = 0.05;
  c.Validate();
  return c;
}

msg::Weights WeightsOf(const policy::ModelConfig& model, uint64_t incarnation, uint64_t version) {
  const policy::QNetwork network(model);
  msg::Weights w = policy::ToWeightsMessage(policy::ExportWeights(network), version, 10 * version);
  w.learner_incarnation(incarnation);
  return w;
}

msg::Curriculum Level(uint32_t level) {
  msg::Curriculum c;
  c.schema_version(msg::WIRE_SCHEMA_VERSION);
  c.level(level);
  return c;
}

double Counter(const msg::ProcessStatus& status, const std::string& name) {
  for (const msg::Counter& c : status.counters()) {
    if (c.name() == name) return c.value();
  }
  ADD_FAILURE() << "no counter " << name;
  return -1;
}

ActorServiceOptions Options(int actor_id, int num_actors, int64_t max_episodes) {
  ActorServiceOptions options;
  options.actor_id = actor_id;
  options.num_actors = num_actors;
  options.max_episodes = max_episodes;
  return options;
}

class ActorServiceTest : public testing::TrackGymTest {
 protected:
  static void RunToTheEnd(ActorService& service) {
    StopToken stop;
    EXPECT_EQ(service.Run(stop), 0);
  }
};

TEST_F(ActorServiceTest, PlaysItsEpisodesWithTheNewestWeightsAndReportsEach) {
  const run::RunConfig config = TinyConfig();
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 3));
  link.Feed(WeightsOf(ActingModel(config), 7, 5));
  ActorService service(run::EpisodeSections(config), Options(1, 2, 3), &link);
  RunToTheEnd(service);

  const auto results = link.results();
  ASSERT_EQ(results.size(), 3u);
  std::set<uint64_t> episode_ids;
  int steps = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    EXPECT_TRUE(ValidateEpisodeResult(results[i]).ok());
    EXPECT_EQ(results[i].actor_id(), 1u);
    EXPECT_EQ(results[i].weights_version(), 5u) << "the newest of the weights waiting";
    if (i > 0) {
      EXPECT_EQ(results[i].episode_id(), results[i - 1].episode_id() + 1);
    }
    episode_ids.insert(results[i].episode_id());
    steps += static_cast<int>(results[i].steps());
  }
  const auto sequences = link.sequences();
  ASSERT_FALSE(sequences.empty());
  int ending = 0;
  for (const auto& s : sequences) {
    EXPECT_TRUE(ValidateSequence(s).ok());
    EXPECT_EQ(s.actor_id(), 1u);
    EXPECT_EQ(s.weights_version(), 5u);
    EXPECT_TRUE(episode_ids.count(s.episode_id())) << "a sequence of an episode that was not reported";
    ending += s.step_end().back() != 0 ? 1 : 0;
  }
  EXPECT_EQ(ending, 3) << "each episode's end is sent";

  const auto statuses = link.statuses();
  ASSERT_FALSE(statuses.empty());
  const msg::ProcessStatus& last = statuses.back();
  EXPECT_EQ(last.role(), "actor");
  EXPECT_EQ(last.instance(), "actor-1");
  EXPECT_EQ(Counter(last, "episodes"), 3);
  EXPECT_EQ(Counter(last, "env_steps"), steps);
  EXPECT_EQ(Counter(last, "sequences"), static_cast<double>(sequences.size()));
  EXPECT_EQ(Counter(last, "weights_version"), 5);
  EXPECT_EQ(Counter(last, "weights_applied"), 1);
  EXPECT_EQ(service.episodes(), 3);
}

// Within one learner only a higher version replaces the weights acted with;
// a restarted learner's versions start lower and replace them all the same.
TEST_F(ActorServiceTest, IgnoresOlderWeightsOfItsLearnerAndTakesAnyOfANewOne) {
  const run::RunConfig config = TinyConfig();
  const policy::ModelConfig model = ActingModel(config);
  InProcessLink link;
  link.Feed(WeightsOf(model, 7, 5));
  link.on_result = [&](const msg::EpisodeResult& r) {
    if (r.weights_version() == 5 && link.results().size() == 1) link.Feed(WeightsOf(model, 7, 4));
    if (link.results().size() == 2) link.Feed(WeightsOf(model, 8, 2));
  };
  ActorService service(run::EpisodeSections(config), Options(0, 1, 3), &link);
  RunToTheEnd(service);

  const auto results = link.results();
  ASSERT_EQ(results.size(), 3u);
  EXPECT_EQ(results[0].weights_version(), 5u);
  EXPECT_EQ(results[1].weights_version(), 5u) << "version 4 of the same learner is older";
  EXPECT_EQ(results[2].weights_version(), 2u) << "version 2 of a new learner replaces version 5";
  EXPECT_EQ(service.weights_version(), 2u);
}

TEST_F(ActorServiceTest, RefusesWeightsThatDoNotFitItsNetworkAndActsWithoutThem) {
  ExpectLogContaining("refused weights version 9");
  ExpectLogContaining("no weights within");
  ExpectLogContaining("no replay server acknowledges experience");
  const run::RunConfig config = TinyConfig();
  policy::ModelConfig other = ActingModel(config);
  other.lstm_size = 8;
  InProcessLink link;
  link.replay_server = false;
  link.Feed(WeightsOf(other, 7, 9));
  ActorService service(run::EpisodeSections(config), Options(0, 1, 1), &link);
  RunToTheEnd(service);

  const auto results = link.results();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].weights_version(), 0u) << "acted with its initial network";
  EXPECT_FALSE(link.sequences().empty());
  // 0.6 s of waiting with a status every 0.05 s: the launcher hears the
  // actor before its first step.
  int waiting = 0;
  for (const auto& status : link.statuses()) waiting += Counter(status, "env_steps") == 0 ? 1 : 0;
  EXPECT_GE(waiting, 5);
}

TEST_F(ActorServiceTest, PlaysEachEpisodeAtTheCurriculumLevelPublishedBeforeIt) {
  const run::RunConfig config = TinyConfig();
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 1));
  link.Feed(Level(2));
  link.on_result = [&](const msg::EpisodeResult&) {
    if (link.results().size() == 1) link.Feed(Level(1));
  };
  ActorService service(run::EpisodeSections(config), Options(0, 1, 2), &link);
  RunToTheEnd(service);

  const auto results = link.results();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0].curriculum_level(), 2u);
  EXPECT_EQ(results[1].curriculum_level(), 1u);
  EXPECT_EQ(service.curriculum_level(), 1);
}

// Rehearsal: the episodes of lower_level_share are played (and reported) at
// easier levels, while the actor follows the curriculum's level.
TEST_F(ActorServiceTest, EpisodesOfTheLowerLevelShareArePlayedAtEasierLevels) {
  run::RunConfig config = TinyConfig();
  config.actor.lower_level_share = 1.0;
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 1));
  link.Feed(Level(2));
  ActorService service(run::EpisodeSections(config), Options(0, 1, 3), &link);
  RunToTheEnd(service);

  const auto results = link.results();
  ASSERT_EQ(results.size(), 3u);
  for (const auto& r : results) EXPECT_LT(r.curriculum_level(), 2u);
  EXPECT_EQ(service.curriculum_level(), 2);
}

// With hovering_target_share 1 a moving target's episodes are played as if it stood still: the same episodes
// as at speed 0, which differ from the moving target's; their results say the target was held.
TEST_F(ActorServiceTest, EpisodesOfTheHoveringTargetShareHoldTheTargetAtItsStart) {
  const msg::Weights weights = WeightsOf(ActingModel(TinyConfig()), 7, 1);  // one draw of the initial weights
  struct Played {
    std::vector<std::pair<double, uint32_t>> episodes;  // return, steps
    int held = 0;
  };
  const auto play = [&weights](double speed, double share) {
    run::RunConfig config = TinyConfig();
    config.env.target.behavior = "random_waypoints";
    config.env.target.speed = speed;
    config.actor.hovering_target_share = share;
    InProcessLink link;
    link.Feed(weights);
    ActorService service(run::EpisodeSections(config), Options(0, 1, 3), &link);
    StopToken stop;
    EXPECT_EQ(service.Run(stop), 0);
    Played played;
    for (const auto& r : link.results()) {
      played.episodes.emplace_back(r.episode_return(), r.steps());
      played.held += r.target_hovered() ? 1 : 0;
    }
    return played;
  };
  const Played standing = play(0.0, 0.0);
  ASSERT_EQ(standing.episodes.size(), 3u);
  EXPECT_EQ(standing.held, 0);
  const Played held = play(2.0, 1.0);
  EXPECT_EQ(held.episodes, standing.episodes);
  EXPECT_EQ(held.held, 3);
  const Played moving = play(2.0, 0.0);
  EXPECT_NE(moving.episodes, standing.episodes) << "the target's motion shows in these episodes";
  EXPECT_EQ(moving.held, 0);
}

// The replay server's flow control answers kTimeout while it has no room:
// the sequence is offered again, never dropped.
TEST_F(ActorServiceTest, OffersASequenceAgainWhileFlowControlHoldsItBack) {
  const run::RunConfig config = TinyConfig();
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 1));
  int calls = 0;
  link.publish_answer = [&] { return ++calls % 3 != 0 ? Status::Timeout("no room") : Status::Ok(); };
  ActorService service(run::EpisodeSections(config), Options(0, 1, 2), &link);
  RunToTheEnd(service);

  const auto sequences = link.sequences();
  ASSERT_FALSE(sequences.empty());
  EXPECT_EQ(link.publish_calls(), 3 * static_cast<int>(sequences.size()));
  int ending = 0;
  for (const auto& s : sequences) ending += s.step_end().back() != 0 ? 1 : 0;
  EXPECT_EQ(ending, 2);
  EXPECT_EQ(link.results().size(), 2u);
}

TEST_F(ActorServiceTest, StopsWhileHeldBackAndDropsTheUnfinishedEpisode) {
  const run::RunConfig config = TinyConfig();
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 1));
  link.publish_answer = [] {
    std::this_thread::sleep_for(20ms);
    return Status::Timeout("no room");
  };
  ActorService service(run::EpisodeSections(config), Options(0, 1, 0), &link);
  StopToken stop;
  int exit_code = -1;
  std::thread runner([&] { exit_code = service.Run(stop); });
  while (link.publish_calls() == 0) std::this_thread::sleep_for(5ms);
  const auto stop_time = std::chrono::steady_clock::now();
  stop.Stop();
  runner.join();
  EXPECT_EQ(exit_code, 0);
  EXPECT_LT(std::chrono::steady_clock::now() - stop_time, 1s);
  EXPECT_TRUE(link.results().empty()) << "an episode cut short is not reported";
  EXPECT_TRUE(link.sequences().empty());
}

TEST_F(ActorServiceTest, AFailingLinkEndsTheRunWithoutReportingTheEpisode) {
  ExpectLogContaining("the writer is gone");
  const run::RunConfig config = TinyConfig();
  InProcessLink link;
  link.Feed(WeightsOf(ActingModel(config), 7, 1));
  link.publish_answer = [] { return Status::Internal("the writer is gone"); };
  ActorService service(run::EpisodeSections(config), Options(0, 1, 5), &link);
  RunToTheEnd(service);
  EXPECT_EQ(link.publish_calls(), 1);
  EXPECT_TRUE(link.results().empty());
  EXPECT_EQ(service.episodes(), 0);
}

}  // namespace
}  // namespace trackgym::actor
