// TrajectoryLog: trajectory.csv. One column table names each group of columns and writes its
// values, so the header and the rows cannot drift apart (a row whose value count differs from the
// header is a logic error). Rows are formatted with std::to_chars (%.9g, locale-free) into reused
// buffers: no allocation per row.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "controller/types.h"
#include "sim/human/human.h"
#include "sim/io/atomic_file.h"
#include "sim/tasks/task.h"
#include "sim/world/world.h"

namespace mocaman {

// Everything a row reads, for one logged tick.
struct RowSource {
  double t;  // the tick's time [s]
  const World& world;
  const ControllerStatus& status;
  const Command& cmd;
  const FtSample& ft;
  const HumanOutput& human;
  const MannequinPose& body;
  const Task& task;
  const WorkerState* worker;  // the biomechanical worker, if the scenario has one
};

// Appends numbers to a row; precision 9 keeps bit-level repeatability of the logged values.
class CsvRow {
 public:
  explicit CsvRow(std::string& s) : s_(s) {}
  void add(double v);
  void add3(const Vec3& v) { add(v.x()), add(v.y()), add(v.z()); }
  void addQuat(const Eigen::Quaterniond& q) { add(q.w()), add(q.x()), add(q.y()), add(q.z()); }
  int count() const { return n_; }

 private:
  std::string& s_;
  int n_ = 0;
};

class TrajectoryLog {
 public:
  // with_stabilizer: the admittance stabiliser's added damping, energy and index are logged.
  TrajectoryLog(const Task& task, bool with_worker, bool with_stabilizer = false);
  std::string header() const;
  // Opens `path` (atomically written) and writes the header.
  void open(const std::string& path);
  bool isOpen() const { return file_ != nullptr; }
  void write(const RowSource& src);
  void commit();  // flushes and renames into place (a failed run keeps its partial trajectory)
  int columnCount() const { return static_cast<int>(names_.size()); }

 private:
  using Writer = void (*)(const RowSource&, CsvRow&, std::vector<double>& scratch);
  std::vector<std::string> names_;
  std::vector<Writer> writers_;
  std::unique_ptr<AtomicFile> file_;
  std::string buffer_, row_;
  std::vector<double> scratch_;
};

}  // namespace mocaman
