#include "sim/io/background_csv.h"

#include <time.h>

#include <stdexcept>

#include "sim/io/csv_row.h"

namespace mocaman {

BackgroundCsv::BackgroundCsv(const std::string& path, const std::string& header, int columns)
    : file_(path), columns_(columns) {
  file_.stream() << header;
  for (std::vector<double>& b : blocks_) b.reserve(static_cast<size_t>(kRowsPerBlock * columns));
  writer_ = std::thread([this] { writerLoop(); });
}

BackgroundCsv::~BackgroundCsv() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
  }
  cv_.notify_all();
  writer_.join();
}

void BackgroundCsv::endRow() {
  if (++rows_ == kRowsPerBlock) handOver();
}

void BackgroundCsv::handOver() {
  std::unique_lock<std::mutex> lock(mu_);
  queued_rows_[fill_] = rows_;
  ++queued_;
  cv_.notify_all();
  // The next block is free unless the writer still holds every block.
  cv_.wait(lock, [this] { return queued_ < kBlocks; });
  fill_ = (fill_ + 1) % kBlocks;
  rows_ = 0;
  blocks_[fill_].clear();
}

void BackgroundCsv::writerLoop() {
  std::string text, line;
  text.reserve(static_cast<size_t>(kRowsPerBlock * columns_ * 16));
  line.reserve(static_cast<size_t>(columns_ * 16));
  for (;;) {
    int b, rows;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [this] { return queued_ > 0 || done_; });
      if (queued_ == 0) {  // done, and everything handed over is written
        timespec cpu{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu);
        writer_cpu_s_ = static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec);
        return;
      }
      b = next_write_, rows = queued_rows_[b];
    }
    text.clear();
    const double* v = blocks_[b].data();
    for (int r = 0; r < rows; ++r, v += columns_) {
      line.clear();
      CsvRow row(line);
      for (int c = 0; c < columns_; ++c) row.add(v[c]);
      text += line;
      text += '\n';
    }
    file_.stream() << text;
    std::lock_guard<std::mutex> lock(mu_);
    if (!file_.stream() && !error_)
      error_ = std::make_exception_ptr(std::runtime_error(file_.path() + ": write failed"));
    next_write_ = (next_write_ + 1) % kBlocks;
    --queued_;
    cv_.notify_all();
  }
}

void BackgroundCsv::commit() {
  if (rows_ > 0) handOver();
  {
    std::lock_guard<std::mutex> lock(mu_);
    done_ = true;
  }
  cv_.notify_all();
  writer_.join();
  if (error_) std::rethrow_exception(error_);
  file_.commit();
}

}  // namespace mocaman
