#pragma once
// Per-frame timeline of the video pipeline's stages, for finding what makes one stage wait for
// another: with CASTOR_STAGE_TRACE=FILE in the environment, every call to trace() records the
// steady clock, the calling thread's CPU clock and name, an event name and a frame number, and
// the process writes them to FILE when it exits, one event a line:
//   <steady ns> <thread CPU ns> <thread name> <event> <frame>
// A stretch whose wall time is far above its CPU time is a wait. tools/stage_trace_summary.py
// prints the median of each stretch. Without the variable, trace() costs one branch.

#include <pthread.h>
#include <time.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace castor::render::detail {

class StageTrace {
 public:
  static StageTrace& instance() {
    static StageTrace t;
    return t;
  }
  bool enabled() const { return path_ != nullptr; }
  void record(const char* event, long frame) {
    Event e;
    e.wall_ns = now(CLOCK_MONOTONIC);
    e.cpu_ns = now(CLOCK_THREAD_CPUTIME_ID);
    e.event = event;
    e.frame = frame;
    pthread_getname_np(pthread_self(), e.thread, sizeof e.thread);
    std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(e);
  }
  ~StageTrace() {
    if (!path_) return;
    FILE* f = std::fopen(path_, "w");
    if (!f) {
      std::fprintf(stderr, "castor: cannot write the stage trace %s\n", path_);
      return;
    }
    for (const Event& e : events_) std::fprintf(f, "%lld %lld %s %s %ld\n", e.wall_ns, e.cpu_ns, e.thread, e.event, e.frame);
    std::fclose(f);
  }

 private:
  struct Event {
    long long wall_ns, cpu_ns;
    const char* event;  // a string literal
    long frame;
    char thread[16];
  };
  static long long now(clockid_t clock) {
    timespec ts{};
    clock_gettime(clock, &ts);
    return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
  }
  const char* path_ = std::getenv("CASTOR_STAGE_TRACE");
  std::mutex mutex_;
  std::vector<Event> events_;
};

/// `event`: a string literal. `frame`: the frame's number in the video.
inline void trace(const char* event, std::size_t frame) {
  StageTrace& t = StageTrace::instance();
  if (t.enabled()) t.record(event, static_cast<long>(frame));
}

}  // namespace castor::render::detail
