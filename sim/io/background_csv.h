// BackgroundCsv: a CSV file whose rows come from a real-time loop as numbers and are formatted
// and written by a thread of its own, as a robot's logger runs beside its control loop. The loop
// fills a block of rows (preallocated, recycled: no allocation per row) and hands it over every
// kRowsPerBlock rows; it waits only if the writer is a whole ring of blocks behind, so memory stays
// bounded. The writer sleeps until half the ring is filled: the loop wakes it once per two blocks.
// Rows are written in order with CsvRow's formatting: the file is byte for byte what formatting in
// the loop wrote. Written atomically (AtomicFile): commit() renames it into place.
#pragma once
#include <exception>
#include <string>
#include <thread>
#include <vector>

#include "sim/concurrency/block_ring.h"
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
  void handOver();  // the filled block to the writer
  void takeFree();  // the next free block to fill
  void writerLoop();
  AtomicFile file_;
  int columns_;
  std::vector<double> blocks_[kBlocks];
  int fill_ = 0, rows_ = 0;       // the block the loop fills and its rows so far
  int block_rows_[kBlocks] = {};  // each handed-over block's rows, set before it is handed over
  BlockRing ring_{kBlocks, 1, kBlocks / 2};
  std::exception_ptr error_;  // the writer's; read after joining it
  double writer_cpu_s_ = 0.0;
  std::thread writer_;
};

}  // namespace mocaman
