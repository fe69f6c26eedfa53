#pragma once
// Re-publishing a logged experience stream over DDS, as actors would, at a
// chosen rate: to feed a replay server from recorded data, reproduce a
// run's input, or load-test (trackgym-play).

#include <memory>
#include <string>

#include "trackgym/common/application.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/experience_publisher.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/status.h"
#include "trackgym/common/transport_config.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::replay {

// What trackgym-play reads of a run's config.
struct PlayConfig {
  TransportConfig transport;
  LoggingConfig logging;
  template <typename A>
  void Serialize(A* a) {
    a->Visit("transport", &transport);
    a->Visit("logging", &logging);
  }
  void Validate() const;
};

struct PlayOptions {
  std::string log_dir;  // an experience log (ExperienceLogWriter's directory)
  double rate = 0;      // sequences per second; 0: as fast as the readers acknowledge
  int readers = 1;      // wait for this many experience readers before sending (0: none)
};

struct PlayReport {
  uint64_t sent = 0;    // sequences published
  double seconds = 0;   // from the first sequence to the readers' acknowledgement of the last
  LogReadReport log;    // what the log held, and skipped
};

class ExperienceLogPlayer {
 public:
  ExperienceLogPlayer(std::shared_ptr<DdsParticipant> participant, PlayOptions options);

  // Publishes every good record of the log, in order and bit-exact, pacing
  // to `rate`; a full writer is retried (the readers' flow control), never
  // skipped. Blocks until the whole log is sent and acknowledged (at most
  // 30 s more), or Stop(). Errors: kTimeout when the readers do not appear
  // within 60 s; the log's read error; a publish error other than a timeout.
  // One thread calls it, once.
  Status Play(PlayReport* report);

  // From any thread (a signal handler's stop()): Play returns within a
  // second (one publish attempt), without waiting for acknowledgements.
  void Stop() { stop_.Stop(); }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  ExperiencePublisher writer_;
  PlayOptions options_;
  StopToken stop_;
};

}  // namespace trackgym::replay
