#pragma once
// ClusterProgress: the newest heartbeat of every process of a run, and the
// one-line summary `trackgym train` shows. One thread.

#include <trackgym/msg/Telemetry.h>

#include <map>
#include <string>
#include <vector>

namespace trackgym::launcher {

struct ClusterTotals {
  double env_steps = 0;
  double env_steps_per_s = 0;
  double episodes = 0;          // as the learner counted them
  double success_rate = 0;      // over the learner's recent window
  double curriculum_level = 0;
  double updates = 0;
  double updates_per_s = 0;
  double trained_steps_per_s = 0;
  double data_wait_fraction = 0;
  double weights_version = 0;
  double min_actor_weights_version = 0;
  double max_weights_latency_ms = 0;  // publish → applied, the slowest actor's last version
  double replay_items = 0;
  double priority_updates = 0;
  int actors = 0;               // actors heard from within the last 5 s
  double dropped_samples = 0;   // invalid or undecodable samples, all processes
  double log_fed = -1;           // sequences fed from an experience log (--from-log); -1: none
  double log_epoch = 0;
  std::vector<std::string> roles_failing_writes;  // whose newest checkpoint or record write failed
};

class ClusterProgress {
 public:
  void Observe(const msg::ProcessStatus& status, double now_s);
  ClusterTotals Totals(double now_s) const;
  // "12:03 / 60:00  episodes 1234  success 45% (level 2)  env 540 steps/s ...  restarts 1 (actor 1)",
  // then "  dropped N samples" once any process dropped an invalid or
  // undecodable sample, "  log round 2 (3120 fed)" while an experience log
  // is fed (--from-log), and "  writes failing: learner, replay (see their
  // logs)" while a server cannot write its checkpoints or records.
  std::string Line(double elapsed_s, double duration_s, const std::string& restarts, double now_s) const;

 private:
  struct Entry {
    msg::ProcessStatus status;
    double received_s = 0;
  };
  std::map<std::string, Entry> latest_;
};

std::string FormatClock(double seconds);  // "m:ss" or "h:mm:ss"

}  // namespace trackgym::launcher
