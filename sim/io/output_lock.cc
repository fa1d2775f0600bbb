#include "sim/io/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "sim/io/io_error.h"

namespace mocaman {
namespace {

std::string ownerPid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "?" : pid;
}

// True when `fd` is still the file at `path` (a releasing owner unlinks it before unlocking).
bool stillLinked(int fd, const std::string& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_ino == b.st_ino && a.st_dev == b.st_dev;
}

}  // namespace

std::string OutputLock::lockPath(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(path).lexically_normal();
  const std::string name = p.filename().empty() ? p.parent_path().filename().string() : p.filename().string();
  const fs::path parent = p.filename().empty() ? p.parent_path().parent_path() : p.parent_path();
  return (parent / ("." + name + ".lock")).string();
}

OutputLock::OutputLock(const std::string& path) : lock_path_(lockPath(path)) {
  for (;;) {
    fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throwIoError(lock_path_, errno);
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string pid = ownerPid(fd_);
      ::close(fd_);
      fd_ = -1;
      if (err == EWOULDBLOCK)
        throw std::runtime_error(path + ": in use by pid " + pid + " (another mocaman writes it)");
      throwIoError(lock_path_, err);
    }
    if (stillLinked(fd_, lock_path_)) break;
    ::close(fd_);  // we locked a file its owner had just removed: take the new one
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int err = errno;
    ::unlink(lock_path_.c_str());
    ::close(fd_);
    throwIoError(lock_path_, err);
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(lock_path_.c_str());
  ::close(fd_);
}

}  // namespace mocaman
