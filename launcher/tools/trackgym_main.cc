// trackgym: the one command of TrackGym.
//
//   trackgym train --config configs/basic.yaml [--actors N] [--duration 30m] [--run-dir DIR] [--set k=v]
//   trackgym train --resume DIR [--duration 30m]
//   trackgym eval  --checkpoint RUN_OR_CHECKPOINT [--env complex] [--episodes 100] [--level L] [--record DIR [--frames]]
//   trackgym play  --log DIR [--rate R] ...      (runs trackgym-play)
//   trackgym experiment SPEC.yaml --dir DIR | --resume DIR
//
// train starts a replay server, a learner and N actors on this machine, keeps
// them alive (a dead actor is restarted; a dead learner or replay server is
// restarted from its newest checkpoint), shows progress on one line, and
// stops everything in order on Ctrl-C or at the end of the duration: actors,
// then the learner (final checkpoint), then the replay server (final
// checkpoint). Each learner checkpoint is evaluated as it appears (see
// CheckpointEvaluator), the final one after the learner stops. The run
// directory then holds config.yaml, logs/, metrics.jsonl, episodes.csv,
// checkpoints/, best/, evaluations.csv, replay_checkpoints/, reward.png,
// success.png.

#include <CLI/CLI.hpp>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "trackgym/common/application.h"
#include "trackgym/common/config_error.h"
#include "trackgym/common/executable_dir.h"
#include "trackgym/common/logging_config.h"
#include "trackgym/common/security_files.h"
#include "trackgym/launcher/eval_command.h"
#include "trackgym/launcher/experiment_runner.h"
#include "trackgym/launcher/experiment_spec.h"
#include "trackgym/launcher/joined_actors.h"
#include "trackgym/launcher/train_cluster.h"
#include "trackgym/launcher/train_run.h"
#include "trackgym/policy/libtorch_settings.h"

namespace trackgym::launcher {
namespace {

namespace fs = std::filesystem;

// Next to this executable when installed, else where the build put it.
std::string ToolPath(const std::string& name, const char* build_path) {
  const fs::path dir = trackgym::ExecutableDir();
  if (!dir.empty() && fs::exists(dir / name)) return (dir / name).string();
  return build_path;
}

struct ExperimentOptions {
  std::string spec;
  std::string dir;
  std::string resume;
};

// trackgym experiment: the grid of an ExperimentSpec, its `parallel` trainings at a time.
class ExperimentApp : public Application {
 public:
  explicit ExperimentApp(const ExperimentOptions& o) : runner_(Prepare(o), SelfPath()) {}
  int run() override { return runner_.Run(); }
  void stop() override { runner_.Stop(); }

 private:
  static std::string Prepare(const ExperimentOptions& o) {
    if (!o.resume.empty()) return o.resume;
    if (o.spec.empty() || o.dir.empty()) throw ConfigError("", "", "give SPEC.yaml and --dir DIR, or --resume DIR");
    ExperimentRunner::Create(LoadExperimentSpec(o.spec), o.dir);
    return o.dir;
  }
  static std::string SelfPath() { return fs::read_symlink("/proc/self/exe").string(); }

  ExperimentRunner runner_;
};

}  // namespace
}  // namespace trackgym::launcher

int main(int argc, char** argv) {
  using namespace trackgym::launcher;
  trackgym::BlockShutdownSignals();
  if (argc >= 2 && std::string(argv[1]) == "play") {
    // The replay tool itself: same flags, same behaviour.
    const std::string play = ToolPath("trackgym-play", TRACKGYM_PLAY_PATH);
    std::vector<char*> args{const_cast<char*>(play.c_str())};
    for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
    args.push_back(nullptr);
    sigset_t all;
    sigfillset(&all);
    ::sigprocmask(SIG_UNBLOCK, &all, nullptr);
    ::execv(play.c_str(), args.data());
    std::perror(("trackgym play: cannot execute " + play).c_str());
    return 1;
  }
  CLI::App cli("TrackGym: train a drone to intercept another with deep RL, over DDS");
  cli.require_subcommand(1);
  TrainOptions train;
  CLI::App* train_cmd = cli.add_subcommand("train", "run a local training cluster: replay server, learner, actors");
  // A later --config / --duration / --run-dir wins, so wrappers (deploy/run.sh) can set defaults.
  train_cmd->add_option("--config", train.config_path,
                        "run config: a preset name (basic, complex, complex_indoor) or a YAML file")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--set", train.overrides, "override a config key, e.g. --set learner.learning_rate=3e-4");
  train_cmd->add_option("--actors", train.actors, "actor processes (default: one per core; 0 with --from-log)")
      ->check(CLI::Range(0, 256));
  train_cmd->add_option("--duration", train.duration, "wall-clock time: 90s, 30m, 1h30m")
      ->capture_default_str()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--run-dir", train.run_dir, "run directory (default: runs/train-<date>-<time>)")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  train_cmd->add_option("--resume", train.resume, "continue the run in this directory from its checkpoints");
  train_cmd->add_option("--init-from", train.init_from,
                        "start from the network weights of this checkpoint, or of the newest one in this run "
                        "directory or best/ (transfer: optimizer, replay and counters start afresh)")
      ->excludes("--resume");
  train_cmd->add_option("--from-log", train.from_log,
                        "also feed this experience log into the replay table, at the rate limiter's pace, over "
                        "and over (replay.feed_epochs; 0: until the run ends); with --actors 0 it is the only data")
      ->excludes("--resume");
  train_cmd->add_flag("--log-experience", train.log_experience,
                      "keep the run's whole experience log (DIR/experience_log), for --from-log and trackgym play; "
                      "by default it holds only what the replay checkpoints do not")
      ->excludes("--resume");
  train_cmd->add_option("--seed", train.seed,
                        "seed of the whole run (network initialisation, the actors' episodes and exploration, "
                        "replay sampling): actor.seed, learner.seed and replay.table.seed");
  train_cmd->add_option("--listen", train.listen_port,
                        "also serve the run on this port (a Fast DDS discovery server) to actor hosts that "
                        "join it with trackgym actors --join THIS_HOST:PORT")
      ->check(CLI::Range(1, 65535));
  train_cmd->add_option("--remote-actors", train.remote_actors,
                        "with --listen: actor ids kept for joining hosts (the Ape-X ladder spans --actors plus these)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str()
      ->needs("--listen");
  train_cmd->add_flag("--secure", train.secure,
                      "DDS Security: make a CA and per-role identities in RUN_DIR/security (trackgym certs init) "
                      "and run every process authenticated, access-controlled and encrypted");
  std::string certs_dir;
  CLI::App* certs_cmd = cli.add_subcommand("certs", "DDS Security identities and permissions (transport.security.dir)");
  certs_cmd->require_subcommand(1);
  CLI::App* certs_init = certs_cmd->add_subcommand(
      "init", "make a CA, per-role identities (replay, learner, actor, launcher, tools), governance and permissions");
  certs_init->add_option("dir", certs_dir, "where they go")->required();
  JoinOptions actors;
  CLI::App* actors_cmd =
      cli.add_subcommand("actors", "run actors on this host for a run served elsewhere (trackgym train --listen)");
  actors_cmd->add_option("--join", actors.join, "HOST:PORT of the server host's trackgym train --listen PORT")
      ->required();
  actors_cmd->add_option("--count", actors.count, "actors on this host")->check(CLI::Range(1, 256))->capture_default_str();
  actors_cmd->add_option("--dir", actors.dir, "where the run's config and the actors' logs go (default: runs/join-<run id>)");
  actors_cmd->add_option("--domain", actors.domain_id, "the server's DDS domain (transport.domain_id)")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  actors_cmd->add_option("--run", actors.run_id, "the run id, when the server serves several");
  actors_cmd->add_option("--timeout", actors.timeout, "how long to wait for the server: 10s, 1m")->capture_default_str();
  cli.add_subcommand("play", "re-publish a logged experience stream (trackgym-play; see trackgym play --help)");
  ExperimentOptions experiment;
  CLI::App* experiment_cmd =
      cli.add_subcommand("experiment", "run a grid of methods x seeds x stages and tabulate it (Table I, Figs. 6-7)");
  experiment_cmd->add_option("spec", experiment.spec, "experiment spec YAML (e.g. experiments/table1.yaml)");
  experiment_cmd->add_option("--dir", experiment.dir, "where the runs, table.md, table.csv and figures go");
  experiment_cmd->add_option("--resume", experiment.resume, "continue the experiment in this directory")
      ->excludes("spec")
      ->excludes("--dir");
  EvalOptions eval;
  CLI::App* eval_cmd = cli.add_subcommand("eval", "evaluate a checkpoint: success %, interception steps, reward");
  eval_cmd->add_option("--checkpoint", eval.checkpoint, "run directory, checkpoints/ or checkpoint-N")->required();
  eval_cmd->add_option("--config", eval.config_path, "run config (default: the run's config.yaml)");
  eval_cmd->add_option("--set", eval.overrides, "override a config key");
  eval_cmd->add_option("--env", eval.env,
                       "evaluate on this preset's task (scene, target, curriculum, time limit, evaluation level): "
                       "basic, complex, complex_indoor (configs/), or a YAML file (default: the run's own)");
  eval_cmd->add_option("--episodes", eval.episodes)->check(CLI::PositiveNumber)->capture_default_str();
  eval_cmd->add_option("--level", eval.level, "curriculum level (default: the config's training.evaluation.level, else env.curriculum.level)");
  eval_cmd->add_option("--epsilon", eval.epsilon, "exploration while evaluating")->check(CLI::Range(0.0, 1.0));
  eval_cmd->add_option("--seed", eval.seed, "seed of the first episode (then +1)")->capture_default_str();
  auto* record = eval_cmd->add_option("--record", eval.record, "write one video per episode into this directory");
  eval_cmd->add_flag("--frames", eval.frames, "with --record: also write every step as a PNG")->needs(record);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; a bad flag is bad input, exit 2 like a bad config.
    return cli.exit(e) == 0 ? 0 : 2;
  }
  return trackgym::RunMain("trackgym", [&] {
    trackgym::policy::SetComputeThreads(1);
    if (train_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-train");
      TrainCluster cluster(PrepareTrainRun(train), train,
                           {ToolPath("trackgym-replay", TRACKGYM_REPLAY_PATH),
                            ToolPath("trackgym-learner", TRACKGYM_LEARNER_PATH),
                            ToolPath("trackgym-actor", TRACKGYM_ACTOR_PATH), TRACKGYM_DISCOVERY_SERVER_PATH});
      return trackgym::RunUntilShutdownSignal(cluster);
    }
    if (certs_init->parsed()) {
      if (fs::exists(fs::path(certs_dir) / "ca.cert.pem")) {
        throw std::runtime_error(certs_dir + " already holds a CA; a new one would lock out every identity it signed");
      }
      trackgym::CreateSecurityFiles(certs_dir);
      std::printf("DDS Security files in %s: set transport.security.dir=%s (give each host the CA certificate, "
                  "governance.p7s and its roles' .cert.pem, .key.pem and .permissions.p7s; keep ca.key.pem)\n",
                  certs_dir.c_str(), fs::absolute(certs_dir).c_str());
      return 0;
    }
    if (actors_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-actors");
      JoinedActors app(actors, ToolPath("trackgym-actor", TRACKGYM_ACTOR_PATH));
      return trackgym::RunUntilShutdownSignal(app);
    }
    if (experiment_cmd->parsed()) {
      trackgym::InitLogging({}, "trackgym-experiment");
      ExperimentApp app(experiment);
      return trackgym::RunUntilShutdownSignal(app);
    }
    trackgym::InitLogging({}, "trackgym-eval");
    EvalCommand app(eval);
    return trackgym::RunUntilShutdownSignal(app);
  });
}
