// Files written under a temporary name and renamed into place when complete, so a reader never
// sees half a file and an interrupted run never replaces an earlier result.
#pragma once
#include <fstream>
#include <string>

namespace mocaman {

class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // an uncommitted file is removed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  // Flush, close and rename to the final name. Throws IoError (sim/io/io_error.h) on I/O failure.
  void commit();
  // Throws IoError once the stream has failed (a writer that appends for long checks as it goes).
  void check();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false, failed_ = false;
};

// Writes `text` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace mocaman
