// dds_throughput: experience-stream throughput of the TrackGym transport on
// this machine: N writer processes → 1 reader, the actors' path (the
// experience profile, at most 8 sequences in flight per writer until the
// reader acknowledges them, as the replay server does), validation on.
//
//   dds_throughput [--writers 2] [--messages 5000] [--height 25] [--width 75] [--zstd] [--domain 200]
//                  [--udp] [--secure DIR]
//
// Frames are random pixels (incompressible), sent raw or, with --zstd,
// zstd-coded by the writer as actors send them (same size: zstd cannot
// shrink them).
//
// --secure DIR: DDS Security (authenticated, access-controlled, encrypted) with
// the actor and replay identities in DIR, made there first if missing.
//
// Prints messages/s, MB/s and how many messages were lost (must be 0).

#include <CLI/CLI.hpp>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>

#include "sample_messages.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/experience_acknowledger.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/message_validation.h"
#include "trackgym/common/topic_reader.h"

extern char** environ;

namespace {

using namespace std::chrono_literals;
using trackgym::msg::Sequence;

struct Options {
  int writers = 2;
  int messages = 5000;  // per writer
  int domain = 200;
  int steps = 4;
  uint16_t height = 25;
  uint16_t width = 75;
  bool zstd = false;
  bool udp = false;  // UDP loopback only, no shared memory
  std::string secure_dir;  // DDS Security files (trackgym certs init)
  int writer_seed = -1;  // >= 0: this process is a writer
};

std::shared_ptr<trackgym::DdsParticipant> Join(const Options& o, trackgym::SecurityRole role) {
  trackgym::TransportConfig config;
  config.domain_id = o.domain;
  config.shared_memory = !o.udp;
  config.security.dir = o.secure_dir;
  return std::make_shared<trackgym::DdsParticipant>(config, "dds_throughput", role);
}

trackgym::testing::SequenceShape Shape(const Options& o) {
  trackgym::testing::SequenceShape shape;
  shape.num_steps = static_cast<uint32_t>(o.steps);
  shape.height = o.height;
  shape.width = o.width;
  shape.zstd = o.zstd;
  return shape;
}

int RunWriter(const Options& o) {
  auto participant = Join(o, trackgym::SecurityRole::kActor);
  trackgym::ExperiencePublisher writer(participant);
  if (!writer.WaitForAcknowledgingReader(30s).ok()) return 2;
  Sequence message = trackgym::testing::MakeSequence(static_cast<uint64_t>(o.writer_seed), 0, Shape(o));
  for (int i = 0; i < o.messages; ++i) {
    message.episode_id(static_cast<uint64_t>(i));
    if (!writer.Publish(message, 30s).ok()) return 3;
  }
  return writer.WaitForAcknowledgments(60s).ok() ? 0 : 4;
}

pid_t SpawnWriter(const char* self, const Options& o, int seed) {
  std::vector<std::string> args{self,
                                "--writer-seed", std::to_string(seed),
                                "--messages",    std::to_string(o.messages),
                                "--domain",      std::to_string(o.domain),
                                "--steps",       std::to_string(o.steps),
                                "--height",      std::to_string(o.height),
                                "--width",       std::to_string(o.width)};
  if (o.zstd) args.push_back("--zstd");
  if (o.udp) args.push_back("--udp");
  if (!o.secure_dir.empty()) args.insert(args.end(), {"--secure", o.secure_dir});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (posix_spawn(&pid, self, nullptr, nullptr, argv.data(), environ) != 0) return -1;
  return pid;
}

int RunReader(const char* self, const Options& o) {
  if (!o.secure_dir.empty() && !std::filesystem::exists(o.secure_dir + "/ca.cert.pem")) {
    trackgym::CreateSecurityFiles(o.secure_dir);
  }
  auto participant = Join(o, trackgym::SecurityRole::kReplay);
  trackgym::TopicReader<Sequence> reader(participant, trackgym::topics::kExperience,
                                         [](const Sequence& s) { return trackgym::ValidateSequence(s); });
  trackgym::ExperienceAcknowledger acknowledger(participant);  // as the replay server does
  std::vector<pid_t> pids;
  for (int w = 0; w < o.writers; ++w) pids.push_back(SpawnWriter(self, o, w + 1));

  const size_t total = static_cast<size_t>(o.writers) * static_cast<size_t>(o.messages);
  size_t received = 0, bytes = 0;
  Sequence s;
  std::chrono::steady_clock::time_point start;
  while (received < total && reader.Take(30s, &s).ok()) {
    if (received == 0) start = std::chrono::steady_clock::now();
    ++received;
    (void)acknowledger.Acknowledge(s.actor_id(), s.episode_id(), s.sequence_index());
    for (const auto& f : s.depth_frames()) bytes += f.data().size();
    for (const auto& f : s.rgb_frames()) bytes += f.data().size();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int failures = 0;
  for (pid_t pid : pids) {
    int status = 0;
    waitpid(pid, &status, 0);
    failures += !(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const double per_message_kb = received ? bytes / 1024.0 / static_cast<double>(received) : 0;
  std::printf("dds_throughput: %d writer process(es) -> 1 reader over %s, %.1f KB frame payload per message\n",
              o.writers, o.udp ? "UDP" : "shared memory", per_message_kb);
  std::printf("  received %zu of %zu messages (%zu lost), %d writer failures\n", received, total,
              total - received, failures);
  std::printf("  %.0f messages/s, %.1f MB/s over %.2f s\n", static_cast<double>(received) / seconds,
              static_cast<double>(bytes) / 1e6 / seconds, seconds);
  return (received == total && failures == 0) ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App cli("TrackGym experience-stream throughput over Fast DDS");
  cli.add_option("--writers", o.writers, "writer processes")->check(CLI::Range(1, 16));
  cli.add_option("--messages", o.messages, "messages per writer")->check(CLI::PositiveNumber);
  cli.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  cli.add_option("--steps", o.steps, "steps per sequence")->check(CLI::Range(1, 1024));
  cli.add_option("--height", o.height, "frame height");
  cli.add_option("--width", o.width, "frame width");
  cli.add_flag("--zstd", o.zstd, "zstd-coded frames (as actors send them) instead of raw");
  cli.add_flag("--udp", o.udp, "UDP loopback only (transport.shared_memory: false)");
  cli.add_option("--secure", o.secure_dir, "DDS Security with the identities in this directory (made if missing)");
  cli.add_option("--writer-seed", o.writer_seed)->group("");  // internal: writer role
  CLI11_PARSE(cli, argc, argv);
  trackgym::LoggingConfig logging;
  logging.level = "warn";
  trackgym::InitLogging(logging, "dds_throughput");
  try {
    return o.writer_seed >= 0 ? RunWriter(o) : RunReader(argv[0], o);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
