#pragma once
// ExperimentRunner: runs the grid of an ExperimentSpec in DIR, `trackgym
// train` by `trackgym train` — method by method in the spec's order (so that
// an experiment cut short has whole rows), each method's seeds in turn, each
// seed's stages in order — and after each run evaluates its mark checkpoints
// greedily on the run's own scene and rewrites DIR's table and figures.
//
// The spec's `parallel` chains (one method and seed's stages, in order) train
// at once, each its own cluster, the first `parallel` chains of that order
// first; side by side their output goes to DIR/runs/METHOD/seed-N/STAGE.log,
// and the runner prints each one's latest progress line every minute. A
// run's evaluation blocks the runner (not the other trainings) for its
// minutes. A failed run stops the others (with their final checkpoints).
//
// DIR/spec.yaml is the spec as loaded (absolute paths), so that Resume() needs
// nothing else. A run is done when its directory holds DONE (written after
// its marks.csv); Resume() skips done runs, continues an interrupted one from
// its checkpoints (`trackgym train --resume`, after its previous processes
// have exited) and starts the rest. What is done survives without the replay
// checkpoints: marks.csv, episodes.csv and the mark checkpoints are enough
// for the table and figures. With the spec's keep_replay false, a done run's
// replay checkpoints and experience log (inside its directory) are deleted
// once DONE is written, and on every resume.
//
// Run() blocks for the whole grid; Stop() (any thread) sends every running
// `trackgym train` one SIGTERM, so that they stop with their final
// checkpoints, and Run() then returns kStopped once all have exited. Each
// child runs in its own process group and gets SIGTERM if this process dies.

#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "trackgym/launcher/experiment_spec.h"

namespace trackgym::launcher {

class ExperimentRunner {
 public:
  static constexpr int kDone = 0, kFailed = 1, kStopped = 130;

  // Starts a new experiment in `dir`: writes DIR/spec.yaml. Throws
  // std::runtime_error when `dir` already holds one.
  static void Create(const ExperimentSpec& spec, const std::string& dir);
  // The experiment in `dir` (its spec.yaml); `trackgym_path`: the trackgym
  // executable that runs each training. Throws ConfigError for a bad spec.
  ExperimentRunner(std::string dir, std::string trackgym_path);

  // kDone when every run is done, kFailed when a run failed (its message on
  // stderr), kStopped after Stop().
  int Run();
  void Stop() { stop_ = true; }

  const ExperimentSpec& spec() const { return spec_; }

 private:
  struct GridRun {
    const ExperimentMethod* method;
    uint64_t seed;
    const ExperimentStage* stage;
    std::string dir;
  };
  // A chain's training: its runs are grid[chains[chain][position...]].
  struct Training {
    size_t chain;
    size_t position;
    size_t run;  // the grid index of the run being trained
    int pid;
    bool signalled;  // sent its one SIGTERM
  };
  std::vector<GridRun> Grid() const;
  // The grid's indices, grouped by method and seed (each group in stage order).
  static std::vector<std::vector<size_t>> Chains(const std::vector<GridRun>& grid);
  // Forks `trackgym train` for `run` (a new run, or --resume of an
  // interrupted one); its pid, or -1 (the message on stderr).
  int StartTraining(const GridRun& run);
  // kDone when the training exited 0 with its final mark checkpoint.
  int TrainingResult(const GridRun& run, int exit_code) const;
  // Blocks until one of `trainings` exits: its index and exit code. On
  // Stop(), or with `stop_all`, sends each one SIGTERM (once) first.
  std::pair<size_t, int> WaitForAny(std::vector<Training>& trainings, bool stop_all,
                                    const std::vector<GridRun>& grid);
  std::string TrainingLog(const GridRun& run) const;
  int Evaluate(const GridRun& run);
  // Deletes a done run's replay data unless the spec keeps it.
  void DiscardReplayData(const GridRun& run) const;
  void Report() const;
  // Expected seconds of the runs not done yet (RemainingExperimentSeconds).
  double RemainingSeconds(const std::vector<GridRun>& grid) const;

  ExperimentSpec spec_;
  std::string dir_;
  std::string trackgym_;
  std::atomic<bool> stop_{false};
};

}  // namespace trackgym::launcher
