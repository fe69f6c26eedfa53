// dds_peer: the other process of the multi-process transport tests.
//
//   dds_peer publish --kind K --domain D --seed S --count N [--linger] [--ready-file F] [--period-ms P]
//   dds_peer receive --kind K --domain D --seed S --count N
//   dds_peer publish-malformed --domain D --seed S
//
// publish writes messages 0..N-1 made by the deterministic generators (once
// a reader matched, unless --no-wait-reader), waits for acknowledgments,
// touches --ready-file, and with --linger stays alive until SIGINT/SIGTERM.
// receive takes N messages and exits 0 only if each equals, byte for byte,
// the message it rebuilds from (seed, index). --shm-report F writes the
// /dev/shm files this process has mapped, just before it shuts down.

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <set>

#include "message_kinds.h"
#include "trackgym/common/application.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/topic_reader.h"
#include "trackgym/common/topic_writer.h"

namespace trackgym::testing {
namespace {

using namespace std::chrono_literals;

struct Flags {
  std::string mode;
  PeerOptions options;
  int domain = 0;
  std::string discovery;
  bool linger = false;
  bool wait_reader = true;
  std::string ready_file;
  std::string shm_report;
  double timeout_s = 60;
  double period_ms = 0;  // between writes; 0: as fast as the writer takes them
};

void WriteShmReport(const std::string& path) {
  std::ifstream maps("/proc/self/maps");
  std::set<std::string> files;
  for (std::string line; std::getline(maps, line);) {
    const auto pos = line.find("/dev/shm/");
    if (pos != std::string::npos) files.insert(line.substr(pos));
  }
  std::ofstream out(path + ".tmp");
  for (const auto& f : files) out << f << "\n";
  out.close();
  std::rename((path + ".tmp").c_str(), path.c_str());
}

void Touch(const std::string& path) {
  if (!path.empty()) std::ofstream(path) << "ready\n";
}

// Sequences go the actors' way (ExperiencePublisher: flow-controlled by the
// acknowledgements of a replay server, or of a test that acknowledges);
// other kinds through a plain TopicWriter.
template <typename Message>
class PeerWriter {
 public:
  explicit PeerWriter(std::shared_ptr<DdsParticipant> participant) : writer_(participant, Kind<Message>::topic) {}
  Status WaitForReader(std::chrono::milliseconds timeout) { return writer_.WaitForReaders(1, timeout); }
  Status Write(const Message& m, std::chrono::milliseconds timeout) { return writer_.Write(m, timeout); }
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) { return writer_.WaitForAcknowledgments(timeout); }

 private:
  TopicWriter<Message> writer_;
};

template <>
class PeerWriter<msg::Sequence> {
 public:
  explicit PeerWriter(std::shared_ptr<DdsParticipant> participant) : publisher_(participant) {}
  Status WaitForReader(std::chrono::milliseconds timeout) {
    if (Status s = publisher_.WaitForReaders(1, timeout); !s.ok()) return s;
    // A replay server's acknowledgements match moments after its reader; a
    // bare reader never acknowledges.
    (void)publisher_.WaitForAcknowledgingReader(std::min<std::chrono::milliseconds>(timeout, 3s));
    return Status::Ok();
  }
  Status Write(const msg::Sequence& m, std::chrono::milliseconds timeout) { return publisher_.Publish(m, timeout); }
  Status WaitForAcknowledgments(std::chrono::milliseconds timeout) { return publisher_.WaitForAcknowledgments(timeout); }

 private:
  ExperiencePublisher publisher_;
};

class PeerApp : public Application {
 public:
  explicit PeerApp(const Flags& flags) : flags_(flags) {
    TransportConfig transport;
    transport.domain_id = flags.domain;
    transport.discovery_server = flags.discovery;
    transport.shared_memory = true;  // the transport tests exercise it (large samples, clean shutdown)
    participant_ = std::make_shared<DdsParticipant>(transport, "dds_peer");
  }

  int run() override {
    int code = 1;
    if (flags_.mode == "publish-malformed") {
      code = PublishMalformed();
    } else {
      DispatchKind(flags_.options.kind, [&](auto prototype) {
        using Message = decltype(prototype);
        code = flags_.mode == "publish" ? Publish<Message>() : Receive<Message>();
      });
    }
    if (!flags_.shm_report.empty()) WriteShmReport(flags_.shm_report);
    return code;
  }

  void stop() override { stop_.Stop(); }

 private:
  template <typename Message>
  int Publish() {
    PeerWriter<Message> writer(participant_);
    if (flags_.wait_reader && !writer.WaitForReader(Timeout()).ok()) {
      spdlog::error("no reader matched");
      return 2;
    }
    for (uint64_t i = 0; i < flags_.options.count && !stop_.stopped(); ++i) {
      if (Status s = writer.Write(Kind<Message>::Make(flags_.options, i), Timeout()); !s.ok()) {
        spdlog::error("write {} failed: {}", i, s.ToString());
        return 3;
      }
      if (flags_.period_ms > 0) stop_.WaitFor(std::chrono::microseconds(static_cast<int64_t>(flags_.period_ms * 1000)));
    }
    if (flags_.wait_reader) (void)writer.WaitForAcknowledgments(Timeout());
    Touch(flags_.ready_file);
    if (flags_.linger) stop_.WaitFor(std::chrono::hours(24));
    return 0;
  }

  template <typename Message>
  int Receive() {
    TopicReader<Message> reader(participant_, Kind<Message>::topic, &Kind<Message>::Validate);
    Touch(flags_.ready_file);
    for (uint64_t i = 0; i < flags_.options.count; ++i) {
      Message received;
      if (Status s = reader.Take(Timeout(), &received); !s.ok()) {
        spdlog::error("message {} not received: {}", i, s.ToString());
        return 2;
      }
      if (SerializeToBytes(received) != SerializeToBytes(Kind<Message>::Make(flags_.options, i))) {
        spdlog::error("message {} differs from what was sent", i);
        return 3;
      }
    }
    return 0;
  }

  // Alternates valid sequences with one malformed sample of each kind the
  // validator must catch; the valid ones carry even indices 0, 2, 4, ...
  int PublishMalformed() {
    TopicWriter<msg::Sequence> writer(participant_, topics::kExperience);
    if (!writer.WaitForReaders(1, Timeout()).ok()) return 2;
    std::vector<msg::Sequence> samples;
    uint64_t index = 0;
    auto good = [&] { samples.push_back(MakeSequence(flags_.options.seed, index)); index += 2; };
    good();
    samples.push_back(MakeSequence(flags_.options.seed, 1));
    samples.back().depth_frames()[2].width(samples.back().depth_frames()[2].width() + 1);  // wrong shape
    good();
    samples.push_back(MakeSequence(flags_.options.seed, 3));
    samples.back().rewards().pop_back();  // wrong length
    good();
    samples.push_back(MakeSequence(flags_.options.seed, 5));
    samples.back().rewards()[1] = std::numeric_limits<float>::quiet_NaN();  // NaN reward
    good();
    samples.push_back(MakeSequence(flags_.options.seed, 7));
    samples.back().schema_version(samples.back().schema_version() + 1);  // unknown schema
    good();
    for (const auto& s : samples) {
      if (!writer.Write(s).ok()) return 3;
    }
    (void)writer.WaitForAcknowledgments(Timeout());
    return 0;
  }

  std::chrono::milliseconds Timeout() const {
    return std::chrono::milliseconds(static_cast<int64_t>(flags_.timeout_s * 1000));
  }

  Flags flags_;
  std::shared_ptr<DdsParticipant> participant_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::testing

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::testing::Flags flags;
  CLI::App cli("TrackGym DDS test peer");
  cli.add_option("mode", flags.mode)->required()->check(
      CLI::IsMember({"publish", "receive", "publish-malformed"}));
  cli.add_option("--kind", flags.options.kind);
  cli.add_option("--domain", flags.domain)->required();
  cli.add_option("--discovery", flags.discovery);
  cli.add_option("--seed", flags.options.seed);
  cli.add_option("--count", flags.options.count);
  cli.add_option("--steps", flags.options.shape.num_steps);
  cli.add_option("--height", flags.options.shape.height);
  cli.add_option("--width", flags.options.shape.width);
  cli.add_flag("!--no-rgb", flags.options.shape.rgb);
  cli.add_flag("!--raw", flags.options.shape.zstd);
  cli.add_option("--floats", flags.options.weights_floats);
  cli.add_flag("--linger", flags.linger);
  cli.add_flag("!--no-wait-reader", flags.wait_reader);
  cli.add_option("--ready-file", flags.ready_file);
  cli.add_option("--shm-report", flags.shm_report);
  cli.add_option("--timeout", flags.timeout_s);
  cli.add_option("--period-ms", flags.period_ms);
  CLI11_PARSE(cli, argc, argv);

  trackgym::InitLogging({}, "dds_peer");
  try {
    trackgym::testing::PeerApp app(flags);
    return trackgym::RunUntilShutdownSignal(app);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
