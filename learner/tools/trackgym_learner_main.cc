// trackgym-learner: the training process of a cluster — LearnerService
// (learner_service.h: credits, training, priorities, weights, curriculum,
// checkpoints) over Fast DDS. It writes into the run directory:
//   metrics.jsonl  one JSON object per status period (loss, mean Q, updates/s,
//                  trained steps/s, data-wait fraction, weights version, ...)
//   episodes.csv   one row per episode any actor finished
//   checkpoints/   checkpoint-<updates>, the newest `keep_checkpoints`
//   marks/         episodes-<N>, at training.checkpoint_at_episodes
//
//   trackgym-learner --config run/config.yaml --run-dir run [--resume] [--set key=value]
//
// Stops on SIGINT/SIGTERM or after training.max_updates or max_episodes,
// with a checkpoint; training.init_from starts a fresh run from another run's
// network weights.

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "trackgym/common/application.h"
#include "trackgym/common/config_loader.h"
#include "trackgym/common/dds_participant.h"
#include "trackgym/common/memory_reuse.h"
#include "trackgym/run/run_config.h"
#include "trackgym/learner/dds_learner_link.h"
#include "trackgym/learner/learner_service.h"
#include "trackgym/policy/libtorch_settings.h"

namespace trackgym::learner {
namespace {

class LearnerApp : public Application {
 public:
  LearnerApp(const run::RunConfig& config, const std::string& run_dir, bool resume)
      : participant_(std::make_shared<DdsParticipant>(config.transport, "trackgym-learner", SecurityRole::kLearner)),
        link_(participant_, config.training.prefetch_batches),
        service_(run::LearnerSections(config), run_dir, resume, &link_) {}

  int run() override { return service_.Run(stop_); }
  void stop() override { stop_.Stop(); }

 private:
  std::shared_ptr<DdsParticipant> participant_;
  DdsLearnerLink link_;
  LearnerService service_;
  StopToken stop_;
};

}  // namespace
}  // namespace trackgym::learner

int main(int argc, char** argv) {
  trackgym::BlockShutdownSignals();
  trackgym::KeepFreedMemoryForReuse();
  std::string config_path, run_dir = "runs/learner";
  std::vector<std::string> overrides;
  bool resume = false;
  CLI::App cli("TrackGym learner: trains the Q-network from the replay server over DDS");
  cli.add_option("--config", config_path, "run config YAML (default: built-in defaults)");
  cli.add_option("--set", overrides, "override a config key, e.g. --set learner.learning_rate=3e-4");
  cli.add_option("--run-dir", run_dir, "metrics, episodes and checkpoints go here");
  cli.add_flag("--resume", resume, "continue from the newest checkpoint in RUN_DIR/checkpoints");
  CLI11_PARSE(cli, argc, argv);
  return trackgym::RunMain("trackgym-learner", [&] {
    const auto config = trackgym::LoadConfigOrDefaults<trackgym::run::RunConfig>(config_path, overrides);
    trackgym::InitLogging(config.logging, "trackgym-learner");
    trackgym::policy::SetComputeThreads(config.learner.threads);
    trackgym::policy::SeedWeightInitialisation(config.learner.seed);
    trackgym::learner::LearnerApp app(config, run_dir, resume);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
