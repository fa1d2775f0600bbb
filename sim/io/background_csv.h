// BackgroundCsv: a CSV file whose rows come from a real-time loop as numbers and are formatted
// and written by a thread of its own, as a robot's logger runs beside its control loop. The loop
// fills a block of rows (preallocated, recycled: no allocation per row) and hands it over every
// kRowsPerBlock rows; it waits only if the writer is a whole ring of blocks behind, so memory stays
// bounded. Rows are written in order with CsvRow's formatting: the file is byte for byte what
// formatting in the loop wrote. Written atomically (AtomicFile): commit() renames it into place.
#pragma once
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim/io/atomic_file.h"

namespace mocaman {

class BackgroundCsv {
 public:
  static constexpr int kRowsPerBlock = 128;
  static constexpr int kBlocks = 4;

  BackgroundCsv(const std::string& path, const std::string& header, int columns);
  ~BackgroundCsv();  // stops the writer; an uncommitted file is removed
  BackgroundCsv(const BackgroundCsv&) = delete;
  BackgroundCsv& operator=(const BackgroundCsv&) = delete;

  // The row being filled: append exactly `columns` values, then endRow().
  std::vector<double>& values() { return blocks_[fill_]; }
  void endRow();
  // Writes what is left, stops the writer and renames the file into place. Throws
  // std::runtime_error on an I/O failure.
  void commit();
  // The writer thread's CPU time [s], after commit(): what logging costs off the loop.
  double writerCpuSeconds() const { return writer_cpu_s_; }

 private:
  void handOver();  // the filled block to the writer; the next free block to fill
  void writerLoop();
  AtomicFile file_;
  int columns_;
  std::vector<double> blocks_[kBlocks];
  int fill_ = 0, rows_ = 0;  // the block the loop fills and its rows so far
  std::mutex mu_;
  std::condition_variable cv_;
  int queued_ = 0, next_write_ = 0;  // blocks handed over (fill_ - queued_ .. fill_ - 1), and the oldest
  int queued_rows_[kBlocks] = {};
  bool done_ = false;
  std::exception_ptr error_;
  double writer_cpu_s_ = 0.0;
  std::thread writer_;
};

}  // namespace mocaman
