#pragma once
// Runs the real `castor` binary as a child process for the reliability tests: with a working
// directory, capturing stdout and stderr, with a time limit; or started in the background so a
// test can signal it. POSIX only (fork/exec), like the signals under test.

#include <string>
#include <sys/types.h>
#include <vector>

namespace castor::test {

struct ChildResult {
  int exit_status = -1;  // exit code, or -1 if killed by a signal
  int signal = 0;        // the signal that ended it, 0 if it exited
  bool timed_out = false;
  std::string out;  // stdout
  std::string err;  // stderr
};

/// Runs argv[0] (a path) with argv in `cwd`, waits at most timeout_s, kills it after that.
/// file_size_limit_bytes >= 0: the child runs under that RLIMIT_FSIZE (`ulimit -f`) with SIGXFSZ
/// ignored, so a write past it fails with EFBIG ("File too large") instead of killing it.
ChildResult runChild(const std::vector<std::string>& argv, const std::string& cwd, double timeout_s,
                     long long file_size_limit_bytes = -1);

/// A child started in the background, its stdout and stderr sent to files.
class BackgroundChild {
 public:
  /// ignore_sigint: start it with SIGINT ignored, as a shell starts a script's background job.
  BackgroundChild(const std::vector<std::string>& argv, const std::string& cwd, const std::string& out_file,
                  const std::string& err_file, bool ignore_sigint = false);
  bool running();      // not exited yet
  ~BackgroundChild();  // kills the child if it is still running
  BackgroundChild(const BackgroundChild&) = delete;
  BackgroundChild& operator=(const BackgroundChild&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig) const;
  /// Waits at most timeout_s; on timeout kills the child and sets timed_out.
  ChildResult wait(double timeout_s);

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  int status_ = 0;  // once reaped
};

std::string readFile(const std::string& path);

/// The command line `castor run <shipped scene> --out <out> --set s...` (scene: a file name
/// under scenes/).
inline std::vector<std::string> castorRun(const std::string& scene, const std::string& out,
                                          const std::vector<std::string>& sets) {
  std::vector<std::string> argv{CASTOR_BINARY, "run", CASTOR_SOURCE_DIR "/scenes/" + scene, "--out", out};
  for (const auto& s : sets) argv.insert(argv.end(), {"--set", s});
  return argv;
}

}  // namespace castor::test
