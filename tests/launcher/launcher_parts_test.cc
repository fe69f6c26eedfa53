// The launcher's parts without DDS: supervising processes (restart, ordered
// stop with escalation), learning-curve plots, orphaned shared-memory files,
// the progress line.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "child_process.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/process_status.h"
#include "trackgym/launcher/cluster_progress.h"
#include "trackgym/launcher/crash_loop_detector.h"
#include "trackgym/launcher/learning_curves.h"
#include "trackgym/launcher/process_supervisor.h"
#include "trackgym/launcher/shm_janitor.h"

namespace trackgym::launcher {
namespace {

using namespace std::chrono_literals;
using trackgym::testing::TempDir;

bool Alive(pid_t pid) { return ::kill(pid, 0) == 0; }

TEST(ProcessSupervisorTest, RestartsAChildMarkedRestartAfterItIsKilled) {
  TempDir dir;
  ProcessSupervisor supervisor(50ms);
  supervisor.Start({"sleeper", {"/bin/sleep", "30"}, dir.path() + "/sleeper.log", RestartPolicy::kAlways, {}});
  supervisor.Start({"once", {"/bin/sh", "-c", "exit 3"}, dir.path() + "/once.log", RestartPolicy::kNever, {}});
  const pid_t first = supervisor.pid("sleeper");
  ASSERT_GT(first, 0);
  ::kill(first, SIGKILL);
  std::vector<ChildExit> exits;
  ASSERT_TRUE(PollUntil([&] {
    for (auto& e : supervisor.Poll()) exits.push_back(e);
    return supervisor.running("sleeper") && supervisor.pid("sleeper") != first && exits.size() == 2;
  }, 5s));
  EXPECT_EQ(supervisor.restarts(), 1);
  for (const auto& e : exits) {
    if (e.name == "sleeper") {
      EXPECT_EQ(e.code, 128 + SIGKILL);
      EXPECT_TRUE(e.restarted);
    } else {
      EXPECT_EQ(e.name, "once");
      EXPECT_EQ(e.code, 3);
      EXPECT_FALSE(e.restarted);
    }
  }
  EXPECT_NE(supervisor.Table().find("sleeper " + std::to_string(supervisor.pid("sleeper"))), std::string::npos);
}

// A server killed is restarted with its restart arguments (e.g. --resume);
// one that finished its work (exit 0) is not.
TEST(ProcessSupervisorTest, OnFailureRestartsWithTheRestartArgumentsButNotAfterExitZero) {
  TempDir dir;
  ProcessSupervisor supervisor(50ms);
  const std::string marker = dir.path() + "/resumed";
  supervisor.Start({"learner", {"/bin/sleep", "30"}, dir.path() + "/learner.log", RestartPolicy::kOnFailure,
                    {"/bin/sh", "-c", "touch " + marker + "; exec sleep 30"}});
  supervisor.Start({"replay", {"/bin/sh", "-c", "exit 0"}, dir.path() + "/replay.log", RestartPolicy::kOnFailure, {}});
  supervisor.Start({"actor-0", {"/bin/sh", "-c", "exit 0"}, dir.path() + "/a0.log", RestartPolicy::kAlways, {}});
  const pid_t first = supervisor.pid("learner");
  ASSERT_GT(first, 0);
  ::kill(first, SIGKILL);
  std::map<std::string, ChildExit> exits;
  ASSERT_TRUE(PollUntil([&] {
    for (auto& e : supervisor.Poll()) exits.emplace(e.name, e);
    return std::filesystem::exists(marker) && exits.size() == 3 && supervisor.RestartsByRole().count("actor");
  }, 5s));
  EXPECT_TRUE(exits.at("learner").restarted);
  EXPECT_EQ(exits.at("learner").code, 128 + SIGKILL);
  EXPECT_FALSE(exits.at("replay").restarted) << "exit 0: its work is done";
  EXPECT_TRUE(exits.at("actor-0").restarted);
  EXPECT_TRUE(supervisor.running("learner"));
  EXPECT_FALSE(supervisor.running("replay"));
  EXPECT_EQ(supervisor.RestartsByRole().at("learner"), 1);
  EXPECT_EQ(supervisor.RestartsByRole().count("replay"), 0u);
  supervisor.Stop({"learner", "actor-0"}, 1s);
}

TEST(ProcessSupervisorTest, StopSendsSigtermAndKillsWhatIgnoresItAfterTheTimeout) {
  TempDir dir;
  ProcessSupervisor supervisor;
  supervisor.Start({"polite", {"/bin/sleep", "30"}, dir.path() + "/polite.log", RestartPolicy::kAlways, {}});
  supervisor.Start({"stubborn", {"/bin/sh", "-c", "trap '' TERM; echo ready; sleep 30 & wait"},
                    dir.path() + "/stubborn.log", RestartPolicy::kNever, {}});
  const pid_t polite = supervisor.pid("polite"), stubborn = supervisor.pid("stubborn");
  ASSERT_TRUE(PollUntil([&] {
    std::ifstream log(dir.path() + "/stubborn.log");
    std::string line;
    return std::getline(log, line) && line == "ready";
  }, 5s));
  const auto start = std::chrono::steady_clock::now();
  supervisor.Stop({"polite", "stubborn"}, 500ms);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);
  EXPECT_FALSE(Alive(polite));
  EXPECT_FALSE(Alive(stubborn));
  EXPECT_FALSE(supervisor.running("polite"));
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(supervisor.Poll().empty());  // a stopped child is not restarted
  EXPECT_FALSE(supervisor.running("polite"));
}

TEST(ClusterProgressTest, TheLineCountsTheSamplesEveryProcessDroppedOnceThereAreAny) {
  ClusterProgress progress;
  progress.Observe(MakeProcessStatus("replay", "replay-1", 5, {{"items", 40}, {"dropped_samples", 0}}), 5);
  EXPECT_EQ(progress.Line(5, 60, "0", 5).find("dropped"), std::string::npos);
  progress.Observe(MakeProcessStatus("replay", "replay-1", 6, {{"items", 41}, {"dropped_samples", 3}}), 6);
  progress.Observe(MakeProcessStatus("actor", "actor-0", 6, {{"dropped_samples", 1}}), 6);
  progress.Observe(MakeProcessStatus("learner", "learner", 6, {{"dropped_samples", 2}}), 6);
  const std::string line = progress.Line(6, 60, "0", 6);
  EXPECT_NE(line.find("replay 41 "), std::string::npos) << line;
  EXPECT_NE(line.find("  dropped 6 samples"), std::string::npos) << line;
}

TEST(ClusterProgressTest, TheLineNamesTheServersThatCannotWriteWhileTheyCannot) {
  ClusterProgress progress;
  progress.Observe(MakeProcessStatus("learner", "learner", 5, {{"updates", 9}, {"writes_failing", 0}}), 5);
  progress.Observe(MakeProcessStatus("replay", "replay-1", 5, {{"items", 40}, {"writes_failing", 1}}), 5);
  EXPECT_NE(progress.Line(5, 60, "0", 5).find("  writes failing: replay (see their logs)"), std::string::npos);
  progress.Observe(MakeProcessStatus("learner", "learner", 6, {{"updates", 10}, {"writes_failing", 1}}), 6);
  EXPECT_NE(progress.Line(6, 60, "0", 6).find("  writes failing: learner, replay (see their logs)"),
            std::string::npos);
  progress.Observe(MakeProcessStatus("learner", "learner", 7, {{"updates", 11}, {"writes_failing", 0}}), 7);
  progress.Observe(MakeProcessStatus("replay", "replay-1", 7, {{"items", 41}, {"writes_failing", 0}}), 7);
  EXPECT_EQ(progress.Line(7, 60, "0", 7).find("writes failing"), std::string::npos);
}

TEST(ClusterProgressTest, TheLineShowsTheLogsRoundAndSequencesFedOnlyWhenALogIsFed) {
  ClusterProgress progress;
  progress.Observe(MakeProcessStatus("replay", "replay-1", 5, {{"items", 40}}), 5);
  EXPECT_EQ(progress.Line(5, 60, "0", 5).find("log round"), std::string::npos);
  progress.Observe(MakeProcessStatus("replay", "replay-1", 6, {{"items", 41}, {"log_fed", 3120}, {"log_epoch", 2}}), 6);
  const std::string line = progress.Line(6, 60, "0", 6);
  EXPECT_NE(line.find("  log round 2 (3120 fed)"), std::string::npos) << line;
}

TEST(LearningCurvesTest, MovingAverageUsesTheLastWindowValues) {
  EXPECT_EQ(MovingAverage({1, 2, 3, 4, 5}, 2), (std::vector<double>{1, 1.5, 2.5, 3.5, 4.5}));
  EXPECT_EQ(MovingAverage({4}, 100), (std::vector<double>{4}));
}

TEST(LearningCurvesTest, ReadsEpisodesSkippingMalformedLinesAndPlotsBothCurves) {
  TempDir dir;
  {
    std::ofstream csv(dir.path() + "/episodes.csv");
    csv << "time_s,actor,episode_id,return,steps,success,termination,curriculum_level,weights_version\n";
    for (int i = 0; i < 300; ++i) {
      csv << i * 0.5 << ",0," << i << ',' << (i % 3 == 0 ? 100.0 : -120.0 + i) << ",12," << (i % 3 == 0)
          << ",intercepted,0,5\n";
    }
    csv << "garbage line\n1,2,3,not-a-number,5,1,x,0,1\n";
    csv << "150,1,300,-80,150,0,time_limit,2,7,1\n";  // resumed on a build that marks held targets
  }
  std::vector<EpisodeRow> rows;
  int skipped = 0;
  ASSERT_TRUE(ReadEpisodes(dir.path() + "/episodes.csv", &rows, &skipped).ok());
  EXPECT_EQ(rows.size(), 301u);
  EXPECT_EQ(skipped, 2);
  EXPECT_TRUE(rows[0].success);
  EXPECT_FALSE(rows[0].target_hovered);
  EXPECT_TRUE(rows[300].target_hovered);
  EXPECT_EQ(rows[300].curriculum_level, 2);
  EXPECT_DOUBLE_EQ(rows[1].episode_return, -119.0);
  ASSERT_TRUE(PlotLearningCurves(rows, dir.path()).ok());
  for (const char* name : {"reward.png", "success.png"}) {
    const cv::Mat img = cv::imread(dir.path() + "/" + name);
    ASSERT_FALSE(img.empty()) << name;
    EXPECT_EQ(img.cols, 900);
    EXPECT_EQ(img.rows, 500);
  }
  EXPECT_FALSE(PlotLearningCurves({}, dir.path()).ok());
  EXPECT_EQ(ReadEpisodes(dir.path() + "/missing.csv", &rows).code(), StatusCode::kNotFound);
}

TEST(CrashLoopDetectorTest, FiveExitsWithinTenMinutesAreACrashLoop) {
  CrashLoopDetector detector(5, std::chrono::minutes(10));
  const auto t0 = CrashLoopDetector::Clock::now();
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(detector.RecordExit("learner", t0 + i * 2min));
  EXPECT_FALSE(detector.RecordExit("replay", t0 + 8min)) << "another role's exits count apart";
  EXPECT_TRUE(detector.RecordExit("learner", t0 + 9min));
}

TEST(CrashLoopDetectorTest, AServerKilledEveryFewMinutesIsNeverOne) {
  CrashLoopDetector detector(5, std::chrono::minutes(10));
  const auto t0 = CrashLoopDetector::Clock::now();
  for (int i = 0; i < 30; ++i) {
    EXPECT_FALSE(detector.RecordExit("learner", t0 + i * 150s)) << "exit " << i;
  }
  // One more soon after: with the last four, five within ten minutes.
  EXPECT_TRUE(detector.RecordExit("learner", t0 + 29 * 150s + 1s));
}

TEST(ShmJanitorTest, RemovesOnlyNewFilesThatNoProcessHoldsOpen) {
  TempDir dir;
  auto touch = [&](const std::string& name) { std::ofstream(dir.path() + "/" + name) << "x"; };
  touch("fastrtps_old");
  touch("unrelated");
  const auto before = FastDdsShmFiles(dir.path());
  EXPECT_EQ(before, (std::set<std::string>{"fastrtps_old"}));
  touch("fastrtps_orphan");
  touch("fastrtps_port7413");
  touch("sem.fastrtps_port7413_mutex");
  touch("fastrtps_in_use");
  const int held = ::open((dir.path() + "/fastrtps_in_use").c_str(), O_RDONLY);
  ASSERT_GE(held, 0);
  EXPECT_EQ(OrphanedShmFiles(before, dir.path()),
            (std::set<std::string>{"fastrtps_orphan", "fastrtps_port7413", "sem.fastrtps_port7413_mutex"}));
  EXPECT_EQ(RemoveOrphanedShm(before, dir.path()), 3);
  ::close(held);
  EXPECT_EQ(FastDdsShmFiles(dir.path()), (std::set<std::string>{"fastrtps_old", "fastrtps_in_use"}));
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/unrelated"));
  // Scoped to domain 0 (ports 7400..7649): another domain's port files stay.
  touch("fastrtps_port7413");
  touch("sem.fastrtps_port47662_mutex");
  touch("fastrtps_port47662");
  EXPECT_EQ(OrphanedShmFiles(before, dir.path(), 0), (std::set<std::string>{"fastrtps_in_use", "fastrtps_port7413"}));
  // During a run: a dead process's data segment, never a port file.
  touch("sem.fastrtps_port7413_mutex");
  touch("fastrtps_port7413_el");
  EXPECT_EQ(OrphanedShmFiles(before, dir.path(), 0, ShmScope::kDataSegmentsOnly),
            (std::set<std::string>{"fastrtps_in_use"}));
}

}  // namespace
}  // namespace trackgym::launcher
