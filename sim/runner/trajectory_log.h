// TrajectoryLog: trajectory.csv. One column table names each group of columns and writes its
// values, so the header and the rows cannot drift apart (a row whose value count differs from the
// header is a logic error). The loop only collects each row's numbers; they are formatted (CsvRow:
// %.9g, locale-free) and written by the file's own thread (BackgroundCsv): no allocation and no
// text formatting per row in the 1 kHz loop.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "controller/types.h"
#include "sim/human/human.h"
#include "sim/io/background_csv.h"
#include "sim/io/csv_row.h"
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

// Collects one row's numbers (appended to the block BackgroundCsv formats later).
class RowValues {
 public:
  explicit RowValues(std::vector<double>& v) : v_(v), start_(v.size()) {}
  void add(double x) { v_.push_back(x); }
  void add3(const Vec3& x) { add(x.x()), add(x.y()), add(x.z()); }
  void addQuat(const Eigen::Quaterniond& q) { add(q.w()), add(q.x()), add(q.y()), add(q.z()); }
  int count() const { return static_cast<int>(v_.size() - start_); }

 private:
  std::vector<double>& v_;
  size_t start_;
};

class TrajectoryLog {
 public:
  // with_stabilizer: the admittance stabiliser's added damping, energy and index are logged.
  TrajectoryLog(const Task& task, bool with_worker, bool with_stabilizer = false);
  std::string header() const;
  // Opens `path` (atomically written) and writes the header.
  void open(const std::string& path);
  bool isOpen() const { return csv_ != nullptr; }
  // Rows also kept in memory, row-major, columnCount() values each, unformatted (the Python
  // module reads them without the CSV). `expected_rows` is reserved up front.
  void keepRows(size_t expected_rows);
  bool isActive() const { return csv_ != nullptr || keep_; }
  const std::vector<double>& rows() const { return kept_; }
  const std::vector<std::string>& names() const { return names_; }
  void write(const RowSource& src);
  void commit();  // writes what is left and renames into place (a failed run keeps its partial trajectory)
  int columnCount() const { return static_cast<int>(names_.size()); }
  double writerCpuSeconds() const { return csv_ ? csv_->writerCpuSeconds() : 0.0; }  // after commit()

 private:
  using Writer = void (*)(const RowSource&, RowValues&, std::vector<double>& scratch);
  std::vector<std::string> names_;
  std::vector<Writer> writers_;
  std::unique_ptr<BackgroundCsv> csv_;
  std::vector<double> scratch_;
  bool keep_ = false;
  std::vector<double> kept_;
};

}  // namespace mocaman
