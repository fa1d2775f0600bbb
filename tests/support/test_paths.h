// Paths and helpers shared by the tests.
#pragma once
#include <sys/wait.h>
#include <unistd.h>
#include <array>
#include <cstdio>
#include <string>

namespace mocaman::test {

inline std::string src(const std::string& rel) { return std::string(MOCAMAN_SOURCE_DIR) + "/" + rel; }
inline std::string scenePath() { return src("sim/tasks/painting/painting_cell.xml"); }
inline std::string urdfPath() { return src("models/moca/moca.urdf"); }
inline std::string robotMjcfPath() { return src("models/moca/moca.xml"); }

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs the mocaman binary with `args` (a shell-quoted string), capturing stdout and stderr.
inline CommandResult runMocaman(const std::string& args, const std::string& tmpdir = "/tmp") {
  const std::string err_file = tmpdir + "/mocaman_stderr_" + std::to_string(::getpid()) + ".txt";
  const std::string cmd = std::string(MOCAMAN_BINARY) + " " + args + " 2>" + err_file;
  CommandResult r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) r.err.append(buf.data(), n);
    std::fclose(f);
  }
  std::remove(err_file.c_str());
  return r;
}

inline int countLines(const std::string& s) {
  int lines = 0;
  for (char c : s) lines += c == '\n';
  return lines;
}

}  // namespace mocaman::test
