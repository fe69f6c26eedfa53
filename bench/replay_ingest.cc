// replay_ingest: how fast trackgym-replay takes experience in over DDS,
// against raw Fast DDS for the same messages: N writer processes (the
// dds_throughput writer) send to (a) dds_throughput's reader — raw
// transport with validation — and (b) a trackgym-replay process (validation
// + table insert). Prints both rates and their ratio.
//
//   replay_ingest [--writers 2] [--messages 3000] [--table-steps 100000] [--zstd]
//
// Raw frames (the default) make the server compress every frame it keeps;
// --zstd sends them zstd-coded as actors do, so the server stores them as
// they come.

#include <CLI/CLI.hpp>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "child_process.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/message_validation.h"

namespace {

using namespace std::chrono_literals;
using trackgym::testing::ChildProcess;

double Counter(const trackgym::msg::ProcessStatus& s, const std::string& name) {
  for (const auto& c : s.counters()) {
    if (c.name() == name) return c.value();
  }
  return 0;
}

// Runs dds_throughput (raw) and returns its messages/s line's value.
double RawRate(int writers, int messages, bool zstd) {
  const std::string command = std::string(DDS_THROUGHPUT_PATH) + " --domain 201 --writers " +
                              std::to_string(writers) + " --messages " + std::to_string(messages) +
                              (zstd ? " --zstd" : "");
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  char line[512];
  double rate = 0;
  while (pipe && fgets(line, sizeof(line), pipe.get())) {
    if (std::sscanf(line, " %lf messages/s", &rate) == 1) break;
  }
  return rate;
}

double ReplayRate(int writers, int messages, int64_t table_steps, bool zstd) {
  const int domain = 202;
  ChildProcess replay({REPLAY_SERVER_PATH, "--config", INGEST_MODEL_CONFIG, "--set", "transport.domain_id=" + std::to_string(domain), "--set",
                       "replay.table.error_buffer=1e12", "--set", "replay.status_period_s=0.05", "--set",
                       "replay.table.max_steps=" + std::to_string(table_steps), "--set", "logging.level=warn"});
  trackgym::TransportConfig transport;
  transport.domain_id = domain;
  auto participant = std::make_shared<trackgym::DdsParticipant>(transport, "replay_ingest");
  trackgym::TopicReader<trackgym::msg::ProcessStatus> status(
      participant, trackgym::topics::kStatus, [](const auto& s) { return trackgym::ValidateProcessStatus(s); });
  trackgym::msg::ProcessStatus s;
  while (!(status.Take(10s, &s).ok() && s.role() == "replay")) {
  }
  std::vector<std::unique_ptr<ChildProcess>> senders;
  for (int w = 0; w < writers; ++w) {
    std::vector<std::string> args{DDS_THROUGHPUT_PATH, "--writer-seed", std::to_string(w + 1),
                                  "--messages",        std::to_string(messages), "--domain",
                                  std::to_string(domain)};
    if (zstd) args.push_back("--zstd");
    senders.push_back(std::make_unique<ChildProcess>(args));
  }
  const double total = static_cast<double>(writers) * messages;
  std::chrono::steady_clock::time_point first{};
  double first_count = 0;
  while (status.Take(30s, &s).ok()) {
    const double inserts = Counter(s, "inserts");
    if (inserts > 0 && first_count == 0) {
      first = std::chrono::steady_clock::now();
      first_count = inserts;
    }
    if (inserts >= total) break;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - first).count();
  for (auto& w : senders) w->Wait(60s);
  replay.Signal(SIGTERM);
  replay.Wait(30s);
  return (total - first_count) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  int writers = 2, messages = 3000;
  int64_t table_steps = 100000;
  bool zstd = false;
  CLI::App cli("trackgym-replay ingest over DDS vs raw Fast DDS");
  cli.add_option("--writers", writers)->check(CLI::Range(1, 8));
  cli.add_option("--messages", messages, "per writer")->check(CLI::PositiveNumber);
  cli.add_option("--table-steps", table_steps, "replay capacity; small = the table is full and evicting");
  cli.add_flag("--zstd", zstd, "zstd-coded frames, as actors send them (default: raw, the server compresses)");
  CLI11_PARSE(cli, argc, argv);
  trackgym::LoggingConfig logging;
  logging.level = "warn";
  trackgym::InitLogging(logging, "replay_ingest");
  const double raw = RawRate(writers, messages, zstd);
  const double replay = ReplayRate(writers, messages, table_steps, zstd);
  std::printf("%d writers x %d messages of ~60 KB (58.6 KB of %s frames)\n", writers, messages,
              zstd ? "zstd-coded" : "raw");
  std::printf("  raw Fast DDS reader   %8.0f messages/s\n", raw);
  std::printf("  trackgym-replay       %8.0f messages/s (validated, stored zstd, inserted)\n", replay);
  std::printf("  ratio                 %8.2f\n", raw > 0 ? replay / raw : 0.0);
  return 0;
}
