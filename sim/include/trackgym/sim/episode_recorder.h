#pragma once
// EpisodeRecorder: writes an episode for a person to look at — RGB on the
// left, depth (near = bright) on the right, upscaled, with a caption — as an
// MJPG video (episode.avi) and/or PNG frames in one directory. One thread.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <string>

#include "trackgym/sim/drone_env.h"

namespace trackgym::sim {

// What a person looks at: RGB on the left, depth (near = bright, inferno
// colours, max_depth dark) on the right, upscaled `scale` times with nearest
// neighbours, and a 28-pixel caption strip below. BGR, as OpenCV writes it.
cv::Mat SideBySideView(const Observation& observation, const std::string& caption, double max_depth, int scale);

class EpisodeRecorder {
 public:
  // Creates `dir`; throws std::runtime_error if it cannot.
  EpisodeRecorder(std::string dir, double max_depth, double frames_per_s, int scale, bool video, bool frames);

  void Add(const Observation& observation, const std::string& caption, int step);

  // "step 0  d 8.1 m  h 3 deg  z 0.2 m" for the first observation.
  static std::string StartCaption(const StepInfo& info);
  // "step 4  forward  d 6.0 m  h 2 deg  r 0.31  R 1.2  intercepted"
  static std::string StepCaption(const StepResult& result, int action);

 private:
  std::string dir_;
  double max_depth_;
  double frames_per_s_;
  int scale_;
  bool video_;
  bool frames_;
  cv::VideoWriter writer_;
};

}  // namespace trackgym::sim
