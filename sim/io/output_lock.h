// An advisory lock per output path (flock(2) on a hidden sibling file, ".NAME.lock", holding the
// owner's pid): two commands writing one output cannot both proceed; the second is refused at
// once. The kernel drops the lock when its process dies, so a killed writer never blocks the next.
#pragma once
#include <string>

namespace mocaman {

class OutputLock {
 public:
  // Takes the lock of `path` or throws std::runtime_error "PATH: in use by pid N (another mocaman
  // writes it)". The parent directory must exist.
  explicit OutputLock(const std::string& path);
  ~OutputLock();  // the lock file removed, then the lock released
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  static std::string lockPath(const std::string& path);

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace mocaman
