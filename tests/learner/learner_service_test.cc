// LearnerService over an in-process LearnerLink: credits and re-requests,
// priorities under the batch's keys, the weights cadence and versions,
// episode results, marks and limits, resuming, what is dropped.
#include "trackgym/learner/learner_service.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "log_guard.h"
#include "sample_messages.h"
#include "text_file.h"
#include "trackgym/learner/r2d2_learner.h"
#include "trackgym/learner/training_state.h"
#include "trackgym/policy/network_weights.h"
#include "trackgym/policy/weights_message.h"
#include "trackgym/run/run_config.h"

namespace trackgym::learner {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

// The cluster as the learner sees it, in memory: batches and episode results
// are handed over when the test feeds them; everything sent is recorded.
class InProcessLink : public LearnerLink {
 public:
  void Feed(msg::SampleBatch batch) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      batches_.push_back(std::move(batch));
    }
    cv_.notify_all();
  }
  void Feed(msg::EpisodeResult result) {
    std::lock_guard<std::mutex> lock(mu_);
    results_.push_back(std::move(result));
  }

  bool ReplayServerFound(std::chrono::milliseconds) override { return true; }
  Status RequestBatches(const msg::SampleRequest& request) override { return Record(&requests_, request); }
  Status TakeBatch(std::chrono::milliseconds timeout, msg::SampleBatch* batch) override {
    std::unique_lock<std::mutex> lock(mu_);
    if (!cv_.wait_for(lock, timeout, [&] { return !batches_.empty(); })) return Status::Timeout("no batch");
    *batch = std::move(batches_.front());
    batches_.pop_front();
    return Status::Ok();
  }
  Status SendPriorities(const msg::PriorityUpdate& update) override { return Record(&priorities_, update); }
  Status PublishWeights(const msg::Weights& weights) override { return Record(&weights_, weights); }
  bool TakeEpisodeResult(msg::EpisodeResult* result) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (results_.empty()) return false;
    *result = std::move(results_.front());
    results_.pop_front();
    return true;
  }
  Status PublishCurriculum(const msg::Curriculum& curriculum) override { return Record(&curricula_, curriculum); }
  void PublishStatus(const msg::ProcessStatus& status) override { (void)Record(&statuses_, status); }
  uint64_t rejected_batches() const override { return 0; }
  uint64_t rejected_results() const override { return 0; }

  std::vector<msg::SampleRequest> requests() const { return Copy(requests_); }
  std::vector<msg::PriorityUpdate> priorities() const { return Copy(priorities_); }
  std::vector<msg::Weights> weights() const { return Copy(weights_); }
  std::vector<msg::Curriculum> curricula() const { return Copy(curricula_); }

 private:
  template <typename M> Status Record(std::vector<M>* sent, const M& message) {
    std::lock_guard<std::mutex> lock(mu_);
    sent->push_back(message);
    return Status::Ok();
  }
  template <typename M> std::vector<M> Copy(const std::vector<M>& sent) const {
    std::lock_guard<std::mutex> lock(mu_);
    return sent;
  }

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<msg::SampleBatch> batches_;
  std::deque<msg::EpisodeResult> results_;
  std::vector<msg::SampleRequest> requests_;
  std::vector<msg::PriorityUpdate> priorities_;
  std::vector<msg::Weights> weights_;
  std::vector<msg::Curriculum> curricula_;
  std::vector<msg::ProcessStatus> statuses_;
};

// The network the sample sequences of sample_messages.h fit
// (tests/data/sample_model.yaml).
run::RunConfig SampleModelConfig() {
  run::RunConfig c;
  c.model.height = 12;
  c.model.width = 16;
  c.model.conv_channels = {8, 16, 16};
  c.model.conv_kernels = {3, 3, 3};
  c.model.conv_strides = {1, 1, 1};
  c.model.fc_size = 32;
  c.model.lstm_size = 16;
  c.actor.sequence_length = 8;
  c.learner.burn_in = 2;
  c.learner.threads = 1;
  c.training.batch_size = 4;
  c.training.prefetch_batches = 3;
  c.training.weights_period = 1;
  c.training.status_period_s = 0.05;
  c.training.checkpoint_period_s = 3600;
  return c;
}

msg::SampleBatch BatchForTheLearner(uint64_t index) {
  msg::SampleBatch batch = testing::MakeSampleBatch(7, index);
  batch.learner_id(LearnerService::kLearnerId);
  return batch;
}

msg::EpisodeResult Episode(uint64_t id, bool success) {
  msg::EpisodeResult r = testing::MakeEpisodeResult(3, id);
  r.success(success);
  r.curriculum_level(0);
  r.target_hovered(false);
  return r;
}

class LearnerServiceTest : public testing::TrackGymTest {
 protected:
  // Runs `service` on a thread and stops it after `duration`.
  static void RunFor(LearnerService& service, std::chrono::milliseconds duration) {
    StopToken stop;
    std::thread runner([&] { EXPECT_EQ(service.Run(stop), 0); });
    std::this_thread::sleep_for(duration);
    stop.Stop();
    runner.join();
  }
  static void RunToTheEnd(LearnerService& service) {
    StopToken never;
    EXPECT_EQ(service.Run(never), 0);
  }

  testing::TempDir dir_;
};

TEST_F(LearnerServiceTest, CreditsArePrefetchedRefilledPerBatchAndAskedForAgainWhenBatchesStop) {
  InProcessLink link;
  LearnerService service(run::LearnerSections(SampleModelConfig()), dir_.path(), false, &link, {20ms, 400ms});
  link.Feed(BatchForTheLearner(0));
  link.Feed(BatchForTheLearner(1));
  RunFor(service, 1500ms);

  const auto requests = link.requests();
  ASSERT_GE(requests.size(), 4u);
  EXPECT_EQ(requests[0].credits(), 3u) << "the prefetch, at start";
  EXPECT_EQ(requests[1].credits(), 1u) << "one per batch received";
  EXPECT_EQ(requests[2].credits(), 1u);
  EXPECT_EQ(requests[3].credits(), 3u) << "no batch for 400 ms: the full prefetch again";
  for (size_t i = 0; i < requests.size(); ++i) {
    EXPECT_EQ(requests[i].learner_id(), LearnerService::kLearnerId);
    EXPECT_EQ(requests[i].batch_size(), 4u);
    if (i > 0) {
      EXPECT_GT(requests[i].request_id(), requests[i - 1].request_id());
    }
  }
  // 1.5 s at one re-request per 0.4 s of silence: a few, not one per wait.
  EXPECT_LE(requests.size(), 3u + 4u);
}

TEST_F(LearnerServiceTest, EachBatchIsLearnedAndItsPrioritiesGoBackUnderItsKeys) {
  run::RunConfig config = SampleModelConfig();
  config.training.max_updates = 2;
  InProcessLink link;
  LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
  const msg::SampleBatch first = BatchForTheLearner(0), second = BatchForTheLearner(1);
  link.Feed(first);
  link.Feed(second);
  RunToTheEnd(service);

  EXPECT_EQ(service.learner().updates(), 2);
  const auto priorities = link.priorities();
  ASSERT_EQ(priorities.size(), 2u);
  EXPECT_EQ(priorities[0].keys(), first.keys());
  EXPECT_EQ(priorities[1].keys(), second.keys());
  for (const auto& update : priorities) {
    EXPECT_EQ(update.learner_id(), LearnerService::kLearnerId);
    ASSERT_EQ(update.priorities().size(), update.keys().size());
    for (double p : update.priorities()) {
      EXPECT_TRUE(std::isfinite(p));
      EXPECT_GE(p, 0);
    }
  }
  EXPECT_TRUE(fs::exists(dir_.path() + "/checkpoints/checkpoint-2/MANIFEST")) << "a checkpoint at the end";
}

TEST_F(LearnerServiceTest, WeightsGoOutAtStartEveryPeriodAndAtTheEndVersionedUpdatesPlusOne) {
  run::RunConfig config = SampleModelConfig();
  config.training.max_updates = 4;
  config.training.weights_period = 2;
  InProcessLink link;
  LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
  for (uint64_t i = 0; i < 4; ++i) link.Feed(BatchForTheLearner(i));
  RunToTheEnd(service);

  const auto weights = link.weights();
  std::vector<uint64_t> versions;
  for (const auto& w : weights) versions.push_back(w.version());
  EXPECT_EQ(versions, (std::vector<uint64_t>{1, 3, 5, 5})) << "start, updates 2 and 4, the end";
  for (const auto& w : weights) {
    EXPECT_EQ(w.learner_incarnation(), weights[0].learner_incarnation());
    EXPECT_EQ(w.learner_step() + 1, w.version());
  }
  msg::Weights last = weights.back();
  EXPECT_EQ(policy::FromWeightsMessage(std::move(last)).bytes,
            policy::ExportWeights(service.learner().online()).bytes)
      << "the last broadcast is the trained network";
}

TEST_F(LearnerServiceTest, BatchesForAnotherLearnerAreIgnoredAndOnesThatDoNotFitAreCountedAndDropped) {
  run::RunConfig config = SampleModelConfig();
  config.training.max_updates = 1;
  InProcessLink link;
  LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
  msg::SampleBatch other = BatchForTheLearner(0);
  other.learner_id("another-learner");
  link.Feed(other);
  msg::SampleBatch misfit = BatchForTheLearner(1);
  testing::SequenceShape wrong;
  wrong.height = 10;
  misfit.sequences()[0] = testing::MakeSequence(7, 99, wrong);
  link.Feed(misfit);
  const msg::SampleBatch good = BatchForTheLearner(2);
  link.Feed(good);
  ExpectLogContaining("dropped a batch");
  RunToTheEnd(service);

  EXPECT_EQ(service.learner().updates(), 1);
  EXPECT_EQ(service.bad_batches(), 1u);
  const auto priorities = link.priorities();
  ASSERT_EQ(priorities.size(), 1u) << "only the batch that was learned gets priorities";
  EXPECT_EQ(priorities[0].keys(), good.keys());
}

TEST_F(LearnerServiceTest, EpisodeResultsAreRecordedRaiseTheCurriculumMarkCheckpointsAndEndTheRun) {
  run::RunConfig config = SampleModelConfig();
  config.env.curriculum.max_level = 2;
  config.training.curriculum.window = 4;
  config.training.curriculum.success_threshold = 0.7;
  config.training.max_episodes = 6;
  config.training.checkpoint_at_episodes = {3};
  InProcessLink link;
  LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
  for (uint64_t i = 0; i < 6; ++i) link.Feed(Episode(i, true));
  RunToTheEnd(service);

  EXPECT_EQ(service.episodes(), 6);
  const auto curricula = link.curricula();
  ASSERT_GE(curricula.size(), 2u);
  EXPECT_EQ(curricula.front().level(), 0u) << "published at start";
  EXPECT_EQ(curricula.back().level(), 1u) << "4 of 4 successes pass 0.7";
  EXPECT_TRUE(fs::exists(dir_.path() + "/marks/episodes-3/MANIFEST"));
  const std::string csv = testing::ReadTextFile(dir_.path() + "/episodes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6) << csv;
}

TEST_F(LearnerServiceTest, HeldTargetEpisodesAreMarkedInTheEpisodesFileAndDoNotRaiseTheCurriculum) {
  run::RunConfig config = SampleModelConfig();
  config.env.curriculum.max_level = 2;
  config.training.curriculum.window = 2;
  config.training.curriculum.success_threshold = 0.5;
  config.training.max_episodes = 4;
  InProcessLink link;
  LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
  for (uint64_t i = 0; i < 3; ++i) {
    msg::EpisodeResult held = Episode(i, true);
    held.target_hovered(true);
    link.Feed(held);
  }
  link.Feed(Episode(3, false));
  RunToTheEnd(service);

  EXPECT_EQ(service.episodes(), 4);
  EXPECT_EQ(link.curricula().back().level(), 0u) << "three successes over a held target are not the task's";
  const std::string csv = testing::ReadTextFile(dir_.path() + "/episodes.csv");
  EXPECT_NE(csv.find(",target_hovered\n"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4) << csv;
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  for (const char* last_cell : {",1", ",1", ",1", ",0"}) {
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(line.substr(line.rfind(',')), last_cell) << line;
  }
}

TEST_F(LearnerServiceTest, AResumedServiceContinuesFromItsCheckpointEpisodesAndCurriculum) {
  run::RunConfig config = SampleModelConfig();
  config.env.curriculum.max_level = 2;
  config.training.curriculum.window = 2;
  config.training.max_updates = 2;
  {
    InProcessLink link;
    LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
    for (uint64_t i = 0; i < 3; ++i) link.Feed(Episode(i, true));
    link.Feed(BatchForTheLearner(0));
    link.Feed(BatchForTheLearner(1));
    RunToTheEnd(service);
    ASSERT_EQ(service.learner().updates(), 2);
  }
  config.training.max_updates = 3;
  InProcessLink link;
  LearnerService resumed(run::LearnerSections(config), dir_.path(), true, &link);
  EXPECT_EQ(resumed.learner().updates(), 2);
  EXPECT_EQ(resumed.episodes(), 3);
  link.Feed(BatchForTheLearner(2));
  RunToTheEnd(resumed);
  EXPECT_EQ(resumed.learner().updates(), 3);
  ASSERT_FALSE(link.weights().empty());
  EXPECT_EQ(link.weights().front().version(), 3u) << "the resumed network's version, before any update here";
  ASSERT_FALSE(link.curricula().empty());
  EXPECT_EQ(link.curricula().front().level(), 1u) << "the level reached before the restart";
}

TEST_F(LearnerServiceTest, TheTrainingTimeIsSummedOverResumes) {
  run::RunConfig config = SampleModelConfig();
  TrainingState first;
  {
    InProcessLink link;
    LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
    link.Feed(BatchForTheLearner(0));
    RunFor(service, 400ms);
    ASSERT_EQ(service.learner().updates(), 1);
    ASSERT_TRUE(ReadTrainingState(dir_.path(), &first).ok());
  }
  EXPECT_GE(first.train_seconds, 0.4);
  EXPECT_LT(first.train_seconds, 60) << "seconds of this run, not of a clock's epoch";
  InProcessLink link;
  LearnerService resumed(run::LearnerSections(config), dir_.path(), true, &link);
  link.Feed(BatchForTheLearner(1));
  RunFor(resumed, 400ms);
  TrainingState second;
  ASSERT_TRUE(ReadTrainingState(dir_.path(), &second).ok());
  EXPECT_GE(second.train_seconds, first.train_seconds + 0.4);
  EXPECT_LT(second.train_seconds, first.train_seconds + 60);
}

// A run killed after its last checkpoint had recorded episodes whose learning was lost; its resume counts on
// from the checkpoint, so those rows go and row N stays the run's episode N. Without a checkpoint to resume the
// run starts over, and so does the file.
TEST_F(LearnerServiceTest, AResumeDropsTheEpisodeRowsPastWhatItResumesFrom) {
  ExpectLogContaining("dropped the last 2 rows");
  ExpectLogContaining("dropped the last 3 rows");
  ExpectLogContaining("no checkpoint");
  run::RunConfig config = SampleModelConfig();
  {
    InProcessLink link;
    LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
    for (uint64_t i = 0; i < 3; ++i) link.Feed(Episode(i, true));
    link.Feed(BatchForTheLearner(0));
    RunFor(service, 400ms);
    ASSERT_EQ(service.learner().updates(), 1);
    ASSERT_EQ(service.episodes(), 3);
  }
  const std::string path = dir_.path() + "/episodes.csv";
  const std::string counted = testing::ReadTextFile(path);
  ASSERT_EQ(std::count(counted.begin(), counted.end(), '\n'), 1 + 3) << counted;
  std::ofstream(path, std::ios::app) << "9.5,1,77,-3,15,0,collision,0,2,0\n9.9,1,78,-3,15,0,collision,0,2,0\n";
  {
    InProcessLink link;
    LearnerService resumed(run::LearnerSections(config), dir_.path(), true, &link);
    EXPECT_EQ(resumed.episodes(), 3);
    EXPECT_EQ(testing::ReadTextFile(path), counted);
  }
  fs::remove_all(dir_.path() + "/checkpoints");
  InProcessLink link;
  LearnerService fresh(run::LearnerSections(config), dir_.path(), true, &link);
  EXPECT_EQ(fresh.episodes(), 0);
  EXPECT_EQ(testing::ReadTextFile(path), counted.substr(0, counted.find('\n') + 1)) << "the header alone";
}

TEST_F(LearnerServiceTest, AResumeRefusesATrainingStateThatDoesNotParse) {
  run::RunConfig config = SampleModelConfig();
  config.training.max_updates = 1;
  {
    InProcessLink link;
    LearnerService service(run::LearnerSections(config), dir_.path(), false, &link);
    link.Feed(BatchForTheLearner(0));
    RunToTheEnd(service);
  }
  std::ofstream(TrainingStatePath(dir_.path())) << "episodes: many\n";
  InProcessLink link;
  try {
    LearnerService resumed(run::LearnerSections(config), dir_.path(), true, &link);
    ADD_FAILURE() << "resumed from an unreadable training state";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("training_state.yaml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trackgym::learner
