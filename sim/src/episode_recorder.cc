#include "trackgym/sim/episode_recorder.h"

#include <fmt/format.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace trackgym::sim {

EpisodeRecorder::EpisodeRecorder(std::string dir, double max_depth, double frames_per_s, int scale, bool video,
                                 bool frames)
    : dir_(std::move(dir)),
      max_depth_(max_depth),
      frames_per_s_(frames_per_s),
      scale_(scale),
      video_(video),
      frames_(frames) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cannot create " + dir_ + ": " + ec.message());
}

cv::Mat SideBySideView(const Observation& obs, const std::string& caption, double max_depth, int scale) {
  const int w = obs.camera.width, h = obs.camera.height;
  cv::Mat rgb(h, w, CV_8UC3, const_cast<uint8_t*>(obs.camera.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat depth(h, w, CV_32F, const_cast<float*>(obs.camera.depth.data()));
  cv::Mat depth8;
  depth.convertTo(depth8, CV_8U, -255.0 / max_depth, 255.0);
  cv::Mat depth_color;
  cv::applyColorMap(depth8, depth_color, cv::COLORMAP_INFERNO);
  cv::Mat both;
  cv::hconcat(bgr, depth_color, both);
  cv::Mat big;
  cv::resize(both, big, cv::Size(), scale, scale, cv::INTER_NEAREST);
  cv::Mat canvas(big.rows + 28, big.cols, CV_8UC3, cv::Scalar(20, 20, 20));
  big.copyTo(canvas(cv::Rect(0, 0, big.cols, big.rows)));
  cv::putText(canvas, caption, cv::Point(6, big.rows + 19), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(235, 235, 235),
              1, cv::LINE_AA);
  return canvas;
}

void EpisodeRecorder::Add(const Observation& observation, const std::string& caption, int step) {
  const cv::Mat image = SideBySideView(observation, caption, max_depth_, scale_);
  if (frames_) cv::imwrite(dir_ + "/frame_" + std::to_string(1000 + step).substr(1) + ".png", image);
  if (video_) {
    if (!writer_.isOpened()) {
      writer_.open(dir_ + "/episode.avi", cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), frames_per_s_, image.size());
    }
    writer_.write(image);
  }
}

std::string EpisodeRecorder::StartCaption(const StepInfo& i) {
  return fmt::format("step 0  d {:.1f} m  h {:.0f} deg  z {:.1f} m", i.distance, i.heading_deg, i.altitude_gap);
}

std::string EpisodeRecorder::StepCaption(const StepResult& result, int action) {
  const StepInfo& i = result.info;
  return fmt::format("step {}  {}  d {:.1f} m  h {:.0f} deg  r {:.2f}  R {:.1f}{}", i.step, ActionName(action),
                     i.distance, i.heading_deg, result.reward, i.episode_return,
                     i.termination == Termination::kNone ? "" : std::string("  ") + TerminationName(i.termination));
}

}  // namespace trackgym::sim
