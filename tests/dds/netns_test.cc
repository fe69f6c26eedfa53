// Across machines, emulated: replay server, learner and a Fast DDS discovery
// server in one network namespace, an actor in another, joined by a veth
// pair; shared memory off, so everything crosses the link. Experience must
// reach the learner and weights the actor. Namespaces, link and addresses
// exist only for the test. Skips when namespaces cannot be created.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <regex>

#include "child_process.h"
#include "log_guard.h"
#include "test_domains.h"
#include "text_file.h"
#include "trackgym/common/poll_until.h"

namespace trackgym::testing {
namespace {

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
                                            "-p", "21812"}));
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

}  // namespace
}  // namespace trackgym::testing
