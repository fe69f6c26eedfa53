#include "trackgym/launcher/train_run.h"

#include <spdlog/spdlog.h>

#include <ctime>
#include <filesystem>
#include <stdexcept>

#include "trackgym/common/checkpoint_directory.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/durable_file.h"
#include "trackgym/common/security_files.h"
#include "trackgym/run/preset_path.h"
#include "trackgym/launcher/checkpoint_paths.h"
#include "trackgym/learner/verify_checkpoint.h"
#include "trackgym/replay/experience_log.h"

namespace trackgym::launcher {

namespace {

namespace fs = std::filesystem;

std::string TimestampedRunDir() {
  const std::time_t now = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof(buf), "runs/train-%Y%m%d-%H%M%S", std::localtime(&now));
  return buf;
}

// --seed, --init-from and --from-log as config overrides, before the user's own --set.
std::vector<std::string> CommandLineOverrides(const TrainOptions& options) {
  std::vector<std::string> overrides;
  if (options.seed) {
    const std::string s = std::to_string(*options.seed);
    overrides = {"actor.seed=" + s, "learner.seed=" + s, "replay.table.seed=" + s};
  }
  if (!options.init_from.empty()) {
    overrides.push_back("training.init_from=" + fs::absolute(ResolveCheckpoint(options.init_from)).string());
  }
  if (!options.from_log.empty()) {
    if (replay::LogSegments(options.from_log).empty()) {
      throw ConfigError("--from-log", options.from_log, "no experience-log segment there (segment-*.log)");
    }
    overrides.push_back("replay.feed_log_dir=" + fs::absolute(options.from_log).string());
  }
  overrides.insert(overrides.end(), options.overrides.begin(), options.overrides.end());
  return overrides;
}

}  // namespace

TrainRun PrepareTrainRun(const TrainOptions& options) {
  TrainRun run;
  run.resume = !options.resume.empty();
  if (run.resume) {
    run.dir = options.resume;
    if (!fs::exists(run.dir + "/config.yaml")) {
      throw std::runtime_error("--resume " + run.dir + ": no config.yaml there (not a run directory)");
    }
    run.config = LoadConfig<run::RunConfig>(run.dir + "/config.yaml", CommandLineOverrides(options));
    if (NewestCheckpoint(run.dir + "/checkpoints", "MANIFEST").empty()) {
      spdlog::warn("--resume {}: no complete learner checkpoint there; the learner starts from update 0", run.dir);
    }
  } else {
    run.dir = options.run_dir.empty() ? TimestampedRunDir() : options.run_dir;
    if (fs::exists(run.dir + "/config.yaml")) {
      throw std::runtime_error(run.dir + " already holds a run; continue it with --resume " + run.dir);
    }
    run.config = LoadConfig<run::RunConfig>(run::ResolvePreset(options.config_path, "--config"), CommandLineOverrides(options));
    if (!run.config.training.init_from.empty()) {
      // Refused here, before anything starts, rather than by the learner later.
      const policy::ModelConfig model = run::ActingModel(run.config);
      if (Status s = learner::VerifyCheckpoint(run.config.training.init_from, model); !s.ok()) {
        throw std::runtime_error("--init-from: " + s.message());
      }
    }
  }
  fs::create_directories(run.dir);
  if (Status s = RunDirectoryLock::Acquire(run.dir, &run.lock); !s.ok()) throw std::runtime_error(s.message());
  run::RunConfig& config = run.config;
  if (options.secure && config.transport.security.dir.empty()) {
    const std::string dir = fs::absolute(run.dir + "/security").lexically_normal().string();
    if (!fs::exists(dir + "/ca.cert.pem")) CreateSecurityFiles(dir);
    config.transport.security.dir = dir;  // in config.yaml: --resume stays secure
  }
  if (config.transport.run_id.empty()) config.transport.run_id = NewRunId();
  if (config.replay.checkpoint_dir.empty()) config.replay.checkpoint_dir = run.dir + "/replay_checkpoints";
  if (config.replay.log_dir.empty()) {
    // A recovery log: a restarted replay server replays what arrived after
    // its checkpoint; pruned to what the checkpoints do not hold, unless the
    // whole stream is wanted (--log-experience).
    config.replay.log_dir = run.dir + "/experience_log";
    config.replay.log_prune = !options.log_experience;
  }
  fs::create_directories(run.dir + "/logs");
  run.config_path = run.dir + "/config.yaml";
  if (Status s = ReplaceFileAtomically(run.config_path, ConfigToYaml(config)); !s.ok()) {
    throw std::runtime_error(s.message());
  }
  return run;
}

}  // namespace trackgym::launcher
