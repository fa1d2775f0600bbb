// Errors of the system rather than of the input (disk full, I/O error): one line naming the file,
// exit 4 (sim/runner/exit_codes.h). Thrown where a write fails, with the errno of that write.
#pragma once
#include <stdexcept>
#include <string>

namespace mocaman {

struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "disk full writing PATH" (ENOSPC, EDQUOT), "file size limit reached writing PATH" (EFBIG, as
// `ulimit -f` gives), otherwise "PATH: <strerror>".
std::string ioErrorText(const std::string& path, int err);
[[noreturn]] void throwIoError(const std::string& path, int err);

}  // namespace mocaman
