#include "sim/io/io_error.h"

#include <cerrno>
#include <cstring>

namespace mocaman {

std::string ioErrorText(const std::string& path, int err) {
  if (err == ENOSPC || err == EDQUOT) return "disk full writing " + path;
  if (err == EFBIG) return "file size limit reached writing " + path;
  return path + ": " + (err ? std::strerror(err) : "write failed");
}

void throwIoError(const std::string& path, int err) { throw IoError(ioErrorText(path, err)); }

}  // namespace mocaman
