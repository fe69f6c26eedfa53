// `trackgym train` before and around its processes: durations as typed,
// what a checkpoint argument names, the run directory a TrainRun prepares
// (config.yaml, run id, seeds, transfer, refusals, the lock), and
// TrainCluster's restart policy with stand-in executables that die, finish
// or live on — real child processes, real DDS for the heartbeats.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "child_process.h"
#include "learner_checkpoints.h"
#include "log_guard.h"
#include "test_domains.h"
#include "text_file.h"
#include "tiny_config.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/launcher/checkpoint_paths.h"
#include "trackgym/launcher/duration.h"
#include "trackgym/launcher/train_cluster.h"
#include "trackgym/launcher/train_run.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::TempDir;

void WriteFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(DurationTest, ReadsSecondsMinutesHoursAndTheirSums) {
  EXPECT_DOUBLE_EQ(ParseDuration("90"), 90);
  EXPECT_DOUBLE_EQ(ParseDuration("1.5s"), 1.5);
  EXPECT_DOUBLE_EQ(ParseDuration("30m"), 1800);
  EXPECT_DOUBLE_EQ(ParseDuration("1h"), 3600);
  EXPECT_DOUBLE_EQ(ParseDuration("1h30m"), 5400);
  EXPECT_DOUBLE_EQ(ParseDuration("2h0m5s"), 7205);
}

TEST(DurationTest, FormatsSecondsAsHoursMinutesSecondsRounded) {
  EXPECT_EQ(FormatHms(0), "0:00:00");
  EXPECT_EQ(FormatHms(59.6), "0:01:00");
  EXPECT_EQ(FormatHms(3725.2), "1:02:05");
  EXPECT_EQ(FormatHms(30 * 3600 + 59), "30:00:59");
}

TEST(DurationTest, RefusesWhatIsNotADurationNamingTheFlag) {
  for (const char* bad : {"", "5x", "m", "1m1h", "-3s", "0s", "0"}) {
    try {
      ParseDuration(bad, "--timeout");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("--timeout"), std::string::npos) << e.what();
    }
  }
}

// A run directory with complete checkpoints 5 and 12 (a MANIFEST each) and a
// half-written 20.
class CheckpointPathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    run_ = dir_.path() + "/run";
    for (const char* n : {"5", "12", "20"}) fs::create_directories(run_ + "/checkpoints/checkpoint-" + n);
    for (const char* n : {"5", "12"}) WriteFile(run_ + "/checkpoints/checkpoint-" + n + "/MANIFEST", "ok\n");
    WriteFile(run_ + "/config.yaml", "{}\n");
  }
  TempDir dir_;
  std::string run_;
};

TEST_F(CheckpointPathsTest, ARunItsCheckpointsOrOneCheckpointNameTheNewestCompleteOne) {
  EXPECT_EQ(ResolveCheckpoint(run_), run_ + "/checkpoints/checkpoint-12");
  EXPECT_EQ(ResolveCheckpoint(run_ + "/checkpoints"), run_ + "/checkpoints/checkpoint-12");
  EXPECT_EQ(ResolveCheckpoint(run_ + "/checkpoints/checkpoint-5"), run_ + "/checkpoints/checkpoint-5");
  EXPECT_EQ(CheckpointDirOf(run_), run_ + "/checkpoints");
  EXPECT_EQ(CheckpointDirOf(run_ + "/checkpoints/checkpoint-5"), "");
}

TEST_F(CheckpointPathsTest, APlaceWithoutACompleteCheckpointIsRefusedNamingIt) {
  for (const std::string& bad : {run_ + "/checkpoints/checkpoint-20", dir_.path(), dir_.path() + "/absent"}) {
    try {
      ResolveCheckpoint(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(bad + ": no learner checkpoint"), std::string::npos) << e.what();
    }
  }
}

TEST_F(CheckpointPathsTest, TheRunConfigIsTheNearestAboveTheCheckpoint) {
  EXPECT_EQ(FindRunConfig(run_ + "/checkpoints/checkpoint-5"), fs::absolute(run_ + "/config.yaml").string());
  WriteFile(run_ + "/checkpoints/config.yaml", "{}\n");
  EXPECT_EQ(FindRunConfig(run_ + "/checkpoints/checkpoint-5"),
            fs::absolute(run_ + "/checkpoints/config.yaml").string());
  EXPECT_THROW(FindRunConfig(dir_.path()), std::runtime_error);
}

// A preset file for the runs of these tests: the tiny network, on this
// test's DDS domain.
class TrainRunTest : public testing::TrackGymTest {
 protected:
  void SetUp() override {
    TrackGymTest::SetUp();
    preset_ = dir_.path() + "/preset.yaml";
    run::RunConfig c = testing::TinyConfig();
    c.transport.domain_id = testing::domains::kTrainCluster;
    c.training.evaluation.episodes = 0;
    WriteFile(preset_, ConfigToYaml(c));
  }
  TrainOptions NewRun(const std::string& name) const {
    TrainOptions o;
    o.config_path = preset_;
    o.run_dir = dir_.path() + "/" + name;
    return o;
  }
  static TrainOptions Resume(const std::string& dir) {
    TrainOptions o;
    o.resume = dir;
    return o;
  }
  TempDir dir_;
  std::string preset_;
};

TEST_F(TrainRunTest, ANewRunWritesItsWholeConfigWithARunIdTheSeedsAndItsOwnDirectories) {
  TrainOptions options = NewRun("run");
  options.seed = 7;
  options.overrides = {"learner.seed=9"};  // the user's --set comes last
  const TrainRun run = PrepareTrainRun(options);
  EXPECT_FALSE(run.resume);
  EXPECT_EQ(run.config_path, run.dir + "/config.yaml");
  const auto written = LoadConfig<run::RunConfig>(run.config_path);
  EXPECT_EQ(ConfigToYaml(written), ConfigToYaml(run.config));
  EXPECT_EQ(written.transport.run_id.size(), 16u);
  EXPECT_EQ(written.actor.seed, 7u);
  EXPECT_EQ(written.replay.table.seed, 7u);
  EXPECT_EQ(written.learner.seed, 9u);
  EXPECT_EQ(written.model.lstm_size, 16) << "the preset's network";
  EXPECT_EQ(written.replay.checkpoint_dir, run.dir + "/replay_checkpoints");
  EXPECT_EQ(written.replay.log_dir, run.dir + "/experience_log");
  EXPECT_TRUE(written.replay.log_prune);
  EXPECT_TRUE(fs::is_directory(run.dir + "/logs"));
}

TEST_F(TrainRunTest, TheRunDirectoryIsLockedWhileItsTrainRunLives) {
  const std::string dir = dir_.path() + "/run";
  {
    const TrainRun run = PrepareTrainRun(NewRun("run"));
    try {
      PrepareTrainRun(Resume(dir));
      ADD_FAILURE() << "a second launcher on a busy run directory";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("in use by another run"), std::string::npos) << e.what();
    }
  }
  ExpectLogContaining("no complete learner checkpoint there");
  EXPECT_NO_THROW(PrepareTrainRun(Resume(dir)));
}

TEST_F(TrainRunTest, AResumedRunKeepsItsIdentityAndANewRunIsNeverWrittenOverOne) {
  ExpectLogContaining("no complete learner checkpoint there; the learner starts from update 0");
  std::string run_id;
  {
    TrainOptions options = NewRun("run");
    options.log_experience = true;
    run_id = PrepareTrainRun(options).config.transport.run_id;
  }
  TrainOptions resume = Resume(dir_.path() + "/run");
  resume.overrides = {"training.batch_size=4"};
  const TrainRun resumed = PrepareTrainRun(resume);
  EXPECT_TRUE(resumed.resume);
  EXPECT_EQ(resumed.config.transport.run_id, run_id);
  EXPECT_FALSE(resumed.config.replay.log_prune) << "--log-experience stays with the run";
  EXPECT_EQ(LoadConfig<run::RunConfig>(resumed.config_path).training.batch_size, 4);
  try {
    PrepareTrainRun(NewRun("run"));
    ADD_FAILURE() << "a new run over an existing one";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already holds a run; continue it with --resume"), std::string::npos)
        << e.what();
  }
}

TEST_F(TrainRunTest, ResumingADirectoryThatHoldsNoRunIsRefused) {
  fs::create_directories(dir_.path() + "/empty");
  try {
    PrepareTrainRun(Resume(dir_.path() + "/empty"));
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no config.yaml there (not a run directory)"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_.path() + "/empty/config.yaml"));
}

TEST_F(TrainRunTest, InitFromTakesTheNewestCheckpointAndRefusesANetworkThatDoesNotFit) {
  const run::RunConfig tiny = testing::TinyConfig();
  const std::string source = dir_.path() + "/source/checkpoints/checkpoint-3";
  ASSERT_TRUE(testing::SaveFreshCheckpoint(tiny.model, tiny.learner, source).ok());
  TrainOptions options = NewRun("transfer");
  options.init_from = dir_.path() + "/source";
  EXPECT_EQ(PrepareTrainRun(options).config.training.init_from, fs::absolute(source).string());

  policy::ModelConfig wider = tiny.model;
  wider.lstm_size = 32;
  const std::string other = dir_.path() + "/other/checkpoint-1";
  ASSERT_TRUE(testing::SaveFreshCheckpoint(wider, tiny.learner, other).ok());
  TrainOptions refused = NewRun("refused");
  refused.init_from = other;
  try {
    PrepareTrainRun(refused);
    ADD_FAILURE() << "a network that does not fit";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("--init-from: "), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_.path() + "/refused/config.yaml")) << "refused before anything is written";
}

TEST_F(TrainRunTest, AnExperienceLogWithoutSegmentsIsRefusedNamingTheFlag) {
  fs::create_directories(dir_.path() + "/no-log");
  TrainOptions options = NewRun("run");
  options.from_log = dir_.path() + "/no-log";
  try {
    PrepareTrainRun(options);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("--from-log"), std::string::npos) << e.what();
  }
}

// The cluster's processes replaced by shell scripts that behave as the
// restart policy has to handle: exit at once with a code, finish after a
// while, or run until SIGTERM.
class TrainClusterTest : public TrainRunTest {
 protected:
  std::string Script(const std::string& name, const std::string& body) const {
    const std::string path = dir_.path() + "/" + name + ".sh";
    WriteFile(path, "#!/bin/sh\n" + body + "\n");
    ::chmod(path.c_str(), 0755);
    return path;
  }
  ClusterTools Tools(const std::string& replay, const std::string& learner, const std::string& actor) const {
    return {Script("replay", replay), Script("learner", learner), Script("actor", actor), "/bin/false"};
  }
  int RunCluster(TrainOptions options, ClusterTools tools) {
    options.actors = 2;
    TrainCluster cluster(PrepareTrainRun(options), options, std::move(tools), 50ms);
    return cluster.run();
  }
};

TEST_F(TrainClusterTest, AServerThatKeepsDyingEndsTheRunWithCode1AndStopsTheRest) {
  ExpectLogContaining("replay exited with code 3; restarting it");
  ExpectLogContaining("replay exited with code 3, its 5th exit within 10 minutes; stopping the run");
  TrainOptions options = NewRun("run");
  options.duration = "60s";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunCluster(options, Tools("echo started; exit 3", "exec sleep 60", "exec sleep 60")), 1);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 30s) << "not at the end of the duration";
  EXPECT_FALSE(fs::exists(options.run_dir + "/processes")) << "every child stopped";
  const std::string log = testing::ReadTextFile(options.run_dir + "/logs/replay.log");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 5) << "started once and restarted 4 times: " << log;
}

TEST_F(TrainClusterTest, ALearnerThatFinishesEndsTheRunWithCode0) {
  TrainOptions options = NewRun("run");
  options.duration = "60s";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunCluster(options, Tools("exec sleep 60", "sleep 1; exit 0", "exec sleep 60")), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 30s);
}

// An actor is restarted however it exits, and the run goes on to its end.
TEST_F(TrainClusterTest, ADyingActorIsRestartedAndTheRunLastsItsDuration) {
  ExpectLogContaining("exited with code 1; restarting it");
  TrainOptions options = NewRun("run");
  options.duration = "3s";
  // Each actor's log holds a line per start (the supervisor appends).
  const std::string actor = "echo started; sleep 0.5; exit 1";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(RunCluster(options, Tools("exec sleep 60", "exec sleep 60", actor)), 0);
  EXPECT_GE(std::chrono::steady_clock::now() - start, 3s);
  const std::string log = testing::ReadTextFile(options.run_dir + "/logs/actor-0.log");
  EXPECT_GE(std::count(log.begin(), log.end(), '\n'), 3) << log;
}

// --listen runs Fast DDS's discovery server with the profiles file's
// discovery_server profile; a file without it is refused before anything starts.
TEST_F(TrainClusterTest, ServingARunNeedsTheDiscoveryServerProfileAndNamesTheFileWithoutIt) {
  const std::string profiles = dir_.path() + "/profiles.xml";
  WriteFile(profiles,
            "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
            "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>\n"
            "  <participant profile_name=\"trackgym_participant\"><rtps/></participant>\n"
            "</profiles></dds>\n");
  TrainOptions options = NewRun("served");
  options.overrides = {"transport.profiles_file=" + profiles};
  options.listen_port = 21814;
  try {
    TrainCluster cluster(PrepareTrainRun(options), options, Tools("exec sleep 60", "exec sleep 60", "exec sleep 60"));
    ADD_FAILURE() << "a profiles file without the discovery server's profile";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(profiles + " has no participant profile 'discovery_server'"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(options.run_dir + "/processes")) << "nothing started";
}

}  // namespace
}  // namespace trackgym::launcher
