#include "trackgym/launcher/learning_curves.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string_view>
#include <vector>

#include "trackgym/common/durable_file.h"

namespace trackgym::launcher {

Status ReadEpisodes(const std::string& csv_path, std::vector<EpisodeRow>* rows, int* skipped) {
  std::ifstream in(csv_path);
  if (!in) return Status::NotFound("cannot read " + csv_path);
  std::string line;
  std::getline(in, line);  // header
  int bad = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
    // Runs before the target_hovered column have 9 cells; one resumed across it has both kinds.
    if (f.size() != 9 && f.size() != 10) {
      ++bad;
      continue;
    }
    try {
      EpisodeRow r;
      r.time_s = std::stod(f[0]);
      r.episode_return = std::stod(f[3]);
      r.steps = std::stoi(f[4]);
      r.success = f[5] == "1";
      r.curriculum_level = std::stoi(f[7]);
      r.target_hovered = f.size() == 10 && f[9] == "1";
      rows->push_back(r);
    } catch (const std::exception&) {
      ++bad;
    }
  }
  if (skipped != nullptr) *skipped = bad;
  return Status::Ok();
}

std::vector<double> MovingAverage(const std::vector<double>& values, int window) {
  std::vector<double> out(values.size());
  double sum = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= static_cast<size_t>(window)) sum -= values[i - static_cast<size_t>(window)];
    out[i] = sum / static_cast<double>(std::min(i + 1, static_cast<size_t>(window)));
  }
  return out;
}

namespace {

// Distinct line colours (BGR), one per curve in order.
const cv::Scalar kPalette[] = {{180, 80, 20},  {40, 40, 200},  {40, 150, 40},  {0, 140, 230},
                               {160, 40, 150}, {130, 130, 0},  {90, 90, 90},   {20, 200, 200}};

// One chart of curves against their index (episode 1, 2, ...): each curve's
// raw values as light points when it has them, its average as a line, and a
// legend when a curve has a label.
Status Plot(const std::vector<Curve>& curves, double lo, double hi, const std::string& title,
            const std::string& y_label, const std::string& path) {
  const int width = 900, height = 500, left = 80, right = 20, top = 40, bottom = 60;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  size_t longest = 2;
  for (const Curve& c : curves) longest = std::max(longest, c.average.size());
  const double n = static_cast<double>(longest - 1);
  auto px = [&](size_t i, double v) {
    const double x = left + (width - left - right) * static_cast<double>(i) / n;
    const double y = top + (height - top - bottom) * (1.0 - (std::clamp(v, lo, hi) - lo) / (hi - lo));
    return cv::Point(static_cast<int>(x), static_cast<int>(y));
  };
  const cv::Scalar axis(60, 60, 60), grid(225, 225, 225);
  for (int k = 0; k <= 5; ++k) {
    const double v = lo + (hi - lo) * k / 5.0;
    const cv::Point a = px(0, v);
    cv::line(img, cv::Point(left, a.y), cv::Point(width - right, a.y), grid, 1);
    std::ostringstream label;
    label << std::round(v * 10) / 10;
    cv::putText(img, label.str(), cv::Point(8, a.y + 5), cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1, cv::LINE_AA);
  }
  for (int k = 0; k <= 5; ++k) {
    const size_t i = static_cast<size_t>(std::round(n * k / 5.0));
    const cv::Point p = px(i, lo);
    cv::line(img, cv::Point(p.x, height - bottom), cv::Point(p.x, height - bottom + 5), axis, 1);
    cv::putText(img, std::to_string(i + 1), cv::Point(p.x - 12, height - bottom + 22), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                axis, 1, cv::LINE_AA);
  }
  cv::rectangle(img, cv::Point(left, top), cv::Point(width - right, height - bottom), axis, 1);
  for (size_t c = 0; c < curves.size(); ++c) {
    const cv::Scalar colour = kPalette[c % std::size(kPalette)];
    const cv::Scalar light = (colour + cv::Scalar(255, 255, 255) * 2) / 3;
    for (size_t i = 0; i < curves[c].raw.size(); ++i) cv::circle(img, px(i, curves[c].raw[i]), 1, light, -1);
  }
  for (size_t c = 0; c < curves.size(); ++c) {
    const cv::Scalar colour = kPalette[c % std::size(kPalette)];
    const std::vector<double>& a = curves[c].average;
    for (size_t i = 1; i < a.size(); ++i) cv::line(img, px(i - 1, a[i - 1]), px(i, a[i]), colour, 2, cv::LINE_AA);
    if (!curves[c].label.empty()) {
      const int y = top + 18 + 18 * static_cast<int>(c + 1);
      cv::line(img, cv::Point(width - right - 230, y - 4), cv::Point(width - right - 205, y - 4), colour, 2);
      cv::putText(img, curves[c].label, cv::Point(width - right - 198, y), cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1,
                  cv::LINE_AA);
    }
  }
  cv::putText(img, title, cv::Point(left, 26), cv::FONT_HERSHEY_SIMPLEX, 0.6, axis, 1, cv::LINE_AA);
  cv::putText(img, "episode", cv::Point(width / 2 - 30, height - 15), cv::FONT_HERSHEY_SIMPLEX, 0.5, axis, 1,
              cv::LINE_AA);
  cv::putText(img, y_label, cv::Point(left + 6, top + 18), cv::FONT_HERSHEY_SIMPLEX, 0.45, axis, 1, cv::LINE_AA);
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) return Status::Internal("cannot encode " + path + " as PNG");
  return ReplaceFileAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

// [lo, hi] on multiples of 50 around every value.
std::pair<double, double> RewardRange(const std::vector<Curve>& curves) {
  double lo = 0, hi = 0;
  bool any = false;
  for (const Curve& c : curves) {
    for (const std::vector<double>* values : {&c.raw, &c.average}) {
      for (double v : *values) {
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
      }
    }
  }
  lo = std::floor(lo / 50) * 50;
  return {lo, std::max(lo + 50, std::ceil(hi / 50) * 50)};
}

}  // namespace

Status PlotRewardCurves(const std::vector<Curve>& curves, const std::string& title, const std::string& path) {
  if (curves.empty()) return Status::InvalidArgument("no curves to plot");
  const auto [lo, hi] = RewardRange(curves);
  return Plot(curves, lo, hi, title, "reward", path);
}

Status PlotLearningCurves(const std::vector<EpisodeRow>& rows, const std::string& dir, int window) {
  if (rows.empty()) return Status::InvalidArgument("no episodes to plot");
  std::vector<double> returns, successes;
  for (const auto& r : rows) {
    returns.push_back(r.episode_return);
    successes.push_back(r.success ? 100.0 : 0.0);
  }
  const std::string w = std::to_string(window);
  if (Status s = PlotRewardCurves({{"", returns, MovingAverage(returns, window)}},
                                  "Episode reward (points) and its " + w + "-episode average", dir + "/reward.png");
      !s.ok()) {
    return s;
  }
  return Plot({{"", {}, MovingAverage(successes, window)}}, 0, 100, "Success rate over the last " + w + " episodes",
              "success %", dir + "/success.png");
}

}  // namespace trackgym::launcher
