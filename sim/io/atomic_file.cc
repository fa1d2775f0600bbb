#include "sim/io/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "sim/io/io_error.h"

namespace mocaman {

AtomicFile::AtomicFile(const std::string& path)
    : path_(path), tmp_(path + ".tmp." + std::to_string(::getpid())), out_(tmp_, std::ios::binary | std::ios::trunc) {
  if (!out_) throwIoError(path, errno);
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::commit() {
  errno = 0;
  out_.flush();
  int err = errno;  // the failed write's, if it failed (a stream keeps no error code of its own)
  bool ok = static_cast<bool>(out_);
  if (ok) {
    out_.close();
    err = errno;
    ok = static_cast<bool>(out_);
  }
  if (!ok || std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    if (ok) err = errno;
    out_.close();
    std::remove(tmp_.c_str());
    throwIoError(path_, err);
  }
  committed_ = true;
}

void AtomicFile::check() {
  if (!out_ && !failed_) {
    failed_ = true;
    throwIoError(path_, errno);
  }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace mocaman
