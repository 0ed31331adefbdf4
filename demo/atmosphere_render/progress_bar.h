// A progress bar on stderr for the atmosphere-render subcommands, drawn only
// when stderr is a terminal (so logs and tests see nothing), with the time left
// estimated from the pace so far.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

namespace atmosphere_render {

class ProgressBar {
 public:
  // `label` starts the line ("rendering", "sweep"). `start_fraction` is the
  // part already done before this run (a resumed sweep's finished points): the
  // time left is estimated from the pace of the part done since.
  explicit ProgressBar(std::string label = "rendering", double start_fraction = 0.0)
      : enabled_(::isatty(STDERR_FILENO) != 0),
        label_(std::move(label)),
        start_fraction_(std::clamp(start_fraction, 0.0, 1.0)),
        start_(std::chrono::steady_clock::now()) {}
  ~ProgressBar() { finish(); }
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // `fraction` in [0, 1]; `detail` is shown after the percentage (e.g. "3/12").
  void update(double fraction, const std::string& detail = "") {
    if (!enabled_) return;
    fraction = std::clamp(fraction, 0.0, 1.0);
    const int percent = static_cast<int>(std::lround(100.0 * fraction));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double done_here = fraction - start_fraction_;
    const long eta = done_here > 0.0 ? std::lround(elapsed * (1.0 - fraction) / done_here) : -1;
    if (percent == last_percent_ && eta == last_eta_ && detail == last_detail_) return;
    last_percent_ = percent;
    last_eta_ = eta;
    last_detail_ = detail;
    constexpr int kWidth = 40;
    const int filled = percent * kWidth / 100;
    char left[32] = "ETA --:--";
    if (eta >= 0) std::snprintf(left, sizeof left, "ETA %ld:%02ld", eta / 60, eta % 60);
    std::fprintf(stderr, "\r%s [%s%s] %3d%% %s%s%s   ", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 percent, detail.c_str(), detail.empty() ? "" : " ", left);
    std::fflush(stderr);
    drawn_ = true;
  }
  // Clears the line (before other output, and at the end).
  void finish() {
    if (drawn_) std::fprintf(stderr, "\r%100s\r", "");
    drawn_ = false;
    last_percent_ = -1;
  }

 private:
  bool enabled_;
  std::string label_;
  double start_fraction_;
  std::chrono::steady_clock::time_point start_;
  bool drawn_ = false;
  int last_percent_ = -1;
  long last_eta_ = -2;
  std::string last_detail_;
};

}  // namespace atmosphere_render
