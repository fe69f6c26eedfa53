#include "trackgym/launcher/cluster_progress.h"

#include <algorithm>
#include <cstdio>

#include "trackgym/common/process_status.h"

namespace trackgym::launcher {

namespace {
constexpr double kFreshS = 5.0;  // an actor silent for longer is not counted as running
}

void ClusterProgress::Observe(const msg::ProcessStatus& status, double now_s) {
  latest_[status.instance()] = Entry{status, now_s};
}

ClusterTotals ClusterProgress::Totals(double now_s) const {
  ClusterTotals t;
  bool first_actor = true;
  for (const auto& [instance, e] : latest_) {
    const msg::ProcessStatus& s = e.status;
    t.dropped_samples += CounterValue(s, "dropped_samples");
    if (CounterValue(s, "writes_failing") > 0) t.roles_failing_writes.push_back(s.role());
    if (s.role() == "actor") {
      t.env_steps += CounterValue(s, "env_steps");
      if (now_s - e.received_s > kFreshS) continue;
      ++t.actors;
      t.env_steps_per_s += CounterValue(s, "env_steps_per_s");
      const double v = CounterValue(s, "weights_version");
      t.min_actor_weights_version = first_actor ? v : std::min(t.min_actor_weights_version, v);
      t.max_weights_latency_ms = std::max(t.max_weights_latency_ms, CounterValue(s, "weights_latency_ms"));
      first_actor = false;
    } else if (s.role() == "learner") {
      t.episodes = CounterValue(s, "episodes");
      t.success_rate = CounterValue(s, "success_rate");
      t.curriculum_level = CounterValue(s, "curriculum_level");
      t.updates = CounterValue(s, "updates");
      t.updates_per_s = CounterValue(s, "updates_per_s");
      t.trained_steps_per_s = CounterValue(s, "trained_steps_per_s");
      t.data_wait_fraction = CounterValue(s, "data_wait_fraction");
      t.weights_version = CounterValue(s, "weights_version");
    } else if (s.role() == "replay") {
      t.replay_items = CounterValue(s, "items");
      t.priority_updates = CounterValue(s, "priority_updates");
      t.log_fed = CounterValue(s, "log_fed", -1);
      t.log_epoch = CounterValue(s, "log_epoch");
    }
  }
  return t;
}

std::string FormatClock(double seconds) {
  const long s = static_cast<long>(std::max(0.0, seconds));
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof(buf), "%ld:%02ld", s / 60, s % 60);
  }
  return buf;
}

std::string ClusterProgress::Line(double elapsed_s, double duration_s, const std::string& restarts,
                                  double now_s) const {
  const ClusterTotals t = Totals(now_s);
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "%s / %s  episodes %.0f  success %.0f%% (level %.0f)  env %.0f steps/s (%d actors)  "
                "%.2f upd/s  wait %.0f%%  replay %.0f  weights v%.0f (actors %.0f behind)  restarts %s",
                FormatClock(elapsed_s).c_str(), FormatClock(duration_s).c_str(), t.episodes, 100 * t.success_rate,
                t.curriculum_level, t.env_steps_per_s, t.actors, t.updates_per_s, 100 * t.data_wait_fraction,
                t.replay_items, t.weights_version,
                t.actors > 0 ? std::max(0.0, t.weights_version - t.min_actor_weights_version) : 0.0, restarts.c_str());
  std::string line = buf;
  if (t.dropped_samples > 0) line += "  dropped " + std::to_string(static_cast<long>(t.dropped_samples)) + " samples";
  if (t.log_fed >= 0) {
    line += "  log round " + std::to_string(static_cast<long>(t.log_epoch)) + " (" +
            std::to_string(static_cast<long>(t.log_fed)) + " fed)";
  }
  if (!t.roles_failing_writes.empty()) {
    line += "  writes failing:";
    for (size_t i = 0; i < t.roles_failing_writes.size(); ++i) {
      line += (i == 0 ? " " : ", ") + t.roles_failing_writes[i];
    }
    line += " (see their logs)";
  }
  return line;
}

}  // namespace trackgym::launcher
