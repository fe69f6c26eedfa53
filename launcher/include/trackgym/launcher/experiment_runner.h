#pragma once
// ExperimentRunner: runs the grid of an ExperimentSpec in DIR, one
// `trackgym train` at a time — method by method in the spec's order (so that
// an experiment cut short has whole rows), each method's seeds in turn, each
// seed's stages in order — then evaluates every mark checkpoint of the run
// greedily on the run's own scene and rewrites DIR's table and figures.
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
// Run() blocks for the whole grid; Stop() (any thread) sends the running
// `trackgym train` one SIGTERM, so that it stops with its final checkpoints,
// and Run() then returns kStopped. The child runs in its own process group
// and gets SIGTERM if this process dies.

#include <atomic>
#include <string>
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
  std::vector<GridRun> Grid() const;
  int Train(const GridRun& run);
  int Evaluate(const GridRun& run);
  int WaitFor(int pid);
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
