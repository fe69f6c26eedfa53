// trackgym-play: re-publishes a logged experience stream over DDS, as actors
// would, at a chosen rate — to feed a replay server from recorded data,
// reproduce a run's input, or load-test.
//
//   trackgym-play --log runs/x/experience [--rate 200] [--readers 1] [--set transport.domain_id=3]

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <thread>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/transport_config.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {
namespace {

struct PlayConfig {
  TransportConfig transport;
  LoggingConfig logging;
  template <typename A> void Serialize(A* a) {
    a->Visit("transport", &transport);
    a->Visit("logging", &logging);
  }
  void Validate() const {
    ValidateSection("transport", transport);
    ValidateSection("logging", logging);
  }
};

class PlayApp : public Application {
 public:
  PlayApp(const PlayConfig& config, std::string log, double rate, int readers)
      : participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-play", SecurityRole::kActor)),
        writer_(participant_),
        log_(std::move(log)),
        rate_(rate),
        readers_(readers) {}

  int run() override {
    using namespace std::chrono_literals;
    if (readers_ > 0 && !writer_.WaitForReaders(static_cast<size_t>(readers_), 60s).ok()) {
      spdlog::error("no reader of {} appeared within 60 s", topics::kExperience.name);
      return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    uint64_t sent = 0;
    bool failed = false;
    LogReadReport report;
    const Status s = ReadExperienceLog(log_, [&](msg::Sequence&& sequence) {
      if (rate_ > 0) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(static_cast<double>(sent) / rate_));
      }
      while (true) {
        if (stop_.stopped()) return false;
        const Status w = writer_.Publish(sequence, 1000ms);
        if (w.ok()) break;
        if (w.code() != StatusCode::kTimeout) {
          spdlog::error("{}", w.ToString());
          failed = true;
          return false;
        }
      }
      ++sent;
      return true;
    }, &report);
    if (!s.ok()) {
      spdlog::error("{}", s.ToString());
      return 1;
    }
    for (const auto& p : report.problems) spdlog::warn("{}", p);
    (void)writer_.WaitForAcknowledgments(30s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("trackgym-play: sent %llu sequences in %.2f s (%llu corrupt and %llu torn records skipped)\n",
                static_cast<unsigned long long>(sent), seconds, static_cast<unsigned long long>(report.corrupt),
                static_cast<unsigned long long>(report.torn));
    return failed ? 1 : 0;
  }

  void stop() override { stop_.Stop(); }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  ExperiencePublisher writer_;  // as fast as a replay server acknowledges, at most
  std::string log_;
  double rate_;
  int readers_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::replay

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  std::string config_path, log;
  std::vector<std::string> overrides;
  double rate = 0;
  int readers = 1;
  CLI::App cli("Re-publish a logged TrackGym experience stream over DDS");
  cli.add_option("--log", log, "experience log directory")->required();
  cli.add_option("--rate", rate, "sequences per second (0: as fast as readers take them)");
  cli.add_option("--readers", readers, "wait for this many readers before sending");
  cli.add_option("--config", config_path, "YAML with transport/logging sections");
  cli.add_option("--set", overrides, "override a config key, e.g. --set transport.domain_id=3");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-play", [&] {
    using trackgym::replay::PlayConfig;
    // A run config has more sections than play needs: read only its own.
    PlayConfig config;
    if (!config_path.empty()) {
      const YAML::Node root = trackgym::LoadYamlFile(config_path);
      for (const char* section : {"transport", "logging"}) {
        if (root[section]) {
          YAML::Node only;
          only[section] = root[section];
          trackgym::YamlReadArchive::ReadStruct(only, "", config_path, &config);
        }
      }
    }
    trackgym::ApplyOverrides(overrides, &config);
    config.Validate();
    trackgym::InitLogging(config.logging, "trackgym-play");
    trackgym::replay::PlayApp app(config, log, rate, readers);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
