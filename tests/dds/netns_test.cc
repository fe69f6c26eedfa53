// Across machines, emulated: the server side in one network namespace, actors
// in another, joined by a veth pair; shared memory off, so everything crosses
// the link. Experience must reach the learner and weights the actors. First
// the bare processes (replay server, learner, discovery server, an actor),
// then the two commands users run (trackgym train --listen on the server
// host, trackgym actors --join on an actor host). Namespaces, link and
// addresses exist only for the test. Skips when namespaces cannot be created.
#include <gtest/gtest.h>
#include <signal.h>
#include <thread>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>

#include "child_process.h"
#include "log_guard.h"
#include "shm_check.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/poll_until.h"
#include "trackgym/common/process_status.h"

namespace trackgym::testing {
namespace {

namespace fs = std::filesystem;

using namespace std::chrono_literals;

int Run(const std::string& command) { return std::system((command + " > /dev/null 2>&1").c_str()); }

// Two namespaces and a veth pair between them, removed in the destructor.
class NamespacePair {
 public:
  NamespacePair() {
    const std::string id = std::to_string(::getpid() % 100000);
    server_ = "tg-srv-" + id;
    actors_ = "tg-act-" + id;
    const std::string a = "tgs" + id, b = "tga" + id;
    ok_ = Run("ip netns add " + server_) == 0 && Run("ip netns add " + actors_) == 0 &&
          Run("ip link add " + a + " type veth peer name " + b) == 0 &&
          Run("ip link set " + a + " netns " + server_) == 0 && Run("ip link set " + b + " netns " + actors_) == 0 &&
          Run("ip -n " + server_ + " addr add " + kServerAddress + "/24 dev " + a) == 0 &&
          Run("ip -n " + actors_ + " addr add 10.231.77.2/24 dev " + b) == 0 &&
          Run("ip -n " + server_ + " link set " + a + " up") == 0 &&
          Run("ip -n " + actors_ + " link set " + b + " up") == 0 &&
          Run("ip -n " + server_ + " link set lo up") == 0 && Run("ip -n " + actors_ + " link set lo up") == 0;
  }
  ~NamespacePair() {
    Run("ip netns del " + server_);  // takes the veth pair with it
    Run("ip netns del " + actors_);
  }
  bool ok() const { return ok_; }
  std::vector<std::string> In(const std::string& ns, std::vector<std::string> argv) const {
    argv.insert(argv.begin(), {IP_PATH, "netns", "exec", ns});
    return argv;
  }
  const std::string& server() const { return server_; }
  const std::string& actors() const { return actors_; }
  static constexpr const char* kServerAddress = "10.231.77.1";

 private:
  std::string server_, actors_;
  bool ok_ = false;
};

std::vector<std::string> Logged(std::vector<std::string> argv, const std::string& log) {
  std::string command = "exec";
  for (const auto& a : argv) command += " '" + a + "'";
  return {"/bin/sh", "-c", command + " > " + log + " 2>&1"};
}

class NetnsTest : public TrackGymTest {};

TEST_F(NetnsTest, SequencesAndWeightsCrossBetweenNamespacesThroughADiscoveryServer) {
  NamespacePair net;
  if (!net.ok()) GTEST_SKIP() << "cannot create network namespaces and a veth pair here (needs root or CAP_NET_ADMIN)";
  TempDir tmp;
  const std::string discovery = std::string(NamespacePair::kServerAddress) + ":21812";
  const std::string config = std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml";
  const std::vector<std::string> common{"--config", config, "--set",
                                        "transport.domain_id=" + std::to_string(domains::kNetns), "--set",
                                        "transport.shared_memory=false", "--set",
                                        "transport.discovery_server=" + discovery};
  auto with = [&](std::vector<std::string> argv) {
    argv.insert(argv.end(), common.begin(), common.end());
    return argv;
  };
  ChildProcess server(net.In(net.server(), {DISCOVERY_SERVER_PATH, "-i", "0", "-l", NamespacePair::kServerAddress,
                                            "-p", "21812", "-x", std::string("discovery_server@") + DDS_PROFILES_PATH}));
  ChildProcess replay(Logged(net.In(net.server(), with({REPLAY_SERVER_PATH})), tmp.path() + "/replay.log"));
  ChildProcess learner(
      Logged(net.In(net.server(), with({LEARNER_PATH, "--run-dir", tmp.path() + "/run"})), tmp.path() + "/learner.log"));
  // The actor names the discovery server on its command line, as users do on actor hosts.
  std::vector<std::string> actor_args{ACTOR_PATH, "--discovery", discovery};
  for (size_t i = 0; i < common.size() - 2; ++i) actor_args.push_back(common[i]);
  ChildProcess actor(Logged(net.In(net.actors(), actor_args), tmp.path() + "/actor.log"));

  const std::string metrics = tmp.path() + "/run/metrics.jsonl";
  const bool trained = PollUntil([&] {
    const std::string m = ReadTextFile(metrics);
    const size_t at = m.rfind("\"updates\":");
    return at != std::string::npos && std::stod(m.substr(at + 10)) >= 5;
  }, 150s);
  ASSERT_TRUE(trained) << "learner log:\n" << ReadTextFile(tmp.path() + "/learner.log") << "\nactor log:\n"
                       << ReadTextFile(tmp.path() + "/actor.log");
  // Let a weights broadcast after those updates arrive, then stop the actor.
  std::this_thread::sleep_for(2s);
  actor.Signal(SIGTERM);
  ASSERT_EQ(actor.Wait(30s), 0);
  const std::string actor_log = ReadTextFile(tmp.path() + "/actor.log");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(actor_log, m, std::regex(R"(weights version (\d+) \((\d+) applied\))"))) << actor_log;
  EXPECT_GT(std::stoul(m[1]), 1u) << actor_log;  // version 1 is the learner's initial broadcast
  EXPECT_GT(std::stoul(m[2]), 1u);
  learner.Signal(SIGTERM);
  replay.Signal(SIGTERM);
  EXPECT_EQ(learner.Wait(60s), 0);
  EXPECT_EQ(replay.Wait(60s), 0);
  server.Signal(SIGINT);
  EXPECT_TRUE(server.Wait(10s).has_value());
}

// The lines of a config.yaml but its transport.discovery_server, which
// differs by design between the server host and a joined host.
std::string WithoutDiscoveryServer(const std::string& yaml) {
  std::istringstream in(yaml);
  std::string line, kept;
  while (std::getline(in, line)) {
    if (line.find("discovery_server:") == std::string::npos) kept += line + "\n";
  }
  return kept;
}

// "actor-1 4242" lines of a processes table → the pid of `name`, or -1.
int PidIn(const std::string& table, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(table, m, std::regex("(^|\n)" + name + " (\\d+)"))) return -1;
  return std::stoi(m[2]);
}

TEST_F(NetnsTest, ActorHostsJoinAServedRunWithItsConfigSurviveAKilledActorAndStopWithIt) {
  NamespacePair net;
  if (!net.ok()) GTEST_SKIP() << "cannot create network namespaces and a veth pair here (needs root or CAP_NET_ADMIN)";
  TempDir tmp;
  const auto shm_before = launcher::FastDdsShmFiles();  // namespaces share /dev/shm
  const std::string run = tmp.path() + "/run", join = tmp.path() + "/join";
  const std::string domain = std::to_string(domains::kNetnsJoin);
  ChildProcess server(Logged(
      net.In(net.server(), {TRACKGYM_PATH, "train", "--config", std::string(TRACKGYM_SOURCE_DIR) + "/tests/data/tiny_cluster.yaml",
                            "--set", "transport.domain_id=" + domain, "--set", "training.evaluation.episodes=0",
                            "--actors", "0", "--listen", "21813", "--remote-actors", "3", "--duration", "10m",
                            "--run-dir", run}),
      tmp.path() + "/train.log"));
  // The actor host runs where a configs/basic.yaml of another model lies: it must not matter.
  fs::create_directories(tmp.path() + "/elsewhere/configs");
  std::ofstream(tmp.path() + "/elsewhere/configs/basic.yaml") << "model:\n  width: 999\n";
  std::string command = "cd '" + tmp.path() + "/elsewhere' && exec";
  for (const auto& a : net.In(net.actors(), {TRACKGYM_PATH, "actors", "--join",
                                             std::string(NamespacePair::kServerAddress) + ":21813", "--count", "2",
                                             "--domain", domain, "--dir", join, "--timeout", "60s"})) {
    command += " '" + a + "'";
  }
  ChildProcess actors({"/bin/sh", "-c", command + " > " + tmp.path() + "/actors.log 2>&1"});
  const auto logs = [&] {
    return "train log:\n" + ReadTextFile(tmp.path() + "/train.log") + "\nactors log:\n" +
           ReadTextFile(tmp.path() + "/actors.log") + "\nlearner log:\n" + ReadTextFile(run + "/logs/learner.log") +
           "\nremote actor-1 log:\n" + ReadTextFile(join + "/logs/actor-1.log");
  };
  std::optional<int> actors_exit;
  const bool trained = PollUntil([&] {
    if ((actors_exit = actors.Wait(0ms))) return true;  // gave up: no use waiting
    const std::string m = ReadTextFile(run + "/metrics.jsonl");
    const size_t at = m.rfind("\"updates\":");
    return at != std::string::npos && std::stod(m.substr(at + 10)) >= 5;
  }, 240s);
  ASSERT_TRUE(trained && !actors_exit) << logs();
  // The remote actors run the server's config, not a local file.
  EXPECT_EQ(WithoutDiscoveryServer(ReadTextFile(join + "/config.yaml")),
            WithoutDiscoveryServer(ReadTextFile(run + "/config.yaml")));
  EXPECT_NE(ReadTextFile(join + "/config.yaml").find(std::string("discovery_server: ") +
                                                      NamespacePair::kServerAddress + ":21813"),
            std::string::npos);
  EXPECT_NE(ReadTextFile(tmp.path() + "/train.log").find("joined with 2 actors (ids 0, 1)"), std::string::npos)
      << logs();

  // A remote actor killed with SIGKILL is restarted by its host.
  const int killed = PidIn(ReadTextFile(join + "/processes"), "actor-0");
  ASSERT_GT(killed, 0) << ReadTextFile(join + "/processes");
  ASSERT_EQ(::kill(killed, SIGKILL), 0);
  ASSERT_TRUE(PollUntil([&] {
    const int pid = PidIn(ReadTextFile(join + "/processes"), "actor-0");
    return pid > 0 && pid != killed;
  }, 30s)) << logs();
  EXPECT_NE(ReadTextFile(tmp.path() + "/actors.log").find("actor-0 exited with code 137; restarting it"),
            std::string::npos);
  std::this_thread::sleep_for(3s);  // a weights broadcast after those updates

  // Ctrl-C on the server ends the run on both hosts.
  server.Signal(SIGINT);
  EXPECT_EQ(actors.Wait(60s), 0) << logs();
  EXPECT_EQ(server.Wait(180s), 0) << logs();
  EXPECT_NE(ReadTextFile(tmp.path() + "/actors.log").find("the run ended"), std::string::npos) << logs();
  EXPECT_NE(ReadTextFile(tmp.path() + "/train.log").find("actors joined from other hosts: " + HostName() + " (2)"),
            std::string::npos)
      << logs();  // the namespaces share this host's name
  std::smatch m;
  const std::string actor_log = ReadTextFile(join + "/logs/actor-1.log");
  ASSERT_TRUE(std::regex_search(actor_log, m, std::regex(R"(weights version (\d+) \((\d+) applied\))"))) << logs();
  EXPECT_GT(std::stoul(m[1]), 1u) << logs();  // version 1 is the learner's initial broadcast
  // The discovery server's participant is on domain 0, which no janitor of the run's domain cleans.
  EXPECT_EQ(LeftBehindPortFiles(shm_before, 0), std::vector<std::string>{});
}

}  // namespace
}  // namespace trackgym::testing
