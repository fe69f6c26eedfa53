#pragma once
// Learning curves of a run as the paper's Figs. 6–7 show them: episode
// reward and success rate against episodes, each with a moving average,
// drawn from the learner's episodes.csv into PNG files.

#include <string>
#include <vector>

#include "trackgym/common/status.h"

namespace trackgym::launcher {

struct EpisodeRow {
  double time_s = 0;
  double episode_return = 0;
  int steps = 0;
  bool success = false;
  int curriculum_level = 0;
  bool target_hovered = false;  // a rehearsal over a held target (actor.hovering_target_share)
};

// Rows of an episodes.csv; a malformed line is skipped and counted in `skipped`.
Status ReadEpisodes(const std::string& csv_path, std::vector<EpisodeRow>* rows, int* skipped = nullptr);

// Moving average over the last `window` values (fewer at the start).
std::vector<double> MovingAverage(const std::vector<double>& values, int window);

// One line of a chart: its values' moving average, optionally the values
// themselves (drawn as light points) and a label for the legend.
struct Curve {
  std::string label;
  std::vector<double> raw;
  std::vector<double> average;
};

// Episode rewards against episodes, one colour per curve, into a PNG at `path`
// (written atomically). kInvalidArgument for no curves.
Status PlotRewardCurves(const std::vector<Curve>& curves, const std::string& title, const std::string& path);

// Writes `reward.png` and `success.png` into `dir`. kInvalidArgument for no rows.
Status PlotLearningCurves(const std::vector<EpisodeRow>& rows, const std::string& dir, int window = 100);

}  // namespace trackgym::launcher
