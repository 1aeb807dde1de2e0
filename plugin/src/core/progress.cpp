#include "castor/core/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace castor {

namespace {
constexpr double kShowAfter_s = 2.0;
constexpr double kRefresh_s = 0.2;
}  // namespace

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)),
      enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double fraction, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_start = std::chrono::duration<double>(now - start_).count();
  if (since_start < kShowAfter_s || std::chrono::duration<double>(now - last_).count() < kRefresh_s) return;
  last_ = now;
  shown_ = true;
  constexpr int width = 30;
  const int filled = static_cast<int>(fraction * width + 0.5);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, ' ');
  const double eta = fraction > 0.0 ? since_start * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s [%s] %3.0f%%  %s  eta %.0f s ", label_.c_str(), bar.c_str(), 100.0 * fraction, detail.c_str(), eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (shown_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
  }
}

}  // namespace castor
