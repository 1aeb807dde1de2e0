#pragma once
// A one-line progress indicator on stderr, shown only when stderr is a terminal and the job has
// already taken more than a couple of seconds; silent otherwise (logs, CI, pipes).

#include <chrono>
#include <string>

namespace castor {

class Progress {
 public:
  Progress(std::string label, bool enabled);
  ~Progress();
  /// fraction in [0, 1]; detail is appended (e.g. "t = 12.0 / 40.0 s").
  void update(double fraction, const std::string& detail);
  void finish();

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace castor
