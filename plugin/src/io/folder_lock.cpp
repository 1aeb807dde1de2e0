#include "castor/io/folder_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <thread>

#include "castor/core/errors.hpp"

namespace castor::io {

namespace fs = std::filesystem;

namespace {

// What the holder wrote: "<pid>\n<command>\n". It writes it just after taking the lock, so a
// process that finds the lock taken may read an empty file for a moment: try a few times.
std::string describeHolder(int fd) {
  std::string text;
  for (int attempt = 0; attempt < 20 && text.empty(); ++attempt) {
    if (attempt) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    char buf[4096];
    const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
    if (n > 0) text.assign(buf, static_cast<std::size_t>(n));
  }
  const auto nl = text.find('\n');
  if (text.empty() || nl == std::string::npos || nl == 0) return "another process";
  // A shared holder writes nothing, so the record may name an exclusive holder that is gone.
  const long pid = std::atol(text.substr(0, nl).c_str());
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM))
    return "another process (one reading it, or a sweep's shard)";
  std::string who = "process " + text.substr(0, nl);
  std::string command = text.substr(nl + 1);
  while (!command.empty() && command.back() == '\n') command.pop_back();
  if (!command.empty()) who += " (" + command + ")";
  return who;
}

}  // namespace

FolderLock::FolderLock(const std::string& folder, Mode mode, const std::string& holder, const std::string& where) {
  const std::string path = (fs::path(folder) / kFileName).string();
  if (mode == Mode::shared) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0 && errno == ENOENT) fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) return;  // a folder castor cannot write in: no run can be writing it either
  } else {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  }
  if (fd_ < 0) throw WriteError(path, "the lock that keeps other runs out of the folder", std::strerror(errno));
  const int op = (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  int r;
  while ((r = ::flock(fd_, op)) != 0 && errno == EINTR) {
  }
  if (r != 0) {
    const int err = errno;
    const std::string who = err == EWOULDBLOCK ? describeHolder(fd_) : std::string();
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK) throw WriteError(path, "the lock that keeps other runs out of the folder", std::strerror(err));
    throw InputError(folder, where,
                     "the folder is in use by " + who + (mode == Mode::exclusive ? "" : ", which is writing it") +
                         "; wait for it to finish or choose another folder");
  }
  if (mode == Mode::exclusive) {
    const std::string text = std::to_string(::getpid()) + "\n" + holder + "\n";
    // The record is for messages only: a folder where even this cannot be written will fail
    // with the reason at the run's first real write.
    if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, text.data(), text.size(), 0);
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }

}  // namespace castor::io
